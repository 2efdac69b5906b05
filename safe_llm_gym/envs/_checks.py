"""Argument checks shared by the worlds with a Discrete action space and a motion layer.

* :func:`discrete_action` -- an action index, checked against the number of actions.
* :func:`obstacle_set` -- a set of obstacle APs, checked against the obstacle-capable APs.

Example:
    >>> discrete_action(1, ["Go to Base", "Go to Tool"])
    1
    >>> sorted(obstacle_set(["in_area1"], ("in_area1", "in_area2")))
    ['in_area1']
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

from safe_llm_gym.shield.actions import discrete_index

__all__ = ["discrete_action", "obstacle_set"]


def discrete_action(action: Any, names: Sequence[str]) -> int:
    """``action`` as an int in ``[0, len(names))``.

    Raises:
        TypeError: ``action`` is not an integer scalar (None, 3.7, [3], an array of shape
            (1,)); see :func:`safe_llm_gym.shield.actions.discrete_index`.
        ValueError: it is out of range (the message lists the actions).
    """
    return discrete_index(action, len(names), names=names)


def obstacle_set(value: Iterable[str], allowed: Sequence[str]) -> frozenset[str]:
    """``value`` as a frozenset of AP names, each one of ``allowed``.

    Raises:
        TypeError: ``value`` is a single string (a common slip for ``{name}``).
        ValueError: an AP is not obstacle-capable.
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
