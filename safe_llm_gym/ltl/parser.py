"""Parse LTL formulas written in Spot's syntax.

Contents:

* :func:`parse` -- text to :class:`~safe_llm_gym.ltl.formula.Formula`.
* :class:`LTLSyntaxError` -- raised on bad input, with the text, a caret under the column and
  what was expected.

Grammar (Spot's, lowest precedence first; all unary operators bind tighter than every binary
one)::

    ->  <->            right associative      (aliases  =>  -->  <=>  <-->)
    |                  left                   (aliases  ||  \\/  +)
    xor                left                   (alias    ^)
    &                  left                   (aliases  &&  /\\  *)
    U  R  W  M         right                  (alias    V for R)
    F  G               prefix                 (aliases  <>  [])
    X                  prefix
    !                  prefix                 (alias    ~)

Atoms are ``true``/``1``, ``false``/``0``, identifiers and double-quoted strings. As in Spot,
an identifier never starts with ``F``, ``G`` or ``X`` unless a digit follows, so ``GFp0``
reads as ``G(F(p0))`` and ``X1a`` is an AP.

Example:
    >>> str(parse("[](p0 -> <>p1)"))
    'G(p0 -> Fp1)'
    >>> parse("a U b U c") == parse("a U (b U c)")
    True
    >>> str(parse('!"grab salmon" W open_microwave'))
    '!"grab salmon" W open_microwave'
    >>> parse("a &")
    Traceback (most recent call last):
    ...
    safe_llm_gym.ltl.parser.LTLSyntaxError: expected a formula after '&' at column 4
      a &
         ^
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass

from safe_llm_gym.errors import InputError

from . import formula as fm
from .formula import FALSE, TRUE, Formula, X, ap

__all__ = ["parse", "LTLSyntaxError", "MAX_DEPTH", "MAX_TOKENS", "MAX_CHARS", "MAX_X_DEPTH"]


class LTLSyntaxError(InputError):
    """A formula that does not parse.

    :ivar text: the formula text.
    :ivar column: 1-based column of the offending character (``len(text) + 1`` at the end).
    :ivar expected: what the parser expected there.
    :ivar source: where the text came from (a file name, a rule name), or ``""``.
    """

    def __init__(self, text: str, column: int, expected: str, source: str = "") -> None:
        self.text = text
        self.column = column
        self.expected = expected
        self.source = source
        where = f"{source}: " if source else ""
        line, caret = _excerpt(text, column)
        super().__init__(f"{where}{expected} at column {column}\n  {line}\n  {' ' * caret}^")


_EXCERPT = 60  # characters shown either side of the column in an error about a long text


def _excerpt(text: str, column: int) -> tuple[str, int]:
    """The line shown under an error (at most ~120 characters of a long text) and the caret
    offset in it."""
    line = text.replace("\n", " ").replace("\t", " ")
    if len(line) <= 2 * _EXCERPT:
        return line, column - 1
    start = max(0, column - 1 - _EXCERPT)
    end = min(len(line), column - 1 + _EXCERPT)
    head = "..." if start > 0 else ""
    tail = "..." if end < len(line) else ""
    return head + line[start:end] + tail, column - 1 - start + len(head)


@dataclass(frozen=True)
class _Token:
    kind: str  # "op", "ap", "tt", "ff", "(", ")", "end"
    value: str
    column: int  # 1-based


_WS = re.compile(r"\s+")
# Identifier in operand position (Spot's INITIAL start condition).
_IDENT = re.compile(r"[a-zA-EH-WYZ_.][a-zA-Z0-9_.]*|[FGX][0-9][a-zA-Z0-9_.]*")
_WORD = re.compile(r"[a-zA-Z0-9_.]+")
_OPERATORS = [
    ("<-->", "<->"), ("<=>", "<->"), ("<->", "<->"), ("-->", "->"), ("=>", "->"), ("->", "->"),
    ("||", "|"), ("\\/", "|"), ("|", "|"), ("+", "|"),
    ("&&", "&"), ("/\\", "&"), ("&", "&"), ("*", "&"),
    ("^", "xor"),
    ("[]", "G"), ("<>", "F"),
    ("!", "!"), ("~", "!"),
]
_LETTER_OPS = {"U": "U", "R": "R", "V": "R", "W": "W", "M": "M", "F": "F", "G": "G", "X": "X"}


MAX_CHARS = 100_000
"""Longest formula text :func:`parse` reads (characters); ``parse(..., max_chars=N)`` raises it."""
MAX_TOKENS = 5_000
"""Most tokens (operators, operands, parentheses) a formula text may have;
``parse(..., max_tokens=N)`` raises it."""


def _tokenize(text: str, source: str, max_tokens: int = MAX_TOKENS) -> list[_Token]:
    tokens: list[_Token] = []
    i, n = 0, len(text)
    while True:
        m = _WS.match(text, i)
        if m:
            i = m.end()
        if i >= n:
            tokens.append(_Token("end", "", n + 1))
            return tokens
        if len(tokens) >= max_tokens:
            raise LTLSyntaxError(
                text, i + 1,
                f"expected at most {max_tokens} tokens (operators, APs, parentheses): the "
                "formula is too large for a rule; split it into several rules, or raise the "
                "limit with parse(..., max_tokens=N)",
                source,
            )
        after_operand = bool(tokens) and tokens[-1].kind in ("ap", "tt", "ff", ")")
        tok, i = _next_token(text, i, after_operand, source)
        tokens.append(tok)


def _next_token(text: str, i: int, after_operand: bool, source: str) -> tuple[_Token, int]:
    """The token starting at ``text[i]`` (not a space) and the offset after it."""
    col = i + 1
    ch = text[i]
    if ch in "()":
        return _Token(ch, ch, col), i + 1
    if ch == '"':
        return _quoted(text, i, source)
    for spelling, op in _OPERATORS:
        if text.startswith(spelling, i):
            return _Token("op", op, col), i + len(spelling)
    if ch.isascii() and (ch.isalnum() or ch in "_."):
        found = _word(text, i, after_operand)
        if found is not None:
            return found
    raise LTLSyntaxError(
        text,
        col,
        (
            f"expected a binary operator, ')' or the end, got {ch!r}"
            if after_operand
            else f"expected a formula (an AP, a constant, '(' or a unary operator), "
            f"got {ch!r}"
        ),
        source,
    )


def _quoted(text: str, i: int, source: str) -> tuple[_Token, int]:
    """The AP named by the double-quoted string at ``text[i]`` and the offset after it."""
    col, n = i + 1, len(text)
    j, buf = i + 1, []
    while j < n and text[j] != '"':
        if text[j] == "\\" and j + 1 < n:
            j += 1
        buf.append(text[j])
        j += 1
    if j >= n:
        raise LTLSyntaxError(
            text, col, "expected a closing '\"' for the AP name opened here", source
        )
    if not buf:
        raise LTLSyntaxError(text, col, "expected a non-empty AP name between the quotes", source)
    return _Token("ap", "".join(buf), col), j + 1


def _word(text: str, i: int, after_operand: bool) -> tuple[_Token, int] | None:
    """The constant, ``xor``, letter operator or AP starting at ``text[i]`` (a letter, digit,
    ``_`` or ``.``) and the offset after it; None if none starts there."""
    col, ch = i + 1, text[i]
    word_m = _WORD.match(text, i)
    assert word_m is not None
    word = word_m.group()
    if word.lower() in ("true", "1"):
        return _Token("tt", word, col), i + len(word)
    if word.lower() == "false" or word == "0":
        return _Token("ff", word, col), i + len(word)
    if word == "xor":
        return _Token("op", "xor", col), i + 3
    if after_operand and ch in "URVWM":
        # After an operand Spot never starts an AP with a binary operator letter.
        return _Token("op", _LETTER_OPS[ch], col), i + 1
    ident = _IDENT.match(text, i)
    if ident and not (len(ident.group()) == 1 and ch in _LETTER_OPS):
        return _Token("ap", ident.group(), col), ident.end()
    if ch in _LETTER_OPS:
        return _Token("op", _LETTER_OPS[ch], col), i + 1
    return None


# Binary operators: (precedence, right associative?)
_BINARY = {
    "->": (1, True), "<->": (1, True),
    "|": (2, False),
    "xor": (3, False),
    "&": (4, False),
    "U": (5, True), "R": (5, True), "W": (5, True), "M": (5, True),
}
_BUILD: dict[str, Callable[[Formula, Formula], Formula]] = {
    "->": fm.Implies, "<->": fm.Equiv, "|": fm.Or, "xor": fm.Xor, "&": fm.And,
    "U": fm.U, "R": fm.R, "W": fm.W, "M": fm.M,
}
MAX_DEPTH = 300
"""Deepest nesting of operators a formula text may have (the library recurses on formulas)."""
MAX_X_DEPTH = 40
"""Most ``X`` operators nested in one another (``X X ... p``): each one multiplies the states
of the automata; ``parse(..., max_x_depth=N)`` raises it."""
_NARY = {"&": fm.And, "|": fm.Or}

_UNARY: dict[str, Callable[[Formula], Formula]] = {"!": fm.Not, "X": X, "F": fm.F, "G": fm.G}


class _Parser:
    def __init__(self, text: str, source: str, max_tokens: int, max_x_depth: int) -> None:
        self.text = text
        self.source = source
        self.tokens = _tokenize(text, source, max_tokens)
        self.pos = 0
        self.depth = 0
        self.x_depth = 0
        self.max_x_depth = max_x_depth

    def error(self, token: _Token, expected: str) -> LTLSyntaxError:
        return LTLSyntaxError(self.text, token.column, expected, self.source)

    def peek(self) -> _Token:
        return self.tokens[self.pos]

    def take(self) -> _Token:
        tok = self.tokens[self.pos]
        self.pos += 1
        return tok

    def parse(self) -> Formula:
        if self.peek().kind == "end":
            raise self.error(self.peek(), "expected a formula, got an empty text")
        f = self.binary(0, None)
        tok = self.peek()
        if tok.kind != "end":
            what = "')' without a matching '('" if tok.kind == ")" else repr(tok.value)
            raise self.error(tok, f"expected a binary operator or the end, got {what}")
        return f

    def binary(self, min_prec: int, after: _Token | None) -> Formula:
        left = self.unary(after)
        chain = 0  # left-nested binary nodes built here (a xor b xor c ...)
        while True:
            tok = self.peek()
            if tok.kind != "op" or tok.value not in _BINARY:
                if tok.kind in ("ap", "tt", "ff", "(") or (tok.kind == "op"):
                    raise self.error(tok, f"expected a binary operator, got {tok.value!r}")
                return left
            prec, right_assoc = _BINARY[tok.value]
            if prec < min_prec:
                return left
            self.take()
            self.depth += 1
            try:
                right = self.binary(prec if right_assoc else prec + 1, tok)
                if tok.value in _NARY:
                    # A chain a & b & c ... is built once (n-ary), not one pair at a time:
                    # parsing stays linear in the length of the chain.
                    operands = [left, right]
                    while self.peek().kind == "op" and self.peek().value == tok.value:
                        operands.append(self.binary(prec + 1, self.take()))
                    left = _NARY[tok.value](*operands)
                    continue
            finally:
                self.depth -= 1
            chain += 1
            if self.depth + chain > MAX_DEPTH:
                raise self.error(
                    tok,
                    f"expected a formula nested at most {MAX_DEPTH} operators deep: split it "
                    "into several rules or name subformulas",
                )
            left = _BUILD[tok.value](left, right)

    def unary(self, after: _Token | None) -> Formula:
        tok = self.take()
        self.depth += 1
        try:
            if self.depth > MAX_DEPTH:
                raise self.error(
                    tok,
                    f"expected a formula nested at most {MAX_DEPTH} operators deep: split it "
                    "into several rules or name subformulas",
                )
            return self._unary(tok, after)
        finally:
            self.depth -= 1

    def _unary(self, tok: _Token, after: _Token | None) -> Formula:
        if tok.kind == "op" and tok.value == "X":
            self.x_depth += 1
            try:
                if self.x_depth > self.max_x_depth:
                    raise self.error(
                        tok,
                        f"expected at most {self.max_x_depth} nested 'X' operators: each one "
                        "multiplies the automaton's states; rewrite the rule with fewer, or "
                        "raise the limit with parse(..., max_x_depth=N)",
                    )
                return X(self.unary(tok))
            finally:
                self.x_depth -= 1
        if tok.kind == "op" and tok.value in _UNARY:
            return _UNARY[tok.value](self.unary(tok))
        if tok.kind == "ap":
            return ap(tok.value)
        if tok.kind == "tt":
            return TRUE
        if tok.kind == "ff":
            return FALSE
        if tok.kind == "(":
            if self.peek().kind == ")":
                raise self.error(self.peek(), "expected a formula inside '()'")
            inner = self.binary(0, tok)
            close = self.take()
            if close.kind != ")":
                raise self.error(close, f"expected ')' to close the '(' at column {tok.column}")
            return inner
        context = f" after {after.value!r}" if after is not None else ""
        if tok.kind == "end":
            raise self.error(tok, f"expected a formula{context}")
        raise self.error(tok, f"expected a formula{context}, got {tok.value!r}")


def parse(
    text: str | Formula,
    source: str = "",
    *,
    max_chars: int = MAX_CHARS,
    max_tokens: int = MAX_TOKENS,
    max_x_depth: int = MAX_X_DEPTH,
) -> Formula:
    """Parse ``text`` (Spot syntax) into a :class:`Formula`, in time linear in the text.

    The limits are checked before the work they protect (the text's length before reading it,
    the token count while tokenizing, the nesting while parsing), so no input runs long.

    :param text: the formula. A :class:`Formula` is returned unchanged.
    :param source: where the text comes from (file and line, rule name), prefixed to errors.
    :param max_chars: longest text read (default :data:`MAX_CHARS`).
    :param max_tokens: most tokens (default :data:`MAX_TOKENS`).
    :param max_x_depth: most nested ``X`` (default :data:`MAX_X_DEPTH`).
    :raises LTLSyntaxError: the text is not a formula, or exceeds a limit; the message shows the
        column and names the limit.
    :raises TypeError: ``text`` is neither a string nor a formula.

    Example:
        >>> parse("X" * 41 + "p")
        Traceback (most recent call last):
        ...
        safe_llm_gym.ltl.parser.LTLSyntaxError: expected at most 40 nested 'X' operators: \
each one multiplies the automaton's states; rewrite the rule with fewer, or raise the limit \
with parse(..., max_x_depth=N) at column 41
          XXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXp
                                                  ^
    """
    if isinstance(text, Formula):
        return text
    if not isinstance(text, str):
        raise TypeError(f"parse() expects the formula as a str, got {type(text).__name__}")
    if len(text) > max_chars:
        raise LTLSyntaxError(
            text, max_chars + 1,
            f"expected a formula of at most {max_chars} characters, got {len(text)}: split it "
            "into several rules, or raise the limit with parse(..., max_chars=N)",
            source,
        )
    return _Parser(text, source, max_tokens, max_x_depth).parse()
