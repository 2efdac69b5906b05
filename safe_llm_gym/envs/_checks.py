"""Argument checks shared by the worlds with a Discrete action space and a motion layer.

* :func:`discrete_action` -- an action index, checked against the number of actions.
* :func:`obstacle_set` -- a set of obstacle APs, checked against the obstacle-capable APs.
* :func:`preview_mode` -- the ``preview_mode`` argument, one of :data:`PREVIEW_MODES`;
  :data:`DEFAULT_PREVIEW_MODE` is every world's default.

Example:
    >>> discrete_action(1, ["Go to Base", "Go to Tool"])
    1
    >>> sorted(obstacle_set(["in_area1"], ("in_area1", "in_area2")))
    ['in_area1']
    >>> preview_mode(DEFAULT_PREVIEW_MODE)
    'motion'
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

from safe_llm_gym.shield.actions import discrete_index

__all__ = [
    "DEFAULT_PREVIEW_MODE",
    "PREVIEW_MODES",
    "discrete_action",
    "obstacle_set",
    "preview_mode",
]

#: What a world's ``preview`` predicts: ``"motion"``, the label of every motion step of the
#: action as it would run now (what execution emits, so CheckSafety also judges the path);
#: ``"task"``, one symbolic label per action, where it ends (the paper's CheckSafety, which
#: judges plan steps and leaves the path to FindObstacle).
PREVIEW_MODES = ("motion", "task")
#: The default of every world: the preview that matches what the step emits.
DEFAULT_PREVIEW_MODE = "motion"


def discrete_action(action: Any, names: Sequence[str]) -> int:
    """``action`` as an int in ``[0, len(names))``.

    :raises TypeError: ``action`` is not an integer scalar (None, 3.7, [3], an array of shape
        (1,)); see :func:`safe_llm_gym.shield.actions.discrete_index`.
    :raises ValueError: it is out of range (the message lists the actions).
    """
    return discrete_index(action, len(names), names=names)


def obstacle_set(value: Iterable[str], allowed: Sequence[str]) -> frozenset[str]:
    """``value`` as a frozenset of AP names, each one of ``allowed``.

    :raises TypeError: ``value`` is a single string (a common slip for ``{name}``).
    :raises ValueError: an AP is not obstacle-capable.
    """
    if isinstance(value, str):
        raise TypeError(f"obstacles must be a set of AP names, not a string: {value!r}")
    aps = frozenset(value)
    unknown = aps - set(allowed)
    if unknown:
        raise ValueError(
            f"unknown obstacle APs {sorted(unknown)}; expected a subset of {list(allowed)}"
        )
    return aps


def preview_mode(value: Any) -> str:
    """``value`` checked as a ``preview_mode`` (one of :data:`PREVIEW_MODES`).

    :raises ValueError: anything else (the message names the argument and the choices).
    """
    if value not in PREVIEW_MODES:
        raise ValueError(f"preview_mode must be 'motion' or 'task', got {value!r}")
    return str(value)
