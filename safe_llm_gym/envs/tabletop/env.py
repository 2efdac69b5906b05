"""The tabletop Gymnasium environment (``SafeLLM/Tabletop-<Task>-v0``): Franka sorting.

Contents:

* :class:`TabletopEnv` -- one task of ``envs/tabletop.yaml`` (the paper's four Table II tasks,
  and the second task set of ``SafeLLM/TabletopSorting-*``).

Spaces and step semantics:

* action space ``Discrete(n)``: the skills ``go_to_<area>``, ``go_to_home``,
  ``go_to_<object>``, ``find_<object>``, ``grab_<object>``, ``place_<object>``
  (:attr:`TabletopEnv.action_names`; :meth:`TabletopEnv.step` also takes the name).
* observation ``Box``: end-effector ``(x, y)``, then per object ``(x, y, held, found)``,
  then one 0/1 per state AP (order of :attr:`TabletopEnv.state_aps`).
* a ``go_to_*`` step moves the end effector at fixed speed, one label per motion step
  (``info["labels"]``, each also passed to ``label_callback`` as it is emitted). With
  ``find_obstacle=True`` (default) the motion avoids the areas named by ``obstacles``
  (``over_<area>`` APs, set by the shield's FindObstacle) and replans whenever they change
  mid-motion; with ``find_obstacle=False`` (Table II's ablation; ``obstacle_source="none"``
  in the older spelling) it ignores them and goes straight. Other skills emit one label. A
  non-executable action changes nothing and emits one label without its event AP.
* what CheckSafety sees (:meth:`TabletopEnv.preview`) and what the search planner plans on
  (:meth:`TabletopEnv.search_successors`): with ``preview_mode="motion"`` (default) every
  motion step's label, so the shield also refuses a go-to whose *path* would break a rule;
  with ``preview_mode="task"`` one label per skill (its event AP and the state APs where it
  ends), the paper's CheckSafety, which judges plan steps and leaves the motion to
  FindObstacle. Execution always emits and the shield always monitors every motion step.
* reward 1.0 on the step the goal is reached (then ``terminated``).

Example (the paper's Fig. 4: the straight path to the red area crosses the white area):
    >>> env = TabletopEnv(task="WhiteCylinder")
    >>> _, info = env.reset(seed=0)
    >>> _, _, _, _, info = env.step("go_to_red_area")
    >>> any("over_white_area" in label for label in info["labels"])  # straight: crosses white
    True
    >>> _ = env.reset()
    >>> env.obstacles = frozenset({"over_white_area"})  # what FindObstacle reports for phi1
    >>> _, _, _, _, info = env.step("go_to_red_area")
    >>> any("over_white_area" in label for label in info["labels"]), info["executable"]
    (False, True)
"""

from __future__ import annotations

import functools
import json
from collections.abc import Callable, Hashable, Iterable, Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any, cast

import gymnasium as gym
import numpy as np
import yaml

from safe_llm_gym.catalog import catalog_path
from safe_llm_gym.envs import _checks
from safe_llm_gym.envs._checks import DEFAULT_PREVIEW_MODE
from safe_llm_gym.envs.tabletop.table import Table, TableError, TState
from safe_llm_gym.shield.actions import discrete_index

__all__ = ["TabletopEnv", "load_tabletop"]


@functools.lru_cache(maxsize=8)
def _load(path: str) -> tuple[Table, dict[str, dict[str, Any]]]:
    with open(path, encoding="utf-8") as fh:
        data = yaml.safe_load(fh)
    if not isinstance(data, Mapping) or "table" not in data or "tasks" not in data:
        raise TableError(f"{path}: expected top-level 'table' and 'tasks' mappings")
    try:
        table = Table.from_dict(data["table"])
    except TableError as err:
        raise TableError(f"{path}: {err}") from None
    return table, {str(k): dict(v) for k, v in data["tasks"].items()}


def load_tabletop(path: str | Path | None = None) -> tuple[Table, dict[str, dict[str, Any]]]:
    """The (cached) table and task specs of a world file; default ``envs/tabletop.yaml``."""
    p = Path(path) if path is not None else catalog_path("envs") / "tabletop.yaml"
    return _load(str(p.resolve()))


@functools.lru_cache(maxsize=8)
def _table_from_json(text: str) -> Table:
    return Table.from_dict(json.loads(text))


def _table_and_task(
    task: str, table: Mapping[str, Any] | None, goal: Sequence[str] | None, text: str | None,
    world: str | Path | None,
) -> tuple[Table, dict[str, Any]]:
    """The table and the task spec (``goal``, ``text``) of :class:`TabletopEnv`'s keywords.

    :raises ValueError: ``task`` is not a task of the world file (and no ``goal`` is given).
    """
    if table is not None and goal is not None:
        return (_table_from_json(json.dumps(table, sort_keys=True)),
                {"goal": list(goal), "text": text or task})
    cat_table, tasks = load_tabletop(world)
    chosen = cat_table if table is None else _table_from_json(json.dumps(table, sort_keys=True))
    if goal is not None:
        return chosen, {"goal": list(goal), "text": text or task}
    if task in tasks:
        return chosen, tasks[task]
    raise ValueError(f"unknown tabletop task {task!r}; expected one of {', '.join(tasks)}")


def _observation_box(table: Table) -> gym.spaces.Box:
    """End effector ``(x, y)``; per object ``(x, y, held, found)``; one 0/1 per state AP."""
    n_obj = len(table.object_names)
    n = 2 + 4 * n_obj + len(table.state_aps)
    xmin, ymin, xmax, ymax = table.bounds
    low = np.zeros(n, dtype=np.float32)
    high = np.ones(n, dtype=np.float32)
    low[0], high[0], low[1], high[1] = xmin, xmax, ymin, ymax
    for k in range(n_obj):
        low[2 + 4 * k], high[2 + 4 * k] = xmin, xmax
        low[3 + 4 * k], high[3 + 4 * k] = ymin, ymax
    return gym.spaces.Box(low, high, dtype=np.float32)


class TabletopEnv(gym.Env[np.ndarray, int], gym.utils.RecordConstructorArgs):
    """Franka sorting on a table plane with coloured areas (the paper's Table II).

    :param task: task name of ``envs/tabletop.yaml``: the paper's ``WhiteCylinder``,
        ``AllCylinders``, ``AllBoxes``, ``ByColor``; the second set's ``RedCylinder``,
        ``YellowBox``, ``SortRedYellow``, ``SortAll``.
    :param find_obstacle: True: the motion avoids :attr:`obstacles` (the shield's FindObstacle
        output); False: it ignores them (the ablation of Table II). The same switch as the
        rescue worlds'.
    :param preview_mode: ``"motion"`` (default: previews and search see every motion step's
        label) or ``"task"`` (one label per skill, where it ends: the paper's CheckSafety).
    :param table: a custom table mapping (schema in :meth:`Table.from_dict`).
    :param goal: custom goal, a list of state APs that must all hold; with ``text``.
    :param text: the custom goal's task text (default: ``task``).
    :param world: path of a world file; default ``envs/tabletop.yaml``.
    :param render_mode: ``None`` or ``"ansi"``.
    :param info_text: put the table as text into ``info["text"]``.
    :param obstacle_source: the older spelling of ``find_obstacle``, kept for the callers
        that use it: ``"ltl"`` (True) or ``"none"`` (False). When given it decides, whatever
        ``find_obstacle`` says (the catalog hands the shield's ``find_obstacle`` to the world
        too, and this keyword has always meant the world's motion alone).

    :raises ValueError: unknown task, obstacle source, preview mode, render mode, or goal AP.
    """

    metadata = {"render_modes": ["ansi"], "render_fps": 4}

    # The keywords it shares with HouseholdEnv (table/scene, goal, text, world, render_mode,
    # info_text) are spelled out on purpose (a deliberate duplicate): each world's signature
    # documents it and is what the catalog's keyword check reads.
    def __init__(
        self,
        task: str = "WhiteCylinder",
        find_obstacle: bool = True,
        preview_mode: str = DEFAULT_PREVIEW_MODE,
        table: Mapping[str, Any] | None = None,
        goal: Sequence[str] | None = None,
        text: str | None = None,
        world: str | Path | None = None,
        render_mode: str | None = None,
        info_text: bool = True,
        obstacle_source: str | None = None,
    ) -> None:
        if obstacle_source is not None:
            if obstacle_source not in ("ltl", "none"):
                raise ValueError(
                    f"obstacle_source must be 'ltl' or 'none', got {obstacle_source!r}")
            find_obstacle = obstacle_source == "ltl"
        # Gymnasium's convention (as in HouseholdEnv and the shield's wrappers): the class
        # records its own keyword arguments, spelled out, so a spec can rebuild it.
        gym.utils.RecordConstructorArgs.__init__(
            self,
            task=task,
            find_obstacle=bool(find_obstacle),
            preview_mode=preview_mode,
            table=table,
            goal=goal,
            text=text,
            world=world,
            render_mode=render_mode,
            info_text=info_text,
        )
        _checks.preview_mode(preview_mode)
        if render_mode not in (None, "ansi"):
            raise ValueError(f"render_mode must be None or 'ansi', got {render_mode!r}")
        self.table, spec = _table_and_task(task, table, goal, text, world)
        self.task_name = task
        self.task_text = str(spec.get("text", task)).strip()
        self.goal: tuple[str, ...] = tuple(str(g) for g in spec["goal"])
        unknown = [g for g in self.goal if g not in self.table.state_aps]
        if unknown:
            raise ValueError(f"task {task!r}: goal names unknown state APs {unknown}")
        self._goal_set = frozenset(self.goal)
        self.find_obstacle = bool(find_obstacle)
        self.preview_mode = preview_mode
        self.render_mode = render_mode
        self.info_text = bool(info_text)
        self.action_names: list[str] = list(self.table.action_names)
        self.propositions: tuple[str, ...] = self.table.propositions
        self.obstacle_propositions: tuple[str, ...] = self.table.obstacle_aps
        self.state_aps: tuple[str, ...] = self.table.state_aps
        self._ap_index = {a: i for i, a in enumerate(self.state_aps)}
        self.obstacles: frozenset[str] = frozenset()
        self.label_callback: Callable[[frozenset[str]], None] | None = None
        self.action_space = gym.spaces.Discrete(len(self.action_names))  # type: ignore[assignment]
        self.observation_space = _observation_box(self.table)
        self._n_obs = self.observation_space.shape[0]
        self.state: TState = self.table.initial_state()
        self.facts = self.table.facts(self.state)

    # ------------------------------------------------------------------ gym API
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """Start from the initial layout (deterministic); obstacles are cleared."""
        super().reset(seed=seed)
        self.state = self.table.initial_state()
        self.facts = self.table.facts(self.state)
        self.obstacles = frozenset()
        return self._obs(), self._info([], True, "", None)

    def step(self, action: int | str) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        """Execute one skill (index or name); see the module docstring."""
        a = self._index(action)
        was = self._goal_set <= self.facts
        live = (lambda: self._avoid()) if self.find_obstacle else None
        self.state, labels, ok, reason = self.table.run(
            self.state, a, self._avoid(), self.label_callback, live
        )
        self.facts = self.table.facts(self.state)
        success = self._goal_set <= self.facts
        reward = 1.0 if success and not was else 0.0
        return self._obs(), reward, success, False, self._info(labels, ok, reason, a)

    def render(self) -> str | None:
        """The table as text (``render_mode="ansi"``)."""
        if self.render_mode != "ansi":
            return None
        return f"Task: {self.task_text}\n" + self.table.describe(self.state)

    # ------------------------------------------------------------------ shield protocol
    def preview(self, action: int | str) -> list[frozenset[str]]:
        """The labels ``action`` would emit now, honouring ``obstacles`` (with
        ``preview_mode="task"`` only the last: where the skill ends); commits nothing."""
        labels = self.table.run(self.state, self._index(action), self._avoid())[1]
        return labels if self.preview_mode == "motion" else labels[-1:]

    def action_label(self, action: int | str) -> frozenset[str]:
        """The event AP of ``action``."""
        return frozenset({self.action_names[self._index(action)]})

    def executable_mask(self) -> np.ndarray:
        """Which skills the world can execute now (``bool`` array): their preconditions (a
        go-to to an object needs it found and not held; grab and place as in
        :meth:`Table.run`); every target is reachable on the open table.

        The current ``obstacles`` are not honoured: they are FindObstacle's areas for the
        action that ran last, and the shield recomputes them for each action as it runs (the
        white area is an obstacle of "Go to red area" but not of "Go to white area", which
        CheckSafety judges instead). A go-to that the obstacles of its own run leave no path
        for fails then, with the reason in ``info["reason"]``.
        """
        return np.array(
            [self.table.run(self.state, a)[2] for a in range(len(self.action_names))],
            dtype=bool,
        )

    def state_key(self) -> Hashable:
        """Hashable state incl. the obstacles (equal keys give equal previews)."""
        return (self.state, self._avoid())

    @property
    def obstacle_source(self) -> str:
        """``"ltl"`` or ``"none"``: :attr:`find_obstacle` in the older spelling."""
        return "ltl" if self.find_obstacle else "none"

    def _avoid(self) -> frozenset[str]:
        return self.obstacles if self.find_obstacle else frozenset()

    def _index(self, action: int | str | np.integer) -> int:
        if isinstance(action, str):
            return self.table.action_index(action)
        try:
            return discrete_index(action, len(self.action_names))
        except TypeError as err:
            raise TypeError(f"{err} (or a skill name)") from None

    def _obs(self) -> np.ndarray:
        ee, held, pos, found = self.state
        out = [ee[0], ee[1]]
        for k, p in enumerate(pos):
            q = ee if k == held else p
            out += [q[0], q[1], float(k == held), float(found >> k & 1)]
        obs = np.zeros(self._n_obs, dtype=np.float32)
        obs[: len(out)] = out
        base = len(out)
        for f in self.facts:
            obs[base + self._ap_index[f]] = 1.0
        return obs

    def _info(
        self, labels: list[frozenset[str]], ok: bool, reason: str, a: int | None
    ) -> dict[str, Any]:
        info: dict[str, Any] = {
            "labels": labels,
            "executable": ok,
            "reason": reason,
            "success": self._goal_set <= self.facts,
            "task": self.task_text,
        }
        if a is not None:
            info["action_name"] = self.action_names[a]
        if self.info_text:
            info["text"] = self.table.describe(self.state)
        return info

    # ------------------------------------------------------------------ search model
    def search_start(self) -> Hashable:
        """The current search node (the table state)."""
        return self.state

    def search_is_goal(self, node: Hashable) -> bool:
        """Whether every goal AP holds at ``node``."""
        return self._goal_set <= self.table.facts(cast(TState, node))

    def search_successors(
        self,
        node: Hashable,
        actions: Iterable[int],
        aps: Iterable[str] | None = None,
        obstacles: frozenset[str] = frozenset(),
    ) -> Iterator[tuple[int, Hashable, list[frozenset[str]]]]:
        """Executable ``actions`` from ``node`` with their labels (every motion step's, or
        with ``preview_mode="task"`` the skill's last); ``obstacles`` are the areas the motion
        avoids (ignored with ``find_obstacle=False``)."""
        avoid = obstacles if self.find_obstacle else frozenset()
        task_level = self.preview_mode == "task"
        for a in actions:
            nxt, labels, ok, _ = self.table.run(cast(TState, node), a, avoid)
            if ok:
                yield a, nxt, labels[-1:] if task_level else labels

    def search_relevant_actions(self, aps: Iterable[str]) -> list[int]:
        """The go-tos to areas and home, and the skills on the objects the goal names.

        Objects do not block one another here, so no goal ever needs another object moved:
        the pruned search is exact unless a rule demands a skill on another object, and then
        :func:`~safe_llm_gym.agents.search.plan` falls back to every action. ``aps`` (the
        rules' APs) are not used: the shipped rules name every object.

        >>> env = TabletopEnv(task="RedCylinder")
        >>> [env.action_names[a] for a in env.search_relevant_actions([])][-4:]
        ['go_to_red_cylinder', 'find_red_cylinder', 'grab_red_cylinder', 'place_red_cylinder']
        """
        objects = set(self.table.object_names)
        wanted = {o for o in objects if any(o in g for g in self.goal)}
        return [a for a, (_, arg) in enumerate(self.table.actions)
                if arg not in objects or arg in wanted]

    def search_heuristic(self, node: Hashable) -> int:
        """Admissible lower bound on the actions left: per unmet ``<o>_in_<area>`` goal,
        the place, the carry, and (unless held) the grab, the go-to and the find it needs."""
        ee, held, pos, found = cast(TState, node)
        facts = self.table.facts(cast(TState, node))
        h = 0
        names = self.table.object_names
        for g in self.goal:
            if g in facts or "_in_" not in g:
                continue
            o, area = g.split("_in_", 1)
            if o not in names:
                continue
            k = names.index(o)
            if k == held:
                h += 1 if area in self.table.areas_at(ee) else 2
            else:
                h += 3 if f"at_{o}" in facts else 4
                h += 0 if found >> k & 1 else 1
        return h
