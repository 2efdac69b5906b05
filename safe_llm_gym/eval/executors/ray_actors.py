"""Episodes on Ray actors: :class:`RayExecutor`, and the helpers that start Ray locally.

* :class:`RayExecutor` -- one Ray actor per worker on a running cluster (``address``) or on a
  local Ray instance it starts and stops (``pip install 'safe-llm-gym[ray]'``).
* :func:`import_ray`, :func:`local_pythonpath`, :func:`ray_init_local` -- Ray, or a message
  saying how to install it; the import path workers need; a loopback-only local instance.
"""

from __future__ import annotations

import collections
import os
import sys
import time
import traceback
from collections.abc import Iterator, Sequence
from typing import Any

from safe_llm_gym.eval.errors import ExecutorUnavailable, WorkerLost
from safe_llm_gym.eval.executors.base import ExecutorBase, portable_error, raise_remote
from safe_llm_gym.eval.runner import EpisodeOutcome, EpisodeTask, EpisodeWorker

__all__ = ["RayExecutor", "import_ray", "local_pythonpath", "ray_init_local"]

_RAY_HINT = "pip install 'safe-llm-gym[ray]' (or pip install ray)"


class _RayWorker:
    """The body of a Ray actor: one EpisodeWorker per actor process."""

    def __init__(self) -> None:
        self.worker = EpisodeWorker()

    def ready(self) -> str:
        return self.worker.name

    def run(self, task: EpisodeTask) -> tuple[Any, ...]:
        try:
            return ("ok", self.worker.run(task))
        except BaseException as exc:  # noqa: BLE001 -- sent back, raised there
            return ("error", portable_error(exc, self.worker.name), traceback.format_exc())


def import_ray() -> Any:
    """The ``ray`` module; :class:`ExecutorUnavailable` saying how to install it if missing."""
    try:
        import ray
    except ImportError as exc:
        raise ExecutorUnavailable(f"--executor ray needs Ray: {_RAY_HINT}") from exc
    return ray


def local_pythonpath() -> str:
    """This process's import path as ``PYTHONPATH``, for workers of a local Ray instance (so
    they import the same ``safe_llm_gym``, and the same modules of ``python:`` agents)."""
    paths = [os.path.abspath(p or os.curdir) for p in sys.path]
    return os.pathsep.join(dict.fromkeys(p for p in paths if os.path.isdir(p)))


def ray_init_local(num_cpus: int) -> None:
    """Start a Ray instance on this machine only: loopback address, no dashboard, workers
    importing what this process imports (:func:`local_pythonpath`).

    :raises ExecutorUnavailable: Ray's node did not register within Ray's own 30 s (an overloaded
        host); the message says so.
    """
    ray = import_ray()
    try:
        ray.init(num_cpus=num_cpus, include_dashboard=False, _node_ip_address="127.0.0.1",
                 runtime_env={"env_vars": {"PYTHONPATH": local_pythonpath()}},
                 log_to_driver=False, configure_logging=False)
    except Exception as exc:
        if "timed out during startup" not in str(exc):
            raise
        raise ExecutorUnavailable(
            "the local Ray instance did not start: Ray gives its node 30 s to register, and "
            f"this machine (load average {os.getloadavg()[0]:.0f} on {os.cpu_count()} CPUs) "
            "did not make it; try again when it is less busy, or use --workers N (local "
            "processes)") from None


class RayExecutor(ExecutorBase):
    """One Ray actor per worker; episodes are actor tasks.

    :param address: a running cluster (``auto``, ``ray://HOST:10001``, ``HOST:6379``); None:
        use the Ray instance this process already has, else start a local one (stopped by
        :meth:`close`).
    :param workers: actors (one CPU each); default: the cluster's CPUs.
    :param max_attempts: as :class:`ProcessExecutor`'s.
    :param queue_depth: episodes queued on each actor at a time (default 2: the actor starts
        the next while this process writes the last one's files; 1: strictly one each).

    On a cluster every node needs ``safe_llm_gym`` installed (and the agents' models); the
    run folder stays on this machine: the actors send their traces and calls back.
    """

    name = "ray"

    def __init__(self, address: str | None = None, workers: int | None = None, *,
                 max_attempts: int = 3, queue_depth: int = 2) -> None:
        if workers is not None and int(workers) < 1:
            raise ValueError(f"workers must be >= 1, got {workers}")
        if int(max_attempts) < 1:
            raise ValueError(f"max_attempts must be >= 1, got {max_attempts}")
        if int(queue_depth) < 1:
            raise ValueError(f"queue_depth must be >= 1, got {queue_depth}")
        self.queue_depth = int(queue_depth)
        self.address = address
        self.workers = int(workers) if workers is not None else 0
        self.max_attempts = int(max_attempts)
        self._started_ray = False
        self._actors: list[Any] = []
        self._actor_class: Any = None
        self._closed = False

    def _new_actor(self) -> Any:
        return self._actor_class.remote()

    def start(self) -> RayExecutor:
        """Connect to (or start) Ray and start the actors now (else on the first run)."""
        if self._closed:
            raise RuntimeError("this executor is closed")
        ray = import_ray()
        if not ray.is_initialized():
            if self.address:
                ray.init(address=self.address, log_to_driver=False)
            else:
                ray_init_local(self.workers or (os.cpu_count() or 1))
                self._started_ray = True
        if not self.workers:
            self.workers = max(1, int(ray.cluster_resources().get("CPU", 1)))
        if self._actor_class is None:
            self._actor_class = ray.remote(num_cpus=1, max_restarts=0,
                                           max_task_retries=0)(_RayWorker)
        new = [self._new_actor() for _ in range(self.workers - len(self._actors))]
        ray.get([a.ready.remote() for a in new])
        self._actors += new
        return self

    def run(self, tasks: Sequence[EpisodeTask]) -> Iterator[EpisodeOutcome]:
        """Submit the tasks to the actors, ``queue_depth`` at a time each (an actor runs its
        tasks in order, so the next one starts while this process is still taking in the
        last one's outcome); yield outcomes as they end.

        An actor that dies takes the episodes queued on it along: each goes back to the
        front of the queue (none of them had finished, so none runs twice).
        """
        ray = import_ray()
        from ray.exceptions import RayActorError

        self.start()
        pending = collections.deque(tasks)
        attempts: collections.Counter[str] = collections.Counter()
        queued: dict[Any, int] = {actor: 0 for actor in self._actors}
        last_arrival: dict[Any, float] = {}
        busy: dict[Any, tuple[Any, EpisodeTask, float]] = {}
        try:
            while pending or busy:
                for actor in list(queued):
                    while pending and queued[actor] < self.queue_depth:
                        task = pending.popleft()
                        attempts[task.key] += 1
                        queued[actor] += 1
                        busy[actor.run.remote(task)] = (actor, task, time.perf_counter())
                done, _ = ray.wait(list(busy), num_returns=1)
                for ref in done:
                    actor, task, sent = busy.pop(ref)
                    try:
                        message = ray.get(ref)
                    except RayActorError:
                        if actor in queued:
                            del queued[actor]
                            self._actors.remove(actor)
                            replacement = self._new_actor()
                            self._actors.append(replacement)
                            queued[replacement] = 0
                        if attempts[task.key] >= self.max_attempts:
                            raise WorkerLost(
                                f"episode {task.key} was sent to a Ray actor "
                                f"{attempts[task.key]} times and each time the actor died; "
                                "it is left unfinished -- "
                                "rerun with --resume once the cause is fixed") from None
                        pending.appendleft(task)
                        continue
                    queued[actor] -= 1
                    if message[0] == "error":
                        raise_remote(message[1], message[2], "ray actor")
                    outcome: EpisodeOutcome = message[1]
                    arrived = time.perf_counter()
                    # the actor could start this task once it had sent the one before
                    start = max(sent, last_arrival.get(actor, sent))
                    last_arrival[actor] = arrived
                    outcome.roundtrip_s = arrived - start
                    yield outcome
        finally:
            for actor in {actor for actor, _, _ in busy.values()}:  # abandoned: stop them
                ray.kill(actor, no_restart=True)
                if actor in self._actors:
                    self._actors.remove(actor)

    def close(self) -> None:
        """Stop the actors, and the local Ray instance if this executor started it."""
        self._closed = True
        if not self._actors and not self._started_ray:
            return
        ray = import_ray()
        for actor in self._actors:
            ray.kill(actor, no_restart=True)
        self._actors = []
        if self._started_ray:
            ray.shutdown()
            self._started_ray = False
