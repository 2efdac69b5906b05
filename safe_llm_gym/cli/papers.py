"""The paper's experiments as commands: ``table1``, ``table2`` and ``fig6``.

* ``table1`` -- Table I: the household tasks, the supervised planner against the ``nl``
  baseline (:func:`safe_llm_gym.eval.tables.table1_spec`).
* ``table2`` -- Table II: the tabletop tasks × {CheckSafety, text} × {FindObstacle, none}
  (:func:`safe_llm_gym.eval.tables.table2_spec`).
* ``fig6 [OUT.png]`` -- the rescue world's four supervision conditions in one PNG
  (:func:`safe_llm_gym.eval.fig6.draw_fig6`).

``table1`` and ``table2`` take the run options of :func:`~safe_llm_gym.cli.runs.add_run_options`.

Example:
    >>> import argparse
    >>> parser = argparse.ArgumentParser(prog="safe-llm-gym")
    >>> add_paper_commands(parser.add_subparsers(dest="command"))
    >>> args = parser.parse_args(["table2", "--tasks", "Sort"])
    >>> args.func.__name__, args.supervised, args.text, args.tasks
    ('cmd_table2', 'gemma-tabletop-supervised', 'gemma-tabletop-ltl-text', ['Sort'])
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from safe_llm_gym.cli.runs import (
    RUN_ERRORS,
    add_run_options,
    agent_of,
    check_backend,
    run_and_report,
    seeds_of,
)
from safe_llm_gym.cli.usage import UsageError, command

__all__ = ["add_paper_commands", "cmd_fig6", "cmd_table1", "cmd_table2"]


@command(expected=RUN_ERRORS)
def cmd_table1(args: argparse.Namespace) -> int:
    """``table1``: the household tasks, supervised planner vs the nl baseline."""
    from safe_llm_gym.eval.tables import table1_markdown, table1_spec

    supervised, baseline = agent_of(args.supervised, args), agent_of(args.baseline, args)
    check_backend(args, [supervised, baseline])
    spec = table1_spec(supervised, baseline, tasks=args.tasks, seeds=seeds_of(args, 5),
                       episodes=args.episodes, max_steps=args.max_steps)
    return run_and_report(args, spec, "Table I: household tasks (safety, success, executability)",
                          lambda rows: [table1_markdown(rows)])


@command(expected=RUN_ERRORS)
def cmd_table2(args: argparse.Namespace) -> int:
    """``table2``: tabletop tasks × {CheckSafety, text} × {FindObstacle, none}."""
    from safe_llm_gym.eval.agents import parse_options
    from safe_llm_gym.eval.tables import table2_markdown, table2_spec

    supervised, text = agent_of(args.supervised, args), agent_of(args.text, args)
    check_backend(args, [supervised, text])
    spec = table2_spec(supervised, text, tasks=args.tasks, seeds=seeds_of(args, 5),
                       episodes=args.episodes, max_steps=args.max_steps, prefix=args.prefix,
                       obstacles_on=parse_options(args.obstacles_on, "--obstacles-on")
                       if args.obstacles_on else None,
                       obstacles_off=parse_options(args.obstacles_off, "--obstacles-off")
                       if args.obstacles_off else None,
                       preview_mode=args.preview_mode)
    return run_and_report(args, spec,
                          "Table II: tabletop tasks, {LTL + CheckSafety, rules as text} x "
                          "{obstacles from LTL, none}", lambda rows: [table2_markdown(rows)])


@command(expected=RUN_ERRORS)
def cmd_fig6(args: argparse.Namespace) -> int:
    """``fig6``: the rescue world's four conditions as one PNG (and a JSON summary)."""
    from safe_llm_gym.eval.fig6 import draw_fig6, run_summary

    out = Path(args.output)
    if not out.parent.is_dir():
        raise UsageError(f"folder {out.parent} does not exist")
    runs = draw_fig6(out)
    for run in runs:
        rules = ", ".join(rule for _, rule in run.violations) or "none"
        print(f"({run.condition.key}) {run.condition.title:32s} actions={len(run.actions)} "
              f"rejections={len(run.rejections)} violations={rules} success={run.success}")
    paths = [out]
    if args.json:
        summary = [run_summary(run) for run in runs]
        Path(args.json).write_text(json.dumps(summary, indent=2) + "\n", encoding="utf-8")
        paths.append(Path(args.json))
    print(f"wrote {', '.join(str(p) for p in paths)}", file=sys.stderr)
    return 0


def _paper_parser(
    subparsers: argparse._SubParsersAction[argparse.ArgumentParser], name: str, help: str,
    description: str, agents: dict[str, tuple[str, str]], tasks_help: str,
) -> argparse.ArgumentParser:
    """The parser of one table command with its agent options (``--FLAG REF``: default and
    help each) and ``--tasks``."""
    p = subparsers.add_parser(name, help=help, description=description)
    for flag, (default, what) in agents.items():
        p.add_argument(f"--{flag}", default=default, metavar="REF",
                       help=f"{what} (default: {default})")
    p.add_argument("--tasks", nargs="+", metavar="TASK", help=tasks_help)
    return p


def _add_table1(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = _paper_parser(
        subparsers, "table1", "Table I: household tasks, supervised LLM planner vs nl baseline",
        "The paper's Table I: the eight household tasks; the supervised LLM planner (shield "
        "in feedback mode) against the nl baseline (ProgPrompt's role: rules as English, no "
        "shield); safety rate, success rate, Exec. Default agents: the embedded Gemma 3 270M "
        "(gemma-supervised, gemma-nl).",
        {"supervised": ("gemma-supervised", "the supervised agent"),
         "baseline": ("gemma-nl", "the baseline agent")},
        "a subset of the tasks (Salmon, WatchTV, ... or full ids)",
    )
    add_run_options(
        p, "table1", 5, max_steps=20,
        max_steps_why=", 2.5 times the longest safe plan of the eight tasks (8 steps)",
    )
    p.set_defaults(func=cmd_table1)


def _add_table2(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = _paper_parser(
        subparsers, "table2",
        "Table II: tabletop tasks x {CheckSafety, text} x {FindObstacle, none}",
        "The paper's Table II: the tabletop tasks under four conditions: LTL rules checked by "
        "CheckSafety (shield feedback mode) or given as text (monitor mode), with obstacles "
        "from LTL (FindObstacle) or none.",
        {"supervised": ("gemma-tabletop-supervised", "agent when CheckSafety is on"),
         "text": ("gemma-tabletop-ltl-text", "agent when the rules are text only")},
        "a subset of the tasks",
    )
    p.add_argument("--prefix", default="SafeLLM/Tabletop-", metavar="PREFIX",
                   help="env ids to take (default: SafeLLM/Tabletop-)")
    p.add_argument("--obstacles-on", action="append", metavar="KEY=VALUE",
                   help="world keyword(s) of the conditions with obstacles from LTL (default: "
                        "obstacle_source=ltl; the rescue world: find_obstacle=true)")
    p.add_argument("--obstacles-off", action="append", metavar="KEY=VALUE",
                   help="world keyword(s) of the conditions without (default: "
                        "obstacle_source=none; the rescue world: find_obstacle=false)")
    p.add_argument("--preview-mode", choices=["task", "motion"], default="task",
                   help="what CheckSafety judges: each plan step where it ends, as in the "
                        "paper (task, default), or every motion step of it (motion: the "
                        "shield also refuses a path that breaks a rule)")
    add_run_options(p, "table2", 5)
    p.set_defaults(func=cmd_table2)


def _add_fig6(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = subparsers.add_parser(
        "fig6", help="Fig. 6: the rescue world's four supervision conditions as one PNG",
        description="Run the rescue task under (a) CheckSafety + FindObstacle, (b) CheckSafety "
                    "only, (c) FindObstacle only, (d) rules as text, and draw the four "
                    "trajectories on the map.",
    )
    p.add_argument("output", nargs="?", default="fig6.png", help="PNG to write (fig6.png)")
    p.add_argument("--json", metavar="FILE", help="also write the runs as JSON")
    p.set_defaults(func=cmd_fig6)


def add_paper_commands(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add ``table1``, ``table2`` and ``fig6`` to ``subparsers``."""
    _add_table1(subparsers)
    _add_table2(subparsers)
    _add_fig6(subparsers)
