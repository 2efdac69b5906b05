"""Translate LTL formulas into Büchi automata.

Contents:

* :func:`translate` -- formula to a state-based Büchi automaton (``acceptance="buchi"``) or
  a transition-based generalized Büchi automaton (``acceptance="generalized"``).
* :func:`tgba` -- the raw tableau automaton, before any reduction.

The construction is the tableau of Couvreur (FM'99), the one behind Spot's ``ltl2tgba``:
a state is an LTL formula in negation normal form (the obligations still to meet); its
edges come from expanding the formula into *now* (a guard over the APs) and *next* (a
formula) parts, e.g. ``a U b = b | (a & X(a U b))``. Every strong eventuality (``U``,
``F``, ``M``) that an edge postpones is a *promise*; the edge is in the acceptance set of
each eventuality it does not postpone, so a run is accepting iff no eventuality is
postponed forever. The automaton is then reduced (:mod:`~safe_llm_gym.ltl.reduce`): states
with an empty language are dropped, states are merged and edges pruned by direct simulation
(Etessami–Holzmann, Somenzi–Bloem), and for ``"buchi"`` the generalized acceptance is
degeneralized with an SCC-aware level counter (:mod:`~safe_llm_gym.ltl.degeneralize`) and
reduced again.

Example:
    >>> from safe_llm_gym.ltl.parser import parse
    >>> a = translate(parse("G F p"))
    >>> a.n_states, a.state_based
    (2, True)
    >>> a.accepts_lasso([], [{"p"}, set()]), a.accepts_lasso([{"p"}], [set()])
    (True, False)
    >>> translate(parse("a U b"), acceptance="generalized").n_states
    2
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal

from . import budget as _budget
from .automaton import Automaton, Edge
from .degeneralize import degeneralize
from .formula import TRUE, And, Formula
from .guards import Alphabet
from .parser import parse
from .reduce import prune, reduce_iterated, reduce_simulation, simplify_acceptance
from .simplify import simplify
from .worklist import Worklist

# The reductions and the degeneralization live in .reduce and .degeneralize; they stay
# importable from here, where they were first published.
__all__ = [
    "translate", "tgba", "reduce_simulation", "degeneralize", "prune", "simplify_acceptance",
]

_Term = tuple[int, Formula, frozenset[Formula]]  # (guard, next obligations, promises)
_NO_PROMISE: frozenset[Formula] = frozenset()


class _Expander:
    """Memoised expansion of NNF formulas into (guard, next, promises) terms."""

    def __init__(self, aps: Sequence[str]) -> None:
        self.index = {a: i for i, a in enumerate(aps)}
        self.alphabet = Alphabet(len(aps))
        self.memo: dict[Formula, list[_Term]] = {}
        self.budget = _budget.current()

    def expand(self, f: Formula) -> list[_Term]:
        found = self.memo.get(f)
        if found is None:
            found = _merge(self._expand(f))
            self.budget.keep(len(found), self.alphabet.size)
            self.memo[f] = found
        return found

    def _expand(self, f: Formula) -> list[_Term]:
        full = self.alphabet.full
        k = f.kind
        if k == "tt":
            return [(full, TRUE, _NO_PROMISE)]
        if k == "ff":
            return []
        if k == "ap":
            return [(self.alphabet.literal(self.index[f.name]), TRUE, _NO_PROMISE)]
        if k == "not":
            return [(self.alphabet.negated(self.index[f.children[0].name]), TRUE, _NO_PROMISE)]
        if k == "and":
            terms: list[_Term] = [(full, TRUE, _NO_PROMISE)]
            for c in f.children:
                self.budget.memory(len(terms) * len(self.expand(c)), self.alphabet.size)
                terms = _merge(
                    [
                        (g1 & g2, And(n1, n2), p1 | p2)
                        for g1, n1, p1 in terms
                        for g2, n2, p2 in self.expand(c)
                        if g1 & g2
                    ]
                )
                if not terms:
                    break
            return terms
        if k == "or":
            return [t for c in f.children for t in self.expand(c)]
        if k == "X":
            return [(full, f.children[0], _NO_PROMISE)]
        if k == "F":
            return self.expand(f.children[0]) + [(full, f, frozenset((f,)))]
        if k == "G":
            body = f.children[0]
            if body.kind == "F":
                # G F x: stay in G F x and promise it, instead of tracking F x & G F x
                # (an equivalent state); x holds infinitely often iff the promise is kept.
                x = body.children[0]
                return [(g, And(n, f), p) for g, n, p in self.expand(x)] + [
                    (full, f, frozenset((f,)))
                ]
            return [(g, And(n, f), p) for g, n, p in self.expand(body)]
        a, b = f.children
        if k == "U":
            promise = frozenset((f,))
            return self.expand(b) + [(g, And(n, f), p | promise) for g, n, p in self.expand(a)]
        if k == "W":
            return self.expand(b) + [(g, And(n, f), p) for g, n, p in self.expand(a)]
        if k == "R":
            return self.expand(And(a, b)) + [(g, And(n, f), p) for g, n, p in self.expand(b)]
        if k == "M":
            promise = frozenset((f,))
            return self.expand(And(a, b)) + [
                (g, And(n, f), p | promise) for g, n, p in self.expand(b)
            ]
        raise ValueError(f"translate expects a formula in negation normal form, got {f}")


def _merge(terms: list[_Term]) -> list[_Term]:
    """Merge terms with the same next state and promises; drop empty and dead terms."""
    acc: dict[tuple[Formula, frozenset[Formula]], int] = {}
    for g, n, p in terms:
        if g and n.kind != "ff":
            key = (n, p)
            acc[key] = acc.get(key, 0) | g
    return [(g, n, p) for (n, p), g in acc.items()]


def _conjuncts(f: Formula) -> frozenset[Formula]:
    if f is TRUE:
        return frozenset()
    return frozenset(f.children) if f.kind == "and" else frozenset((f,))


def _prune_dominated(terms: list[_Term]) -> list[_Term]:
    """Remove letters of a term that another term covers with fewer obligations and promises.

    Term ``(g1, n1, P1)`` dominates ``(g2, n2, P2)`` when the conjuncts of ``n1`` are a subset
    of those of ``n2`` and ``P1`` is a subset of ``P2``: on the letters of ``g1`` the second
    term is never needed.
    """
    if len(terms) < 2:
        return terms
    conj = [_conjuncts(n) for _, n, _ in terms]
    guards = [g for g, _, _ in terms]
    for i, (gi, _, pi) in enumerate(terms):
        for j, (_, _, pj) in enumerate(terms):
            if i != j and guards[j] & gi and conj[i] <= conj[j] and pi <= pj:
                guards[j] &= ~gi
    return [(guards[i], n, p) for i, (_, n, p) in enumerate(terms) if guards[i]]


def _alphabet_of(original: Formula, aps: Sequence[str] | None) -> tuple[str, ...]:
    if aps is None:
        return tuple(sorted(original.aps))
    names = tuple(aps)
    missing = original.aps - set(names)
    if missing:
        raise ValueError(
            f"aps must contain every AP of the formula; missing {sorted(missing)} from {names}"
        )
    if len(set(names)) != len(names):
        raise ValueError(f"aps must not repeat a name, got {names}")
    return names


def tgba(formula: Formula | str, aps: Sequence[str] | None = None) -> Automaton:
    """The tableau automaton of ``formula`` (transition-based generalized Büchi), unreduced.

    ``aps`` fixes the alphabet (default: the formula's APs, sorted). States are named by the
    formulas they stand for.
    """
    original = parse(formula)
    aps = _alphabet_of(original, aps)
    f = simplify(original)
    expander = _Expander(aps)
    work = Worklist([f])
    raw: list[list[_Term]] = []
    for state in work:
        terms = _prune_dominated(expander.expand(state))
        raw.append(terms)
        for _, n, _ in terms:
            work.id(n)
    ids = work.ids
    eventualities = sorted({e for terms in raw for _, _, p in terms for e in p}, key=str)
    bit = {e: 1 << j for j, e in enumerate(eventualities)}
    full_marks = (1 << len(eventualities)) - 1
    edges: list[list[Edge]] = []
    for terms in raw:
        merged: dict[tuple[int, int], int] = {}
        for g, n, p in terms:
            marks = full_marks & ~sum(bit[e] for e in p)
            key = (ids[n], marks)
            merged[key] = merged.get(key, 0) | g
        edges.append([(g, d, m) for (d, m), g in merged.items()])
    return Automaton(
        aps,
        edges,
        (0,),
        n_acc=len(eventualities),
        name=str(original),
        state_names=[str(s) for s in work.keys],
    )


def translate(
    formula: Formula | str,
    acceptance: Literal["buchi", "generalized"] = "buchi",
    aps: Sequence[str] | None = None,
    *,
    max_states: int | None = None,
    timeout: float | None = None,
    max_bytes: int | None = None,
) -> Automaton:
    """Translate ``formula`` into an equivalent Büchi automaton.

    :param formula: a :class:`Formula` or its text in Spot syntax.
    :param acceptance: ``"buchi"`` for a state-based Büchi automaton (what ``ltl2tgba -B``
        prints), ``"generalized"`` for a transition-based generalized Büchi automaton
        (usually smaller; what ``ltl2tgba`` prints).
    :param aps: the alphabet, in letter-bit order (default: the formula's APs, sorted); it
        must contain every AP of the formula.
    :param max_states: most states of any automaton built on the way (default
        :data:`~safe_llm_gym.ltl.budget.DEFAULT_MAX_STATES`; inside another job of the
        formal core, that job's budget).
    :param timeout: most seconds the translation may take (default
        :data:`~safe_llm_gym.ltl.budget.DEFAULT_TIMEOUT`).
    :param max_bytes: most bytes of guards in one list of edges (default
        :data:`~safe_llm_gym.ltl.budget.DEFAULT_MAX_BYTES`).
    :returns: an automaton over the formula's own APs (sorted), accepting exactly the infinite
        words that satisfy the formula. An unsatisfiable formula gives one state and no edge.

    :raises LTLSyntaxError: ``formula`` is text that does not parse.
    :raises ValueError: ``acceptance`` is not one of the two kinds, or the formula has more
        than :data:`~safe_llm_gym.ltl.guards.MAX_APS` APs.
    :raises BudgetExceeded: (a ``ValueError``) the translation needs more than its budget.
    """
    if acceptance not in ("buchi", "generalized"):
        raise ValueError(f"acceptance must be 'buchi' or 'generalized', got {acceptance!r}")
    f = parse(formula)
    with _budget.scope(f, max_states, timeout, max_bytes):
        return _translate(f, acceptance, aps)


def _translate(
    formula: Formula, acceptance: Literal["buchi", "generalized"], aps: Sequence[str] | None
) -> Automaton:
    aut = simplify_acceptance(reduce_iterated(prune(tgba(formula, aps))))
    if acceptance == "generalized":
        return aut
    # The order in which the levels wait for the sets matters; try a few and keep the best.
    # (On the 188 benchmark patterns both orders together save 11 states over one; all
    # permutations save one more at twice the time.)
    orders: list[tuple[int, ...]] = [tuple(range(aut.n_acc))]
    if aut.n_acc > 1:
        orders.append(tuple(reversed(orders[0])))
    best: Automaton | None = None
    for order in orders:
        candidate = reduce_iterated(prune(degeneralize(aut, order)))
        if best is None or (candidate.n_states, candidate.n_edges) < (best.n_states, best.n_edges):
            best = candidate
    assert best is not None
    return best
