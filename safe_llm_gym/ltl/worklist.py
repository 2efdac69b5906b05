"""Breadth-first construction of an automaton whose states are keys (formulas, tuples).

Contents:

* :class:`Worklist` -- numbers keys in the order they are first seen and visits them in that
  order, checking the budget's state limit (:mod:`~safe_llm_gym.ltl.budget`) before each.

The tableau, the degeneralization, the products and the subset construction of the formal
core all build their automata this way: state ``i`` is the ``i``-th key seen, so the
numbering depends only on the order in which successors are asked for.

Example:
    >>> work = Worklist([0])
    >>> edges = [[work.id((q + 1) % 3), work.id(q)] for q in work]
    >>> work.keys, edges
    ([0, 1, 2], [[1, 0], [2, 1], [0, 2]])
"""

from __future__ import annotations

from collections.abc import Hashable, Iterable, Iterator
from typing import Generic, TypeVar

from . import budget as _budget

__all__ = ["Worklist"]

K = TypeVar("K", bound=Hashable)


class Worklist(Generic[K]):
    """Keys numbered ``0, 1, ...`` in the order :meth:`id` first sees them.

    Iterating visits every key in number order, including the keys numbered during the
    iteration, and stops when no key is left to visit.

    :param start: the first keys (the initial states), numbered in order.
    :ivar ids: the number of each key.
    :ivar keys: the keys by number.
    """

    def __init__(self, start: Iterable[K] = ()) -> None:
        self.ids: dict[K, int] = {}
        self.keys: list[K] = []
        for key in start:
            self.id(key)

    def id(self, key: K) -> int:
        """The number of ``key``, the next free one if it is new."""
        found = self.ids.get(key)
        if found is None:
            found = self.ids[key] = len(self.keys)
            self.keys.append(key)
        return found

    def __len__(self) -> int:
        return len(self.keys)

    def __iter__(self) -> Iterator[K]:
        """Each key in number order, to the last one numbered.

        :raises BudgetExceeded: before visiting a key, when more keys are numbered than the
            current budget's ``max_states``.
        """
        budget = _budget.current()
        keys = self.keys
        i = 0
        while i < len(keys):
            budget.states(len(keys))
            yield keys[i]
            i += 1
