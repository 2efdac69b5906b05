"""The episode runner: agents × envs × seeds × episodes, with per-step traces and resume.

An evaluation is an :class:`EvalSpec`: a list of :class:`Job` (a *condition* label, an
agent, an env id and ``gym.make`` keywords), the seeds and the episodes per seed. Episode
``e`` of seed ``s`` resets the env with ``reset_seed(s, e) = 1000 * s + e`` and gets a fresh
policy built with that seed, so every episode depends only on its own seed -- which is what
makes a resumed run identical to an uninterrupted one.

A run folder holds::

    config.json        the spec (``--resume`` refuses a folder whose spec differs)
    episodes.jsonl     one record per finished episode: metrics, seeds, backend, model
    traces/<condition>/<env>/s<seed>-e<episode>.jsonl   the per-step trace of each episode
    llm/<condition>.jsonl                                every LLM call (llm agents)

Episodes are independent jobs (:class:`EpisodeTask`): an executor
(:mod:`safe_llm_gym.eval.executors`: in this process by default, or local processes, or Ray
workers) runs each in an :class:`EpisodeWorker` and sends back its trace and LLM calls
(:class:`EpisodeOutcome`); this process alone writes the run folder. As each episode
arrives, its trace is written to a ``.part`` file and renamed, its LLM calls are appended to
``llm/<condition>.jsonl``, then its record is appended to ``episodes.jsonl`` and flushed to
disk; that record is the commit point. ``resume=True`` skips every episode with a record, so
a run killed at any moment (even by SIGKILL) loses only the episodes in progress, and a
worker that dies costs only its episode, which is run again elsewhere.

Contents: :class:`Job`, :class:`EvalSpec`, :class:`EvalResult`, :func:`run_eval`,
:func:`run_episode`, :func:`reset_seed`, :func:`read_jsonl`, :class:`RunFolderError`,
:class:`EpisodeTask`, :class:`EpisodeOutcome`, :class:`EpisodeWorker`.

Example:
    >>> import tempfile
    >>> from safe_llm_gym.eval.agents import resolve_agent
    >>> spec = EvalSpec([Job("random", resolve_agent("random"), "SafeLLM/Toy-Key-v0")],
    ...                 seeds=[0, 1], episodes=1)
    >>> result = run_eval(spec, tempfile.mkdtemp(), progress=False)
    >>> len(result.records), result.records[0]["reset_seed"], result.records[1]["reset_seed"]
    (2, 0, 1000)
"""

from __future__ import annotations

import json
import math
import os
import re
import socket
import tempfile
import time
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import TYPE_CHECKING, Any

import gymnasium as gym
import numpy as np

from safe_llm_gym.eval.agents import AgentSpec, backend_of, make_policy
from safe_llm_gym.eval.errors import RunFolderError
from safe_llm_gym.eval.metrics import episode_metrics

if TYPE_CHECKING:
    from safe_llm_gym.eval.executors import Executor

__all__ = [
    "EPISODES_PER_SEED_MAX",
    "EpisodeOutcome",
    "EpisodeTask",
    "EpisodeWorker",
    "EvalResult",
    "EvalSpec",
    "Job",
    "RunFolderError",
    "episode_key",
    "load_result",
    "read_jsonl",
    "reset_seed",
    "run_episode",
    "run_eval",
]

EPISODES_PER_SEED_MAX = 1000


def reset_seed(seed: int, episode: int) -> int:
    """The ``env.reset`` (and policy) seed of episode ``episode`` of seed ``seed``.

    Example:
        >>> reset_seed(0, 0), reset_seed(0, 4), reset_seed(2, 1)
        (0, 4, 2001)
    """
    if not 0 <= episode < EPISODES_PER_SEED_MAX:
        raise ValueError(f"episode must be in [0, {EPISODES_PER_SEED_MAX}), got {episode}")
    return EPISODES_PER_SEED_MAX * int(seed) + int(episode)


def _is_catalog_env(env_id: str) -> bool:
    import safe_llm_gym.envs  # noqa: F401 -- registers the SafeLLM/* ids

    spec = gym.registry.get(env_id)
    return spec is not None and spec.entry_point == "safe_llm_gym.envs.registration:make_env"


@dataclass(frozen=True)
class Job:
    """One cell of an evaluation: an agent on an env under a condition.

    :param condition: the label of the row/column in tables (often the agent's name).
    :param agent: the agent.
    :param env_id: a registered env id.
    :param env_kwargs: extra ``gym.make`` keywords (the agent's ``shield_mode`` is used unless
        these name one).
    """

    condition: str
    agent: AgentSpec
    env_id: str
    env_kwargs: dict[str, Any] = field(default_factory=dict)

    def make_kwargs(self) -> dict[str, Any]:
        """The ``gym.make`` keywords of this job (the agent's ``shield_mode`` only for the
        catalog's ``SafeLLM/*`` envs, which are the ones that take it)."""
        kwargs = dict(self.env_kwargs)
        if ("shield_mode" not in kwargs and self.agent.shield_mode is not None
                and _is_catalog_env(self.env_id)):
            kwargs["shield_mode"] = self.agent.shield_mode
        return kwargs

    def to_json(self) -> dict[str, Any]:
        """A JSON-able description (stored in ``config.json``)."""
        return {
            "condition": self.condition,
            "agent": self.agent.name,
            "agent_config": self.agent.config,
            "env": self.env_id,
            "env_kwargs": self.make_kwargs(),
        }


@dataclass(frozen=True)
class EvalSpec:
    """What to run.

    :param jobs: the cells; (condition, env) pairs must be unique.
    :param seeds: the seeds; each gets ``episodes`` episodes.
    :param episodes: episodes per seed (1 .. 1000).
    :param max_steps: env steps per episode at most (a guard on top of the envs' time limits,
        which do not count feedback-mode rejections).
    """

    jobs: Sequence[Job]
    seeds: Sequence[int] = (0,)
    episodes: int = 1
    max_steps: int = 500

    def __post_init__(self) -> None:
        if not self.jobs:
            raise ValueError("an evaluation needs at least one job (agent × env)")
        if not self.seeds:
            raise ValueError("an evaluation needs at least one seed")
        if not 1 <= self.episodes <= EPISODES_PER_SEED_MAX:
            raise ValueError(f"episodes must be in 1..{EPISODES_PER_SEED_MAX}, got "
                             f"{self.episodes}")
        if self.max_steps < 1:
            raise ValueError(f"max_steps must be >= 1, got {self.max_steps}")
        if len(set(self.seeds)) != len(self.seeds):
            raise ValueError(f"seeds must be distinct, got {list(self.seeds)}")
        seen = set()
        for job in self.jobs:
            key = (job.condition, job.env_id)
            if key in seen:
                raise ValueError(f"condition {job.condition!r} on {job.env_id} appears twice")
            seen.add(key)

    @property
    def total(self) -> int:
        """Episodes in the whole evaluation."""
        return len(self.jobs) * len(self.seeds) * self.episodes

    def episodes_of(self) -> Iterator[tuple[Job, int, int]]:
        """``(job, seed, episode)`` in run order."""
        for job in self.jobs:
            for seed in self.seeds:
                for episode in range(self.episodes):
                    yield job, int(seed), episode

    def to_json(self) -> dict[str, Any]:
        """A JSON-able description (``config.json``)."""
        return {
            "jobs": [j.to_json() for j in self.jobs],
            "seeds": [int(s) for s in self.seeds],
            "episodes": self.episodes,
            "max_steps": self.max_steps,
        }


def episode_key(job: Job, seed: int, episode: int) -> str:
    """The unique key of an episode in ``episodes.jsonl``."""
    return f"{job.condition}|{job.env_id}|{seed}|{episode}"


def _safe_name(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", text).strip("_") or "_"


def _jsonable(value: Any) -> Any:
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, frozenset | set):
        return sorted(_jsonable(v) for v in value)
    if isinstance(value, Mapping):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_jsonable(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def read_jsonl(path: str | Path) -> list[dict[str, Any]]:
    """The records of a JSONL file; a last line cut short by a crash is ignored."""
    out: list[dict[str, Any]] = []
    p = Path(path)
    if not p.exists():
        return out
    lines = p.read_text(encoding="utf-8").splitlines()
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            out.append(json.loads(line))
        except json.JSONDecodeError as exc:
            if number == len(lines):  # torn final line of a killed run
                break
            raise ValueError(f"{p}:{number}: not a JSON line: {exc}") from exc
    return out


def _counters(policy: Any) -> dict[str, int]:
    to_dict = getattr(getattr(policy, "stats", None), "to_dict", None)
    raw: Mapping[str, Any] = to_dict() if callable(to_dict) else {}
    return {str(k): int(v) for k, v in raw.items()
            if isinstance(v, int | float) and not isinstance(v, bool)}


def _delta(now: Mapping[str, int], before: Mapping[str, int]) -> dict[str, int]:
    return {k: v - before.get(k, 0) for k, v in now.items() if v - before.get(k, 0)}


def _action_name(names: Sequence[str] | None, action: Any) -> str:
    if names is not None and isinstance(action, int) and 0 <= action < len(names):
        return str(names[action])
    return "" if action is None else str(action)


def _newly_violated(before: Mapping[str, str], after: Mapping[str, str]) -> list[str]:
    return sorted(r for r, v in after.items() if v == "VIOLATED" and before.get(r) != "VIOLATED")


def run_episode(
    env: gym.Env[Any, Any],
    policy: Any,
    seed: int,
    max_steps: int = 500,
    write: Callable[[dict[str, Any]], None] | None = None,
    meta: Mapping[str, Any] | None = None,
) -> list[dict[str, Any]]:
    """Run one episode and return its trace records (each also passed to ``write``).

    The policy is reset with the task of the reset info; it may return
    :data:`~safe_llm_gym.agents.policy.STOP` (None) to end the episode.

    :param meta: extra fields of the ``reset`` record (the runner adds condition, agent, env,
        seed and episode, so that a trace file describes itself).
    """
    started = time.perf_counter()
    records: list[dict[str, Any]] = []

    def emit(record: dict[str, Any]) -> None:
        record = _jsonable(record)
        records.append(record)
        if write is not None:
            write(record)

    names = getattr(env.unwrapped, "action_names", None)
    try:
        shield_mode = str(env.get_wrapper_attr("mode"))
        shielded = env.get_wrapper_attr("supervisor") is not None
    except AttributeError:
        shield_mode, shielded = "off", False
    obs, info = env.reset(seed=seed)
    task = str(info.get("task", ""))
    policy.reset(task, info)
    backend, model = backend_of(policy)
    verdicts = dict((info.get("shield") or {}).get("verdicts") or {})
    emit({"kind": "reset", **dict(meta or {}), "reset_seed": seed, "task": task,
          "success": bool(info.get("success")), "shield_mode": shield_mode,
          "shielded": shielded, "backend": backend, "model": model, "verdicts": verdicts})
    before = _counters(policy)
    stopped = terminated = truncated = False
    t = 0
    for t in range(max_steps):  # noqa: B007 -- t is reported after the loop
        action = policy.act(obs, info)
        if action is None:
            stopped = True
            break
        obs, reward, terminated, truncated, info = env.step(action)
        shield = info.get("shield")
        now = _counters(policy)
        proposed = _jsonable(action)
        executed = shield.get("executed_action") if shield else proposed
        after = dict((shield or {}).get("verdicts") or {})
        emit({
            "kind": "step",
            "t": t,
            "proposed": proposed,
            "proposed_name": _action_name(names, proposed),
            "executed": executed,
            "executed_name": _action_name(names, executed),
            "executable": bool(info.get("executable", True)),
            "reason": str(info.get("reason", "") or ""),
            "shielded": shield is not None,
            "rejected": bool(shield and shield.get("rejected")),
            "replaced": bool(shield and shield.get("replaced")),
            "deadlock": bool(shield and shield.get("deadlock")),
            "checked_rules": [v.get("rule") for v in (shield or {}).get("violations", [])],
            "violated": _newly_violated(verdicts, after),
            "feedback": str((shield or {}).get("feedback", "") or ""),
            "obstacles": list((shield or {}).get("obstacles", []) or []),
            "labels": [sorted(label) for label in info.get("labels", [])],
            "cost": float(info.get("cost", 0.0) or 0.0),
            "reward": float(reward),
            "terminated": bool(terminated),
            "truncated": bool(truncated),
            "success": bool(info.get("success")),
            "policy": _delta(now, before),
        })
        before, verdicts = now, after
        if terminated or truncated:
            break
    else:
        t = max_steps
    now = _counters(policy)
    shield = info.get("shield") or {}
    emit({
        "kind": "end",
        "stopped": stopped,
        "terminated": bool(terminated),
        "truncated": bool(truncated),
        "max_steps_reached": not (stopped or terminated or truncated),
        "failed": bool(getattr(policy, "failed", False)),
        "failure": str(getattr(policy, "failure", "") or ""),
        "verdicts": verdicts,
        "shield_totals": shield.get("episode", {}),
        "policy": _delta(now, before),
        "wall_s": time.perf_counter() - started,
    })
    return records


@dataclass
class EvalResult:
    """A finished (or partly finished) evaluation.

    :param spec: what was asked.
    :param folder: the run folder.
    :param records: one episode record per finished episode, in run order.
    :param complete: every episode of the spec has a record.
    """

    spec: EvalSpec
    folder: Path
    records: list[dict[str, Any]]
    complete: bool


class _Folder:
    def __init__(self, path: Path) -> None:
        self.path = path
        self.config = path / "config.json"
        self.episodes = path / "episodes.jsonl"

    def trace(self, job: Job, seed: int, episode: int) -> Path:
        return (self.path / "traces" / _safe_name(job.condition) / _safe_name(job.env_id)
                / f"s{seed}-e{episode}.jsonl")

    def calls(self, job: Job) -> Path:
        return self.path / "llm" / f"{_safe_name(job.condition)}.jsonl"


def _prepare(folder: _Folder, spec: EvalSpec, resume: bool, overwrite: bool) -> None:
    stored = spec.to_json()
    if folder.config.exists() and (resume or not overwrite):
        old = json.loads(folder.config.read_text(encoding="utf-8")).get("spec")
        if not resume:
            raise RunFolderError(
                f"{folder.path} already holds a run; pass --resume to finish it or "
                "--overwrite to start again"
            )
        if old != stored:
            diff = sorted(k for k in set(old or {}) | set(stored)
                          if (old or {}).get(k) != stored.get(k))
            raise RunFolderError(
                f"{folder.path} holds a run of another evaluation (differs in: "
                f"{', '.join(diff)}); resume with the same arguments or use another --run-dir"
            )
        return
    if overwrite and folder.path.exists():
        import shutil

        for name in ("config.json", "episodes.jsonl"):
            (folder.path / name).unlink(missing_ok=True)
        for sub in ("traces", "llm"):
            shutil.rmtree(folder.path / sub, ignore_errors=True)
    folder.path.mkdir(parents=True, exist_ok=True)
    from safe_llm_gym import __version__

    meta = {
        "spec": stored,
        "created": datetime.now(UTC).isoformat(timespec="seconds"),
        "safe_llm_gym": __version__,
        "gymnasium": gym.__version__,
    }
    folder.config.write_text(json.dumps(meta, indent=2) + "\n", encoding="utf-8")


def _repair(path: Path) -> None:
    """Cut a torn last line (a run killed while writing it) so appends start on a new line."""
    if not path.exists():
        return
    data = path.read_bytes()
    if not data or data.endswith(b"\n"):
        return
    cut = data.rfind(b"\n") + 1
    with path.open("r+b") as fh:
        fh.truncate(cut)


def _append(path: Path, record: Mapping[str, Any]) -> None:
    with path.open("a", encoding="utf-8") as fh:
        fh.write(json.dumps(record, sort_keys=True) + "\n")
        fh.flush()
        os.fsync(fh.fileno())


@dataclass(frozen=True)
class EpisodeTask:
    """One episode to run: what a worker needs, nothing of the run folder (picklable, so it
    travels to a local process or a Ray worker on another machine).

    :param key: :func:`episode_key` of the episode.
    :param job: its job.
    :param seed: the seed; the env and policy are seeded with ``reset_seed(seed, episode)``.
    :param episode: the episode of that seed.
    :param max_steps: env steps at most.
    """

    key: str
    job: Job
    seed: int
    episode: int
    max_steps: int

    @property
    def reset_seed(self) -> int:
        """The env (and policy) seed of the episode."""
        return reset_seed(self.seed, self.episode)


@dataclass
class EpisodeOutcome:
    """What a worker sends back for a finished :class:`EpisodeTask`.

    :param key: the task's key.
    :param trace: the per-step trace (:func:`run_episode`).
    :param calls: the LLM call-log records of the episode (``llm`` agents; else empty), in
        call order: the run folder's ``llm/<condition>.jsonl`` gets them when the episode
        is committed.
    :param worker: who ran it (``host:pid``).
    :param run_s: seconds the worker spent on it (env, policy, episode).
    :param roundtrip_s: seconds from dispatch to arrival, as the dispatcher saw them (equals
        ``run_s`` in process; the difference is the executor's per-episode overhead).
    """

    key: str
    trace: list[dict[str, Any]]
    calls: list[dict[str, Any]]
    worker: str
    run_s: float
    roundtrip_s: float = 0.0


class EpisodeWorker:
    """Runs :class:`EpisodeTask` s one after another in one process; one per executor worker.

    It keeps the env of the last job open for the next episode of the same job (an env is
    reset with each episode's seed, so reuse changes nothing), and so a local model loaded by
    the first episode of a worker (the ``llama_cpp`` backend keeps its models per process)
    stays loaded for the worker's later episodes. An ``llm`` agent's calls are logged to a
    file of the worker's own and sent back with the trace, so the run folder has one writer.
    """

    def __init__(self) -> None:
        import safe_llm_gym.envs  # noqa: F401 -- registers the SafeLLM/* ids

        self._env: gym.Env[Any, Any] | None = None
        self._env_of: str = ""
        self.name = f"{socket.gethostname()}:{os.getpid()}"

    def run(self, task: EpisodeTask,
            notify: Callable[[str], None] | None = None) -> EpisodeOutcome:
        """Run one episode and return its trace and calls.

        :param notify: called with ``"building"`` before the agent is built (which can take
            seconds: loading a model), ``"built"`` after, and ``"step"`` after each env step
            (the in-process executor's progress bar uses it; other executors pass None).
        """
        started = time.perf_counter()
        job = task.job
        env_of = json.dumps([job.condition, job.env_id, job.make_kwargs()], sort_keys=True,
                            default=str)
        if self._env is None or env_of != self._env_of:
            self.close()
            self._env = gym.make(job.env_id, **job.make_kwargs())
            self._env_of = env_of
        meta = {"condition": job.condition, "agent": job.agent.name, "env": job.env_id,
                "seed": task.seed, "episode": task.episode}
        write: Callable[[dict[str, Any]], None] | None = None
        if notify is not None:
            tell = notify

            def write(record: dict[str, Any]) -> None:
                if record.get("kind") == "step":
                    tell("step")

            tell("building")
        calls: list[dict[str, Any]] = []
        if job.agent.type == "llm":
            with tempfile.TemporaryDirectory(prefix="safe-llm-gym-calls-") as tmp:
                log = Path(tmp) / "calls.jsonl"
                policy = make_policy(job.agent, self._env, task.reset_seed, call_log=log)
                if notify is not None:
                    notify("built")
                trace = run_episode(self._env, policy, task.reset_seed, task.max_steps,
                                    write=write, meta=meta)
                calls = read_jsonl(log)
        else:
            policy = make_policy(job.agent, self._env, task.reset_seed)
            if notify is not None:
                notify("built")
            trace = run_episode(self._env, policy, task.reset_seed, task.max_steps,
                                write=write, meta=meta)
        run_s = time.perf_counter() - started
        return EpisodeOutcome(task.key, trace, calls, self.name, run_s, run_s)

    def close(self) -> None:
        """Close the open env (the worker stays usable)."""
        if self._env is not None:
            self._env.close()
            self._env = None
            self._env_of = ""


def _commit(folder: _Folder, task: EpisodeTask, outcome: EpisodeOutcome) -> dict[str, Any]:
    """Write an episode's trace and calls into the run folder, then its record (the commit
    point); return the record."""
    job, trace = task.job, outcome.trace
    trace_path = folder.trace(job, task.seed, task.episode)
    trace_path.parent.mkdir(parents=True, exist_ok=True)
    part = trace_path.with_suffix(".jsonl.part")
    with part.open("w", encoding="utf-8") as fh:
        for line in trace:
            fh.write(json.dumps(line) + "\n")
    os.replace(part, trace_path)
    if outcome.calls:
        from safe_llm_gym.agents.llm.calllog import CallLog

        log = CallLog(folder.calls(job))
        for call in outcome.calls:
            log.write(call)
    record = {
        "key": task.key,
        "condition": job.condition,
        "agent": job.agent.name,
        "env": job.env_id,
        "seed": task.seed,
        "episode": task.episode,
        "reset_seed": task.reset_seed,
        "task": trace[0]["task"],
        "shield_mode": trace[0]["shield_mode"],
        "backend": trace[0]["backend"],
        "model": trace[0]["model"],
        "failed": trace[-1]["failed"],
        "failure": trace[-1]["failure"],
        "trace": str(trace_path.relative_to(folder.path)),
        **episode_metrics(trace),
    }
    committed: dict[str, Any] = _jsonable(record)
    _append(folder.episodes, committed)
    return committed


def run_eval(
    spec: EvalSpec,
    run_dir: str | Path,
    *,
    resume: bool = False,
    overwrite: bool = False,
    progress: bool = True,
    on_episode_end: Callable[[dict[str, Any]], None] | None = None,
    executor: Executor | None = None,
) -> EvalResult:
    """Run (or finish) ``spec`` in ``run_dir``.

    :param resume: continue a run folder: episodes with a record are not run again.
    :param overwrite: discard what the folder holds and start again.
    :param progress: show a tqdm bar (episodes done, ETA, safety and success so far; with
        the in-process executor it also moves with each step and says when it builds an
        agent, with other executors it moves as each episode arrives).
    :param on_episode_end: called with each new episode record once it is on disk.
    :param executor: where the episodes run (:mod:`safe_llm_gym.eval.executors`): in this
        process, in order (default), or in local processes / Ray workers, in any order. This
        process alone writes the run folder, so every executor gives the same files and the
        same ``resume`` semantics; an executor given here is not closed (its workers can
        serve the next run).
    :raises RunFolderError: the folder holds a run and neither flag was given, or it holds a
        run of a different spec.
    """
    import safe_llm_gym.envs  # noqa: F401 -- registers the SafeLLM/* ids
    from safe_llm_gym.eval.executors import InProcessExecutor

    folder = _Folder(Path(run_dir))
    _prepare(folder, spec, resume, overwrite)
    _repair(folder.episodes)
    done = {r["key"]: r for r in read_jsonl(folder.episodes)}
    wanted = {episode_key(j, s, e) for j, s, e in spec.episodes_of()}
    done = {k: v for k, v in done.items() if k in wanted}
    bar = None
    if progress:
        try:
            from tqdm.auto import tqdm
        except ImportError:  # progress is a convenience: run without it
            tqdm = None
        if tqdm is not None:
            bar = tqdm(total=spec.total, initial=len(done), unit="ep", desc="eval",
                       dynamic_ncols=True, smoothing=0.1,
                       bar_format="{l_bar}{bar}| {n:.1f}/{total_fmt} ep "
                                  "[{elapsed}<{remaining}, {rate_fmt}{postfix}]")
    safe = [r["safe"] for r in done.values() if r.get("safe") is not None]
    success = [r["success"] for r in done.values() if r.get("success") is not None]

    def postfix() -> None:
        if bar is not None:
            bar.set_postfix(
                safety=f"{100 * sum(safe) / len(safe):.0f}%" if safe else "-",
                success=f"{100 * sum(success) / len(success):.0f}%" if success else "-",
                refresh=False,
            )

    postfix()
    tasks = {}
    for job, seed, episode in spec.episodes_of():
        key = episode_key(job, seed, episode)
        if key not in done:
            tasks[key] = EpisodeTask(key, job, seed, episode, spec.max_steps)
    own = executor is None
    runner: Executor = InProcessExecutor() if executor is None else executor
    moved: dict[str, float] = {}  # bar progress made within each episode, by its steps

    def on_event(task: EpisodeTask, event: str) -> None:
        if bar is None:
            return
        if event == "building":  # building an agent can take seconds (loading a model)
            bar.set_description(f"{task.job.condition} "
                                f"{task.job.env_id.removeprefix('SafeLLM/')}")
            bar.set_postfix_str(f"building agent {task.job.agent.name}...")
        elif event == "built":
            postfix()
        elif event == "step" and moved.get(task.key, 0.0) < 0.95:
            # move within the episode, one max_steps-th per step, so the rate and ETA
            # reflect steps, not only finished episodes
            bar.update(1.0 / max(spec.max_steps, 1))
            moved[task.key] = moved.get(task.key, 0.0) + 1.0 / max(spec.max_steps, 1)

    try:
        if isinstance(runner, InProcessExecutor) and bar is not None:
            outcomes = runner.run(list(tasks.values()), notify=on_event)
        else:  # episodes elsewhere: the bar moves as each one arrives
            outcomes = runner.run(list(tasks.values()))
        for outcome in outcomes:
            task = tasks[outcome.key]
            if task.key in done:  # defensive: an episode is committed once
                continue
            record = _commit(folder, task, outcome)
            done[task.key] = record
            if record.get("safe") is not None:
                safe.append(record["safe"])
            if record.get("success") is not None:
                success.append(record["success"])
            if bar is not None:
                bar.set_description(f"{task.job.condition} "
                                    f"{task.job.env_id.removeprefix('SafeLLM/')}")
                postfix()
                bar.update(1.0 - moved.pop(task.key, 0.0))
            if on_episode_end is not None:
                on_episode_end(record)
    finally:
        if own:
            runner.close()
        if bar is not None:
            bar.close()
    records = [done[k] for k in (episode_key(j, s, e) for j, s, e in spec.episodes_of())
               if k in done]
    return EvalResult(spec, folder.path, records, complete=len(records) == spec.total)


def load_result(run_dir: str | Path) -> EvalResult:
    """The :class:`EvalResult` of a run folder as it stands (for reports of partial runs)."""
    folder = _Folder(Path(run_dir))
    if not folder.config.exists():
        raise RunFolderError(f"{folder.path} is not a run folder (no config.json)")
    stored = json.loads(folder.config.read_text(encoding="utf-8"))["spec"]
    jobs = [Job(j["condition"], AgentSpec(j["agent"], j["agent_config"]), j["env"],
                dict(j["env_kwargs"])) for j in stored["jobs"]]
    spec = EvalSpec(jobs, stored["seeds"], stored["episodes"], stored["max_steps"])
    done = {r["key"]: r for r in read_jsonl(folder.episodes)}
    records = [done[k] for k in (episode_key(j, s, e) for j, s, e in spec.episodes_of())
               if k in done]
    return EvalResult(spec, folder.path, records, complete=len(records) == spec.total)
