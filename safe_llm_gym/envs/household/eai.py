"""EAI's VirtualHome tasks as household envs (``SafeLLM/VirtualHome-<Title>_<id>-v0``).

Contents:

* :class:`EAITaskEnv` -- one task of the Embodied Agent Interface benchmark (``eai-eval``):
  its program's initial VirtualHome graph as the scene (:mod:`.graph`, VirtualHome ids kept),
  its goal compiled from EAI's temporal-logic formula (:mod:`.eai_goals`) into a monitor of
  our LTL core, checked after every step (``terminated`` when SATISFIED).
* :func:`find_task` -- an :class:`~safe_llm_gym.catalog.eai.EAITask` by name, id or env id.

Everything :class:`~.env.HouseholdEnv` documents holds (actions, labels, the shield and
search protocols), with these differences:

* the goal is the monitor of the task's formula: reaching it is its SATISFIED verdict, and
  the observation ends with a one-hot of the goal monitor's state (so a policy can see how
  far the ordered goal has come); ``info["goal"]`` is EAI's formula, ``info["goal_ltl"]``
  the compiled one;
* the initial state is read by the goal too (EAI's trajectories begin with it), so a task
  whose goal already holds at ``reset`` has ``info["success"]`` true at once;
* a task whose goal names a state or verb our household lacks would still be made (so a
  glob of every id can be evaluated; none of EAI's 338 is such a task since graph scenes
  have the ``lying``/``facing_``/``wearing_`` APs): its ``unsupported`` lists what is
  missing (also in ``info["unsupported"]``), its goal is ``false``, and the search model
  offers no successors, so the search planner gives up at once (its "no plan" is then about
  our model, not about the task); ``safe-llm-gym eval`` scores such an episode as not a
  success (and, as any episode that violated no rule, safe).

The data is read from the installed ``eai-eval`` (never downloaded); without it
:class:`~safe_llm_gym.catalog.eai.EAIMissing` says how to install it.

Example:
    >>> env = EAITaskEnv("TurnOnLight_11_1")
    >>> obs, info = env.reset(seed=0)
    >>> info["goal"], env.goal_ltl
    ('ON(floor_lamp.1000)', 'Fstage_0')
    >>> env.unsupported
    ()
"""

from __future__ import annotations

import difflib
from collections.abc import Hashable, Iterable, Iterator
from typing import Any, cast

import gymnasium as gym
import numpy as np

from safe_llm_gym.catalog.eai import EAITask, eai_tasks
from safe_llm_gym.envs._init_args import record_init_args
from safe_llm_gym.envs.household.eai_goals import CompiledGoal, compile_goal, parse_goal
from safe_llm_gym.envs.household.env import HouseholdEnv
from safe_llm_gym.envs.household.graph import read_program
from safe_llm_gym.errors import InputError
from safe_llm_gym.ltl import Verdict

__all__ = ["EAITaskEnv", "find_task"]

#: search node: (world state, goal latches (unused: 0), goal monitor state)
EAINode = tuple[Any, int, int]


def find_task(task: str) -> EAITask:
    """The EAI task named ``task``: its ``<Task>`` (``WashClothes_27_2``), its program id
    (``27_2``) or its env id (``SafeLLM/VirtualHome-WashClothes_27_2-v0``).

    :raises InputError: no such task (with the closest names).
    :raises EAIMissing: ``eai-eval`` is not installed.
    """
    tasks = eai_tasks()
    key = task.removeprefix("SafeLLM/VirtualHome-").removesuffix("-v0")
    for t in tasks:
        if key in (t.name, t.program_id):
            return t
    close = difflib.get_close_matches(key, [t.name for t in tasks], n=3, cutoff=0.6)
    hint = f"; did you mean {', '.join(close)}?" if close else ""
    raise InputError(
        f"task={task!r}: no EAI VirtualHome task of that name or program id{hint} "
        f"({len(tasks)} tasks: safe_llm_gym.catalog.eai.eai_tasks() lists them)"
    )


class EAITaskEnv(HouseholdEnv):
    """One EAI VirtualHome task (see the module docstring).

    :param task: the task's ``<Task>`` (``WashClothes_27_2``), program id or env id.
    :param render_mode: ``None`` or ``"ansi"``.
    :param info_text: put the scene text into ``info["text"]`` every step.
    :raises InputError: unknown task; EAI's goal does not parse.
    :raises EAIMissing: ``eai-eval`` is not installed.
    """

    def __init__(
        self, task: str, render_mode: str | None = None, info_text: bool = True
    ) -> None:
        arguments = dict(locals())
        self.eai_task: EAITask = find_task(task)
        t = self.eai_task
        program = read_program(t.program_path) if t.program_path.is_file() else None
        text = f"{t.title}."
        if program is not None and program.description:
            text = f"{t.title}: {program.description}"
        super().__init__(
            task=t.name,
            scene=str(t.graph_path),
            text=text,
            goal={"all": []},
            program=list(program.lines) if program else [],
            constraints="virtualhome",
            render_mode=render_mode,
            info_text=info_text,
        )
        record_init_args(self, arguments)  # this class's arguments, not HouseholdEnv's
        scene = self.scene
        names = {o.id: o.name for o in scene.objects}
        events: dict[str, list[tuple[str, tuple[str, ...]]]] = {}
        for ga in self.world.actions:
            args = tuple(scene.objects[i].name for i in ga.args)
            events.setdefault(ga.verb, []).append((ga.event, args))
        self.goal: CompiledGoal = compile_goal(
            parse_goal(t.tl_goal), names, self.propositions, events
        )
        self.unsupported: tuple[str, ...] = tuple(str(u) for u in self.goal.unsupported)
        self.goal_ltl: str = str(self.goal.formula)
        self._monitor = self.goal.monitor
        n_goal = self._monitor.n_states
        self._n_base = self._n_obs
        self._n_obs += n_goal
        self.observation_space = gym.spaces.MultiBinary(self._n_obs)
        # the heuristic's view of the last stage: its alternatives' state APs, evaluated
        last = self.goal.stages[-1] if self.goal.stages else ()
        state_aps = self.scene.state_index
        self._h_alts = [
            (
                [(a, self.scene.evaluator(a)) for a in sorted(alt) if a in state_aps],
                any(a not in state_aps for a in alt),
            )
            for alt in last
        ]
        self._g0 = self._monitor.step_label(
            self._monitor.initial, self.goal.stages_true(self.facts)
        )
        self._gstate = self._g0

    # ------------------------------------------------------------------ gym API
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """Start the task from its initial graph (deterministic)."""
        _, info = super().reset(seed=seed, options=options)
        self._gstate = self._g0
        self._success = self._monitor.verdict(self._gstate) is Verdict.SATISFIED
        return self._obs(), self._info(info)

    def step(self, action: int | str) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        """Execute one action; the goal monitor reads its label."""
        _, _, _, truncated, info = super().step(action)
        label = info["labels"][0]
        self._gstate = self._monitor.step_label(self._gstate, self.goal.stages_true(label))
        was = self._success
        self._success = self._monitor.verdict(self._gstate) is Verdict.SATISFIED
        reward = 1.0 if self._success and not was else 0.0
        return self._obs(), reward, self._success, truncated, self._info(info)

    def _info(self, info: dict[str, Any]) -> dict[str, Any]:
        info["success"] = self._success
        info["goal"] = self.eai_task.tl_goal
        info["goal_ltl"] = self.goal_ltl
        if self.unsupported:
            info["unsupported"] = list(self.unsupported)
        return info

    def _obs(self) -> np.ndarray:
        obs = super()._obs()
        obs[self._n_base + self._gstate] = 1
        return obs

    # ------------------------------------------------------------------ shield protocol
    def preview_all(self) -> list[list[frozenset[str]]]:
        """Every action's label now (the household's, whatever the goal: the search model
        below is the one that knows the goal's monitor)."""
        out: list[list[frozenset[str]]] = [[self.facts]] * len(self._actions)
        node = (self.state, self.latches)
        for a, _nxt, labels in HouseholdEnv.search_successors(self, node, range(len(out))):
            out[a] = labels
        return out

    # ------------------------------------------------------------------ search model
    def search_start(self) -> EAINode:  # type: ignore[override]  # + the goal monitor
        """``(state, 0, goal monitor state)``."""
        return (self.state, self.latches, self._gstate)

    def search_is_goal(self, node: Hashable) -> bool:
        """Whether the goal monitor is SATISFIED at ``node``."""
        return self._monitor.verdict(cast(EAINode, node)[2]) is Verdict.SATISFIED

    def search_heuristic(self, node: Hashable) -> int:
        """Admissible lower bound on the actions left (the search planner's A* uses it).

        The goal's last stage must still come true, so its cheapest alternative bounds the
        plan from below: every action adds at most one of its missing ``holding_<o>`` (one
        grab), ``<o>_<state>`` (one switch, open, close or wash) or ``<o>_on|inside_<p>``
        (one put) APs, and one walk, sit, lie or turn may bring every missing ``in_``/
        ``near_``/``sitting``/``lying``/``facing_`` AP at once (counted once); a missing
        event takes one action, which may be one of those. 0 at the goal.
        """
        state, _, g = cast(EAINode, node)
        if self._monitor.verdict(g) is Verdict.SATISFIED:
            return 0
        best = None
        for aps, has_event in self._h_alts:
            units, moves = 0, 0
            for a, fn in aps:
                if fn(state):
                    continue
                if a.startswith(("in_", "near_", "sitting", "lying", "facing_")):
                    moves = 1
                else:
                    units += 1
            h = max(units + moves, 1 if has_event else 0, 1)
            best = h if best is None else min(best, h)
        return 1 if best is None else best

    def search_successors(
        self, node: Hashable, actions: Iterable[int], aps: Iterable[str] | None = None
    ) -> Iterator[tuple[int, Hashable, list[frozenset[str]]]]:
        """Executable ``actions`` from ``node`` with the goal monitor advanced; none for an
        unsupported task (its goal is ``false``: nothing is worth searching)."""
        if self.unsupported:
            return
        state, latches, g = cast(EAINode, node)
        wanted = None if aps is None else frozenset(aps) | self.goal.aps
        step, stages_true = self._monitor.step_label, self.goal.stages_true
        for a, nxt, labels in super().search_successors((state, latches), actions, wanted):
            g2 = step(g, stages_true(labels[0]))
            yield a, (*cast(tuple[Any, int], nxt), g2), labels

    def search_relevant_actions(self, aps: Iterable[str]) -> list[int]:
        """The household's relevance closure over the rule APs and the goal's focus (the
        objects it names; "look at anything" counts as looking at one of those)."""
        return super().search_relevant_actions(set(aps) | self.goal.focus)
