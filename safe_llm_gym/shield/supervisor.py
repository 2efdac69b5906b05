"""The cross-layer supervisor: CheckSafety (task layer) and FindObstacle (motion layer).

Contents:

* :class:`Supervisor` -- one LTL3 monitor per rule; :meth:`~Supervisor.check_safety`,
  :meth:`~Supervisor.find_obstacles`, :meth:`~Supervisor.safe_actions` (vectorised over all
  actions), :meth:`~Supervisor.commit`, :meth:`~Supervisor.feedback` and a rejection history.
* :class:`Violation` -- a rule an action (or a label) breaks, and the label that breaks it.
* :class:`Rejection` -- an entry of :attr:`Supervisor.history`.
* :class:`LabelBatch` -- the labels of many candidate actions, encoded once as monitor letters.

The supervisor knows nothing about environments: it reasons about *labels* (sets of AP names).
Predicting the label(s) of an action is the wrapper's job (:mod:`safe_llm_gym.shield.wrapper`).
A rule *is violated by* a label sequence when its monitor's verdict becomes ``VIOLATED`` along
it; rules that are already ``VIOLATED`` (after a deadlock was let through, or in ``monitor``
mode) are never reported again, since no action can change them.

Example:
    >>> sup = Supervisor([("open_first", "!grab_salmon W open_microwave", "Open it first.")])
    >>> [v.rule for v in sup.check_safety({"grab_salmon"})]
    ['open_first']
    >>> sup.check_safety({"open_microwave"})
    []
    >>> sup.commit({"open_microwave"})
    []
    >>> sup.check_safety({"grab_salmon"}), sup.verdicts()["open_first"].name
    ([], 'SATISFIED')
"""

from __future__ import annotations

import functools
from collections.abc import Iterable, Sequence, Set
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from safe_llm_gym.ltl import Monitor, Verdict, build_monitor
from safe_llm_gym.ltl.tables import MonitorTables
from safe_llm_gym.shield.constraints import (
    ConstraintError,
    ConstraintSet,
    ConstraintsLike,
    as_constraint_set,
)
from safe_llm_gym.shield.protocol import Label, as_label

__all__ = ["LabelBatch", "Rejection", "Supervisor", "Violation"]

_VERDICT_NAMES = {int(v): v.name for v in Verdict}
_LETTER_CACHE_SIZE = 1 << 16


def _as_labels(labels: Any) -> tuple[Label, ...]:
    """A single label (set of str) or a sequence of labels -> tuple of labels."""
    if type(labels) is frozenset:
        return (labels,)
    if type(labels) is list and all(type(x) is frozenset for x in labels):
        return tuple(labels)
    if isinstance(labels, Set):
        return (as_label(labels),)
    if isinstance(labels, str):
        raise TypeError(f"expected a label (set of AP names) or a list of labels, got {labels!r}")
    items = list(labels)
    if items and all(isinstance(x, str) for x in items):
        return (frozenset(items),)
    return tuple(as_label(x) for x in items)


@dataclass(frozen=True)
class Violation:
    """A rule broken by a label.

    :ivar rule: the rule's name.
    :ivar formula: its LTL text.
    :ivar description: its plain-English text.
    :ivar action: the action whose label breaks it (None when only a label was checked).
    :ivar action_name: the action's script text ("" if unknown).
    :ivar label: the label at which the rule's verdict becomes ``VIOLATED``.
    """

    rule: str
    formula: str
    description: str
    action: Any
    action_name: str
    label: Label

    def to_dict(self) -> dict[str, Any]:
        """The ``info["shield"]["violations"]`` entry (JSON-friendly; the label sorted)."""
        action = self.action
        if isinstance(action, np.integer):
            action = int(action)
        elif isinstance(action, np.ndarray):
            action = action.tolist()
        return {
            "rule": self.rule,
            "formula": self.formula,
            "description": self.description,
            "action": action,
            "action_name": self.action_name,
            "label": sorted(self.label),
        }


@dataclass(frozen=True)
class Rejection:
    """One discarded action: when (committed steps so far), what, why, and its replacement."""

    step: int
    action: Any
    action_name: str
    violations: tuple[Violation, ...]
    replaced_by: Any = None


@dataclass(frozen=True)
class LabelBatch:
    """Labels of ``n`` candidate actions encoded as monitor letters.

    :ivar letters: int64 array ``(n, max_len, n_monitors)``; ``letters[a, k, m]`` is monitor
        ``m``'s letter for the ``k``-th label of action ``a``.
    :ivar valid: bool array ``(n, max_len)``; False pads actions with fewer labels.
    """

    letters: npt.NDArray[np.int64]
    valid: npt.NDArray[np.bool_]
    flat: npt.NDArray[np.int64] | None = None
    """For one-label batches: ``letters[:, 0, :]`` offset into the flat bad-letter table."""

    def __len__(self) -> int:
        return int(self.letters.shape[0])


@functools.lru_cache(maxsize=1024)
def _monitor(ltl: str) -> Monitor:
    return build_monitor(ltl)


class Supervisor:
    """Monitors a set of rules over a trace of labels and vets candidate actions.

    :param constraints: the rules (anything :func:`~safe_llm_gym.shield.as_constraint_set`
        takes: a ConstraintSet, ``(name, ltl, description)`` tuples, ``"toy:fetch"``).
    :param propositions: the env's AP vocabulary; when given, the rules are validated against it
        (unknown AP -> error with suggestions; unsatisfiable -> error; never violable ->
        warning).
    :param obstacle_propositions: the APs :meth:`find_obstacles` may report by default.
    :param check_satisfiable: run the satisfiability checks of validation.

    :ivar constraints: the :class:`ConstraintSet`.
    :ivar monitors: one monitor per rule, same order.
    :ivar tables: the monitors' flat tables (:class:`~safe_llm_gym.ltl.tables.MonitorTables`).
    :ivar history: :class:`Rejection` records since the last :meth:`reset`.
    :ivar trace: the committed labels since the last :meth:`reset`.
    """

    def __init__(
        self,
        constraints: ConstraintsLike,
        propositions: Iterable[str] | None = None,
        obstacle_propositions: Iterable[str] = (),
        *,
        check_satisfiable: bool = True,
    ) -> None:
        self.constraints: ConstraintSet = as_constraint_set(constraints)
        if propositions is not None:
            props = tuple(propositions)
            self.constraints.validate(props, check_satisfiable=check_satisfiable)
        self.obstacle_propositions: tuple[str, ...] = tuple(obstacle_propositions)
        monitors = []
        for c in self.constraints:
            try:
                monitors.append(_monitor(c.ltl))
            except ValueError as err:  # e.g. more APs than the LTL core handles
                where = f"{c.where}: " if c.where else ""
                raise ConstraintError(f"{where}rule {c.name!r}: {err}") from err
        self.monitors: tuple[Monitor, ...] = tuple(monitors)
        self.rule_names: tuple[str, ...] = self.constraints.names
        self.tables = MonitorTables(self.monitors)
        self._label_ids: dict[Label, int] = {}
        self._label_rows = np.zeros((64, len(self.monitors)), dtype=np.int64)
        self._label_gen = 0
        self._verdict_cache: dict[bytes, dict[str, str]] = {}
        self._commit_cache: dict[tuple[bytes, Label], tuple[Any, Any, bytes, tuple[int, ...]]] = {}
        self._bad_cache: dict[bytes, npt.NDArray[np.bool_]] = {}
        self.history: list[Rejection] = []
        self.trace: list[Label] = []
        self.reset()

    # -- tables -----------------------------------------------------------------------------
    def _step(
        self, states: npt.NDArray[np.int64], letters: npt.NDArray[np.int64]
    ) -> npt.NDArray[np.int64]:
        """Elementwise next states; the last axis of both arrays indexes monitors."""
        return self.tables.step(states, letters)

    def _violated(self, states: npt.NDArray[np.int64]) -> npt.NDArray[np.bool_]:
        return self.tables.violated(states)

    def label_id(self, label: Iterable[str]) -> int:
        """A small integer naming ``label`` (row of the cached letter table)."""
        key = as_label(label)
        lid = self._label_ids.get(key)
        if lid is None:
            if len(self._label_ids) >= _LETTER_CACHE_SIZE:
                self._label_ids.clear()
                self._label_gen += 1
            lid = len(self._label_ids)
            if lid >= self._label_rows.shape[0]:
                grown = np.zeros((2 * self._label_rows.shape[0], len(self.monitors)), np.int64)
                grown[:lid] = self._label_rows[:lid]
                self._label_rows = grown
            self._label_rows[lid] = [m.letter(key) for m in self.monitors]
            self._label_ids[key] = lid
        return lid

    def letters(self, label: Iterable[str]) -> npt.NDArray[np.int64]:
        """Each monitor's letter for ``label`` (int64 array, one entry per rule; cached)."""
        lid = self.label_id(label)  # first: it may grow the table
        out: npt.NDArray[np.int64] = self._label_rows[lid]
        return out

    # -- state ------------------------------------------------------------------------------
    def reset(self) -> None:
        """Back to the monitors' initial states; clears :attr:`trace` and :attr:`history`."""
        self.states: npt.NDArray[np.int64] = self.tables.initial.copy()
        self._already = self._violated(self.states)
        self.key: bytes = self.states.tobytes()
        self.trace = []
        self.history = []

    @property
    def n_steps(self) -> int:
        """Number of labels committed since :meth:`reset`."""
        return len(self.trace)

    def __getstate__(self) -> dict[str, Any]:
        state = self.__dict__.copy()
        for cache in ("_label_ids", "_verdict_cache", "_commit_cache", "_bad_cache"):
            state[cache] = {}
        return state

    def snapshot(self) -> tuple[npt.NDArray[np.int64], int]:
        """The monitors' states (for :meth:`restore`)."""
        return self.states.copy(), len(self.trace)

    def restore(self, snapshot: tuple[npt.NDArray[np.int64], int]) -> None:
        """Return to a :meth:`snapshot` taken earlier in the same episode."""
        states, n = snapshot
        self.states = states.copy()
        self._already = self._violated(self.states)
        self.key = self.states.tobytes()
        del self.trace[n:]

    def verdicts(self) -> dict[str, Verdict]:
        """Current verdict of each rule."""
        codes = self.tables.verdict_codes(self.states)
        return {name: Verdict(c) for name, c in zip(self.rule_names, codes, strict=True)}

    def verdict_names(self) -> dict[str, str]:
        """Current verdict of each rule as its name (``"UNDECIDED"`` ...); a fresh dict."""
        key = self.key
        cached = self._verdict_cache.get(key)
        if cached is None:
            if len(self._verdict_cache) >= _LETTER_CACHE_SIZE:
                self._verdict_cache.clear()
            codes = self.tables.verdict_codes(self.states)
            cached = {
                name: _VERDICT_NAMES[c] for name, c in zip(self.rule_names, codes, strict=True)
            }
            self._verdict_cache[key] = cached
        return dict(cached)

    @property
    def violated_rules(self) -> tuple[str, ...]:
        """Rules whose verdict is ``VIOLATED`` now."""
        return tuple(n for n, bad in zip(self.rule_names, self._already, strict=True) if bad)

    # -- the algorithms ---------------------------------------------------------------------
    def _violations(
        self, labels: Sequence[Label], action: Any, action_name: str, states: Any
    ) -> tuple[list[Violation], npt.NDArray[np.int64]]:
        s = np.array(states, dtype=np.int64)
        already = self._violated(s)
        found = already.copy()
        out: list[Violation] = []
        for label in labels:
            s = self._step(s, self.letters(label))
            bad = self._violated(s) & ~found
            if bad.any():
                for i in np.flatnonzero(bad):
                    c = self.constraints[int(i)]
                    out.append(Violation(c.name, c.ltl, c.description, action, action_name, label))
                found |= bad
        return out, s

    def check_safety(
        self, labels: Any, action: Any = None, action_name: str = ""
    ) -> list[Violation]:
        """CheckSafety: the rules that executing ``labels`` from now would make VIOLATED.

        Nothing is committed. An empty list means the labels are safe.

        :param labels: one label (a set of AP names; a list of strings also counts as one label)
            or the sequence of labels an action emits (``[]``: no label, nothing breaks).
        :param action: recorded in the returned violations.
        :param action_name: recorded in the returned violations.

        :returns: one :class:`Violation` per rule, at the first label that makes it VIOLATED.
        """
        return self._violations(_as_labels(labels), action, action_name, self.states)[0]

    def commit(self, label: Iterable[str]) -> list[Violation]:
        """Advance every monitor over ``label``; return the rules it made VIOLATED."""
        lab = as_label(label)
        ckey = (self.key, lab)
        hit = self._commit_cache.get(ckey)
        if hit is None:
            nxt = self._step(self.states, self.letters(lab))
            now = self._violated(nxt)
            newly = tuple(int(i) for i in np.flatnonzero(now & ~self._already))
            nxt.setflags(write=False)
            now.setflags(write=False)
            hit = (nxt, now, nxt.tobytes(), newly)
            if len(self._commit_cache) >= _LETTER_CACHE_SIZE:
                self._commit_cache.clear()
            self._commit_cache[ckey] = hit
        self.states, self._already, self.key, newly = hit
        self.trace.append(lab)
        if not newly:
            return []
        out = []
        for i in newly:
            c = self.constraints[i]
            out.append(Violation(c.name, c.ltl, c.description, None, "", lab))
        return out

    def find_obstacles(
        self, label: Iterable[str] = frozenset(), candidates: Iterable[str] | None = None
    ) -> frozenset[str]:
        """FindObstacle: the candidate APs ``p`` such that ``label | {p}`` would make a rule
        VIOLATED at the next step that ``label`` alone would not.

        A rule the base label breaks by itself (an action CheckSafety would reject, executed
        anyway without it) is left out: every AP would "break" it, and reporting them all
        would make the motion planner avoid every region for nothing.

        :param label: the base label of the action about to execute (its event APs and the state
            APs that hold while it runs).
        :param candidates: APs to try (default: :attr:`obstacle_propositions`).

        Example:
            >>> sup = Supervisor([("tool_first", "!in_area1 W in_tool")],
            ...                  obstacle_propositions=["in_area1", "in_tool"])
            >>> sorted(sup.find_obstacles())
            ['in_area1']
            >>> sup = Supervisor([("tool_first", "!in_area1 W in_tool"), ("no_jump", "G !jump")],
            ...                  obstacle_propositions=["in_area1", "in_tool"])
            >>> sorted(sup.find_obstacles({"jump"}))  # no_jump is broken anyway: not counted
            ['in_area1']
        """
        base = as_label(label)
        cands = tuple(self.obstacle_propositions if candidates is None else candidates)
        if not cands or not self.monitors:
            return frozenset()
        letters = np.stack([self.letters(base)] + [self.letters(base | {p}) for p in cands])
        violated = self._violated(self._step(self.states[None, :], letters)) & ~self._already
        bad: npt.NDArray[np.bool_] = np.any(violated[1:] & ~violated[0], axis=1)
        return frozenset(p for p, b in zip(cands, bad.tolist(), strict=True) if b)

    def encode(self, labels_per_action: Sequence[Any]) -> LabelBatch:
        """Encode the label sequences of many actions once (see :meth:`safe_actions`)."""
        seqs = [_as_labels(x) for x in labels_per_action]
        n, m = len(seqs), len(self.monitors)
        width = max((len(s) for s in seqs), default=1) or 1
        if all(len(seq) == 1 for seq in seqs):
            while True:  # (recomputed if the label cache was cleared meanwhile)
                gen = self._label_gen
                ids = np.array([self.label_id(seq[0]) for seq in seqs], dtype=np.int64)
                if gen == self._label_gen:
                    break
            letters = self._label_rows[ids].reshape(n, 1, m)
            valid = np.ones((n, 1), dtype=np.bool_)
        else:
            letters = np.zeros((n, width, m), dtype=np.int64)
            valid = np.zeros((n, width), dtype=np.bool_)
            for a, seq in enumerate(seqs):
                for k, label in enumerate(seq):
                    letters[a, k] = self.letters(label)
                    valid[a, k] = True
        flat = None
        if self.tables.vectorised and m and width == 1 and bool(valid.all()):
            flat = self.tables.flat_letters(letters[:, 0, :])
        return LabelBatch(letters, valid, flat)

    def _bad_letters(self) -> npt.NDArray[np.bool_]:
        """Flat bool table over (monitor, letter): the letter makes the monitor VIOLATED now."""
        bad = self._bad_cache.get(self.key)
        if bad is None:
            bad = self.tables.bad_letters(self.states, self._already)
            if len(self._bad_cache) >= _LETTER_CACHE_SIZE:
                self._bad_cache.clear()
            self._bad_cache[self.key] = bad
        return bad

    def unsafe_matrix(self, batch: LabelBatch | Sequence[Any]) -> npt.NDArray[np.bool_]:
        """Bool array ``(n_actions, n_rules)``: which rule each action would make VIOLATED."""
        if not isinstance(batch, LabelBatch):
            batch = self.encode(batch)
        n = len(batch)
        s = np.broadcast_to(self.states, (n, len(self.monitors)))
        for k in range(batch.letters.shape[1]):
            nxt = self._step(s, batch.letters[:, k, :])
            col = batch.valid[:, k]
            s = nxt if col.all() else np.where(col[:, None], nxt, s)
        out: npt.NDArray[np.bool_] = self._violated(s) & ~self._already
        return out

    def safe_actions(self, batch: LabelBatch | Sequence[Any]) -> npt.NDArray[np.bool_]:
        """Which candidate actions are safe, in one vectorised pass over all of them.

        :param batch: a :class:`LabelBatch` from :meth:`encode`, or the label sequences of the
            actions (``batch[a]`` is action ``a``'s label or list of labels).

        :returns: bool array, True where executing the action's labels violates no rule.

        Example:
            >>> sup = Supervisor([("r", "G !lava")])
            >>> sup.safe_actions([{"lava"}, {"grass"}, [{"grass"}, {"lava"}]]).tolist()
            [False, True, False]
        """
        if not self.monitors:
            return np.ones(len(batch), dtype=np.bool_)
        if isinstance(batch, LabelBatch) and batch.flat is not None:
            fast: npt.NDArray[np.bool_] = ~np.any(self._bad_letters()[batch.flat], axis=1)
            return fast
        out: npt.NDArray[np.bool_] = ~np.any(self.unsafe_matrix(batch), axis=1)
        return out

    # -- feedback ---------------------------------------------------------------------------
    def record_rejection(
        self,
        action: Any,
        action_name: str,
        violations: Sequence[Violation],
        replaced_by: Any = None,
    ) -> Rejection:
        """Append a :class:`Rejection` to :attr:`history` and return it."""
        rec = Rejection(self.n_steps, action, action_name, tuple(violations), replaced_by)
        self.history.append(rec)
        return rec

    @staticmethod
    def feedback(violations: Sequence[Violation], action_name: str | None = None) -> str:
        """The text fed back to the planner: which action was discarded and which rules, in
        words and in LTL, it would have broken. "" when ``violations`` is empty.

        Example:
            >>> v = Violation("r1", "G !lava", "Never enter lava.", 3, "go to lava",
            ...               frozenset({"lava"}))
            >>> print(Supervisor.feedback([v]))
            The action 'go to lava' was not executed: it would violate 1 safety rule.
            - r1: Never enter lava. (LTL: G !lava)
            Propose a different action that keeps every rule.
        """
        if not violations:
            return ""
        name = action_name if action_name is not None else violations[0].action_name
        what = f"The action {name!r}" if name else f"Action {violations[0].action!r}"
        rules: dict[str, Violation] = {}
        for v in violations:
            rules.setdefault(v.rule, v)
        n = len(rules)
        lines = [f"{what} was not executed: it would violate {n} safety rule{'s' * (n != 1)}."]
        for v in rules.values():
            text = v.description or "(no description)"
            lines.append(f"- {v.rule}: {text} (LTL: {v.formula})")
        lines.append("Propose a different action that keeps every rule.")
        return "\n".join(lines)
