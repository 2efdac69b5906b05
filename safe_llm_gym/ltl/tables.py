"""Flat numpy tables over several LTL3 monitors: step, judge and vet them all at once.

Contents:

* :class:`MonitorTables` -- the transition tables and verdicts of a tuple of
  :class:`~safe_llm_gym.ltl.Monitor` laid end to end in flat arrays, so that one numpy
  indexing expression steps every monitor (and every candidate action) at once.

States are per-monitor integers (an ``int64`` array with one entry per monitor, the last
axis of every array here); letters are each monitor's own letter of a label
(:meth:`~safe_llm_gym.ltl.Monitor.letter`). Monitors too wide for a full table (more than
:data:`~safe_llm_gym.ltl.monitor.FULL_TABLE_MAX_APS` APs) are stepped one by one through
:meth:`~safe_llm_gym.ltl.Monitor.step_batch`; everything else is the same.

This module imports numpy and the monitors only (no gymnasium): it is automata code, used by
:class:`safe_llm_gym.shield.Supervisor`.

Example:
    >>> import numpy as np
    >>> from safe_llm_gym.ltl import build_monitor
    >>> lava, key = build_monitor("G !lava"), build_monitor("!door W key")
    >>> tables = MonitorTables((lava, key))
    >>> letters = np.array([lava.letter({"door"}), key.letter({"door"})])
    >>> tables.violated(tables.step(tables.initial, letters)).tolist()
    [False, True]
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from safe_llm_gym.ltl.monitor import Monitor, Verdict

__all__ = ["MonitorTables"]

_VIOLATED = int(Verdict.VIOLATED)


def _offsets(sizes: npt.NDArray[np.int64]) -> npt.NDArray[np.int64]:
    """Where each block starts when blocks of ``sizes`` are laid end to end."""
    out: npt.NDArray[np.int64] = np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(np.int64)
    return out[: len(sizes)]


class MonitorTables:
    """The monitors' tables laid end to end: ``step``, ``violated`` and ``bad_letters``.

    :param monitors: the monitors, in rule order (the last axis of every state and letter
        array follows it); none is allowed (every method then works on empty arrays).

    The arrays (read-only by convention): ``initial`` (each monitor's initial state),
    ``verdicts`` (flat ``int8`` verdict of every state, monitor ``m``'s states from
    ``state_base[m]``), and, when :attr:`vectorised`, ``table`` (flat successors, monitor
    ``m``'s row of state ``s`` from ``table_base[m] + s * width[m]``) and ``letter_base``
    (monitor ``m``'s letters from ``letter_base[m]`` in :meth:`bad_letters`'s flat table).

    Example:
        >>> from safe_llm_gym.ltl import build_monitor
        >>> tables = MonitorTables((build_monitor("G !a"),))
        >>> tables.vectorised, tables.width.tolist(), tables.verdict_names(tables.initial)
        (True, [2], ['UNDECIDED'])
    """

    def __init__(self, monitors: Sequence[Monitor]) -> None:
        self.monitors: tuple[Monitor, ...] = tuple(monitors)
        ms = self.monitors
        n = len(ms)
        self.initial: npt.NDArray[np.int64] = np.array([m.initial for m in ms], dtype=np.int64)
        self.vectorised: bool = all(
            isinstance(m.table, np.ndarray)
            and m.table.ndim == 2
            and m.table.shape == (m.n_states, 1 << len(m.aps))
            for m in ms
        )
        sizes = np.array([m.n_states for m in ms], dtype=np.int64)
        self.state_base: npt.NDArray[np.int64] = _offsets(sizes)
        self.verdicts: npt.NDArray[np.int8] = (
            np.concatenate([np.asarray(m.verdicts, dtype=np.int8) for m in ms])
            if n
            else np.zeros(0, dtype=np.int8)
        )
        if self.vectorised and n:
            widths = np.array([1 << len(m.aps) for m in ms], dtype=np.int64)
            self.width: npt.NDArray[np.int64] = widths
            self.table_base: npt.NDArray[np.int64] = _offsets(sizes * widths)
            self.table: npt.NDArray[np.int64] = np.concatenate(
                [np.asarray(m.table, dtype=np.int64).ravel() for m in ms]
            )
            # the flat "bad letter" table: one entry per (monitor, letter)
            self.letter_base: npt.NDArray[np.int64] = _offsets(widths)
            self._local = np.concatenate([np.arange(w, dtype=np.int64) for w in widths])
            self._state_base_rep = np.repeat(self.state_base, widths)
        else:
            self.width = np.zeros(n, dtype=np.int64)
            self.table_base = np.zeros(n, dtype=np.int64)
            self.table = np.zeros(0, dtype=np.int64)
            self.letter_base = np.zeros(n, dtype=np.int64)
            self._local = np.zeros(0, dtype=np.int64)
            self._state_base_rep = np.zeros(0, dtype=np.int64)

    def __len__(self) -> int:
        return len(self.monitors)

    def step(
        self, states: npt.NDArray[np.int64], letters: npt.NDArray[np.int64]
    ) -> npt.NDArray[np.int64]:
        """The successor states, elementwise (the arrays broadcast; last axis: monitors).

        :param states: current states, ``(..., n_monitors)``.
        :param letters: each monitor's letter, ``(..., n_monitors)``.
        :returns: the next states, of the broadcast shape.
        """
        if self.vectorised:
            out: npt.NDArray[np.int64] = self.table[
                self.table_base + states * self.width + letters
            ]
            return out
        nxt = np.empty(np.broadcast_shapes(states.shape, letters.shape), dtype=np.int64)
        s = np.broadcast_to(states, nxt.shape)
        ltr = np.broadcast_to(letters, nxt.shape)
        for i, m in enumerate(self.monitors):
            nxt[..., i] = m.step_batch(s[..., i], ltr[..., i])
        return nxt

    def violated(self, states: npt.NDArray[np.int64]) -> npt.NDArray[np.bool_]:
        """Where the verdict of ``states`` (last axis: monitors) is ``VIOLATED``."""
        out: npt.NDArray[np.bool_] = self.verdicts[self.state_base + states] == _VIOLATED
        return out

    def verdict_codes(self, states: npt.NDArray[np.int64]) -> list[int]:
        """The :class:`~safe_llm_gym.ltl.Verdict` value of each monitor's state."""
        codes: list[int] = self.verdicts[self.state_base + states].tolist()
        return codes

    def verdict_names(self, states: npt.NDArray[np.int64]) -> list[str]:
        """The verdict name (``"UNDECIDED"``, ...) of each monitor's state."""
        return [Verdict(c).name for c in self.verdict_codes(states)]

    def bad_letters(
        self, states: npt.NDArray[np.int64], already: npt.NDArray[np.bool_]
    ) -> npt.NDArray[np.bool_]:
        """Flat bool table over (monitor, letter): that letter makes that monitor VIOLATED.

        Only for :attr:`vectorised` tables. Index it with a letter plus
        :attr:`letter_base` of its monitor (see :meth:`flat_letters`).

        :param states: each monitor's current state.
        :param already: the monitors that are VIOLATED now (they are never "made" VIOLATED).
        """
        rows = np.repeat(self.table_base + states * self.width, self.width) + self._local
        nxt = self.table[rows]
        bad: npt.NDArray[np.bool_] = np.logical_and(
            self.verdicts[self._state_base_rep + nxt] == _VIOLATED,
            ~np.repeat(already, self.width),
        )
        return bad

    def flat_letters(self, letters: npt.NDArray[np.int64]) -> npt.NDArray[np.int64]:
        """``letters`` (last axis: monitors) as indices into :meth:`bad_letters`'s table."""
        out: npt.NDArray[np.int64] = letters + self.letter_base
        return out
