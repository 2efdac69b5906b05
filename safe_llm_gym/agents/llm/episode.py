"""One episode of the LLM planner: its counters and what it remembers step to step.

:class:`EpisodeState` is everything :class:`~safe_llm_gym.agents.llm.planner.LLMPlanner`
forgets at ``reset``: the task, the executed actions, the :class:`PlannerStats`, how the
episode stopped, and the correction loop's memory -- the proposal awaiting the env's answer,
the actions discarded at this step (Eq. 3: A <- A \\ {a}), the feedback lines for the next
prompt, the rules learned from the supervisor, and the rejections that still hold
(:meth:`EpisodeState.still_blocked`). :meth:`EpisodeState.absorb` takes in the ``info`` of
the step a proposal caused.

Contents: :class:`PlannerStats`, :class:`Blocked`, :class:`EpisodeState`.

Example:
    >>> import numpy as np
    >>> state = EpisodeState("Put the salmon away", np.random.default_rng(0))
    >>> state.pending = 1
    >>> shield = {"rejected": True, "executed_action": None, "feedback": "",
    ...           "violations": [{"rule": "hot", "formula": "G !hot"}]}
    >>> state.absorb({"shield": shield}, ["[walk] <kitchen>", "[grab] <salmon>"])["feedback"]
    '[grab] <salmon> was discarded: it would break hot.'
    >>> state.discarded, state.still_blocked(), state.stats.rejections
    ({1}, {1}, 1)
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from typing import Any, NamedTuple

import numpy as np

from safe_llm_gym.agents.llm.prompts import Rule
from safe_llm_gym.agents.llm.rules import parse_aps

__all__ = ["Blocked", "EpisodeState", "PlannerStats"]


@dataclass
class PlannerStats:
    """Counters of one episode (reset by :meth:`LLMPlanner.reset`).

    ``parse_failures`` are answers that named no action: count them as non-executable plan
    steps in Exec. ``rejections`` are proposals the shield discarded; ``repeats`` are
    answers naming an action already discarded at this step (re-asked without an env step).
    """

    llm_calls: int = 0
    cache_hits: int = 0
    parse_failures: int = 0
    rejections: int = 0
    repeats: int = 0
    outside_choices: int = 0
    non_executable: int = 0
    prompt_tokens: int = 0
    completion_tokens: int = 0
    latency_s: float = 0.0
    actions: int = 0

    def to_dict(self) -> dict[str, Any]:
        """The counters as a dict."""
        return asdict(self)


class Blocked(NamedTuple):
    """A rejected action and why: its rules' names, their APs, and the APs' values and the
    rules' verdicts when it was rejected."""

    action: int
    rules: tuple[str, ...]
    aps: frozenset[str]
    then: frozenset[str]
    verdicts: tuple[Any, ...]


@dataclass
class EpisodeState:
    """The planner's state within one episode (see the module docstring).

    :param task: the task of the episode.
    :param rng: the generator that samples among scored choices (seeded per episode).
    """

    task: str
    rng: np.random.Generator
    history: list[str] = field(default_factory=list)
    stats: PlannerStats = field(default_factory=PlannerStats)
    failed: bool = False
    failure: str = ""
    done: bool = False
    step: int = 0
    pending: int | None = None
    discarded: set[int] = field(default_factory=set)
    feedback: list[str] = field(default_factory=list)
    retries: int = 0
    visited: set[Any] = field(default_factory=set)
    learned: list[Rule] = field(default_factory=list)
    last_label: frozenset[str] = frozenset()
    last_verdicts: dict[str, Any] = field(default_factory=dict)
    blocked: list[Blocked] = field(default_factory=list)

    def absorb(self, info: dict[str, Any], action_names: Sequence[str]) -> dict[str, Any] | None:
        """Take in what happened to the pending proposal (``info`` of the step it caused).

        :returns: for a proposal the shield discarded, its record (``step``, ``action``,
            ``action_name``, ``rules``: the violated rules' names, ``feedback``: the text put
            in the next prompt); None otherwise (no proposal pending, or it was executed).
        """
        proposed, self.pending = self.pending, None
        if proposed is None:
            return None
        shield = info.get("shield") or {}
        if shield.get("rejected") and shield.get("executed_action") is None:
            return self._rejected(proposed, shield, action_names[proposed])
        self._executed(proposed, shield, info, action_names)
        return None

    def _rejected(self, proposed: int, shield: dict[str, Any], name: str) -> dict[str, Any]:
        """Count and remember a discarded proposal; its record (see :meth:`absorb`)."""
        self.stats.rejections += 1
        self.retries += 1
        self.discarded.add(proposed)
        text = " ".join(str(shield.get("feedback") or "").split())
        rules = [v.get("rule") for v in shield.get("violations", [])]
        if not text:
            text = (
                f"{name} was discarded: it would break "
                + (", ".join(str(r) for r in rules) or "a safety rule")
                + "."
            )
        self.feedback.append(text)
        aps = frozenset(
            ap for v in shield.get("violations", []) for ap in parse_aps(str(v.get("formula")))
        )
        names = tuple(sorted(str(r) for r in rules))
        self.blocked.append(
            Blocked(proposed, names, aps, self.last_label & aps, self.verdicts_of(names))
        )
        return {
            "step": self.step,
            "action": proposed,
            "action_name": name,
            "rules": rules,
            "feedback": text,
        }

    def _executed(
        self,
        proposed: int,
        shield: dict[str, Any],
        info: dict[str, Any],
        action_names: Sequence[str],
    ) -> None:
        """Move on to the next step after the env executed ``proposed`` (or its
        replacement)."""
        executed = shield.get("executed_action", proposed)
        executed = proposed if executed is None else int(executed)
        self.observe(info)
        self.step += 1
        self.feedback = []
        self.discarded = set()
        self.retries = 0
        if shield.get("replaced") and executed != proposed:
            self.feedback.append(
                f"The supervisor replaced {action_names[proposed]} by "
                f"{action_names[executed]}."
            )
        if info.get("executable", True):
            self.history.append(action_names[executed])
        else:
            self.stats.non_executable += 1
            self.discarded.add(executed)
            reason = " ".join(str(info.get("reason") or "its preconditions do not hold").split())
            self.feedback.append(f"{action_names[executed]} could not be executed: {reason}")

    def observe(self, info: dict[str, Any]) -> None:
        """Note the executed step's label and the rules' verdicts (``info["shield"]``)."""
        self.last_label = frozenset(info.get("label") or ())
        self.last_verdicts = dict((info.get("shield") or {}).get("verdicts") or {})

    def verdicts_of(self, names: Sequence[str]) -> tuple[Any, ...]:
        """The rules' verdicts after the last executed step, in the order of ``names``."""
        return tuple(self.last_verdicts.get(n) for n in names)

    def still_blocked(self) -> set[int]:
        """Actions the shield rejected earlier in the episode while their rules' verdicts and
        propositions read the same now as then: the same proposal would be rejected again
        for the same reason (Eq. 3's A \\ {sigma}, kept while its reason holds)."""
        return {
            b.action
            for b in self.blocked
            if self.last_label & b.aps == b.then and self.verdicts_of(b.rules) == b.verdicts
        }
