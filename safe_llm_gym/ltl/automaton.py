"""Büchi automata with guards over their own APs.

Contents:

* :class:`Automaton` -- a (generalized, transition- or state-based) Büchi automaton.
* :func:`sccs` -- strongly connected components of a successor relation (Tarjan, iterative).

Acceptance is generalized Büchi over ``n_acc`` sets ``0 .. n_acc-1``: a run is accepting iff
it takes, for every set, infinitely many edges marked with that set (``n_acc == 0``: every
infinite run accepts; HOA's ``Acceptance: 0 t``). A state-based automaton
(``state_based=True``) has the same marks on all outgoing edges of each state: the marks are
the state's.

Edges are ``(guard, dst, marks)`` triples: ``guard`` a letter bitset (see
:mod:`safe_llm_gym.ltl.guards`), ``marks`` a bitmask of acceptance sets.

Example:
    >>> from safe_llm_gym.ltl.guards import Alphabet
    >>> ab = Alphabet(1)
    >>> p = ab.literal(0)
    >>> # G F p: one state, edges reading p are accepting
    >>> a = Automaton(("p",), [[(p, 0, 1), (ab.full ^ p, 0, 0)]], (0,), n_acc=1)
    >>> a.accepts_lasso([], [{"p"}]), a.accepts_lasso([{"p"}], [set()])
    (True, False)
    >>> a.is_empty()
    False
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

from .guards import Alphabet

__all__ = ["Automaton", "Edge", "sccs"]

Edge = tuple[int, int, int]  # (guard, dst, marks)


def sccs(n: int, succ: Sequence[Iterable[int]]) -> list[list[int]]:
    """Strongly connected components of the graph ``0..n-1`` with successors ``succ``.

    Components are returned in reverse topological order (a component comes before every
    component that can reach it).
    """
    index = [-1] * n
    low = [0] * n
    on_stack = [False] * n
    stack: list[int] = []
    out: list[list[int]] = []
    counter = 0
    succ_lists = [list(s) for s in succ]
    for root in range(n):
        if index[root] != -1:
            continue
        work = [(root, 0)]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on_stack[root] = True
        while work:
            v, i = work[-1]
            children = succ_lists[v]
            if i < len(children):
                work[-1] = (v, i + 1)
                w = children[i]
                if index[w] == -1:
                    index[w] = low[w] = counter
                    counter += 1
                    stack.append(w)
                    on_stack[w] = True
                    work.append((w, 0))
                elif on_stack[w]:
                    low[v] = min(low[v], index[w])
            else:
                work.pop()
                if work:
                    u = work[-1][0]
                    low[u] = min(low[u], low[v])
                if low[v] == index[v]:
                    comp = []
                    while True:
                        w = stack.pop()
                        on_stack[w] = False
                        comp.append(w)
                        if w == v:
                            break
                    out.append(comp)
    return out


@dataclass
class Automaton:
    """A generalized Büchi automaton over the letters of ``aps``.

    :param aps: AP names; letter bit ``i`` is the value of ``aps[i]``.
    :param edges: ``edges[q]`` lists the ``(guard, dst, marks)`` edges leaving state ``q``.
    :param initial: the initial states.
    :param n_acc: number of acceptance sets (generalized Büchi ``Inf(0) & ... & Inf(n_acc-1)``).
    :param state_based: the marks are state marks (equal on all edges leaving a state).
    :param name: a description, printed as HOA ``name:``.
    :param state_names: optional names of the states (printed in HOA).
    """

    aps: tuple[str, ...]
    edges: list[list[Edge]]
    initial: tuple[int, ...]
    n_acc: int = 1
    state_based: bool = False
    name: str = ""
    state_names: list[str] | None = None
    state_marks: list[int] | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        self.aps = tuple(self.aps)
        self.initial = tuple(self.initial)
        self.alphabet = Alphabet(len(self.aps))
        n = len(self.edges)
        for q in self.initial:
            if not 0 <= q < n:
                raise ValueError(f"initial state {q} out of range 0..{n - 1}")
        full_marks = (1 << self.n_acc) - 1
        for q, out in enumerate(self.edges):
            for guard, dst, marks in out:
                if not 0 <= dst < n:
                    raise ValueError(f"edge {q} -> {dst}: destination out of range 0..{n - 1}")
                if marks & ~full_marks:
                    raise ValueError(f"edge {q} -> {dst}: marks {marks:b} beyond n_acc")
                if guard & ~self.alphabet.full:
                    raise ValueError(f"edge {q} -> {dst}: guard beyond the alphabet")

    # --- size ---------------------------------------------------------------------------
    @property
    def n_states(self) -> int:
        """Number of states."""
        return len(self.edges)

    @property
    def n_edges(self) -> int:
        """Number of edges (a guard per source, destination and marks)."""
        return sum(len(out) for out in self.edges)

    def marks_of_state(self, q: int) -> int:
        """The marks of state ``q`` of a state-based automaton (0 when it has no edge)."""
        if self.state_marks is not None:
            return self.state_marks[q]
        return self.edges[q][0][2] if self.edges[q] else 0

    # --- semantics ----------------------------------------------------------------------
    def letter(self, label: Iterable[str]) -> int:
        """The letter of a label (a set of AP names; names not in ``aps`` are ignored)."""
        names = set(label)
        return sum(1 << i for i, a in enumerate(self.aps) if a in names)

    def successors(self, q: int, letter: int) -> list[tuple[int, int]]:
        """``(dst, marks)`` of the edges of ``q`` that read ``letter``."""
        return [(d, m) for g, d, m in self.edges[q] if (g >> letter) & 1]

    def accepting_sccs(self) -> list[list[int]]:
        """The non-trivial SCCs whose internal edges carry every acceptance set."""
        comps = sccs(self.n_states, [[d for _, d, _ in out] for out in self.edges])
        full = (1 << self.n_acc) - 1
        out = []
        for comp in comps:
            members = set(comp)
            seen = 0
            internal = False
            for q in comp:
                for g, d, m in self.edges[q]:
                    if d in members and g:
                        internal = True
                        seen |= m
            if internal and seen == full:
                out.append(comp)
        return out

    def live_states(self) -> set[int]:
        """States from which some infinite accepting run starts (non-empty language)."""
        good: set[int] = set()
        for comp in self.accepting_sccs():
            good.update(comp)
        pred: list[list[int]] = [[] for _ in range(self.n_states)]
        for q, out in enumerate(self.edges):
            for g, d, _ in out:
                if g:
                    pred[d].append(q)
        stack = list(good)
        while stack:
            d = stack.pop()
            for q in pred[d]:
                if q not in good:
                    good.add(q)
                    stack.append(q)
        return good

    def is_empty(self) -> bool:
        """Whether the automaton accepts no word."""
        live = self.live_states()
        return not any(q in live for q in self.initial)

    def accepts_lasso(
        self, prefix: Sequence[Iterable[str]], cycle: Sequence[Iterable[str]]
    ) -> bool:
        """Whether the automaton accepts the infinite word ``prefix · cycle^ω``.

        Each position is a label: the set of APs true there.

        :raises ValueError: ``cycle`` is empty.
        """
        if not cycle:
            raise ValueError("a lasso needs a non-empty cycle")
        pre = [self.letter(x) for x in prefix]
        cyc = [self.letter(x) for x in cycle]
        n = len(cyc)
        # States reachable after the prefix.
        current = set(self.initial)
        for letter in pre:
            current = {d for q in current for d, _ in self.successors(q, letter)}
        # Product graph over (state, position in cycle).
        nodes: dict[tuple[int, int], int] = {}
        order: list[tuple[int, int]] = []
        succ: list[list[tuple[int, int]]] = []
        for q in sorted(current):
            nodes[(q, 0)] = len(order)
            order.append((q, 0))
            succ.append([])
        stack = list(order)
        while stack:
            q, i = stack.pop()
            src = nodes[(q, i)]
            for d, m in self.successors(q, cyc[i]):
                nxt = (d, (i + 1) % n)
                if nxt not in nodes:
                    nodes[nxt] = len(order)
                    order.append(nxt)
                    succ.append([])
                    stack.append(nxt)
                succ[src].append((nodes[nxt], m))
        full = (1 << self.n_acc) - 1
        for comp in sccs(len(order), [[d for d, _ in s] for s in succ]):
            members = set(comp)
            seen, internal = 0, False
            for v in comp:
                for d, m in succ[v]:
                    if d in members:
                        internal = True
                        seen |= m
            if internal and seen == full:
                return True
        return False

    def copy(self) -> Automaton:
        """A copy sharing nothing mutable with ``self``."""
        return Automaton(
            self.aps,
            [list(out) for out in self.edges],
            self.initial,
            self.n_acc,
            self.state_based,
            self.name,
            list(self.state_names) if self.state_names else None,
            list(self.state_marks) if self.state_marks else None,
        )

    # --- interchange --------------------------------------------------------------------
    def to_hoa(self) -> str:
        """The automaton in the Hanoi Omega-Automata format, version 1."""
        from .hoa import to_hoa

        return to_hoa(self)

    @staticmethod
    def from_hoa(text: str, source: str = "") -> Automaton:
        """Read one automaton in HOA v1 (Büchi or generalized Büchi, explicit labels)."""
        from .hoa import from_hoa

        return from_hoa(text, source)

    def to_dot(self) -> str:
        """The automaton in Graphviz DOT."""
        from .hoa import to_dot

        return to_dot(self)
