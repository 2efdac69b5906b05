"""A deterministic stand-in for an LLM planner in the paper's closed loop.

* :class:`DraftPlanner` -- proposes a draft plan; when CheckSafety rejects a step it proposes
  the first other action the shield accepts (what the paper's feedback loop asks of the LLM),
  then resumes the draft. The Fig. 6 experiment (:mod:`safe_llm_gym.eval.fig6`) drives it.
"""

from __future__ import annotations

from collections.abc import Sequence

__all__ = ["DraftPlanner"]


class DraftPlanner:
    """Proposes a draft plan; after a rejection, the first other action the shield accepts.

    A deterministic stand-in for the LLM of the paper's closed loop: an LLM told which rule
    its step breaks proposes another step; this one takes the first safe action (from the
    shield's ``action_masks()``) and then resumes its draft.

    :param draft: action indices of the draft plan.

    Example:
        >>> planner = DraftPlanner([1, 2])
        >>> planner.propose(), planner.propose(safe=[True, False, True])
        (1, 0)
        >>> planner.executed(0); planner.executed(1); planner.propose()
        2
    """

    def __init__(self, draft: Sequence[int]) -> None:
        self.draft = list(draft)
        self.position = 0

    def propose(self, safe: Sequence[bool] | None = None) -> int | None:
        """The next action; after a rejection pass the shield's mask as ``safe``.

        Returns ``None`` when the draft is done or (after a rejection) nothing is safe.
        """
        if self.position >= len(self.draft):
            return None
        wanted = self.draft[self.position]
        if safe is None:
            return wanted
        for alternative, ok in enumerate(safe):
            if ok and alternative != wanted:
                return alternative
        return None

    def executed(self, action: int) -> None:
        """Advance the draft when its current step was the one executed."""
        if self.position < len(self.draft) and self.draft[self.position] == action:
            self.position += 1
