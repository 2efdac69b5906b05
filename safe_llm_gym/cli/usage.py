"""The one usage-error path of the ``safe-llm-gym`` command line.

* :class:`UsageError` -- bad usage or input of a command: reported in one line on standard
  error (``safe-llm-gym: error: ...``), no traceback, exit status 2.
* :func:`command` -- the decorator every handler carries: it turns a :class:`UsageError` (and
  the expected input errors it is told about) into that line and exit status 2. It is the only
  place that prints a usage error, so a handler called straight from Python (``args.func(args)``)
  behaves as the command line does.
* :func:`print_error` -- the ``safe-llm-gym: error: ...`` line itself; :func:`error_text` the
  message of an expected exception.

Example:
    >>> import argparse
    >>> @command
    ... def cmd_demo(args: argparse.Namespace) -> int:
    ...     raise UsageError("give --seed or --seeds, not both")
    >>> import contextlib, io
    >>> err = io.StringIO()
    >>> with contextlib.redirect_stderr(err):
    ...     status = cmd_demo(argparse.Namespace())
    >>> status, err.getvalue(), cmd_demo.__name__
    (2, 'safe-llm-gym: error: give --seed or --seeds, not both\\n', 'cmd_demo')
"""

from __future__ import annotations

import argparse
import functools
import sys
from collections.abc import Callable
from typing import overload

from safe_llm_gym.errors import InputError

__all__ = ["PROG", "Handler", "UsageError", "command", "error_text", "print_error"]

PROG = "safe-llm-gym"

Handler = Callable[[argparse.Namespace], int]
"""A command's handler: the parsed arguments in, the exit status out."""


class UsageError(InputError):
    """A problem with the command line or its inputs: printed without traceback, exit 2."""


def print_error(message: str) -> None:
    """Print ``safe-llm-gym: error: MESSAGE`` on standard error."""
    print(f"{PROG}: error: {message}", file=sys.stderr)


def error_text(exc: BaseException) -> str:
    """The text of an expected error (a :class:`KeyError`'s message, not its repr)."""
    if isinstance(exc, KeyError) and exc.args:
        return str(exc.args[0])
    return str(exc)


@overload
def command(handler: Handler, /) -> Handler: ...


@overload
def command(
    *, expected: tuple[type[BaseException], ...] = ()
) -> Callable[[Handler], Handler]: ...


def command(
    handler: Handler | None = None, /, *, expected: tuple[type[BaseException], ...] = ()
) -> Handler | Callable[[Handler], Handler]:
    """Wrap a command handler so that bad usage or input is one line and exit status 2.

    :param handler: the handler (when used as ``@command``).
    :param expected: more exception classes that mean bad input for this command (e.g.
        ``ValueError`` from a catalog lookup); reported like a :class:`UsageError`.
    :returns: the wrapped handler (same ``__name__`` and ``__doc__``), or a decorator when
        called with ``expected`` only.
    """

    def wrap(inner: Handler) -> Handler:
        caught: tuple[type[BaseException], ...] = (UsageError, *expected)

        @functools.wraps(inner)
        def run(args: argparse.Namespace) -> int:
            try:
                return inner(args)
            except caught as exc:
                print_error(error_text(exc))
                return 2

        return run

    return wrap(handler) if handler is not None else wrap
