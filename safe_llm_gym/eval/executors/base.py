"""What every executor shares, and the one that runs the episodes here.

* :class:`Executor` -- the protocol :func:`~safe_llm_gym.eval.runner.run_eval` drives.
* :class:`ExecutorBase` -- context-manager plumbing of the executors.
* :class:`InProcessExecutor` -- one worker in this process, the tasks in order (the default).
* :func:`portable_error`, :func:`raise_remote` -- an episode's exception sent back from a worker
  and raised here as it was raised there.

Example:
    >>> with InProcessExecutor() as ex:
    ...     ex.name, ex.workers
    ('inprocess', 1)
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Iterator, Sequence
from typing import Any, Protocol, runtime_checkable

from safe_llm_gym.eval.runner import EpisodeOutcome, EpisodeTask, EpisodeWorker

__all__ = ["Executor", "ExecutorBase", "InProcessExecutor", "portable_error", "raise_remote"]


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


class ExecutorBase:
    """``with`` support: leaving the block closes the executor."""

    name = ""
    workers = 1

    def __enter__(self) -> Any:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:  # pragma: no cover -- every executor overrides it
        raise NotImplementedError


class InProcessExecutor(ExecutorBase):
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


def portable_error(exc: BaseException, where: str) -> BaseException:
    """``exc`` if it survives pickling, else a RuntimeError with its text."""
    import pickle

    try:
        pickle.loads(pickle.dumps(exc))
        return exc
    except Exception:  # noqa: BLE001 -- any pickling failure
        return RuntimeError(f"{type(exc).__name__} in worker {where}: {exc}")


def raise_remote(exc: BaseException, tb: str, worker: str) -> None:
    """Raise an episode's exception here, with the worker's traceback as its note."""
    if hasattr(exc, "add_note"):
        exc.add_note(f"raised in worker {worker}:\n{tb}")
    raise exc
