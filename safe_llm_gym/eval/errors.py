"""The exceptions of an evaluation run (light: this module imports nothing heavy).

* :class:`RunFolderError` -- the run folder cannot be used as asked (it holds a run and
  neither ``resume`` nor ``overwrite`` is given, or its spec differs).
* :class:`WorkerLost` -- an episode's worker died every time it ran the episode.
* :class:`ExecutorUnavailable` -- the executor cannot run here (Ray missing, its node down).

All three are :class:`~safe_llm_gym.errors.RunError` s (and so :class:`RuntimeError` s). They
live here, not beside the runner and the executors that raise them (which re-export them), so
that the command line can name them without importing gymnasium or numpy.

Example:
    >>> from safe_llm_gym.errors import RunError
    >>> all(issubclass(e, RunError) for e in (RunFolderError, WorkerLost, ExecutorUnavailable))
    True
"""

from __future__ import annotations

from safe_llm_gym.errors import RunError

__all__ = ["ExecutorUnavailable", "RunFolderError", "WorkerLost"]


class RunFolderError(RunError):
    """The run folder cannot be used as asked (exists without ``--resume``, other spec)."""


class WorkerLost(RunError):
    """An episode's worker died ``max_attempts`` times: the episode is not run again."""


class ExecutorUnavailable(RunError):
    """The executor cannot run here: Ray is not installed, or its local node did not start."""
