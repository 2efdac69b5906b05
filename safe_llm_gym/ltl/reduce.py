"""Language-preserving reductions of Büchi automata.

Contents:

* :func:`prune` -- drop unreachable states and states with an empty language.
* :func:`direct_simulation`, :func:`reduce_simulation` -- the direct simulation preorder
  (Etessami–Holzmann, Somenzi–Bloem) and the quotient by it, with edges to strictly simulated
  states pruned.
* :func:`reverse_simulation`, :func:`reduce_reverse_simulation` -- the same with the reverse
  (backward) simulation.
* :func:`reduce_iterated` -- both, alternated until neither helps.
* :func:`simplify_acceptance` -- drop acceptance sets implied by others.
* :func:`scc_index`, :func:`sum_guards` -- helpers the translator shares.

Every reduction keeps a state-based automaton state-based and works under the current budget
(:mod:`~safe_llm_gym.ltl.budget`).

Example:
    >>> from safe_llm_gym.ltl.guards import Alphabet
    >>> ab = Alphabet(1)
    >>> # "p forever", unrolled over two states that simulate each other
    >>> a = Automaton(("p",), [[(ab.literal(0), 1, 1)], [(ab.literal(0), 0, 1)]], (0,))
    >>> reduce_iterated(a).n_states
    1
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from . import budget as _budget
from .automaton import Automaton, Edge, sccs

__all__ = [
    "direct_simulation", "prune", "reduce_iterated", "reduce_reverse_simulation",
    "reduce_simulation", "reverse_simulation", "scc_index", "simplify_acceptance", "sum_guards",
]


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


def scc_index(aut: Automaton) -> tuple[list[list[int]], list[int]]:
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
    comps, comp_of = scc_index(aut)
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
