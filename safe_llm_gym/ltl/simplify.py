"""Negation normal form and language-preserving simplification of LTL formulas.

Contents:

* :func:`nnf` -- push negations down to the APs; removes ``xor``, ``->`` and ``<->``.
* :func:`simplify` -- :func:`nnf` followed by Spot-style basic rewritings that make
  automata smaller, e.g. ``F a | F b = F(a | b)``, ``G a & G b = G(a & b)``,
  ``X a & X b = X(a & b)``, ``F X a = X F a``, ``F(a U b) = F b``, ``G(a R b) = G b``,
  ``G F a | G F b = G F(a | b)``, ``F G a & F G b = F G(a & b)``.

Both return formulas equivalent to their input (same infinite words).

Example:
    >>> from safe_llm_gym.ltl.parser import parse
    >>> str(nnf(parse("!(a U b)")))
    '!a R !b'
    >>> str(simplify(parse("F a | F b | X c & X d")))
    'F(a | b) | X(c & d)'
    >>> str(simplify(parse("!G F p")))
    'FG!p'
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache

from .formula import (
    FALSE,
    TRUE,
    And,
    F,
    Formula,
    G,
    M,
    Not,
    Or,
    R,
    U,
    W,
    X,
)

__all__ = ["nnf", "simplify", "is_eventual", "is_universal", "MAX_NNF_SIZE"]

MAX_NNF_SIZE = 20_000
"""Largest negation normal form (nodes, as a tree) :func:`nnf` builds. Each ``xor`` or
``<->`` doubles its operands, so a chain of them grows exponentially; the check runs before
the node is built."""


@lru_cache(maxsize=65536)
def _nnf(f: Formula, neg: bool) -> Formula:
    k = f.kind
    c = f.children
    if k == "tt":
        return FALSE if neg else TRUE
    if k == "ff":
        return TRUE if neg else FALSE
    if k == "ap":
        return Not(f) if neg else f
    if k == "not":
        return _nnf(c[0], not neg)
    if k == "and":
        parts = [_nnf(x, neg) for x in c]
        return Or(*parts) if neg else And(*parts)
    if k == "or":
        parts = [_nnf(x, neg) for x in c]
        return And(*parts) if neg else Or(*parts)
    if k == "implies":  # a -> b  ==  !a | b
        if neg:
            return And(_nnf(c[0], False), _nnf(c[1], True))
        return Or(_nnf(c[0], True), _nnf(c[1], False))
    if k in ("xor", "equiv"):
        same = (k == "equiv") != neg  # the two sides must agree
        a, na, b, nb = _nnf(c[0], False), _nnf(c[0], True), _nnf(c[1], False), _nnf(c[1], True)
        size = a.size + na.size + b.size + nb.size + 3
        if size > MAX_NNF_SIZE:
            from .budget import BudgetExceeded

            text = str(f)
            raise BudgetExceeded(
                "max_nnf_size", MAX_NNF_SIZE, text if len(text) <= 80 else text[:77] + "...",
                f"needs a negation normal form of more than {MAX_NNF_SIZE} nodes (each 'xor' "
                "and '<->' doubles its operands)", "",
                "raise safe_llm_gym.ltl.simplify.MAX_NNF_SIZE",
            )
        if same:
            return Or(And(a, b), And(na, nb))
        return Or(And(a, nb), And(na, b))
    if k == "X":
        return X(_nnf(c[0], neg))
    if k == "F":
        return G(_nnf(c[0], True)) if neg else F(_nnf(c[0], False))
    if k == "G":
        return F(_nnf(c[0], True)) if neg else G(_nnf(c[0], False))
    a, b = _nnf(c[0], neg), _nnf(c[1], neg)
    if k == "U":
        return R(a, b) if neg else U(a, b)
    if k == "R":
        return U(a, b) if neg else R(a, b)
    if k == "W":  # !(a W b) == !a M !b
        return M(a, b) if neg else W(a, b)
    if k == "M":  # !(a M b) == !a W !b
        return W(a, b) if neg else M(a, b)
    raise AssertionError(f"unknown formula kind {k!r}")


def nnf(f: Formula) -> Formula:
    """Negation normal form: ``!`` only in front of APs; no ``xor``, ``->``, ``<->``."""
    return _nnf(f, False)


def _is_gf(f: Formula) -> bool:
    return f.kind == "G" and f.children[0].kind == "F"


def _is_fg(f: Formula) -> bool:
    return f.kind == "F" and f.children[0].kind == "G"


@dataclass(frozen=True)
class _Side:
    """One side of the F/G duality: the rewriting rules of one side are those of the other
    with ``F``/``G``, ``U``/``R``, ``M``/``W``, ``&``/``|`` and eventual/universal swapped."""

    op: str  # "F": op(f) is F f
    dual_op: str  # "G"
    make: Callable[[Formula], Formula]  # F
    dual_make: Callable[[Formula], Formula]  # G
    until: str  # "U": F(a U b) = F b
    weak: str  # "M": F(a M b) = F(a & b)
    join: str  # "and": F(a & s) = F a & s
    join_make: Callable[..., Formula]  # And
    meet: str  # "or": F(a | F b) = F(a | b)
    meet_make: Callable[..., Formula]  # Or
    pure: Callable[[Formula], bool]  # is_eventual: F e = e
    dual_pure: Callable[[Formula], bool]  # is_universal


def _absorbs(f: Formula, side: _Side) -> bool:
    """Whether ``side.op f`` is syntactically equivalent to ``f`` (the rules of
    :func:`is_eventual`, dualised for :func:`is_universal`)."""
    k = f.kind
    if k in ("tt", "ff") or k == side.op:
        return True
    if k == "X" or k == side.dual_op:
        return side.pure(f.children[0])
    if k in ("and", "or") or k == side.weak:
        return all(side.pure(c) for c in f.children)
    if k == side.until:
        return side.pure(f.children[1])
    return False


@lru_cache(maxsize=65536)
def is_eventual(f: Formula) -> bool:
    """Syntactically a pure eventuality: ``f`` is equivalent to ``F f``."""
    return _absorbs(f, _EVENTUAL)


@lru_cache(maxsize=65536)
def is_universal(f: Formula) -> bool:
    """Syntactically purely universal: ``f`` is equivalent to ``G f``."""
    return _absorbs(f, _UNIVERSAL)


_EVENTUAL = _Side("F", "G", F, G, "U", "M", "and", And, "or", Or, is_eventual, is_universal)
_UNIVERSAL = _Side("G", "F", G, F, "R", "W", "or", Or, "and", And, is_universal, is_eventual)
_SIDE = {"F": _EVENTUAL, "G": _UNIVERSAL}
_UNTIL_SIDE = {"U": _EVENTUAL, "R": _UNIVERSAL}
_BINARY: dict[str, Callable[[Formula, Formula], Formula]] = {"U": U, "R": R, "W": W, "M": M}


def _suspendable(f: Formula) -> bool:
    return is_eventual(f) and is_universal(f)


def _strip_x(f: Formula) -> Formula:
    while f.kind == "X":
        f = f.children[0]
    return f


def _simp_nested(x: Formula, side: _Side) -> Formula | None:
    """Rewrite ``G F x`` (``side`` is G's) or ``F G x`` (F's), ``x`` simplified; None if no
    rule applies. For ``G F x``: ``G F X x = G F x``, ``G F e = G e`` and
    ``G F (a & e) = G F a & G e``; dually for ``F G x``."""
    y = _strip_x(x)
    if side.dual_pure(y):
        return _simp(side.make(y))
    if y.kind == side.meet:
        pure = [c for c in y.children if side.dual_pure(c)]
        if pure:
            rest = side.meet_make(*(c for c in y.children if not side.dual_pure(c)))
            return _simp(side.meet_make(
                side.make(side.dual_make(rest)), *(side.make(e) for e in pure)
            ))
    if y is not x:
        return _simp(side.make(side.dual_make(y)))
    return None


def _simp_unary(a: Formula, side: _Side) -> Formula:
    """Rewrite ``F a`` or (dually) ``G a``, ``a`` simplified; the rules for ``F`` are on the
    right, those for ``G`` swap the operators."""
    if side.pure(a):  # F e = e
        return a
    if a.kind == side.dual_op:
        done = _simp_nested(a.children[0], side)
        if done is not None:
            return done
    if a.kind == side.join:  # F(a & s) = F a & s
        susp = [x for x in a.children if _suspendable(x)]
        if susp:
            rest = side.join_make(*(x for x in a.children if not _suspendable(x)))
            return _simp(side.join_make(side.make(rest), *susp))
    if a.kind == "X":  # F X a = X F a
        return X(_simp(side.make(a.children[0])))
    if a.kind == side.until:  # F(a U b) = F b
        return _simp(side.make(a.children[1]))
    if a.kind == side.weak:  # F(a M b) = F(a & b)
        return _simp(side.make(side.join_make(*a.children)))
    if a.kind == side.meet:  # F(a | F b) = F(a | b)
        inner = [x.children[0] if x.kind == side.op else x for x in a.children]
        if any(x.kind == side.op for x in a.children):
            return _simp(side.make(side.meet_make(*inner)))
    return side.make(a)


def _simp_binary(k: str, a: Formula, b: Formula) -> Formula:
    """Rewrite ``a U b``, ``a R b``, ``a W b`` or ``a M b``, ``a`` and ``b`` simplified."""
    side = _UNTIL_SIDE.get(k)
    if side is not None:
        if side.pure(b):  # a U e = e, a R u = u
            return b
        if b.kind == side.op and b.children[0].kind != side.dual_op:  # a U F b = F b
            return b
    if a.kind == "X" and b.kind == "X":  # X a U X b = X(a U b)
        return X(_simp(_BINARY[k](a.children[0], b.children[0])))
    return _BINARY[k](a, b)


@lru_cache(maxsize=65536)
def _simp(f: Formula) -> Formula:
    k = f.kind
    if k in ("tt", "ff", "ap", "not"):
        return f
    c = tuple(_simp(x) for x in f.children)
    if k == "X":
        if _suspendable(c[0]):  # X s = s
            return c[0]
        return X(c[0])
    if k in _SIDE:
        return _simp_unary(c[0], _SIDE[k])
    if k in _BINARY:
        return _simp_binary(k, *c)
    if k == "and":
        return _merge_nary(c, conj=True)
    if k == "or":
        return _merge_nary(c, conj=False)
    raise AssertionError(f"simplify expects NNF, got kind {k!r}")


def _merge_nary(children: tuple[Formula, ...], conj: bool) -> Formula:
    """Merge operands of an n-ary ``&``/``|`` that share an outer operator."""
    build = And if conj else Or
    xs: list[Formula] = []
    gs: list[Formula] = []  # G (in &) or F (in |) operands, not GF/FG
    inf: list[Formula] = []  # FG (in &) or GF (in |)
    rest: list[Formula] = []
    merge_kind = "G" if conj else "F"
    for x in children:
        if x.kind == "X":
            xs.append(x.children[0])
        elif (conj and _is_fg(x)) or (not conj and _is_gf(x)):
            inf.append(x.children[0].children[0])
        elif x.kind == merge_kind and not (conj and _is_gf(x)):
            gs.append(x.children[0])
        else:
            rest.append(x)
    out = list(rest)
    if len(xs) > 1:
        out.append(X(_simp(build(*xs))))
    else:
        out.extend(X(x) for x in xs)
    if len(gs) > 1:
        out.append(_simp((G if conj else F)(build(*gs))))
    else:
        out.extend((G if conj else F)(x) for x in gs)
    if len(inf) > 1:
        body = _simp(build(*inf))
        out.append(_simp(F(G(body))) if conj else _simp(G(F(body))))
    else:
        out.extend(F(G(x)) if conj else G(F(x)) for x in inf)
    return build(*out)


def simplify(f: Formula) -> Formula:
    """An equivalent, usually smaller, formula in negation normal form."""
    g = _simp(nnf(f))
    # A rewriting can expose another one; iterate to a fixpoint (terminates: size shrinks
    # or stays, and each pass is deterministic).
    for _ in range(8):
        h = _simp(g)
        if h is g:
            break
        g = h
    return g
