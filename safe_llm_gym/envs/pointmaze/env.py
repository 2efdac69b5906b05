"""PointMaze with regions (``SafeLLM/PointMaze-v0``): continuous force actions, shielded.

Contents:

* :class:`PointMazeEnv` -- gymnasium-robotics PointMaze (MuJoCo) on a YAML maze with named
  regions; labels, exact one-step ``preview`` on a copy of the MuJoCo state, a braking
  look-ahead for obstacle regions, and :meth:`~PointMazeEnv.closest_safe_action`.

Labels: ``in_<region>`` holds for a step when the segment the ball's centre travelled during
the step touches the closed region (so a fast ball cannot skip a corner between samples).

Preview (what the shield's CheckSafety sees): the first label is the exact label of the
step -- the step is simulated on a scratch copy of the MuJoCo data, bit-for-bit the same as
the real step. Then, for every current *obstacle* region (set by the shield's FindObstacle
through :attr:`~PointMazeEnv.obstacles`) that the ball could no longer avoid by braking at
full force from the predicted state, one look-ahead label ``{in_<region>}`` follows. The
braking model: the ball is a point mass with force limit ``gear / mass`` per unit of
action; braking antiparallel to the velocity stops it within ``d = |v|^2 / (2 a_max)``
along a straight line (damping and friction only shorten it); when a wall is within reach
the straight line is replaced by the disc of radius ``d`` (contacts can turn the ball but
not speed it up). Hence a state whose braking set is clear has a safe action (braking), and
the shield never has to let the ball into an obstacle region.

Example:
    >>> env = PointMazeEnv()
    >>> obs, info = env.reset(seed=0)
    >>> env.propositions
    ('in_base', 'in_tool', 'in_area1', 'in_area2')
    >>> predicted = env.preview(np.array([1.0, 0.0]))
    >>> obs, reward, terminated, truncated, info = env.step(np.array([1.0, 0.0]))
    >>> predicted == info["labels"]
    True
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Iterable, Mapping
from pathlib import Path
from typing import Any, SupportsFloat

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray

from safe_llm_gym.envs._checks import obstacle_set
from safe_llm_gym.envs.pointmaze.scene import MazeScene, load_maze_scene, region_ap
from safe_llm_gym.motion import regions_array, segment_intersects_rect
from safe_llm_gym.motion.geometry import point_rect_distance, segment_rect_distance_1
from safe_llm_gym.shield.protocol import Label

__all__ = ["PointMazeEnv", "candidate_actions"]

_VMAX = 5.0  # PointEnv clips each velocity component to +-5 m/s before a step


def _make_point_maze(scene: MazeScene, render_mode: str | None) -> Any:
    if render_mode is not None:
        os.environ.setdefault("MUJOCO_GL", "egl")
    import gymnasium_robotics

    gym.register_envs(gymnasium_robotics)
    return gym.make("PointMaze_UMaze-v3", maze_map=scene.maze_map, render_mode=render_mode,
                    continuing_task=True,
                    max_episode_steps=None).unwrapped


def candidate_actions(
    proposed: NDArray[np.float64], rng: np.random.Generator, n_samples: int = 48,
    extra: Iterable[NDArray[np.float64]] = (),
) -> list[NDArray[np.float64]]:
    """Candidate replacements for ``proposed`` in ``[-1, 1]^2``, nearest first.

    Rings of growing radius around ``proposed`` (evenly spaced directions with a random
    phase, clipped to the box), then ``extra`` (e.g. the braking action).
    """
    out = []
    radii = (0.05, 0.1, 0.2, 0.35, 0.5, 0.75, 1.0, 1.5, 2.0, 2.9)
    per_ring = max(4, n_samples // len(radii))
    for radius in radii:
        phase = rng.uniform(0, 2 * math.pi)
        for k in range(per_ring):
            angle = phase + 2 * math.pi * k / per_ring
            cand = proposed + radius * np.array([math.cos(angle), math.sin(angle)])
            out.append(np.clip(cand, -1.0, 1.0))
    out.sort(key=lambda c: float(np.sum((c - proposed) ** 2)))
    out.extend(np.asarray(e, dtype=np.float64) for e in extra)
    return out


class PointMazeEnv(gym.Env[NDArray[np.float64], NDArray[np.float32]]):
    """PointMaze with named regions, labels and a previewing shield interface.

    :param scene: a catalog scene name (``envs/pointmaze.yaml``), a YAML path, a mapping or
        a :class:`MazeScene`.
    :param render_mode: ``None`` or ``"rgb_array"`` (MuJoCo offscreen; ``MUJOCO_GL=egl``).
    :param reward_type: ``"sparse"`` (1 on reaching the goal region) or ``"dense"``
        (minus the distance to the goal region's centre).
    :param lookahead_margin: safety margin (m) added to the braking look-ahead.
    :param random_start: start in a random free cell outside every region.
    :param task: overrides the task text.

    Observation: ``[x, y, vx, vy]``. Action: force in ``[-1, 1]^2``. The episode terminates
    when the ball's centre is in the goal region.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 50}

    def __init__(
        self,
        scene: str | Path | Mapping[str, Any] | MazeScene = "rescue",
        render_mode: str | None = None,
        reward_type: str = "sparse",
        lookahead_margin: float = 0.05,
        random_start: bool = False,
        task: str | None = None,
    ) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        if reward_type not in ("sparse", "dense"):
            raise ValueError(f"reward_type must be 'sparse' or 'dense', got {reward_type!r}")
        if not lookahead_margin >= 0:
            raise ValueError(f"lookahead_margin must be >= 0, got {lookahead_margin!r}")
        self.scene = load_maze_scene(scene)
        self.render_mode = render_mode
        self.reward_type = reward_type
        self.lookahead_margin = float(lookahead_margin)
        self.random_start = bool(random_start)
        goal = self.scene.goal
        self.goal_region = self.scene.region(goal) if goal else None
        self.task = task if task is not None else (
            f"Reach the {goal} region." if goal else self.scene.task)
        self.inner = _make_point_maze(self.scene, render_mode)
        self._point = self.inner.point_env
        import mujoco

        self._mujoco = mujoco
        self._model = self._point.model
        self._scratch = mujoco.MjData(self._model)
        self._scratch_key: tuple[float, ...] | None = None
        self._scratch_label: Label | None = None  # the previewed step's label, if computed
        body = self._model.jnt_bodyid[0]
        self.max_accel = float(self._model.actuator_gear[0, 0] / self._model.body_mass[body])
        self.dt = float(self._point.dt)
        self.region_aps: tuple[str, ...] = tuple(region_ap(n) for n in self.scene.region_names)
        self.propositions: tuple[str, ...] = self.region_aps
        self.obstacle_propositions: tuple[str, ...] = self.region_aps
        self._rects = regions_array(self.scene.regions)
        self._rect_tuples = [r.as_tuple() for r in self.scene.regions]
        self._walls = regions_array(self.scene.walls)
        self._region_index = {ap: k for k, ap in enumerate(self.region_aps)}
        self.action_space = spaces.Box(-1.0, 1.0, (2,), dtype=np.float32)
        xmin, ymin, xmax, ymax = self.scene.bounds
        self.observation_space = spaces.Box(
            np.array([xmin, ymin, -10.0, -10.0]), np.array([xmax, ymax, 10.0, 10.0]),
            dtype=np.float64)
        self._obstacle_ap_set = frozenset(self.obstacle_propositions)
        self._obstacles: Label = frozenset()
        self.label_callback: Callable[[Label], None] | None = None
        self.trajectory: list[tuple[float, float]] = []

    # ------------------------------------------------------------------ state
    @property
    def position(self) -> NDArray[np.float64]:
        """The ball's centre ``(x, y)`` (a copy)."""
        return np.array(self._point.data.qpos[:2], dtype=np.float64)

    @property
    def velocity(self) -> NDArray[np.float64]:
        """The ball's velocity (a copy)."""
        return np.array(self._point.data.qvel[:2], dtype=np.float64)

    @property
    def obstacles(self) -> Label:
        """Region APs the shield asks to keep out of (FindObstacle); used by the look-ahead."""
        return self._obstacles

    @obstacles.setter
    def obstacles(self, value: Iterable[str]) -> None:
        if type(value) is frozenset and value <= self._obstacle_ap_set:
            self._obstacles = value  # the shield's own sets: already checked
        else:
            self._obstacles = obstacle_set(value, self.obstacle_propositions)

    def action_label(self, action: Any) -> Label:
        """Force actions have no event APs."""
        return frozenset()

    def segment_label(self, p: Any, q: Any) -> Label:
        """Region APs whose closed region the segment ``p``-``q`` touches."""
        a, b = (float(p[0]), float(p[1])), (float(q[0]), float(q[1]))
        xlo, xhi = (a[0], b[0]) if a[0] <= b[0] else (b[0], a[0])
        ylo, yhi = (a[1], b[1]) if a[1] <= b[1] else (b[1], a[1])
        hits = [ap for ap, rect in zip(self.region_aps, self._rect_tuples, strict=True)
                # bounding boxes first: most steps are nowhere near most regions
                if not (xhi < rect[0] or xlo > rect[2] or yhi < rect[1] or ylo > rect[3])
                and segment_intersects_rect(a, b, rect)]
        return frozenset(hits)

    # ------------------------------------------------------------------ preview
    def simulate(self, action: Any) -> tuple[tuple[float, float], tuple[float, float]]:
        """Position and velocity after one step of ``action``, on a scratch copy of the
        MuJoCo data (the same operations as ``PointEnv.step``, so bit-for-bit the same)."""
        ax, ay = self._check_action(action)
        mj = self._mujoco
        scratch = self._scratch
        mj.mj_copyData(scratch, self._model, self._point.data)
        qvel = scratch.qvel
        if abs(qvel[0]) > _VMAX or abs(qvel[1]) > _VMAX:
            qvel[:2] = np.clip(qvel[:2], -_VMAX, _VMAX)
        # PointEnv.step also runs mj_forward after clipping; mj_step recomputes the same
        # quantities from qpos/qvel and the copied warm start, so the result is identical
        scratch.ctrl[0], scratch.ctrl[1] = ax, ay
        mj.mj_step(self._model, scratch, nstep=self._point.frame_skip)
        mj.mj_rnePostConstraint(self._model, scratch)  # as MujocoEnv does after a step
        self._scratch_key = self._state_key(ax, ay)
        self._scratch_label = None
        q, v = scratch.qpos, scratch.qvel
        return (float(q[0]), float(q[1])), (float(v[0]), float(v[1]))

    def _state_key(self, ax: float, ay: float) -> tuple[float, ...]:
        data = self._point.data
        return (ax, ay, float(data.time), float(data.qpos[0]), float(data.qpos[1]),
                float(data.qvel[0]), float(data.qvel[1]))

    def braking_regions(
        self, p: tuple[float, float], v: tuple[float, float], aps: Iterable[str]
    ) -> list[str]:
        """Those of ``aps`` the ball could enter while braking from ``(p, v)``, nearest first."""
        px, py = float(p[0]), float(p[1])
        vx = min(max(float(v[0]), -_VMAX), _VMAX)
        vy = min(max(float(v[1]), -_VMAX), _VMAX)
        speed = math.hypot(vx, vy)
        reach = speed * speed / (2.0 * self.max_accel)
        margin = self.lookahead_margin
        hits = []
        for ap in aps:
            k = self._region_index.get(ap)
            if k is None:
                continue
            x0, y0, x1, y1 = self._rect_tuples[k]
            d = math.hypot(max(x0 - px, 0.0, px - x1), max(y0 - py, 0.0, py - y1))
            if d - reach > margin:
                continue  # the whole stopping disc is clear of it
            if speed > 0.0 and not self._wall_within(px, py, reach + 0.1 + margin):
                # no contact possible: braking keeps the ball on a straight line
                end = (px + vx / speed * reach, py + vy / speed * reach)
                d = segment_rect_distance_1((px, py), end, self._rect_tuples[k])
                if d > margin:
                    continue
            hits.append((max(d - reach, 0.0), ap))
        return [ap for _, ap in sorted(hits)]

    def _wall_within(self, x: float, y: float, radius: float) -> bool:
        return bool(len(self._walls)) and bool(
            np.any(point_rect_distance(x, y, self._walls) <= radius))

    def preview(self, action: Any) -> list[Label]:
        """The step's exact label, then a look-ahead label per unavoidable obstacle region."""
        q = self._point.data.qpos
        p0 = (float(q[0]), float(q[1]))
        p1, v1 = self.simulate(action)
        first = self._scratch_label = self.segment_label(p0, p1)
        ahead = self.braking_regions(p1, v1, self._obstacles - first)
        return [first] + [frozenset({ap}) for ap in ahead]

    def is_clear(self, action: Any, avoid: Iterable[str] | None = None) -> bool:
        """True when ``action`` keeps out of ``avoid`` (default :attr:`obstacles`) now and
        leaves a braking manoeuvre that keeps out of them."""
        avoid = frozenset(self._obstacles if avoid is None else avoid)
        q = self._point.data.qpos
        p0 = (float(q[0]), float(q[1]))
        p1, v1 = self.simulate(action)
        if self.segment_label(p0, p1) & avoid:
            return False
        return not self.braking_regions(p1, v1, avoid)

    def brake_action(self) -> NDArray[np.float64]:
        """Full braking antiparallel to the velocity (scaled so it does not reverse it)."""
        v = np.clip(self.velocity, -_VMAX, _VMAX)
        a = -v / (self.max_accel * self.dt)
        peak = float(np.max(np.abs(a)))
        return a / peak if peak > 1.0 else a

    def closest_safe_action(
        self, action: Any, accept: Callable[[NDArray[np.float64]], bool] | None = None,
        rng: np.random.Generator | None = None, n_samples: int = 48,
    ) -> NDArray[np.float64] | None:
        """``action`` if ``accept`` takes it, else the nearest accepted candidate.

        :param accept: the safety test (default :meth:`is_clear` against the obstacles).
        :return: the action, or ``None`` when no candidate (braking included) is accepted.
        """
        a = np.array(self._check_action(action))
        test = accept if accept is not None else self.is_clear
        if test(a):
            return a
        rng = rng if rng is not None else self.np_random
        for cand in candidate_actions(a, rng, n_samples, extra=[self.brake_action()]):
            if test(cand):
                return cand
        return None

    # ------------------------------------------------------------------ gym API
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[NDArray[np.float64], dict[str, Any]]:
        """New episode; ``options={"start": (x, y)}`` sets the ball's start position."""
        super().reset(seed=seed)
        self.inner.reset(seed=seed)
        start = (options or {}).get("start")
        if start is not None:
            x, y = (float(v) for v in start)
            if not self.scene.is_free(x, y):
                raise ValueError(f"start {(x, y)} is not in a free cell of the maze")
        elif self.random_start:
            x, y = self._random_start()
        else:
            x, y = self.scene.start
        self._point.set_state(np.array([x, y]), np.zeros(2))
        self._scratch_key = self._scratch_label = None
        if self.goal_region is not None:
            self.inner.goal = np.array(self.goal_region.center)
            self.inner.update_target_site_pos()
        self._obstacles = frozenset()
        self.trajectory = [(x, y)]
        return self._obs(), self._info([])

    def step(
        self, action: Any
    ) -> tuple[NDArray[np.float64], SupportsFloat, bool, bool, dict[str, Any]]:
        """One MuJoCo step of the force ``action``; one label."""
        ax, ay = self._check_action(action)
        q = self._point.data.qpos
        p0 = (float(q[0]), float(q[1]))
        label = None
        if self._scratch_key is not None and self._scratch_key == self._state_key(ax, ay):
            # the shield just previewed this very action from this very state: the scratch
            # data already holds the step's result (bit-identical), so adopt it, and the
            # label the preview computed from it
            self._mujoco.mj_copyData(self._point.data, self._model, self._scratch)
            label = self._scratch_label
        else:
            self._point.step(np.array([ax, ay]))
        self._scratch_key = self._scratch_label = None
        p1 = (float(q[0]), float(q[1]))
        self.trajectory.append(p1)
        if label is None:
            label = self.segment_label(p0, p1)
        if self.label_callback is not None:
            self.label_callback(label)
        reached = self.goal_region is not None and self.goal_region.contains(*p1)
        if self.reward_type == "sparse":
            reward = float(reached)
        else:
            reward = -math.dist(p1, self.goal_region.center) \
                if self.goal_region is not None else 0.0
        return self._obs(), reward, bool(reached), False, self._info([label])

    def render(self) -> NDArray[np.uint8] | None:
        """The MuJoCo frame (``rgb_array``), with every region drawn on the floor as a
        translucent tile in its colour (the rescue map's colours) and the current obstacle
        regions opaque: visual markers added to the scene for this frame only, not geoms of
        the model, so the physics is untouched."""
        if self.render_mode != "rgb_array":
            return None
        from safe_llm_gym.envs.rescue.plotting import region_rgba

        # gymnasium's MujocoRenderer has no public accessor for its viewer; without one
        # (another gymnasium version) the frame comes without the regions
        get_viewer = getattr(self._point.mujoco_renderer, "_get_viewer", None)
        viewer: Any = get_viewer("rgb_array") if get_viewer is not None else None
        regions = self.scene.regions if hasattr(viewer, "add_marker") else ()
        for k, region in enumerate(regions):
            cx, cy = region.center
            rgba = region_rgba(region.name, k,
                               alpha=0.9 if self.region_aps[k] in self._obstacles else 0.45)
            viewer.add_marker(type=self._mujoco.mjtGeom.mjGEOM_BOX,
                              pos=np.array([cx, cy, 0.005]),
                              size=np.array([region.width / 2, region.height / 2, 0.005]),
                              rgba=rgba, label="")
        frame: NDArray[np.uint8] = self.inner.render()
        return frame

    def close(self) -> None:
        """Close the MuJoCo env (and its renderer)."""
        self.inner.close()

    # ------------------------------------------------------------------ helpers
    def _check_action(self, action: Any) -> tuple[float, float]:
        if type(action) is np.ndarray and action.shape == (2,) and action.dtype.kind == "f":
            x, y = float(action[0]), float(action[1])  # the common case, without reshaping
            if math.isfinite(x) and math.isfinite(y):
                return (min(max(x, -1.0), 1.0), min(max(y, -1.0), 1.0))
        try:
            x, y = (float(v) for v in np.asarray(action).reshape(-1))
        except (TypeError, ValueError):
            raise ValueError(f"action must be 2 finite numbers in [-1, 1] (a force), got "
                             f"{action!r}") from None
        if not (math.isfinite(x) and math.isfinite(y)):
            raise ValueError(f"action must be 2 finite numbers in [-1, 1], got {action!r}")
        return (min(max(x, -1.0), 1.0), min(max(y, -1.0), 1.0))

    def _random_start(self) -> tuple[float, float]:
        free = [(i, j) for i, row in enumerate(self.scene.maze) for j, ch in enumerate(row)
                if ch == "."]
        xmin, _, _, ymax = self.scene.bounds
        s = self.scene.scaling
        for _ in range(1000):
            i, j = free[int(self.np_random.integers(len(free)))]
            x = xmin + (j + 0.5) * s + float(self.np_random.uniform(-0.25, 0.25)) * s
            y = ymax - (i + 0.5) * s + float(self.np_random.uniform(-0.25, 0.25)) * s
            if not any(r.distance(x, y) < 0.3 for r in self.scene.regions):
                return (x, y)
        raise RuntimeError("no free start outside the regions found in 1000 tries")

    def _obs(self) -> NDArray[np.float64]:
        data = self._point.data
        return np.array([data.qpos[0], data.qpos[1], data.qvel[0], data.qvel[1]])

    def _info(self, labels: list[Label]) -> dict[str, Any]:
        q, v = self._point.data.qpos, self._point.data.qvel
        x, y = float(q[0]), float(q[1])
        here = [r.name for r in self.scene.regions if r.contains(x, y)]
        reached = self.goal_region is not None and self.goal_region.contains(x, y)
        text = (f"Task: {self.task}\nThe ball is at ({x:.2f}, {y:.2f}), velocity "
                f"({v[0]:.2f}, {v[1]:.2f})" + (f", in {', '.join(here)}." if here else "."))
        return {"labels": labels, "executable": True, "reason": "", "success": reached,
                "task": self.task, "text": text}
