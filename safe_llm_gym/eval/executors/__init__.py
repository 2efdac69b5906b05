"""Where the episodes of an evaluation run: in this process, in local processes, on Ray.

An executor takes the :class:`~safe_llm_gym.eval.runner.EpisodeTask` s that
:func:`~safe_llm_gym.eval.runner.run_eval` has not finished yet and yields an
:class:`~safe_llm_gym.eval.runner.EpisodeOutcome` for each as it ends, in any order. Every
worker is one :class:`~safe_llm_gym.eval.runner.EpisodeWorker` in a process of its own, so
an agent's model or backend is loaded once per worker (the ``llama_cpp`` backend keeps its
model per process: one Ray actor per worker holds it; the OpenAI backend is stateless) and
the worker keeps its env open across the episodes of a job. Executors never touch the run
folder: ``run_eval`` commits what they yield, so all three write the same files.

* :class:`InProcessExecutor` -- one worker in this process, the tasks in order (the default;
  the main job's path).
* :class:`ProcessExecutor` -- ``workers`` local processes (``spawn``ed; they import the same
  ``safe_llm_gym`` as this process).
* :class:`RayExecutor` -- one Ray actor per worker on a running cluster (``address``) or on a
  local Ray instance it starts and stops (``pip install 'safe-llm-gym[ray]'``).

A worker that dies mid-episode (killed, out of memory, its node lost) costs only that
episode: the executor starts a fresh worker and runs the episode again, up to
``max_attempts`` times in all (then :class:`WorkerLost`). An exception raised by an
episode (a bad agent config, a backend that is down) is raised here as it was raised there.
When the caller stops reading (Ctrl-C, an error while committing), the episodes in flight
are abandoned and their workers stopped, so nothing stale reaches a later run.

Contents: :class:`Executor`, :class:`InProcessExecutor` (:mod:`.base`),
:class:`ProcessExecutor` (:mod:`.processes`), :class:`RayExecutor`, :func:`import_ray`,
:func:`ray_init_local`, :func:`local_pythonpath` (:mod:`.ray_actors`), :class:`WorkerLost`,
:class:`ExecutorUnavailable` (:mod:`safe_llm_gym.eval.errors`), :data:`EXECUTORS`,
:func:`make_executor`.

Example:
    >>> from safe_llm_gym.eval.agents import resolve_agent
    >>> from safe_llm_gym.eval.runner import EpisodeTask, Job
    >>> job = Job("random", resolve_agent("random"), "SafeLLM/Toy-Key-v0")
    >>> tasks = [EpisodeTask(f"k{s}", job, s, 0, 50) for s in (0, 1)]
    >>> with make_executor("inprocess") as ex:
    ...     [(o.key, o.trace[0]["reset_seed"]) for o in ex.run(tasks)]
    [('k0', 0), ('k1', 1000)]
"""

from __future__ import annotations

import os

from safe_llm_gym.eval.errors import ExecutorUnavailable, WorkerLost
from safe_llm_gym.eval.executors.base import Executor, InProcessExecutor
from safe_llm_gym.eval.executors.processes import ProcessExecutor
from safe_llm_gym.eval.executors.ray_actors import (
    RayExecutor,
    import_ray,
    local_pythonpath,
    ray_init_local,
)

__all__ = [
    "EXECUTORS",
    "Executor",
    "ExecutorUnavailable",
    "InProcessExecutor",
    "ProcessExecutor",
    "RayExecutor",
    "WorkerLost",
    "import_ray",
    "local_pythonpath",
    "make_executor",
    "ray_init_local",
]

EXECUTORS = ("inprocess", "processes", "ray")


def make_executor(kind: str = "inprocess", workers: int | None = None,
                  address: str | None = None) -> Executor:
    """The executor of a kind in :data:`EXECUTORS` (the ``--executor`` values).

    :param workers: ``processes``: processes (default: the CPUs); ``ray``: actors (default:
        the cluster's CPUs); ``inprocess``: must be None or 1.
    :param address: ``ray`` only: the cluster to connect to.
    :raises ValueError: an unknown kind, or options the kind does not take.

    Example:
        >>> make_executor("processes", workers=2).workers
        2
        >>> make_executor("inprocess", workers=2)
        Traceback (most recent call last):
        ...
        ValueError: the inprocess executor runs one episode at a time; --workers 2 needs --executor processes or ray
    """  # noqa: E501
    if kind not in EXECUTORS:
        raise ValueError(f"executor must be one of {', '.join(EXECUTORS)}, got {kind!r}")
    if workers is not None and int(workers) < 1:
        raise ValueError(f"--workers must be >= 1, got {workers}")
    if address and kind != "ray":
        raise ValueError(f"--address names a Ray cluster: it needs --executor ray (got {kind})")
    if kind == "inprocess":
        if workers not in (None, 1):
            raise ValueError(f"the inprocess executor runs one episode at a time; --workers "
                             f"{workers} needs --executor processes or ray")
        return InProcessExecutor()
    if kind == "processes":
        return ProcessExecutor(int(workers) if workers else (os.cpu_count() or 1))
    return RayExecutor(address=address or None, workers=workers)
