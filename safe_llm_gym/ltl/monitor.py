"""Deterministic, minimal three-valued (LTL3) monitors.

Contents:

* :class:`Verdict` -- ``UNDECIDED``, ``SATISFIED``, ``VIOLATED``.
* :class:`Monitor` -- a Moore machine over the letters of a formula's APs whose output is the
  LTL3 verdict of the prefix read so far (Bauer, Leucker, Schallhart 2011).
* :func:`build_monitor` -- the minimal monitor of a formula.
* :func:`violation_monitor` -- the deterministic automaton of the prefixes that can still be
  extended into a model of the formula (acceptance ``t``, no sink), as ``ltl2tgba -M -D``.

Construction: translate φ and ¬φ into generalized Büchi automata, keep their states with a
non-empty language, determinise both by the subset construction in one product, label each
product state VIOLATED (no φ-state left), SATISFIED (no ¬φ-state left) or UNDECIDED, and
minimise the Moore machine by partition refinement. All of it runs symbolically on guards
(letter bitsets), so the letters are enumerated only to fill the numpy table.

Example:
    >>> m = build_monitor("G(request -> F grant) & G !crash")
    >>> m.aps
    ('crash', 'grant', 'request')
    >>> s = m.step_label(m.initial, {"request"})
    >>> m.verdict(s).name, m.verdict(m.step_label(s, {"crash"})).name
    ('UNDECIDED', 'VIOLATED')
    >>> import numpy as np
    >>> states = np.zeros(4, dtype=np.int32) + m.initial
    >>> m.verdicts[m.step_batch(states, np.array([0, 1, 2, 4]))].tolist()
    [0, 2, 0, 0]
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from enum import IntEnum
from typing import Any

import numpy as np
import numpy.typing as npt

from . import budget as _budget
from .automaton import Automaton, Edge
from .formula import Formula, Not
from .guards import Alphabet
from .parser import parse
from .translate import translate
from .worklist import Worklist

__all__ = ["Verdict", "Monitor", "build_monitor", "violation_monitor", "FULL_TABLE_MAX_APS"]

FULL_TABLE_MAX_APS = 16
"""Up to this many APs a monitor holds its full ``n_states × 2**k`` numpy table; above, rows
are filled lazily, letter by letter, from the symbolic transitions."""


class Verdict(IntEnum):
    """The LTL3 verdict of a finite prefix."""

    UNDECIDED = 0
    """Some continuations satisfy the rule and some violate it."""
    SATISFIED = 1
    """Every continuation satisfies the rule (a good prefix)."""
    VIOLATED = 2
    """No continuation satisfies the rule (a bad prefix)."""

    def __str__(self) -> str:
        return self.name


_Symbolic = list[list[tuple[int, int]]]  # per state: (guard, dst), guards partition the letters


def _guard_letters(guard: int, size: int) -> npt.NDArray[np.intp]:
    raw = guard.to_bytes(max(1, (size + 7) // 8), "little")
    bits = np.unpackbits(np.frombuffer(raw, dtype=np.uint8), bitorder="little")[:size]
    return np.flatnonzero(bits)


def _atoms(guards: Iterable[int], full: int) -> list[int]:
    """The coarsest partition of the letters that every guard is a union of."""
    atoms = [full]
    for g in set(guards):
        if g == full or g == 0:
            continue
        nxt = []
        for a in atoms:
            inside = a & g
            if inside and inside != a:
                nxt.append(inside)
                nxt.append(a & ~g)
            else:
                nxt.append(a)
        atoms = nxt
    return atoms


def _subset_product(
    auts: Sequence[Automaton], output: Callable[[tuple[frozenset[int], ...]], int]
) -> tuple[_Symbolic, list[int]]:
    """Subset construction of several automata at once, restricted to live states."""
    alphabet = Alphabet(len(auts[0].aps))
    lives = [a.live_states() for a in auts]
    start = tuple(
        frozenset(q for q in a.initial if q in live) for a, live in zip(auts, lives, strict=True)
    )
    work = Worklist([start])
    trans: _Symbolic = []
    budget = _budget.current()
    for subsets in work:
        edges_of = [
            [(g, d) for q in sub for g, d, _ in a.edges[q] if d in live]
            for a, sub, live in zip(auts, subsets, lives, strict=False)
        ]
        atoms = _atoms((g for es in edges_of for g, _ in es), alphabet.full)
        out: dict[int, int] = {}
        for atom in atoms:
            dst = work.id(tuple(frozenset(d for g, d in es if g & atom) for es in edges_of))
            out[dst] = out.get(dst, 0) | atom
        budget.keep(len(out), alphabet.size)
        trans.append([(g, d) for d, g in out.items()])
    return trans, [output(s) for s in work.keys]


def _minimise(
    trans: _Symbolic, outputs: list[int], initial: int
) -> tuple[_Symbolic, list[int], int]:
    """Minimal Moore machine equivalent to a complete deterministic one (partition refinement)."""
    n = len(trans)
    cls = list(outputs)
    count = len(set(cls))
    budget = _budget.current()
    while True:
        budget.tick()
        sigs: dict[tuple[Any, ...], int] = {}
        new = [0] * n
        for q in range(n):
            by_class: dict[int, int] = {}
            for g, d in trans[q]:
                by_class[cls[d]] = by_class.get(cls[d], 0) | g
            key = (cls[q], tuple(sorted(by_class.items())))
            new[q] = sigs.setdefault(key, len(sigs))
        if len(sigs) == count:
            cls = new
            break
        cls, count = new, len(sigs)
    # Renumber classes in BFS order from the initial state, for stable, readable output.
    order: dict[int, int] = {cls[initial]: 0}
    rep: dict[int, int] = {cls[initial]: initial}
    queue = [initial]
    while queue:
        q = queue.pop(0)
        for _, d in sorted(trans[q], key=lambda e: e[1]):
            c = cls[d]
            if c not in order:
                order[c] = len(order)
                rep[c] = d
                queue.append(d)
    min_trans: _Symbolic = [[] for _ in order]
    min_out = [0] * len(order)
    for c, q in rep.items():
        merged: dict[int, int] = {}
        for g, d in trans[q]:
            merged[order[cls[d]]] = merged.get(order[cls[d]], 0) | g
        min_trans[order[c]] = sorted(((g, d) for d, g in merged.items()), key=lambda e: e[1])
        min_out[order[c]] = outputs[q]
    return min_trans, min_out, 0


class Monitor:
    """A deterministic LTL3 monitor: integer states, a transition table, a verdict per state.

    Build one with :func:`build_monitor`. States are ``0 .. n_states-1``; letters are
    integers whose bit ``i`` is the value of ``aps[i]``.

    :ivar formula: the monitored formula.
    :ivar aps: the formula's APs, sorted.
    :ivar initial: the initial state.
    :ivar n_states: number of states.
    :ivar verdicts: ``np.int8`` array, the :class:`Verdict` of each state.
    :ivar table: ``np.int32`` array ``(n_states, 2**len(aps))`` of successors, or ``None`` when
        the formula has more than :data:`FULL_TABLE_MAX_APS` APs (rows are then computed
        lazily by :meth:`step`).
    :ivar transitions: per state, ``(guard, dst)`` pairs whose guards partition the letters.
    """

    def __init__(
        self,
        formula: Formula,
        aps: tuple[str, ...],
        transitions: _Symbolic,
        verdicts: Sequence[int],
        initial: int = 0,
    ) -> None:
        self.formula = formula
        self.aps = aps
        self.transitions = transitions
        self.initial = initial
        self.n_states = len(transitions)
        self.verdicts = np.asarray(verdicts, dtype=np.int8)
        self._bits = tuple((a, 1 << i) for i, a in enumerate(aps))
        self._index = {a: i for i, a in enumerate(aps)}
        size = 1 << len(aps)
        self.table: npt.NDArray[np.int32] | None = None
        self._rows: list[list[int]] | None = None
        self._lazy: dict[tuple[int, int], int] = {}
        if len(aps) <= FULL_TABLE_MAX_APS:
            table = np.zeros((self.n_states, size), dtype=np.int32)
            for q, out in enumerate(transitions):
                for g, d in out:
                    table[q, _guard_letters(g, size)] = d
            self.table = table
            self._rows = table.tolist()
        self._verdict_list = [Verdict(int(v)) for v in self.verdicts]

    # --- stepping -------------------------------------------------------------------------
    def letter(self, label: Iterable[str]) -> int:
        """The letter of ``label`` (the set of APs true now); names not in ``aps`` are ignored."""
        if isinstance(label, str):
            raise TypeError(
                f"a label is a set of AP names, got the string {label!r}: write {{{label!r}}}"
            )
        if not isinstance(label, (set, frozenset, dict)):
            label = set(label)
        letter = 0
        for a, bit in self._bits:
            if a in label:
                letter |= bit
        return letter

    def step(self, state: int, letter: int) -> int:
        """The successor of ``state`` on ``letter``."""
        rows = self._rows
        if rows is not None:
            return rows[state][letter]
        key = (state, letter)
        found = self._lazy.get(key)
        if found is None:
            found = next(d for g, d in self.transitions[state] if (g >> letter) & 1)
            self._lazy[key] = found
        return found

    def step_label(self, state: int, label: Iterable[str]) -> int:
        """The successor of ``state`` on the letter of ``label``."""
        return self.step(state, self.letter(label))

    def run(self, labels: Iterable[Iterable[str]], state: int | None = None) -> int:
        """The state reached from ``state`` (default: initial) after reading ``labels``."""
        s = self.initial if state is None else state
        for label in labels:
            s = self.step(s, self.letter(label))
        return s

    def step_batch(
        self, states: npt.NDArray[np.integer[Any]], letters: npt.NDArray[np.integer[Any]]
    ) -> npt.NDArray[np.int32]:
        """Step many (state, letter) pairs at once (arrays of the same shape, or broadcastable).

        For vector envs: one state per sub-environment.
        """
        if self.table is not None:
            result: npt.NDArray[np.int32] = self.table[states, letters]
            return result
        s, le = np.broadcast_arrays(np.asarray(states), np.asarray(letters))
        out = np.empty(s.shape, dtype=np.int32)
        for idx in np.ndindex(s.shape):
            out[idx] = self.step(int(s[idx]), int(le[idx]))
        return out

    def verdict(self, state: int) -> Verdict:
        """The verdict of ``state``."""
        return self._verdict_list[state]

    def reachable_verdicts(self) -> frozenset[Verdict]:
        """The verdicts some prefix can reach (all states of a minimal monitor are reachable)."""
        return frozenset(self._verdict_list)

    # --- pickling ---------------------------------------------------------------------------
    def __getstate__(self) -> dict[str, Any]:
        return {
            "formula": self.formula,
            "aps": self.aps,
            "transitions": self.transitions,
            "verdicts": self.verdicts.tolist(),
            "initial": self.initial,
        }

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.__init__(  # type: ignore[misc]
            state["formula"], state["aps"], state["transitions"], state["verdicts"],
            state["initial"],
        )

    def to_automaton(self) -> Automaton:
        """The monitor as a deterministic automaton (for HOA/DOT); states named by verdict."""
        edges: list[list[Edge]] = [[(g, d, 0) for g, d in out] for out in self.transitions]
        names = [f"{q} {self._verdict_list[q].name}" for q in range(self.n_states)]
        return Automaton(self.aps, edges, (self.initial,), 0, False, str(self.formula), names)

    def __repr__(self) -> str:
        return f"Monitor({str(self.formula)!r}, n_states={self.n_states})"


def _aps_of(f: Formula) -> tuple[str, ...]:
    return tuple(sorted(f.aps))


def build_monitor(
    formula: Formula | str,
    *,
    max_states: int | None = None,
    timeout: float | None = None,
    max_bytes: int | None = None,
    compositional: bool = True,
) -> Monitor:
    """The minimal deterministic LTL3 monitor of ``formula`` (a :class:`Formula` or text).

    The limits are those of :func:`~safe_llm_gym.ltl.translate`, for the whole construction.
    With ``compositional`` (the default) a top-level conjunction whose conjuncts fall into
    groups over disjoint APs gets the product of the groups' monitors
    (:mod:`~safe_llm_gym.ltl.compose`; the same minimal monitor, without the automata of the
    whole formula); ``False`` always translates the whole formula.

    :raises LTLSyntaxError: the text does not parse.
    :raises ValueError: the formula has more APs than an automaton may have.
    :raises BudgetExceeded: (a ``ValueError``) the construction needs more than its budget.
    """
    f = parse(formula)
    with _budget.scope(f, max_states, timeout, max_bytes):
        if compositional:
            from .compose import components, product_monitor

            parts = components(f)
            if len(parts) > 1:
                return product_monitor(
                    f, [build_monitor(p, compositional=False) for p in parts]
                )
        aps = _aps_of(f)
        pos = translate(f, acceptance="generalized", aps=aps)
        neg = translate(Not(f), acceptance="generalized", aps=aps)
        return ltl3_monitor_of(f, pos, neg)


def ltl3_monitor_of(f: Formula, pos: Automaton, neg: Automaton) -> Monitor:
    """The minimal LTL3 monitor of ``f`` from automata of ``f`` and ``!f`` over ``f``'s APs."""

    def verdict(subsets: tuple[frozenset[int], ...]) -> int:
        if not subsets[0]:
            return int(Verdict.VIOLATED)
        if not subsets[1]:
            return int(Verdict.SATISFIED)
        return int(Verdict.UNDECIDED)

    trans, outputs = _subset_product([pos, neg], verdict)
    trans, outputs, init = _minimise(trans, outputs, 0)
    _check_table(len(trans), len(pos.aps))
    return Monitor(f, pos.aps, trans, outputs, init)


def _check_table(n_states: int, k: int) -> None:
    """Count the numpy table of a monitor (a row of ``2**k`` int32 per state) in the budget."""
    if k <= FULL_TABLE_MAX_APS:
        _budget.current().keep(32 * n_states, 1 << k)


def violation_monitor(
    formula: Formula | str,
    *,
    max_states: int | None = None,
    timeout: float | None = None,
    max_bytes: int | None = None,
) -> Automaton:
    """The minimal deterministic automaton of the prefixes that can still satisfy ``formula``.

    All states accept (acceptance ``t``); a letter with no edge leads to a violation. An
    unsatisfiable formula gives one state and no edge (the empty prefix is already bad).
    The limits are those of :func:`~safe_llm_gym.ltl.translate`.
    """
    f = parse(formula)
    with _budget.scope(f, max_states, timeout, max_bytes):
        return violation_monitor_of(f, translate(f, acceptance="generalized", aps=_aps_of(f)))


def violation_monitor_of(f: Formula, pos: Automaton) -> Automaton:
    """:func:`violation_monitor` of ``f`` from an automaton ``pos`` of ``f``."""
    aps = pos.aps
    trans, outputs = _subset_product([pos], lambda s: 0 if s[0] else 1)
    trans, outputs, init = _minimise(trans, outputs, 0)
    keep = [q for q in range(len(trans)) if outputs[q] == 0]
    if not keep:
        return Automaton(aps, [[]], (0,), 0, False, str(f), ["0"])
    renum = {q: i for i, q in enumerate(keep)}
    edges: list[list[Edge]] = [
        [(g, renum[d], 0) for g, d in trans[q] if d in renum] for q in keep
    ]
    return Automaton(aps, edges, (renum[init],), 0, False, str(f))
