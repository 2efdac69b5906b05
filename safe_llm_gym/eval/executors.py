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

Contents: :class:`Executor`, :class:`InProcessExecutor`, :class:`ProcessExecutor`,
:class:`RayExecutor`, :class:`WorkerLost`, :class:`ExecutorUnavailable`, :data:`EXECUTORS`,
:func:`make_executor`, :func:`import_ray`, :func:`ray_init_local`, :func:`local_pythonpath`.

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

import collections
import functools
import os
import signal
import sys
import time
import traceback
from collections.abc import Callable, Iterator, Sequence
from typing import Any, Protocol, runtime_checkable

from safe_llm_gym.eval.errors import ExecutorUnavailable, WorkerLost
from safe_llm_gym.eval.runner import EpisodeOutcome, EpisodeTask, EpisodeWorker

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
_RAY_HINT = "pip install 'safe-llm-gym[ray]' (or pip install ray)"


@runtime_checkable
class Executor(Protocol):
    """Runs episode tasks and yields their outcomes as they end (any order).

    ``name`` is the executor's kind, ``workers`` how many episodes it runs at once.
    """

    name: str
    workers: int

    def run(self, tasks: Sequence[EpisodeTask]) -> Iterator[EpisodeOutcome]:
        """Yield one outcome per task; stopping the iteration abandons the rest."""
        ...

    def close(self) -> None:
        """Stop the workers (the executor cannot be used afterwards)."""
        ...


class _Base:
    name = ""
    workers = 1

    def __enter__(self) -> Any:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:  # pragma: no cover -- every executor overrides it
        raise NotImplementedError


class InProcessExecutor(_Base):
    """One :class:`~safe_llm_gym.eval.runner.EpisodeWorker` in this process, tasks in order."""

    name = "inprocess"
    workers = 1

    def __init__(self) -> None:
        self._worker: EpisodeWorker | None = None

    def run(self, tasks: Sequence[EpisodeTask],
            notify: Callable[[EpisodeTask, str], None] | None = None,
            ) -> Iterator[EpisodeOutcome]:
        """Run the tasks one after another, here.

        :param notify: called with a task and each event of its episode (``"building"``,
            ``"built"``, ``"step"``: :meth:`~safe_llm_gym.eval.runner.EpisodeWorker.run`) as
            it happens -- the progress bar of :func:`~safe_llm_gym.eval.runner.run_eval`.
        """
        if self._worker is None:
            self._worker = EpisodeWorker()
        for task in tasks:
            if notify is None:
                yield self._worker.run(task)
            else:
                yield self._worker.run(task, functools.partial(notify, task))

    def close(self) -> None:
        """Close the worker's env."""
        if self._worker is not None:
            self._worker.close()
            self._worker = None


def _portable(exc: BaseException, where: str) -> BaseException:
    """``exc`` if it survives pickling, else a RuntimeError with its text."""
    import pickle

    try:
        pickle.loads(pickle.dumps(exc))
        return exc
    except Exception:  # noqa: BLE001 -- any pickling failure
        return RuntimeError(f"{type(exc).__name__} in worker {where}: {exc}")


def _raise_remote(exc: BaseException, tb: str, worker: str) -> None:
    """Raise an episode's exception here, with the worker's traceback as its note."""
    if hasattr(exc, "add_note"):
        exc.add_note(f"raised in worker {worker}:\n{tb}")
    raise exc


# --------------------------------------------------------------------------------------------
# local processes
# --------------------------------------------------------------------------------------------


def _process_main(conn: Any) -> None:
    """A local worker: run the tasks that arrive on ``conn`` until it closes or sends None."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the dispatcher's to handle
    worker = EpisodeWorker()
    conn.send(("ready", worker.name))
    try:
        while True:
            try:
                task = conn.recv()
            except (EOFError, OSError):
                break
            if task is None:
                break
            try:
                outcome = worker.run(task)
            except BaseException as exc:  # noqa: BLE001 -- sent back, raised there
                conn.send(("error", _portable(exc, worker.name), traceback.format_exc()))
            else:
                conn.send(("ok", outcome))
    finally:
        worker.close()


class _Proc:
    """One local worker process and its end of the pipe."""

    def __init__(self, context: Any) -> None:
        parent, child = context.Pipe()
        self.conn = parent
        self.process = context.Process(target=_process_main, args=(child,), daemon=True,
                                       name="safe-llm-gym-worker")
        self.process.start()
        child.close()
        self.name = f"pid {self.process.pid}"

    def wait_ready(self) -> None:
        """Wait for the worker's hello (it has imported the library)."""
        try:
            _, name = self.conn.recv()
        except (EOFError, OSError):
            self.kill()
            raise RuntimeError(
                f"a worker process exited while starting (exit code {self.process.exitcode}); "
                "its error is printed above") from None
        self.name = str(name)

    def send(self, task: EpisodeTask) -> bool:
        """Hand the worker a task; False when it is gone."""
        try:
            self.conn.send(task)
            return True
        except (OSError, ValueError):
            return False

    def receive(self) -> tuple[Any, ...] | None:
        """The worker's answer, or None when it died without one."""
        try:
            message: tuple[Any, ...] | None = self.conn.recv() if self.conn.poll() else None
            return message
        except (EOFError, OSError):
            return None

    def stop(self, timeout: float = 5.0) -> None:
        try:
            self.conn.send(None)
        except (OSError, ValueError):
            pass
        self.process.join(timeout)
        if self.process.is_alive():
            self.process.kill()
            self.process.join()
        self.conn.close()

    def kill(self) -> None:
        self.process.kill()
        self.process.join()
        self.conn.close()


class ProcessExecutor(_Base):
    """``workers`` local worker processes (``multiprocessing``, ``spawn``).

    :param workers: processes (>= 1).
    :param max_attempts: times an episode may be started before its worker's deaths count as
        the episode's fault (:class:`WorkerLost`).

    The processes start on first use (or :meth:`start`) and each imports the library once;
    they stay up across :meth:`run` calls until :meth:`close`.
    """

    name = "processes"

    def __init__(self, workers: int = 2, *, max_attempts: int = 3) -> None:
        if int(workers) < 1:
            raise ValueError(f"workers must be >= 1, got {workers}")
        if int(max_attempts) < 1:
            raise ValueError(f"max_attempts must be >= 1, got {max_attempts}")
        import multiprocessing

        self.workers = int(workers)
        self.max_attempts = int(max_attempts)
        self._context = multiprocessing.get_context("spawn")
        self._idle: list[_Proc] = []
        self._closed = False

    def start(self) -> ProcessExecutor:
        """Start the worker processes now (else on the first :meth:`run`)."""
        if self._closed:
            raise RuntimeError("this executor is closed")
        starting = [_Proc(self._context) for _ in range(self.workers - len(self._idle))]
        try:
            for proc in starting:
                proc.wait_ready()
        except RuntimeError:
            for proc in starting:
                if proc.process.is_alive():
                    proc.kill()
            raise
        self._idle += starting
        return self

    def run(self, tasks: Sequence[EpisodeTask]) -> Iterator[EpisodeOutcome]:
        """Run the tasks on the worker processes; yield each outcome as it arrives."""
        from multiprocessing.connection import wait

        self.start()
        pending = collections.deque(tasks)
        attempts: collections.Counter[str] = collections.Counter()
        busy: dict[Any, tuple[_Proc, EpisodeTask, float]] = {}  # sentinel -> ...

        def lost(proc: _Proc, task: EpisodeTask) -> None:
            proc.kill()
            self._lost(task, attempts, proc)
            pending.appendleft(task)
            replacement = _Proc(self._context)
            replacement.wait_ready()
            self._idle.append(replacement)

        try:
            while pending or busy:
                while pending and self._idle:
                    proc, task = self._idle.pop(), pending.popleft()
                    attempts[task.key] += 1
                    if not proc.send(task):
                        lost(proc, task)
                        continue
                    busy[proc.process.sentinel] = (proc, task, time.perf_counter())
                conns = {proc.conn: sentinel for sentinel, (proc, _, _) in busy.items()}
                ready = wait([*conns, *busy])
                for sentinel in dict.fromkeys(conns.get(r, r) for r in ready):
                    proc, task, sent = busy.pop(sentinel)
                    message = proc.receive()
                    if message is None:  # it died mid-episode
                        lost(proc, task)
                        continue
                    self._idle.append(proc)
                    if message[0] == "error":
                        _raise_remote(message[1], message[2], proc.name)
                    outcome: EpisodeOutcome = message[1]
                    outcome.roundtrip_s = time.perf_counter() - sent
                    yield outcome
        finally:
            for proc, _, _ in busy.values():  # abandoned episodes: stop their workers
                proc.kill()

    def _lost(self, task: EpisodeTask, attempts: collections.Counter[str], proc: _Proc) -> None:
        if attempts[task.key] >= self.max_attempts:
            raise WorkerLost(
                f"episode {task.key} was started {attempts[task.key]} times and each time its "
                f"worker died (last: {proc.name}, exit code {proc.process.exitcode}); it is "
                "left unfinished -- rerun with --resume once the cause is fixed"
            )

    def close(self) -> None:
        """Stop the worker processes."""
        self._closed = True
        for proc in self._idle:
            proc.stop()
        self._idle = []


# --------------------------------------------------------------------------------------------
# Ray
# --------------------------------------------------------------------------------------------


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
            return ("error", _portable(exc, self.worker.name), traceback.format_exc())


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


class RayExecutor(_Base):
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
                        _raise_remote(message[1], message[2], "ray actor")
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
