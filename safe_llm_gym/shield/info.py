"""What the shield adds to every ``step``/``reset`` info: one builder, one set of totals.

Contents:

* :func:`shield_info` -- builds ``info["shield"]`` (the only place that does).
* :func:`zero_totals` -- the episode's counters, ``info["shield"]["episode"]`` at its end.

``info["shield"]`` = ``{"mode", "proposed_action", "executed_action" (None when nothing was
executed), "rejected", "replaced", "deadlock", "violations" (the rules the proposed action
would have broken when it was rejected, then those the executed labels broke), "feedback"
(text for the planner, "" unless rejected), "obstacles" (FindObstacle for the next step,
sorted), "verdicts" (rule -> "UNDECIDED"/"SATISFIED"/"VIOLATED")}``, then the env's own
entries (``info["shield_extra"]``), and at the end of an episode ``"episode"`` = ``{"cost",
"violations", "rejections", "replacements", "deadlocks", "steps"}`` (``steps`` counts
executed steps).

Example:
    >>> info = shield_info("mask", 3, 3, None, obstacles=[], verdicts={"r": "UNDECIDED"})
    >>> info["rejected"], info["executed_action"], info["violations"]
    (False, 3, [])
    >>> shield_info("feedback", 3, None, None, obstacles=[], verdicts={},
    ...             totals=zero_totals())["episode"]["steps"]
    0
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from safe_llm_gym.shield.modes import Decision
from safe_llm_gym.shield.supervisor import Violation

__all__ = ["shield_info", "zero_totals"]


def zero_totals() -> dict[str, float]:
    """The episode's counters at its start (``cost`` and the counts of violations,
    rejections, replacements, deadlocks and executed steps)."""
    return {
        "cost": 0.0,
        "violations": 0,
        "rejections": 0,
        "replacements": 0,
        "deadlocks": 0,
        "steps": 0,
    }


def shield_info(
    mode: str,
    proposed: Any,
    executed: Any,
    decision: Decision | None,
    obstacles: list[str],
    verdicts: dict[str, str],
    deadlock: bool = False,
    violations: Sequence[Violation] = (),
    extra: Mapping[str, Any] | None = None,
    totals: Mapping[str, float] | None = None,
) -> dict[str, Any]:
    """The ``info["shield"]`` dict of a step or a reset.

    :param mode: the shield mode's name.
    :param proposed: the proposed action, plain (``int`` for ``Discrete``; None at reset).
    :param executed: the executed action, plain (None: nothing was executed).
    :param decision: the mode's decision on an unsafe proposal (None: none was made).
    :param obstacles: FindObstacle's regions for the next step, sorted.
    :param verdicts: rule -> verdict name, a fresh dict.
    :param deadlock: no action is safe (before or after the step).
    :param violations: the rules the executed labels broke.
    :param extra: the env's own entries (``info["shield_extra"]``), merged last.
    :param totals: the episode's totals where it ends here (copied), else None.
    """
    rejected = decision.violations if decision is not None else []
    info: dict[str, Any] = {
        "mode": mode,
        "proposed_action": proposed,
        "executed_action": executed,
        "rejected": bool(rejected),
        "replaced": decision is not None and decision.replaced,
        "deadlock": deadlock,
        "violations": [v.to_dict() for v in [*rejected, *violations]]
        if rejected or violations
        else [],
        "feedback": decision.feedback if decision is not None else "",
        "obstacles": obstacles,
        "verdicts": verdicts,
    }
    if extra:  # the env's own entries (e.g. highway's crash classification)
        info.update(extra)
    if totals is not None:
        info["episode"] = dict(totals)
    return info
