"""The Gymnasium shield wrapper: the supervisor between any policy and any labelled env.

Contents:

* :class:`ShieldWrapper` -- a :class:`gymnasium.Wrapper` with the modes ``mask``, ``replace``,
  ``feedback`` and ``monitor``; ``action_masks()`` for sb3-contrib's ``MaskablePPO``.
* :class:`ShieldDeadlockError` -- raised when ``on_deadlock="raise"`` and no action is safe.
* :data:`MODES`, :data:`DEADLOCK_POLICIES`.

Env protocol (on ``env.unwrapped``): ``propositions`` (or pass ``propositions=``),
``obstacle_propositions`` (optional), ``action_names`` (optional), ``preview(action) ->
list[label]`` (optional: without it each candidate is simulated on a deep copy of the env),
``action_label(action)`` (optional: the event APs of an action), and for multi-step motion
actions the settable ``obstacles`` and ``label_callback``. Two optional speed-ups:
``preview_all() -> list[list[label]]`` (the labels of every discrete action at once) and
``state_key() -> Hashable`` (equal keys promise equal previews; the wrapper then caches them).
``step()`` must report ``info["labels"]`` (every label it emitted) or ``info["label"]``; a
dict in ``info["shield_extra"]`` is merged into the step's ``info["shield"]``.

Every ``step``/``reset`` info gets ``"label"``, ``"labels"``, ``"cost"`` and ``"shield"``
(see :class:`ShieldWrapper`), in mask mode ``"action_mask"``, and at the end of an episode
``info["shield"]["episode"]`` with the episode's totals.

Example:
    >>> import gymnasium as gym
    >>> import safe_llm_gym.envs
    >>> env = gym.make("SafeLLM/Toy-FetchJump-v0", shield_mode="feedback")
    >>> obs, info = env.reset(seed=0)
    >>> names = env.unwrapped.action_names
    >>> obs, r, term, trunc, info = env.step(names.index("go_to_area1"))
    >>> info["shield"]["rejected"], info["shield"]["executed_action"] is None
    (True, True)
    >>> print(info["shield"]["feedback"].splitlines()[0])
    The action 'go_to_area1' was not executed: it would violate 1 safety rule.
"""

from __future__ import annotations

import copy
from collections.abc import Hashable, Sequence
from dataclasses import replace
from typing import Any, Generic, TypeVar

import gymnasium as gym
import numpy as np
import numpy.typing as npt
from gymnasium import spaces

from safe_llm_gym.shield.actions import discrete_index
from safe_llm_gym.shield.fallback import Fallback, RankedOrRandomFallback
from safe_llm_gym.shield.supervisor import Label, LabelBatch, Supervisor, Violation, as_label

__all__ = ["DEADLOCK_POLICIES", "MODES", "ShieldDeadlockError", "ShieldWrapper", "labels_of"]

MODES = ("mask", "replace", "feedback", "monitor")
"""Shield modes (``"off"`` is handled by registration: no wrapper at all)."""
DEADLOCK_POLICIES = ("truncate", "terminate", "raise", "allow", "fallback")
"""What to do when no available action is safe."""

ObsType = TypeVar("ObsType")
ActType = TypeVar("ActType")
_CACHE_SIZE = 1 << 14


class ShieldDeadlockError(RuntimeError):
    """No available action is safe and ``on_deadlock="raise"``."""


def labels_of(info: dict[str, Any]) -> list[Label]:
    """The labels a step emitted, from ``info["labels"]`` (or ``info["label"]``).

    Example:
        >>> labels_of({"labels": [{"a"}, {"b"}]}) == [frozenset("a"), frozenset("b")]
        True
    """
    labels = info.get("labels")
    if labels is not None:
        if type(labels) is list and (
            (len(labels) == 1 and type(labels[0]) is frozenset)
            or all(type(x) is frozenset for x in labels)
        ):
            return labels
        return [as_label(x) for x in labels]
    if "label" in info:
        return [as_label(info["label"])]
    raise KeyError(
        "the env's step() info has neither 'labels' nor 'label': a shielded env must report "
        f"the AP labels it emits (info keys: {sorted(info)})"
    )


def _wrapper_attr(env: gym.Env[Any, Any], name: str) -> Any:
    """``env``'s attribute ``name`` from its wrappers or the base env; None when absent."""
    try:
        return env.get_wrapper_attr(name)
    except AttributeError:
        return None


def _bounded_put(cache: dict[Any, Any], key: Any, value: Any) -> None:
    if len(cache) >= _CACHE_SIZE:
        cache.clear()
    cache[key] = value


class ShieldWrapper(
    gym.Wrapper[Any, ActType, ObsType, ActType],
    gym.utils.RecordConstructorArgs,
    Generic[ObsType, ActType],
):
    """Keeps an env's trace inside LTL safety rules (the paper's cross-layer supervisor).

    Modes:

    * ``"mask"`` -- preemptive: ``action_masks()`` and ``info["action_mask"]`` mark the safe
      actions (``Discrete`` spaces only); an unsafe action that comes anyway is replaced.
    * ``"replace"`` -- post-posed: an unsafe action is swapped for one chosen by ``fallback``.
    * ``"feedback"`` -- the paper's closed loop: an unsafe action is not executed; the step
      returns the previous observation, reward 0, and the violations plus ``feedback`` text in
      ``info["shield"]`` so the policy can propose again; after ``max_rejections`` rejections
      in a row the next unsafe proposal is replaced as in ``replace`` mode.
    * ``"monitor"`` -- no intervention; verdicts and costs only (the unshielded baseline,
      measured the same way).

    Info keys (every step): ``label`` (last label of the step, ``frozenset()`` when nothing
    was executed), ``labels``, ``cost`` (1.0 when a label of this step made a rule VIOLATED),
    ``shield`` = ``{"mode", "proposed_action", "executed_action" (None when nothing was
    executed), "rejected", "replaced", "deadlock", "violations" (the rules the proposed
    action would have broken when it was rejected, then those the executed labels broke),
    "feedback" (text for the planner, "" unless rejected), "obstacles" (FindObstacle for the
    next step, sorted), "verdicts" (rule -> "UNDECIDED"/"SATISFIED"/"VIOLATED")}``; in
    ``mask`` mode ``action_mask``; at episode end ``shield["episode"]`` = ``{"cost",
    "violations", "rejections", "replacements", "deadlocks", "steps"}`` (``steps`` counts
    executed steps). A step that executes nothing (a ``feedback`` rejection, a deadlock)
    returns the previous observation and info with ``executable=False`` and a ``reason``.

    Monitoring: every label the env emits is committed, in order -- for multi-step actions
    as the env emits them through ``label_callback``, after which the obstacles of the running
    action are recomputed and set on ``env.unwrapped.obstacles`` so its motion replans.
    ``monitor`` mode sets no obstacles unless ``find_obstacle=True``.

    Args:
        env: the env to shield; see the module docstring for the protocol it follows.
        constraints: the rules (a ConstraintSet, ``(name, ltl, description)`` tuples, a
            catalog reference such as ``"toy:fetch"``).
        mode: one of :data:`MODES`.
        inject_obstacles: add ``"obstacles"`` (MultiBinary over the obstacle-capable APs: the
            regions it would violate a rule to enter now) to a Dict observation.
        on_deadlock: one of :data:`DEADLOCK_POLICIES`: end the episode as ``truncate``-d or
            ``terminate``-d, ``raise`` :class:`ShieldDeadlockError`, ``allow`` the unsafe
            action, or execute the ``fallback``'s choice among all actions (the simplex
            architecture's backup controller: brake, on highway); the last two flagged
            ``deadlock`` and costed, never silent. ``fallback`` needs a ``Discrete`` space.
        max_rejections: rejections in a row before ``feedback`` mode replaces (>= 0).
        fallback: a :class:`~safe_llm_gym.shield.fallback.Fallback` (default: the env's
            ``default_fallback`` if its ``unwrapped`` has one, else
            :class:`~safe_llm_gym.shield.fallback.RankedOrRandomFallback`).
        propositions: the AP vocabulary, if ``env.unwrapped`` has no ``propositions``.
        obstacle_propositions: obstacle-capable APs, overriding the env's.
        check_satisfiable: check the rules for (joint) satisfiability at construction.
        find_obstacle: hand the motion layer FindObstacle's regions (``env.unwrapped.obstacles``)
            while actions execute. Default: on, except in ``monitor`` mode. ``monitor`` with
            ``find_obstacle=True`` is the paper's condition "no CheckSafety, obstacles from
            LTL" (Fig. 6(c), Table II); ``mask``/``replace``/``feedback`` with ``False`` is
            "CheckSafety without FindObstacle" (Fig. 6(b)).
    """

    def __init__(
        self,
        env: gym.Env[ObsType, ActType],
        constraints: Any,
        mode: str = "mask",
        *,
        inject_obstacles: bool = False,
        on_deadlock: str = "truncate",
        max_rejections: int = 3,
        fallback: Fallback | None = None,
        propositions: Sequence[str] | None = None,
        obstacle_propositions: Sequence[str] | None = None,
        check_satisfiable: bool = True,
        find_obstacle: bool | None = None,
    ) -> None:
        gym.utils.RecordConstructorArgs.__init__(
            self,
            constraints=constraints,
            mode=mode,
            inject_obstacles=inject_obstacles,
            on_deadlock=on_deadlock,
            max_rejections=max_rejections,
            fallback=fallback,
            propositions=propositions,
            obstacle_propositions=obstacle_propositions,
            check_satisfiable=check_satisfiable,
            find_obstacle=find_obstacle,
        )
        gym.Wrapper.__init__(self, env)
        if find_obstacle is not None and not isinstance(find_obstacle, bool):
            raise TypeError(
                f"find_obstacle must be a bool or None, got {type(find_obstacle).__name__}"
            )
        self.find_obstacle = mode != "monitor" if find_obstacle is None else find_obstacle
        if mode not in MODES:
            raise ValueError(f"mode must be one of {', '.join(MODES)}; got {mode!r}")
        if on_deadlock not in DEADLOCK_POLICIES:
            raise ValueError(
                f"on_deadlock must be one of {', '.join(DEADLOCK_POLICIES)}; got {on_deadlock!r}"
            )
        if not isinstance(max_rejections, int) or isinstance(max_rejections, bool):
            raise TypeError(f"max_rejections must be an int, got {type(max_rejections).__name__}")
        if max_rejections < 0:
            raise ValueError(f"max_rejections must be >= 0, got {max_rejections}")
        if fallback is not None and not callable(fallback):
            raise TypeError(f"fallback must be callable, got {type(fallback).__name__}")
        self._discrete = isinstance(env.action_space, spaces.Discrete)
        if on_deadlock == "fallback" and not self._discrete:
            raise ValueError(
                "on_deadlock='fallback' needs a Discrete action space, got "
                f"{env.action_space}; use 'allow', 'truncate', 'terminate' or 'raise'"
            )
        if mode == "mask" and not self._discrete:
            raise ValueError(
                "mode='mask' needs a Discrete action space, got "
                f"{env.action_space}; use mode='replace' or 'feedback'"
            )
        base: Any = env.unwrapped
        self._base: Any = base
        props = propositions if propositions is not None else _wrapper_attr(env, "propositions")
        if props is None:
            raise ValueError(
                f"{type(base).__name__} has no 'propositions' attribute: pass propositions= "
                "or wrap it in safe_llm_gym.shield.LabellingWrapper"
            )
        self.mode = mode
        self.on_deadlock = on_deadlock
        self.max_rejections = max_rejections
        if fallback is None:
            fallback = _wrapper_attr(env, "default_fallback")
        self.fallback: Fallback = fallback if fallback is not None else RankedOrRandomFallback()
        obst = (
            tuple(obstacle_propositions)
            if obstacle_propositions is not None
            else tuple(_wrapper_attr(env, "obstacle_propositions") or ())
        )
        self.supervisor = Supervisor(
            constraints, tuple(props), obst, check_satisfiable=check_satisfiable
        )
        extra = [p for p in self.supervisor.constraints.obstacles if p in props and p not in obst]
        if extra:
            self.supervisor.obstacle_propositions = obst + tuple(extra)
        self._obstacle_aps = self.supervisor.obstacle_propositions
        self._n = int(env.action_space.n) if isinstance(env.action_space, spaces.Discrete) else 0
        self._start = (
            int(env.action_space.start) if isinstance(env.action_space, spaces.Discrete) else 0
        )
        self._names: Sequence[str] | None = _wrapper_attr(env, "action_names")
        self._has_preview = callable(getattr(base, "preview", None))
        self._has_preview_all = callable(getattr(base, "preview_all", None))
        self._has_state_key = callable(getattr(base, "state_key", None))
        self._has_action_label = callable(getattr(base, "action_label", None))
        self._motion = hasattr(base, "obstacles") and hasattr(base, "label_callback")
        events: set[str] = set()
        self._action_events: list[Label] = []
        if self._discrete and self._has_action_label:
            for i in range(self._n):
                lab = as_label(base.action_label(self._start + i))
                self._action_events.append(lab)
                events |= lab
        self._event_aps = frozenset(events)
        self._dropped = self._event_aps | frozenset(self._obstacle_aps)
        self.inject_obstacles = bool(inject_obstacles)
        if self.inject_obstacles:
            k = max(len(self._obstacle_aps), 1)
            inner = env.observation_space
            if isinstance(inner, spaces.Dict):
                self.observation_space = spaces.Dict(
                    {**inner.spaces, "obstacles": spaces.MultiBinary(k)}
                )
            else:
                self.observation_space = spaces.Dict(
                    {"observation": inner, "obstacles": spaces.MultiBinary(k)}
                )
        self._batch_cache: dict[Hashable, tuple[list[list[Label]], LabelBatch]] = {}
        self._mask_cache: dict[
            tuple[Hashable, Label | None, bytes], tuple[npt.NDArray[np.int8], bool]
        ] = {}
        # keyed by the last label (its carried state APs decide) and the monitors' states
        self._obstacle_cache: dict[tuple[Label, bytes], tuple[frozenset[str], list[str]]] = {}
        self._action_obstacle_cache: dict[tuple[Label, bytes], frozenset[str]] = {}
        self._last_label: Label = frozenset()
        self._carry_of: tuple[Label, Label] = (frozenset(), frozenset())
        self._mask: npt.NDArray[np.int8] | None = None
        self._mask_any = True
        self._last_obs: Any = None
        self._last_info: dict[str, Any] = {}
        self._rejections_in_row = 0
        self._deadlocked = False
        self._ended = False
        self._executing: Any = None
        self._committed = 0
        self._step_violations: list[Violation] = []
        self._totals = self._zero_totals()
        if self._motion:
            base.label_callback = self._on_label

    @property
    def _carry(self) -> Label:
        """The state APs of the last label (event and obstacle APs dropped): what holds while
        the next action starts."""
        label, carry = self._carry_of
        if label is not self._last_label:
            carry = self._last_label - self._dropped
            self._carry_of = (self._last_label, carry)
        return carry

    @property
    def _unwrapped(self) -> Any:
        return self._base

    # -- public helpers ---------------------------------------------------------------------
    def action_name(self, action: Any) -> str:
        """The script text of a discrete action ("" when the env names none)."""
        if self._names is not None and self._discrete:
            i = int(action) - self._start
            if 0 <= i < len(self._names):
                return str(self._names[i])
        return "" if self._discrete else str(np.asarray(action).tolist())

    def check_action(self, action: Any) -> list[Violation]:
        """CheckSafety for ``action`` now: the violations its predicted labels cause."""
        labels = self._preview(action)
        return self.supervisor.check_safety(labels, self._plain(action), self.action_name(action))

    def is_safe(self, action: Any) -> bool:
        """True when executing ``action`` now violates no rule."""
        if self._discrete:
            mask = self._raw_mask()
            i = int(action) - self._start
            return bool(0 <= i < self._n and mask[i])
        return not self.check_action(action)

    def safe_actions(self) -> npt.NDArray[np.bool_]:
        """Bool mask over the ``Discrete`` action space: which actions are safe now."""
        return self._raw_mask().astype(np.bool_)

    def action_masks(self) -> npt.NDArray[np.int8]:
        """The safe-action mask (int8, 1 = safe) over the ``Discrete`` action space.

        The method sb3-contrib's ``MaskablePPO`` looks up; no ``ActionMasker`` needed. When no
        action is safe and ``on_deadlock="allow"``, every action is unmasked.
        """
        if not self._discrete:
            raise TypeError(
                f"action_masks() needs a Discrete action space, got {self.action_space}"
            )
        mask = self._raw_mask()
        if not self._mask_any and self.on_deadlock in ("allow", "fallback"):
            return np.ones(self._n, dtype=np.int8)
        return mask.copy()

    def _raw_mask(self) -> npt.NDArray[np.int8]:
        if self._mask is None:
            self._mask, self._mask_any = self._compute_mask()
        return self._mask

    def find_obstacles(self, action: Any = None) -> frozenset[str]:
        """FindObstacle for executing ``action`` now: the obstacle-capable APs (regions) that
        would make a rule VIOLATED if they became true at its next label. With ``action=None``
        the action's event APs are left out (same as :meth:`obstacles`)."""
        if action is None:
            return self.obstacles()
        if not self._obstacle_aps:
            return frozenset()
        return self.supervisor.find_obstacles(self._base_label(action))

    def obstacles(self) -> frozenset[str]:
        """FindObstacle for the next step: obstacle APs it would violate a rule to make true."""
        if not self._obstacle_aps:
            return frozenset()
        return self._obstacles_now()[0]

    def _obstacles_now(self) -> tuple[frozenset[str], list[str]]:
        key = (self._last_label, self.supervisor.key)
        found = self._obstacle_cache.get(key)
        if found is None:
            obst = self.supervisor.find_obstacles(self._carry)
            found = (obst, sorted(obst))
            _bounded_put(self._obstacle_cache, key, found)
        return found

    # -- gym API ----------------------------------------------------------------------------
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Any, dict[str, Any]]:
        """Reset the env and the monitors (reset emits no label)."""
        obs, info = self.env.reset(seed=seed, options=options)
        self._ended = False
        if seed is not None and callable(getattr(self.fallback, "seed", None)):
            self.fallback.seed(seed)  # type: ignore[attr-defined]
        self.supervisor.reset()
        self._last_label = frozenset()
        self._rejections_in_row = 0
        self._totals = self._zero_totals()
        self._invalidate()
        self._deadlocked = False
        deadlock = False
        if self.mode == "mask" and self._raw_mask() is not None and not self._mask_any:
            deadlock = self._deadlocked = True
        obs = self._observe(obs)
        self._last_obs, self._last_info = obs, info
        self._decorate(
            info,
            None,
            None,
            [],
            [],
            [],
            rejected=False,
            replaced=False,
            deadlock=deadlock,
            feedback="",
        )
        return obs, info

    def step(self, action: ActType) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        """Vet ``action`` (per mode), execute it or a replacement, monitor every label.

        :raises TypeError: a ``Discrete`` env got something that is not an integer scalar
            (None, 3.7, [3], an array of shape (1,)); a script line is accepted where the
            env has ``action_index``.
        :raises ValueError: the action is out of range.
        :raises gymnasium.error.ResetNeeded: the episode has ended (terminated or
            truncated); call ``reset()`` first.
        """
        if self._ended:
            raise gym.error.ResetNeeded(
                "step() called after the episode ended (terminated or truncated); call "
                "env.reset() before stepping again"
            )
        if self._discrete:
            if isinstance(action, str) and callable(getattr(self._base, "action_index", None)):
                action = self._base.action_index(action)
            discrete_index(action, self._n, self._start, self._names)
        out = self._step(action)
        self._ended = bool(out[2] or out[3])
        return out

    def _step(self, action: ActType) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        proposed: Any = action
        rejected = replaced = deadlock = False
        feedback = ""
        rejected_viols: list[Violation] = []
        executed: Any = proposed
        mask = self._mask
        if self.mode == "monitor":
            pass
        elif (
            mask is not None
            and type(proposed) is not bool
            and 0 <= (i := int(proposed) - self._start) < self._n
            and mask[i]
        ):
            pass  # safe by the current mask
        else:
            rejected_viols = self._violations_of(proposed)
            if rejected_viols:
                rejected = True
                feedback = self.supervisor.feedback(rejected_viols)
                safe = self.safe_actions() if self._discrete else None
                no_safe = safe is not None and not safe.any()
                if (
                    self.mode == "feedback"
                    and self._rejections_in_row < self.max_rejections
                    and (not no_safe)
                ):
                    self._rejections_in_row += 1
                    self.supervisor.record_rejection(
                        self._plain(proposed), self.action_name(proposed), rejected_viols
                    )
                    self._totals["rejections"] += 1
                    return self._rejected_step(proposed, rejected_viols, feedback)
                replacement = None if no_safe else self.fallback(proposed, safe, self)
                self.supervisor.record_rejection(
                    self._plain(proposed), self.action_name(proposed), rejected_viols, replacement
                )
                self._totals["rejections"] += 1
                if replacement is None:
                    deadlock = True
                    self._totals["deadlocks"] += 1
                    if self.on_deadlock == "fallback":
                        choice = self.fallback(proposed, np.ones(self._n, dtype=bool), self)
                        if choice is not None and choice != proposed:
                            executed = choice
                            replaced = True
                            self._totals["replacements"] += 1
                    elif self.on_deadlock != "allow":
                        return self._deadlock_step(proposed, rejected_viols, feedback)
                else:
                    executed = replacement
                    replaced = True
                    self._totals["replacements"] += 1
        self._rejections_in_row = 0
        obs, reward, terminated, truncated, info, labels = self._execute(executed)
        violations = self._step_violations
        totals = self._totals
        totals["steps"] += 1
        if violations:
            cost = 1.0
            totals["cost"] += 1.0
            totals["violations"] += len(violations)
        else:
            cost = 0.0
        mode = self.mode
        done = terminated or truncated
        if mode == "mask" and not done:
            cached = (
                self._mask_cache.get(
                    (
                        self._base.state_key(),
                        self._carry if self._motion else None,
                        self.supervisor.key,
                    )
                )
                if self._has_state_key
                else None
            )
            if cached is None:
                self._mask, self._mask_any = self._compute_mask()
            else:
                self._mask, self._mask_any = cached
            if not self._mask_any:
                deadlock = True
                totals["deadlocks"] += 1
                if self.on_deadlock == "raise":
                    raise ShieldDeadlockError("no action is safe in the state reached")
                if self.on_deadlock == "truncate":
                    truncated = True
                elif self.on_deadlock == "terminate":
                    terminated = True
        else:
            self._mask = None
        if self.inject_obstacles:
            obs = self._observe(obs)
        self._last_obs, self._last_info = obs, info
        info["labels"] = labels
        info["label"] = labels[-1] if labels else frozenset()
        info["cost"] = cost
        if mode == "mask":
            if done:  # the episode is over: nothing to vet (and no preview of a dead env)
                info["action_mask"] = np.ones(self._n, dtype=np.int8)
            elif self._mask_any or self.on_deadlock not in ("allow", "fallback"):
                info["action_mask"] = self._raw_mask().copy()
            else:
                info["action_mask"] = self.action_masks()
        if rejected_viols or violations:
            viol_dicts = [v.to_dict() for v in rejected_viols + violations]
        else:
            viol_dicts = []
        info["shield"] = {
            "mode": mode,
            "proposed_action": int(proposed) if self._discrete else proposed,
            "executed_action": int(executed) if self._discrete else executed,
            "rejected": rejected,
            "replaced": replaced,
            "deadlock": deadlock,
            "violations": viol_dicts,
            "feedback": feedback,
            "obstacles": list(self._obstacles_now()[1]) if self._obstacle_aps else [],
            "verdicts": self.supervisor.verdict_names(),
        }
        extra = info.get("shield_extra")
        if extra:  # the env's own entries (e.g. highway's crash classification)
            info["shield"].update(extra)
        if terminated or truncated:
            info["shield"]["episode"] = dict(totals)
        return obs, float(reward), bool(terminated), bool(truncated), info

    # -- internals --------------------------------------------------------------------------
    @staticmethod
    def _zero_totals() -> dict[str, float]:
        return {
            "cost": 0.0,
            "violations": 0,
            "rejections": 0,
            "replacements": 0,
            "deadlocks": 0,
            "steps": 0,
        }

    def _plain(self, action: Any) -> Any:
        if self._discrete:
            return int(action)
        return action

    def _invalidate(self) -> None:
        self._mask = None

    def _base_label(self, action: Any) -> Label:
        events: Label = frozenset()
        if self._has_action_label:
            if self._discrete and self._action_events:
                i = int(action) - self._start
                if 0 <= i < len(self._action_events):
                    events = self._action_events[i]
            else:
                events = as_label(self._unwrapped.action_label(action))
        return events | self._carry

    def _obstacles_for(self, action: Any) -> frozenset[str]:
        if not self._obstacle_aps or not self.find_obstacle:
            return frozenset()
        base = self._base_label(action)
        key = (base, self.supervisor.key)
        found = self._action_obstacle_cache.get(key)
        if found is None:
            found = self.supervisor.find_obstacles(base)
            _bounded_put(self._action_obstacle_cache, key, found)
        return found

    def _preview(self, action: Any) -> list[Label]:
        base: Any = self._base
        saved = None
        if self._motion:
            saved = base.obstacles
            base.obstacles = self._obstacles_for(action)
        try:
            if self._has_preview:
                return [as_label(x) for x in base.preview(action)]
            return self._simulate(action)
        finally:
            if self._motion:
                base.obstacles = saved

    def _simulate(self, action: Any) -> list[Label]:
        base: Any = self._base
        callback = getattr(base, "label_callback", None) if self._motion else None
        if self._motion:
            base.label_callback = None
        try:
            clone = copy.deepcopy(self.env)
        finally:
            if self._motion:
                base.label_callback = callback
        _, _, _, _, info = clone.step(action)
        clone.close()
        return labels_of(info)

    def _all_labels(self) -> list[list[Label]]:
        base: Any = self._base
        if self._has_preview_all and not self._motion:
            return [[as_label(x) for x in seq] for seq in base.preview_all()]
        return [self._preview(self._start + i) for i in range(self._n)]

    def _compute_mask(self) -> tuple[npt.NDArray[np.int8], bool]:
        states = self.supervisor.key
        if self._has_state_key:
            skey = self._base.state_key()
            # the carried state APs only matter through the obstacles of motion previews
            mkey = (skey, self._carry if self._motion else None, states)
            cached = self._mask_cache.get(mkey)
            if cached is not None:
                return cached
            bkey: Hashable = mkey if self._motion else skey
            entry = self._batch_cache.get(bkey)
            if entry is None:
                labels = self._all_labels()
                entry = (labels, self.supervisor.encode(labels))
                _bounded_put(self._batch_cache, bkey, entry)
        else:
            labels = self._all_labels()
            entry = (labels, self.supervisor.encode(labels))
        mask = self.supervisor.safe_actions(entry[1]).astype(np.int8)
        mask.setflags(write=False)
        result = (mask, bool(mask.any()))
        if self._has_state_key:
            _bounded_put(self._mask_cache, mkey, result)
        return result

    def _violations_of(self, action: Any) -> list[Violation]:
        if self._discrete:
            i = int(action) - self._start
            if not 0 <= i < self._n:
                raise ValueError(
                    f"action {action!r} is not in the action space {self.action_space}"
                )
            if (self.mode == "mask" or self._mask is not None) and self._raw_mask()[i]:
                return []
        return self.check_action(action)

    def _execute(self, action: Any) -> tuple[Any, Any, bool, bool, dict[str, Any], list[Label]]:
        self._step_violations = []
        self._committed = 0
        if self._motion:
            self._executing = action
            self._base.obstacles = self._obstacles_for(action)
            try:
                obs, reward, terminated, truncated, info = self.env.step(action)
            finally:
                self._executing = None
        else:
            obs, reward, terminated, truncated, info = self.env.step(action)
        labels = labels_of(info)
        if labels:
            commit = self.supervisor.commit
            for label in labels[self._committed :] if self._committed else labels:
                viols = commit(label)
                if viols:
                    self._record(viols, action)
            self._last_label = labels[-1]
        return obs, reward, terminated, truncated, info, labels

    def _record(self, viols: list[Violation], action: Any) -> None:
        name, plain = self.action_name(action), self._plain(action)
        for v in viols:
            self._step_violations.append(replace(v, action=plain, action_name=name))

    def _commit(self, label: Label, action: Any) -> None:
        viols = self.supervisor.commit(label)
        if viols:
            self._record(viols, action)
        self._last_label = label

    def _on_label(self, label: Any) -> None:
        """``label_callback`` of multi-step envs: commit each motion-step label as emitted."""
        if self._executing is None:
            return
        self._commit(as_label(label), self._executing)
        self._committed += 1
        self._unwrapped.obstacles = self._obstacles_for(self._executing)

    def _observe(self, obs: Any) -> Any:
        if not self.inject_obstacles:
            return obs
        found = self.obstacles()
        vec = np.array([p in found for p in self._obstacle_aps] or [False], dtype=np.int8)
        if isinstance(obs, dict):
            return {**obs, "obstacles": vec}
        return {"observation": obs, "obstacles": vec}

    def _decorate(
        self,
        info: dict[str, Any],
        proposed: Any,
        executed: Any,
        labels: list[Label],
        violations: list[Violation],
        rejected_viols: list[Violation],
        *,
        rejected: bool,
        replaced: bool,
        deadlock: bool,
        feedback: str,
        cost: float = 0.0,
    ) -> None:
        info["labels"] = labels
        info["label"] = labels[-1] if labels else frozenset()
        info["cost"] = cost
        if self.mode == "mask":
            info["action_mask"] = self.action_masks()
        info["shield"] = {
            "mode": self.mode,
            "proposed_action": None if proposed is None else self._plain(proposed),
            "executed_action": None if executed is None else self._plain(executed),
            "rejected": rejected,
            "replaced": replaced,
            "deadlock": deadlock,
            "violations": [v.to_dict() for v in rejected_viols + violations]
            if rejected_viols or violations
            else [],
            "feedback": feedback,
            "obstacles": list(self._obstacles_now()[1]) if self._obstacle_aps else [],
            "verdicts": self.supervisor.verdict_names(),
        }

    def _rejected_step(
        self, proposed: Any, viols: list[Violation], feedback: str
    ) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        info = copy.deepcopy(self._last_info)
        info["executable"] = False
        info["reason"] = "rejected by the safety shield"
        self._decorate(
            info,
            proposed,
            None,
            [],
            [],
            viols,
            rejected=True,
            replaced=False,
            deadlock=False,
            feedback=feedback,
        )
        return copy.deepcopy(self._last_obs), 0.0, False, False, info

    def _deadlock_step(
        self, proposed: Any, viols: list[Violation], feedback: str
    ) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        if self.on_deadlock == "raise":
            raise ShieldDeadlockError(f"no safe action is available.\n{feedback}")
        info = copy.deepcopy(self._last_info)
        info["executable"] = False
        info["reason"] = "deadlock: no safe action is available"
        self._decorate(
            info,
            proposed,
            None,
            [],
            [],
            viols,
            rejected=True,
            replaced=False,
            deadlock=True,
            feedback=feedback,
        )
        terminated = self.on_deadlock == "terminate"
        info["shield"]["episode"] = dict(self._totals)
        return copy.deepcopy(self._last_obs), 0.0, terminated, not terminated, info
