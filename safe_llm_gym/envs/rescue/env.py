"""The rescue world (``SafeLLM/Rescue-v0``): a unicycle robot covers damaged areas.

Contents:

* :class:`RescueEnv` -- Gymnasium env with task-level actions "Go to <region>" (a
  :class:`~safe_llm_gym.envs.goto_region.GoToRegionEnv`). Each action plans a path
  (:class:`~safe_llm_gym.motion.GridPlanner`, avoiding walls and the current obstacle
  regions) and follows it (:class:`~safe_llm_gym.motion.UnicycleFollower`), emitting one
  label per motion step (the multi-step protocol of the shield).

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
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from safe_llm_gym.envs import _checks
from safe_llm_gym.envs._checks import DEFAULT_PREVIEW_MODE, PREVIEW_MODES
from safe_llm_gym.envs.goto_region import GoToRegionEnv
from safe_llm_gym.envs.rescue.scene import RescueScene, goto_ap, load_scene, region_ap
from safe_llm_gym.motion import GridPlanner, Pose, UnicycleFollower
from safe_llm_gym.shield.protocol import Label

__all__ = ["PREVIEW_MODES", "RescueEnv"]

_MAX_MOTION_STEPS = 5000


class RescueEnv(GoToRegionEnv):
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
        preview_mode: str = DEFAULT_PREVIEW_MODE,
        random_start: bool = False,
        task: str | None = None,
    ) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        _checks.preview_mode(preview_mode)
        self.scene: RescueScene = load_scene(scene)
        super().__init__(self.scene, region_ap=region_ap, goto_ap=goto_ap,
                         find_obstacle=find_obstacle, preview_mode=preview_mode, task=task,
                         speed_bound=1.0)
        self.render_mode = render_mode
        self.random_start = bool(random_start)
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
        self.pose = Pose(*self.scene.start)
        self.trajectory: list[tuple[float, float]] = []
        self.label_log: list[tuple[Label, tuple[float, float]]] = []
        self.last_path: list[tuple[float, float]] | None = None
        self._motion: Any = iter(())

    # ------------------------------------------------------------------ protocol
    def state_label(self, x: float | None = None, y: float | None = None) -> Label:
        """The region APs true at ``(x, y)`` (default: the robot's position)."""
        if x is None or y is None:
            x, y = self.pose.x, self.pose.y
        return self._regions_at(x, y)

    def state_key(self) -> tuple[Any, ...]:
        """Equal keys promise equal previews for equal :attr:`obstacles` (shield cache)."""
        return (self.pose, frozenset(self.covered), self.find_obstacle, self.preview_mode)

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
        self.trajectory = [self.pose.position]
        self.label_log = []
        self.last_path = None
        return self._begin_episode()

    def render(self) -> NDArray[np.uint8] | None:
        """An RGB image of the map, the regions, the obstacles and the trajectory so far."""
        if self.render_mode != "rgb_array":
            return None
        from safe_llm_gym.envs.rescue.plotting import render_rgb

        return render_rgb(self)

    # ------------------------------------------------------------------ motion
    def _position(self) -> tuple[float, float]:
        return self.pose.x, self.pose.y

    def _plan(self, action: int, pose: Pose) -> list[tuple[float, float]] | None:
        goal = self.scene.regions[action].center
        return self.planner.plan(pose.position, goal, avoid=self._avoid(pose.x, pose.y))

    def _plan_to(self, a: int, *, replanning: bool) -> bool:
        self.last_path = self._plan(a, self.pose)
        if self.last_path is None:
            return False
        self._motion = self.follower.follow(self.pose, self.last_path, _MAX_MOTION_STEPS)
        return True

    def _advance(self, a: int) -> Label | tuple[bool, str]:
        pose = next(self._motion, None)
        if pose is None:
            return True, ""
        self.pose = pose
        self.trajectory.append(pose.position)
        return frozenset({self.event_aps[a]}) | self.state_label()

    def _emit(self, labels: list[Label], label: Label) -> None:
        self.label_log.append((label, self.pose.position))
        super()._emit(labels, label)

    def _no_path_reason(self, name: str, *, replanning: bool) -> str:
        avoid = [self._region_of_ap[ap].name for ap in sorted(self._active_obstacles())]
        extra = f" and the obstacle regions {', '.join(avoid)}" if avoid else ""
        return f"no path to {name} avoiding the walls{extra}" + ("; stopped" if replanning else "")

    def _preview_motion(self, a: int) -> list[Label]:
        event = frozenset({self.event_aps[a]})
        path = self._plan(a, self.pose)
        if path is None:
            return [event | self.state_label()]
        return [event | self.state_label(p.x, p.y)
                for p in self.follower.follow(self.pose, path, _MAX_MOTION_STEPS)]

    # ------------------------------------------------------------------ helpers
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
        x, y = self._position()
        return np.array(
            [x, y, math.cos(self.pose.theta), math.sin(self.pose.theta)] + self._obs_tail(x, y),
            dtype=np.float32,
        )
