"""The ``safe-llm-gym ltl`` commands: automata, monitors and diagnostics of formulas.

* ``safe-llm-gym ltl translate FORMULA...`` -- the Büchi automaton of each formula as HOA v1,
  as ``ltl2tgba -B`` prints it; ``-F FILE`` reads one formula a line (blank lines and lines
  starting with ``#`` are skipped; ``-`` is standard input), the automata one after another;
  ``--generalized`` gives the transition-based generalized Büchi automaton (``ltl2tgba``),
  ``--monitor`` the violation monitor (``ltl2tgba -M -D``), ``--dot`` Graphviz instead of HOA.
  Usable as an ``ltlcross`` translator: ``ltlcross 'safe-llm-gym ltl translate %f >%O' ...``.
* ``safe-llm-gym ltl monitor FORMULA [--hoa|--dot|--table]`` -- the minimal three-valued (LTL3)
  monitor with the verdict of each state.
* ``safe-llm-gym ltl check FORMULA...`` -- what :func:`safe_llm_gym.ltl.diagnose` says about
  each formula as a safety rule.

Exit status: 0 on success; 1 when ``ltl check`` reports an error-level diagnosis (e.g. an
unsatisfiable rule); 2 on bad usage, an unreadable file or a formula that does not parse (the
message with the caret goes to standard error, no traceback).

This module imports only the formal core (:mod:`safe_llm_gym.ltl`), and that only when a
command runs, so ``ltlcross`` can call the translator quickly.

Example:
    >>> from safe_llm_gym.cli import build_parser
    >>> build_parser(["ltl"]).parse_args(["ltl", "check", "G a"]).func.__name__
    'cmd_ltl_check'
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Iterator, Sequence
from typing import TYPE_CHECKING, TextIO

from safe_llm_gym.cli.usage import UsageError, command, print_error

if TYPE_CHECKING:
    from safe_llm_gym.ltl import Automaton, Formula, Monitor

__all__ = ["add_ltl_commands", "cmd_ltl_check", "cmd_ltl_monitor", "cmd_ltl_translate"]


# --------------------------------------------------------------------------------------------
# Formula input
# --------------------------------------------------------------------------------------------


def _formula_lines(path: str) -> Iterator[tuple[str, str]]:
    """``(source, text)`` for each formula line of ``path`` (``-``: standard input)."""
    try:
        if path == "-":
            lines = sys.stdin.read().splitlines()
        else:
            with open(path, encoding="utf-8") as fh:
                lines = fh.read().splitlines()
    except OSError as exc:
        raise UsageError(f"cannot read formulas from {path!r}: {exc.strerror or exc}") from exc
    name = "<stdin>" if path == "-" else path
    for number, line in enumerate(lines, start=1):
        text = line.strip()
        if text and not text.startswith("#"):
            yield f"{name}:{number}", text


def _formula_inputs(args: argparse.Namespace) -> list[tuple[str, str]]:
    """The ``(source, text)`` pairs of the positional formulas, ``-f`` and ``-F`` in order."""
    inputs: list[tuple[str, str]] = [("", text) for text in args.formulas]
    inputs += [("", text) for text in getattr(args, "formula", None) or []]
    for path in getattr(args, "file", None) or []:
        inputs.extend(_formula_lines(path))
    if not inputs:
        raise UsageError("no formula given: pass FORMULA, -f FORMULA or -F FILE")
    return inputs


def _each_formula(
    args: argparse.Namespace, out: TextIO, emit: Callable[[Formula, TextIO], int]
) -> int:
    """Parse every input formula and call ``emit`` on it; bad ones are reported and skipped.

    Returns the worst exit status: 2 when a formula did not parse or could not be handled.
    """
    from safe_llm_gym.ltl import LTLSyntaxError, parse

    status = 0
    for source, text in _formula_inputs(args):
        try:
            f = parse(text, source=source)
            status = max(status, emit(f, out))
        except LTLSyntaxError as exc:
            print_error(str(exc))
            status = 2
        except ValueError as exc:  # e.g. more APs than an automaton may have
            where = f"{source}: " if source else ""
            print_error(f"{where}{exc}")
            status = 2
        out.flush()
    return status


# --------------------------------------------------------------------------------------------
# ltl translate
# --------------------------------------------------------------------------------------------


def _named(a: Automaton, f: Formula) -> Automaton:
    if not a.name:
        a = a.copy()
        a.name = str(f)
    return a


@command
def cmd_ltl_translate(args: argparse.Namespace) -> int:
    """``safe-llm-gym ltl translate``: automata of formulas, as HOA (or DOT)."""
    from safe_llm_gym.ltl import translate, violation_monitor

    if args.deterministic and not args.monitor:
        raise UsageError(
            "-D/--deterministic is only available with --monitor (monitors are deterministic; "
            "the Büchi automata are not in general)"
        )

    def emit(f: Formula, out: TextIO) -> int:
        if args.monitor:
            a = violation_monitor(f, max_states=args.max_states, timeout=args.timeout)
        else:
            a = translate(f, acceptance="generalized" if args.generalized else "buchi",
                          max_states=args.max_states, timeout=args.timeout)
        a = _named(a, f)
        out.write((a.to_dot() if args.dot else a.to_hoa()) + "\n")
        return 0

    return _each_formula(args, sys.stdout, emit)


# --------------------------------------------------------------------------------------------
# ltl monitor
# --------------------------------------------------------------------------------------------

_TABLE_MAX_APS = 6
_VERDICT_DOT = {
    "VIOLATED": {"style": "filled", "fillcolor": "#f4cccc"},
    "SATISFIED": {"style": "filled", "fillcolor": "#d9ead3"},
}


def _letter_label(letter: int, aps: Sequence[str]) -> str:
    return "{" + ",".join(a for i, a in enumerate(aps) if letter >> i & 1) + "}"


def _monitor_rows(m: Monitor) -> list[list[int]]:
    """The successor of every state on every letter."""
    size = 1 << len(m.aps)
    if m.table is not None:
        rows: list[list[int]] = m.table.tolist()
        return rows
    return [[m.step(q, x) for x in range(size)] for q in range(m.n_states)]


def _monitor_text(m: Monitor) -> str:
    from safe_llm_gym.ltl.guards import guard_text

    k = len(m.aps)

    def name(i: int) -> str:
        return m.aps[i]

    lines = [
        f"LTL3 monitor of {str(m.formula)!r}",
        f"APs: {' '.join(m.aps) if m.aps else '(none)'}",
        f"{m.n_states} state{'s' if m.n_states != 1 else ''}, initial state {m.initial}",
    ]
    for q in range(m.n_states):
        lines.append(f"state {q}  {m.verdict(q).name}")
        for g, d in m.transitions[q]:
            lines.append(f"  [{guard_text(g, k, names=name, conj=' & ')}] -> {d}")
    return "\n".join(lines)


def _monitor_table(m: Monitor) -> str:
    k = len(m.aps)
    if k > _TABLE_MAX_APS:
        raise UsageError(
            f"--table prints one column per letter (2**{k} = {1 << k} for {k} APs); with more "
            f"than {_TABLE_MAX_APS} APs use the default listing or --hoa"
        )
    rows = _monitor_rows(m)
    header = ["state", "verdict"] + [_letter_label(x, m.aps) for x in range(1 << k)]
    body = [[str(q), m.verdict(q).name] + [str(d) for d in rows[q]] for q in range(m.n_states)]
    widths = [max(len(r[c]) for r in [header, *body]) for c in range(len(header))]
    lines = [f"LTL3 monitor of {str(m.formula)!r}; initial state {m.initial}; letter bit i = "
             f"AP i of {', '.join(m.aps) if m.aps else '(none)'}"]
    for r in [header, *body]:
        lines.append("  ".join(cell.ljust(w) for cell, w in zip(r, widths, strict=True)).rstrip())
    return "\n".join(lines)


@command
def cmd_ltl_monitor(args: argparse.Namespace) -> int:
    """``safe-llm-gym ltl monitor``: the LTL3 monitor of a formula."""
    from safe_llm_gym.ltl import build_monitor

    def emit(f: Formula, out: TextIO) -> int:
        m = build_monitor(f, max_states=args.max_states, timeout=args.timeout)
        if args.output in ("hoa", "dot"):
            a = _named(m.to_automaton(), f)
            a.state_names = [m.verdict(q).name for q in range(m.n_states)]
        if args.output == "hoa":
            text = a.to_hoa()
        elif args.output == "dot":
            from safe_llm_gym.ltl.hoa import to_dot

            colours = {q: _VERDICT_DOT[m.verdict(q).name] for q in range(m.n_states)
                       if m.verdict(q).name in _VERDICT_DOT}
            text = to_dot(a, state_attrs=colours)
        elif args.output == "table":
            text = _monitor_table(m)
        else:
            text = _monitor_text(m)
        out.write(text + "\n")
        return 0

    return _each_formula(args, sys.stdout, emit)


# --------------------------------------------------------------------------------------------
# ltl check
# --------------------------------------------------------------------------------------------


def _yes(flag: bool) -> str:
    return "yes" if flag else "no"


@command
def cmd_ltl_check(args: argparse.Namespace) -> int:
    """``safe-llm-gym ltl check``: diagnostics of formulas as safety rules."""
    from safe_llm_gym.ltl import diagnose

    first = [True]

    def emit(f: Formula, out: TextIO) -> int:
        d = diagnose(f, max_states=args.max_states, timeout=args.timeout)
        if not first[0]:
            out.write("\n")
        first[0] = False
        classes = [c for c in ("safety", "guarantee", "obligation", "recurrence",
                               "persistence", "reactivity") if c in d.classes]
        out.write(
            f"formula: {d.formula}\n"
            f"satisfiable: {_yes(d.satisfiable)}\n"
            f"valid: {_yes(d.valid)}\n"
            f"can be violated at run time: {_yes(d.can_be_violated)}\n"
            f"can be satisfied at run time: {_yes(d.can_be_satisfied)}\n"
            f"classes: {', '.join(classes) if classes else 'reactivity'}\n"
        )
        for level, text in d.messages:
            indented = text.replace("\n", "\n  ")
            out.write(f"{level}: {indented}\n")
        return 1 if any(level == "error" for level, _ in d.messages) else 0

    return _each_formula(args, sys.stdout, emit)


# --------------------------------------------------------------------------------------------
# Parser
# --------------------------------------------------------------------------------------------


def _positive(kind: type[int] | type[float]) -> Callable[[str], float]:
    def convert(text: str) -> float:
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"expected a positive {kind.__name__}, got {text!r}") from None
        if not value > 0:
            raise argparse.ArgumentTypeError(f"expected a positive {kind.__name__}, got {text!r}")
        return value

    return convert


def _add_formula_arguments(p: argparse.ArgumentParser, files: bool = True) -> None:
    from safe_llm_gym.ltl.budget import DEFAULT_MAX_STATES, DEFAULT_TIMEOUT

    p.add_argument("--max-states", type=_positive(int), metavar="N",
                   help="most states of any automaton built for one formula (default "
                        f"{DEFAULT_MAX_STATES}); past it the formula is reported, not handled")
    p.add_argument("--timeout", type=_positive(float), metavar="SECONDS",
                   help=f"most CPU seconds for one formula (default {DEFAULT_TIMEOUT:g})")
    p.add_argument("formulas", nargs="*", metavar="FORMULA", help="LTL formula in Spot syntax")
    p.add_argument("-f", "--formula", action="append", metavar="FORMULA",
                   help="a formula (repeatable; as ltl2tgba -f)")
    if files:
        p.add_argument(
            "-F", "--file", action="append", metavar="FILE",
            help="read one formula a line from FILE ('-' for standard input); blank lines and "
                 "lines starting with '#' are skipped (repeatable)",
        )


def add_ltl_commands(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add ``ltl translate``, ``ltl monitor`` and ``ltl check``."""
    ltl = subparsers.add_parser(
        "ltl", help="LTL formulas: Büchi automata, monitors, diagnostics",
        description="LTL formulas (Spot syntax): Büchi automata as HOA, LTL3 monitors, "
                    "diagnostics of safety rules.",
    )
    sub = ltl.add_subparsers(dest="ltl_command", metavar="SUBCOMMAND", required=True)

    p = sub.add_parser(
        "translate", help="print the Büchi automaton of formulas as HOA (like ltl2tgba -B)",
        description="Print the automaton of each formula in the Hanoi Omega-Automata format "
                    "(v1), one after another, as Spot's ltl2tgba does. Works as an ltlcross "
                    "translator: ltlcross 'safe-llm-gym ltl translate %f >%O'.",
    )
    _add_formula_arguments(p)
    kind = p.add_mutually_exclusive_group()
    kind.add_argument("-B", "--ba", action="store_true",
                      help="state-based Büchi automaton (the default; as ltl2tgba -B)")
    kind.add_argument("--generalized", action="store_true",
                      help="transition-based generalized Büchi automaton (as plain ltl2tgba)")
    kind.add_argument(
        "-M", "--monitor", action="store_true",
        help="the violation monitor: deterministic automaton of the prefixes that can still "
             "satisfy the formula, acceptance t, no sink state (as ltl2tgba -M -D)",
    )
    p.add_argument("-D", "--deterministic", action="store_true",
                   help="with --monitor: accepted for ltl2tgba -M -D compatibility")
    p.add_argument("--dot", action="store_true", help="print Graphviz DOT instead of HOA")
    p.set_defaults(func=cmd_ltl_translate)

    p = sub.add_parser(
        "monitor", help="print the three-valued (LTL3) monitor of formulas",
        description="Print the minimal deterministic LTL3 monitor of each formula: its states "
                    "with their verdicts (UNDECIDED, SATISFIED, VIOLATED) and transitions.",
    )
    _add_formula_arguments(p)
    form = p.add_mutually_exclusive_group()
    form.add_argument("--hoa", dest="output", action="store_const", const="hoa",
                      help="as HOA v1 (states named by verdict)")
    form.add_argument("--dot", dest="output", action="store_const", const="dot",
                      help="as Graphviz DOT")
    form.add_argument("--table", dest="output", action="store_const", const="table",
                      help="as the transition table: one row per state, one column per letter")
    p.set_defaults(func=cmd_ltl_monitor, output="text")

    p = sub.add_parser(
        "check", help="diagnose formulas as safety rules",
        description="Say whether each formula is satisfiable, valid, can be violated or "
                    "satisfied at run time, and which classes of the temporal hierarchy it "
                    "belongs to, with warnings for rules the shield cannot enforce. Exit "
                    "status 1 when some formula is unusable as a rule (e.g. unsatisfiable).",
    )
    _add_formula_arguments(p)
    p.set_defaults(func=cmd_ltl_check)
