"""Task-level "Go to <region>" on PointMaze (``SafeLLM/PointMaze-Rescue-v0``).

Contents:

* :class:`PointMazeGoToEnv` -- Discrete actions "Go to <region>" (a
  :class:`~safe_llm_gym.envs.goto_region.GoToRegionEnv`); each plans a path with
  :class:`~safe_llm_gym.motion.GridPlanner` (maze walls, current obstacle regions) and
  drives the MuJoCo ball along it with a pursuit controller, one label per MuJoCo step
  (the shield's multi-step protocol: :attr:`obstacles`, :attr:`label_callback`, replanning
  when the obstacles change). Every force the follower issues passes the same braking
  safety filter as the continuous shield (:meth:`PointMazeEnv.closest_safe_action`), so
  tracking error never carries the ball into an obstacle region.

Example:
    >>> env = PointMazeGoToEnv()
    >>> obs, info = env.reset(seed=0)
    >>> env.action_names
    ['Go to Base', 'Go to Tool', 'Go to Area1', 'Go to Area2']
    >>> obs, reward, terminated, truncated, info = env.step(0)
    >>> info["executable"], "in_base" in info["labels"][-1], len(info["labels"]) > 100
    (True, True, True)
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from safe_llm_gym.envs import _checks
from safe_llm_gym.envs._checks import DEFAULT_PREVIEW_MODE
from safe_llm_gym.envs.goto_region import GoToRegionEnv
from safe_llm_gym.envs.pointmaze.env import PointMazeEnv
from safe_llm_gym.envs.pointmaze.scene import MazeScene, goto_ap, region_ap
from safe_llm_gym.motion import GridPlanner
from safe_llm_gym.shield.protocol import Label

__all__ = ["PointMazeGoToEnv", "PursuitController"]


class PursuitController:
    """Velocity-tracking pursuit of a polyline for a force-actuated point mass.

    :param max_speed: cruise speed (m/s).
    :param lookahead: distance (m) ahead along the path of the point pursued.
    :param gain: force per m/s of velocity error (saturated to ``[-1, 1]``).
    :param slow_down: the desired speed is at most ``slow_down * remaining distance``.
    """

    def __init__(self, max_speed: float = 1.5, lookahead: float = 0.3, gain: float = 2.0,
                 slow_down: float = 2.0) -> None:
        self.max_speed = max_speed
        self.lookahead = lookahead
        self.gain = gain
        self.slow_down = slow_down
        self.path: NDArray[np.float64] = np.zeros((0, 2))
        self._lengths: NDArray[np.float64] = np.zeros(0)
        self._progress = 0.0

    def set_path(self, path: Iterable[tuple[float, float]]) -> None:
        """Follow ``path`` from its start."""
        self.path = np.asarray(list(path), dtype=np.float64)
        seg = np.hypot(*np.diff(self.path, axis=0).T) if len(self.path) > 1 else np.zeros(0)
        self._lengths = np.concatenate([[0.0], np.cumsum(seg)])
        self._progress = 0.0

    @property
    def length(self) -> float:
        """Total path length."""
        return float(self._lengths[-1]) if len(self._lengths) else 0.0

    def _point_at(self, s: float) -> NDArray[np.float64]:
        s = min(max(s, 0.0), self.length)
        k = int(np.searchsorted(self._lengths, s, side="right")) - 1
        k = min(k, len(self.path) - 2)
        seg = self._lengths[k + 1] - self._lengths[k]
        t = 0.0 if seg == 0 else (s - self._lengths[k]) / seg
        out: NDArray[np.float64] = self.path[k] + t * (self.path[k + 1] - self.path[k])
        return out

    def _project(self, p: NDArray[np.float64]) -> float:
        best_s, best_d = self._progress, math.inf
        for k in range(len(self.path) - 1):
            a, b = self.path[k], self.path[k + 1]
            ab = b - a
            denom = float(ab @ ab)
            t = 0.0 if denom == 0 else float(np.clip((p - a) @ ab / denom, 0.0, 1.0))
            s = self._lengths[k] + t * math.sqrt(denom)
            if s + 1e-9 < self._progress - 0.5:  # do not jump back along the path
                continue
            d = float(np.hypot(*(a + t * ab - p)))
            if d < best_d:
                best_s, best_d = s, d
        self._progress = max(self._progress, best_s)
        return self._progress

    def remaining(self, p: NDArray[np.float64]) -> float:
        """Distance left along the path (from the projection of ``p``) plus the offset."""
        s = self._project(p)
        return self.length - s + float(np.hypot(*(self._point_at(s) - p)))

    def command(self, p: NDArray[np.float64], v: NDArray[np.float64]) -> NDArray[np.float64]:
        """The force for position ``p`` and velocity ``v``."""
        s = self._project(p)
        target = self.path[-1] if len(self.path) < 2 else self._point_at(s + self.lookahead)
        to_target = target - p
        dist = float(np.hypot(*to_target))
        left = self.length - s + float(np.hypot(*(self._point_at(s) - p)))
        speed = min(self.max_speed, self.slow_down * left)
        desired = np.zeros(2) if dist < 1e-9 else to_target / dist * speed
        return np.clip(self.gain * (desired - v), -1.0, 1.0)


class PointMazeGoToEnv(GoToRegionEnv):
    """PointMaze with task-level "Go to <region>" actions (multi-step, labelled).

    :param scene: the maze scene (see :class:`PointMazeEnv`).
    :param render_mode: ``None`` or ``"rgb_array"``.
    :param find_obstacle: when False the planner and the follower's filter ignore
        :attr:`obstacles` (the "no FindObstacle" condition).
    :param preview_mode: ``"motion"`` (default): :meth:`preview` runs the whole motion on a
        snapshot of the MuJoCo state and restores it (exact: the labels the step will emit,
        at the cost of a simulated Go-to); ``"task"``: it returns the symbolic label
        ``{go_to_<r>, in_<r>}`` (instant).
    :param random_start: start in a random free cell outside every region.
    :param max_speed: cruise speed of the follower (m/s).
    :param max_motion_steps: MuJoCo steps per Go-to before it counts as failed.
    :param task: overrides the scene's task text.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 50}
    describe_layout = False

    # The same keywords as RescueEnv's, spelled out on purpose (a deliberate duplicate of
    # its signature): one set of keywords across the Go-to worlds, each documented here and
    # visible to the catalog's keyword check (registration's _accepts reads the signature).
    def __init__(
        self,
        scene: str | Path | Mapping[str, Any] | MazeScene = "rescue",
        render_mode: str | None = None,
        find_obstacle: bool = True,
        preview_mode: str = DEFAULT_PREVIEW_MODE,
        random_start: bool = False,
        max_speed: float = 1.5,
        max_motion_steps: int = 3000,
        task: str | None = None,
    ) -> None:
        _checks.preview_mode(preview_mode)
        self.point = PointMazeEnv(scene, render_mode=render_mode, random_start=random_start)
        self.scene: MazeScene = self.point.scene
        super().__init__(self.scene, region_ap=region_ap, goto_ap=goto_ap,
                         find_obstacle=find_obstacle, preview_mode=preview_mode, task=task,
                         speed_bound=10.0)
        self.render_mode = render_mode
        self.max_motion_steps = int(max_motion_steps)
        self.planner = GridPlanner(self.scene.bounds, self.scene.walls, resolution=0.1,
                                   robot_radius=0.2, avoid_margin=0.3)
        self.controller = PursuitController(max_speed=max_speed)
        self._goal = np.zeros(2)
        self._steps_left = 0

    @property
    def trajectory(self) -> list[tuple[float, float]]:
        """Positions of the ball since reset."""
        return self.point.trajectory

    # ------------------------------------------------------------------ gym API
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[NDArray[np.float32], dict[str, Any]]:
        """New episode (``options={"start": (x, y)}`` as in :class:`PointMazeEnv`)."""
        super().reset(seed=seed)
        self.point.reset(seed=seed, options=options)
        self.point.obstacles = frozenset()
        return self._begin_episode()

    def render(self) -> NDArray[np.uint8] | None:
        """The MuJoCo frame."""
        return self.point.render()

    def close(self) -> None:
        """Close the MuJoCo env."""
        self.point.close()

    # ------------------------------------------------------------------ motion
    def _checked_obstacles(self, value: Iterable[str]) -> Label:
        self.point.obstacles = value  # validates
        return self.point.obstacles

    def _position(self) -> tuple[float, float]:
        p = self.point.position
        return float(p[0]), float(p[1])

    def _plan_to(self, a: int, *, replanning: bool) -> bool:
        if not replanning:
            self._goal = np.array(self.scene.regions[a].center)
            self._steps_left = self.max_motion_steps
        p = self.point.position
        path = self.planner.plan(tuple(p), tuple(self._goal), avoid=self._avoid(p[0], p[1]))
        if path is None:
            return False
        self.controller.set_path(path)
        return True

    def _advance(self, a: int) -> Label | tuple[bool, str]:
        if self._steps_left <= 0:
            name = self.scene.region_names[a]
            return False, f"did not reach {name} within {self.max_motion_steps} steps"
        p, v = self.point.position, self.point.velocity
        if float(np.hypot(*(p - self._goal))) < 0.15 and float(np.hypot(*v)) < 0.3:
            return True, ""
        force = self.controller.command(p, v)
        avoid = {ap for ap in self._active_obstacles() if not self._region_of_ap[ap].contains(*p)}
        if avoid:

            def clear(c: NDArray[np.float64], avoid: set[str] = avoid) -> bool:
                return self.point.is_clear(c, avoid)

            safe = self.point.closest_safe_action(force, accept=clear)
            if safe is None:
                return False, "no force keeps out of the obstacle regions; stopped"
            force = safe
        self._steps_left -= 1
        p0 = self.point.position
        self.point._point.step(force)
        p1 = self.point.position
        self.point.trajectory.append((float(p1[0]), float(p1[1])))
        return frozenset({self.event_aps[a]}) | self.point.segment_label(p0, p1)

    def _no_path_reason(self, name: str, *, replanning: bool) -> str:
        if replanning:
            return f"no path to {name} avoiding the obstacle regions any more; stopped"
        return f"no path to {name} avoiding the walls and obstacle regions"

    def _preview_motion(self, a: int) -> list[Label]:
        mj = self.point._mujoco
        model, data = self.point._model, self.point._point.data
        spec = mj.mjtState.mjSTATE_FULLPHYSICS
        state = np.empty(mj.mj_stateSize(model, spec))
        mj.mj_getState(model, data, state, spec)
        saved = (list(self.point.trajectory), set(self.covered), self.label_callback,
                 self._goal, self._steps_left)
        self.label_callback = None
        try:
            labels, _, _ = self._run(a)
        finally:
            mj.mj_setState(model, data, state, spec)
            mj.mj_forward(model, data)
            (self.point.trajectory, self.covered, self.label_callback, self._goal,
             self._steps_left) = saved
        return labels

    # ------------------------------------------------------------------ helpers
    def _obs(self) -> NDArray[np.float32]:
        p, v = self.point.position, self.point.velocity
        return np.array([p[0], p[1], v[0], v[1], *self._obs_tail(p[0], p[1])],
                        dtype=np.float32)
