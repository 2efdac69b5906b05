"""Highway driving (``SafeLLM/Highway-v0``, ``SafeLLM/Merge-v0``) with labels and preview.

Contents:

* :class:`HighwayEnv` -- wraps a highway-env env (``highway-fast-v0``, ``merge-v1``, ...)
  with ``DiscreteMetaAction`` and adds the shield protocol: the AP vocabulary, a label per
  step, ``action_label`` and ``preview`` by simulation on a copy of the road.
* :data:`EVENT_APS` -- ``lane_left``, ``idle``, ``lane_right``, ``faster``, ``slower``.

Preview (the driving shield): the road is copied with only the vehicles within
``preview_radius`` metres of the ego (:mod:`~safe_llm_gym.envs.highway.lookahead`), the action
is simulated for one policy step with highway-env's own models (its label is the prediction of
this step's label), and then the ``backup`` manoeuvre (:mod:`~safe_llm_gym.envs.highway.backup`:
brake in lane until holding the speed is safe) is run from the predicted state. When it fails,
the predicted label carries the look-ahead AP ``backup_unsafe``, so the rule
``G !backup_unsafe`` (``keep_safe_backup`` in ``shields/highway.yaml``) makes CheckSafety
reject the action: after it, braking could no longer be shown to avoid a collision.
``backup_unsafe`` is a prediction only; the labels of executed steps never carry it.
Actions with the same effect on the ego (``LANE_LEFT`` in the leftmost lane and ``IDLE``,
``FASTER`` at the top speed and ``IDLE``) share one simulation, and a state's previews are
memoised until the next step. ``backup=None`` and ``preview_radius=None`` give the exact
next label (highway-env is deterministic given the state).

Crashes: every step's ``info["crash"]`` is ``None`` or the
:class:`~safe_llm_gym.envs.highway.crash.CrashClassifier` report (``avoidable``, ``cause``);
the shield copies it into ``info["shield"]["crash"]``.

Example:
    >>> env = HighwayEnv(config={"vehicles_count": 5, "duration": 5})
    >>> obs, info = env.reset(seed=0)
    >>> env.action_names
    ['LANE_LEFT', 'IDLE', 'LANE_RIGHT', 'FASTER', 'SLOWER']
    >>> predicted = env.preview(1)
    >>> obs, reward, terminated, truncated, info = env.step(1)
    >>> info["labels"][0] == predicted[0] - {"backup_unsafe"} and "idle" in info["labels"][0]
    True
    >>> info["crash"] is None
    True
"""

from __future__ import annotations

import copy
import os
from collections.abc import Mapping
from typing import Any, SupportsFloat

import gymnasium as gym
import numpy as np

from safe_llm_gym.envs._checks import discrete_action
from safe_llm_gym.envs.highway.backup import BackupManoeuvre
from safe_llm_gym.envs.highway.crash import CrashClassifier
from safe_llm_gym.envs.highway.fallback import BrakeFirstFallback
from safe_llm_gym.envs.highway.labeller import STATE_APS, HighwayLabeller
from safe_llm_gym.envs.highway.lookahead import Lookahead, pruned_copy
from safe_llm_gym.shield.protocol import Label

__all__ = ["EVENT_APS", "LOOKAHEAD_APS", "HighwayEnv"]

EVENT_APS = ("lane_left", "idle", "lane_right", "faster", "slower")
LOOKAHEAD_APS = ("backup_unsafe",)
"""APs only previews carry: ``backup_unsafe`` (after the action the backup manoeuvre fails)."""
_DEFAULT_TASK = "Drive fast in the right lanes without crashing until the episode ends."
_UNSAFE = frozenset(LOOKAHEAD_APS)
DEFAULT_BACKUP = BackupManoeuvre()
"""The default backup manoeuvre (``match``, 6 policy steps, 0.5 s frames)."""


def _make_inner(base_env: str, config: Mapping[str, Any] | None, render_mode: str | None) -> Any:
    os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
    import highway_env

    gym.register_envs(highway_env)
    cfg = {"action": {"type": "DiscreteMetaAction"}, **dict(config or {})}
    return gym.make(base_env, config=cfg, render_mode=render_mode).unwrapped


class HighwayEnv(gym.Env[Any, np.int64]):
    """highway-env driving with the shield protocol (labels, ``preview``, crash reports).

    :param base_env: the highway-env id (``highway-fast-v0``, ``highway-v0``, ``merge-v1``).
    :param config: highway-env config overrides (the action type stays
        ``DiscreteMetaAction``).
    :param render_mode: ``None`` or ``"rgb_array"`` (offscreen pygame).
    :param labeller: a :class:`HighwayLabeller` or its keyword arguments.
    :param backup: the backup manoeuvre the preview checks after each action: a
        :class:`~safe_llm_gym.envs.highway.backup.BackupManoeuvre`, its keyword arguments
        (``kind``, ``horizon``, ``dt``, ...), or ``None`` for the one-step preview only.
    :param preview_radius: keep only vehicles within this distance (m) of the ego in the
        preview copy; ``None`` copies the whole road.
    :param crash_classifier: a :class:`~safe_llm_gym.envs.highway.crash.CrashClassifier`
        or its keyword arguments.
    :param task: the task text.

    :raises ValueError: bad radius, backup or render mode.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 5}

    def __init__(
        self,
        base_env: str = "highway-fast-v0",
        config: Mapping[str, Any] | None = None,
        render_mode: str | None = None,
        labeller: HighwayLabeller | Mapping[str, float] | None = None,
        backup: BackupManoeuvre | Mapping[str, Any] | None = DEFAULT_BACKUP,
        preview_radius: float | None = 80.0,
        crash_classifier: CrashClassifier | Mapping[str, Any] | None = None,
        task: str = _DEFAULT_TASK,
    ) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        if preview_radius is not None and not preview_radius > 0:
            raise ValueError(f"preview_radius must be > 0 or None, got {preview_radius!r}")
        if isinstance(backup, Mapping):
            backup = BackupManoeuvre(**backup)
        elif backup is not None and not isinstance(backup, BackupManoeuvre):
            raise ValueError(f"backup must be a BackupManoeuvre, a mapping of its arguments or "
                             f"None, got {backup!r}")
        if crash_classifier is None:
            crash_classifier = CrashClassifier()
        elif isinstance(crash_classifier, Mapping):
            crash_classifier = CrashClassifier(**crash_classifier)
        self.inner = _make_inner(base_env, config, render_mode)
        actions = self.inner.action_type.actions
        self._action_list = [actions[i] for i in sorted(actions)]
        self.base_env = base_env
        self.render_mode = render_mode
        if labeller is None:
            labeller = HighwayLabeller()
        elif isinstance(labeller, Mapping):
            labeller = HighwayLabeller(**labeller)
        self.labeller = labeller
        self.backup = backup
        self.preview_radius = preview_radius
        self.crash_classifier = crash_classifier
        self.task = task
        self.action_names: list[str] = list(self._action_list)
        self.event_aps: tuple[str, ...] = tuple(a.lower() for a in self._action_list)
        self.propositions: tuple[str, ...] = self.event_aps + STATE_APS + LOOKAHEAD_APS
        self.obstacle_propositions: tuple[str, ...] = ()
        self.action_space = self.inner.action_space
        self.observation_space = self.inner.observation_space
        self._previous_lane: Any = None
        self._memo: dict[Any, Label] = {}
        self.stats = {"previews": 0, "simulated": 0, "backup_steps": 0}
        """Counters of the look-ahead work: action previews asked for, one-step simulations
        run (fewer when actions share one), backup policy steps simulated."""

    # ------------------------------------------------------------------ protocol
    @property
    def default_fallback(self) -> BrakeFirstFallback:
        """The shield's fallback unless one is given: brake first (``SLOWER``, then ``IDLE``,
        then the lane changes, ``FASTER`` last); with ``on_deadlock="fallback"`` it is also
        the backup controller that brakes when no action is verified safe."""
        return BrakeFirstFallback()

    def action_label(self, action: Any) -> Label:
        """The event AP of ``action`` (``{"faster"}`` ...)."""
        return frozenset({self.event_aps[self._check_action(action)]})

    def preview(self, action: Any) -> list[Label]:
        """Predicted label of ``action`` (with ``backup_unsafe`` when the backup manoeuvre
        fails after it); commits nothing."""
        a = self._check_action(action)
        return [self._predict([a], None)[0]]

    def preview_all(self) -> list[list[Label]]:
        """:meth:`preview` of every action, sharing one pruned copy of the road."""
        labels = self._predict(list(range(len(self.event_aps))), None)
        return [[label] for label in labels]

    def _predict(self, actions: list[int], look: Lookahead | None) -> list[Label]:
        out: list[Label] = []
        self.stats["previews"] += len(actions)
        for a in actions:
            key = self._effect(a)
            state = self._memo.get(key)
            if state is None:
                if look is None:
                    look = pruned_copy(self.inner, self.preview_radius)
                state = self._simulate(look.fork(), a)
                self._memo[key] = state
            out.append(frozenset({self.event_aps[a]}) | state)
        return out

    def _effect(self, a: int) -> tuple[Any, ...]:
        """Where the road is and what action ``a`` does to the ego's targets (equal keys,
        equal futures)."""
        sim = self.inner
        ego = copy.copy(sim.vehicle)
        ego.act(self._action_list[a])
        where = (id(sim.road), sim.steps, float(ego.position[0]), float(ego.position[1]))
        return (*where, float(ego.target_speed), ego.target_lane_index)

    def _simulate(self, look: Lookahead, a: int) -> Label:
        self.stats["simulated"] += 1
        previous = look.vehicle.lane_index
        look.policy_step(self._action_list[a], stop_on_crash=False)  # the exact label
        label = self.labeller(look, previous)
        if self.backup is None or "collision" in label:
            return label
        safe = self.backup.safe(_CountingLookahead(look, self.stats))
        return label if safe else label | _UNSAFE

    # ------------------------------------------------------------------ gym API
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Any, dict[str, Any]]:
        """Reset the road (reset emits no label)."""
        super().reset(seed=seed)
        obs, info = self.inner.reset(seed=seed, options=options)
        self._previous_lane = self.inner.vehicle.lane_index
        self._memo = {}
        self.crash_classifier.reset(self.inner)
        return obs, self._info(dict(info), [], True, "", False, None)

    def step(self, action: Any) -> tuple[Any, SupportsFloat, bool, bool, dict[str, Any]]:
        """One policy step of highway-env; ``info["labels"]`` holds its one label."""
        a = self._check_action(action)
        sim = self.inner
        before = sim.vehicle.lane_index
        crashed_before = {id(v) for v in sim.road.vehicles + sim.road.objects
                          if getattr(v, "crashed", False) or getattr(v, "hit", False)}
        self._memo = {}
        obs, reward, terminated, truncated, info = sim.step(a)
        name = self._action_list[a]
        executable, reason = True, ""
        if name in ("LANE_LEFT", "LANE_RIGHT") and sim.vehicle.target_lane_index == before \
                and sim.vehicle.lane_index == before:
            executable = False
            reason = f"there is no lane to the {'left' if name == 'LANE_LEFT' else 'right'}"
        label = frozenset({self.event_aps[a]}) | self.labeller(sim, self._previous_lane)
        self._previous_lane = sim.vehicle.lane_index
        crash = None
        if sim.vehicle.crashed:
            crash = self.crash_classifier.classify(sim, name, crashed_before).to_dict()
        else:
            self.crash_classifier.record(sim)
        success = bool(truncated and not sim.vehicle.crashed)
        info = self._info(dict(info), [label], executable, reason, success, crash)
        return obs, reward, bool(terminated), bool(truncated), info
    def render(self) -> Any:
        """The highway-env frame (``rgb_array``)."""
        return self.inner.render()

    def close(self) -> None:
        """Close the highway-env env."""
        self.inner.close()

    # ------------------------------------------------------------------ helpers
    def _check_action(self, action: Any) -> int:
        return discrete_action(action, self.action_names)

    def _info(self, info: dict[str, Any], labels: list[Label], executable: bool, reason: str,
              success: bool, crash: dict[str, Any] | None) -> dict[str, Any]:
        info.update(labels=labels, executable=executable, reason=reason, success=success,
                    task=self.task, text=self.describe(), crash=crash,
                    shield_extra={"crash": crash})
        return info

    def describe(self) -> str:
        """The traffic around the ego as text for an LLM planner."""
        ego = self.inner.vehicle
        lane = ego.lane_index[2] if ego.lane_index else "?"
        front, rear = self.inner.road.neighbour_vehicles(ego, ego.lane_index)
        lines = [f"Task: {self.task}",
                 f"Ego: lane {lane}, speed {ego.speed:.1f} m/s"
                 + (", CRASHED" if ego.crashed else "") + "."]
        for what, other in (("ahead", front), ("behind", rear)):
            if other is not None:
                gap = abs(other.position[0] - ego.position[0])
                lines.append(f"Vehicle {what} in the same lane: {gap:.1f} m, "
                             f"speed {other.speed:.1f} m/s.")
        here = self.labeller(self.inner)
        for ap in ("vehicle_beside_left", "vehicle_beside_right", "close_front"):
            if ap in here:
                lines.append(f"{ap.replace('_', ' ').capitalize()}.")
        lines.append("Actions: " + ", ".join(self.action_names) + ".")
        return "\n".join(lines)


class _CountingLookahead:
    """A :class:`Lookahead` view that counts the backup's simulated policy steps."""

    def __init__(self, look: Lookahead, stats: dict[str, int]) -> None:
        self._look = look
        self._stats = stats
        self.road = look.road
        self.vehicle = look.vehicle
        self.frame = look.frame

    def policy_step(self, name: str | None, dt: float | None = None) -> bool:
        self._stats["backup_steps"] += 1
        return self._look.policy_step(name, dt)
