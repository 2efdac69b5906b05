"""Degeneralization: a generalized Büchi automaton to a state-based Büchi automaton.

Contents:

* :func:`degeneralize` -- an equivalent state-based Büchi automaton (one acceptance set, on
  states), built with an SCC-aware level counter and Spot's level cache.

Example:
    >>> from safe_llm_gym.ltl.translate import tgba
    >>> gen = tgba("G F a & G F b")
    >>> gen.n_acc, gen.state_based
    (2, False)
    >>> b = degeneralize(gen)
    >>> b.n_acc, b.state_based
    (1, True)
    >>> b.accepts_lasso([], [{"a"}, {"b"}]), b.accepts_lasso([], [{"a"}])
    (True, False)
"""

from __future__ import annotations

from collections.abc import Sequence

from .automaton import Automaton, Edge
from .reduce import scc_index
from .worklist import Worklist

__all__ = ["degeneralize"]


def degeneralize(aut: Automaton, order: Sequence[int] | None = None) -> Automaton:
    """An equivalent state-based Büchi automaton (one acceptance set on states).

    A level counter per state records which acceptance set the run waits for next. Only the
    states of accepting SCCs get levels, and only for the sets that are not on every edge of
    their SCC; a state reached from another SCC starts at the level the entering edge's marks
    give, or at the level it already has (Spot's level cache). A state is accepting when its
    level has passed every set its SCC counts.

    :param aut: a (generalized, transition-based) Büchi automaton.
    :param order: the order in which the sets are waited for (default ``0, 1, ...``).
    :returns: the automaton, with states named ``"<name> [level]"`` when ``aut``'s states are
        named.
    :raises BudgetExceeded: it needs more states than the current budget.
    """
    comps, comp_of = scc_index(aut)
    levels = _Levels(aut, comp_of, _counted_sets(aut, comps, order))
    todo = levels.todo
    work: Worklist[tuple[int, int]] = Worklist((q, levels.enter(q, 0)) for q in aut.initial)
    edges: list[list[Edge]] = []
    for q, level in work:
        sets = todo[comp_of[q]]
        by_dst: dict[int, int] = {}
        for g, d, m in aut.edges[q]:
            if sets is not None and comp_of[d] == comp_of[q]:
                start = 0 if level >= len(sets) else level
                dst = work.id((d, _advance(sets, start, m)))
            else:
                dst = work.id((d, levels.enter(d, m)))
            by_dst[dst] = by_dst.get(dst, 0) | g
        accepting = int(sets is not None and level >= len(sets))
        edges.append([(g, d, accepting) for d, g in by_dst.items()])
    names = None
    if aut.state_names:
        names = [
            aut.state_names[q] + (f" [{level}]" if (todo[comp_of[q]] or []) else "")
            for q, level in work.keys
        ]
    init = tuple(work.ids[(q, levels.enter(q, 0))] for q in aut.initial)
    return Automaton(aut.aps, edges, init, 1, True, aut.name, names)


def _counted_sets(
    aut: Automaton, comps: list[list[int]], order: Sequence[int] | None
) -> list[list[int] | None]:
    """Per SCC, the acceptance sets its level counter waits for, in ``order``: the sets not on
    every internal edge; None for an SCC that is not accepting."""
    full = (1 << aut.n_acc) - 1
    todo: list[list[int] | None] = []
    for comp in comps:
        members = set(comp)
        seen, every, internal = 0, full, False
        for q in comp:
            for _, d, m in aut.edges[q]:
                if d in members:
                    internal = True
                    seen |= m
                    every &= m
        if internal and seen == full:
            todo.append([j for j in (order or range(aut.n_acc)) if not every >> j & 1])
        else:
            todo.append(None)
    return todo


def _advance(sets: list[int], start: int, m: int) -> int:
    """The level after an edge with marks ``m``, from level ``start``."""
    lv = start
    while lv < len(sets) and m >> sets[lv] & 1:
        lv += 1
    return lv


class _Levels:
    """The level a state gets when a run enters its SCC (Spot's level cache)."""

    def __init__(self, aut: Automaton, comp_of: list[int], todo: list[list[int] | None]) -> None:
        self.comp_of = comp_of
        self.todo = todo
        self.cache: dict[int, int] = {}
        # States that an internal edge carrying every counted set enters: their accepting copy
        # exists anyway, so entering the SCC there adds no state.
        self.full_entry: set[int] = set()
        for q, out in enumerate(aut.edges):
            sets_q = todo[comp_of[q]]
            if sets_q is None:
                continue
            need = sum(1 << j for j in sets_q)
            for _, d, m in out:
                if comp_of[d] == comp_of[q] and m & need == need:
                    self.full_entry.add(d)

    def enter(self, d: int, m: int) -> int:
        """The level of ``d`` entered from another SCC by an edge with marks ``m``."""
        sets = self.todo[self.comp_of[d]]
        if sets is None:
            return 0
        if d in self.cache:
            return self.cache[d]
        lv = len(sets) if d in self.full_entry else _advance(sets, 0, m)
        self.cache[d] = lv
        return lv
