"""Task-level "Go to <region>" on PointMaze (``SafeLLM/PointMaze-Rescue-v0``).

Contents:

* :class:`PointMazeGoToEnv` -- Discrete actions "Go to <region>"; each plans a path with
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
from collections.abc import Callable, Iterable, Mapping
from pathlib import Path
from typing import Any, SupportsFloat

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray

from safe_llm_gym.envs._checks import discrete_action
from safe_llm_gym.envs.pointmaze.env import PointMazeEnv
from safe_llm_gym.envs.pointmaze.scene import MazeScene, goto_ap, region_ap
from safe_llm_gym.motion import GridPlanner, Region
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


class PointMazeGoToEnv(gym.Env[NDArray[np.float32], np.int64]):
    """PointMaze with task-level "Go to <region>" actions (multi-step, labelled).

    :param scene: the maze scene (see :class:`PointMazeEnv`).
    :param render_mode: ``None`` or ``"rgb_array"``.
    :param find_obstacle: when False the planner and the follower's filter ignore
        :attr:`obstacles` (the "no FindObstacle" condition).
    :param preview_mode: ``"task"`` (default): :meth:`preview` returns the symbolic label
        ``{go_to_<r>, in_<r>}``; ``"motion"``: it runs the whole motion on a snapshot of the
        MuJoCo state and restores it (exact, but costs a full simulated Go-to).
    :param random_start: start in a random free cell outside every region.
    :param max_speed: cruise speed of the follower (m/s).
    :param max_motion_steps: MuJoCo steps per Go-to before it counts as failed.
    :param task: overrides the scene's task text.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 50}

    def __init__(
        self,
        scene: str | Path | Mapping[str, Any] | MazeScene = "rescue",
        render_mode: str | None = None,
        find_obstacle: bool = True,
        preview_mode: str = "task",
        random_start: bool = False,
        max_speed: float = 1.5,
        max_motion_steps: int = 3000,
        task: str | None = None,
    ) -> None:
        if preview_mode not in ("task", "motion"):
            raise ValueError(f"preview_mode must be 'task' or 'motion', got {preview_mode!r}")
        self.point = PointMazeEnv(scene, render_mode=render_mode, random_start=random_start)
        self.scene = self.point.scene
        self.render_mode = render_mode
        self.find_obstacle = bool(find_obstacle)
        self.preview_mode = preview_mode
        self.max_motion_steps = int(max_motion_steps)
        self.task = task if task is not None else self.scene.task
        self.planner = GridPlanner(self.scene.bounds, self.scene.walls, resolution=0.1,
                                   robot_radius=0.2, avoid_margin=0.3)
        self.controller = PursuitController(max_speed=max_speed)
        names = self.scene.region_names
        self.region_aps: tuple[str, ...] = tuple(region_ap(n) for n in names)
        self.event_aps: tuple[str, ...] = tuple(goto_ap(n) for n in names)
        self.propositions: tuple[str, ...] = self.event_aps + self.region_aps
        self.obstacle_propositions: tuple[str, ...] = self.region_aps
        self.action_names: list[str] = [f"Go to {n}" for n in names]
        self.n_actions = len(names)
        self._region_of_ap = dict(zip(self.region_aps, self.scene.regions, strict=True))
        self.action_space = spaces.Discrete(self.n_actions)
        xmin, ymin, xmax, ymax = self.scene.bounds
        n = self.n_actions
        self.observation_space = spaces.Box(
            np.array([xmin, ymin, -10, -10] + [0.0] * (2 * n), dtype=np.float32),
            np.array([xmax, ymax, 10, 10] + [1.0] * (2 * n), dtype=np.float32),
            dtype=np.float32)
        self._obstacles: Label = frozenset()
        self.label_callback: Callable[[Label], None] | None = None
        self.covered: set[str] = set()

    # ------------------------------------------------------------------ protocol
    @property
    def obstacles(self) -> Label:
        """Region APs the planner and the follower must keep out of now."""
        return self._obstacles

    @obstacles.setter
    def obstacles(self, value: Iterable[str]) -> None:
        self.point.obstacles = value  # validates
        self._obstacles = self.point.obstacles

    @property
    def trajectory(self) -> list[tuple[float, float]]:
        """Positions of the ball since reset."""
        return self.point.trajectory

    def action_label(self, action: Any) -> Label:
        """``{"go_to_<region>"}``."""
        return frozenset({self.event_aps[self._check_action(action)]})

    def preview(self, action: Any) -> list[Label]:
        """The labels of ``action`` (see ``preview_mode``); commits nothing."""
        a = self._check_action(action)
        if self.preview_mode == "task" or self.region_aps[a] in self._active():
            return [frozenset({self.event_aps[a], self.region_aps[a]})]
        mj = self.point._mujoco
        model, data = self.point._model, self.point._point.data
        spec = mj.mjtState.mjSTATE_FULLPHYSICS
        state = np.empty(mj.mj_stateSize(model, spec))
        mj.mj_getState(model, data, state, spec)
        saved = (list(self.point.trajectory), set(self.covered), self.label_callback)
        self.label_callback = None
        try:
            labels, _, _ = self._run(a)
        finally:
            mj.mj_setState(model, data, state, spec)
            mj.mj_forward(model, data)
            self.point.trajectory, self.covered, self.label_callback = saved
        return labels

    # ------------------------------------------------------------------ gym API
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[NDArray[np.float32], dict[str, Any]]:
        """New episode (``options={"start": (x, y)}`` as in :class:`PointMazeEnv`)."""
        super().reset(seed=seed)
        self.point.reset(seed=seed, options=options)
        self._obstacles = frozenset()
        self.point.obstacles = frozenset()
        self.covered = set()
        return self._obs(), self._info([], True, "")

    def step(
        self, action: Any
    ) -> tuple[NDArray[np.float32], SupportsFloat, bool, bool, dict[str, Any]]:
        """Execute "Go to <region>"; a label per MuJoCo step."""
        a = self._check_action(action)
        name = self.scene.region_names[a]
        labels, executable, reason = self._run(a)
        reward = 0.0
        if executable:
            if name in self.scene.targets and name not in self.covered:
                reward = 1.0
            self.covered.add(name)
        terminated = bool(self.scene.targets) and set(self.scene.targets) <= self.covered
        return self._obs(), reward, terminated, False, self._info(labels, executable, reason)

    def render(self) -> NDArray[np.uint8] | None:
        """The MuJoCo frame."""
        return self.point.render()

    def close(self) -> None:
        """Close the MuJoCo env."""
        self.point.close()

    # ------------------------------------------------------------------ motion
    def _active(self) -> Label:
        return self._obstacles if self.find_obstacle else frozenset()

    def _avoid(self, p: NDArray[np.float64]) -> list[Region]:
        return [self._region_of_ap[ap] for ap in sorted(self._active())
                if not self._region_of_ap[ap].contains(p[0], p[1])]

    def _run(self, a: int) -> tuple[list[Label], bool, str]:
        name = self.scene.region_names[a]
        event = frozenset({self.event_aps[a]})
        goal = np.array(self.scene.regions[a].center)
        labels: list[Label] = []

        def emit(label: Label) -> None:
            labels.append(label)
            if self.label_callback is not None:
                self.label_callback(label)

        def finish(executable: bool, reason: str) -> tuple[list[Label], bool, str]:
            if not labels:
                here = frozenset(ap for ap, r in self._region_of_ap.items()
                                 if r.contains(*self.point.position))
                emit(event | here)
            return labels, executable, reason

        if self.region_aps[a] in self._active():
            return finish(False, f"{name} is an obstacle region now (entering it would break a "
                                 "safety rule), so the robot cannot go there")
        used = self._active()
        path = self.planner.plan(tuple(self.point.position), tuple(goal),
                                 avoid=self._avoid(self.point.position))
        if path is None:
            return finish(False, f"no path to {name} avoiding the walls and obstacle regions")
        self.controller.set_path(path)
        for _ in range(self.max_motion_steps):
            p, v = self.point.position, self.point.velocity
            if float(np.hypot(*(p - goal))) < 0.15 and float(np.hypot(*v)) < 0.3:
                return finish(True, "")
            force = self.controller.command(p, v)
            avoid = {ap for ap in self._active() if not self._region_of_ap[ap].contains(*p)}
            if avoid:

                def clear(c: NDArray[np.float64], avoid: set[str] = avoid) -> bool:
                    return self.point.is_clear(c, avoid)

                safe = self.point.closest_safe_action(force, accept=clear)
                if safe is None:
                    return finish(False, "no force keeps out of the obstacle regions; stopped")
                force = safe
            p0 = self.point.position
            self.point._point.step(force)
            p1 = self.point.position
            self.point.trajectory.append((float(p1[0]), float(p1[1])))
            emit(event | self.point.segment_label(p0, p1))
            if self._active() != used:
                used = self._active()
                if self.region_aps[a] in used:
                    return finish(False, f"{name} became an obstacle region on the way; stopped")
                path = self.planner.plan(tuple(p1), tuple(goal), avoid=self._avoid(p1))
                if path is None:
                    return finish(False, f"no path to {name} avoiding the obstacle regions "
                                         "any more; stopped")
                self.controller.set_path(path)
        return finish(False, f"did not reach {name} within {self.max_motion_steps} steps")

    # ------------------------------------------------------------------ helpers
    def _check_action(self, action: Any) -> int:
        return discrete_action(action, self.action_names)

    def _obs(self) -> NDArray[np.float32]:
        p, v = self.point.position, self.point.velocity
        here = [float(r.contains(p[0], p[1])) for r in self.scene.regions]
        covered = [float(n in self.covered) for n in self.scene.region_names]
        return np.array([p[0], p[1], v[0], v[1], *here, *covered], dtype=np.float32)

    def _info(self, labels: list[Label], executable: bool, reason: str) -> dict[str, Any]:
        targets = self.scene.targets
        p = self.point.position
        here = [r.name for r in self.scene.regions if r.contains(p[0], p[1])]
        text = "\n".join([
            f"Task: {self.task}.",
            f"The robot is at ({p[0]:.2f}, {p[1]:.2f})"
            + (f", in {', '.join(here)}." if here else ", outside every region."),
            "Covered so far: " + (", ".join(sorted(self.covered)) or "nothing") + ".",
            "Actions: " + ", ".join(self.action_names) + ".",
        ])
        return {"labels": labels, "executable": executable, "reason": reason,
                "success": bool(targets) and set(targets) <= self.covered, "task": self.task,
                "text": text}
