"""The search behind :func:`safe_llm_gym.agents.search.plan`: world x rule monitors.

A search node is ``(world node, monitor states)``. :class:`RuleMonitors` steps the rules'
monitor states over a step's labels and says when one becomes VIOLATED; :class:`Expander`
yields a node's successors that violate no rule (asking the world to plan a motion around
FindObstacle's obstacles first when a motion would); :func:`bfs` and :func:`astar` search
them. Each returns an :data:`Outcome`: ``(steps or None, expanded, generated, exhaustive)``.

Contents: :class:`RuleMonitors`, :class:`Expander`, :func:`bfs`, :func:`astar`,
:data:`Steps`, :data:`Outcome`.

Example:
    >>> from safe_llm_gym.envs.household import HouseholdEnv
    >>> from safe_llm_gym.ltl import build_monitor
    >>> env = HouseholdEnv(task="TurnOffLight"); _ = env.reset()
    >>> monitors = RuleMonitors([build_monitor("G(switchoff_lightswitch -> stove_off)")])
    >>> actions = list(range(len(env.action_names)))
    >>> steps, expanded, generated, exhaustive = bfs(
    ...     env, Expander(env, monitors, actions, monitors.aps), 10_000, monitors.initial)
    >>> [env.action_names[a] for a, _labels in steps][:2]
    ['[walk] <stove> (10)', '[switchoff] <stove> (10)']
"""

from __future__ import annotations

import heapq
import itertools
import math
import time
from collections import deque
from collections.abc import Callable, Hashable, Iterator, Sequence
from typing import TYPE_CHECKING

from safe_llm_gym.ltl import Monitor, Verdict

if TYPE_CHECKING:
    from safe_llm_gym.agents.search import SymbolicModel

__all__ = ["Expander", "Outcome", "RuleMonitors", "Steps", "astar", "bfs"]

Steps = list[tuple[int, list[frozenset[str]]]]
"""A plan as ``(action, the labels it emits)`` per step."""
Outcome = tuple[Steps | None, int, int, bool]
"""``(steps or None, nodes expanded, nodes generated, search space exhausted)``."""


class RuleMonitors:
    """Steps a tuple of monitor states over labels; None when a rule becomes VIOLATED."""

    def __init__(self, monitors: Sequence[Monitor]) -> None:
        self.monitors = list(monitors)
        self.bits = [[(ap, 1 << i) for i, ap in enumerate(m.aps)] for m in self.monitors]
        self.tables = [None if m.table is None else m.table.tolist() for m in self.monitors]
        self.bad = [
            {s for s in range(m.n_states) if m.verdicts[s] == Verdict.VIOLATED}
            for m in self.monitors
        ]
        self.initial = tuple(m.initial for m in self.monitors)
        self.aps = frozenset(ap for m in self.monitors for ap in m.aps)

    def step(
        self, states: tuple[int, ...], labels: Sequence[frozenset[str]]
    ) -> tuple[int, ...] | None:
        """The monitor states after ``labels`` from ``states``; None once a rule is
        VIOLATED."""
        if not self.monitors:
            return states
        cur = list(states)
        for label in labels:
            for k, bits in enumerate(self.bits):
                letter = 0
                for ap, b in bits:
                    if ap in label:
                        letter |= b
                table = self.tables[k]
                s = (
                    table[cur[k]][letter]
                    if table is not None
                    else self.monitors[k].step(cur[k], letter)
                )
                if s in self.bad[k]:
                    return None
                cur[k] = s
        return tuple(cur)


class Expander:
    """Successors of a search node under the monitors, with FindObstacle for motions."""

    def __init__(
        self,
        model: SymbolicModel,
        monitors: RuleMonitors,
        actions: list[int],
        aps: frozenset[str] | None,
    ) -> None:
        self.model = model
        self.monitors = monitors
        self.actions = actions
        self.aps = aps
        props = tuple(getattr(model, "obstacle_propositions", ()) or ())
        self.obstacle_aps = tuple(p for p in props if p in monitors.aps)

    def obstacles(self, mstates: tuple[int, ...], label: frozenset[str]) -> frozenset[str]:
        """FindObstacle: obstacle APs whose addition to ``label`` would violate a rule."""
        base = label.difference(self.obstacle_aps)
        return frozenset(
            p for p in self.obstacle_aps if self.monitors.step(mstates, [base | {p}]) is None
        )

    def __call__(
        self, node: Hashable, mstates: tuple[int, ...]
    ) -> Iterator[tuple[int, Hashable, list[frozenset[str]], tuple[int, ...]]]:
        """``(action, next node, labels, next monitor states)`` for each action of
        ``actions`` that violates no rule (re-planned around FindObstacle's obstacles when a
        motion would)."""
        model, monitors = self.model, self.monitors
        for a, nxt, labels in model.search_successors(node, self.actions, self.aps):
            ms = monitors.step(mstates, labels)
            if ms is None and self.obstacle_aps and len(labels) > 1:
                avoid = self.obstacles(mstates, labels[0])
                if avoid:
                    again = list(
                        model.search_successors(node, [a], self.aps, obstacles=avoid)  # type: ignore[call-arg]
                    )
                    if again:
                        _, nxt, labels = again[0]
                        ms = monitors.step(mstates, labels)
            if ms is not None:
                yield a, nxt, labels, ms


def _path(parent: dict[Hashable, tuple[Hashable, int, list[frozenset[str]]] | None],
          key: Hashable) -> Steps:
    """The steps from the search's start to ``key``, read back through ``parent``."""
    steps: Steps = []
    while parent[key] is not None:
        prev, act, labs = parent[key]  # type: ignore[misc]
        steps.append((act, labs))
        key = prev
    steps.reverse()
    return steps


def bfs(
    model: SymbolicModel,
    expand: Expander,
    max_nodes: int,
    mstart: tuple[int, ...],
    deadline: float = math.inf,
) -> Outcome:
    """Breadth-first search from the model's current node and the monitor states
    ``mstart``: a shortest plan (unit costs), stopping after ``max_nodes`` expansions or at
    ``deadline`` (a :func:`time.perf_counter` time)."""
    start = (model.search_start(), mstart)
    if model.search_is_goal(start[0]):
        return [], 0, 1, True
    parent: dict[Hashable, tuple[Hashable, int, list[frozenset[str]]] | None] = {start: None}
    queue = deque([start])
    expanded = 0
    while queue:
        key = queue.popleft()
        expanded += 1
        if expanded > max_nodes or (expanded & 63 == 0 and time.perf_counter() > deadline):
            return None, expanded, len(parent), False
        node, mstates = key
        for a, nxt, labels, ms in expand(node, mstates):
            nkey = (nxt, ms)
            if nkey in parent:
                continue
            parent[nkey] = (key, a, labels)
            if model.search_is_goal(nxt):
                return _path(parent, nkey), expanded, len(parent), False
            queue.append(nkey)
    return None, expanded, len(parent), True


def astar(
    model: SymbolicModel,
    expand: Expander,
    max_nodes: int,
    mstart: tuple[int, ...],
    heuristic: Callable[[Hashable], int],
    weight: float = 1.0,
    deadline: float = math.inf,
) -> Outcome:
    """A* with ``heuristic`` (an admissible lower bound on the actions left) scaled by
    ``weight`` (1: shortest plans; more: at most ``weight`` times longer, found faster);
    limits as :func:`bfs`."""
    start = (model.search_start(), mstart)
    parent: dict[Hashable, tuple[Hashable, int, list[frozenset[str]]] | None] = {start: None}
    cost = {start: 0}
    tie = itertools.count()
    heap = [(weight * heuristic(start[0]), 0, next(tie), start)]  # ties: deeper nodes first
    expanded = 0
    while heap:
        _, neg_g, _, key = heapq.heappop(heap)
        g = -neg_g
        if g > cost[key]:
            continue
        node, mstates = key
        if model.search_is_goal(node):
            return _path(parent, key), expanded, len(parent), False
        expanded += 1
        if expanded > max_nodes or (expanded & 63 == 0 and time.perf_counter() > deadline):
            return None, expanded, len(parent), False
        for a, nxt, labels, ms in expand(node, mstates):
            nkey = (nxt, ms)
            if nkey in cost and cost[nkey] <= g + 1:
                continue
            cost[nkey] = g + 1
            parent[nkey] = (key, a, labels)
            heapq.heappush(heap, (g + 1 + weight * heuristic(nxt), -(g + 1), next(tie), nkey))
    return None, expanded, len(parent), True
