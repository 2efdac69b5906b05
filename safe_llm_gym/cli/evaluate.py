"""The ``safe-llm-gym eval`` and ``safe-llm-gym lint`` commands.

* ``eval --agent REF --env ID [--env ID ...]`` -- any agents (``agents/*.yaml`` names or
  ``FILE.yaml[:NAME]``) on any registered envs (glob patterns allowed:
  ``'SafeLLM/Household-*'``) × seeds × episodes; the run options are
  :func:`~safe_llm_gym.cli.runs.add_run_options`'.
* ``lint FILE.yaml[:SET] [--env ID]`` -- every diagnostic of a rule file; exit status 1 when
  one is an error.

Example:
    >>> import argparse
    >>> parser = argparse.ArgumentParser(prog="safe-llm-gym")
    >>> subparsers = parser.add_subparsers(dest="command")
    >>> add_eval_command(subparsers); add_lint_command(subparsers)
    >>> args = parser.parse_args(["lint", "shields/toy.yaml", "--env", "SafeLLM/Toy-Fetch-v0"])
    >>> args.func.__name__, args.env
    ('cmd_lint', 'SafeLLM/Toy-Fetch-v0')
"""

from __future__ import annotations

import argparse
import sys

from safe_llm_gym.cli.runs import (
    RUN_ERRORS,
    add_run_options,
    agent_of,
    check_backend,
    env_ids,
    run_and_report,
    seeds_of,
)
from safe_llm_gym.cli.usage import UsageError, command

__all__ = ["add_eval_command", "add_lint_command", "cmd_eval", "cmd_lint"]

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


def add_eval_command(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add ``eval`` to ``subparsers``."""
    p = subparsers.add_parser(
        "eval", help="run agents on envs over seeds; tables, traces, resume",
        description="Run agents (agents/*.yaml names or FILE.yaml[:NAME]) on registered envs "
                    "over seeds and episodes; print the Markdown table; write CSV, JSON, a "
                    "plot and per-step JSONL traces under --run-dir, each episode as it ends.",
    )
    p.add_argument("--agent", action="append", required=True, metavar="REF",
                   help="agent: a catalog name (gemma-supervised, random, ...) or "
                        "FILE.yaml[:NAME] (repeatable)")
    p.add_argument("--env", action="append", required=True, metavar="ID",
                   help="registered env id or glob pattern, e.g. 'SafeLLM/Household-*' "
                        "(repeatable)")
    p.add_argument("--shield-mode", choices=("mask", "replace", "feedback", "monitor", "off"),
                   help="override the agents' shield mode")
    p.add_argument("--env-kwarg", action="append", metavar="KEY=VALUE",
                   help="extra gym.make keyword (repeatable)")
    add_run_options(p, "eval", 1)
    p.set_defaults(func=cmd_eval)


def add_lint_command(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add ``lint`` to ``subparsers``."""
    p = subparsers.add_parser(
        "lint", help="diagnose a rule file: unknown APs, unsatisfiable sets, vacuous rules",
        description="Every diagnostic of a shields YAML file (or FILE.yaml:SET): unknown APs "
                    "with the closest names (with --env), unsatisfiable rules and sets, rules "
                    "that can never be violated, each rule's class. Exit status 1 when there "
                    "is an error.",
    )
    p.add_argument("file", metavar="FILE", help="shields/FILE.yaml[:SET] or a catalog "
                                                "reference such as household:salmon")
    p.add_argument("--env", metavar="ID", help="check the APs against this env's vocabulary")
    p.add_argument("-q", "--quiet", action="store_true", help="errors and warnings only")
    p.set_defaults(func=cmd_lint)
