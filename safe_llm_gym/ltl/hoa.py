"""Interchange formats of automata: Hanoi Omega-Automata (HOA v1) and Graphviz DOT.

Contents:

* :func:`to_hoa` -- an :class:`~safe_llm_gym.ltl.automaton.Automaton` as HOA v1 text, laid out
  as Spot's ``ltl2tgba`` prints it (explicit edge labels, state- or transition-based marks).
* :func:`from_hoa` -- read exactly one automaton from HOA v1 text.
* :func:`iter_hoa` / :func:`from_hoa_all` -- read a stream of automata (``ltl2tgba -F`` prints
  them one after another; an automaton cut short by ``--ABORT--`` is skipped).
* :func:`to_dot` -- an automaton in Graphviz DOT.
* :class:`HOASyntaxError` -- raised on bad HOA text; names the source, line and column and says
  what was expected there.

The reader implements the HOA v1 grammar (http://adl.github.io/hoaf/): header items in any
order, nested ``/* */`` comments, C-like quoted strings, several ``Start:`` lines (several
initial states), ``AP:``, ``Alias:`` (``@name``), ``Acceptance:``, ``acc-name:``, ``tool:``,
``name:``, ``properties:`` and unknown lower-case headers (ignored); a body with state labels or
explicit edge labels (Boolean expressions over AP numbers, aliases, ``t``, ``f``, ``!``, ``&``,
``|`` and parentheses) or implicit labels, state-based or transition-based acceptance marks.
Supported acceptance conditions are the ones an :class:`Automaton` represents: ``t`` (every run
accepts), ``f`` (none does) and conjunctions of ``Inf(i)`` (Büchi, generalized Büchi).
Alternation (``Start: 0&1``, an edge to ``1&2``), ``Fin``, complemented sets and disjunctions
are rejected with an error saying so. ``HOA: v1.1`` is read too (negated properties).

Example:
    >>> from safe_llm_gym.ltl.guards import Alphabet
    >>> from safe_llm_gym.ltl.automaton import Automaton
    >>> ab = Alphabet(1)
    >>> p = ab.literal(0)
    >>> gfa = Automaton(("a",), [[(p, 0, 1), (ab.negated(0), 0, 0)]], (0,), name="GFa")
    >>> print(to_hoa(gfa))
    HOA: v1
    name: "GFa"
    States: 1
    Start: 0
    AP: 1 "a"
    acc-name: Buchi
    Acceptance: 1 Inf(0)
    properties: trans-labels explicit-labels trans-acc complete deterministic
    --BODY--
    State: 0
    [0] 0 {0}
    [!0] 0
    --END--
    >>> back = from_hoa(to_hoa(gfa))
    >>> back.accepts_lasso([], [{"a"}]), back.accepts_lasso([], [set()])
    (True, False)
    >>> from_hoa("HOA: v1 States: x", source="gfa.hoa")
    Traceback (most recent call last):
    ...
    safe_llm_gym.ltl.hoa.HOASyntaxError: gfa.hoa:1:17: expected the number of states (an \
integer) after 'States:', got 'x'
      HOA: v1 States: x
                      ^
"""

from __future__ import annotations

import re
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from typing import Any

from safe_llm_gym.errors import InputError

from .automaton import Automaton
from .guards import MAX_APS, Alphabet, guard_text

__all__ = ["HOASyntaxError", "from_hoa", "from_hoa_all", "iter_hoa", "to_dot", "to_hoa"]


# --------------------------------------------------------------------------------------------
# Writing
# --------------------------------------------------------------------------------------------


def _quote(text: str) -> str:
    """A C-like double-quoted string, as HOA (and DOT) read it."""
    body = text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")
    return f'"{body}"'


def _state_marks(a: Automaton) -> list[int] | None:
    """The per-state marks when ``a`` can be printed with state-based acceptance, else None.

    An automaton flagged ``state_based`` is printed ``state-acc`` only when every state's edges
    all carry the same marks (the edges are what :meth:`Automaton.accepts_lasso` reads), so
    what is printed always means what the automaton accepts.
    """
    if not a.state_based and a.n_acc > 0:
        return None
    marks: list[int] = []
    for q, out in enumerate(a.edges):
        live = [m for g, _, m in out if g]
        if live:
            if any(m != live[0] for m in live):
                return None
            marks.append(live[0])
        else:
            marks.append(a.state_marks[q] if a.state_marks is not None else 0)
    return marks


def _acc_sig(marks: int) -> str:
    return "{" + " ".join(str(i) for i in range(marks.bit_length()) if marks >> i & 1) + "}"


def _is_deterministic(a: Automaton) -> bool:
    if len(a.initial) > 1:
        return False
    for out in a.edges:
        seen = 0
        for g, _, _ in out:
            if seen & g:
                return False
            seen |= g
    return True


def _is_complete(a: Automaton) -> bool:
    if not a.initial:
        return False
    full = a.alphabet.full
    for out in a.edges:
        union = 0
        for g, _, _ in out:
            union |= g
        if union != full:
            return False
    return True


def to_hoa(a: Automaton) -> str:
    """``a`` as HOA v1 text, laid out as Spot's ``ltl2tgba`` prints it (no final newline).

    The header has ``HOA: v1``, ``name:`` (when ``a.name`` is set), ``States:``, one ``Start:``
    per initial state, ``AP:``, ``acc-name:`` and ``Acceptance:`` (``Buchi``/``1 Inf(0)``,
    ``generalized-Buchi n``/``n Inf(0)&...&Inf(n-1)``, or ``all``/``0 t``) and the
    ``properties:`` that hold (``deterministic`` and ``complete`` only when true). Edges carry
    explicit labels over AP numbers (:func:`~safe_llm_gym.ltl.guards.guard_text`); edges with
    an empty guard are left out (they never fire). Marks go on the ``State:`` line when the
    automaton is state-based, on the edges otherwise.

    Args:
        a: the automaton.

    Returns:
        The HOA text; :func:`from_hoa` reads it back to an automaton with the same language.
    """
    k = len(a.aps)
    state_marks = _state_marks(a)
    lines = ["HOA: v1"]
    if a.name:
        lines.append(f"name: {_quote(a.name)}")
    lines.append(f"States: {a.n_states}")
    lines.extend(f"Start: {q}" for q in a.initial)
    lines.append(" ".join([f"AP: {k}", *(_quote(p) for p in a.aps)]))
    if a.n_acc == 0:
        lines += ["acc-name: all", "Acceptance: 0 t"]
    elif a.n_acc == 1:
        lines += ["acc-name: Buchi", "Acceptance: 1 Inf(0)"]
    else:
        cond = "&".join(f"Inf({i})" for i in range(a.n_acc))
        lines += [f"acc-name: generalized-Buchi {a.n_acc}", f"Acceptance: {a.n_acc} {cond}"]
    props = ["trans-labels", "explicit-labels", "state-acc" if state_marks is not None else
             "trans-acc"]
    if _is_complete(a):
        props.append("complete")
    if _is_deterministic(a):
        props.append("deterministic")
    lines.append("properties: " + " ".join(props))
    lines.append("--BODY--")
    names = a.state_names
    for q, out in enumerate(a.edges):
        head = f"State: {q}"
        if names is not None and q < len(names) and names[q]:
            head += f" {_quote(names[q])}"
        if state_marks is not None and state_marks[q] and a.n_acc:
            head += " " + _acc_sig(state_marks[q])
        lines.append(head)
        for g, d, m in out:
            if not g:
                continue
            edge = f"[{guard_text(g, k)}] {d}"
            if state_marks is None and m:
                edge += " " + _acc_sig(m)
            lines.append(edge)
    lines.append("--END--")
    return "\n".join(lines)


def _dot_quote(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def to_dot(a: Automaton, state_attrs: Mapping[int, Mapping[str, str]] | None = None) -> str:
    """``a`` in Graphviz DOT (no final newline), for ``dot -Tsvg``.

    States are circles labelled with their number (and name); an invisible node points at each
    initial state; edge labels are guards over the AP names (``a & !b``) followed by the
    acceptance sets they belong to (``{0}``). With state-based acceptance the marks go on the
    states, and the accepting states of a Büchi automaton are drawn as double circles.

    Args:
        a: the automaton.
        state_attrs: extra DOT attributes per state number (e.g. ``{2: {"fillcolor": "red",
            "style": "filled"}}``), added to the state's node.

    Example:
        >>> from safe_llm_gym.ltl.guards import Alphabet
        >>> ab = Alphabet(1)
        >>> a = Automaton(("a",), [[(ab.literal(0), 0, 1)]], (0,), state_based=True)
        >>> print(to_dot(a))
        digraph "" {
          rankdir=LR
          node [shape="circle"]
          I0 [label="", style=invis, width=0]
          I0 -> 0
          0 [label="0\\n{0}", shape="doublecircle"]
          0 -> 0 [label="a"]
        }
    """
    k = len(a.aps)
    state_marks = _state_marks(a)

    def ap_name(i: int) -> str:
        name = a.aps[i]
        return name if re.fullmatch(r"[A-Za-z_][A-Za-z0-9_.]*", name) else _quote(name)

    lines = [f"digraph {_dot_quote(a.name)} {{", "  rankdir=LR"]
    if a.name:
        lines += [f"  label={_dot_quote(a.name)}", '  labelloc="t"']
    lines.append('  node [shape="circle"]')
    for j, q in enumerate(a.initial):
        lines += [f'  I{j} [label="", style=invis, width=0]', f"  I{j} -> {q}"]
    names = a.state_names
    for q, out in enumerate(a.edges):
        label = str(q)
        if names is not None and q < len(names) and names[q]:
            label += "\n" + names[q]
        attrs = ""
        if state_marks is not None and state_marks[q] and a.n_acc:
            label += "\n" + _acc_sig(state_marks[q])
            if a.n_acc == 1:
                attrs = ', shape="doublecircle"'
        for key, value in (state_attrs or {}).get(q, {}).items():
            attrs += f", {key}={_dot_quote(value)}"
        lines.append(f"  {q} [label={_dot_quote(label)}{attrs}]")
        for g, d, m in out:
            if not g:
                continue
            text = guard_text(g, k, names=ap_name, conj=" & ", disj=" | ")
            if state_marks is None and m:
                text += "\n" + _acc_sig(m)
            lines.append(f"  {q} -> {d} [label={_dot_quote(text)}]")
    lines.append("}")
    return "\n".join(lines)


# --------------------------------------------------------------------------------------------
# Reading: errors and tokens
# --------------------------------------------------------------------------------------------


class HOASyntaxError(InputError):
    """HOA text that cannot be read.

    The message is ``SOURCE:LINE:COLUMN: what was expected``, followed by the offending line
    and a caret under the column.

    Attributes:
        source: where the text came from (a file name), or ``"<hoa>"``.
        line: 1-based line number.
        column: 1-based column number.
        expected: the message without location.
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
class _Tok:
    kind: str  # "header", "ident", "int", "string", "alias", "punct", "body", "end", "abort",
    #            "eof"
    value: str
    offset: int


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


def _describe(tok: _Tok) -> str:
    if tok.kind == "eof":
        return "the end of the text"
    text = tok.value if len(tok.value) <= 40 else tok.value[:37] + "..."
    return repr(text)


class _Reader:
    """Tokenizer and recursive-descent parser over one HOA text (possibly several automata)."""

    def __init__(self, text: str, source: str) -> None:
        self.text = text
        self.source = source
        self._line_starts = [0] + [m.end() for m in re.finditer("\n", text)]
        self.toks = self._tokenize()
        self.pos = 0
        self.starts: list[_Tok] = []  # first token of each automaton read

    # --- positions and errors ---------------------------------------------------------------
    def where(self, offset: int) -> tuple[int, int]:
        lo, hi = 0, len(self._line_starts) - 1
        while lo < hi:
            mid = (lo + hi + 1) // 2
            if self._line_starts[mid] <= offset:
                lo = mid
            else:
                hi = mid - 1
        return lo + 1, offset - self._line_starts[lo] + 1

    def error_at(self, offset: int, message: str) -> HOASyntaxError:
        line, col = self.where(offset)
        return HOASyntaxError(self.source, line, col, message, self.text)

    def error(self, tok: _Tok, expected: str) -> HOASyntaxError:
        return self.error_at(tok.offset, f"{expected}, got {_describe(tok)}")

    # --- tokens -------------------------------------------------------------------------------
    def _tokenize(self) -> list[_Tok]:
        text, n, i = self.text, len(self.text), 0
        toks: list[_Tok] = []
        while True:
            while i < n:
                m = _SPACE.match(text, i)
                if m:
                    i = m.end()
                    continue
                if text.startswith("/*", i):
                    i = self._skip_comment(i)
                    continue
                break
            if i >= n:
                toks.append(_Tok("eof", "", n))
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
            kind = m.lastgroup or ""
            toks.append(_Tok(kind, m.group(), i))
            i = m.end()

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

    def peek(self) -> _Tok:
        tok = self.toks[self.pos]
        if tok.kind == "abort":
            raise _Aborted(tok)
        return tok

    def advance(self) -> _Tok:
        tok = self.peek()
        if tok.kind != "eof":
            self.pos += 1
        return tok

    def accept(self, kind: str, value: str | None = None) -> _Tok | None:
        tok = self.peek()
        if tok.kind == kind and (value is None or tok.value == value):
            self.pos += 1
            return tok
        return None

    def expect(self, kind: str, expected: str, value: str | None = None) -> _Tok:
        tok = self.accept(kind, value)
        if tok is None:
            raise self.error(self.peek(), f"expected {expected}")
        return tok

    def string_value(self, tok: _Tok) -> str:
        raw = tok.value[1:-1]
        return re.sub(r"\\(.)", lambda m: _ESCAPES.get(m.group(1), m.group(1)), raw, flags=re.S)

    def int_value(self, tok: _Tok) -> int:
        value = int(tok.value)
        if value >= 2**31:
            raise self.error_at(tok.offset, f"integer {tok.value} too large (HOA allows < 2**31)")
        return value

    # --- the stream ---------------------------------------------------------------------------
    def automata(self) -> Iterator[Automaton]:
        while True:
            # Skip an --ABORT-- left between automata.
            while self.toks[self.pos].kind == "abort":
                self.pos += 1
            if self.toks[self.pos].kind == "eof":
                return
            start = self.toks[self.pos]
            try:
                aut = _AutomatonParser(self).parse()
            except _Aborted as abort:
                self.pos = self.toks.index(abort.tok, self.pos) + 1
                continue
            self.starts.append(start)
            yield aut


class _Aborted(Exception):
    def __init__(self, tok: _Tok) -> None:
        super().__init__("--ABORT--")
        self.tok = tok


# --------------------------------------------------------------------------------------------
# Reading: one automaton
# --------------------------------------------------------------------------------------------

# Label expressions before the APs are known (the header's items come in any order):
# ("t",) ("f",) ("ap", i, offset) ("alias", name) ("not", e) ("and", e1, e2) ("or", e1, e2)
_Expr = tuple[Any, ...]

_ACC_HELP = (
    "only Büchi and generalized Büchi acceptance are supported (a conjunction of Inf(i), "
    "or t or f)"
)


@dataclass
class _Edge:
    label: _Expr | None
    dst: int
    dst_offset: int
    marks: list[int] | None


@dataclass
class _State:
    number: int
    offset: int
    label: _Expr | None
    name: str | None
    marks: list[int] | None
    edges: list[_Edge]


class _AutomatonParser:
    """Parses one ``HOA: ... --END--`` block from a :class:`_Reader`'s current position."""

    _ONCE = ("States:", "AP:", "Acceptance:", "acc-name:", "tool:", "name:")

    def __init__(self, reader: _Reader) -> None:
        self.r = reader
        self.n_states: int | None = None
        self.n_states_tok: _Tok | None = None
        self.starts: list[tuple[int, int]] = []  # (state, offset)
        self.aps: list[str] | None = None
        self.aliases: dict[str, _Expr] = {}
        self.n_sets = 0
        self.acceptance: str | frozenset[int] | None = None  # "t", "f" or the Inf sets
        self.acc_name: list[str] = []
        self.name = ""
        self.tool: list[str] = []
        self.properties: set[str] = set()
        self.seen: dict[str, int] = {}

    # --- header -------------------------------------------------------------------------------
    def parse(self) -> Automaton:
        r = self.r
        first = r.peek()
        if not (first.kind == "header" and first.value == "HOA:"):
            raise r.error(first, "expected 'HOA:' to start an automaton")
        r.advance()
        version = r.peek()
        if version.kind != "ident" or version.value not in ("v1", "v1.1"):
            raise r.error(version, "expected the format version 'v1' after 'HOA:'")
        r.advance()
        self.version = version.value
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
            if tok.value in self._ONCE:
                if tok.value in self.seen:
                    line, col = r.where(self.seen[tok.value])
                    raise r.error_at(
                        tok.offset,
                        f"header {tok.value!r} given twice (first at line {line}, "
                        f"column {col}); it may appear at most once",
                    )
                self.seen[tok.value] = tok.offset
            self._header_item(tok)
        if self.acceptance is None:
            raise r.error_at(
                r.toks[r.pos - 1].offset,
                "expected an 'Acceptance:' header before '--BODY--' (it is mandatory in HOA, "
                "e.g. 'Acceptance: 1 Inf(0)' for Büchi)",
            )
        states = self._body()
        return self._build(states)

    def _header_item(self, tok: _Tok) -> None:
        r = self.r
        name = tok.value
        if name == "States:":
            arg = r.peek()
            if arg.kind != "int":
                raise r.error(arg, "expected the number of states (an integer) after 'States:'")
            r.advance()
            self.n_states = r.int_value(arg)
            self.n_states_tok = arg
        elif name == "Start:":
            arg = r.expect("int", "an initial state number after 'Start:'")
            self.starts.append((r.int_value(arg), arg.offset))
            amp = r.accept("punct", "&")
            if amp is not None:
                raise r.error_at(
                    amp.offset,
                    "alternating automata are not supported: 'Start: i&j' starts in a "
                    "conjunction of states (universal branching); give each initial state its "
                    "own 'Start:' line for a nondeterministic choice",
                )
        elif name == "AP:":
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
                    f"expected {count} quoted AP names after 'AP: {count}' (found "
                    f"{len(names)})",
                )
            if count > MAX_APS:
                raise r.error_at(
                    arg.offset,
                    f"{count} atomic propositions: at most {MAX_APS} are supported",
                )
            self.aps = names
        elif name == "Alias:":
            alias = r.expect("alias", "an alias name such as '@a' after 'Alias:'")
            if alias.value in self.aliases:
                raise r.error_at(alias.offset, f"alias {alias.value} is defined twice")
            self.aliases[alias.value] = self._label_expr()
        elif name == "Acceptance:":
            arg = r.expect("int", "the number of acceptance sets after 'Acceptance:'")
            self.n_sets = r.int_value(arg)
            self.acceptance = self._acceptance()
        elif name == "acc-name:":
            r.expect("ident", "an acceptance name such as 'Buchi' after 'acc-name:'")
            self.acc_name = [r.toks[r.pos - 1].value]
            while r.peek().kind in ("ident", "int"):
                self.acc_name.append(r.advance().value)
        elif name == "tool:":
            s = r.expect("string", "the tool's name as a quoted string after 'tool:'")
            self.tool = [r.string_value(s)]
            if r.peek().kind == "string":
                self.tool.append(r.string_value(r.advance()))
        elif name == "name:":
            s = r.expect("string", "the automaton's name as a quoted string after 'name:'")
            self.name = r.string_value(s)
        elif name == "properties:":
            while True:
                tok2 = r.peek()
                if tok2.kind == "ident":
                    self.properties.add(r.advance().value)
                elif tok2.kind == "punct" and tok2.value == "!" and self.version == "v1.1":
                    r.advance()
                    r.expect("ident", "a property name after '!'")
                else:
                    break
        else:
            if name[0].isupper():
                raise r.error_at(
                    tok.offset,
                    f"unsupported header {name!r}: header items starting with an upper-case "
                    "letter change the automaton's meaning and this reader does not know it",
                )
            while r.peek().kind in ("ident", "int", "string"):
                r.advance()

    # --- label expressions --------------------------------------------------------------------
    def _label_expr(self) -> _Expr:
        left = self._label_and()
        while self.r.accept("punct", "|"):
            left = ("or", left, self._label_and())
        return left

    def _label_and(self) -> _Expr:
        left = self._label_atom()
        while self.r.accept("punct", "&"):
            left = ("and", left, self._label_atom())
        return left

    def _label_atom(self) -> _Expr:
        r = self.r
        tok = r.peek()
        if tok.kind == "punct" and tok.value == "!":
            r.advance()
            return ("not", self._label_atom())
        if tok.kind == "punct" and tok.value == "(":
            r.advance()
            inner = self._label_expr()
            if r.accept("punct", ")") is None:
                raise r.error(r.peek(), f"expected ')' to close the '(' at {self._at(tok)}")
            return inner
        if tok.kind == "int":
            r.advance()
            return ("ap", r.int_value(tok), tok.offset)
        if tok.kind == "ident" and tok.value in ("t", "f"):
            r.advance()
            return (tok.value,)
        if tok.kind == "alias":
            r.advance()
            if tok.value not in self.aliases:
                raise r.error_at(
                    tok.offset,
                    f"unknown alias {tok.value}: define it first with 'Alias: {tok.value} ...'",
                )
            return ("alias", tok.value)
        raise r.error(
            tok, "expected a label: an AP number, an alias '@a', 't', 'f', '!' or '('"
        )

    def _at(self, tok: _Tok) -> str:
        line, col = self.r.where(tok.offset)
        return f"line {line}, column {col}"

    def _guard(self, e: _Expr, ab: Alphabet) -> int:
        kind = e[0]
        if kind == "t":
            return ab.full
        if kind == "f":
            return 0
        if kind == "ap":
            if e[1] >= ab.k:
                raise self.r.error_at(
                    e[2],
                    f"atomic proposition {e[1]} out of range: 'AP:' declares {ab.k} "
                    f"(numbers 0..{ab.k - 1})" if ab.k else
                    f"atomic proposition {e[1]} out of range: no 'AP:' header declares any",
                )
            return ab.literal(e[1])
        if kind == "alias":
            return self._guard(self.aliases[e[1]], ab)
        if kind == "not":
            return ab.full ^ self._guard(e[1], ab)
        if kind == "and":
            return self._guard(e[1], ab) & self._guard(e[2], ab)
        return self._guard(e[1], ab) | self._guard(e[2], ab)

    # --- acceptance ---------------------------------------------------------------------------
    def _acceptance(self) -> str | frozenset[int]:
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

    def _acc_and(self) -> str | frozenset[int]:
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

    def _acc_atom(self) -> str | frozenset[int]:
        r = self.r
        tok = r.peek()
        if tok.kind == "ident" and tok.value in ("t", "f"):
            r.advance()
            return tok.value
        if tok.kind == "punct" and tok.value == "(":
            r.advance()
            inner = self._acceptance()
            if r.accept("punct", ")") is None:
                raise r.error(r.peek(), f"expected ')' to close the '(' at {self._at(tok)}")
            return inner
        if tok.kind == "ident" and tok.value in ("Inf", "Fin"):
            r.advance()
            r.expect("punct", f"'(' after '{tok.value}'", "(")
            neg = r.accept("punct", "!")
            num = r.expect("int", "an acceptance set number")
            r.expect("punct", "')'", ")")
            index = r.int_value(num)
            if index >= self.n_sets:
                raise r.error_at(
                    num.offset,
                    f"acceptance set {index} out of range: 'Acceptance: {self.n_sets}' declares "
                    f"sets 0..{self.n_sets - 1}" if self.n_sets else
                    f"acceptance set {index} out of range: 'Acceptance: 0' declares no sets",
                )
            if tok.value == "Fin":
                raise r.error_at(tok.offset, f"{_ACC_HELP}: Fin({num.value}) is not")
            if neg is not None:
                raise r.error_at(
                    neg.offset, f"{_ACC_HELP}: a complemented set Inf(!{num.value}) is not"
                )
            return frozenset([index])
        raise r.error(tok, "expected an acceptance condition: Inf(i), Fin(i), t, f or '('")

    # --- body ---------------------------------------------------------------------------------
    def _acc_sig(self) -> list[int] | None:
        r = self.r
        if r.accept("punct", "{") is None:
            return None
        sets: list[int] = []
        while True:
            tok = r.peek()
            if tok.kind == "punct" and tok.value == "}":
                r.advance()
                return sets
            if tok.kind != "int":
                raise r.error(tok, "expected an acceptance set number or '}'")
            r.advance()
            index = r.int_value(tok)
            if index >= self.n_sets:
                raise r.error_at(
                    tok.offset,
                    f"acceptance set {index} out of range: 'Acceptance: {self.n_sets}' declares "
                    + (f"sets 0..{self.n_sets - 1}" if self.n_sets else "no sets"),
                )
            sets.append(index)

    def _label(self) -> _Expr | None:
        r = self.r
        if r.accept("punct", "[") is None:
            return None
        e = self._label_expr()
        r.expect("punct", "']' to close the label", "]")
        return e

    def _body(self) -> list[_State]:
        r = self.r
        states: list[_State] = []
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
            marks = self._acc_sig()
            st = _State(r.int_value(num), num.offset, label, name, marks, [])
            while True:
                nxt = r.peek()
                if nxt.kind == "int" or (nxt.kind == "punct" and nxt.value == "["):
                    elabel = self._label()
                    dst = r.expect("int", "a destination state number after the label")
                    amp = r.accept("punct", "&")
                    if amp is not None:
                        raise r.error_at(
                            amp.offset,
                            "alternating automata are not supported: an edge to 'i&j' is "
                            "universal branching; write one edge per destination for a "
                            "nondeterministic choice",
                        )
                    st.edges.append(_Edge(elabel, r.int_value(dst), dst.offset, self._acc_sig()))
                else:
                    break
            states.append(st)

    # --- assembling -------------------------------------------------------------------------
    def _build(self, states: list[_State]) -> Automaton:
        r = self.r
        aps = self.aps or []
        ab = Alphabet(len(aps))
        # Number of states: the header's, else one past the largest number used.
        if self.n_states is not None:
            n = self.n_states
            where = "'States: " + str(n) + "' declares " + (
                f"states 0..{n - 1}" if n else "no states"
            )
            for q, off in self.starts:
                if q >= n:
                    raise r.error_at(off, f"initial state {q} out of range: {where}")
            for st in states:
                if st.number >= n:
                    raise r.error_at(st.offset, f"state {st.number} out of range: {where}")
                for e in st.edges:
                    if e.dst >= n:
                        raise r.error_at(e.dst_offset, f"destination {e.dst} out of range: {where}")
        else:
            used = [q for q, _ in self.starts] + [st.number for st in states]
            used += [e.dst for st in states for e in st.edges]
            n = max(used) + 1 if used else 0
        by_number: dict[int, _State] = {}
        for st in states:
            if st.number in by_number:
                first = by_number[st.number]
                line, col = r.where(first.offset)
                raise r.error_at(
                    st.offset,
                    f"state {st.number} is defined twice (first at line {line}, column {col})",
                )
            by_number[st.number] = st

        acc = self.acceptance
        if isinstance(acc, frozenset):
            order = sorted(acc)
            bit = {s: 1 << i for i, s in enumerate(order)}
            n_acc = len(order)
        else:
            bit = {}
            n_acc = 0 if acc == "t" else 1  # "f": one set no edge belongs to -- nothing accepts

        def mask(sets: list[int] | None) -> int:
            m = 0
            for s in sets or ():
                m |= bit.get(s, 0)
            return m

        edge_marks_given = any(e.marks is not None for st in states for e in st.edges)
        state_based = not edge_marks_given and "trans-acc" not in self.properties
        edges: list[list[tuple[int, int, int]]] = [[] for _ in range(n)]
        state_marks = [0] * n
        names: list[str] = [""] * n
        for q, st in by_number.items():
            smarks = mask(st.marks)
            state_marks[q] = smarks
            if st.name is not None:
                names[q] = st.name
            labelled = [e.label is not None for e in st.edges]
            if st.label is not None:
                if any(labelled):
                    bad = st.edges[labelled.index(True)]
                    raise r.error_at(
                        bad.dst_offset,
                        f"state {q} has a state label, so its edges must not have labels",
                    )
                guard = self._guard(st.label, ab)
                guards = [guard] * len(st.edges)
            elif all(labelled):
                guards = [self._guard(e.label, ab) for e in st.edges]  # type: ignore[arg-type]
            elif any(labelled):
                bad = st.edges[labelled.index(False)]
                raise r.error_at(
                    bad.dst_offset,
                    f"edge of state {q} without a label: when one edge of a state has a label, "
                    "all must (write '[t]' for 'always')",
                )
            else:  # implicit labels: edge i reads letter i
                if len(st.edges) != ab.size:
                    raise r.error_at(
                        st.offset,
                        f"state {q} has {len(st.edges)} unlabelled edges: implicit labels need "
                        f"exactly {ab.size} (2**{ab.k} for {ab.k} APs); label the edges "
                        "('[0&!1] 2') or list one destination per letter",
                    )
                guards = [1 << i for i in range(ab.size)]
            for g, e in zip(guards, st.edges, strict=True):
                edges[q].append((g, e.dst, smarks | mask(e.marks)))
        return Automaton(
            tuple(aps),
            edges,
            tuple(dict.fromkeys(q for q, _ in self.starts)),  # repeated Start: lines once
            n_acc=n_acc,
            state_based=state_based,
            name=self.name,
            state_names=names if any(names) else None,
            state_marks=state_marks if state_based else None,
        )


# --------------------------------------------------------------------------------------------
# Public reading API
# --------------------------------------------------------------------------------------------


def iter_hoa(text: str, source: str = "") -> Iterator[Automaton]:
    """Iterate over the automata of an HOA stream (one after another, as ``ltl2tgba -F`` prints).

    An automaton cut short by ``--ABORT--`` is skipped (the format says it should be discarded);
    reading resumes with the next ``HOA:``.

    Args:
        text: the HOA text.
        source: where it came from (a file name), shown in error messages.

    Raises:
        HOASyntaxError: bad HOA or an unsupported feature, with source, line and column.
    """
    if not isinstance(text, str):
        raise TypeError(f"HOA text must be a str, got {type(text).__name__}")
    yield from _Reader(text, source).automata()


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

    Args:
        text: the HOA text (Büchi, generalized Büchi, ``t`` or ``f`` acceptance; state or edge
            labels, explicit or implicit; state- or transition-based marks).
        source: where it came from (a file name), shown in error messages.

    Returns:
        The automaton. Acceptance sets the condition does not use are dropped and the others
        renumbered in increasing order; with ``Acceptance: ... t`` it has ``n_acc == 0``. It is
        ``state_based`` when no edge carries marks of its own (and the header does not say
        ``trans-acc``); state names are kept.

    Raises:
        HOASyntaxError: bad HOA, an unsupported feature, no automaton, or more than one (use
            :func:`from_hoa_all` for streams).
    """
    if not isinstance(text, str):
        raise TypeError(f"HOA text must be a str, got {type(text).__name__}")
    reader = _Reader(text, source)
    found: list[Automaton] = []
    for aut in reader.automata():
        found.append(aut)
        if len(found) == 2:
            tok = reader.starts[1]
            raise reader.error_at(
                tok.offset,
                "expected exactly one automaton, found another one here: use from_hoa_all() "
                "to read a stream of automata",
            )
    if not found:
        aborted = any(t.kind == "abort" for t in reader.toks)
        tok = reader.toks[-1]
        what = "the only automaton was aborted (--ABORT--)" if aborted else "no automaton"
        raise reader.error_at(
            tok.offset, f"expected an automaton ('HOA: v1 ... --END--'), found {what}"
        )
    return found[0]
