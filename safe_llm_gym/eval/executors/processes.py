"""Episodes in local processes: :class:`ProcessExecutor`.

Each worker is a ``spawn``ed process running one
:class:`~safe_llm_gym.eval.runner.EpisodeWorker`; a worker that dies mid-episode costs only
that episode, which runs again on a fresh worker, up to ``max_attempts`` times in all (then
:class:`~safe_llm_gym.eval.errors.WorkerLost`).
"""

from __future__ import annotations

import collections
import signal
import time
import traceback
from collections.abc import Iterator, Sequence
from typing import Any

from safe_llm_gym.eval.errors import WorkerLost
from safe_llm_gym.eval.executors.base import ExecutorBase, portable_error, raise_remote
from safe_llm_gym.eval.runner import EpisodeOutcome, EpisodeTask, EpisodeWorker

__all__ = ["ProcessExecutor"]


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
                conn.send(("error", portable_error(exc, worker.name), traceback.format_exc()))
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


class ProcessExecutor(ExecutorBase):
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
                        raise_remote(message[1], message[2], proc.name)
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
