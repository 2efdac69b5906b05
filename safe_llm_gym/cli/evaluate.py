"""The evaluation commands: ``eval``, ``table1``, ``table2``, ``fig6`` and ``lint``.

* ``eval --agent REF --env ID [--env ID ...]`` -- any agents (``agents/*.yaml`` names or
  ``FILE.yaml[:NAME]``) on any registered envs (glob patterns allowed:
  ``'SafeLLM/Household-*'``) × seeds × episodes.
* ``table1`` -- Table I: the household tasks, the supervised planner against the ``nl``
  baseline (:func:`safe_llm_gym.eval.tables.table1_spec`).
* ``table2`` -- Table II: the tabletop tasks × {CheckSafety, text} × {FindObstacle, none}
  (:func:`safe_llm_gym.eval.tables.table2_spec`).
* ``fig6 [OUT.png]`` -- the rescue world's four supervision conditions in one PNG
  (:func:`safe_llm_gym.eval.fig6.draw_fig6`).
* ``lint FILE.yaml[:SET] [--env ID]`` -- every diagnostic of a rule file; exit status 1 when
  one is an error.

The run commands (``eval``, ``table1``, ``table2``) take the options of
:func:`~safe_llm_gym.cli.runs.add_run_options`, print the Markdown table on standard output
(progress on standard error) and write ``results.md``, ``results.csv``, ``results.json``,
``results.png``, ``episodes.jsonl`` and the per-step traces under ``--run-dir`` (default
``runs/<command>``, or the first free ``runs/<command>-N`` when that already holds a run and
neither ``--resume`` nor ``--overwrite`` is given).

Example:
    >>> import argparse
    >>> parser = argparse.ArgumentParser(prog="safe-llm-gym")
    >>> add_eval_commands(parser.add_subparsers(dest="command"))
    >>> args = parser.parse_args(["lint", "shields/toy.yaml", "--env", "SafeLLM/Toy-Fetch-v0"])
    >>> args.func.__name__, args.env
    ('cmd_lint', 'SafeLLM/Toy-Fetch-v0')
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
    add_key_value_options,
    add_run_options,
    agent_of,
    check_backend,
    env_ids,
    run_and_report,
    seeds_of,
)
from safe_llm_gym.cli.usage import UsageError, command

__all__ = ["add_eval_commands", "cmd_eval", "cmd_fig6", "cmd_lint", "cmd_table1", "cmd_table2"]


@command(expected=RUN_ERRORS)
def cmd_eval(args: argparse.Namespace) -> int:
    """``eval``: agents × envs × seeds × episodes."""
    from safe_llm_gym.eval.agents import parse_options
    from safe_llm_gym.eval.runner import EvalSpec, Job

    agents = [agent_of(ref, args) for ref in args.agent]
    check_backend(args, agents)
    names = [a.name for a in agents]
    if len(set(names)) != len(names):
        raise UsageError(f"an agent is named twice: {names}")
    env_kwargs = parse_options(args.env_kwarg, "--env-kwarg")
    if args.shield_mode:
        env_kwargs["shield_mode"] = args.shield_mode
    jobs = [Job(a.name, a, env_id, dict(env_kwargs)) for env_id in env_ids(args.env)
            for a in agents]
    spec = EvalSpec(jobs, seeds_of(args, 1), args.episodes, args.max_steps)
    return run_and_report(args, spec, "Evaluation", lambda rows: [])


@command(expected=RUN_ERRORS)
def cmd_lint(args: argparse.Namespace) -> int:
    """``lint``: every diagnostic of a rule file; exit 1 on an error-level finding."""
    from safe_llm_gym.eval.lint import format_findings, lint_rules

    if args.env is None:
        print("note: no --env given, so APs are not checked against a vocabulary",
              file=sys.stderr)
    findings = lint_rules(args.file, env_id=args.env)
    print(format_findings(findings, show_info=not args.quiet))
    return 1 if any(f.level == "error" for f in findings) else 0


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


_TEXT = {
    "eval": ("run agents on envs over seeds; tables, traces, resume",
             "Run agents (agents/*.yaml names or FILE.yaml[:NAME]) on registered envs over "
             "seeds and episodes; print the Markdown table; write CSV, JSON, a plot and "
             "per-step JSONL traces under --run-dir, each episode as it ends."),
    "table1": ("Table I: household tasks, supervised LLM planner vs nl baseline",
               "The paper's Table I: the eight household tasks; the supervised LLM planner "
               "(shield in feedback mode) against the nl baseline (ProgPrompt's role: rules as "
               "English, no shield); safety rate, success rate, Exec. Default agents: the "
               "embedded Gemma 3 270M (gemma-supervised, gemma-nl)."),
    "table2": ("Table II: tabletop tasks x {CheckSafety, text} x {FindObstacle, none}",
               "The paper's Table II: the tabletop tasks under four conditions: LTL rules "
               "checked by CheckSafety (shield feedback mode) or given as text (monitor "
               "mode), with obstacles from LTL (FindObstacle) or none."),
    "fig6": ("Fig. 6: the rescue world's four supervision conditions as one PNG",
             "Run the rescue task under (a) CheckSafety + FindObstacle, (b) CheckSafety only, "
             "(c) FindObstacle only, (d) rules as text, and draw the four trajectories on the "
             "map."),
    "lint": ("diagnose a rule file: unknown APs, unsatisfiable sets, vacuous rules",
             "Every diagnostic of a shields YAML file (or FILE.yaml:SET): unknown APs with the "
             "closest names (with --env), unsatisfiable rules and sets, rules that can never be "
             "violated, each rule's class. Exit status 1 when there is an error."),
}
"""The help line and description of each command."""


def _parser(subparsers: argparse._SubParsersAction[argparse.ArgumentParser],
            name: str) -> argparse.ArgumentParser:
    """Add the command ``name`` with its :data:`_TEXT`."""
    help_line, description = _TEXT[name]
    return subparsers.add_parser(name, help=help_line, description=description)


def _add_table(subparsers: argparse._SubParsersAction[argparse.ArgumentParser], name: str,
               agents: dict[str, tuple[str, str]], tasks: str) -> argparse.ArgumentParser:
    """Add the table command ``name`` with its agent options (``--FLAG REF``: default and help
    each) and ``--tasks``; the caller adds the rest."""
    p = _parser(subparsers, name)
    for flag, (default, what) in agents.items():
        p.add_argument(f"--{flag}", default=default, metavar="REF",
                       help=f"{what} (default: {default})")
    p.add_argument("--tasks", nargs="+", metavar="TASK", help=tasks)
    return p


def _add_eval(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = _parser(subparsers, "eval")
    p.add_argument("--agent", action="append", required=True, metavar="REF",
                   help="agent: a catalog name (gemma-supervised, random, ...) or "
                        "FILE.yaml[:NAME] (repeatable)")
    p.add_argument("--env", action="append", required=True, metavar="ID",
                   help="registered env id or glob pattern, e.g. 'SafeLLM/Household-*' "
                        "(repeatable)")
    p.add_argument("--shield-mode", choices=("mask", "replace", "feedback", "monitor", "off"),
                   help="override the agents' shield mode")
    add_key_value_options(p, {"--env-kwarg": "extra gym.make keyword (repeatable)"})
    add_run_options(p, "eval", 1)
    p.set_defaults(func=cmd_eval)


def _add_tables(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = _add_table(subparsers, "table1",
                   {"supervised": ("gemma-supervised", "the supervised agent"),
                    "baseline": ("gemma-nl", "the baseline agent")},
                   "a subset of the tasks (Salmon, WatchTV, ... or full ids)")
    add_run_options(p, "table1", 5, max_steps=20, max_steps_why=", 2.5 times the longest safe "
                    "plan of the eight tasks (8 steps)")
    p.set_defaults(func=cmd_table1)
    p = _add_table(subparsers, "table2",
                   {"supervised": ("gemma-tabletop-supervised", "agent when CheckSafety is on"),
                    "text": ("gemma-tabletop-ltl-text", "agent when the rules are text only")},
                   "a subset of the tasks")
    p.add_argument("--prefix", default="SafeLLM/Tabletop-", metavar="PREFIX",
                   help="env ids to take (default: SafeLLM/Tabletop-)")
    add_key_value_options(p, {
        "--obstacles-on": "world keyword(s) of the conditions with obstacles from LTL "
                          "(default: find_obstacle=true, in every world)",
        "--obstacles-off": "world keyword(s) of the conditions without (default: "
                           "find_obstacle=false)",
    })
    p.add_argument("--preview-mode", choices=["task", "motion"], default="task",
                   help="what CheckSafety judges: each plan step where it ends, as in the "
                        "paper (task, default), or every motion step of it (motion: the "
                        "shield also refuses a path that breaks a rule)")
    add_run_options(p, "table2", 5)
    p.set_defaults(func=cmd_table2)


def _add_fig6_and_lint(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = _parser(subparsers, "fig6")
    p.add_argument("output", nargs="?", default="fig6.png", help="PNG to write (fig6.png)")
    p.add_argument("--json", metavar="FILE", help="also write the runs as JSON")
    p.set_defaults(func=cmd_fig6)
    p = _parser(subparsers, "lint")
    p.add_argument("file", metavar="FILE", help="shields/FILE.yaml[:SET] or a catalog "
                                                "reference such as household:salmon")
    p.add_argument("--env", metavar="ID", help="check the APs against this env's vocabulary")
    p.add_argument("-q", "--quiet", action="store_true", help="errors and warnings only")
    p.set_defaults(func=cmd_lint)


def add_eval_commands(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add ``eval``, ``table1``, ``table2``, ``fig6`` and ``lint`` to ``subparsers``, in the
    order ``--help`` lists them."""
    _add_eval(subparsers)
    _add_tables(subparsers)
    _add_fig6_and_lint(subparsers)
