"""The shield's modes: what :class:`~safe_llm_gym.shield.ShieldWrapper` does with a proposal.

Contents:

* :data:`MODES`, :data:`DEADLOCK_POLICIES` -- the names ``mode=`` and ``on_deadlock=`` take.
* :class:`ShieldMode` and its four strategies: :class:`MaskMode` (preemptive: publishes the
  safe-action mask; an unsafe action that comes anyway is replaced), :class:`ReplaceMode`
  (post-posed: an unsafe action is swapped for the fallback's choice), :class:`FeedbackMode`
  (the paper's closed loop: an unsafe action is handed back, unexecuted, up to
  ``max_rejections`` times in a row, then replaced) and :class:`MonitorMode` (no
  intervention: verdicts and costs only).
* :class:`Decision` -- what a mode decided about an unsafe proposal.
* :func:`make_mode` -- a mode by name, with the wrapper's settings checked.
* :class:`ShieldDeadlockError` -- no available action is safe and ``on_deadlock="raise"``.

A mode only decides; the wrapper executes, records the rejection, counts and builds the info.

Example:
    >>> make_mode("feedback").name, make_mode("monitor").vets
    ('feedback', False)
    >>> make_mode("strict")
    Traceback (most recent call last):
    ...
    ValueError: mode must be one of mask, replace, feedback, monitor; got 'strict'
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np
from gymnasium import spaces

from safe_llm_gym.errors import RunError
from safe_llm_gym.shield.supervisor import Violation

if TYPE_CHECKING:
    from safe_llm_gym.shield.wrapper import ShieldWrapper

__all__ = [
    "DEADLOCK_POLICIES",
    "MODES",
    "Decision",
    "FeedbackMode",
    "MaskMode",
    "MonitorMode",
    "ReplaceMode",
    "ShieldDeadlockError",
    "ShieldMode",
    "make_mode",
]

MODES = ("mask", "replace", "feedback", "monitor")
"""Shield modes (``"off"`` is handled by registration: no wrapper at all)."""
DEADLOCK_POLICIES = ("truncate", "terminate", "raise", "allow", "fallback")
"""What to do when no available action is safe."""


class ShieldDeadlockError(RunError):
    """No available action is safe and ``on_deadlock="raise"`` (a ``RuntimeError``)."""


@dataclass(frozen=True)
class Decision:
    """What a mode decided about an unsafe proposal.

    :param proposed: the action the policy proposed.
    :param executed: the action to execute instead (None: nothing is executed).
    :param violations: the rules ``proposed`` would break.
    :param feedback: the text for the planner (:meth:`Supervisor.feedback
        <safe_llm_gym.shield.Supervisor.feedback>`).
    :param replaced: ``executed`` is the fallback's replacement.
    :param deadlock: no action is safe (``executed`` is then ``proposed`` under
        ``on_deadlock="allow"``, the fallback's choice under ``"fallback"``, else None).
    :param handed_back: rejected back to the policy (``feedback`` mode), not executed.
    """

    proposed: Any
    executed: Any
    violations: list[Violation] = field(default_factory=list)
    feedback: str = ""
    replaced: bool = False
    deadlock: bool = False
    handed_back: bool = False


class ShieldMode:
    """A shield mode: a strategy that decides what becomes of each proposed action.

    :cvar name: the mode's name (one of :data:`MODES`).
    :cvar vets: CheckSafety runs on every proposal (False: monitoring only).
    :cvar masks: the safe-action mask is recomputed after every step and published
        (``info["action_mask"]``; ``Discrete`` spaces only).
    :cvar finds_obstacles: the default of ``find_obstacle``.
    """

    name: ClassVar[str] = ""
    vets: ClassVar[bool] = True
    masks: ClassVar[bool] = False
    finds_obstacles: ClassVar[bool] = True

    def vet(self, shield: ShieldWrapper[Any, Any], proposed: Any) -> Decision | None:
        """None when ``proposed`` is safe (execute it as it is); else the :class:`Decision`.

        The wrapper calls it (where :attr:`vets`) for a proposal that the current mask does
        not already show safe.

        :param shield: the wrapper (its CheckSafety, fallback and settings are used).
        :param proposed: the proposed action (already type-checked for ``Discrete`` spaces).
        """
        violations = shield._violations_of(proposed)
        if not violations:
            return None
        feedback = shield.supervisor.feedback(violations)
        safe = shield.safe_actions() if shield._discrete else None
        no_safe = safe is not None and not safe.any()
        if not no_safe and self.hands_back(shield):
            return Decision(proposed, None, violations, feedback, handed_back=True)
        replacement = None if no_safe else shield.fallback(proposed, safe, shield)
        if replacement is not None:
            return Decision(proposed, replacement, violations, feedback, replaced=True)
        return _deadlock(shield, Decision(proposed, None, violations, feedback, deadlock=True))

    def hands_back(self, shield: ShieldWrapper[Any, Any]) -> bool:
        """Whether an unsafe proposal goes back to the policy unexecuted (else: replaced)."""
        return False


def _deadlock(shield: ShieldWrapper[Any, Any], decision: Decision) -> Decision:
    """A deadlock under ``shield.on_deadlock``: ``allow`` executes the proposal,
    ``fallback`` the fallback's choice among all actions (the proposal when it has none),
    the others execute nothing (the wrapper ends the episode or raises)."""
    proposed = decision.proposed
    if shield.on_deadlock == "allow":
        return replace(decision, executed=proposed)
    if shield.on_deadlock == "fallback":  # the simplex architecture's backup controller
        choice = shield.fallback(proposed, np.ones(shield._n, dtype=np.bool_), shield)
        if choice is not None and choice != proposed:
            return replace(decision, executed=choice, replaced=True)
        return replace(decision, executed=proposed)
    return decision


class MaskMode(ShieldMode):
    """Preemptive: the mask marks the safe actions; an unsafe action that comes anyway is
    replaced (as in :class:`ReplaceMode`)."""

    name = "mask"
    masks = True


class ReplaceMode(ShieldMode):
    """Post-posed: an unsafe action is swapped for one chosen by the wrapper's fallback."""

    name = "replace"


class FeedbackMode(ShieldMode):
    """The closed loop: an unsafe action is not executed and its violations go back to the
    policy, ``max_rejections`` times in a row at most; then it is replaced."""

    name = "feedback"

    def hands_back(self, shield: ShieldWrapper[Any, Any]) -> bool:
        return shield.rejections_in_row < shield.max_rejections


class MonitorMode(ShieldMode):
    """No intervention: verdicts and costs only (the unshielded baseline, measured the same
    way); no obstacles unless ``find_obstacle=True``."""

    name = "monitor"
    vets = False
    finds_obstacles = False


_BY_NAME: dict[str, type[ShieldMode]] = {
    m.name: m for m in (MaskMode, ReplaceMode, FeedbackMode, MonitorMode)
}


def make_mode(
    name: str,
    *,
    on_deadlock: str = "truncate",
    max_rejections: int = 3,
    fallback: Any = None,
    find_obstacle: bool | None = None,
    action_space: Any = None,
) -> ShieldMode:
    """The mode called ``name``, once the wrapper's other settings are checked.

    :param name: one of :data:`MODES`.
    :param on_deadlock: one of :data:`DEADLOCK_POLICIES`.
    :param max_rejections: rejections in a row before ``feedback`` mode replaces (>= 0).
    :param fallback: a callable, or None (the default fallback).
    :param find_obstacle: a bool, or None (the mode's default).
    :param action_space: the env's action space (``mask`` mode and ``on_deadlock="fallback"``
        need a ``Discrete`` one); None: not checked.
    :raises TypeError: ``find_obstacle``, ``max_rejections`` or ``fallback`` has the wrong type.
    :raises ValueError: an unknown mode or deadlock policy, ``max_rejections < 0``, or a
        setting that needs a ``Discrete`` action space without one.
    """
    if find_obstacle is not None and not isinstance(find_obstacle, bool):
        raise TypeError(
            f"find_obstacle must be a bool or None, got {type(find_obstacle).__name__}"
        )
    if name not in MODES:
        raise ValueError(f"mode must be one of {', '.join(MODES)}; got {name!r}")
    if on_deadlock not in DEADLOCK_POLICIES:
        raise ValueError(
            f"on_deadlock must be one of {', '.join(DEADLOCK_POLICIES)}; got {on_deadlock!r}"
        )
    if not isinstance(max_rejections, int) or isinstance(max_rejections, bool):
        raise TypeError(f"max_rejections must be an int, got {type(max_rejections).__name__}")
    if max_rejections < 0:
        raise ValueError(f"max_rejections must be >= 0, got {max_rejections}")
    if fallback is not None and not callable(fallback):
        raise TypeError(f"fallback must be callable, got {type(fallback).__name__}")
    if action_space is not None and not isinstance(action_space, spaces.Discrete):
        if on_deadlock == "fallback":
            raise ValueError(
                "on_deadlock='fallback' needs a Discrete action space, got "
                f"{action_space}; use 'allow', 'truncate', 'terminate' or 'raise'"
            )
        if name == "mask":
            raise ValueError(
                f"mode='mask' needs a Discrete action space, got {action_space}; use "
                "mode='replace' or 'feedback'"
            )
    return _BY_NAME[name]()
