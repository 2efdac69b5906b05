"""Household tasks (the paper's Table I) and the world file that holds scene and tasks.

Contents:

* :class:`Goal` -- a goal test over labels: state APs that must hold now (``all``) and
  conjunctions of APs that must have held together in some step's label (``done``, e.g.
  ``[eat_chips, sitting_on_sofa]``: the chips were eaten while sitting on the sofa).
* :class:`Task` -- one task: name, instruction text, goal, initial-state overrides, the
  constraint reference of its rule, and a ground-truth VirtualHome program.
* :class:`World` -- a compiled world file: the :class:`~.scene.Scene`, its grounded actions,
  the tasks. :func:`load_world` reads and caches ``envs/household.yaml``.

Example:
    >>> world = load_world()
    >>> world.tasks["Salmon"].text
    'Put the salmon in the microwave.'
    >>> world.tasks["Salmon"].goal.all
    ('salmon_inside_microwave', 'microwave_closed', 'microwave_on')
"""

from __future__ import annotations

import functools
import json
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from safe_llm_gym.catalog import catalog_path
from safe_llm_gym.envs.household.actions import GroundAction, ground_actions
from safe_llm_gym.envs.household.model import state_word
from safe_llm_gym.envs.household.scene import Scene, SceneError

__all__ = [
    "Goal",
    "Task",
    "World",
    "load_world",
    "world_from_catalog_entry",
    "world_from_scene",
]


@dataclass(frozen=True)
class Goal:
    """Goal test: ``all`` state APs hold now, and each ``done`` conjunction held once.

    :param all: state APs that must be true in the current state.
    :param done: conjunctions of APs (event or state) each of which must have been true
        together in the label of some step of the episode (latched).

    Example:
        >>> g = Goal(all=("tv_on",), done=(("watch_tv", "sitting"),))
        >>> g.latch(0, frozenset({"watch_tv", "sitting", "tv_on"}))
        1
        >>> g.holds(frozenset({"tv_on"}), 1), g.holds(frozenset({"tv_on"}), 0)
        (True, False)
    """

    all: tuple[str, ...] = ()
    done: tuple[tuple[str, ...], ...] = ()
    _done_sets: tuple[frozenset[str], ...] = field(default=(), compare=False, repr=False)
    _all_set: frozenset[str] = field(default=frozenset(), compare=False, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_done_sets", tuple(frozenset(d) for d in self.done))
        object.__setattr__(self, "_all_set", frozenset(self.all))

    @property
    def full_mask(self) -> int:
        """The latch bitmask once every ``done`` item held."""
        return (1 << len(self.done)) - 1

    def latch(self, latches: int, label: frozenset[str]) -> int:
        """Update the latch bitmask with one step's label."""
        for k, d in enumerate(self._done_sets):
            if d <= label:
                latches |= 1 << k
        return latches

    def holds(self, facts: frozenset[str], latches: int) -> bool:
        """Whether the goal holds given the current state APs and the latches."""
        return latches == self.full_mask and self._all_set <= facts

    @property
    def aps(self) -> frozenset[str]:
        """Every AP the goal names."""
        return frozenset(self.all).union(*self._done_sets)


@dataclass(frozen=True)
class Task:
    """A task of a world file.

    :param name: CamelCase name (the ``<Task>`` of ``SafeLLM/Household-<Task>-v0``).
    :param text: the instruction an LLM gets.
    :param goal: the goal test.
    :param init: initial-state overrides, object name -> states (``{stove: [ON]}``).
    :param constraints: the constraint reference of the task's rule (``household:salmon``).
    :param program: a ground-truth VirtualHome program (script lines).
    """

    name: str
    text: str
    goal: Goal
    init: Mapping[str, tuple[str, ...]]
    constraints: str
    program: tuple[str, ...]


class World:
    """A compiled household world: scene, grounded actions and tasks.

    :param scene: the scene mapping (schema in :meth:`Scene.from_dict`), or a VirtualHome
        environment graph (:func:`~.graph.scene_from_graph`).
    :param tasks: task name -> spec mapping with ``text``, ``goal`` (``all``/``done``),
        optional ``init``, ``program`` and ``constraints``.
    :param source: where it came from, for error messages.
    """

    def __init__(
        self, scene: Mapping[str, Any], tasks: Mapping[str, Mapping[str, Any]], source: str = ""
    ) -> None:
        self.source = source or "<scene>"
        from safe_llm_gym.envs.household.graph import is_env_graph, scene_from_graph

        try:
            self.scene = scene_from_graph(scene) if is_env_graph(scene) else Scene.from_dict(scene)
        except SceneError as err:
            raise SceneError(f"{self.source}: {err}") from None
        self.actions: tuple[GroundAction, ...] = ground_actions(self.scene)
        self.action_names: list[str] = [a.text for a in self.actions]
        self.action_by_key: dict[tuple[str, tuple[int, ...]], int] = {
            (a.verb, a.args): i for i, a in enumerate(self.actions)
        }
        self.event_aps: tuple[str, ...] = tuple(a.event for a in self.actions)
        clash = set(self.event_aps) & set(self.scene.state_aps)
        if clash:
            raise SceneError(f"{self.source}: APs {sorted(clash)} are both event and state APs")
        self.propositions: tuple[str, ...] = tuple(sorted(self.event_aps)) + self.scene.state_aps
        self._known = frozenset(self.propositions)
        self.tasks: dict[str, Task] = {
            str(name): self.make_task(str(name), spec) for name, spec in tasks.items()
        }

    def make_task(self, name: str, spec: Mapping[str, Any]) -> Task:
        """Compile one task spec against this world's vocabulary.

        :raises SceneError: missing ``goal``, an unknown AP in the goal, a bad ``init``.
        """
        where = f"{self.source}: task {name!r}"
        if not isinstance(spec, Mapping) or "goal" not in spec:
            raise SceneError(f"{where}: expected a mapping with 'text' and 'goal'")
        g = spec["goal"] or {}
        if not isinstance(g, Mapping):
            raise SceneError(f"{where}: 'goal' maps 'all'/'done' to lists of APs, got {g!r}")
        goal = Goal(
            all=tuple(str(a) for a in g.get("all", [])),
            done=tuple(tuple(str(a) for a in d) for d in g.get("done", [])),
        )
        for ap in sorted(goal.aps):
            if ap not in self._known:
                raise SceneError(
                    f"{where}: goal names unknown AP {ap!r}"
                    f"{self.scene.suggest(ap, self.propositions)}"
                )
        init = {
            str(k): tuple(state_word(s) for s in v) for k, v in (spec.get("init") or {}).items()
        }
        try:
            self.scene.initial_state(init)
        except SceneError as err:
            raise SceneError(f"{where}: {err}") from None
        return Task(
            name=name,
            text=str(spec.get("text", name)).strip(),
            goal=goal,
            init=init,
            constraints=str(spec.get("constraints", "") or ""),
            program=tuple(str(x) for x in spec.get("program", []) or []),
        )


def _default_path() -> Path:
    return catalog_path("envs") / "household.yaml"


def world_from_catalog_entry(data: Mapping[str, Any], source: str = "") -> World:
    """A :class:`World` from a world file: top-level ``scene`` (schema of
    :meth:`Scene.from_dict`) and ``tasks`` (name -> ``text``/``goal``/``init``/``program``/
    ``constraints``); the file's ``envs`` list is the registration's business."""
    if not isinstance(data, Mapping) or "scene" not in data or "tasks" not in data:
        raise SceneError(f"{source}: expected top-level 'scene' and 'tasks' mappings")
    tasks = data["tasks"]
    if not isinstance(tasks, Mapping):
        raise SceneError(f"{source}: 'tasks' maps task names to specs, got {type(tasks).__name__}")
    return World(data["scene"], tasks, source=source)


@functools.lru_cache(maxsize=8)
def _load(path: str) -> World:
    with open(path, encoding="utf-8") as fh:
        data = yaml.safe_load(fh)
    return world_from_catalog_entry(data, source=path)


def load_world(path: str | Path | None = None) -> World:
    """Load (and cache) a household world file; default ``envs/household.yaml``.

    :raises SceneError: the file is malformed (the message names the file and entry).
    :raises FileNotFoundError: no such file.
    """
    p = Path(path) if path is not None else _default_path()
    return _load(str(p.resolve()))


@functools.lru_cache(maxsize=8)
def _world_from_json(text: str, source: str) -> World:
    return World(json.loads(text), {}, source=source)


def world_from_scene(scene: Mapping[str, Any] | str | Path) -> World:
    """A (cached) task-less :class:`World` from a custom scene: a scene mapping, a
    VirtualHome environment graph, or the path of a graph's JSON file."""
    if isinstance(scene, str | Path):
        from safe_llm_gym.envs.household.graph import read_env_graph

        return _world_from_json(json.dumps(read_env_graph(scene)), str(scene))
    return _world_from_json(json.dumps(scene, sort_keys=True, default=str), "<scene argument>")
