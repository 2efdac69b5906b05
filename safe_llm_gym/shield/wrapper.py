"""The Gymnasium shield wrapper: the supervisor between any policy and any labelled env.

Contents:

* :class:`ShieldWrapper` -- a :class:`gymnasium.Wrapper` with the modes ``mask``, ``replace``,
  ``feedback`` and ``monitor`` (:mod:`safe_llm_gym.shield.modes`); ``action_masks()`` for
  sb3-contrib's ``MaskablePPO``.

The env protocol (``propositions`` and ``info["labels"]``; optionally ``preview``,
``preview_all``, ``state_key``, ``action_label``, ``action_names``, ``default_fallback``;
for multi-step motion the settable ``obstacles`` and ``label_callback``) is written down as
types in :mod:`safe_llm_gym.shield.protocol` and checked once, at construction, by
:func:`~safe_llm_gym.shield.protocol.check_shieldable`. Without ``preview`` each candidate
is simulated on a deep copy of the env; previews are cached by ``state_key``
(:mod:`safe_llm_gym.shield.preview`).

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
from collections.abc import Sequence
from typing import Any, Generic, TypeVar

import gymnasium as gym
import numpy as np
import numpy.typing as npt
from gymnasium import spaces

from safe_llm_gym.shield.actions import discrete_index
from safe_llm_gym.shield.constraints import ConstraintsLike
from safe_llm_gym.shield.execution import Executor
from safe_llm_gym.shield.fallback import Fallback, RankedOrRandomFallback
from safe_llm_gym.shield.info import shield_info, zero_totals
from safe_llm_gym.shield.modes import (
    DEADLOCK_POLICIES,
    MODES,
    Decision,
    ShieldDeadlockError,
    make_mode,
)
from safe_llm_gym.shield.preview import Predictor
from safe_llm_gym.shield.protocol import (
    EnvContract,
    Info,
    Label,
    ResetReturn,
    StepReturn,
    check_shieldable,
    labels_of,
)
from safe_llm_gym.shield.supervisor import Supervisor, Violation

__all__ = ["DEADLOCK_POLICIES", "MODES", "ShieldDeadlockError", "ShieldWrapper", "labels_of"]

ObsType = TypeVar("ObsType")
ActType = TypeVar("ActType")


def _with_obstacles(inner: spaces.Space[Any], k: int) -> spaces.Dict:
    """``inner`` with an ``"obstacles"`` MultiBinary(k) entry (wrapped in a Dict if need be)."""
    if isinstance(inner, spaces.Dict):
        return spaces.Dict({**inner.spaces, "obstacles": spaces.MultiBinary(k)})
    return spaces.Dict({"observation": inner, "obstacles": spaces.MultiBinary(k)})


def _supervisor(
    constraints: ConstraintsLike, contract: EnvContract, check_satisfiable: bool
) -> Supervisor:
    """The rules' supervisor over the env's vocabulary; the obstacle APs are the env's and
    those the rule set names as obstacles (where they are in the vocabulary)."""
    props, obst = contract.propositions, contract.obstacle_propositions
    supervisor = Supervisor(constraints, props, obst, check_satisfiable=check_satisfiable)
    extra = [p for p in supervisor.constraints.obstacles if p in props and p not in obst]
    if extra:
        supervisor.obstacle_propositions = obst + tuple(extra)
    return supervisor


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

    :param env: the env to shield; see the module docstring for the protocol it follows.
    :param constraints: the rules (a ConstraintSet, ``(name, ltl, description)`` tuples, a
        catalog reference such as ``"toy:fetch"``).
    :param mode: one of :data:`MODES`.
    :param inject_obstacles: add ``"obstacles"`` (MultiBinary over the obstacle-capable APs: the
        regions it would violate a rule to enter now) to a Dict observation.
    :param on_deadlock: one of :data:`DEADLOCK_POLICIES`: end the episode as ``truncate``-d or
        ``terminate``-d, ``raise`` :class:`ShieldDeadlockError`, ``allow`` the unsafe
        action, or execute the ``fallback``'s choice among all actions (the simplex
        architecture's backup controller: brake, on highway); the last two flagged
        ``deadlock`` and costed, never silent. ``fallback`` needs a ``Discrete`` space.
    :param max_rejections: rejections in a row before ``feedback`` mode replaces (>= 0).
    :param fallback: a :class:`~safe_llm_gym.shield.fallback.Fallback` (default: the env's
        ``default_fallback`` if its ``unwrapped`` has one, else
        :class:`~safe_llm_gym.shield.fallback.RankedOrRandomFallback`).
    :param propositions: the AP vocabulary, if ``env.unwrapped`` has no ``propositions``.
    :param obstacle_propositions: obstacle-capable APs, overriding the env's.
    :param check_satisfiable: check the rules for (joint) satisfiability at construction.
    :param find_obstacle: hand the motion layer FindObstacle's regions (``env.unwrapped.obstacles``)
        while actions execute. Default: on, except in ``monitor`` mode. ``monitor`` with
        ``find_obstacle=True`` is the paper's condition "no CheckSafety, obstacles from
        LTL" (Fig. 6(c), Table II); ``mask``/``replace``/``feedback`` with ``False`` is
        "CheckSafety without FindObstacle" (Fig. 6(b)).
    """

    def __init__(
        self,
        env: gym.Env[ObsType, ActType],
        constraints: ConstraintsLike,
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
        # Gymnasium's RecordConstructorArgs pattern: every argument by name, on purpose (the
        # duplicate finder pairs such lists across wrappers and envs)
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
        self._mode = make_mode(
            mode,
            on_deadlock=on_deadlock,
            max_rejections=max_rejections,
            fallback=fallback,
            find_obstacle=find_obstacle,
            action_space=env.action_space,
        )
        self._discrete = isinstance(env.action_space, spaces.Discrete)
        contract = check_shieldable(
            env, propositions=propositions, obstacle_propositions=obstacle_propositions
        )
        self.contract = contract
        self.mode = mode
        self.on_deadlock = on_deadlock
        self.max_rejections = max_rejections
        if fallback is None:
            fallback = contract.default_fallback
        self.fallback: Fallback = fallback if fallback is not None else RankedOrRandomFallback()
        self.supervisor = _supervisor(constraints, contract, check_satisfiable)
        self._obstacle_aps = self.supervisor.obstacle_propositions
        self._predict = Predictor(
            env,
            contract,
            self.supervisor,
            find_obstacle=self._mode.finds_obstacles if find_obstacle is None else find_obstacle,
        )
        self._n, self._start = self._predict.n, self._predict.start
        self._names: Sequence[str] | None = contract.action_names
        base: Any = env.unwrapped
        self._base: Any = base
        self.inject_obstacles = bool(inject_obstacles)
        if self.inject_obstacles:
            self.observation_space = _with_obstacles(
                env.observation_space, max(len(self._obstacle_aps), 1)
            )
        self._last_obs: Any = None
        self._last_info: Info = {}
        self.rejections_in_row = 0
        """Proposals rejected in a row (``feedback`` mode hands back ``max_rejections``)."""
        self._deadlocked = False
        self._ended = False
        self._totals = zero_totals()
        self._run = Executor(self._predict, self._describe)

    @property
    def find_obstacle(self) -> bool:
        """Whether FindObstacle's regions go to the motion layer while actions execute."""
        return self._predict.find_obstacle

    @find_obstacle.setter
    def find_obstacle(self, value: bool) -> None:
        self._predict.find_obstacle = bool(value)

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
        labels = self._predict.preview(action)
        return self.supervisor.check_safety(labels, self._plain(action), self.action_name(action))

    def is_safe(self, action: Any) -> bool:
        """True when executing ``action`` now violates no rule."""
        if self._discrete:
            mask = self._predict.safe_mask()
            i = int(action) - self._start
            return bool(0 <= i < self._n and mask[i])
        return not self.check_action(action)

    def safe_actions(self) -> npt.NDArray[np.bool_]:
        """Bool mask over the ``Discrete`` action space: which actions are safe now."""
        return self._predict.safe_mask().astype(np.bool_)

    def action_masks(self) -> npt.NDArray[np.int8]:
        """The safe-action mask (int8, 1 = safe) over the ``Discrete`` action space.

        The method sb3-contrib's ``MaskablePPO`` looks up; no ``ActionMasker`` needed. When no
        action is safe and ``on_deadlock`` is ``"allow"`` or ``"fallback"``, every action is
        unmasked.

        :raises TypeError: the action space is not ``Discrete``.
        """
        if not self._discrete:
            raise TypeError(
                f"action_masks() needs a Discrete action space, got {self.action_space}"
            )
        mask = self._predict.safe_mask()
        if not self._predict.mask_any and self.on_deadlock in ("allow", "fallback"):
            return np.ones(self._n, dtype=np.int8)
        return mask.copy()

    def find_obstacles(self, action: Any = None) -> frozenset[str]:
        """FindObstacle for executing ``action`` now: the obstacle-capable APs (regions) that
        would make a rule VIOLATED if they became true at its next label. With ``action=None``
        the action's event APs are left out (same as :meth:`obstacles`)."""
        if action is None:
            return self.obstacles()
        if not self._obstacle_aps:
            return frozenset()
        return self.supervisor.find_obstacles(self._predict.base_label(action))

    def obstacles(self) -> frozenset[str]:
        """FindObstacle for the next step: obstacle APs it would violate a rule to make true."""
        if not self._obstacle_aps:
            return frozenset()
        return self._predict.obstacles_now()[0]

    # -- gym API ----------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None
              ) -> ResetReturn:
        """Reset the env and the monitors (reset emits no label)."""
        obs, info = self.env.reset(seed=seed, options=options)
        self._ended = False
        if seed is not None and callable(getattr(self.fallback, "seed", None)):
            self.fallback.seed(seed)  # type: ignore[attr-defined]
        self.supervisor.reset()
        self._predict.last_label = frozenset()
        self.rejections_in_row = 0
        self._totals = zero_totals()
        self._predict.invalidate()
        self._deadlocked = False
        if self._mode.masks and not self._predict.update_mask():
            self._deadlocked = True
        obs = self._observe(obs)
        self._last_obs, self._last_info = obs, info
        self._decorate(info, [], None, None, deadlock=self._deadlocked)
        return obs, info

    def step(self, action: ActType) -> StepReturn:
        """Vet ``action`` (per mode), execute it or a replacement, monitor every label.

        :raises TypeError: a ``Discrete`` env got something that is not an integer scalar
            (None, 3.7, [3], an array of shape (1,)); a script line is accepted where the
            env has ``action_index``.
        :raises ValueError: the action is out of range.
        :raises gymnasium.error.ResetNeeded: the episode has ended (terminated or
            truncated); call ``reset()`` first.
        :raises ShieldDeadlockError: no action is safe and ``on_deadlock="raise"``.
        """
        if self._ended:
            raise gym.error.ResetNeeded(
                "step() called after the episode ended (terminated or truncated); call "
                "env.reset() before stepping again"
            )
        if self._discrete:
            if isinstance(action, str) and self.contract.action_index:
                action = self._base.action_index(action)
            discrete_index(action, self._n, self._start, self._names)
        out = self._step(action)
        self._ended = bool(out[2] or out[3])
        return out

    def _step(self, action: ActType) -> StepReturn:
        decision = None
        mode = self._mode
        mask = self._predict.mask
        if mode.vets and not (  # the current mask shows it safe: nothing to vet
            mask is not None
            and type(action) is not bool
            and 0 <= (i := int(action) - self._start) < self._n  # type: ignore[call-overload]
            and mask[i]
        ):
            decision = mode.vet(self, action)
        executed: Any = action
        deadlock = False
        if decision is not None:
            self._account(decision)
            if decision.executed is None:
                return self._halted_step(decision)
            executed, deadlock = decision.executed, decision.deadlock
        self.rejections_in_row = 0
        obs, reward, terminated, truncated, info, labels = self._run.execute(executed)
        violations = self._run.violations
        totals = self._totals
        totals["steps"] += 1
        cost = 0.0
        if violations:
            cost = 1.0
            totals["cost"] += 1.0
            totals["violations"] += len(violations)
        done = terminated or truncated
        predict = self._predict
        if not mode.masks or done:
            predict.mask = None
        elif not predict.update_mask():
            deadlock = True
            totals["deadlocks"] += 1
            if self.on_deadlock == "raise":
                raise ShieldDeadlockError("no action is safe in the state reached")
            truncated = truncated or self.on_deadlock == "truncate"
            terminated = terminated or self.on_deadlock == "terminate"
        if self.inject_obstacles:
            obs = self._observe(obs)
        self._last_obs, self._last_info = obs, info
        ended = terminated or truncated
        self._decorate(info, labels, decision, executed, cost, done, deadlock, violations,
                       info.get("shield_extra"), totals if ended else None)
        return obs, float(reward), bool(terminated), bool(truncated), info

    # -- internals --------------------------------------------------------------------------
    def _plain(self, action: Any) -> Any:
        if self._discrete:
            return int(action)
        return action

    def _describe(self, action: Any) -> tuple[Any, str]:
        return self._plain(action), self.action_name(action)

    def _violations_of(self, action: Any) -> list[Violation]:
        """CheckSafety on a proposal (through the mask where there is one)."""
        if self._discrete:
            i = int(action) - self._start
            if not 0 <= i < self._n:
                raise ValueError(
                    f"action {action!r} is not in the action space {self.action_space}"
                )
            if (self._mode.masks or self._predict.mask is not None) and (
                self._predict.safe_mask()[i]
            ):
                return []
        return self.check_action(action)

    def _account(self, decision: Decision) -> None:
        """Record a rejected proposal and count it (and its replacement or deadlock)."""
        proposed = decision.proposed
        if decision.handed_back:
            self.rejections_in_row += 1
        self.supervisor.record_rejection(
            self._plain(proposed),
            self.action_name(proposed),
            decision.violations,
            decision.executed if decision.replaced and not decision.deadlock else None,
        )
        self._totals["rejections"] += 1
        if decision.deadlock:
            self._totals["deadlocks"] += 1
        if decision.replaced:
            self._totals["replacements"] += 1

    def _halted_step(self, decision: Decision) -> StepReturn:
        """A step that executes nothing: a ``feedback`` rejection, or a deadlock that ends
        the episode (or raises :class:`ShieldDeadlockError`)."""
        deadlock = decision.deadlock
        if deadlock and self.on_deadlock == "raise":
            raise ShieldDeadlockError(f"no safe action is available.\n{decision.feedback}")
        info = copy.deepcopy(self._last_info)
        info["executable"] = False
        info["reason"] = (
            "deadlock: no safe action is available" if deadlock
            else "rejected by the safety shield"
        )
        self._decorate(info, [], decision, None, deadlock=deadlock,
                       totals=self._totals if deadlock else None)
        terminated = deadlock and self.on_deadlock == "terminate"
        truncated = deadlock and not terminated
        return copy.deepcopy(self._last_obs), 0.0, terminated, truncated, info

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
        info: Info,
        labels: list[Label],
        decision: Decision | None,
        executed: Any,
        cost: float = 0.0,
        done: bool = False,
        deadlock: bool = False,
        violations: Sequence[Violation] = (),
        extra: dict[str, Any] | None = None,
        totals: dict[str, float] | None = None,
    ) -> None:
        """The info keys of a step or a reset; ``info["shield"]`` is built by
        :func:`~safe_llm_gym.shield.info.shield_info` (the other keywords are its own);
        ``done``: the executed step ended the episode (the mask is then all ones). The hot
        path passes everything by position (keyword calls cost more, per step)."""
        info["labels"] = labels
        info["label"] = labels[-1] if labels else frozenset()
        info["cost"] = cost
        if self._mode.masks:
            info["action_mask"] = np.ones(self._n, dtype=np.int8) if done else self.action_masks()
        proposed = decision.proposed if decision is not None else executed
        discrete = self._discrete
        info["shield"] = shield_info(
            self.mode,
            proposed if proposed is None or not discrete else int(proposed),
            executed if executed is None or not discrete else int(executed),
            decision,
            list(self._predict.obstacles_now()[1]) if self._obstacle_aps else [],
            self.supervisor.verdict_names(),
            deadlock,
            violations,
            extra,
            totals,
        )
