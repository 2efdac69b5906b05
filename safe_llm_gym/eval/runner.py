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

Contents: :class:`EvalResult`, :func:`run_eval`, :func:`load_result` (here);
:class:`Job`, :class:`EvalSpec`, :func:`reset_seed`, :class:`EpisodeTask`
(:mod:`~safe_llm_gym.eval.spec`); :func:`run_episode`, :class:`EpisodeWorker`,
:class:`EpisodeOutcome` (:mod:`~safe_llm_gym.eval.episode`); :func:`read_jsonl`
(:mod:`~safe_llm_gym.eval.jsonl`); :class:`RunFolderError` (:mod:`~safe_llm_gym.eval.errors`);
all importable from here too.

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
import os
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import TYPE_CHECKING, Any

import gymnasium as gym

from safe_llm_gym.eval.agents import AgentSpec
from safe_llm_gym.eval.episode import EpisodeOutcome, EpisodeWorker, run_episode
from safe_llm_gym.eval.errors import RunFolderError
from safe_llm_gym.eval.jsonl import append_jsonl, jsonable, read_jsonl, repair_jsonl
from safe_llm_gym.eval.metrics import episode_metrics
from safe_llm_gym.eval.spec import (
    EPISODES_PER_SEED_MAX,
    EpisodeTask,
    EvalSpec,
    Job,
    episode_key,
    reset_seed,
)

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


def _safe_name(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", text).strip("_") or "_"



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
    committed: dict[str, Any] = jsonable(record)
    append_jsonl(folder.episodes, committed)
    return committed


class _Progress:
    """The tqdm bar of a run (episodes done, ETA, safety and success so far); does nothing
    when ``enabled`` is false or tqdm is missing (progress is a convenience)."""

    def __init__(self, spec: EvalSpec, done: dict[str, dict[str, Any]], enabled: bool) -> None:
        self.spec = spec
        self.bar: Any = None
        self.safe = [r["safe"] for r in done.values() if r.get("safe") is not None]
        self.success = [r["success"] for r in done.values() if r.get("success") is not None]
        self.moved: dict[str, float] = {}  # bar progress made within each episode, by its steps
        if enabled:
            try:
                from tqdm.auto import tqdm
            except ImportError:
                return
            self.bar = tqdm(total=spec.total, initial=len(done), unit="ep", desc="eval",
                            dynamic_ncols=True, smoothing=0.1,
                            bar_format="{l_bar}{bar}| {n:.1f}/{total_fmt} ep "
                                       "[{elapsed}<{remaining}, {rate_fmt}{postfix}]")
            self.postfix()

    def postfix(self) -> None:
        """Show the safety and success rates so far."""
        if self.bar is not None:
            self.bar.set_postfix(
                safety=f"{100 * sum(self.safe) / len(self.safe):.0f}%" if self.safe else "-",
                success=(f"{100 * sum(self.success) / len(self.success):.0f}%"
                         if self.success else "-"),
                refresh=False,
            )

    def _describe(self, task: EpisodeTask) -> None:
        self.bar.set_description(f"{task.job.condition} "
                                 f"{task.job.env_id.removeprefix('SafeLLM/')}")

    def on_event(self, task: EpisodeTask, event: str) -> None:
        """An event of a running episode (in-process executor): building, built, step."""
        if self.bar is None:
            return
        if event == "building":  # building an agent can take seconds (loading a model)
            self._describe(task)
            self.bar.set_postfix_str(f"building agent {task.job.agent.name}...")
        elif event == "built":
            self.postfix()
        elif event == "step" and self.moved.get(task.key, 0.0) < 0.95:
            # move within the episode, one max_steps-th per step, so the rate and ETA
            # reflect steps, not only finished episodes
            step = 1.0 / max(self.spec.max_steps, 1)
            self.bar.update(step)
            self.moved[task.key] = self.moved.get(task.key, 0.0) + step

    def episode_done(self, task: EpisodeTask, record: Mapping[str, Any]) -> None:
        """Count a committed episode."""
        if record.get("safe") is not None:
            self.safe.append(record["safe"])
        if record.get("success") is not None:
            self.success.append(record["success"])
        if self.bar is not None:
            self._describe(task)
            self.postfix()
            self.bar.update(1.0 - self.moved.pop(task.key, 0.0))

    def close(self) -> None:
        """Close the bar."""
        if self.bar is not None:
            self.bar.close()


def _records(spec: EvalSpec, done: Mapping[str, dict[str, Any]]) -> list[dict[str, Any]]:
    """The finished episodes' records in run order."""
    return [done[k] for k in (episode_key(j, s, e) for j, s, e in spec.episodes_of())
            if k in done]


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

    :param spec: what to run.
    :param run_dir: the run folder (created when missing).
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
    :returns: the records of the folder's finished episodes of ``spec``.
    :raises RunFolderError: the folder holds a run and neither flag was given, or it holds a
        run of a different spec.
    """
    import safe_llm_gym.envs  # noqa: F401 -- registers the SafeLLM/* ids
    from safe_llm_gym.eval.executors import InProcessExecutor

    folder = _Folder(Path(run_dir))
    _prepare(folder, spec, resume, overwrite)
    repair_jsonl(folder.episodes)
    wanted = {episode_key(j, s, e) for j, s, e in spec.episodes_of()}
    done = {r["key"]: r for r in read_jsonl(folder.episodes) if r["key"] in wanted}
    bar = _Progress(spec, done, progress)
    tasks = {key: EpisodeTask(key, job, seed, episode, spec.max_steps)
             for job, seed, episode in spec.episodes_of()
             if (key := episode_key(job, seed, episode)) not in done}
    runner: Executor = InProcessExecutor() if executor is None else executor
    try:
        if isinstance(runner, InProcessExecutor) and bar.bar is not None:
            outcomes = runner.run(list(tasks.values()), notify=bar.on_event)
        else:  # episodes elsewhere: the bar moves as each one arrives
            outcomes = runner.run(list(tasks.values()))
        for outcome in outcomes:
            task = tasks[outcome.key]
            if task.key in done:  # defensive: an episode is committed once
                continue
            record = _commit(folder, task, outcome)
            done[task.key] = record
            bar.episode_done(task, record)
            if on_episode_end is not None:
                on_episode_end(record)
    finally:
        if executor is None:
            runner.close()
        bar.close()
    records = _records(spec, done)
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
    records = _records(spec, done)
    return EvalResult(spec, folder.path, records, complete=len(records) == spec.total)
