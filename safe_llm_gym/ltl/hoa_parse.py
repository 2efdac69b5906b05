"""Read automata from HOA v1 text (http://adl.github.io/hoaf/).

Contents:

* :func:`from_hoa` -- read exactly one automaton.
* :func:`iter_hoa` / :func:`from_hoa_all` -- read a stream of automata (``ltl2tgba -F`` prints
  them one after another; an automaton cut short by ``--ABORT--`` is skipped).

Recursive descent over the tokens of :mod:`~safe_llm_gym.ltl.hoa_lex`, one
``HOA: ... --END--`` block at a time; :mod:`~safe_llm_gym.ltl.hoa_build` then checks the block
as a whole and assembles the automaton. What the reader accepts and what it refuses (with an
error saying so) is listed in :mod:`~safe_llm_gym.ltl.hoa`.

Example:
    >>> a = from_hoa("HOA: v1 States: 1 Start: 0 AP: 1 \\"a\\" Acceptance: 1 Inf(0) "
    ...              "--BODY-- State: 0 [0] 0 {0} [!0] 0 --END--")
    >>> a.accepts_lasso([], [{"a"}]), a.accepts_lasso([], [set()])
    (True, False)
    >>> from_hoa("HOA: v1 Acceptance: 1 Fin(0) --BODY-- --END--", source="x.hoa")
    Traceback (most recent call last):
    ...
    safe_llm_gym.ltl.hoa_lex.HOASyntaxError: x.hoa:1:23: only Büchi and generalized Büchi \
acceptance are supported (a conjunction of Inf(i), or t or f): Fin(0) is not
      HOA: v1 Acceptance: 1 Fin(0) --BODY-- --END--
                            ^
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import TypeVar

from .automaton import Automaton
from .guards import MAX_APS
from .hoa_build import Expr, Header, ParsedEdge, ParsedState, build
from .hoa_lex import Aborted, Token, TokenStream

__all__ = ["from_hoa", "from_hoa_all", "iter_hoa"]

_ACC_HELP = (
    "only Büchi and generalized Büchi acceptance are supported (a conjunction of Inf(i), "
    "or t or f)"
)
_Acc = str | frozenset[int]  # "t", "f" or the sets of a conjunction of Inf
_T = TypeVar("_T")


class _BlockParser:
    """Parses one ``HOA: ... --END--`` block from a :class:`TokenStream`'s current position."""

    _ONCE = ("States:", "AP:", "Acceptance:", "acc-name:", "tool:", "name:")

    def __init__(self, stream: TokenStream) -> None:
        self.r = stream
        self.h = Header()
        self.seen: dict[str, int] = {}
        self._items: dict[str, Callable[[], None]] = {
            "States:": self._states, "Start:": self._start, "AP:": self._aps,
            "Alias:": self._alias, "Acceptance:": self._acceptance_item,
            "acc-name:": self._acc_name, "tool:": self._tool, "name:": self._name,
            "properties:": self._properties,
        }

    def parse(self) -> Automaton:
        """The block's automaton (the stream is left after its ``--END--``)."""
        r = self.r
        first = r.peek()
        if not (first.kind == "header" and first.value == "HOA:"):
            raise r.error(first, "expected 'HOA:' to start an automaton")
        r.advance()
        version = r.peek()
        if version.kind != "ident" or version.value not in ("v1", "v1.1"):
            raise r.error(version, "expected the format version 'v1' after 'HOA:'")
        r.advance()
        self.h.version = version.value
        while True:
            tok = r.peek()
            if tok.kind == "body":
                r.advance()
                break
            if tok.kind != "header":
                raise r.error(tok, "expected a header item (such as 'States:') or '--BODY--'")
            if tok.value == "HOA:":
                raise r.error(tok, "expected '--BODY--' before the next automaton")
            r.advance()
            self._header_item(tok)
        if self.h.acceptance is None:
            raise r.error_at(
                r.toks[r.pos - 1].offset,
                "expected an 'Acceptance:' header before '--BODY--' (it is mandatory in HOA, "
                "e.g. 'Acceptance: 1 Inf(0)' for Büchi)",
            )
        return build(self.h, self._body(), r)

    # --- header -------------------------------------------------------------------------------
    def _header_item(self, tok: Token) -> None:
        r = self.r
        if tok.value in self._ONCE:
            if tok.value in self.seen:
                line, col = r.where(self.seen[tok.value])
                raise r.error_at(
                    tok.offset,
                    f"header {tok.value!r} given twice (first at line {line}, "
                    f"column {col}); it may appear at most once",
                )
            self.seen[tok.value] = tok.offset
        item = self._items.get(tok.value)
        if item is not None:
            item()
            return
        if tok.value[0].isupper():
            raise r.error_at(
                tok.offset,
                f"unsupported header {tok.value!r}: header items starting with an upper-case "
                "letter change the automaton's meaning and this reader does not know it",
            )
        while r.peek().kind in ("ident", "int", "string"):  # an unknown item: skip it
            r.advance()

    def _states(self) -> None:
        r = self.r
        arg = r.peek()
        if arg.kind != "int":
            raise r.error(arg, "expected the number of states (an integer) after 'States:'")
        r.advance()
        self.h.n_states = r.int_value(arg)

    def _start(self) -> None:
        r = self.r
        arg = r.expect("int", "an initial state number after 'Start:'")
        self.h.starts.append((r.int_value(arg), arg.offset))
        self._no_conjunction(
            "'Start: i&j' starts in a conjunction of states (universal branching); give each "
            "initial state its own 'Start:' line for a nondeterministic choice"
        )

    def _aps(self) -> None:
        r = self.r
        arg = r.expect("int", "the number of atomic propositions after 'AP:'")
        count = r.int_value(arg)
        names: list[str] = []
        offsets: dict[str, int] = {}
        while r.peek().kind == "string":
            s = r.advance()
            value = r.string_value(s)
            if value in offsets:
                raise r.error_at(s.offset, f"atomic proposition {value!r} listed twice")
            offsets[value] = s.offset
            names.append(value)
        if len(names) != count:
            raise r.error(
                r.peek(),
                f"expected {count} quoted AP names after 'AP: {count}' (found {len(names)})",
            )
        if count > MAX_APS:
            raise r.error_at(
                arg.offset, f"{count} atomic propositions: at most {MAX_APS} are supported"
            )
        self.h.aps = names

    def _alias(self) -> None:
        r = self.r
        alias = r.expect("alias", "an alias name such as '@a' after 'Alias:'")
        if alias.value in self.h.aliases:
            raise r.error_at(alias.offset, f"alias {alias.value} is defined twice")
        self.h.aliases[alias.value] = self._label_expr()

    def _acceptance_item(self) -> None:
        r = self.r
        arg = r.expect("int", "the number of acceptance sets after 'Acceptance:'")
        self.h.n_sets = r.int_value(arg)
        self.h.acceptance = self._acceptance()

    def _acc_name(self) -> None:
        r = self.r
        first = r.expect("ident", "an acceptance name such as 'Buchi' after 'acc-name:'")
        self.h.acc_name = [first.value]
        while r.peek().kind in ("ident", "int"):
            self.h.acc_name.append(r.advance().value)

    def _tool(self) -> None:
        r = self.r
        s = r.expect("string", "the tool's name as a quoted string after 'tool:'")
        self.h.tool = [r.string_value(s)]
        if r.peek().kind == "string":
            self.h.tool.append(r.string_value(r.advance()))

    def _name(self) -> None:
        s = self.r.expect("string", "the automaton's name as a quoted string after 'name:'")
        self.h.name = self.r.string_value(s)

    def _properties(self) -> None:
        r = self.r
        while True:
            tok = r.peek()
            if tok.kind == "ident":
                self.h.properties.add(r.advance().value)
            elif r.is_punct("!") and self.h.version == "v1.1":
                r.advance()
                r.expect("ident", "a property name after '!'")
            else:
                break

    def _no_conjunction(self, why: str) -> None:
        """Refuse a ``&`` between states (alternation), saying ``why`` it is not supported."""
        amp = self.r.accept("punct", "&")
        if amp is not None:
            raise self.r.error_at(amp.offset, f"alternating automata are not supported: {why}")

    # --- label expressions --------------------------------------------------------------------
    def _label_expr(self) -> Expr:
        left = self._label_and()
        while self.r.accept("punct", "|"):
            left = ("or", left, self._label_and())
        return left

    def _label_and(self) -> Expr:
        left = self._label_atom()
        while self.r.accept("punct", "&"):
            left = ("and", left, self._label_atom())
        return left

    def _label_atom(self) -> Expr:
        r = self.r
        tok = r.peek()
        if r.accept("punct", "!"):
            return ("not", self._label_atom())
        if r.accept("punct", "("):
            return self._closed(tok, self._label_expr())
        if tok.kind == "int":
            r.advance()
            return ("ap", r.int_value(tok), tok.offset)
        if tok.kind == "ident" and tok.value in ("t", "f"):
            r.advance()
            return (tok.value,)
        if tok.kind == "alias":
            r.advance()
            if tok.value not in self.h.aliases:
                raise r.error_at(
                    tok.offset,
                    f"unknown alias {tok.value}: define it first with 'Alias: {tok.value} ...'",
                )
            return ("alias", tok.value)
        raise r.error(
            tok, "expected a label: an AP number, an alias '@a', 't', 'f', '!' or '('"
        )

    def _closed(self, opening: Token, inner: _T) -> _T:
        """``inner``, after the ``)`` that closes the ``(`` at ``opening``."""
        if self.r.accept("punct", ")") is None:
            raise self.r.error(
                self.r.peek(), f"expected ')' to close the '(' at {self.r.at(opening)}"
            )
        return inner

    # --- acceptance ---------------------------------------------------------------------------
    def _acceptance(self) -> _Acc:
        """Parse the condition; return ``"t"``, ``"f"`` or the sets of an ``Inf`` conjunction."""
        left = self._acc_and()
        while True:
            bar = self.r.accept("punct", "|")
            if bar is None:
                return left
            right = self._acc_and()
            if left == "t" or right == "t":
                left = "t"
            elif left == "f":
                left = right
            elif right == "f" or left == right:
                pass
            else:
                raise self.r.error_at(bar.offset, f"{_ACC_HELP}: a disjunction '|' is not")

    def _acc_and(self) -> _Acc:
        left = self._acc_atom()
        while self.r.accept("punct", "&"):
            right = self._acc_atom()
            if left == "f" or right == "f":
                left = "f"
            elif left == "t":
                left = right
            elif right != "t":
                assert isinstance(left, frozenset) and isinstance(right, frozenset)
                left = left | right
        return left

    def _acc_atom(self) -> _Acc:
        r = self.r
        tok = r.peek()
        if tok.kind == "ident" and tok.value in ("t", "f"):
            r.advance()
            return tok.value
        if r.accept("punct", "("):
            return self._closed(tok, self._acceptance())
        if tok.kind == "ident" and tok.value in ("Inf", "Fin"):
            r.advance()
            r.expect("punct", f"'(' after '{tok.value}'", "(")
            neg = r.accept("punct", "!")
            num = r.expect("int", "an acceptance set number")
            r.expect("punct", "')'", ")")
            index = self._set_index(num)
            if tok.value == "Fin":
                raise r.error_at(tok.offset, f"{_ACC_HELP}: Fin({num.value}) is not")
            if neg is not None:
                raise r.error_at(
                    neg.offset, f"{_ACC_HELP}: a complemented set Inf(!{num.value}) is not"
                )
            return frozenset([index])
        raise r.error(tok, "expected an acceptance condition: Inf(i), Fin(i), t, f or '('")

    def _set_index(self, tok: Token) -> int:
        """The acceptance set number of ``tok``, checked against ``Acceptance:``."""
        index = self.r.int_value(tok)
        n = self.h.n_sets
        if index >= n:
            raise self.r.error_at(
                tok.offset,
                f"acceptance set {index} out of range: 'Acceptance: {n}' declares "
                + (f"sets 0..{n - 1}" if n else "no sets"),
            )
        return index

    # --- body ---------------------------------------------------------------------------------
    def _marks(self) -> list[int] | None:
        """An acceptance signature ``{i j ...}``, or None when there is none."""
        r = self.r
        if r.accept("punct", "{") is None:
            return None
        sets: list[int] = []
        while True:
            tok = r.peek()
            if r.accept("punct", "}"):
                return sets
            if tok.kind != "int":
                raise r.error(tok, "expected an acceptance set number or '}'")
            r.advance()
            sets.append(self._set_index(tok))

    def _label(self) -> Expr | None:
        r = self.r
        if r.accept("punct", "[") is None:
            return None
        e = self._label_expr()
        r.expect("punct", "']' to close the label", "]")
        return e

    def _body(self) -> list[ParsedState]:
        r = self.r
        states: list[ParsedState] = []
        while True:
            tok = r.peek()
            if tok.kind == "end":
                r.advance()
                return states
            if not (tok.kind == "header" and tok.value == "State:"):
                what = "'State:' or '--END--'" if not states else (
                    "an edge ('[label] state'), 'State:' or '--END--'"
                )
                raise r.error(tok, f"expected {what}")
            r.advance()
            label = self._label()
            num = r.expect("int", "a state number after 'State:'")
            name = r.string_value(r.advance()) if r.peek().kind == "string" else None
            st = ParsedState(r.int_value(num), num.offset, label, name, self._marks(), [])
            while r.peek().kind == "int" or r.is_punct("["):
                st.edges.append(self._edge())
            states.append(st)

    def _edge(self) -> ParsedEdge:
        r = self.r
        label = self._label()
        dst = r.expect("int", "a destination state number after the label")
        self._no_conjunction(
            "an edge to 'i&j' is universal branching; write one edge per destination for a "
            "nondeterministic choice"
        )
        return ParsedEdge(label, r.int_value(dst), dst.offset, self._marks())


def _automata(stream: TokenStream) -> Iterator[Automaton]:
    """The automata of ``stream``, skipping the ones cut short by ``--ABORT--``."""
    while True:
        # Skip an --ABORT-- left between automata.
        while stream.toks[stream.pos].kind == "abort":
            stream.pos += 1
        if stream.toks[stream.pos].kind == "eof":
            return
        start = stream.toks[stream.pos]
        try:
            aut = _BlockParser(stream).parse()
        except Aborted as abort:
            stream.pos = stream.toks.index(abort.tok, stream.pos) + 1
            continue
        stream.starts.append(start)
        yield aut


def _checked(text: str) -> str:
    if not isinstance(text, str):
        raise TypeError(f"HOA text must be a str, got {type(text).__name__}")
    return text


def iter_hoa(text: str, source: str = "") -> Iterator[Automaton]:
    """Iterate over the automata of an HOA stream (one after another, as ``ltl2tgba -F`` prints).

    An automaton cut short by ``--ABORT--`` is skipped (the format says it should be discarded);
    reading resumes with the next ``HOA:``.

    :param text: the HOA text.
    :param source: where it came from (a file name), shown in error messages.
    :raises HOASyntaxError: bad HOA or an unsupported feature, with source, line and column.
    :raises TypeError: ``text`` is not a ``str``.
    """
    yield from _automata(TokenStream(_checked(text), source))


def from_hoa_all(text: str, source: str = "") -> list[Automaton]:
    """All automata of an HOA stream, in order (see :func:`iter_hoa`).

    Example:
        >>> two = "HOA: v1 Acceptance: 0 t --BODY-- --END-- --ABORT-- HOA: v1 States: 1 " \\
        ...       "Start: 0 AP: 0 Acceptance: 0 t --BODY-- State: 0 [t] 0 --END--"
        >>> [a.n_states for a in from_hoa_all(two)]
        [0, 1]
    """
    return list(iter_hoa(text, source))


def from_hoa(text: str, source: str = "") -> Automaton:
    """Read exactly one automaton from HOA v1 text.

    :param text: the HOA text (Büchi, generalized Büchi, ``t`` or ``f`` acceptance; state or
        edge labels, explicit or implicit; state- or transition-based marks).
    :param source: where it came from (a file name), shown in error messages.
    :returns: the automaton. Acceptance sets the condition does not use are dropped and the
        others renumbered in increasing order; with ``Acceptance: ... t`` it has
        ``n_acc == 0``. It is ``state_based`` when no edge carries marks of its own (and the
        header does not say ``trans-acc``); state names are kept.
    :raises HOASyntaxError: bad HOA, an unsupported feature, no automaton, or more than one
        (use :func:`from_hoa_all` for streams).
    :raises TypeError: ``text`` is not a ``str``.
    """
    stream = TokenStream(_checked(text), source)
    found: list[Automaton] = []
    for aut in _automata(stream):
        found.append(aut)
        if len(found) == 2:
            raise stream.error_at(
                stream.starts[1].offset,
                "expected exactly one automaton, found another one here: use from_hoa_all() "
                "to read a stream of automata",
            )
    if not found:
        aborted = any(t.kind == "abort" for t in stream.toks)
        what = "the only automaton was aborted (--ABORT--)" if aborted else "no automaton"
        raise stream.error_at(
            stream.toks[-1].offset, f"expected an automaton ('HOA: v1 ... --END--'), found {what}"
        )
    return found[0]

