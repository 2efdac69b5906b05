"""The shield fallback for continuous force actions: the closest safe action.

Contents:

* :class:`ClosestSafeFallback` -- a :class:`~safe_llm_gym.shield.Fallback` for ``Box``
  action spaces: it tries candidates on rings of growing radius around the proposed action
  (nearest first) and, last, the env's braking action, returning the first one the shield
  accepts (``shield.is_safe``). Candidates the env's own geometric test rejects (its
  ``is_clear`` against the shield's current obstacles) are skipped without asking the
  monitors, which keeps the search cheap.

Example:
    >>> fb = ClosestSafeFallback(seed=0)
    >>> fb.n_samples
    48
"""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

from safe_llm_gym.envs.pointmaze.env import candidate_actions

__all__ = ["ClosestSafeFallback"]


class ClosestSafeFallback:
    """Replace an unsafe continuous action by the nearest safe one.

    :param seed: seed of the candidate directions (re-seeded by the shield's ``reset``).
    :param n_samples: candidates tried before the braking action.
    """

    # These lines (the n_samples check, the seeded generator, seed()) repeat those of
    # shield.fallback.RankedOrRandomFallback on purpose (a deliberate duplicate): inheriting
    # them would make this a RankedOrRandomFallback, which it is not (it searches rings around
    # the proposed force and never samples the action space), and its bound differs (4, the
    # fewest candidates per ring that candidate_actions draws).
    def __init__(self, seed: int | None = None, n_samples: int = 48) -> None:
        if not isinstance(n_samples, int) or n_samples < 4:
            raise ValueError(f"n_samples must be an int >= 4, got {n_samples!r}")
        self.n_samples = n_samples
        self.rng = np.random.default_rng(seed)

    def seed(self, seed: int | None) -> None:
        """Re-seed the candidate generator."""
        self.rng = np.random.default_rng(seed)

    def __call__(self, proposed: Any, safe: npt.NDArray[np.bool_] | None, shield: Any) -> Any:
        if safe is not None:
            raise TypeError("ClosestSafeFallback is for continuous (Box) action spaces")
        base = shield.unwrapped
        a = np.clip(np.asarray(proposed, dtype=np.float64).reshape(-1), -1.0, 1.0)
        extra = [base.brake_action()] if hasattr(base, "brake_action") else []
        prefilter = getattr(base, "is_clear", None)
        avoid = shield.obstacles() if prefilter is not None else frozenset()
        for cand in candidate_actions(a, self.rng, self.n_samples, extra=extra):
            action = cand.astype(np.float32)
            if prefilter is not None and not prefilter(action, avoid):
                continue
            if shield.is_safe(action):
                return action
        return None
