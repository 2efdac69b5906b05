"""The ``safe-llm-gym`` command line (also ``python -m safe_llm_gym``: the same :func:`main`).

Contents:

* :func:`main` -- the entry point (``safe-llm-gym = safe_llm_gym.cli:main``); returns the exit
  status instead of exiting, so it can be called from Python and tests.
* :func:`build_parser` -- the :mod:`argparse` parser with every command group.
* :data:`COMMAND_GROUPS` -- the functions that add a group of sub-commands, one module each;
  a new group is one more ``add_*(subparsers)`` function that registers its parsers with
  ``set_defaults(func=handler)``, appended here. A handler takes the parsed
  :class:`argparse.Namespace`, returns the exit status and carries
  :func:`~safe_llm_gym.cli.usage.command`, the one place a usage error is printed.

The groups:

* :mod:`~safe_llm_gym.cli.ltl` -- ``ltl translate``, ``ltl monitor``, ``ltl check``: automata,
  monitors and diagnostics of formulas.
* :mod:`~safe_llm_gym.cli.evaluate` -- ``eval`` (agents × envs × seeds × episodes),
  ``table1``, ``table2``, ``fig6`` (the paper's experiments) and ``lint`` (a rule file's
  diagnostics); :mod:`~safe_llm_gym.cli.runs` holds the options and the run that the run
  commands share.
* :mod:`~safe_llm_gym.cli.train` -- ``train`` (an RL baseline) and ``aps`` (an env's AP
  vocabulary).

Exit status: 0 done; 1 ``ltl check`` or ``lint`` found an error, or an episode's worker died
every time it ran it; 2 bad usage or input (one line on standard error, no traceback, from
:class:`~safe_llm_gym.cli.usage.UsageError`); 130 a run interrupted by Ctrl-C or SIGTERM (the
finished episodes are kept, the partial table is written, and ``--resume`` continues).

Example:
    >>> main(["ltl", "translate", "--monitor", "G a"])
    HOA: v1
    name: "Ga"
    States: 1
    Start: 0
    AP: 1 "a"
    acc-name: all
    Acceptance: 0 t
    properties: trans-labels explicit-labels state-acc deterministic
    --BODY--
    State: 0
    [0] 0
    --END--
    0
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Callable, Sequence

from safe_llm_gym.cli.evaluate import add_eval_commands
from safe_llm_gym.cli.ltl import add_ltl_commands
from safe_llm_gym.cli.train import add_train_commands, env_vocabulary
from safe_llm_gym.cli.usage import PROG, UsageError

__all__ = ["COMMAND_GROUPS", "PROG", "UsageError", "build_parser", "env_vocabulary", "main"]

COMMAND_GROUPS: list[Callable[[argparse._SubParsersAction[argparse.ArgumentParser]], None]] = [
    add_ltl_commands,
    add_eval_commands,
    add_train_commands,
]
"""Functions adding one group of sub-commands each, in the order ``--help`` lists them."""


def build_parser(argv: Sequence[str] | None = None) -> argparse.ArgumentParser:
    """The parser of the ``safe-llm-gym`` command line.

    :param argv: the command line about to be parsed; when it names the ``ltl`` group, only
        that group is built (it imports nothing beyond the formal core, so ``ltlcross`` can
        call the translator quickly).
    :returns: the parser; each sub-command's ``func`` default is its handler.
    """
    from safe_llm_gym import __version__

    parser = argparse.ArgumentParser(
        prog=PROG,
        description="Gymnasium environments and wrappers with an LTL safety shield.",
    )
    parser.add_argument("--version", action="version", version=f"{PROG} {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    only_ltl = bool(argv) and argv[0] == "ltl"  # type: ignore[index]
    for add in COMMAND_GROUPS:
        if only_ltl and add is not add_ltl_commands:
            continue
        add(subparsers)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line ``argv``; return the exit status.

    :param argv: the arguments (default: ``sys.argv[1:]``).
    :returns: 0 done, 1 a command found an error, 2 bad usage or input, 130 interrupted.
    """
    args_list = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser(args_list)
    try:
        args = parser.parse_args(args_list)
    except SystemExit as exc:  # --help, --version, usage errors
        return exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 2)
    try:
        status: int = args.func(args)
        return status
    except BrokenPipeError:  # e.g. piped into head: stop quietly, as Unix filters do
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())  # no second error when Python flushes stdout
        return 0
