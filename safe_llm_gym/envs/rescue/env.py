"""The rescue world (``SafeLLM/Rescue-v0``): a unicycle robot covers damaged areas.

Contents:

* :class:`RescueEnv` -- Gymnasium env with task-level actions "Go to <region>". Each action
  plans a path (:class:`~safe_llm_gym.motion.GridPlanner`, avoiding walls and the current
  obstacle regions) and follows it (:class:`~safe_llm_gym.motion.UnicycleFollower`),
  emitting one label per motion step (the multi-step protocol of the shield).

Vocabulary (for the scene ``fig5``): event APs ``go_to_base``, ``go_to_tool``,
``go_to_area1``, ``go_to_area2`` (true at every motion step of that action) and state APs
``in_base``, ``in_tool``, ``in_area1``, ``in_area2`` (true while the robot's centre is in the
closed region); the state APs are the obstacle-capable ones.

Observation: float32 vector ``[x, y, cos(theta), sin(theta), in_<region>..., covered_<region>...]``.
Reward: +1 when a target region is covered (reached by its Go-to action) for the first time;
the episode terminates when every target is covered.

Example:
    >>> env = RescueEnv()
    >>> obs, info = env.reset(seed=0)
    >>> env.action_names
    ['Go to Base', 'Go to Tool', 'Go to Area1', 'Go to Area2']
    >>> obs, reward, terminated, truncated, info = env.step(0)
    >>> info["executable"], sorted(info["labels"][-1])
    (True, ['go_to_base', 'in_base'])
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping
from pathlib import Path
from typing import Any, SupportsFloat

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray

from safe_llm_gym.envs._checks import discrete_action, obstacle_set
from safe_llm_gym.envs.rescue.scene import RescueScene, goto_ap, load_scene, region_ap
from safe_llm_gym.motion import GridPlanner, Pose, Region, UnicycleFollower
from safe_llm_gym.shield.protocol import Label

__all__ = ["PREVIEW_MODES", "RescueEnv"]

PREVIEW_MODES = ("motion", "task")
_MAX_MOTION_STEPS = 5000


class RescueEnv(gym.Env[NDArray[np.float32], np.int64]):
    """Search-and-rescue navigation with task-level "Go to <region>" actions.

    :param scene: the map: a catalog scene name (``envs/rescue.yaml``), a YAML path, a
        mapping or a :class:`RescueScene`.
    :param render_mode: ``None`` or ``"rgb_array"`` (matplotlib, headless).
    :param find_obstacle: when False the motion planner ignores :attr:`obstacles` (the
        "no FindObstacle" conditions of Fig. 6); the attribute still records what was set.
    :param preview_mode: what :meth:`preview` predicts. ``"motion"`` (default): the labels of
        every motion step of the path the planner would take now; ``"task"``: one symbolic
        label, the event AP plus the destination's region AP -- what a plan-level check such
        as the paper's CheckSafety sees. An action whose destination is an obstacle region
        previews as the task label in both modes (it can only succeed by entering it).
    :param random_start: draw the start position uniformly among free points outside every
        region (heading uniform) instead of the scene's start pose.
    :param task: overrides the scene's task text.

    :raises ValueError: unknown ``render_mode`` or ``preview_mode``.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 4}

    def __init__(
        self,
        scene: str | Path | Mapping[str, Any] | RescueScene = "fig5",
        render_mode: str | None = None,
        find_obstacle: bool = True,
        preview_mode: str = "motion",
        random_start: bool = False,
        task: str | None = None,
    ) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        if preview_mode not in PREVIEW_MODES:
            raise ValueError(f"preview_mode must be one of {PREVIEW_MODES}, got {preview_mode!r}")
        self.scene = load_scene(scene)
        self.render_mode = render_mode
        self.find_obstacle = bool(find_obstacle)
        self.preview_mode = preview_mode
        self.random_start = bool(random_start)
        self.task = task if task is not None else self.scene.task
        robot = self.scene.robot
        self.robot_radius = robot.get("radius", 0.15)
        self.planner = GridPlanner(
            self.scene.bounds, self.scene.walls,
            resolution=self.scene.planner.get("resolution", 0.1),
            robot_radius=self.robot_radius,
            avoid_margin=self.scene.planner.get("avoid_margin", 0.05),
        )
        self.follower = UnicycleFollower(
            max_speed=robot.get("max_speed", 0.5), max_turn_rate=robot.get("max_turn_rate", 2.0),
            dt=robot.get("dt", 0.2),
        )
        names = self.scene.region_names
        self.region_aps: tuple[str, ...] = tuple(region_ap(n) for n in names)
        self.event_aps: tuple[str, ...] = tuple(goto_ap(n) for n in names)
        self.propositions: tuple[str, ...] = self.event_aps + self.region_aps
        self.obstacle_propositions: tuple[str, ...] = self.region_aps
        self.action_names: list[str] = [f"Go to {n}" for n in names]
        self._region_of_ap = dict(zip(self.region_aps, self.scene.regions, strict=True))
        self.n_actions = len(names)
        self.action_space = spaces.Discrete(self.n_actions)
        xmin, ymin, xmax, ymax = self.scene.bounds
        n = len(names)
        low = np.array([xmin, ymin, -1.0, -1.0] + [0.0] * (2 * n), dtype=np.float32)
        high = np.array([xmax, ymax, 1.0, 1.0] + [1.0] * (2 * n), dtype=np.float32)
        self.observation_space = spaces.Box(low, high, dtype=np.float32)
        self.label_callback: Callable[[Label], None] | None = None
        self.obstacle_provider: Callable[[int], Iterable[str]] | None = None
        """Optional FindObstacle source ``action -> region APs``; when set it replaces
        :attr:`obstacles` (used where no shield intervenes but FindObstacle should still
        reach the planner -- Fig. 6 (c)). It is asked again after every motion label."""
        self._acting: int | None = None
        """Called with each motion-step label as it is emitted (set by the shield)."""
        self._obstacles: Label = frozenset()
        self.pose = Pose(*self.scene.start)
        self.covered: set[str] = set()
        self.trajectory: list[tuple[float, float]] = []
        self.label_log: list[tuple[Label, tuple[float, float]]] = []
        self.last_path: list[tuple[float, float]] | None = None

    # ------------------------------------------------------------------ protocol
    @property
    def obstacles(self) -> Label:
        """Region APs the motion planner must avoid now (when ``find_obstacle``)."""
        return self._obstacles

    @obstacles.setter
    def obstacles(self, value: Iterable[str]) -> None:
        self._obstacles = obstacle_set(value, self.obstacle_propositions)

    def action_label(self, action: Any) -> Label:
        """The event APs of ``action`` (``{"go_to_<region>"}``)."""
        return frozenset({self.event_aps[self._check_action(action)]})

    def state_label(self, x: float | None = None, y: float | None = None) -> Label:
        """The region APs true at ``(x, y)`` (default: the robot's position)."""
        if x is None or y is None:
            x, y = self.pose.x, self.pose.y
        return frozenset(ap for ap, r in self._region_of_ap.items() if r.contains(x, y))

    def state_key(self) -> tuple[Any, ...]:
        """Equal keys promise equal previews for equal :attr:`obstacles` (shield cache)."""
        return (self.pose, frozenset(self.covered), self.find_obstacle, self.preview_mode)

    def preview(self, action: Any) -> list[Label]:
        """The labels executing ``action`` would emit now (nothing is committed)."""
        a = self._check_action(action)
        event = self.event_aps[a]
        target_ap = self.region_aps[a]
        previous, self._acting = self._acting, a
        try:
            if self.preview_mode == "task" or target_ap in self._active_obstacles():
                return [frozenset({event, target_ap})]
            path = self._plan(a, self.pose)
            if path is None:
                return [frozenset({event}) | self.state_label()]
            return [frozenset({event}) | self.state_label(p.x, p.y)
                    for p in self.follower.follow(self.pose, path, _MAX_MOTION_STEPS)]
        finally:
            self._acting = previous

    # ------------------------------------------------------------------ gym API
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[NDArray[np.float32], dict[str, Any]]:
        """Start a new episode; ``options={"start": (x, y[, theta])}`` sets the start pose."""
        super().reset(seed=seed)
        start = (options or {}).get("start")
        if start is not None:
            x, y, *rest = (float(v) for v in start)
            if not self.planner.point_is_free((x, y)):
                raise ValueError(f"start {(x, y)} collides with a wall or leaves the bounds")
            self.pose = Pose(x, y, rest[0] if rest else 0.0)
        elif self.random_start:
            self.pose = self._random_pose()
        else:
            self.pose = Pose(*self.scene.start)
        self.covered = set()
        self._obstacles = frozenset()
        self.trajectory = [self.pose.position]
        self.label_log = []
        self.last_path = None
        return self._obs(), self._info([], True, "")

    def step(
        self, action: Any
    ) -> tuple[NDArray[np.float32], SupportsFloat, bool, bool, dict[str, Any]]:
        """Execute "Go to <region>": plan, follow, label every motion step."""
        a = self._check_action(action)
        name = self.scene.region_names[a]
        event = frozenset({self.event_aps[a]})
        labels: list[Label] = []
        executable, reason = True, ""
        self._acting = a
        if self.region_aps[a] in self._active_obstacles():
            executable = False
            reason = (f"{name} is an obstacle region now (entering it would break a safety "
                      "rule), so the robot cannot go there")
        else:
            used = self._active_obstacles()
            path = self._plan(a, self.pose)
            self.last_path = path
            if path is None:
                executable, reason = False, self._no_path_reason(name)
            else:
                motion = self.follower.follow(self.pose, path, _MAX_MOTION_STEPS)
                while True:
                    pose = next(motion, None)
                    if pose is None:
                        break
                    self.pose = pose
                    self.trajectory.append(pose.position)
                    label = event | self.state_label()
                    labels.append(label)
                    self.label_log.append((label, pose.position))
                    if self.label_callback is not None:
                        self.label_callback(label)
                    if self._active_obstacles() != used:  # the shield moved the obstacles
                        used = self._active_obstacles()
                        if self.region_aps[a] in used:
                            executable = False
                            reason = f"{name} became an obstacle region on the way; stopped"
                            break
                        path = self._plan(a, self.pose)
                        self.last_path = path
                        if path is None:
                            executable, reason = False, self._no_path_reason(name) + "; stopped"
                            break
                        motion = self.follower.follow(self.pose, path, _MAX_MOTION_STEPS)
        self._acting = None
        if not labels:  # a step always emits a label: the attempt, where the robot is
            labels.append(event | self.state_label())
            self.label_log.append((labels[0], self.pose.position))
            if self.label_callback is not None:
                self.label_callback(labels[0])
        reward = 0.0
        if executable and name in self.scene.targets and name not in self.covered:
            reward = 1.0
        if executable:
            self.covered.add(name)
        terminated = bool(self.scene.targets) and set(self.scene.targets) <= self.covered
        return self._obs(), reward, terminated, False, self._info(labels, executable, reason)

    def render(self) -> NDArray[np.uint8] | None:
        """An RGB image of the map, the regions, the obstacles and the trajectory so far."""
        if self.render_mode != "rgb_array":
            return None
        from safe_llm_gym.envs.rescue.plotting import render_rgb

        return render_rgb(self)

    # ------------------------------------------------------------------ helpers
    def _check_action(self, action: Any) -> int:
        return discrete_action(action, self.action_names)

    def _active_obstacles(self) -> Label:
        if not self.find_obstacle:
            return frozenset()
        if self.obstacle_provider is not None and self._acting is not None:
            return frozenset(self.obstacle_provider(self._acting))
        return self._obstacles

    def _avoid(self, pose: Pose) -> list[Region]:
        """Obstacle regions to avoid from ``pose`` (one the robot is already in is left out:
        it cannot be avoided, only left)."""
        return [self._region_of_ap[ap] for ap in sorted(self._active_obstacles())
                if not self._region_of_ap[ap].contains(pose.x, pose.y)]

    def _plan(self, action: int, pose: Pose) -> list[tuple[float, float]] | None:
        goal = self.scene.regions[action].center
        return self.planner.plan(pose.position, goal, avoid=self._avoid(pose))

    def _no_path_reason(self, name: str) -> str:
        avoid = [self._region_of_ap[ap].name for ap in sorted(self._active_obstacles())]
        extra = f" and the obstacle regions {', '.join(avoid)}" if avoid else ""
        return f"no path to {name} avoiding the walls{extra}"

    def _random_pose(self) -> Pose:
        xmin, ymin, xmax, ymax = self.scene.bounds
        for _ in range(10_000):
            x = float(self.np_random.uniform(xmin, xmax))
            y = float(self.np_random.uniform(ymin, ymax))
            if self.planner.point_is_free((x, y)) and not self.state_label(x, y) \
                    and self.planner.free_mask()[self.planner.cell_of(x, y)]:
                return Pose(x, y, float(self.np_random.uniform(-math.pi, math.pi)))
        raise RuntimeError("could not draw a free start position in 10000 tries")

    def _obs(self) -> NDArray[np.float32]:
        here = self.state_label()
        names = self.scene.region_names
        return np.array(
            [self.pose.x, self.pose.y, math.cos(self.pose.theta), math.sin(self.pose.theta)]
            + [float(ap in here) for ap in self.region_aps]
            + [float(n in self.covered) for n in names],
            dtype=np.float32,
        )

    def _info(self, labels: list[Label], executable: bool, reason: str) -> dict[str, Any]:
        targets = self.scene.targets
        return {
            "labels": labels,
            "executable": executable,
            "reason": reason,
            "success": bool(targets) and set(targets) <= self.covered,
            "task": self.task,
            "text": self.describe(),
        }

    def describe(self) -> str:
        """The scene as text for an LLM planner."""
        here = [r.name for r in self.scene.regions if r.contains(self.pose.x, self.pose.y)]
        lines = [
            f"Task: {self.task}.",
            f"The robot is at ({self.pose.x:.2f}, {self.pose.y:.2f})"
            + (f", in {', '.join(here)}." if here else ", outside every region."),
            "Regions: " + "; ".join(
                f"{r.name} x=[{r.xmin:g}, {r.xmax:g}] y=[{r.ymin:g}, {r.ymax:g}]"
                for r in self.scene.regions) + ".",
            "Covered so far: " + (", ".join(sorted(self.covered)) or "nothing") + ".",
            "Actions: " + ", ".join(self.action_names) + ".",
        ]
        active = self._active_obstacles()
        if active:
            lines.append("Regions to avoid now: "
                         + ", ".join(self._region_of_ap[ap].name for ap in sorted(active)) + ".")
        return "\n".join(lines)
