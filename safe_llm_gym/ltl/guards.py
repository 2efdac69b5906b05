"""Edge guards as bitsets over letters.

An automaton over ``k`` atomic propositions reads *letters*: integers ``0 <= l < 2**k`` whose
bit ``i`` says whether AP number ``i`` is true. A *guard* (a Boolean formula over the APs) is
stored as a Python ``int`` used as a set of letters: bit ``l`` of the guard is set iff letter
``l`` satisfies it. Conjunction, disjunction and negation are ``&``, ``|`` and ``^ full``; an
empty guard is ``0``.

Contents:

* :class:`Alphabet` -- the letters of ``k`` APs: literal masks, ``full``, letter iteration.
* :func:`cubes` -- a small sum-of-products cover of a guard, for printing.
* :func:`guard_text` -- a guard as an HOA-style label (``0&!1 | 2``).
* :data:`MAX_APS` -- the largest number of APs one automaton may have.

Example:
    >>> ab = Alphabet(2)
    >>> g = ab.literal(0) & ~ab.literal(1) & ab.full   # p0 & !p1
    >>> sorted(ab.letters(g))
    [1]
    >>> guard_text(g, 2)
    '0&!1'
    >>> guard_text(ab.literal(0) | ab.literal(1), 2)
    '0 | 1'
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from functools import cache

__all__ = ["Alphabet", "MAX_APS", "cubes", "guard_text"]

MAX_APS = 20
"""Guards are bitsets of ``2**k`` bits, so one automaton may have at most this many APs."""


@cache
def _literal_mask(i: int, k: int) -> int:
    size = 1 << k
    period = 1 << (i + 1)
    block = ((1 << (1 << i)) - 1) << (1 << i)  # upper half of one period set
    mask, length = block, period
    while length < size:
        mask |= mask << length
        length *= 2
    return mask


class Alphabet:
    """The ``2**k`` letters over ``k`` APs.

    :param k: number of APs, ``0 <= k <= MAX_APS``.
    :raises ValueError: ``k`` is out of range.
    """

    __slots__ = ("k", "size", "full")

    def __init__(self, k: int) -> None:
        if not 0 <= k <= MAX_APS:
            raise ValueError(
                f"an automaton can have at most {MAX_APS} atomic propositions, got {k}: "
                "split the rule into several rules over fewer propositions"
            )
        self.k = k
        self.size = 1 << k
        self.full = (1 << self.size) - 1

    def literal(self, i: int) -> int:
        """The letters in which AP ``i`` is true."""
        return _literal_mask(i, self.k)

    def negated(self, i: int) -> int:
        """The letters in which AP ``i`` is false."""
        return self.full ^ _literal_mask(i, self.k)

    def letters(self, guard: int) -> Iterator[int]:
        """Iterate over the letters of ``guard`` in increasing order."""
        while guard:
            low = guard & -guard
            yield low.bit_length() - 1
            guard ^= low

    def contains(self, guard: int, letter: int) -> bool:
        """Whether ``letter`` satisfies ``guard``."""
        return bool((guard >> letter) & 1)

    def from_predicate(self, predicate: Callable[[int], bool]) -> int:
        """The guard of all letters for which ``predicate(letter)`` is true."""
        g = 0
        for letter in range(self.size):
            if predicate(letter):
                g |= 1 << letter
        return g


def cubes(guard: int, k: int) -> list[tuple[int, int]]:
    """A sum-of-products cover of ``guard``: a list of ``(positive, negative)`` AP bitmasks.

    Each cube is a conjunction of the APs in ``positive`` and the negations of those in
    ``negative``; the cubes' union is exactly ``guard``. The cover is built by recursive
    Shannon expansion with merging (a Minato–Morreale style irredundant cover), which is
    small for the guards LTL translation produces.
    """
    alphabet = Alphabet(k)
    if guard == 0:
        return []
    if guard == alphabet.full:
        return [(0, 0)]
    cover = _isop(guard, guard, k, alphabet.size)
    return sorted(cover, key=lambda c: [
        (i, c[1] >> i & 1) for i in range(k) if (c[0] | c[1]) >> i & 1])


def _restrict(guard: int, var: int, value: bool, size: int) -> int:
    """Cofactor of ``guard`` on AP ``var``, as a guard over the letters with that bit cleared.

    The result is defined on all ``size`` letters and does not depend on ``var``.
    """
    k = size.bit_length() - 1
    lit = _literal_mask(var, k)
    shift = 1 << var
    if value:
        part = guard & lit
        return part | (part >> shift)
    part = guard & ~lit & ((1 << size) - 1)
    return part | (part << shift)


def _isop(lower: int, upper: int, k: int, size: int) -> list[tuple[int, int]]:
    """Irredundant sum of products of some guard ``g`` with ``lower <= g <= upper``."""
    full = (1 << size) - 1
    if lower == 0:
        return []
    if upper == full:
        return [(0, 0)]
    # Pick the highest AP the interval depends on.
    for var in range(k - 1, -1, -1):
        l0, l1 = _restrict(lower, var, False, size), _restrict(lower, var, True, size)
        u0, u1 = _restrict(upper, var, False, size), _restrict(upper, var, True, size)
        if l0 != l1 or u0 != u1:
            break
    else:  # constant interval: lower == upper is neither 0 nor full -- cannot happen
        return [(0, 0)]
    bit = 1 << var
    c0 = _isop(l0 & ~u1 & full, u0, k, size)
    c1 = _isop(l1 & ~u0 & full, u1, k, size)
    g0 = _cover_guard(c0, k)
    g1 = _cover_guard(c1, k)
    rest_lower = (l0 & ~g0 & full) | (l1 & ~g1 & full)
    cstar = _isop(rest_lower, u0 & u1, k, size)
    return [(p, n | bit) for p, n in c0] + [(p | bit, n) for p, n in c1] + cstar


def _cover_guard(cover: list[tuple[int, int]], k: int) -> int:
    alphabet = Alphabet(k)
    g = 0
    for pos, neg in cover:
        c = alphabet.full
        for i in range(k):
            if pos >> i & 1:
                c &= alphabet.literal(i)
            elif neg >> i & 1:
                c &= alphabet.negated(i)
        g |= c
    return g


def guard_text(
    guard: int, k: int, names: Callable[[int], str] = str, conj: str = "&", disj: str = " | "
) -> str:
    """Print ``guard`` as a sum of products, HOA style by default (``t`` and ``f`` constants)."""
    cover = cubes(guard, k)
    if not cover:
        return "f"
    terms = []
    for pos, neg in cover:
        lits = []
        for i in range(k):
            if pos >> i & 1:
                lits.append(names(i))
            elif neg >> i & 1:
                lits.append("!" + names(i))
        terms.append(conj.join(lits) if lits else "t")
    if "t" in terms:
        return "t"
    return disj.join(terms)
