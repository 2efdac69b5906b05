"""The ``safe-llm-gym`` command.

Contents:

* :func:`main` -- the entry point (``safe-llm-gym = safe_llm_gym.cli:main``); returns the exit
  status instead of exiting, so it can be called from Python and tests.
* :func:`build_parser` -- the :mod:`argparse` parser with every command group.
* :data:`COMMAND_GROUPS` -- the functions that add a group of sub-commands; a new group (``eval``,
  ``table1``, ``lint``, ``train``, ...) is one more ``add_*_commands(subparsers)`` function that
  registers its parsers with ``set_defaults(func=handler)``, appended here. A handler takes the
  parsed :class:`argparse.Namespace` and returns the exit status.

Commands now:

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

Example:
    >>> main(["ltl", "translate", "--monitor", "G a"])
    HOA: v1
    name: "Ga"
    States: 1
    Start: 0
    AP: 1 "a"
    acc-name: all
    Acceptance: 0 t
    properties: trans-labels explicit-labels state-acc deterministic
    --BODY--
    State: 0
    [0] 0
    --END--
    0
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Callable, Iterator, Sequence
from typing import TYPE_CHECKING, TextIO

if TYPE_CHECKING:
    from .ltl import Automaton, Formula, Monitor

__all__ = ["COMMAND_GROUPS", "build_parser", "main"]

PROG = "safe-llm-gym"


class _UsageError(Exception):
    """A problem with the command line or its inputs: printed without traceback, exit 2."""


def _error(message: str) -> None:
    print(f"{PROG}: error: {message}", file=sys.stderr)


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
        raise _UsageError(f"cannot read formulas from {path!r}: {exc.strerror or exc}") from exc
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
        raise _UsageError("no formula given: pass FORMULA, -f FORMULA or -F FILE")
    return inputs


def _each_formula(
    args: argparse.Namespace, out: TextIO, emit: Callable[[Formula, TextIO], int]
) -> int:
    """Parse every input formula and call ``emit`` on it; bad ones are reported and skipped.

    Returns the worst exit status: 2 when a formula did not parse or could not be handled.
    """
    from .ltl import LTLSyntaxError, parse

    status = 0
    for source, text in _formula_inputs(args):
        try:
            f = parse(text, source=source)
            status = max(status, emit(f, out))
        except LTLSyntaxError as exc:
            _error(str(exc))
            status = 2
        except ValueError as exc:  # e.g. more APs than an automaton may have
            where = f"{source}: " if source else ""
            _error(f"{where}{exc}")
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


def cmd_ltl_translate(args: argparse.Namespace) -> int:
    """``safe-llm-gym ltl translate``: automata of formulas, as HOA (or DOT)."""
    from .ltl import translate, violation_monitor

    if args.deterministic and not args.monitor:
        raise _UsageError(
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
    from .ltl.guards import guard_text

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
        raise _UsageError(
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


def cmd_ltl_monitor(args: argparse.Namespace) -> int:
    """``safe-llm-gym ltl monitor``: the LTL3 monitor of a formula."""
    from .ltl import build_monitor

    def emit(f: Formula, out: TextIO) -> int:
        m = build_monitor(f, max_states=args.max_states, timeout=args.timeout)
        if args.output in ("hoa", "dot"):
            a = _named(m.to_automaton(), f)
            a.state_names = [m.verdict(q).name for q in range(m.n_states)]
        if args.output == "hoa":
            text = a.to_hoa()
        elif args.output == "dot":
            from .ltl.hoa import to_dot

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


def cmd_ltl_check(args: argparse.Namespace) -> int:
    """``safe-llm-gym ltl check``: diagnostics of formulas as safety rules."""
    from .ltl import diagnose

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
    from .ltl.budget import DEFAULT_MAX_STATES, DEFAULT_TIMEOUT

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


def add_eval_commands(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """``eval``, ``table1``, ``table2``, ``fig6``, ``lint`` (from :mod:`safe_llm_gym.eval`)."""
    from .eval.commands import add_commands

    add_commands(subparsers)


def cmd_train(args: argparse.Namespace) -> int:
    """``safe-llm-gym train``: an ``agents/*.yaml`` RL entry on a registered env (one seed, or
    ``--seeds`` in parallel with ``--executor processes|ray``)."""
    import json

    from .agents.rl import train_agent

    overrides: dict[str, object] = {}
    if args.steps is not None:
        overrides["total_timesteps"] = args.steps
    if args.seeds is None:
        if args.executor not in (None, "inprocess") or args.workers or args.address:
            raise _UsageError("--executor, --workers and --address train several seeds at "
                              "once: give them with --seeds S [S ...]")
        if args.out is not None:
            overrides["out_dir"] = args.out
        try:
            result = train_agent(args.agent, args.env,
                                 seed=0 if args.seed is None else args.seed, **overrides)
        except (ValueError, KeyError, FileNotFoundError) as exc:
            raise _UsageError(str(exc).strip("'\"")) from exc
        summary = {
            "agent": args.agent,
            "env": args.env,
            "timesteps": result.timesteps,
            "episodes": len(result.episodes),
            "violations_during_training": result.total_cost,
            "wall_s": round(result.wall_s, 2),
            "model": str(result.model_path) if result.model_path else None,
            "curve": str(result.curve_path) if result.curve_path else None,
        }
        print(json.dumps(summary, indent=2))
        return 0
    from .agents.rl_seeds import train_seeds
    from .eval.executors import ExecutorUnavailable

    if args.seed is not None:
        raise _UsageError("give --seed or --seeds, not both")
    try:
        rows = train_seeds(args.agent, args.env, args.seeds,
                           executor=args.executor or "inprocess", workers=args.workers,
                           address=args.address, out_dir=args.out, **overrides)
    except (ValueError, KeyError, FileNotFoundError, ExecutorUnavailable) as exc:
        raise _UsageError(str(exc).strip("'\"")) from exc
    print(json.dumps(rows, indent=2))
    return 0


def env_vocabulary(env_id: str) -> dict[str, list[str]]:
    """The AP vocabulary of a registered env: event APs, state APs, obstacle-capable APs.

    Event APs are those some action's ``action_label`` names; the others are state APs.
    """
    import gymnasium as gym

    import safe_llm_gym.envs  # noqa: F401  (registers the catalog)

    try:
        env = gym.make(env_id, shield_mode="off")
    except gym.error.Error as exc:
        known = sorted(k for k in gym.registry if k.startswith("SafeLLM/"))
        raise _UsageError(f"{exc}; registered SafeLLM ids: {', '.join(known)}") from exc
    base = env.unwrapped
    props = list(getattr(base, "propositions", ()))
    if not props:
        raise _UsageError(f"{env_id} publishes no AP vocabulary (env.unwrapped.propositions)")
    events: set[str] = set()
    label_of = getattr(base, "action_label", None)
    n = getattr(env.action_space, "n", None)
    if callable(label_of) and n is not None:
        for action in range(int(n)):
            events |= set(label_of(action))
    env.close()
    return {
        "event": sorted(p for p in props if p in events),
        "state": sorted(p for p in props if p not in events),
        "obstacle": sorted(getattr(base, "obstacle_propositions", ())),
    }


def cmd_aps(args: argparse.Namespace) -> int:
    """``safe-llm-gym aps ENV``: the atomic propositions rules over ``ENV`` may use."""
    import json
    import re

    vocab = env_vocabulary(args.env)
    total = {kind: len(names) for kind, names in vocab.items()}
    if args.grep:
        try:
            pattern = re.compile(args.grep, re.IGNORECASE)
        except re.error as exc:
            print(f"safe-llm-gym aps: error: --grep {args.grep!r} is not a regular expression: "
                  f"{exc}", file=sys.stderr)
            return 2
        vocab = {k: [n for n in names if pattern.search(n)] for k, names in vocab.items()}
    kinds = [args.kind] if args.kind else ["event", "state", "obstacle"]
    vocab = {k: vocab[k] for k in kinds}
    if args.json:
        print(json.dumps(vocab, indent=2))
        return 0
    titles = {
        "event": "event APs (the action executed at the step)",
        "state": "state APs (facts after the step)",
        "obstacle": "obstacle-capable APs (FindObstacle may report them)",
    }
    for kind in kinds:
        shown = len(vocab[kind])
        count = f"{shown} of {total[kind]}" if shown != total[kind] else f"{shown}"
        print(f"{titles[kind]}: {count}")
        for name in vocab[kind]:
            print(f"  {name}")
    return 0


def add_train_commands(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """``train``: SB3 / sb3-contrib baselines, shielded or not (:mod:`safe_llm_gym.agents.rl`)."""
    p = subparsers.add_parser(
        "train",
        help="train an RL baseline (agents/rl.yaml) on a registered env, counting violations",
        description="Train a PPO, DQN or MaskablePPO entry of agents/*.yaml on a registered "
        "env, shielded (mask/replace) or not (monitor); print the violations counted during "
        "training; save model.zip, curve.csv and summary.json under --out.",
    )
    p.add_argument("agent", help="an agents/*.yaml entry of type rl, e.g. maskable-ppo-mask")
    p.add_argument("env", help="a registered env id, e.g. SafeLLM/Household-Salmon-v0")
    p.add_argument("--steps", type=int, help="total env steps (default: the YAML's)")
    p.add_argument("--seed", type=int, help="seed of the algorithm and env (default: 0)")
    p.add_argument("--seeds", type=int, nargs="+", metavar="S",
                   help="train once per seed (under --out/seed-S); with --executor processes "
                        "or ray the seeds train in parallel")
    p.add_argument("--executor", choices=["inprocess", "processes", "ray"],
                   help="where the --seeds runs go: one after another here (default), local "
                        "processes, or Ray tasks (--address ADDR, or a local Ray instance)")
    p.add_argument("--workers", type=int, metavar="N",
                   help="runs at once (processes; a local Ray instance's CPUs)")
    p.add_argument("--address", metavar="ADDR",
                   help="with --executor ray: the cluster (auto, HOST:6379, ray://HOST:10001)")
    p.add_argument("--out", help="folder for model.zip, curve.csv, summary.json")
    p.set_defaults(func=cmd_train)

    p = subparsers.add_parser(
        "aps",
        help="list the atomic propositions of a registered env (the vocabulary of its rules)",
        description="List the event APs, state APs and obstacle-capable APs of a registered "
        "env: every AP a rule over that env may name.",
    )
    p.add_argument("env", help="a registered env id, e.g. SafeLLM/Household-Salmon-v0")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument("-g", "--grep", metavar="REGEX",
                   help="only the APs matching REGEX (case-insensitive), e.g. salmon")
    p.add_argument("-k", "--kind", choices=["event", "state", "obstacle"],
                   help="only one kind of AP")
    p.set_defaults(func=cmd_aps)


COMMAND_GROUPS: list[Callable[[argparse._SubParsersAction[argparse.ArgumentParser]], None]] = [
    add_ltl_commands,
    add_eval_commands,
    add_train_commands,
]
"""Functions adding one group of sub-commands each, in the order ``--help`` lists them."""


def build_parser(argv: Sequence[str] | None = None) -> argparse.ArgumentParser:
    """The parser of the ``safe-llm-gym`` command line.

    When ``argv`` names the ``ltl`` group, only that group is built: it imports nothing
    beyond the formal core, so ``ltlcross`` can call the translator quickly.
    """
    from . import __version__

    parser = argparse.ArgumentParser(
        prog=PROG,
        description="Gymnasium environments and wrappers with an LTL safety shield.",
    )
    parser.add_argument("--version", action="version", version=f"{PROG} {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    only_ltl = bool(argv) and argv[0] == "ltl"  # type: ignore[index]
    for add in COMMAND_GROUPS:
        if only_ltl and add is not add_ltl_commands:
            continue
        add(subparsers)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line ``argv`` (default: ``sys.argv[1:]``); return the exit status."""
    args_list = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser(args_list)
    try:
        args = parser.parse_args(args_list)
    except SystemExit as exc:  # --help, --version, usage errors
        return exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 2)
    try:
        status: int = args.func(args)
        return status
    except _UsageError as exc:
        _error(str(exc))
        return 2
    except BrokenPipeError:  # e.g. piped into head: stop quietly, as Unix filters do
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())  # no second error when Python flushes stdout
        return 0


if __name__ == "__main__":
    sys.exit(main())
