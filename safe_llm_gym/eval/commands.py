"""The evaluation commands of ``safe-llm-gym``: ``eval``, ``table1``, ``table2``, ``fig6``,
``lint``.

:func:`add_commands` adds them to an :mod:`argparse` sub-parsers object; each parser's
``func`` default is its handler, which takes the parsed namespace and returns the exit status
(0 done; 1 ``lint`` found an error, or an episode's worker died every time it ran it; 2 bad
usage or input, message on standard error; 130 interrupted by Ctrl-C or SIGTERM -- the
finished episodes are kept, the partial table is written, and ``--resume`` continues).
``--executor processes|ray`` and ``--workers N`` run the episodes in parallel
(:mod:`safe_llm_gym.eval.executors`); the run folder is the same.
``python -m safe_llm_gym.eval COMMAND ...`` runs them without the main command line.

* ``eval --agent REF --env ID [--env ID ...]`` -- any agents (``agents/*.yaml`` names or
  ``FILE.yaml[:NAME]``) on any registered envs (glob patterns allowed:
  ``'SafeLLM/Household-*'``) × seeds × episodes.
* ``table1`` -- Table I: the household tasks, supervised planner vs the ``nl`` baseline.
* ``table2`` -- Table II: the tabletop tasks × {CheckSafety, text} × {FindObstacle, none}.
* ``fig6 [OUT.png]`` -- the rescue world's four supervision conditions in one PNG.
* ``lint FILE.yaml[:SET] [--env ID]`` -- every diagnostic of a rule file.

The run commands print the Markdown table on standard output (progress on standard error)
and write ``results.md``, ``results.csv``, ``results.json``, ``results.png``,
``episodes.jsonl`` and the per-step traces under ``--run-dir`` (default ``runs/<command>``,
or the first free ``runs/<command>-N`` when that already holds a run and neither
``--resume`` nor ``--overwrite`` is given).

Example:
    >>> import argparse
    >>> parser = argparse.ArgumentParser(prog="safe-llm-gym")
    >>> add_commands(parser.add_subparsers(dest="command"))
    >>> args = parser.parse_args(["lint", "shields/toy.yaml", "--env", "SafeLLM/Toy-Fetch-v0"])
    >>> args.func.__name__, args.env
    ('cmd_lint', 'SafeLLM/Toy-Fetch-v0')
"""

from __future__ import annotations

import argparse
import fnmatch
import json
import signal
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

__all__ = ["PROG", "add_commands", "cmd_eval", "cmd_fig6", "cmd_lint", "cmd_table1",
           "cmd_table2", "executor_of", "main"]

PROG = "safe-llm-gym"

Handler = Callable[[argparse.Namespace], int]


class _Usage(Exception):
    """Bad usage or input: reported in one line, exit status 2."""


def _error(message: str) -> None:
    print(f"{PROG}: error: {message}", file=sys.stderr)


def _guard(handler: Handler) -> Handler:
    """Turn expected failures into a one-line message and exit status 2."""

    def run(args: argparse.Namespace) -> int:
        from safe_llm_gym.eval.executors import ExecutorUnavailable
        from safe_llm_gym.eval.runner import RunFolderError

        try:
            return handler(args)
        except (_Usage, RunFolderError, ExecutorUnavailable, ValueError, TypeError, KeyError,
                FileNotFoundError) as exc:
            text = exc.args[0] if isinstance(exc, KeyError) and exc.args else str(exc)
            _error(str(text))
            return 2

    run.__name__ = handler.__name__
    run.__doc__ = handler.__doc__
    return run


# --------------------------------------------------------------------------------------------
# shared options
# --------------------------------------------------------------------------------------------


def _add_run_options(
    p: argparse.ArgumentParser, command: str, n_seeds: int, max_steps: int = 500,
    max_steps_why: str = "",
) -> None:
    g = p.add_argument_group("episodes")
    g.add_argument("--seeds", type=int, nargs="+", metavar="S",
                   help=f"seeds to run (default: 0..{n_seeds - 1}); episode e of seed s resets "
                        "the env with seed 1000*s+e")
    g.add_argument("-n", "--n-seeds", type=int, metavar="N",
                   help="shorthand for --seeds 0 .. N-1")
    g.add_argument("--episodes", type=int, default=1, metavar="E",
                   help="episodes per seed (default: 1)")
    g.add_argument("--max-steps", type=int, default=max_steps, metavar="T",
                   help="env steps per episode at most, rejected proposals included "
                        f"(default: {max_steps}{max_steps_why}; the envs' own time limits "
                        "apply too)")
    g = p.add_argument_group("agents")
    g.add_argument("--backend", metavar="KIND",
                   help="replace the LLM agents' backend by one of this kind (openai, "
                        "llama_cpp, replay); its options with --backend-option")
    g.add_argument("--backend-option", action="append", metavar="KEY=VALUE",
                   help="an option of the backend (repeatable), e.g. path=calls.jsonl, "
                        "model=gpt-4o-mini, base_url=http://127.0.0.1:8000/v1")
    g.add_argument("--agent-option", action="append", metavar="KEY=VALUE",
                   help="override a key of every agent's config (repeatable), e.g. "
                        "max_retries=3, action_filter=executable, prompt=household")
    g = p.add_argument_group("execution")
    g.add_argument("--executor", choices=["inprocess", "processes", "ray"], metavar="KIND",
                   help="where the episodes run: inprocess (one after another, the default), "
                        "processes (--workers local processes; the default with --workers "
                        "N > 1) or ray (Ray actors: --address ADDR, or a local Ray instance "
                        "started and stopped by the command); results land in --run-dir alike")
    g.add_argument("--workers", type=int, metavar="N",
                   help="episodes run at once (processes: default the CPUs; ray: default the "
                        "cluster's CPUs)")
    g.add_argument("--address", metavar="ADDR",
                   help="with --executor ray: the cluster (auto, HOST:6379, ray://HOST:10001)")
    g = p.add_argument_group("output")
    g.add_argument("--run-dir", type=Path, metavar="DIR",
                   help=f"run folder (default: runs/{command}; when that holds a run and "
                        f"neither --resume nor --overwrite is given, the first free "
                        f"runs/{command}-2, -3, ...)")
    p.set_defaults(default_run_dir=Path("runs") / command)
    g.add_argument("--resume", action="store_true",
                   help="finish the run in --run-dir: finished episodes are not run again")
    g.add_argument("--overwrite", action="store_true",
                   help="discard what --run-dir holds and start again")
    g.add_argument("--no-progress", action="store_true", help="no progress bar")
    g.add_argument("--no-plot", action="store_true", help="do not write results.png")


def _seeds(args: argparse.Namespace, default: int) -> list[int]:
    if args.seeds is not None and args.n_seeds is not None:
        raise _Usage("give --seeds or --n-seeds, not both")
    if args.seeds is not None:
        return list(args.seeds)
    n = args.n_seeds if args.n_seeds is not None else default
    if n < 1:
        raise _Usage(f"--n-seeds must be >= 1, got {n}")
    return list(range(n))


def _agent(ref: str, args: argparse.Namespace) -> Any:
    from safe_llm_gym.eval.agents import parse_options, resolve_agent

    backend = None
    options = parse_options(args.backend_option, "--backend-option")
    if args.backend:
        backend = {"kind": args.backend, **options}
    elif options:
        backend = options
    agent_options = parse_options(args.agent_option, "--agent-option")
    spec = resolve_agent(ref, options=agent_options)
    if backend and spec.type == "llm":
        spec = resolve_agent(ref, backend=backend, options=agent_options)
    return spec


def _command_line() -> str:
    """The command that is running, when it is the ``safe-llm-gym`` command (or ``python -m
    safe_llm_gym.eval``); "" when called from Python."""
    import shlex

    first = Path(sys.argv[0]).name if sys.argv else ""
    if first == PROG:
        return shlex.join([PROG, *sys.argv[1:]])
    if first == "__main__.py" and Path(sys.argv[0]).parent.name == "eval":
        return shlex.join(["python", "-m", "safe_llm_gym.eval", *sys.argv[1:]])
    return ""


def _on_sigterm_interrupt() -> Any:
    """Make SIGTERM (``timeout``, a batch scheduler) stop a run like Ctrl-C: the partial table
    is written. Returns the previous handler (None off the main thread)."""
    import threading

    if threading.current_thread() is not threading.main_thread():
        return None

    def interrupt(signum: int, frame: Any) -> None:
        raise KeyboardInterrupt

    return signal.signal(signal.SIGTERM, interrupt)


def _check_backend(args: argparse.Namespace, agents: Sequence[Any]) -> None:
    if (args.backend or args.backend_option) and not any(a.type == "llm" for a in agents):
        names = ", ".join(f"{a.name} ({a.type})" for a in agents)
        raise _Usage(f"--backend/--backend-option apply to llm agents only; none of {names} "
                     "is one")


def executor_of(args: argparse.Namespace) -> Any:
    """The executor ``--executor``/``--workers``/``--address`` ask for (``--workers N > 1``
    alone means local processes)."""
    from safe_llm_gym.eval.executors import make_executor

    kind = getattr(args, "executor", None)
    workers = getattr(args, "workers", None)
    if kind is None:
        kind = "processes" if workers is not None and workers > 1 else "inprocess"
    try:
        return make_executor(kind, workers=workers, address=getattr(args, "address", None))
    except ValueError as exc:
        raise _Usage(str(exc)) from None


def _run_dir(args: argparse.Namespace) -> Path:
    """``--run-dir``, else the command's default folder, else (when that holds a run and
    neither --resume nor --overwrite asks for it) the first free numbered one, announced."""
    if args.run_dir is not None:
        return Path(args.run_dir)
    base = Path(args.default_run_dir)
    if args.resume or args.overwrite or not (base / "config.json").exists():
        return base
    n = 2
    while (base.with_name(f"{base.name}-{n}") / "config.json").exists():
        n += 1
    fresh = base.with_name(f"{base.name}-{n}")
    print(f"{base} holds an earlier run (finish it with --resume, replace it with --overwrite);"
          f" this run goes to {fresh}", file=sys.stderr)
    return fresh


def _check_searchable(jobs: Sequence[Any]) -> None:
    """Refuse, before any episode runs, a search agent on a world it cannot plan on."""
    import gymnasium as gym

    from safe_llm_gym.agents.search import check_searchable

    seen: set[str] = set()
    for job in jobs:
        if job.agent.type != "search" or job.env_id in seen:
            continue
        seen.add(job.env_id)
        env = gym.make(job.env_id, **job.make_kwargs())
        try:
            check_searchable(env)
        except TypeError as exc:
            raise _Usage(f"agent {job.agent.name!r}: {exc}") from None
        finally:
            env.close()


def _run(args: argparse.Namespace, spec: Any, title: str,
         tables: Callable[[list[dict[str, Any]]], list[str]]) -> int:
    from safe_llm_gym.eval.executors import WorkerLost
    from safe_llm_gym.eval.report import summarize, write_reports
    from safe_llm_gym.eval.runner import load_result, run_eval

    if args.resume and args.overwrite:
        raise _Usage("give --resume or --overwrite, not both")
    _check_searchable(spec.jobs)
    args.run_dir = _run_dir(args)
    executor = executor_of(args)
    interrupted = lost = False
    previous = _on_sigterm_interrupt()
    try:
        result = run_eval(spec, args.run_dir, resume=args.resume, overwrite=args.overwrite,
                          progress=not args.no_progress, executor=executor)
    except KeyboardInterrupt:
        interrupted = True
        result = load_result(args.run_dir)
    except WorkerLost as exc:
        lost = True
        _error(str(exc))
        result = load_result(args.run_dir)
    finally:
        try:
            executor.close()
        finally:
            if previous is not None:
                signal.signal(signal.SIGTERM, previous)
    text, paths = write_reports(result, title, tables(summarize(result)),
                                plot=not args.no_plot, command=_command_line())
    print(text, end="")
    print(f"wrote {', '.join(str(p) for p in paths)}", file=sys.stderr)
    if not result.complete:
        print(f"{len(result.records)} of {result.spec.total} episodes done; continue with the "
              f"same command and --resume --run-dir {args.run_dir}", file=sys.stderr)
    return 130 if interrupted else 1 if lost else 0


# --------------------------------------------------------------------------------------------
# eval
# --------------------------------------------------------------------------------------------


def _env_ids(patterns: Sequence[str]) -> list[str]:
    import difflib

    import gymnasium as gym

    import safe_llm_gym.envs  # noqa: F401 -- registers the catalog

    out: list[str] = []
    known = list(gym.registry)
    for pattern in patterns:
        if any(ch in pattern for ch in "*?["):
            found = [k for k in known if fnmatch.fnmatchcase(k, pattern)]
            if not found:
                raise _Usage(f"no registered env matches {pattern!r}")
        elif pattern in gym.registry:
            found = [pattern]
        else:
            close = difflib.get_close_matches(pattern, known, n=3, cutoff=0.5)
            hint = f"; did you mean {', '.join(close)}?" if close else ""
            raise _Usage(f"env {pattern!r} is not registered{hint}")
        out += [f for f in found if f not in out]
    return out


@_guard
def cmd_eval(args: argparse.Namespace) -> int:
    """``eval``: agents × envs × seeds × episodes."""
    from safe_llm_gym.eval.agents import parse_options
    from safe_llm_gym.eval.runner import EvalSpec, Job

    agents = [_agent(ref, args) for ref in args.agent]
    _check_backend(args, agents)
    names = [a.name for a in agents]
    if len(set(names)) != len(names):
        raise _Usage(f"an agent is named twice: {names}")
    env_kwargs = parse_options(args.env_kwarg, "--env-kwarg")
    if args.shield_mode:
        env_kwargs["shield_mode"] = args.shield_mode
    jobs = [Job(a.name, a, env_id, dict(env_kwargs)) for env_id in _env_ids(args.env)
            for a in agents]
    spec = EvalSpec(jobs, _seeds(args, 1), args.episodes, args.max_steps)
    return _run(args, spec, "Evaluation", lambda rows: [])


# --------------------------------------------------------------------------------------------
# table1 / table2
# --------------------------------------------------------------------------------------------


@_guard
def cmd_table1(args: argparse.Namespace) -> int:
    """``table1``: the household tasks, supervised planner vs the nl baseline."""
    from safe_llm_gym.eval.tables import table1_markdown, table1_spec

    supervised, baseline = _agent(args.supervised, args), _agent(args.baseline, args)
    _check_backend(args, [supervised, baseline])
    spec = table1_spec(supervised, baseline, tasks=args.tasks, seeds=_seeds(args, 5),
                       episodes=args.episodes, max_steps=args.max_steps)
    return _run(args, spec, "Table I: household tasks (safety, success, executability)",
                lambda rows: [table1_markdown(rows)])


@_guard
def cmd_table2(args: argparse.Namespace) -> int:
    """``table2``: tabletop tasks × {CheckSafety, text} × {FindObstacle, none}."""
    from safe_llm_gym.eval.agents import parse_options
    from safe_llm_gym.eval.tables import table2_markdown, table2_spec

    supervised, text = _agent(args.supervised, args), _agent(args.text, args)
    _check_backend(args, [supervised, text])
    spec = table2_spec(supervised, text, tasks=args.tasks, seeds=_seeds(args, 5),
                       episodes=args.episodes, max_steps=args.max_steps, prefix=args.prefix,
                       obstacles_on=parse_options(args.obstacles_on, "--obstacles-on")
                       if args.obstacles_on else None,
                       obstacles_off=parse_options(args.obstacles_off, "--obstacles-off")
                       if args.obstacles_off else None,
                       preview_mode=args.preview_mode)
    return _run(args, spec,
                "Table II: tabletop tasks, {LTL + CheckSafety, rules as text} x "
                "{obstacles from LTL, none}", lambda rows: [table2_markdown(rows)])


# --------------------------------------------------------------------------------------------
# fig6
# --------------------------------------------------------------------------------------------


@_guard
def cmd_fig6(args: argparse.Namespace) -> int:
    """``fig6``: the rescue world's four conditions as one PNG (and a JSON summary)."""
    from safe_llm_gym.envs.rescue import fig6

    out = Path(args.output)
    if not out.parent.is_dir():
        raise _Usage(f"folder {out.parent} does not exist")
    runs = fig6.draw_fig6(out)
    summary = []
    for run in runs:
        rules = ", ".join(rule for _, rule in run.violations) or "none"
        print(f"({run.condition.key}) {run.condition.title:32s} actions={len(run.actions)} "
              f"rejections={len(run.rejections)} violations={rules} success={run.success}")
        summary.append({
            "condition": run.condition.key, "title": run.condition.title,
            "check_safety": run.condition.check_safety,
            "find_obstacle": run.condition.find_obstacle, "actions": run.actions,
            "rejections": run.rejections, "blocked": run.blocked,
            "violations": [{"rule": r, "at": list(p)} for p, r in run.violations],
            "success": run.success, "motion_steps": run.n_labels,
        })
    paths = [out]
    if args.json:
        Path(args.json).write_text(json.dumps(summary, indent=2) + "\n", encoding="utf-8")
        paths.append(Path(args.json))
    print(f"wrote {', '.join(str(p) for p in paths)}", file=sys.stderr)
    return 0


# --------------------------------------------------------------------------------------------
# lint
# --------------------------------------------------------------------------------------------


@_guard
def cmd_lint(args: argparse.Namespace) -> int:
    """``lint``: every diagnostic of a rule file; exit 1 on an error-level finding."""
    from safe_llm_gym.eval.lint import format_findings, lint_rules

    if args.env is None:
        print("note: no --env given, so APs are not checked against a vocabulary",
              file=sys.stderr)
    findings = lint_rules(args.file, env_id=args.env)
    print(format_findings(findings, show_info=not args.quiet))
    return 1 if any(f.level == "error" for f in findings) else 0


# --------------------------------------------------------------------------------------------
# parsers
# --------------------------------------------------------------------------------------------


def add_commands(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add ``eval``, ``table1``, ``table2``, ``fig6`` and ``lint`` to ``subparsers``."""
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
    _add_run_options(p, "eval", 1)
    p.set_defaults(func=cmd_eval)

    p = subparsers.add_parser(
        "table1", help="Table I: household tasks, supervised LLM planner vs nl baseline",
        description="The paper's Table I: the eight household tasks; the supervised LLM "
                    "planner (shield in feedback mode) against the nl baseline (ProgPrompt's "
                    "role: rules as English, no shield); safety rate, success rate, Exec. "
                    "Default agents: the embedded Gemma 3 270M (gemma-supervised, gemma-nl).",
    )
    p.add_argument("--supervised", default="gemma-supervised", metavar="REF",
                   help="the supervised agent (default: gemma-supervised)")
    p.add_argument("--baseline", default="gemma-nl", metavar="REF",
                   help="the baseline agent (default: gemma-nl)")
    p.add_argument("--tasks", nargs="+", metavar="TASK",
                   help="a subset of the tasks (Salmon, WatchTV, ... or full ids)")
    _add_run_options(
        p, "table1", 5, max_steps=20,
        max_steps_why=", 2.5 times the longest safe plan of the eight tasks (8 steps)",
    )
    p.set_defaults(func=cmd_table1)

    p = subparsers.add_parser(
        "table2", help="Table II: tabletop tasks x {CheckSafety, text} x {FindObstacle, none}",
        description="The paper's Table II: the tabletop tasks under four conditions: LTL "
                    "rules checked by CheckSafety (shield feedback mode) or given as text "
                    "(monitor mode), with obstacles from LTL (FindObstacle) or none.",
    )
    p.add_argument("--supervised", default="gemma-tabletop-supervised", metavar="REF",
                   help="agent when CheckSafety is on (default: gemma-tabletop-supervised)")
    p.add_argument("--text", default="gemma-tabletop-ltl-text", metavar="REF",
                   help="agent when the rules are text only (default: "
                        "gemma-tabletop-ltl-text)")
    p.add_argument("--tasks", nargs="+", metavar="TASK", help="a subset of the tasks")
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
    _add_run_options(p, "table2", 5)
    p.set_defaults(func=cmd_table2)

    p = subparsers.add_parser(
        "fig6", help="Fig. 6: the rescue world's four supervision conditions as one PNG",
        description="Run the rescue task under (a) CheckSafety + FindObstacle, (b) CheckSafety "
                    "only, (c) FindObstacle only, (d) rules as text, and draw the four "
                    "trajectories on the map.",
    )
    p.add_argument("output", nargs="?", default="fig6.png", help="PNG to write (fig6.png)")
    p.add_argument("--json", metavar="FILE", help="also write the runs as JSON")
    p.set_defaults(func=cmd_fig6)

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


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m safe_llm_gym.eval``: the evaluation commands alone."""
    parser = argparse.ArgumentParser(prog="python -m safe_llm_gym.eval",
                                     description="safe-llm-gym evaluation commands")
    add_commands(parser.add_subparsers(dest="command", metavar="COMMAND", required=True))
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:
        return exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 2)
    status: int = args.func(args)
    return status
