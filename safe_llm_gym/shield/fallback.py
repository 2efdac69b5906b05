"""Fallbacks: how the ``replace`` (and ``mask``) shield picks a safe action for an unsafe one.

Contents:

* :class:`Fallback` -- the protocol: ``fallback(proposed, safe_mask, shield) -> action | None``.
* :class:`RankedAction` -- an ``int`` action that also carries the policy's ranking of the
  alternatives (best first); it is a valid ``Discrete`` action anywhere.
* :class:`RankedOrRandomFallback` -- the default: the safe action the policy ranked next, else
  a seeded uniformly random safe action (for non-discrete spaces: rejection sampling).
* :class:`FirstSafeFallback` -- the lowest-index safe action (deterministic).
* :class:`SeededFallback` -- the base of fallbacks that draw candidates from a seeded
  generator (``seed``, ``n_samples``, ``rng``).

Example:
    >>> import numpy as np
    >>> a = RankedAction.from_scores([0.1, 0.7, 0.2])
    >>> int(a), a.ranking
    (1, (1, 2, 0))
    >>> fb = RankedOrRandomFallback(seed=0)
    >>> fb(a, np.array([True, False, False]), None)
    0
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any, ClassVar, Protocol, runtime_checkable

import numpy as np
import numpy.typing as npt

__all__ = [
    "Fallback",
    "FirstSafeFallback",
    "RankedAction",
    "RankedOrRandomFallback",
    "SeededFallback",
]


@runtime_checkable
class Fallback(Protocol):
    """Picks the action to execute instead of an unsafe ``proposed`` one.

    Called with the proposed action, the boolean safe mask over a ``Discrete`` action space
    (``None`` for other spaces) and the :class:`~safe_llm_gym.shield.ShieldWrapper` (whose
    ``is_safe(action)`` vets candidates and whose ``action_space`` can be sampled). Returns a
    safe action, or ``None`` when it finds none (the wrapper then applies ``on_deadlock``).
    A fallback may define ``seed(seed: int | None)``; the wrapper calls it on ``reset(seed=)``.
    """

    def __call__(self, proposed: Any, safe: npt.NDArray[np.bool_] | None, shield: Any) -> Any: ...


class RankedAction(int):
    """A discrete action together with the policy's ranking of all actions (best first).

    :param action: the chosen action (the ``int`` value).
    :param ranking: candidate actions, best first (``action`` need not be first).

    Example:
        >>> a = RankedAction(2, [2, 0, 1])
        >>> a == 2, a.ranking
        (True, (2, 0, 1))
    """

    ranking: tuple[int, ...]

    def __new__(cls, action: int, ranking: Iterable[int] = ()) -> RankedAction:
        obj = super().__new__(cls, int(action))
        obj.ranking = tuple(int(x) for x in ranking)
        return obj

    @classmethod
    def from_scores(cls, scores: Sequence[float] | npt.NDArray[Any]) -> RankedAction:
        """The best-scoring action, ranked by descending score (ties: lower index first)."""
        arr = np.asarray(scores, dtype=np.float64).ravel()
        if arr.size == 0:
            raise ValueError("from_scores needs at least one score")
        order = np.argsort(-arr, kind="stable")
        return cls(int(order[0]), order.tolist())

    def __reduce__(self) -> tuple[Any, ...]:
        return (RankedAction, (int(self), self.ranking))

    def __repr__(self) -> str:
        return f"RankedAction({int(self)}, ranking={list(self.ranking)})"


class SeededFallback:
    """Base of the fallbacks that try candidates drawn from their own seeded generator.

    :param seed: seed of the generator (re-seeded by the shield's ``reset(seed=)``).
    :param n_samples: how many candidates to try before giving up (at least
        :attr:`min_samples`).
    :raises ValueError: ``n_samples`` is not an int >= :attr:`min_samples`.

    Example:
        >>> SeededFallback(seed=1, n_samples=8).n_samples
        8
    """

    min_samples: ClassVar[int] = 1
    """The fewest candidates a subclass can work with."""

    def __init__(self, seed: int | None = None, n_samples: int = 64) -> None:
        if not isinstance(n_samples, int) or n_samples < self.min_samples:
            raise ValueError(
                f"n_samples must be an int >= {self.min_samples}, got {n_samples!r}"
            )
        self.n_samples = n_samples
        self.rng = np.random.default_rng(seed)

    def seed(self, seed: int | None) -> None:
        """Re-seed the generator."""
        self.rng = np.random.default_rng(seed)


class RankedOrRandomFallback(SeededFallback):
    """Default fallback: next-ranked safe action, else a seeded random safe action.

    :param seed: seed of the fallback's own generator (re-seeded by ``reset(seed=)``).
    :param n_samples: for non-discrete spaces, how many samples to try before giving up.
    """

    def __call__(self, proposed: Any, safe: npt.NDArray[np.bool_] | None, shield: Any) -> Any:
        if safe is not None:
            for a in getattr(proposed, "ranking", ()):
                if 0 <= a < len(safe) and safe[a]:
                    return int(a)
            candidates = np.flatnonzero(safe)
            if candidates.size == 0:
                return None
            return int(candidates[self.rng.integers(candidates.size)])
        space = shield.action_space
        for _ in range(self.n_samples):
            low, high = getattr(space, "low", None), getattr(space, "high", None)
            if low is not None and high is not None and np.all(np.isfinite([low, high])):
                cand = self.rng.uniform(low, high).astype(space.dtype)
            else:
                cand = space.sample()
            if shield.is_safe(cand):
                return cand
        return None


class FirstSafeFallback:
    """The lowest-index safe action (``Discrete`` spaces only); deterministic.

    Example:
        >>> import numpy as np
        >>> FirstSafeFallback()(0, np.array([False, False, True]), None)
        2
    """

    def __call__(self, proposed: Any, safe: npt.NDArray[np.bool_] | None, shield: Any) -> Any:
        if safe is None:
            raise TypeError("FirstSafeFallback needs a Discrete action space")
        idx = np.flatnonzero(safe)
        return int(idx[0]) if idx.size else None
