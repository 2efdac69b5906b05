"""Which actions the LLM planner lists (the paper's A) at a step.

* :func:`executable_mask_of`, :func:`relevant_actions_of` -- what the env says is executable
  now and relevant to its task and rules;
* :func:`listed_actions` -- the actions the planner's subset, the executable mask, (in
  ``constrained`` mode) the shield's mask and this step's discarded actions leave;
* :func:`without_revisits` -- those minus the ones leading back to a state visited in the
  episode (unless none would be left).

Contents: :data:`ACTION_FILTERS`, :func:`executable_mask_of`, :func:`relevant_actions_of`,
:func:`listed_actions`, :func:`without_revisits`.

Example:
    >>> listed_actions(4, {"executable_mask": [True, True, False, True]}, subset=None,
    ...                executable_fn=None, mask_fn=None, constrained=False, discarded={0})
    [1, 3]
    >>> without_revisits([1, 3], lambda actions: {1: "home", 3: "shed"}, lambda: "home", set())
    [3]
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import gymnasium as gym
import numpy as np

from safe_llm_gym.agents.llm.prompts import Rule

__all__ = [
    "ACTION_FILTERS",
    "executable_mask_of",
    "listed_actions",
    "relevant_actions_of",
    "without_revisits",
]

ACTION_FILTERS = ("executable", "relevant", "all")


def executable_mask_of(env: gym.Env[Any, Any] | None, info: dict[str, Any]) -> np.ndarray | None:
    """Which actions are executable now, when the env says: ``info["executable_mask"]``, the
    env's ``executable_mask()``, or its search model (``search_start()`` +
    ``search_successors(node, actions)``, which yields only executable actions); else None."""
    mask = info.get("executable_mask")
    if mask is not None:
        return np.asarray(mask, dtype=bool)
    if env is None:
        return None
    base = env.unwrapped
    fn = getattr(base, "executable_mask", None)
    if callable(fn):
        return np.asarray(fn(), dtype=bool)
    start = getattr(base, "search_start", None)
    successors = getattr(base, "search_successors", None)
    names = getattr(base, "action_names", None)
    if callable(start) and callable(successors) and names:
        out = np.zeros(len(names), dtype=bool)
        for action, _node, _labels in successors(start(), range(len(names))):
            out[int(action)] = True
        return out
    return None


def relevant_actions_of(env: gym.Env[Any, Any], rules: Sequence[Rule]) -> list[int] | None:
    """The actions the env deems relevant to its goal and ``rules``
    (``search_relevant_actions(aps)``), or None when the env has no such notion."""
    fn = getattr(env.unwrapped, "search_relevant_actions", None)
    if not callable(fn):
        return None
    from safe_llm_gym.ltl import parse

    aps: set[str] = set()
    for rule in rules:
        aps |= set(parse(rule.formula).aps)
    return sorted(int(a) for a in fn(sorted(aps)))


def listed_actions(
    n: int,
    info: dict[str, Any],
    *,
    subset: Sequence[int] | None,
    executable_fn: Callable[[], Any] | None,
    mask_fn: Callable[[], Any] | None,
    constrained: bool,
    discarded: set[int],
) -> list[int]:
    """The actions of ``0..n-1`` that may be listed, in order.

    :param n: how many actions the env has.
    :param info: the step's ``info``: its ``executable_mask`` (else ``executable_fn()``) and,
        when ``constrained``, its ``action_mask`` (else ``mask_fn()``) restrict the actions.
    :param subset: the only actions ever listed (None: all).
    :param executable_fn: the executable mask when ``info`` has none (None: no restriction).
    :param mask_fn: the shield's mask when ``info`` has none (``constrained`` only).
    :param constrained: restrict to the shield's allowed actions.
    :param discarded: actions discarded at this step.
    """
    if subset is None:
        keep = np.ones(n, dtype=bool)
    else:
        keep = np.zeros(n, dtype=bool)
        keep[list(subset)] = True
    exe = info.get("executable_mask")
    if exe is None and executable_fn is not None:
        exe = executable_fn()
    if exe is not None:
        keep &= np.asarray(exe, dtype=bool)[:n]
    if constrained:
        allowed = info.get("action_mask")
        if allowed is None and mask_fn is not None:
            allowed = mask_fn()
        if allowed is not None:
            keep &= np.asarray(allowed, dtype=bool)[:n]
    for index in discarded:
        keep[index] = False
    return [int(i) for i in np.flatnonzero(keep)]


def without_revisits(
    candidates: list[int],
    successors_fn: Callable[[Sequence[int]], dict[int, Any]] | None,
    state_fn: Callable[[], Any] | None,
    visited: set[Any],
) -> list[int]:
    """``candidates`` minus those leading to a ``visited`` state, unless none would be left.

    The current state (``state_fn()``) is added to ``visited`` first; without
    ``successors_fn`` and ``state_fn`` (or without candidates) nothing is removed or added.
    """
    if successors_fn is None or state_fn is None or not candidates:
        return candidates
    visited.add(state_fn())
    nxt = successors_fn(candidates)
    fresh = [a for a in candidates if nxt.get(a, None) not in visited]
    return fresh or candidates
