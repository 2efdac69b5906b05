"""What the run commands (``eval``, ``table1``, ``table2``) share: their options and the run.

* :func:`add_run_options` -- the ``episodes``, ``agents``, ``execution`` and ``output`` option
  groups; :func:`add_key_value_options` -- repeatable ``--FLAG KEY=VALUE`` options.
* :func:`seeds_of`, :func:`agent_of`, :func:`env_ids`, :func:`check_backend`,
  :func:`executor_of` -- those options read into seeds, agent specs, env ids, an executor.
* :func:`run_and_report` -- run an :class:`~safe_llm_gym.eval.runner.EvalSpec` into the run
  folder, print the Markdown table, write the reports; Ctrl-C or SIGTERM stop it with the
  partial table written (exit 130), a worker lost every time exits 1.
* :data:`RUN_ERRORS` -- the exceptions that mean bad usage or input for these commands.

Example:
    >>> import argparse
    >>> p = argparse.ArgumentParser()
    >>> add_run_options(p, "eval", 1)
    >>> args = p.parse_args(["-n", "3"])
    >>> seeds_of(args, 1), args.default_run_dir.as_posix()
    ([0, 1, 2], 'runs/eval')
"""

from __future__ import annotations

import argparse
import fnmatch
import signal
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from safe_llm_gym.cli.usage import PROG, UsageError, print_error
from safe_llm_gym.eval.errors import ExecutorUnavailable, RunFolderError, WorkerLost

__all__ = ["RUN_ERRORS", "add_key_value_options", "add_run_options", "agent_of",
           "check_backend", "command_line", "env_ids", "executor_of", "run_and_report",
           "seeds_of"]

RUN_ERRORS: tuple[type[BaseException], ...] = (
    RunFolderError, ExecutorUnavailable, ValueError, TypeError, KeyError, FileNotFoundError)
"""Bad usage or input of a run command: a bad agent or env reference, option or run folder."""


def add_key_value_options(p: argparse.ArgumentParser | argparse._ArgumentGroup,
                          options: dict[str, str]) -> None:
    """Add repeatable ``--FLAG KEY=VALUE`` options (read them with
    :func:`~safe_llm_gym.eval.agents.parse_options`).

    :param p: the parser or argument group.
    :param options: each flag with its help.
    """
    for flag, text in options.items():
        p.add_argument(flag, action="append", metavar="KEY=VALUE", help=text)


def add_run_options(
    p: argparse.ArgumentParser, command: str, n_seeds: int, max_steps: int = 500,
    max_steps_why: str = "",
) -> None:
    """Add the ``episodes``, ``agents``, ``execution`` and ``output`` option groups.

    :param p: the command's parser.
    :param command: its name (the default run folder is ``runs/<command>``).
    :param n_seeds: the default number of seeds.
    :param max_steps: the default of ``--max-steps``.
    :param max_steps_why: why that default, for the help (starts with ``", "``).
    """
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
    add_key_value_options(g, {
        "--backend-option": "an option of the backend (repeatable), e.g. path=calls.jsonl, "
                            "model=gpt-4o-mini, base_url=http://127.0.0.1:8000/v1",
        "--agent-option": "override a key of every agent's config (repeatable), e.g. "
                          "max_retries=3, action_filter=executable, prompt=household",
    })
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


def seeds_of(args: argparse.Namespace, default: int) -> list[int]:
    """The seeds ``--seeds`` or ``-n/--n-seeds`` ask for (``default`` seeds without either).

    :raises UsageError: both given, or ``-n`` below 1.
    """
    if args.seeds is not None and args.n_seeds is not None:
        raise UsageError("give --seeds or --n-seeds, not both")
    if args.seeds is not None:
        return list(args.seeds)
    n = args.n_seeds if args.n_seeds is not None else default
    if n < 1:
        raise UsageError(f"--n-seeds must be >= 1, got {n}")
    return list(range(n))


def agent_of(ref: str, args: argparse.Namespace) -> Any:
    """The :class:`~safe_llm_gym.eval.agents.AgentSpec` of ``ref`` with ``--agent-option``
    applied, and ``--backend``/``--backend-option`` when it is an ``llm`` agent."""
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


def command_line() -> str:
    """The command that is running, when it is the ``safe-llm-gym`` command (or ``python -m
    safe_llm_gym``); "" when called from Python."""
    import shlex

    first = Path(sys.argv[0]).name if sys.argv else ""
    if first == PROG:
        return shlex.join([PROG, *sys.argv[1:]])
    if first == "__main__.py" and Path(sys.argv[0]).parent.name == "safe_llm_gym":
        return shlex.join(["python", "-m", "safe_llm_gym", *sys.argv[1:]])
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


def check_backend(args: argparse.Namespace, agents: Sequence[Any]) -> None:
    """Refuse ``--backend``/``--backend-option`` when no agent is an ``llm`` agent.

    :raises UsageError: they would apply to nothing.
    """
    if (args.backend or args.backend_option) and not any(a.type == "llm" for a in agents):
        names = ", ".join(f"{a.name} ({a.type})" for a in agents)
        raise UsageError(f"--backend/--backend-option apply to llm agents only; none of {names} "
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
        raise UsageError(str(exc)) from None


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
            raise UsageError(f"agent {job.agent.name!r}: {exc}") from None
        finally:
            env.close()


def run_and_report(args: argparse.Namespace, spec: Any, title: str,
                   tables: Callable[[list[dict[str, Any]]], list[str]]) -> int:
    """Run ``spec`` into the run folder and write its reports; print the Markdown table.

    :param args: the parsed run options.
    :param spec: the :class:`~safe_llm_gym.eval.runner.EvalSpec`.
    :param title: the reports' title.
    :param tables: the extra tables (e.g. Table I's layout) of the summary rows.
    :returns: 0 done, 1 an episode's worker was lost every time, 130 interrupted (Ctrl-C or
        SIGTERM; the partial table is written and ``--resume`` continues).
    :raises UsageError: ``--resume`` with ``--overwrite``, a search agent on a world it
        cannot plan on, or a bad executor option.
    """
    from safe_llm_gym.eval.report import summarize, write_reports
    from safe_llm_gym.eval.runner import load_result, run_eval

    if args.resume and args.overwrite:
        raise UsageError("give --resume or --overwrite, not both")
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
        print_error(str(exc))
        result = load_result(args.run_dir)
    finally:
        try:
            executor.close()
        finally:
            if previous is not None:
                signal.signal(signal.SIGTERM, previous)
    text, paths = write_reports(result, title, tables(summarize(result)),
                                plot=not args.no_plot, command=command_line())
    print(text, end="")
    print(f"wrote {', '.join(str(p) for p in paths)}", file=sys.stderr)
    if not result.complete:
        print(f"{len(result.records)} of {result.spec.total} episodes done; continue with the "
              f"same command and --resume --run-dir {args.run_dir}", file=sys.stderr)
    return 130 if interrupted else 1 if lost else 0



def env_ids(patterns: Sequence[str]) -> list[str]:
    """The registered env ids of ``--env`` ids and glob patterns, each once, in order.

    :raises UsageError: a pattern matches nothing, or an id is not registered (with the
        closest ids).
    """
    import difflib

    import gymnasium as gym

    import safe_llm_gym.envs  # noqa: F401 -- registers the catalog

    out: list[str] = []
    known = list(gym.registry)
    for pattern in patterns:
        if any(ch in pattern for ch in "*?["):
            found = [k for k in known if fnmatch.fnmatchcase(k, pattern)]
            if not found:
                raise UsageError(f"no registered env matches {pattern!r}")
        elif pattern in gym.registry:
            found = [pattern]
        else:
            close = difflib.get_close_matches(pattern, known, n=3, cutoff=0.5)
            hint = f"; did you mean {', '.join(close)}?" if close else ""
            raise UsageError(f"env {pattern!r} is not registered{hint}")
        out += [f for f in found if f not in out]
    return out
