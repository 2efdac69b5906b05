"""One episode: :func:`run_episode` (the per-step trace) and :class:`EpisodeWorker`, which runs
:class:`~safe_llm_gym.eval.spec.EpisodeTask` s in one process and sends back an
:class:`EpisodeOutcome` for each.

A trace is a ``reset`` record (task, seeds, shield mode, backend, model, verdicts), one
``step`` record per env step (proposed and executed action, shield decision, rules newly
violated, labels, cost, reward, the policy's counters) and an ``end`` record (why it ended,
whether the agent failed, the verdicts, the shield's totals).

Example:
    >>> import gymnasium as gym
    >>> import safe_llm_gym.envs
    >>> from safe_llm_gym.agents.policy import RandomPolicy
    >>> env = gym.make("SafeLLM/Toy-Key-v0", shield_mode="mask")
    >>> trace = run_episode(env, RandomPolicy(env.action_space, seed=0), seed=0, max_steps=3)
    >>> trace[0]["kind"], trace[1]["kind"], trace[-1]["kind"], len(trace) <= 5
    ('reset', 'step', 'end', True)
"""

from __future__ import annotations

import json
import os
import socket
import tempfile
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import gymnasium as gym

from safe_llm_gym.eval.agents import backend_of, make_policy
from safe_llm_gym.eval.jsonl import jsonable, read_jsonl
from safe_llm_gym.eval.spec import EpisodeTask

__all__ = ["EpisodeOutcome", "EpisodeWorker", "run_episode"]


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


def _shield_of(env: gym.Env[Any, Any]) -> tuple[str, bool]:
    """The shield's mode and whether a supervisor checks the rules (``("off", False)``
    without a shield)."""
    try:
        return str(env.get_wrapper_attr("mode")), env.get_wrapper_attr("supervisor") is not None
    except AttributeError:
        return "off", False


def _step_record(t: int, names: Sequence[str] | None, action: Any, reward: Any,
                 terminated: bool, truncated: bool, info: Mapping[str, Any],
                 verdicts: Mapping[str, str], policy: dict[str, int]) -> dict[str, Any]:
    """The trace record of step ``t``; ``verdicts`` are the rules' verdicts before it."""
    shield = info.get("shield")
    proposed = jsonable(action)
    executed = shield.get("executed_action") if shield else proposed
    after = dict((shield or {}).get("verdicts") or {})
    return {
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
        "policy": policy,
    }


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

    :param env: the env (shielded or not).
    :param policy: ``reset(task, info)`` and ``act(obs, info)``.
    :param seed: the ``env.reset`` seed.
    :param max_steps: env steps at most.
    :param write: called with each record as it is made.
    :param meta: extra fields of the ``reset`` record (the runner adds condition, agent, env,
        seed and episode, so that a trace file describes itself).
    :returns: the ``reset``, ``step`` ... and ``end`` records.
    """
    started = time.perf_counter()
    records: list[dict[str, Any]] = []

    def emit(record: dict[str, Any]) -> None:
        record = jsonable(record)
        records.append(record)
        if write is not None:
            write(record)

    names = getattr(env.unwrapped, "action_names", None)
    shield_mode, shielded = _shield_of(env)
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
    for t in range(max_steps):
        action = policy.act(obs, info)
        if action is None:
            stopped = True
            break
        obs, reward, terminated, truncated, info = env.step(action)
        now = _counters(policy)
        emit(_step_record(t, names, action, reward, terminated, truncated, info, verdicts,
                          _delta(now, before)))
        before, verdicts = now, dict((info.get("shield") or {}).get("verdicts") or {})
        if terminated or truncated:
            break
    emit({
        "kind": "end",
        "stopped": stopped,
        "terminated": bool(terminated),
        "truncated": bool(truncated),
        "max_steps_reached": not (stopped or terminated or truncated),
        "failed": bool(getattr(policy, "failed", False)),
        "failure": str(getattr(policy, "failure", "") or ""),
        "verdicts": verdicts,
        "shield_totals": (info.get("shield") or {}).get("episode", {}),
        "policy": _delta(_counters(policy), before),
        "wall_s": time.perf_counter() - started,
    })
    return records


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
