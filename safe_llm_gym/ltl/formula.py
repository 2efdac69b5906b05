"""LTL formulas: an immutable, hash-consed abstract syntax tree.

Contents:

* :class:`Formula` -- one node; equal formulas are the same object (``is``), so equality and
  hashing are O(1) and formulas can be dictionary keys and set members.
* Constructors :func:`ap`, :func:`Not`, :func:`And`, :func:`Or`, :func:`Xor`, :func:`Implies`,
  :func:`Equiv`, :func:`X`, :func:`F`, :func:`G`, :func:`U`, :func:`R`, :func:`W`, :func:`M`
  and the constants :data:`TRUE`, :data:`FALSE`.

The constructors apply Spot's *trivial identities* only (flattening and sorting of ``&`` and
``|``, ``!!a = a``, ``F F a = F a``, ``G G a = G a``, ``X true = true``, ``a U false = false``,
...), which are idempotent, so ``parse(str(f)) == f`` always holds. Heavier rewriting (negation
normal form and simplification) lives in :mod:`safe_llm_gym.ltl.simplify`.

Example:
    >>> a, b = ap("a"), ap("b")
    >>> f = G(Implies(a, F(b)))
    >>> str(f)
    'G(a -> Fb)'
    >>> f is G(Implies(ap("a"), F(ap("b"))))
    True
    >>> sorted(f.aps)
    ['a', 'b']
    >>> str(F(F(a))), str(And(a, TRUE, b, a)), str(Or(a, Not(a)))
    ('Fa', 'a & b', '1')
"""

from __future__ import annotations

import re
import threading
from collections.abc import Iterable, Iterator
from typing import Any, ClassVar

__all__ = [
    "Formula",
    "TRUE",
    "FALSE",
    "ap",
    "Not",
    "And",
    "Or",
    "Xor",
    "Implies",
    "Equiv",
    "X",
    "F",
    "G",
    "U",
    "R",
    "W",
    "M",
    "UNARY_TEMPORAL",
    "BINARY_TEMPORAL",
]

UNARY_TEMPORAL = ("X", "F", "G")
BINARY_TEMPORAL = ("U", "R", "W", "M")
_BOOLEAN_BINARY = ("xor", "implies", "equiv")

# An AP name printed bare must read back as that AP: Spot's lexer forbids a leading F, G or X
# (unless a digit follows) and the words reserved for constants and operators.
_BARE_AP = re.compile(r"(?:[a-zA-EH-WYZ_.][a-zA-Z0-9_.]*|[FGX][0-9][a-zA-Z0-9_.]*)\Z")
_RESERVED = {"true", "false", "xor", "U", "R", "V", "W", "M"}


class Formula:
    """An LTL formula node. Build formulas with the module's constructors, never directly.

    :ivar kind: one of ``"tt"``, ``"ff"``, ``"ap"``, ``"not"``, ``"and"``, ``"or"``, ``"xor"``,
        ``"implies"``, ``"equiv"``, ``"X"``, ``"F"``, ``"G"``, ``"U"``, ``"R"``, ``"W"``,
        ``"M"``.
    :ivar children: the operands (empty for constants and APs; sorted for ``and``/``or``).
    :ivar name: the AP name for ``kind == "ap"``, else ``""``.
    """

    __slots__ = ("kind", "children", "name", "_hash", "_text", "_aps", "_size", "__weakref__")

    _table: ClassVar[dict[tuple[Any, ...], Formula]] = {}
    _lock: ClassVar[threading.Lock] = threading.Lock()

    kind: str
    children: tuple[Formula, ...]
    name: str
    _hash: int
    _text: str | None
    _aps: frozenset[str] | None
    _size: int

    def __new__(cls, kind: str, children: tuple[Formula, ...] = (), name: str = "") -> Formula:
        key = (kind, tuple(id(c) for c in children), name)
        node = cls._table.get(key)
        if node is not None:
            return node
        with cls._lock:
            node = cls._table.get(key)
            if node is None:
                node = object.__new__(cls)
                object.__setattr__(node, "kind", kind)
                object.__setattr__(node, "children", children)
                object.__setattr__(node, "name", name)
                object.__setattr__(node, "_hash", hash(key))
                object.__setattr__(node, "_text", None)
                object.__setattr__(node, "_aps", None)
                object.__setattr__(node, "_size", 1 + sum(c._size for c in children))
                cls._table[key] = node
        return node

    # Children are interned forever, so ids in the key stay valid.

    def __setattr__(self, key: str, value: object) -> None:
        raise AttributeError("Formula objects are immutable")

    def __hash__(self) -> int:
        return self._hash

    def __eq__(self, other: object) -> bool:
        return self is other

    def __reduce__(self) -> tuple[Any, ...]:
        return (_rebuild, (self.kind, self.children, self.name))

    def __copy__(self) -> Formula:
        return self

    def __deepcopy__(self, memo: dict[int, Any]) -> Formula:
        return self

    # --- inspection -------------------------------------------------------------------
    @property
    def aps(self) -> frozenset[str]:
        """The atomic propositions occurring in the formula."""
        if self._aps is None:
            if self.kind == "ap":
                found: frozenset[str] = frozenset((self.name,))
            else:
                found = frozenset().union(*(c.aps for c in self.children))
            object.__setattr__(self, "_aps", found)
            return found
        return self._aps

    @property
    def size(self) -> int:
        """Number of nodes of the formula seen as a tree."""
        return int(self._size)

    def subformulas(self) -> Iterator[Formula]:
        """Yield every distinct subformula once, children before parents."""
        seen: set[int] = set()
        stack: list[tuple[Formula, bool]] = [(self, False)]
        while stack:
            node, expanded = stack.pop()
            if id(node) in seen:
                continue
            if expanded:
                seen.add(id(node))
                yield node
            else:
                stack.append((node, True))
                stack.extend((c, False) for c in reversed(node.children))

    @property
    def is_boolean(self) -> bool:
        """True when no temporal operator occurs in the formula."""
        return all(n.kind not in UNARY_TEMPORAL + BINARY_TEMPORAL for n in self.subformulas())

    # --- operators --------------------------------------------------------------------
    def __and__(self, other: Formula) -> Formula:
        return And(self, other)

    def __or__(self, other: Formula) -> Formula:
        return Or(self, other)

    def __invert__(self) -> Formula:
        return Not(self)

    def __xor__(self, other: Formula) -> Formula:
        return Xor(self, other)

    def __repr__(self) -> str:
        return f"parse({str(self)!r})"

    def __str__(self) -> str:
        text = self._text
        if text is None:
            text = _to_text(self)
            object.__setattr__(self, "_text", text)
        return text


def _rebuild(kind: str, children: tuple[Formula, ...], name: str) -> Formula:
    return Formula(kind, children, name)


# --- printing --------------------------------------------------------------------------

_SYMBOL = {"and": " & ", "or": " | ", "xor": " xor ", "implies": " -> ", "equiv": " <-> "}


def _ap_text(name: str) -> str:
    if _BARE_AP.match(name) and name.lower() not in ("true", "false") and name not in _RESERVED:
        return name
    escaped = name.replace("\\", "\\\\").replace('"', '\\"')
    return f'"{escaped}"'


def _atomic(f: Formula) -> bool:
    return f.kind in ("tt", "ff", "ap", "not") or f.kind in UNARY_TEMPORAL


def _to_text(f: Formula) -> str:
    k = f.kind
    if k == "tt":
        return "1"
    if k == "ff":
        return "0"
    if k == "ap":
        return _ap_text(f.name)
    if k == "not" or k in UNARY_TEMPORAL:
        (c,) = f.children
        op = "!" if k == "not" else k
        inner = str(c)
        if _atomic(c):
            # "X" followed by a bare AP would glue into one identifier: Xa is the AP? No:
            # Spot's lexer never starts an AP with X/F/G unless a digit follows, and then
            # the AP is quoted by _ap_text, so gluing is safe.
            return op + inner
        return f"{op}({inner})"
    parts = []
    for c in f.children:
        text = str(c)
        parts.append(text if _atomic(c) else f"({text})")
    if k in BINARY_TEMPORAL:
        return f"{parts[0]} {k} {parts[1]}"
    return _SYMBOL[k].join(parts)


# --- constructors ----------------------------------------------------------------------

TRUE = Formula("tt")
FALSE = Formula("ff")


def ap(name: str) -> Formula:
    """The atomic proposition ``name`` (any non-empty string)."""
    if not isinstance(name, str) or not name:
        raise ValueError(f"an AP name must be a non-empty string, got {name!r}")
    return Formula("ap", (), name)


def _order(f: Formula) -> tuple[int, str]:
    return (0 if f.kind == "ap" else 1 if f.kind == "not" else 2, str(f))


def Not(f: Formula) -> Formula:
    """Negation, with ``!true = false``, ``!false = true``, ``!!a = a``."""
    if f is TRUE:
        return FALSE
    if f is FALSE:
        return TRUE
    if f.kind == "not":
        return f.children[0]
    return Formula("not", (f,))


def _nary(kind: str, operands: Iterable[Formula]) -> Formula:
    unit, zero = (TRUE, FALSE) if kind == "and" else (FALSE, TRUE)
    flat: dict[Formula, None] = {}
    for f in operands:
        if f.kind == kind:
            for c in f.children:
                flat[c] = None
        elif f is zero:
            return zero
        elif f is not unit:
            flat[f] = None
    for f in flat:
        if f.kind == "not" and f.children[0] in flat:
            return zero
    if not flat:
        return unit
    if len(flat) == 1:
        return next(iter(flat))
    return Formula(kind, tuple(sorted(flat, key=_order)))


def And(*operands: Formula) -> Formula:
    """Conjunction (n-ary, flattened, duplicates removed, operands sorted)."""
    return _nary("and", operands)


def Or(*operands: Formula) -> Formula:
    """Disjunction (n-ary, flattened, duplicates removed, operands sorted)."""
    return _nary("or", operands)


def _parity(kind: str, a: Formula, b: Formula, unit: Formula) -> Formula:
    """``a xor b`` (``unit=FALSE``) or its dual ``a <-> b`` (``unit=TRUE``): ``unit`` is
    neutral, the other constant negates, and an operand with itself gives ``unit``."""
    if a is b:
        return unit
    if a is unit:
        return b
    if b is unit:
        return a
    if a is TRUE or a is FALSE:
        return Not(b)
    if b is TRUE or b is FALSE:
        return Not(a)
    return Formula(kind, tuple(sorted((a, b), key=_order)))


def Xor(a: Formula, b: Formula) -> Formula:
    """Exclusive or."""
    return _parity("xor", a, b, FALSE)


def Implies(a: Formula, b: Formula) -> Formula:
    """Implication ``a -> b``."""
    if a is TRUE:
        return b
    if a is FALSE or b is TRUE or a is b:
        return TRUE
    if b is FALSE:
        return Not(a)
    return Formula("implies", (a, b))


def Equiv(a: Formula, b: Formula) -> Formula:
    """Equivalence ``a <-> b``."""
    return _parity("equiv", a, b, TRUE)


def X(f: Formula) -> Formula:
    """Next: ``X true = true``, ``X false = false``."""
    if f is TRUE or f is FALSE:
        return f
    return Formula("X", (f,))


def _eventually_or_always(kind: str, dual: str, f: Formula) -> Formula:
    """``F f`` (``kind="F"``, ``dual="G"``) or ``G f`` (swapped): constants fold, the operator
    is idempotent and absorbs a ``dual kind`` nested inside it."""
    if f is TRUE or f is FALSE or f.kind == kind:
        return f
    if f.kind == dual and f.children[0].kind == kind:
        return f
    return Formula(kind, (f,))


def F(f: Formula) -> Formula:
    """Eventually: ``F F a = F a``, ``F G F a = G F a``, constants fold."""
    return _eventually_or_always("F", "G", f)


def G(f: Formula) -> Formula:
    """Always: ``G G a = G a``, ``G F G a = F G a``, constants fold."""
    return _eventually_or_always("G", "F", f)


def _until_or_release(kind: str, a: Formula, b: Formula, stop: Formula) -> Formula:
    """``a U b`` (``stop=FALSE``) or its dual ``a R b`` (``stop=TRUE``): ``b`` when it is a
    constant, when ``a`` is ``stop`` or ``a`` is ``b``; ``F b`` or ``G b`` when ``a`` is the
    other constant."""
    if b is TRUE or b is FALSE or a is stop or a is b:
        return b
    if a is TRUE or a is FALSE:  # the constant that is not ``stop``
        return F(b) if kind == "U" else G(b)
    return Formula(kind, (a, b))


# U, R, W and M below are one-line wrappers by design, so each operator keeps its own name,
# signature and docstring; the duplicate finder pairs (U, R) with (W, M) for that shape.
def U(a: Formula, b: Formula) -> Formula:
    """Strong until ``a U b``."""
    return _until_or_release("U", a, b, FALSE)


def R(a: Formula, b: Formula) -> Formula:
    """Release ``a R b`` (= ``!(!a U !b)``)."""
    return _until_or_release("R", a, b, TRUE)


def _weak_or_strong(kind: str, a: Formula, b: Formula, done: Formula) -> Formula:
    """``a W b`` (``done=TRUE``) or its dual ``a M b`` (``done=FALSE``): ``b`` when ``b`` is
    ``done``, ``a`` the other constant or ``a`` is ``b``; ``done`` when ``a`` is; ``G a`` or
    ``F a`` when ``b`` is the other constant."""
    other = FALSE if done is TRUE else TRUE
    if b is done or a is other or a is b:
        return b
    if a is done:
        return done
    if b is other:
        return G(a) if kind == "W" else F(a)
    return Formula(kind, (a, b))


def W(a: Formula, b: Formula) -> Formula:
    """Weak until ``a W b`` (= ``(a U b) | G a``)."""
    return _weak_or_strong("W", a, b, TRUE)


def M(a: Formula, b: Formula) -> Formula:
    """Strong release ``a M b`` (= ``b U (a & b)``)."""
    return _weak_or_strong("M", a, b, FALSE)
