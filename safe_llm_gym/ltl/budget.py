"""The work budget of a translation: states, seconds and guard memory, checked as it goes.

LTL to automata is exponential in the worst case (``G(p -> X X ... X q)`` needs ``2**n``
states), so every construction loop of the formal core asks the active :class:`Budget`
before it grows: :meth:`Budget.states` before an automaton gets another state,
:meth:`Budget.tick` in inner loops (the clock), :meth:`Budget.memory` before a list of guards
grows. A public entry point (:func:`~safe_llm_gym.ltl.translate`,
:func:`~safe_llm_gym.ltl.build_monitor`, :func:`~safe_llm_gym.ltl.diagnose`, ...) opens one
budget with :func:`scope`; the calls it makes share it, so one deadline covers the whole job.

Contents:

* :class:`Budget` and :func:`scope` -- the limits and the context that holds them.
* :class:`BudgetExceeded` -- a ``ValueError`` naming the limit hit and how to raise it.
* :data:`DEFAULT_MAX_STATES`, :data:`DEFAULT_TIMEOUT`, :data:`DEFAULT_MAX_BYTES`.

Example:
    >>> from safe_llm_gym.ltl import translate
    >>> translate("G(p -> X X X X X X q)", max_states=20)
    Traceback (most recent call last):
    ...
    safe_llm_gym.ltl.budget.BudgetExceeded: translating 'G(p -> XXXXXXq)' needs more than \
max_states=20 automaton states: split the rule into smaller rules, or raise the budget with \
max_states=N (command line: --max-states N)
"""

from __future__ import annotations

import time
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar

from safe_llm_gym.errors import InputError

__all__ = [
    "Budget", "BudgetExceeded", "scope", "current",
    "DEFAULT_MAX_STATES", "DEFAULT_TIMEOUT", "DEFAULT_MAX_BYTES",
]

DEFAULT_MAX_STATES = 4096
"""Most states any automaton built during one job may have (tableau, product, monitor)."""
DEFAULT_TIMEOUT = 5.0
"""Most seconds one job may take, counted as CPU time of the thread doing it
(``time.thread_time``): a loaded machine slows a job down but does not make it fail."""
DEFAULT_MAX_BYTES = 256 * 2**20
"""Most bytes of edge guards one job may hold (a guard over ``k`` APs is ``2**k`` bits,
128 KiB at 20 APs), counted as they are kept, and at once in any one list."""

_EXCERPT = 80


class BudgetExceeded(InputError):
    """A translation needed more than its budget.

    :ivar limit: ``"max_states"``, ``"timeout"``, ``"max_bytes"`` or ``"max_nnf_size"``.
    :ivar value: the limit's value.
    :ivar formula: the formula text (shortened).
    """

    def __init__(
        self, limit: str, value: float, formula: str, what: str, flag: str, how: str = ""
    ) -> None:
        self.limit = limit
        self.value = value
        self.formula = formula
        how = how or f"raise the budget with {limit}=N (command line: {flag})"
        super().__init__(
            f"translating {formula!r} {what}: split the rule into smaller rules, or {how}"
        )


class Budget:
    """Limits on one job; see the module docstring.

    :param formula: the formula being worked on (named in errors).
    :param max_states: most states of any automaton built.
    :param timeout: most CPU seconds (of this thread) from now.
    :param max_bytes: most bytes of guards in one list of edges.
    :raises ValueError: a limit is not a positive number.
    """

    __slots__ = ("formula", "max_states", "timeout", "max_bytes", "deadline", "kept")

    def __init__(
        self,
        formula: str = "",
        max_states: int = DEFAULT_MAX_STATES,
        timeout: float = DEFAULT_TIMEOUT,
        max_bytes: int = DEFAULT_MAX_BYTES,
    ) -> None:
        if isinstance(max_states, bool) or not isinstance(max_states, int) or max_states < 1:
            raise ValueError(f"max_states must be a positive int, got {max_states!r}")
        if (
            isinstance(timeout, bool)
            or not isinstance(timeout, int | float)
            or not timeout > 0
        ):
            raise ValueError(f"timeout must be a positive number of seconds, got {timeout!r}")
        if isinstance(max_bytes, bool) or not isinstance(max_bytes, int) or max_bytes < 1:
            raise ValueError(f"max_bytes must be a positive int, got {max_bytes!r}")
        text = formula if len(formula) <= _EXCERPT else formula[: _EXCERPT - 3] + "..."
        self.formula = text
        self.max_states = max_states
        self.timeout = float(timeout)
        self.max_bytes = max_bytes
        self.deadline = time.thread_time() + self.timeout
        self.kept = 0  # bytes of guards kept so far by the job

    def states(self, n: int) -> None:
        """Check that an automaton may have ``n`` states (and the clock)."""
        if n > self.max_states:
            raise BudgetExceeded(
                "max_states", self.max_states, self.formula,
                f"needs more than max_states={self.max_states} automaton states",
                "--max-states N",
            )
        self.tick()

    def tick(self) -> None:
        """Check the clock."""
        if time.thread_time() > self.deadline:
            raise BudgetExceeded(
                "timeout", self.timeout, self.formula,
                f"took longer than timeout={self.timeout:g} CPU seconds", "--timeout SECONDS",
            )

    def memory(self, n_guards: int, guard_bits: int) -> None:
        """Check that ``n_guards`` more guards of ``guard_bits`` bits each fit beside those
        kept (and the clock)."""
        need = n_guards * (guard_bits // 8 + 1)
        if self.kept + need > self.max_bytes:
            raise BudgetExceeded(
                "max_bytes", self.max_bytes, self.formula,
                f"needs more than max_bytes={self.max_bytes} bytes of edge guards (one guard "
                f"over {guard_bits.bit_length() - 1} APs takes {guard_bits // 8} bytes)",
                "", "raise the budget with max_bytes=N (Python API)",
            )
        self.tick()

    def keep(self, n_guards: int, guard_bits: int) -> None:
        """Count ``n_guards`` guards of ``guard_bits`` bits as kept by the job (checked)."""
        self.memory(n_guards, guard_bits)
        self.kept += n_guards * (guard_bits // 8 + 1)


_ACTIVE: ContextVar[Budget | None] = ContextVar("safe_llm_gym_ltl_budget", default=None)


def current() -> Budget:
    """The budget of the job in progress (a default one when none is open)."""
    active = _ACTIVE.get()
    return active if active is not None else Budget()


@contextmanager
def scope(
    formula: object,
    max_states: int | None = None,
    timeout: float | None = None,
    max_bytes: int | None = None,
) -> Iterator[Budget]:
    """Open a budget for a job on ``formula``, or join the one already open.

    With every limit ``None`` inside an open job, the open budget is reused (one deadline
    for the whole job); otherwise a new budget with the given limits (defaults for ``None``)
    is active until the block ends.
    """
    outer = _ACTIVE.get()
    if outer is not None and max_states is None and timeout is None and max_bytes is None:
        yield outer
        return
    budget = Budget(
        str(formula),
        DEFAULT_MAX_STATES if max_states is None else max_states,
        DEFAULT_TIMEOUT if timeout is None else timeout,
        DEFAULT_MAX_BYTES if max_bytes is None else max_bytes,
    )
    token = _ACTIVE.set(budget)
    try:
        yield budget
    finally:
        _ACTIVE.reset(token)
