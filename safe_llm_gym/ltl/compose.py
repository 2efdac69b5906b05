"""Top-level conjunctions taken apart where that is exact: over disjoint APs.

A rule ``φ1 & φ2`` whose conjuncts share no AP is the conjunction of two independent
conditions: a continuation of a prefix satisfies it iff its projection on the APs of
``φ1`` satisfies ``φ1`` and its projection on those of ``φ2`` satisfies ``φ2``, and the two
projections can be chosen freely. So the LTL3 verdict of the conjunction is a function of
the parts' verdicts (VIOLATED if one part is, SATISFIED if all are, else UNDECIDED), and the
monitor is the product of the parts' monitors, built on the fly over its reachable states and
then minimised. The automata of the whole formula (exponential in its number of
eventualities) are never built: ``G(a0 -> F b0) & ... & G(a9 -> F b9)`` takes ten two-AP
monitors of one state each.

Contents:

* :func:`components` -- the top-level conjuncts grouped by shared APs.
* :func:`connected_groups` -- any items grouped by shared APs (what ``components`` uses).
* :func:`lift` -- a guard over some APs as a guard over a larger alphabet.
* :func:`product_monitor` -- the monitor of a conjunction from its components' monitors.

A part whose monitor is constant drops out of the product: a one-state SATISFIED monitor
(a valid part) changes nothing, a one-state UNDECIDED one (``G F p``: no prefix decides it)
only keeps the product from ever saying SATISFIED, a one-state VIOLATED one (an
unsatisfiable part) makes the whole monitor one VIOLATED state.

Example:
    >>> from safe_llm_gym.ltl import build_monitor, parse
    >>> [str(c) for c in components(parse("G(a -> F b) & G !c & (c U d)"))]
    ['G!c & (c U d)', 'G(a -> Fb)']
    >>> m = build_monitor(" & ".join(f"G(a{i} -> F b{i})" for i in range(10)))
    >>> m.n_states, m.verdict(m.initial).name, len(m.aps)
    (1, 'UNDECIDED', 20)
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterable, Sequence
from typing import TypeVar

from . import budget as _budget
from .formula import And, Formula
from .guards import Alphabet, cubes
from .monitor import Monitor, Verdict, _check_table, _minimise, _Symbolic
from .worklist import Worklist

__all__ = ["components", "connected_groups", "lift", "product_monitor"]

T = TypeVar("T")


def connected_groups(items: Sequence[T], aps_of: Callable[[T], Iterable[str]]) -> list[list[T]]:
    """``items`` grouped into the connected components of "shares an AP" (order kept).

    Example:
        >>> connected_groups(["ab", "c", "bd", "e"], lambda s: s)
        [['ab', 'bd'], ['c'], ['e']]
    """
    parent = list(range(len(items)))

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    owner: dict[str, int] = {}
    for i, item in enumerate(items):
        for name in sorted(aps_of(item)):
            if name in owner:
                parent[find(i)] = find(owner[name])
            else:
                owner[name] = i
    groups: dict[int, list[T]] = {}
    for i, item in enumerate(items):
        groups.setdefault(find(i), []).append(item)
    return list(groups.values())


def components(f: Formula) -> list[Formula]:
    """The top-level conjuncts of ``f`` grouped into the conjunctions of those sharing APs.

    The groups have pairwise disjoint APs and their conjunction is ``f``; a formula that is
    not a conjunction, or whose conjuncts are all connected, is one group (``[f]``).
    """
    if f.kind != "and":
        return [f]
    groups = connected_groups(f.children, lambda part: part.aps)
    if len(groups) == 1:
        return [f]
    return [And(*g) for g in groups]


def lift(guard: int, aps: Sequence[str], index: dict[str, int], alphabet: Alphabet) -> int:
    """``guard`` over ``aps`` as a guard over ``alphabet`` (AP ``a`` at bit ``index[a]``)."""
    k = len(aps)
    out = 0
    for pos, neg in cubes(guard, k):
        cube = alphabet.full
        for i, name in enumerate(aps):
            if pos >> i & 1:
                cube &= alphabet.literal(index[name])
            elif neg >> i & 1:
                cube &= alphabet.negated(index[name])
        out |= cube
    return out


def _combine(verdicts: Sequence[int], capped: bool) -> int:
    if any(v == Verdict.VIOLATED for v in verdicts):
        return int(Verdict.VIOLATED)
    if not capped and all(v == Verdict.SATISFIED for v in verdicts):
        return int(Verdict.SATISFIED)
    return int(Verdict.UNDECIDED)


def product_monitor(f: Formula, parts: Sequence[Monitor]) -> Monitor:
    """The minimal LTL3 monitor of ``f``, the conjunction of formulas over pairwise disjoint
    APs whose minimal monitors are ``parts``.

    :raises BudgetExceeded: the product needs more states or guard memory than the budget.
    """
    aps = tuple(sorted(f.aps))
    alphabet = Alphabet(len(aps))
    index = {a: i for i, a in enumerate(aps)}
    capped = False
    moving: list[Monitor] = []
    for m in parts:
        if m.n_states == 1:
            v = m.verdict(0)
            if v == Verdict.VIOLATED:
                return Monitor(f, aps, [[(alphabet.full, 0)]], [int(Verdict.VIOLATED)])
            capped = capped or v == Verdict.UNDECIDED
        else:
            moving.append(m)
    if not moving:
        verdict = Verdict.UNDECIDED if capped else Verdict.SATISFIED
        return Monitor(f, aps, [[(alphabet.full, 0)]], [int(verdict)])
    budget = _budget.current()
    lifted = [
        [[(lift(g, m.aps, index, alphabet), d) for g, d in m.transitions[q]]
         for q in range(m.n_states)]
        for m in moving
    ]
    budget.keep(sum(len(out) for rows in lifted for out in rows), alphabet.size)
    sink: tuple[int, ...] = (-1,)  # every VIOLATED product state: VIOLATED is absorbing
    start = tuple(m.initial for m in moving)
    work: Worklist[tuple[int, ...]] = Worklist()
    outputs: list[int] = []

    def state_id(key: tuple[int, ...]) -> int:
        verdict = int(Verdict.VIOLATED) if key == sink else _combine(
            [m.verdicts[q] for m, q in zip(moving, key, strict=True)], capped)
        if verdict == Verdict.VIOLATED:
            key = sink
        new = len(work)
        found = work.id(key)
        if found == new:  # a new state: its verdict is its output
            outputs.append(verdict)
        return found

    state_id(start)
    trans: _Symbolic = []
    for i, key in enumerate(work):
        if key == sink:
            trans.append([(alphabet.full, i)])
        else:
            rows = [lifted[j][q] for j, q in enumerate(key)]
            budget.memory(_count(rows), alphabet.size)
            out: dict[int, int] = {}
            for combo in itertools.product(*rows):
                guard = alphabet.full
                for g, _ in combo:
                    guard &= g
                dst = state_id(tuple(d for _, d in combo))
                out[dst] = out.get(dst, 0) | guard
            budget.keep(len(out), alphabet.size)
            trans.append([(g, d) for d, g in out.items()])
    trans, outputs, init = _minimise(trans, outputs, 0)
    _check_table(len(trans), len(aps))
    return Monitor(f, aps, trans, outputs, init)


def _count(rows: Sequence[Sequence[object]]) -> int:
    n = 1
    for r in rows:
        n *= len(r)
    return n
