"""Prediction for the shield: what each candidate action would do now, cached.

Contents:

* :class:`Predictor` -- the labels a candidate action would emit (the env's ``preview``, or a
  run on a deep copy of the env), the safe-action mask over a ``Discrete`` space, and
  FindObstacle's regions (for the next step, and for an action about to run), with the
  bounded caches that make a shielded step cheap: previews by ``state_key()``, masks by
  state key and monitor states, obstacles by the last label and monitor states.

The predictor changes nothing the env or the monitors hold (a preview of a motion env sets
``obstacles`` for the run and puts the old value back); :class:`ShieldWrapper
<safe_llm_gym.shield.ShieldWrapper>` owns one and tells it the last committed label
(:attr:`Predictor.last_label`) and when the monitors moved (:meth:`Predictor.invalidate`).

Example:
    >>> from safe_llm_gym.envs.toy import ToyWorld
    >>> from safe_llm_gym.shield import Supervisor, check_shieldable
    >>> env = ToyWorld(motion="jump")
    >>> _ = env.reset(seed=0)
    >>> rules = Supervisor("toy:fetch", env.propositions, env.obstacle_propositions)
    >>> predictor = Predictor(env, check_shieldable(env), rules, find_obstacle=True)
    >>> mask = predictor.safe_mask()
    >>> bool(mask[env.action_names.index("go_to_area1")])  # the tool comes first
    False
    >>> [sorted(label) for label in predictor.preview(env.action_names.index("go_to_tool"))]
    [['gem_at_area2', 'go_to_tool', 'in_tool', 'key_at_tool']]
"""

from __future__ import annotations

import copy
from collections.abc import Hashable
from typing import Any

import gymnasium as gym
import numpy as np
import numpy.typing as npt
from gymnasium import spaces

from safe_llm_gym.shield.protocol import EnvContract, Label, as_label, labels_of
from safe_llm_gym.shield.supervisor import LabelBatch, Supervisor

__all__ = ["Predictor"]

_CACHE_SIZE = 1 << 14

Mask = npt.NDArray[np.int8]


def _bounded_put(cache: dict[Any, Any], key: Any, value: Any) -> None:
    if len(cache) >= _CACHE_SIZE:
        cache.clear()
    cache[key] = value


class Predictor:
    """Predicts the labels, safety and obstacles of candidate actions in the env's state now.

    :param env: the env the shield wraps (deep-copied to simulate where it has no
        ``preview``).
    :param contract: what :func:`~safe_llm_gym.shield.check_shieldable` found in ``env``.
    :param supervisor: the monitors (read, never committed to).
    :param find_obstacle: hand the motion layer FindObstacle's regions while an action runs
        (and previews it that way).
    """

    def __init__(
        self,
        env: gym.Env[Any, Any],
        contract: EnvContract,
        supervisor: Supervisor,
        *,
        find_obstacle: bool,
    ) -> None:
        base: Any = env.unwrapped
        self.env = env
        self.base: Any = base
        self.contract = contract
        self.supervisor = supervisor
        self.find_obstacle = find_obstacle
        space = env.action_space
        self.discrete = isinstance(space, spaces.Discrete)
        self.n = int(space.n) if isinstance(space, spaces.Discrete) else 0
        self.start = int(space.start) if isinstance(space, spaces.Discrete) else 0
        self.motion = contract.motion
        self.obstacle_aps = supervisor.obstacle_propositions
        events: set[str] = set()
        self.action_events: list[Label] = []
        if self.discrete and contract.action_label:
            for i in range(self.n):
                lab = as_label(self.base.action_label(self.start + i))
                self.action_events.append(lab)
                events |= lab
        self.event_aps = frozenset(events)
        self._dropped = self.event_aps | frozenset(self.obstacle_aps)
        self._batch_cache: dict[Hashable, tuple[list[list[Label]], LabelBatch]] = {}
        self._mask_cache: dict[tuple[Hashable, Label | None, bytes], tuple[Mask, bool]] = {}
        # keyed by the last label (its carried state APs decide) and the monitors' states
        self._obstacle_cache: dict[tuple[Label, bytes], tuple[frozenset[str], list[str]]] = {}
        self._action_obstacle_cache: dict[tuple[Label, bytes], frozenset[str]] = {}
        self.last_label: Label = frozenset()
        """The last label committed (its state APs hold while the next action starts)."""
        self._carry_of: tuple[Label, Label] = (frozenset(), frozenset())
        self.mask: Mask | None = None
        """The safe-action mask of the state now (None: not computed since it changed)."""
        self.mask_any = True

    def invalidate(self) -> None:
        """Forget the mask: the env or the monitors moved."""
        self.mask = None

    @property
    def carry(self) -> Label:
        """The state APs of the last label (event and obstacle APs dropped): what holds while
        the next action starts."""
        label, carry = self._carry_of
        if label is not self.last_label:
            carry = self.last_label - self._dropped
            self._carry_of = (self.last_label, carry)
        return carry

    # -- labels -----------------------------------------------------------------------------
    def base_label(self, action: Any) -> Label:
        """The event APs of ``action`` and the carried state APs: its label before it moves."""
        events: Label = frozenset()
        if self.contract.action_label:
            if self.discrete and self.action_events:
                i = int(action) - self.start
                if 0 <= i < len(self.action_events):
                    events = self.action_events[i]
            else:
                events = as_label(self.base.action_label(action))
        return events | self.carry

    def preview(self, action: Any) -> list[Label]:
        """The labels ``action`` would emit now (a motion env previews it around the
        obstacles it would get)."""
        base = self.base
        saved = None
        if self.motion:
            saved = base.obstacles
            base.obstacles = self.obstacles_for(action)
        try:
            if self.contract.preview:
                return [as_label(x) for x in base.preview(action)]
            return self._simulate(action)
        finally:
            if self.motion:
                base.obstacles = saved

    def _simulate(self, action: Any) -> list[Label]:
        base = self.base
        callback = getattr(base, "label_callback", None) if self.motion else None
        if self.motion:
            base.label_callback = None
        try:
            clone = copy.deepcopy(self.env)
        finally:
            if self.motion:
                base.label_callback = callback
        _, _, _, _, info = clone.step(action)
        clone.close()
        return labels_of(info)

    def all_labels(self) -> list[list[Label]]:
        """The labels of every discrete action."""
        if self.contract.preview_all and not self.motion:
            return [[as_label(x) for x in seq] for seq in self.base.preview_all()]
        return [self.preview(self.start + i) for i in range(self.n)]

    # -- the mask ---------------------------------------------------------------------------
    def safe_mask(self) -> Mask:
        """The safe-action mask now (int8, read-only; computed once per state)."""
        if self.mask is None:
            self.mask, self.mask_any = self.compute_mask()
        return self.mask

    def update_mask(self) -> bool:
        """Recompute the mask for the state reached; True when some action is safe."""
        self.mask, self.mask_any = self.compute_mask()
        return self.mask_any

    def compute_mask(self) -> tuple[Mask, bool]:
        """The safe-action mask of the state now and whether any action is safe (cached by
        ``state_key()`` where the env has it)."""
        states = self.supervisor.key
        if self.contract.state_key:
            skey = self.base.state_key()
            # the carried state APs only matter through the obstacles of motion previews
            mkey = (skey, self.carry if self.motion else None, states)
            cached = self._mask_cache.get(mkey)
            if cached is not None:
                return cached
            bkey: Hashable = mkey if self.motion else skey
            entry = self._batch_cache.get(bkey)
            if entry is None:
                labels = self.all_labels()
                entry = (labels, self.supervisor.encode(labels))
                _bounded_put(self._batch_cache, bkey, entry)
        else:
            labels = self.all_labels()
            entry = (labels, self.supervisor.encode(labels))
        mask = self.supervisor.safe_actions(entry[1]).astype(np.int8)
        mask.setflags(write=False)
        result = (mask, bool(mask.any()))
        if self.contract.state_key:
            _bounded_put(self._mask_cache, mkey, result)
        return result

    # -- FindObstacle -----------------------------------------------------------------------
    def obstacles_for(self, action: Any) -> frozenset[str]:
        """The regions to avoid while ``action`` runs (none where ``find_obstacle`` is off)."""
        if not self.obstacle_aps or not self.find_obstacle:
            return frozenset()
        base = self.base_label(action)
        key = (base, self.supervisor.key)
        found = self._action_obstacle_cache.get(key)
        if found is None:
            found = self.supervisor.find_obstacles(base)
            _bounded_put(self._action_obstacle_cache, key, found)
        return found

    def obstacles_now(self) -> tuple[frozenset[str], list[str]]:
        """FindObstacle for the next step (from the carried state APs), and the same sorted."""
        key = (self.last_label, self.supervisor.key)
        found = self._obstacle_cache.get(key)
        if found is None:
            obst = self.supervisor.find_obstacles(self.carry)
            found = (obst, sorted(obst))
            _bounded_put(self._obstacle_cache, key, found)
        return found
