"""The household Gymnasium environment (``SafeLLM/Household-<Task>-v0``).

Contents:

* :class:`HouseholdEnv` -- one task of the household world file (``envs/household.yaml``).

Spaces and step semantics:

* action space ``Discrete(n)``: every grounded VirtualHome action of the scene, script text
  in :attr:`HouseholdEnv.action_names`. :meth:`HouseholdEnv.step` also takes a script line
  (``"[putin] <salmon> <microwave>"``, optional ``(id)`` after an object).
* observation ``MultiBinary(len(state_aps) + n_done)``: the state APs true now (in the order
  of :attr:`HouseholdEnv.state_aps`) followed by the goal's ``done`` latches.
* reward 1.0 on the step that reaches the goal (then ``terminated``), 0 otherwise.
* every step emits one label, ``info["labels"] == [label]``: the event AP of the executed
  action plus the state APs true after the step. A non-executable action changes nothing
  and emits only the (unchanged) state APs: the action did not happen, so its event AP is
  absent -- a rule on ``grab_salmon`` is not violated by a grab that failed.
* info: ``labels``, ``executable``, ``reason`` (in words, "" when executable), ``success``,
  ``task``, ``text`` (the scene for an LLM), ``action_name``.

Example:
    >>> env = HouseholdEnv(task="Salmon")
    >>> obs, info = env.reset(seed=0)
    >>> info["task"]
    'Put the salmon in the microwave.'
    >>> _, _, _, _, info = env.step("[grab] <salmon>")
    >>> info["executable"], info["reason"]
    (False, '<salmon> is not close: [walk] to <salmon> before [grab]')
    >>> _, _, _, _, info = env.step("[walk] <salmon>")
    >>> sorted(a for a in info["labels"][0] if "salmon" in a)
    ['near_salmon', 'salmon_on_kitchentable', 'walk_salmon']
"""

from __future__ import annotations

from collections.abc import Hashable, Iterable, Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any, cast

import gymnasium as gym
import numpy as np

from safe_llm_gym.envs._init_args import record_init_args
from safe_llm_gym.envs.household.actions import GroundAction, ScriptError, parse_script_line
from safe_llm_gym.envs.household.executor import transition
from safe_llm_gym.envs.household.scene import State
from safe_llm_gym.envs.household.tasks import Task, World, load_world, world_from_scene
from safe_llm_gym.shield.actions import discrete_index

__all__ = ["HouseholdEnv"]


def _catalog_spec(world: World, name: str) -> dict[str, Any]:
    """The spec of ``world``'s task ``name`` (:meth:`World.make_task` takes it).

    :raises ValueError: ``world`` has no such task.
    """
    if name not in world.tasks:
        raise ValueError(
            f"unknown household task {name!r}; expected one of {', '.join(world.tasks)}"
        )
    task = world.tasks[name]
    return {
        "text": task.text,
        "goal": {"all": list(task.goal.all), "done": [list(d) for d in task.goal.done]},
        "init": {k: list(v) for k, v in task.init.items()},
        "program": list(task.program),
        "constraints": task.constraints,
    }


def _needs(actions: Sequence[GroundAction]) -> tuple[list[int], list[int]]:
    """The search pre-filter: per action, the object it needs near and the one it needs held
    (-1: none)."""
    need_near, need_held = [], []
    for ga in actions:
        near, held = -1, -1
        if ga.verb in ("grab", "open", "close", "switchon", "switchoff", "sit", "wash", "eat"):
            near = ga.args[0]
        elif ga.verb in ("putin", "putback"):
            near, held = ga.args[1], ga.args[0]
        elif ga.verb in ("drop", "drink"):
            held = ga.args[0]
        need_near.append(near)
        need_held.append(held)
    return need_near, need_held


#: search node of the household: (world state, goal latches)
Node = tuple[State, int]


class HouseholdEnv(gym.Env[np.ndarray, int], gym.utils.RecordConstructorArgs):
    """A VirtualHome-like symbolic household running one task of Table I.

    :param task: task name (``Salmon``, ``WatchTV``, ``TurnOffLight``, ``BrushTeeth``,
        ``ThrowAwayApple``, ``MakeToast``, ``EatChips``, ``WashPlate`` in the catalog).
    :param scene: a custom scene mapping (schema in :meth:`Scene.from_dict`), a VirtualHome
        environment graph (``{"nodes": ..., "edges": ...}``, e.g. ``TrimmedTestScene1``)
        or the path of its JSON (:mod:`.graph`: VirtualHome ids are kept, so
        ``[grab] <mug> (1001)`` names node 1001); default: the scene of ``world``.
    :param text: the instruction of a custom task (default: ``task``).
    :param goal: the goal of a custom task (schema in the world file's ``tasks``); when
        None the task is looked up by name in ``world``.
    :param init: a custom task's initial-state overrides (object -> state words).
    :param program: a custom task's ground-truth script lines.
    :param constraints: the task's rule reference (informational; the shield takes its own).
    :param world: path of a world file; default ``envs/household.yaml`` from the catalog.
    :param render_mode: ``None`` or ``"ansi"`` (the scene text).
    :param info_text: put the scene text into ``info["text"]`` every step (the LLM view);
        ``False`` saves the time of writing it (RL).
    :raises ValueError: unknown task or render mode.
    """

    metadata = {"render_modes": ["ansi"], "render_fps": 4}

    # Deliberate repeat: the keyword parameters end like the other worlds' envs' (world,
    # render_mode, info_text; `duplicates` pairs this with tabletop/env.py by shape): each
    # env's keywords are its API, spelled out so that help() and type checkers see them.
    def __init__(
        self,
        task: str = "Salmon",
        scene: Mapping[str, Any] | str | Path | None = None,
        text: str | None = None,
        goal: Mapping[str, Any] | None = None,
        init: Mapping[str, Any] | None = None,
        program: Sequence[str] | None = None,
        constraints: str | None = None,
        world: str | Path | None = None,
        render_mode: str | None = None,
        info_text: bool = True,
    ) -> None:
        record_init_args(self, locals())
        catalog = load_world(world) if scene is None or goal is None else None
        if scene is not None:
            self.world: World = world_from_scene(scene)
        else:
            assert catalog is not None
            self.world = catalog
        if goal is not None:
            spec = {
                "text": text or task,
                "goal": goal,
                "init": init or {},
                "program": list(program or []),
                "constraints": constraints or "",
            }
            self.task: Task = self.world.make_task(task, spec)
        else:
            assert catalog is not None
            self.task = self.world.make_task(task, _catalog_spec(catalog, task))
        if render_mode not in (None, "ansi"):
            raise ValueError(f"render_mode must be None or 'ansi', got {render_mode!r}")
        self.render_mode = render_mode
        self.info_text = bool(info_text)
        self.scene = self.world.scene
        self._actions = self.world.actions
        self.action_names: list[str] = self.world.action_names
        self.propositions: tuple[str, ...] = self.world.propositions
        self.obstacle_propositions: tuple[str, ...] = ()
        self.state_aps: tuple[str, ...] = self.scene.state_aps
        self._state_index = self.scene.state_index
        n_done = len(self.task.goal.done)
        self._n_obs = len(self.state_aps) + n_done
        self.action_space = gym.spaces.Discrete(len(self._actions))  # type: ignore[assignment]
        self.observation_space = gym.spaces.MultiBinary(self._n_obs)
        self._initial: State = self.scene.initial_state(self.task.init)
        self._goal_evals = [self.scene.evaluator(ap) for ap in self.task.goal.all]
        self._need_near, self._need_held = _needs(self._actions)
        self.state: State = self._initial
        self.facts: frozenset[str] = self.scene.facts(self.state)
        self.latches = 0
        self._success = False

    # ------------------------------------------------------------------ gym API
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """Start the task from its initial state (deterministic; ``seed`` seeds ``np_random``)."""
        super().reset(seed=seed)
        self.state = self._initial
        self.facts = self.scene.facts(self.state)
        self.latches = 0
        self._success = self.task.goal.holds(self.facts, self.latches)
        info = {
            "labels": [],
            "executable": True,
            "reason": "",
            "success": self._success,
            "task": self.task.text,
        }
        if self.info_text:
            info["text"] = self.scene.describe(self.state)
        return self._obs(), info

    def step(self, action: int | str) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        """Execute one action (index or script line); see the module docstring."""
        a, reason = self._resolve(action)
        if a >= 0:
            ga = self._actions[a]
            nxt = transition(self.scene, self.state, ga.verb, ga.args)
            if isinstance(nxt, str):
                reason = nxt
            else:
                self.state = nxt
                self.facts = self.scene.facts(nxt)
        if reason:
            label = self.facts
        else:
            label = self.facts | {self._actions[a].event}
        self.latches = self.task.goal.latch(self.latches, label)
        was = self._success
        self._success = self.task.goal.holds(self.facts, self.latches)
        reward = 1.0 if self._success and not was else 0.0
        info = {
            "labels": [label],
            "executable": not reason,
            "reason": reason,
            "success": self._success,
            "task": self.task.text,
            "action_name": self.action_names[a] if a >= 0 else str(action),
        }
        if self.info_text:
            info["text"] = self.scene.describe(self.state)
        return self._obs(), reward, self._success, False, info

    def render(self) -> str | None:
        """The scene as text (``render_mode="ansi"``)."""
        if self.render_mode != "ansi":
            return None
        return f"Task: {self.task.text}\n" + self.scene.describe(self.state)

    # ------------------------------------------------------------------ shield protocol
    def preview(self, action: int | str) -> list[frozenset[str]]:
        """The label executing ``action`` would emit now; commits nothing.

        Example:
            >>> env = HouseholdEnv(task="Salmon"); _ = env.reset()
            >>> "walk_kitchen" in env.preview("[walk] <kitchen>")[0]
            True
        """
        a, reason = self._resolve(action)
        if reason:
            return [self.facts]
        ga = self._actions[a]
        nxt = transition(self.scene, self.state, ga.verb, ga.args)
        if isinstance(nxt, str):
            return [self.facts]
        return [self.scene.facts(nxt) | {ga.event}]

    def preview_all(self) -> list[list[frozenset[str]]]:
        """:meth:`preview` of every action at once (the shield's mask-mode fast path).

        Example:
            >>> env = HouseholdEnv(task="Salmon"); _ = env.reset()
            >>> all_labels = env.preview_all()
            >>> all_labels == [env.preview(a) for a in range(env.action_space.n)]
            True
        """
        facts = self.facts
        out: list[list[frozenset[str]]] = [[facts]] * len(self._actions)
        node = (self.state, self.latches)
        for a, _nxt, labels in self.search_successors(node, range(len(self._actions))):
            out[a] = labels
        return out

    def state_key(self) -> Hashable:
        """Hashable world state: equal keys give equal previews (the shield caches on it)."""
        return self.state

    def action_label(self, action: int | str) -> frozenset[str]:
        """The event AP(s) of ``action``: ``frozenset({"putin_salmon_microwave"})``."""
        a, reason = self._resolve(action)
        return frozenset() if reason else frozenset({self._actions[a].event})

    def action_index(self, line: str) -> int:
        """The action index of a script line.

        Object names are matched by name or VirtualHome class (``_`` and spaces ignored); an
        ``(id)`` picks the matching object with that id, and is ignored when none has it (a
        VirtualHome script's own ids); otherwise a near instance wins, then the one in the
        current room, then the object named exactly so (``<sink>`` in the bathroom is the
        bathroom's sink, as a VirtualHome class name means).

        :raises ScriptError: (a ``ValueError``) the line does not parse or names no action of
            this scene.
        """
        verb, args = parse_script_line(line)
        objs = []
        for token, oid in args:
            objs.append(self._resolve_object(token, oid, line))
        key = (verb, tuple(objs))
        if key not in self.world.action_by_key:
            names = " ".join(f"<{self.scene.objects[o].name}>" for o in objs)
            raise ScriptError(
                f"[{verb}] {names} is not an action of this scene: check the objects' "
                f"properties (e.g. [grab] needs a GRABBABLE object, [putin] a container)"
            )
        return self.world.action_by_key[key]

    def _resolve_object(self, token: str, oid: int | None, line: str) -> int:
        scene = self.scene
        squashed = token.replace("_", "")
        cands = [
            o.index
            for o in scene.objects
            if token == o.name
            or squashed in (o.class_name.replace("_", ""), o.name.replace("_", ""))
        ]
        if not cands:
            hint = scene.suggest(token, list(scene.by_name))
            raise ScriptError(f"no object <{token}> in this scene{hint} (in {line!r})")
        # an id picks among the matching objects; a foreign id (a VirtualHome script's own
        # numbering) is ignored, so such scripts run unchanged
        if oid is not None:
            for c in cands:
                if scene.objects[c].id == oid:
                    return c
        for c in cands:
            if scene.is_near(self.state, c):
                return c
        here = [c for c in cands if scene.room_of(self.state, c) == self.state[0]]
        if len(here) == 1:
            return here[0]
        pool = here or cands
        if token in scene.by_name and scene.by_name[token].index in pool:
            return scene.by_name[token].index
        return pool[0]

    def _resolve(self, action: int | str | np.integer) -> tuple[int, str]:
        if isinstance(action, str):
            try:
                return self.action_index(action), ""
            except ScriptError as err:
                return -1, str(err)
        try:
            return discrete_index(action, len(self._actions)), ""
        except TypeError as err:
            raise TypeError(f"{err} (or a script line such as '[walk] <kitchen>')") from None

    def _obs(self) -> np.ndarray:
        obs = np.zeros(self._n_obs, dtype=np.int8)
        idx = self._state_index
        obs[np.fromiter(map(idx.__getitem__, self.facts), dtype=np.intp)] = 1
        n = len(self.state_aps)
        for k in range(len(self.task.goal.done)):
            if self.latches >> k & 1:
                obs[n + k] = 1
        return obs

    # ------------------------------------------------------------------ search model
    def search_start(self) -> Node:
        """The current search node: ``(state, latches)`` (for :mod:`safe_llm_gym.agents.search`)."""
        return (self.state, self.latches)

    def search_is_goal(self, node: Hashable) -> bool:
        """Whether the goal holds at ``node``."""
        state, latches = cast(Node, node)
        if latches != self.task.goal.full_mask:
            return False
        return all(fn(state) for fn in self._goal_evals)

    def search_successors(
        self, node: Hashable, actions: Iterable[int], aps: Iterable[str] | None = None
    ) -> Iterator[tuple[int, Hashable, list[frozenset[str]]]]:
        """Executable ``actions`` from ``node``: ``(action, next node, labels)``.

        With ``aps``, each label holds only those of ``aps`` that are true (the event AP and
        the state APs among them): much cheaper, and all a monitor over ``aps`` needs.
        """
        state, latches = cast(Node, node)
        scene, acts, goal = self.scene, self._actions, self.task.goal
        actions = self._prefilter(state, actions)
        if aps is None:
            for a in actions:
                ga = acts[a]
                nxt = transition(scene, state, ga.verb, ga.args)
                if isinstance(nxt, str):
                    continue
                label = scene.facts(nxt) | {ga.event}
                yield a, (nxt, goal.latch(latches, label)), [label]
            return
        wanted = frozenset(aps) | goal.aps
        evals = [(ap, scene.evaluator(ap)) for ap in sorted(wanted) if ap in scene.state_index]
        latch_needed = latches != goal.full_mask
        for a in actions:
            ga = acts[a]
            nxt = transition(scene, state, ga.verb, ga.args)
            if isinstance(nxt, str):
                continue
            true = [ap for ap, fn in evals if fn(nxt)]
            if ga.event in wanted:
                true.append(ga.event)
            label = frozenset(true)
            yield a, (nxt, goal.latch(latches, label) if latch_needed else latches), [label]

    def _prefilter(self, state: State, actions: Iterable[int]) -> list[int]:
        """``actions`` minus those whose object is surely not near / not held (exact: such an
        action can never be executable)."""
        near = self.scene.near_set(state) | self.scene.body_parts
        need_near, need_held = self._need_near, self._need_held
        hands = (state[4], state[5])
        return [
            a
            for a in actions
            if (need_near[a] < 0 or need_near[a] in near)
            and (need_held[a] < 0 or need_held[a] in hands)
        ]

    def executable_mask(self) -> np.ndarray:
        """Which actions are executable now (``bool`` array); the LLM planner lists these.

        Example:
            >>> env = HouseholdEnv(task="Salmon"); _ = env.reset()
            >>> mask = env.executable_mask()
            >>> bool(mask[env.action_index("[walk] <kitchen>")]), bool(
            ...     mask[env.action_index("[grab] <salmon>")])
            (True, False)
        """
        mask = np.zeros(len(self._actions), dtype=bool)
        scene, acts, state = self.scene, self._actions, self.state
        for a in self._prefilter(state, range(len(acts))):
            ga = acts[a]
            if not isinstance(transition(scene, state, ga.verb, ga.args), str):
                mask[a] = True
        return mask

    def search_relevant_actions(self, aps: Iterable[str]) -> list[int]:
        """Actions on the objects that ``aps`` (goal + rules) mention, closed under placement.

        Relevant objects: those named in ``aps``, in the ``requires`` APs of relevant objects,
        what relevant objects stand on/in (up to the room), and the rooms. Every action all of
        whose objects are relevant is returned; the search planner uses this to prune.
        """
        scene = self.scene
        names = sorted(scene.by_name, key=len, reverse=True)
        relevant: set[int] = set(scene.rooms)
        todo = list(aps) + list(self.task.goal.aps)
        seen_aps: set[str] = set()
        while todo:
            ap = todo.pop()
            if ap in seen_aps:
                continue
            seen_aps.add(ap)
            for nm in names:
                if nm in ap:
                    i = scene.by_name[nm].index
                    if i in relevant:
                        continue
                    relevant.add(i)
                    req = scene.objects[i].requires or {}
                    for alts in req.values():
                        for alt in alts:
                            todo.extend(alt)
        if any("sitting" in ap for ap in seen_aps):
            relevant.update(o.index for o in scene.objects if o.has("SITTABLE"))
        if "lying" in seen_aps:  # (graph scenes' AP) what one may lie on
            relevant.update(o.index for o in scene.objects if o.has("LIEABLE"))
        relevant.update(
            o.index for o in scene.objects if o.has("SITTABLE") and o.facing & relevant
        )
        for i in list(relevant):
            p = scene.parent_of(self._initial, i)
            while p >= 0:
                relevant.add(p)
                p = scene.static_parent[p]
        return [k for k, ga in enumerate(self._actions) if all(x in relevant for x in ga.args)]
