"""The tokens of HOA v1 text, and the error every HOA reading problem raises.

Contents:

* :class:`HOASyntaxError` -- bad HOA text; names the source, line and column and says what was
  expected there.
* :class:`Token` and :class:`TokenStream` -- the tokens of one HOA text (possibly several
  automata) and a cursor over them for the recursive-descent parser of
  :mod:`~safe_llm_gym.ltl.hoa_parse`; they are internal to the HOA reader.

White space and nested ``/* */`` comments separate tokens; strings are C-like and may span
lines.

Example:
    >>> stream = TokenStream('HOA: v1 /* a /* nested */ comment */ name: "two\\nlines"', "x.hoa")
    >>> [(t.kind, t.value) for t in stream.toks]
    [('header', 'HOA:'), ('ident', 'v1'), ('header', 'name:'), ('string', '"two\\nlines"'), \
('eof', '')]
    >>> stream.string_value(stream.toks[3])
    'two\\nlines'
    >>> TokenStream("HOA: v1 $", "x.hoa")
    Traceback (most recent call last):
    ...
    safe_llm_gym.ltl.hoa_lex.HOASyntaxError: x.hoa:1:9: unexpected character '$'
      HOA: v1 $
              ^
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from safe_llm_gym.errors import InputError

__all__ = ["Aborted", "HOASyntaxError", "Token", "TokenStream"]


class HOASyntaxError(InputError):
    """HOA text that cannot be read.

    The message is ``SOURCE:LINE:COLUMN: what was expected``, followed by the offending line
    and a caret under the column.

    :param source: where the text came from (a file name); ``""`` is shown as ``"<hoa>"``.
    :param line: 1-based line number.
    :param column: 1-based column number.
    :param expected: the message without location.
    :param text: the whole HOA text (the offending line is taken from it).
    :ivar source: where the text came from, or ``"<hoa>"``.
    :ivar line: 1-based line number.
    :ivar column: 1-based column number.
    :ivar expected: the message without location.
    """

    def __init__(self, source: str, line: int, column: int, expected: str, text: str) -> None:
        self.source = source or "<hoa>"
        self.line = line
        self.column = column
        self.expected = expected
        lines = text.split("\n")
        shown = lines[line - 1] if 0 < line <= len(lines) else ""
        shown = shown.replace("\t", " ").replace("\r", "")
        super().__init__(
            f"{self.source}:{line}:{column}: {expected}\n  {shown}\n  {' ' * (column - 1)}^"
        )


@dataclass(frozen=True)
class Token:
    """One token: its kind, its text and the offset of its first character.

    ``kind`` is ``"header"``, ``"ident"``, ``"int"``, ``"string"``, ``"alias"``, ``"punct"``,
    ``"body"``, ``"end"``, ``"abort"`` or ``"eof"``.
    """

    kind: str
    value: str
    offset: int


class Aborted(Exception):
    """Control flow, not an error: the automaton being read ends in ``--ABORT--``.

    It never leaves the reader (an aborted automaton is skipped), so it is neither an
    ``InputError`` nor a ``RunError``.
    """

    def __init__(self, tok: Token) -> None:
        super().__init__("--ABORT--")
        self.tok = tok


_TOKEN = re.compile(
    r"""
    (?P<header>[A-Za-z_][0-9A-Za-z_-]*:)
  | (?P<body>--BODY--)
  | (?P<end>--END--)
  | (?P<abort>--ABORT--)
  | (?P<ident>[A-Za-z_][0-9A-Za-z_-]*(?:\.[0-9A-Za-z_-]+)*)
  | (?P<int>0|[1-9][0-9]*)
  | (?P<string>"(?:\\.|[^\\"])*")
  | (?P<alias>@[0-9A-Za-z_-]+)
  | (?P<punct>[\[\]{}()!&|])
    """,
    re.VERBOSE | re.DOTALL,
)
_SPACE = re.compile(r"[ \t\n\r\f\v]+")
_ESCAPES = {"n": "\n", "t": "\t", "r": "\r", "\\": "\\", '"': '"'}


def _describe(tok: Token) -> str:
    if tok.kind == "eof":
        return "the end of the text"
    text = tok.value if len(tok.value) <= 40 else tok.value[:37] + "..."
    return repr(text)


class TokenStream:
    """The tokens of one HOA text and a cursor over them.

    The whole text is tokenized up front, so a lexical error anywhere is raised by the
    constructor. :meth:`peek`, :meth:`advance` and :meth:`accept` raise :class:`Aborted` on
    ``--ABORT--``; errors are built with :meth:`error` (naming the token found) or
    :meth:`error_at` (an offset and a message).

    :param text: the HOA text.
    :param source: where it came from, shown in error messages.
    :raises HOASyntaxError: an unterminated string or comment, or a character no token starts
        with.
    """

    def __init__(self, text: str, source: str) -> None:
        self.text = text
        self.source = source
        self._line_starts = [0] + [m.end() for m in re.finditer("\n", text)]
        self.toks = self._tokenize()
        self.pos = 0
        self.starts: list[Token] = []  # first token of each automaton read

    # --- positions and errors ---------------------------------------------------------------
    def where(self, offset: int) -> tuple[int, int]:
        """The 1-based ``(line, column)`` of a character offset."""
        lo, hi = 0, len(self._line_starts) - 1
        while lo < hi:
            mid = (lo + hi + 1) // 2
            if self._line_starts[mid] <= offset:
                lo = mid
            else:
                hi = mid - 1
        return lo + 1, offset - self._line_starts[lo] + 1

    def at(self, tok: Token) -> str:
        """Where ``tok`` is, in words: ``"line L, column C"``."""
        line, col = self.where(tok.offset)
        return f"line {line}, column {col}"

    def error_at(self, offset: int, message: str) -> HOASyntaxError:
        """The error ``message`` located at ``offset``."""
        line, col = self.where(offset)
        return HOASyntaxError(self.source, line, col, message, self.text)

    def error(self, tok: Token, expected: str) -> HOASyntaxError:
        """The error ``"<expected>, got <tok>"`` located at ``tok``."""
        return self.error_at(tok.offset, f"{expected}, got {_describe(tok)}")

    # --- tokens -------------------------------------------------------------------------------
    def _tokenize(self) -> list[Token]:
        text, n, i = self.text, len(self.text), 0
        toks: list[Token] = []
        while True:
            i = self._skip_space(i)
            if i >= n:
                toks.append(Token("eof", "", n))
                return toks
            m = _TOKEN.match(text, i)
            if m is None:
                if text[i] == '"':
                    raise self.error_at(
                        i,
                        "unterminated string: expected a closing '\"' (strings may span "
                        "lines: check the quotes before this one too)",
                    )
                raise self.error_at(i, f"unexpected character {text[i]!r}")
            toks.append(Token(m.lastgroup or "", m.group(), i))
            i = m.end()

    def _skip_space(self, i: int) -> int:
        """The offset of the first character at or after ``i`` not in a space or comment."""
        text, n = self.text, len(self.text)
        while i < n:
            m = _SPACE.match(text, i)
            if m:
                i = m.end()
            elif text.startswith("/*", i):
                i = self._skip_comment(i)
            else:
                break
        return i

    def _skip_comment(self, start: int) -> int:
        depth, i, text = 0, start, self.text
        while i < len(text):
            if text.startswith("/*", i):
                depth += 1
                i += 2
            elif text.startswith("*/", i):
                depth -= 1
                i += 2
                if depth == 0:
                    return i
            else:
                i += 1
        raise self.error_at(start, "unterminated comment: expected '*/' to close this '/*'")

    # --- the cursor ---------------------------------------------------------------------------
    def peek(self) -> Token:
        """The next token, not consumed.

        :raises Aborted: it is ``--ABORT--``.
        """
        tok = self.toks[self.pos]
        if tok.kind == "abort":
            raise Aborted(tok)
        return tok

    def advance(self) -> Token:
        """The next token, consumed (``eof`` stays)."""
        tok = self.peek()
        if tok.kind != "eof":
            self.pos += 1
        return tok

    def accept(self, kind: str, value: str | None = None) -> Token | None:
        """Consume and return the next token if it is of ``kind`` (and ``value``), else None."""
        tok = self.peek()
        if tok.kind == kind and (value is None or tok.value == value):
            self.pos += 1
            return tok
        return None

    def expect(self, kind: str, expected: str, value: str | None = None) -> Token:
        """Like :meth:`accept`, but a token of another kind is an error naming ``expected``."""
        tok = self.accept(kind, value)
        if tok is None:
            raise self.error(self.peek(), f"expected {expected}")
        return tok

    def is_punct(self, value: str) -> bool:
        """Whether the next token is the punctuation ``value``."""
        tok = self.peek()
        return tok.kind == "punct" and tok.value == value

    # --- values ---------------------------------------------------------------------------
    def string_value(self, tok: Token) -> str:
        """The text of a ``string`` token, escapes resolved."""
        raw = tok.value[1:-1]
        return re.sub(r"\\(.)", lambda m: _ESCAPES.get(m.group(1), m.group(1)), raw, flags=re.S)

    def int_value(self, tok: Token) -> int:
        """The value of an ``int`` token.

        :raises HOASyntaxError: it is ``2**31`` or more (HOA's limit).
        """
        value = int(tok.value)
        if value >= 2**31:
            raise self.error_at(tok.offset, f"integer {tok.value} too large (HOA allows < 2**31)")
        return value
