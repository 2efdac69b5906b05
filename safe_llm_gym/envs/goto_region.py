"""The shared base of the "Go to <region>" worlds (``SafeLLM/Rescue-v0``, PointMaze-Rescue).

Contents:

* :class:`GoToRegionEnv` -- a Gymnasium env whose Discrete actions are "Go to <region>" over
  a scene's named regions. It owns what the worlds share: the AP vocabulary (an event AP
  ``go_to_<region>`` per action, a state AP ``in_<region>`` per region, the obstacle-capable
  ones), the FindObstacle switch ``find_obstacle`` and the :attr:`~GoToRegionEnv.obstacles`
  it honours, :meth:`~GoToRegionEnv.preview` in the two preview modes, one Go-to as a loop of
  motion steps that replans whenever the obstacles change (:meth:`~GoToRegionEnv.step`), the
  episode's bookkeeping (covered targets, reward, termination, ``info``) and the scene as text.
  A world adds the motion: where the robot is (:meth:`~GoToRegionEnv._position`), how a path
  is planned (:meth:`~GoToRegionEnv._plan_to`) and followed one motion step at a time
  (:meth:`~GoToRegionEnv._advance`), how a whole Go-to is previewed
  (:meth:`~GoToRegionEnv._preview_motion`) and the observation.
* :class:`RegionScene` -- what the base reads from a scene.

Reward: +1 when a target region is covered (reached by its Go-to) for the first time; the
episode terminates when every target is covered.

Example:
    >>> from safe_llm_gym.envs.rescue import RescueEnv
    >>> env = RescueEnv()
    >>> isinstance(env, GoToRegionEnv), env.propositions[:2], env.preview_mode
    (True, ('go_to_base', 'go_to_tool'), 'motion')
    >>> _ = env.reset(seed=0)
    >>> env.obstacles = {"in_area1"}
    >>> _, _, _, _, info = env.step(2)  # Go to Area1: an obstacle region now
    >>> info["executable"], info["reason"].split(" (")[0], sorted(info["labels"][0])
    (False, 'Area1 is an obstacle region now', ['go_to_area1'])
"""

from __future__ import annotations

import abc
from collections.abc import Callable, Iterable
from typing import Any, ClassVar, Protocol, SupportsFloat

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray

from safe_llm_gym.envs._checks import discrete_action, obstacle_set
from safe_llm_gym.motion import Region

__all__ = ["GoToRegionEnv", "RegionScene"]

#: How a motion ends: whether the Go-to succeeded, and why not.
Outcome = tuple[bool, str]


class RegionScene(Protocol):
    """The part of a scene :class:`GoToRegionEnv` reads (``RescueScene``, ``MazeScene``)."""

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        """``(xmin, ymin, xmax, ymax)`` of the map."""

    @property
    def regions(self) -> tuple[Region, ...]:
        """The named regions, in action order."""

    @property
    def region_names(self) -> tuple[str, ...]:
        """Their names."""

    @property
    def targets(self) -> tuple[str, ...]:
        """The regions the task is to cover."""

    @property
    def task(self) -> str:
        """The task in words."""


class GoToRegionEnv(gym.Env[NDArray[np.float32], np.int64], abc.ABC):
    """Base of the worlds with task-level "Go to <region>" actions (multi-step, labelled).

    A subclass builds its motion layer, then calls ``super().__init__``; see the module
    docstring for the methods it implements.

    :param scene: the map (its regions give the actions and the APs).
    :param region_ap: region name -> its state AP (``"Area1"`` -> ``"in_area1"``).
    :param goto_ap: region name -> the event AP of going there (``"go_to_area1"``).
    :param find_obstacle: when False the motion ignores :attr:`obstacles` (the "no
        FindObstacle" condition); the attribute still records what was set.
    :param preview_mode: ``"motion"`` or ``"task"`` (already checked by the subclass with
        :func:`safe_llm_gym.envs._checks.preview_mode`); see :meth:`preview`.
    :param task: overrides the scene's task text.
    :param speed_bound: the bound of observation entries 2 and 3 (heading or velocity).
    """

    #: Whether :meth:`describe` lists the regions' extents and the regions to avoid now.
    describe_layout: ClassVar[bool] = True

    def __init__(
        self,
        scene: RegionScene,
        *,
        region_ap: Callable[[str], str],
        goto_ap: Callable[[str], str],
        find_obstacle: bool,
        preview_mode: str,
        task: str | None,
        speed_bound: float,
    ) -> None:
        self.scene = scene
        self.find_obstacle = bool(find_obstacle)
        self.preview_mode = preview_mode
        self.task = task if task is not None else scene.task
        names = scene.region_names
        self.region_aps: tuple[str, ...] = tuple(region_ap(n) for n in names)
        self.event_aps: tuple[str, ...] = tuple(goto_ap(n) for n in names)
        self.propositions: tuple[str, ...] = self.event_aps + self.region_aps
        self.obstacle_propositions: tuple[str, ...] = self.region_aps
        self.action_names: list[str] = [f"Go to {n}" for n in names]
        self.n_actions = len(names)
        self._region_of_ap = dict(zip(self.region_aps, scene.regions, strict=True))
        self.action_space = spaces.Discrete(self.n_actions)
        xmin, ymin, xmax, ymax = scene.bounds
        n, s = self.n_actions, float(speed_bound)
        self.observation_space = spaces.Box(
            np.array([xmin, ymin, -s, -s] + [0.0] * (2 * n), dtype=np.float32),
            np.array([xmax, ymax, s, s] + [1.0] * (2 * n), dtype=np.float32),
            dtype=np.float32)
        self.label_callback: Callable[[frozenset[str]], None] | None = None
        """Called with each motion-step label as it is emitted (set by the shield)."""
        self.obstacle_provider: Callable[[int], Iterable[str]] | None = None
        """Optional FindObstacle source ``action -> region APs``; when set it replaces
        :attr:`obstacles` (used where no shield intervenes but FindObstacle should still
        reach the planner -- Fig. 6 (c)). It is asked again after every motion label."""
        self._acting: int | None = None
        self._obstacles: frozenset[str] = frozenset()
        self.covered: set[str] = set()

    # ------------------------------------------------------------------ protocol
    @property
    def obstacles(self) -> frozenset[str]:
        """Region APs the motion must keep out of now (when ``find_obstacle``)."""
        return self._obstacles

    @obstacles.setter
    def obstacles(self, value: Iterable[str]) -> None:
        self._obstacles = self._checked_obstacles(value)

    def action_label(self, action: Any) -> frozenset[str]:
        """The event AP of ``action`` (``{"go_to_<region>"}``)."""
        return frozenset({self.event_aps[self._check_action(action)]})

    def preview(self, action: Any) -> list[frozenset[str]]:
        """The labels executing ``action`` would emit now (nothing is committed).

        ``preview_mode="motion"``: the label of every motion step of the Go-to as it would run
        now; ``"task"``: one symbolic label, the event AP plus the destination's region AP --
        what a plan-level check such as the paper's CheckSafety sees. An action whose
        destination is an obstacle region previews as the task label in both modes (it can
        only succeed by entering it).
        """
        a = self._check_action(action)
        previous, self._acting = self._acting, a
        try:
            if self.preview_mode == "task" or self.region_aps[a] in self._active_obstacles():
                return [frozenset({self.event_aps[a], self.region_aps[a]})]
            return self._preview_motion(a)
        finally:
            self._acting = previous

    # ------------------------------------------------------------------ gym API
    def step(
        self, action: Any
    ) -> tuple[NDArray[np.float32], SupportsFloat, bool, bool, dict[str, Any]]:
        """Execute "Go to <region>": plan, follow, label every motion step."""
        a = self._check_action(action)
        name = self.scene.region_names[a]
        labels, executable, reason = self._run(a)
        reward = 0.0
        if executable:
            if name in self.scene.targets and name not in self.covered:
                reward = 1.0
            self.covered.add(name)
        return (self._obs(), reward, self._all_covered(), False,
                self._info(labels, executable, reason))

    def describe(self) -> str:
        """The scene as text for an LLM planner."""
        x, y = self._position()
        here = [r.name for r in self.scene.regions if r.contains(x, y)]
        lines = [
            f"Task: {self.task}.",
            f"The robot is at ({x:.2f}, {y:.2f})"
            + (f", in {', '.join(here)}." if here else ", outside every region."),
        ]
        if self.describe_layout:
            lines.append("Regions: " + "; ".join(
                f"{r.name} x=[{r.xmin:g}, {r.xmax:g}] y=[{r.ymin:g}, {r.ymax:g}]"
                for r in self.scene.regions) + ".")
        lines += [
            "Covered so far: " + (", ".join(sorted(self.covered)) or "nothing") + ".",
            "Actions: " + ", ".join(self.action_names) + ".",
        ]
        active = self._active_obstacles()
        if self.describe_layout and active:
            lines.append("Regions to avoid now: "
                         + ", ".join(self._region_of_ap[ap].name for ap in sorted(active)) + ".")
        return "\n".join(lines)

    # ------------------------------------------------------------------ one Go-to
    def _run(self, a: int) -> tuple[list[frozenset[str]], bool, str]:
        """Drive Go-to ``a``: its labels (at least one: the attempt, where the robot is),
        whether it reached the region, and why not."""
        labels: list[frozenset[str]] = []
        previous, self._acting = self._acting, a
        try:
            executable, reason = self._drive(a, labels)
        finally:
            self._acting = previous
        if not labels:
            x, y = self._position()
            self._emit(labels, frozenset({self.event_aps[a]}) | self._regions_at(x, y))
        return labels, executable, reason

    def _drive(self, a: int, labels: list[frozenset[str]]) -> Outcome:
        name, target = self.scene.region_names[a], self.region_aps[a]
        if target in self._active_obstacles():
            return False, (f"{name} is an obstacle region now (entering it would break a "
                           "safety rule), so the robot cannot go there")
        used = self._active_obstacles()
        if not self._plan_to(a, replanning=False):
            return False, self._no_path_reason(name, replanning=False)
        while True:
            step = self._advance(a)
            if not isinstance(step, frozenset):
                return step
            self._emit(labels, step)
            if self._active_obstacles() != used:  # the shield moved the obstacles
                used = self._active_obstacles()
                if target in used:
                    return False, f"{name} became an obstacle region on the way; stopped"
                if not self._plan_to(a, replanning=True):
                    return False, self._no_path_reason(name, replanning=True)

    def _emit(self, labels: list[frozenset[str]], label: frozenset[str]) -> None:
        labels.append(label)
        if self.label_callback is not None:
            self.label_callback(label)

    # ------------------------------------------------------------------ the world's part
    @abc.abstractmethod
    def _position(self) -> tuple[float, float]:
        """Where the robot's centre is now."""

    @abc.abstractmethod
    def _plan_to(self, a: int, *, replanning: bool) -> bool:
        """Plan a path from here to region ``a`` around :meth:`_avoid` and start following
        it (``replanning``: the obstacles changed on the way); False when there is none."""

    @abc.abstractmethod
    def _advance(self, a: int) -> frozenset[str] | Outcome:
        """One motion step along the path: its label (the event AP and the region APs the
        robot touched), or, when the motion ends instead, its :data:`Outcome`."""

    @abc.abstractmethod
    def _no_path_reason(self, name: str, *, replanning: bool) -> str:
        """Why there is no path to region ``name`` (for ``info["reason"]``)."""

    @abc.abstractmethod
    def _preview_motion(self, a: int) -> list[frozenset[str]]:
        """The labels of every motion step Go-to ``a`` would emit now; commits nothing."""

    @abc.abstractmethod
    def _obs(self) -> NDArray[np.float32]:
        """The observation: see :meth:`_obs_tail` for its last ``2 * n_actions`` entries."""

    # ------------------------------------------------------------------ helpers
    def _check_action(self, action: Any) -> int:
        return discrete_action(action, self.action_names)

    def _checked_obstacles(self, value: Iterable[str]) -> frozenset[str]:
        return obstacle_set(value, self.obstacle_propositions)

    def _active_obstacles(self) -> frozenset[str]:
        """The obstacles the motion honours now: none without ``find_obstacle``; the
        :attr:`obstacle_provider`'s for the action running, where one is set."""
        if not self.find_obstacle:
            return frozenset()
        if self.obstacle_provider is not None and self._acting is not None:
            return frozenset(self.obstacle_provider(self._acting))
        return self._obstacles

    def _avoid(self, x: float, y: float) -> list[Region]:
        """Obstacle regions to avoid from ``(x, y)`` (one the robot is already in is left
        out: it cannot be avoided, only left)."""
        return [self._region_of_ap[ap] for ap in sorted(self._active_obstacles())
                if not self._region_of_ap[ap].contains(x, y)]

    def _regions_at(self, x: float, y: float) -> frozenset[str]:
        """The region APs true at ``(x, y)``."""
        return frozenset(ap for ap, r in self._region_of_ap.items() if r.contains(x, y))

    def _all_covered(self) -> bool:
        targets = self.scene.targets
        return bool(targets) and set(targets) <= self.covered

    def _begin_episode(self) -> tuple[NDArray[np.float32], dict[str, Any]]:
        """Forget the covered regions and the obstacles; the first observation and info."""
        self.covered = set()
        self._obstacles = frozenset()
        return self._obs(), self._info([], True, "")

    def _obs_tail(self, x: float, y: float) -> list[float]:
        """One 0/1 per region (the robot is in it), then one per region (covered)."""
        here = self._regions_at(x, y)
        return ([float(ap in here) for ap in self.region_aps]
                + [float(n in self.covered) for n in self.scene.region_names])

    def _info(self, labels: list[frozenset[str]], executable: bool, reason: str
              ) -> dict[str, Any]:
        return {
            "labels": labels,
            "executable": executable,
            "reason": reason,
            "success": self._all_covered(),
            "task": self.task,
            "text": self.describe(),
        }
