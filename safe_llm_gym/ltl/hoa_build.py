"""From one parsed HOA block to an :class:`~safe_llm_gym.ltl.automaton.Automaton`.

Contents:

* :class:`Header`, :class:`ParsedState`, :class:`ParsedEdge` -- what the parser of
  :mod:`~safe_llm_gym.ltl.hoa_parse` reads from one ``HOA: ... --END--`` block, before anything
  is checked against anything else (the header's items come in any order).
* :func:`build` -- check the block as a whole (state numbers in range, no state defined twice,
  labels consistent, AP numbers in range) and assemble the automaton.

Label expressions are kept as tuples until the APs are known: ``("t",)``, ``("f",)``,
``("ap", i, offset)``, ``("alias", name)``, ``("not", e)``, ``("and", e1, e2)``,
``("or", e1, e2)``.

Example:
    >>> from safe_llm_gym.ltl.hoa_lex import TokenStream
    >>> h = Header(n_states=1, starts=[(0, 0)], aps=["a"], acceptance=frozenset([0]), n_sets=1)
    >>> st = ParsedState(0, 0, None, None, None, [ParsedEdge(("ap", 0, 0), 0, 0, [0])])
    >>> a = build(h, [st], TokenStream("", "x.hoa"))
    >>> a.n_states, a.n_acc, a.edges
    (1, 1, [[(2, 0, 1)]])
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from .automaton import Automaton, Edge
from .guards import Alphabet
from .hoa_lex import TokenStream

__all__ = ["Expr", "Header", "ParsedEdge", "ParsedState", "build"]

Expr = tuple[Any, ...]
"""A label expression before the APs are known (see the module docstring)."""


@dataclass
class Header:
    """The header items of one automaton, as read (``acceptance``: ``"t"``, ``"f"`` or the sets
    of a conjunction of ``Inf``; ``starts``: ``(state, offset)`` pairs)."""

    version: str = "v1"
    n_states: int | None = None
    starts: list[tuple[int, int]] = field(default_factory=list)
    aps: list[str] | None = None
    aliases: dict[str, Expr] = field(default_factory=dict)
    n_sets: int = 0
    acceptance: str | frozenset[int] | None = None
    acc_name: list[str] = field(default_factory=list)
    name: str = ""
    tool: list[str] = field(default_factory=list)
    properties: set[str] = field(default_factory=set)


@dataclass
class ParsedEdge:
    """One edge as read: its label (None: implicit), destination and marks (None: none)."""

    label: Expr | None
    dst: int
    dst_offset: int
    marks: list[int] | None


@dataclass
class ParsedState:
    """One ``State:`` line and its edges, as read."""

    number: int
    offset: int
    label: Expr | None
    name: str | None
    marks: list[int] | None
    edges: list[ParsedEdge]


def build(h: Header, states: list[ParsedState], stream: TokenStream) -> Automaton:
    """The automaton of one parsed block.

    :param h: the block's header.
    :param states: its states, in the order read.
    :param stream: the tokens it was read from (for the locations of errors).
    :returns: the automaton; acceptance sets the condition does not use are dropped and the
        others renumbered in increasing order; ``state_based`` when no edge carries marks of
        its own and the header does not say ``trans-acc``.
    :raises HOASyntaxError: a state number out of range, a state defined twice, labels that do
        not fit together or an AP number out of range.
    """
    aps = h.aps or []
    ab = Alphabet(len(aps))
    n = _state_count(h, states, stream)
    by_number = _by_number(states, stream)
    bit, n_acc = _acceptance_bits(h.acceptance)

    def mask(sets: list[int] | None) -> int:
        m = 0
        for s in sets or ():
            m |= bit.get(s, 0)
        return m

    edge_marks_given = any(e.marks is not None for st in states for e in st.edges)
    state_based = not edge_marks_given and "trans-acc" not in h.properties
    edges: list[list[Edge]] = [[] for _ in range(n)]
    state_marks = [0] * n
    names: list[str] = [""] * n
    for q, st in by_number.items():
        smarks = mask(st.marks)
        state_marks[q] = smarks
        if st.name is not None:
            names[q] = st.name
        guards = _edge_guards(st, h.aliases, ab, stream)
        for g, e in zip(guards, st.edges, strict=True):
            edges[q].append((g, e.dst, smarks | mask(e.marks)))
    return Automaton(
        tuple(aps),
        edges,
        tuple(dict.fromkeys(q for q, _ in h.starts)),  # repeated Start: lines once
        n_acc=n_acc,
        state_based=state_based,
        name=h.name,
        state_names=names if any(names) else None,
        state_marks=state_marks if state_based else None,
    )


def _state_count(h: Header, states: list[ParsedState], stream: TokenStream) -> int:
    """The header's number of states (every number used checked against it), else one past
    the largest number used."""
    if h.n_states is None:
        used = [q for q, _ in h.starts] + [st.number for st in states]
        used += [e.dst for st in states for e in st.edges]
        return max(used) + 1 if used else 0
    n = h.n_states
    where = "'States: " + str(n) + "' declares " + (f"states 0..{n - 1}" if n else "no states")
    for q, off in h.starts:
        if q >= n:
            raise stream.error_at(off, f"initial state {q} out of range: {where}")
    for st in states:
        if st.number >= n:
            raise stream.error_at(st.offset, f"state {st.number} out of range: {where}")
        for e in st.edges:
            if e.dst >= n:
                raise stream.error_at(e.dst_offset, f"destination {e.dst} out of range: {where}")
    return n


def _by_number(states: list[ParsedState], stream: TokenStream) -> dict[int, ParsedState]:
    """The states by number; a number defined twice is an error."""
    by_number: dict[int, ParsedState] = {}
    for st in states:
        if st.number in by_number:
            line, col = stream.where(by_number[st.number].offset)
            raise stream.error_at(
                st.offset,
                f"state {st.number} is defined twice (first at line {line}, column {col})",
            )
        by_number[st.number] = st
    return by_number


def _acceptance_bits(acc: str | frozenset[int] | None) -> tuple[dict[int, int], int]:
    """The mark bit of each set the condition uses (in increasing order), and their number."""
    if isinstance(acc, frozenset):
        order = sorted(acc)
        return {s: 1 << i for i, s in enumerate(order)}, len(order)
    return {}, 0 if acc == "t" else 1  # "f": one set no edge belongs to -- nothing accepts


def _edge_guards(
    st: ParsedState, aliases: dict[str, Expr], ab: Alphabet, stream: TokenStream
) -> list[int]:
    """The guard of each edge of ``st``: its state label, its edges' labels, or (no label at
    all) the implicit labels, edge ``i`` reading letter ``i``."""
    q = st.number
    labelled = [e.label is not None for e in st.edges]
    if st.label is not None:
        if any(labelled):
            bad = st.edges[labelled.index(True)]
            raise stream.error_at(
                bad.dst_offset, f"state {q} has a state label, so its edges must not have labels"
            )
        return [_guard(st.label, aliases, ab, stream)] * len(st.edges)
    if all(labelled):
        return [_guard(e.label, aliases, ab, stream) for e in st.edges]  # type: ignore[arg-type]
    if any(labelled):
        bad = st.edges[labelled.index(False)]
        raise stream.error_at(
            bad.dst_offset,
            f"edge of state {q} without a label: when one edge of a state has a label, "
            "all must (write '[t]' for 'always')",
        )
    if len(st.edges) != ab.size:
        raise stream.error_at(
            st.offset,
            f"state {q} has {len(st.edges)} unlabelled edges: implicit labels need "
            f"exactly {ab.size} (2**{ab.k} for {ab.k} APs); label the edges "
            "('[0&!1] 2') or list one destination per letter",
        )
    return [1 << i for i in range(ab.size)]


def _guard(e: Expr, aliases: dict[str, Expr], ab: Alphabet, stream: TokenStream) -> int:
    """The letters a label expression holds on."""
    kind = e[0]
    if kind == "t":
        return ab.full
    if kind == "f":
        return 0
    if kind == "ap":
        if e[1] >= ab.k:
            raise stream.error_at(
                e[2],
                f"atomic proposition {e[1]} out of range: 'AP:' declares {ab.k} "
                f"(numbers 0..{ab.k - 1})" if ab.k else
                f"atomic proposition {e[1]} out of range: no 'AP:' header declares any",
            )
        return ab.literal(e[1])
    if kind == "alias":
        return _guard(aliases[e[1]], aliases, ab, stream)
    if kind == "not":
        return ab.full ^ _guard(e[1], aliases, ab, stream)
    if kind == "and":
        return _guard(e[1], aliases, ab, stream) & _guard(e[2], aliases, ab, stream)
    return _guard(e[1], aliases, ab, stream) | _guard(e[2], aliases, ab, stream)
