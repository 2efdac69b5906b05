"""Write automata as Hanoi Omega-Automata (HOA v1) text and as Graphviz DOT.

Contents:

* :func:`to_hoa` -- an :class:`~safe_llm_gym.ltl.automaton.Automaton` as HOA v1 text, laid out
  as Spot's ``ltl2tgba`` prints it (explicit edge labels, state- or transition-based marks).
* :func:`to_dot` -- an automaton in Graphviz DOT.

Example:
    >>> from safe_llm_gym.ltl.guards import Alphabet
    >>> ab = Alphabet(1)
    >>> fa = Automaton(("a",), [[(ab.literal(0), 1, 0), (ab.negated(0), 0, 0)], [(ab.full, 1, 1)]],
    ...                (0,), state_based=True, name="Fa")
    >>> print(to_hoa(fa))
    HOA: v1
    name: "Fa"
    States: 2
    Start: 0
    AP: 1 "a"
    acc-name: Buchi
    Acceptance: 1 Inf(0)
    properties: trans-labels explicit-labels state-acc complete deterministic
    --BODY--
    State: 0
    [0] 1
    [!0] 0
    State: 1 {0}
    [t] 1
    --END--
"""

from __future__ import annotations

import re
from collections.abc import Mapping

from .automaton import Automaton
from .guards import guard_text

__all__ = ["to_dot", "to_hoa"]


def _quote(text: str) -> str:
    """A C-like double-quoted string, as HOA and DOT read it."""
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

    :param a: the automaton.
    :returns: the HOA text; :func:`~safe_llm_gym.ltl.hoa_parse.from_hoa` reads it back to an
        automaton with the same language.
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


def to_dot(a: Automaton, state_attrs: Mapping[int, Mapping[str, str]] | None = None) -> str:
    """``a`` in Graphviz DOT (no final newline), for ``dot -Tsvg``.

    States are circles labelled with their number (and name); an invisible node points at each
    initial state; edge labels are guards over the AP names (``a & !b``) followed by the
    acceptance sets they belong to (``{0}``). With state-based acceptance the marks go on the
    states, and the accepting states of a Büchi automaton are drawn as double circles.

    :param a: the automaton.
    :param state_attrs: extra DOT attributes per state number (e.g. ``{2: {"fillcolor": "red",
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

    lines = [f"digraph {_quote(a.name)} {{", "  rankdir=LR"]
    if a.name:
        lines += [f"  label={_quote(a.name)}", '  labelloc="t"']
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
            attrs += f", {key}={_quote(value)}"
        lines.append(f"  {q} [label={_quote(label)}{attrs}]")
        for g, d, m in out:
            if not g:
                continue
            text = guard_text(g, k, names=ap_name, conj=" & ", disj=" | ")
            if state_marks is None and m:
                text += "\n" + _acc_sig(m)
            lines.append(f"  {q} -> {d} [label={_quote(text)}]")
    lines.append("}")
    return "\n".join(lines)
