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
postponed forever. The automaton is then reduced: states with an empty language are
dropped, states are merged and edges pruned by direct simulation (Etessami–Holzmann,
Somenzi–Bloem), and for ``"buchi"`` the generalized acceptance is degeneralized with an
SCC-aware level counter and reduced again.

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

from collections.abc import Iterable, Sequence
from typing import Literal

from . import budget as _budget
from .automaton import Automaton, Edge, sccs
from .formula import TRUE, And, Formula
from .guards import Alphabet
from .parser import parse
from .simplify import simplify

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
    budget = expander.budget
    ids: dict[Formula, int] = {f: 0}
    order: list[Formula] = [f]
    raw: list[list[_Term]] = []
    i = 0
    while i < len(order):
        budget.states(len(order))
        state = order[i]
        terms = _prune_dominated(expander.expand(state))
        raw.append(terms)
        for _, n, _ in terms:
            if n not in ids:
                ids[n] = len(order)
                order.append(n)
        i += 1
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
        state_names=[str(s) for s in order],
    )


# --- reductions --------------------------------------------------------------------------


def _renumber(aut: Automaton, keep: Sequence[int], initial: Sequence[int]) -> Automaton:
    """Restrict ``aut`` to the states ``keep`` reachable from ``initial``."""
    allowed = set(keep)
    reach: dict[int, int] = {}
    order: list[int] = []
    stack = [q for q in initial if q in allowed]
    for q in stack:
        if q not in reach:
            reach[q] = len(order)
            order.append(q)
    i = 0
    while i < len(order):
        q = order[i]
        for g, d, _ in aut.edges[q]:
            if g and d in allowed and d not in reach:
                reach[d] = len(order)
                order.append(d)
        i += 1
    edges = [
        [(g, reach[d], m) for g, d, m in aut.edges[q] if g and d in reach] for q in order
    ]
    names = [aut.state_names[q] for q in order] if aut.state_names else None
    init = tuple(dict.fromkeys(reach[q] for q in initial if q in reach))
    return Automaton(aut.aps, edges, init, aut.n_acc, aut.state_based, aut.name, names)


def prune(aut: Automaton) -> Automaton:
    """Drop unreachable states and states with an empty language.

    An automaton with an empty language becomes one state with no edge.
    """
    live = aut.live_states()
    out = _renumber(aut, sorted(live), aut.initial)
    if out.n_states == 0:
        return Automaton(aut.aps, [[]], (0,), aut.n_acc, aut.state_based, aut.name)
    return out


def _bits(x: int) -> list[int]:
    out = []
    while x:
        low = x & -x
        out.append(low.bit_length() - 1)
        x ^= low
    return out


def _refine(sim: list[int], moves: Sequence[Sequence[Edge]]) -> list[int]:
    """Greatest fixpoint of a simulation relation.

    ``moves[q]`` lists ``(guard, other, marks)`` (successors for direct simulation,
    predecessors for reverse simulation); ``r`` keeps simulating ``q`` while every move of
    ``q`` is matched letter by letter by moves of ``r`` with at least its marks towards states
    that simulate the other end. ``sim`` (bit ``r`` of ``sim[q]``) is refined in place.
    """
    n = len(sim)
    cache: dict[tuple[int, int, int], int] = {}
    budget = _budget.current()
    changed = True
    while changed:
        changed = False
        for q in range(n):
            budget.tick()
            s = sim[q]
            for r in _bits(s):
                if r == q:
                    continue
                for g, d, m in moves[q]:
                    sd = sim[d]
                    key = (r, m, sd)
                    cover = cache.get(key)
                    if cover is None:
                        cover = 0
                        for g2, d2, m2 in moves[r]:
                            if (sd >> d2) & 1 and not (m & ~m2):
                                cover |= g2
                        cache[key] = cover
                    if g & ~cover:
                        s &= ~(1 << r)
                        changed = True
                        break
            sim[q] = s
    return sim


def direct_simulation(aut: Automaton) -> list[int]:
    """The direct simulation preorder: bit ``r`` of ``result[q]`` iff ``r`` simulates ``q``.

    ``r`` simulates ``q`` when every edge ``q -(g, M)-> q'`` is matched, letter by letter, by
    edges ``r -(g', M')-> r'`` with ``M ⊆ M'`` and ``r'`` simulating ``q'``. Then the language
    of ``q`` is included in that of ``r``.
    """
    n = aut.n_states
    edges = aut.edges
    all_marks = {m for out in edges for _, _, m in out}
    # cov[r][m]: letters r can read on an edge whose marks include m (ignoring destinations).
    cov = [
        {m: sum_guards(g2 for g2, _, m2 in edges[r] if not m & ~m2) for m in all_marks}
        for r in range(n)
    ]
    sim = [0] * n
    budget = _budget.current()
    for q in range(n):
        budget.tick()
        for r in range(n):
            if all(not g & ~cov[r][m] for g, _, m in edges[q]):
                sim[q] |= 1 << r
    return _refine(sim, edges)


def sum_guards(guards: Iterable[int]) -> int:
    """The union of some guards."""
    out = 0
    for g in guards:
        out |= g
    return out


def reduce_simulation(aut: Automaton) -> Automaton:
    """Quotient by simulation equivalence, then prune edges to strictly simulated states.

    Preserves the language; keeps a state-based automaton state-based.
    """
    n = aut.n_states
    if n == 0:
        return aut
    sim = direct_simulation(aut)
    cls = [0] * n
    reps: list[int] = []
    for q in range(n):
        equiv = [r for r in _bits(sim[q]) if (sim[r] >> q) & 1]
        rep = min(equiv)
        if rep == q:
            cls[q] = len(reps)
            reps.append(q)
        else:
            cls[q] = cls[rep]
    below = [0] * len(reps)  # below[c] bit d: class d simulates class c
    for c, q in enumerate(reps):
        for r in _bits(sim[q]):
            below[c] |= 1 << cls[r]
    new_edges: list[list[Edge]] = []
    for q in reps:
        merged: dict[tuple[int, int], int] = {}
        for g, d, m in aut.edges[q]:
            key = (cls[d], m)
            merged[key] = merged.get(key, 0) | g
        items = list(merged.items())
        guards = [g for _, g in items]
        for i, ((d1, m1), _) in enumerate(items):
            for j, ((d2, m2), g2) in enumerate(items):
                if i != j and (below[d1] >> d2) & 1 and not (m1 & ~m2):
                    # edge j is at least as good as edge i on its letters
                    strictly = not ((below[d2] >> d1) & 1 and m1 == m2)
                    if strictly:
                        guards[i] &= ~g2
        new_edges.append([(guards[i], d, m) for i, ((d, m), _) in enumerate(items) if guards[i]])
    init_classes = list(dict.fromkeys(cls[q] for q in aut.initial))
    init = [
        c
        for c in init_classes
        if not any(c2 != c and (below[c] >> c2) & 1 for c2 in init_classes)
    ] or init_classes[:1]
    names = [aut.state_names[q] for q in reps] if aut.state_names else None
    out = Automaton(aut.aps, new_edges, tuple(init), aut.n_acc, aut.state_based, aut.name, names)
    return prune(out)


def reverse_simulation(aut: Automaton) -> list[int]:
    """The reverse (backward) simulation preorder: bit ``r`` of ``result[q]`` iff ``r``
    reverse-simulates ``q``.

    ``r`` reverse-simulates ``q`` when ``q`` initial implies ``r`` initial, (for a
    state-based automaton) ``q`` accepting implies ``r`` accepting, and every edge
    ``p -(g, M)-> q`` is matched, letter by letter, by edges ``p' -(g', M')-> r`` with
    ``M ⊆ M'`` and ``p'`` reverse-simulating ``p``.
    """
    n = aut.n_states
    pred: list[list[Edge]] = [[] for _ in range(n)]
    for p, out in enumerate(aut.edges):
        for g, d, m in out:
            pred[d].append((g, p, m))
    initial = set(aut.initial)
    incoming = [0] * n
    for q in range(n):
        for g, _, _ in pred[q]:
            incoming[q] |= g
    marks = [aut.marks_of_state(q) if aut.state_based else 0 for q in range(n)]
    sim = [0] * n
    budget = _budget.current()
    for q in range(n):
        budget.tick()
        for r in range(n):
            if (
                (q not in initial or r in initial)
                and not marks[q] & ~marks[r]
                and not incoming[q] & ~incoming[r]
            ):
                sim[q] |= 1 << r
    return _refine(sim, pred)


def reduce_reverse_simulation(aut: Automaton) -> Automaton:
    """Merge states that reverse-simulate each other (keeping every edge of every member)."""
    n = aut.n_states
    if n <= 1:
        return aut
    sim = reverse_simulation(aut)
    cls = [0] * n
    reps: list[int] = []
    for q in range(n):
        rep = min(r for r in _bits(sim[q]) if (sim[r] >> q) & 1)
        if rep == q:
            cls[q] = len(reps)
            reps.append(q)
        else:
            cls[q] = cls[rep]
    if len(reps) == n:
        return aut
    merged: list[dict[tuple[int, int], int]] = [{} for _ in reps]
    for q, out in enumerate(aut.edges):
        target = merged[cls[q]]
        for g, d, m in out:
            key = (cls[d], m)
            target[key] = target.get(key, 0) | g
    edges = [[(g, d, m) for (d, m), g in e.items()] for e in merged]
    names = [aut.state_names[q] for q in reps] if aut.state_names else None
    init = tuple(dict.fromkeys(cls[q] for q in aut.initial))
    return prune(Automaton(aut.aps, edges, init, aut.n_acc, aut.state_based, aut.name, names))


def reduce_iterated(aut: Automaton) -> Automaton:
    """Alternate direct and reverse simulation reductions until neither helps."""
    aut = reduce_simulation(aut)
    while True:
        smaller = reduce_simulation(reduce_reverse_simulation(aut))
        if (smaller.n_states, smaller.n_edges) >= (aut.n_states, aut.n_edges):
            return aut
        aut = smaller


def _scc_index(aut: Automaton) -> tuple[list[list[int]], list[int]]:
    """The SCCs of ``aut`` and, per state, the index of its SCC."""
    comps = sccs(aut.n_states, [[d for _, d, _ in out] for out in aut.edges])
    comp_of = [0] * aut.n_states
    for ci, comp in enumerate(comps):
        for q in comp:
            comp_of[q] = ci
    return comps, comp_of


def simplify_acceptance(aut: Automaton) -> Automaton:
    """Drop acceptance sets implied by others.

    If every edge marked with set ``i`` is also marked with ``j``, then visiting ``i``
    infinitely often visits ``j`` too, and ``j`` can go. Sets marked nowhere inside a
    cycle make the automaton empty and are kept (prune handles that).
    """
    k = aut.n_acc
    if k <= 1:
        return aut
    comps, comp_of = _scc_index(aut)
    # For each set, the internal edges (ids) that carry it.
    carriers: list[set[int]] = [set() for _ in range(k)]
    eid = 0
    for q, out in enumerate(aut.edges):
        for _, d, m in out:
            if comp_of[d] == comp_of[q]:
                for j in range(k):
                    if m >> j & 1:
                        carriers[j].add(eid)
            eid += 1
    keep = list(range(k))
    for j in range(k):
        for i in keep:
            if i != j and carriers[i] <= carriers[j] and (carriers[i] != carriers[j] or i < j):
                keep.remove(j)
                break
    if len(keep) == k:
        return aut
    edges = [
        [(g, d, sum(1 << n for n, j in enumerate(keep) if m >> j & 1)) for g, d, m in out]
        for out in aut.edges
    ]
    return Automaton(
        aut.aps, edges, aut.initial, len(keep), aut.state_based, aut.name, aut.state_names
    )


def degeneralize(aut: Automaton, order: Sequence[int] | None = None) -> Automaton:
    """An equivalent state-based Büchi automaton (one acceptance set on states).

    A level counter per state records which acceptance set the run waits for next. Only the
    states of accepting SCCs get levels, and only for the sets that are not on every edge of
    their SCC; a state reached from another SCC starts at the level the entering edge's marks
    give, or at the level it already has (Spot's level cache). ``order`` is the order in
    which the sets are waited for (default ``0, 1, ...``).
    """
    k = aut.n_acc
    comps, comp_of = _scc_index(aut)
    full = (1 << k) - 1
    # Per SCC: the sets to count (None: not an accepting SCC).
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
            todo.append([j for j in (order or range(k)) if not every >> j & 1])
        else:
            todo.append(None)
    ids: dict[tuple[int, int], int] = {}
    states: list[tuple[int, int]] = []
    cache: dict[int, int] = {}

    def advance(sets: list[int], start: int, m: int) -> int:
        lv = start
        while lv < len(sets) and m >> sets[lv] & 1:
            lv += 1
        return lv

    # States that an internal edge carrying every counted set enters: their accepting copy
    # exists anyway, so entering the SCC there adds no state.
    full_entry: set[int] = set()
    for q, out in enumerate(aut.edges):
        sets_q = todo[comp_of[q]]
        if sets_q is None:
            continue
        need = sum(1 << j for j in sets_q)
        for _, d, m in out:
            if comp_of[d] == comp_of[q] and m & need == need:
                full_entry.add(d)

    def enter(d: int, m: int) -> int:
        sets = todo[comp_of[d]]
        if sets is None:
            return 0
        if d in cache:
            return cache[d]
        lv = len(sets) if d in full_entry else advance(sets, 0, m)
        cache[d] = lv
        return lv

    def state_id(key: tuple[int, int]) -> int:
        if key not in ids:
            ids[key] = len(states)
            states.append(key)
        return ids[key]

    for q in aut.initial:
        state_id((q, enter(q, 0)))
    edges: list[list[Edge]] = []
    budget = _budget.current()
    i = 0
    while i < len(states):
        budget.states(len(states))
        q, level = states[i]
        sets = todo[comp_of[q]]
        by_dst: dict[int, int] = {}
        for g, d, m in aut.edges[q]:
            if sets is not None and comp_of[d] == comp_of[q]:
                start = 0 if level >= len(sets) else level
                dst = state_id((d, advance(sets, start, m)))
            else:
                dst = state_id((d, enter(d, m)))
            by_dst[dst] = by_dst.get(dst, 0) | g
        edges.append([(g, d, 0) for d, g in by_dst.items()])
        i += 1
    for idx, (q, level) in enumerate(states):
        sets = todo[comp_of[q]]
        if sets is not None and level >= len(sets):
            edges[idx] = [(g, d, 1) for g, d, _ in edges[idx]]
    names = None
    if aut.state_names:
        names = [
            aut.state_names[q] + (f" [{level}]" if (todo[comp_of[q]] or []) else "")
            for q, level in states
        ]
    init = tuple(ids[(q, enter(q, 0))] for q in aut.initial)
    return Automaton(aut.aps, edges, init, 1, True, aut.name, names)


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

    Args:
        formula: a :class:`Formula` or its text in Spot syntax.
        acceptance: ``"buchi"`` for a state-based Büchi automaton (what ``ltl2tgba -B``
            prints), ``"generalized"`` for a transition-based generalized Büchi automaton
            (usually smaller; what ``ltl2tgba`` prints).
        aps: the alphabet, in letter-bit order (default: the formula's APs, sorted); it
            must contain every AP of the formula.
        max_states: most states of any automaton built on the way (default
            :data:`~safe_llm_gym.ltl.budget.DEFAULT_MAX_STATES`; inside another job of the
            formal core, that job's budget).
        timeout: most seconds the translation may take (default
            :data:`~safe_llm_gym.ltl.budget.DEFAULT_TIMEOUT`).
        max_bytes: most bytes of guards in one list of edges (default
            :data:`~safe_llm_gym.ltl.budget.DEFAULT_MAX_BYTES`).

    Returns:
        An automaton over the formula's own APs (sorted), accepting exactly the infinite
        words that satisfy the formula. An unsatisfiable formula gives one state and no edge.

    Raises:
        LTLSyntaxError: ``formula`` is text that does not parse.
        ValueError: ``acceptance`` is not one of the two kinds, or the formula has more
            than :data:`~safe_llm_gym.ltl.guards.MAX_APS` APs.
        BudgetExceeded: (a ``ValueError``) the translation needs more than its budget.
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
