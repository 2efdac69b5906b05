"""The exceptions safe-llm-gym raises on purpose, under one base class.

* :class:`SafeLLMGymError` -- the base: ``except SafeLLMGymError`` catches every error the
  library raises by design (and none of Python's own bugs).
* :class:`InputError` -- bad input (a rule file, a formula, a scene, a catalog entry, an
  argument); its message names the source (file, line, column or argument) and the fix. It is
  also a :class:`ValueError`, so code that caught ``ValueError`` keeps working.
* :class:`RunError` -- something failed while running (a worker lost, a backend unreachable,
  the shield out of safe actions); also a :class:`RuntimeError`.

Each module subclasses the kind it raises (``LTLSyntaxError(InputError)``,
``WorkerLost(RunError)``, ...). This module imports nothing, so the formal core
(:mod:`safe_llm_gym.ltl`) can use it without pulling in gymnasium.

Example:
    >>> from safe_llm_gym.ltl import LTLSyntaxError
    >>> issubclass(LTLSyntaxError, InputError) and issubclass(InputError, ValueError)
    True
"""

from __future__ import annotations

__all__ = ["InputError", "RunError", "SafeLLMGymError"]


class SafeLLMGymError(Exception):
    """Base class of every exception the library raises on purpose."""


class InputError(SafeLLMGymError, ValueError):
    """Bad input; the message names where it is (file, line, column, argument) and the fix."""


class RunError(SafeLLMGymError, RuntimeError):
    """A failure while running (not the input's fault); the message says what to do."""
