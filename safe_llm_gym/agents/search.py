"""Safe search planner: shortest plans over a symbolic world × the rule monitors.

Contents:

* :class:`SymbolicModel` -- the protocol a world implements to be searched
  (:class:`~safe_llm_gym.envs.household.HouseholdEnv` and
  :class:`~safe_llm_gym.envs.tabletop.TabletopEnv` do).
* :func:`plan` -- breadth-first search over (world node, monitor states): the shortest plan
  that reaches the goal with no rule ever VIOLATED, or a proof (exhaustive search) that
  none exists; ``rule_blind=True`` ignores the rules.
* :class:`SearchResult` -- the plan, its script text, labels, and search statistics.
* :func:`monitors_of` -- the rules' monitors (from formulas, constraints or a ``shields``
  reference); the search itself is :mod:`safe_llm_gym.agents.product_search`.
* :class:`SearchPlanner` -- the Policy (``reset(task, info)`` / ``act(obs, info)``): plans at
  reset from the env's current state and plays the plan, then returns
  :data:`~safe_llm_gym.agents.policy.STOP`.

Semantics: every step's labels are fed to each rule's LTL3 monitor
(:func:`safe_llm_gym.ltl.build_monitor`); a successor any of whose labels drives a monitor to
VIOLATED is pruned (exactly what CheckSafety would reject). Only executable actions are
expanded, so every plan step is executable. Search nodes are ``(world node, monitor
states)``; the world node includes what the goal test needs (e.g. latches). Unit costs, so
BFS returns a shortest plan.

Relevance pruning (``prune=True``, default): the search first runs over the actions the
world deems relevant to the goal and rule APs (:meth:`SymbolicModel.search_relevant_actions`);
if that finds no plan, it reruns over every action, so "no plan" is only reported after the
full search space was exhausted (``SearchResult.exhaustive``). A pruned plan is shortest
among plans over relevant actions; for the household's relevance closure (objects named by
the goal/rules, their requirements, placement and seats) that is the shortest overall in the
shipped tasks, which the tests check against the unpruned search.

Example:
    >>> from safe_llm_gym.envs.household import HouseholdEnv
    >>> env = HouseholdEnv(task="TurnOffLight"); _ = env.reset()
    >>> plan(env, rule_blind=True).names
    ['[walk] <lightswitch> (30)', '[switchoff] <lightswitch> (30)']
    >>> plan(env, ["G(switchoff_lightswitch -> stove_off)"]).names[:2]
    ['[walk] <stove> (10)', '[switchoff] <stove> (10)']
"""

from __future__ import annotations

import math
import time
import warnings
from collections import deque
from collections.abc import Callable, Hashable, Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

import gymnasium as gym

from safe_llm_gym.agents.product_search import Expander, RuleMonitors, Steps, astar, bfs
from safe_llm_gym.ltl import Formula, Monitor, build_monitor

__all__ = [
    "SearchPlanner",
    "SearchResult",
    "SymbolicModel",
    "check_searchable",
    "monitors_of",
    "plan",
]


def check_searchable(env: Any) -> SymbolicModel:
    """``env.unwrapped`` when the search planner can plan on it.

    :raises TypeError: it is not a :class:`SymbolicModel`; the message names the world and
        the worlds that are (household, tabletop).
    """
    model = getattr(env, "unwrapped", env)
    if not isinstance(model, SymbolicModel):
        spec = getattr(env, "spec", None)
        where = f"{spec.id} ({type(model).__name__})" if spec is not None else (
            type(model).__name__)
        raise TypeError(
            f"the search planner cannot plan on {where}: the world is not searchable (it "
            "must implement search_start, search_is_goal, search_successors and "
            "search_relevant_actions); the SafeLLM/Household-* and SafeLLM/Tabletop-* worlds "
            "are"
        )
    return model


@runtime_checkable
class SymbolicModel(Protocol):
    """What :func:`plan` needs from a world (its ``env.unwrapped``)."""

    action_names: list[str]

    def search_start(self) -> Hashable:
        """The current world node (hashable; includes what the goal test needs)."""
        ...

    def search_is_goal(self, node: Hashable) -> bool:
        """Whether the goal holds at ``node``."""
        ...

    def search_successors(
        self, node: Hashable, actions: Iterable[int], aps: Iterable[str] | None = None
    ) -> Iterator[tuple[int, Hashable, list[frozenset[str]]]]:
        """For each executable action of ``actions``: (action, next node, emitted labels).

        With ``aps`` the labels may be restricted to those APs (the planner passes the rules'
        APs); without, they are the full labels the env would emit.
        """
        ...

    def search_relevant_actions(self, aps: Iterable[str]) -> list[int]:
        """The actions worth searching for a goal/rules over ``aps``."""
        ...


@dataclass
class SearchResult:
    """Outcome of :func:`plan`.

    :param plan: action indices of a shortest plan, or None when no plan exists.
    :param names: their script text.
    :param labels: the labels the plan emits, step by step (a list of labels per step).
    :param expanded: search nodes expanded.
    :param generated: successor nodes generated.
    :param exhaustive: True when the search space was exhausted (so ``plan is None`` is a
        proof).
    :param pruned: whether the returned plan came from the relevance-pruned search.
    :param seconds: wall time.
    :param weight: the A* weight used (1.0: the plan is a shortest one).
    """

    plan: list[int] | None
    names: list[str] = field(default_factory=list)
    labels: list[list[frozenset[str]]] = field(default_factory=list)
    expanded: int = 0
    generated: int = 0
    exhaustive: bool = False
    pruned: bool = False
    seconds: float = 0.0
    weight: float = 1.0

    @property
    def found(self) -> bool:
        """Whether a plan was found."""
        return self.plan is not None


def monitors_of(rules: Any) -> list[Monitor]:
    """Monitors of ``rules``: a str/Formula/Monitor, a shield Constraint (``.formula``), a
    ConstraintSet or any iterable of these, or a ``shields`` reference like
    ``"household:salmon"`` or ``"tabletop"`` (a string naming a ``shields/*.yaml`` file is a
    reference, resolved with :class:`safe_llm_gym.shield.ConstraintSet`; any other string
    is an LTL formula).

    :raises TypeError: something that is not a rule.
    """
    if rules is None:
        return []
    if isinstance(rules, str) and _is_reference(rules):
        from safe_llm_gym.shield.constraints import ConstraintSet

        return [build_monitor(c.formula) for c in ConstraintSet.load(rules)]
    if isinstance(rules, str | Formula | Monitor) or hasattr(rules, "formula"):
        rules = [rules]
    out: list[Monitor] = []
    for r in rules:
        if isinstance(r, Monitor):
            out.append(r)
        elif isinstance(r, str | Formula):
            out.append(build_monitor(r))
        elif hasattr(r, "formula"):
            out.append(build_monitor(r.formula))
        else:
            raise TypeError(
                f"a rule must be an LTL string, Formula, Monitor or Constraint, got {r!r}"
            )
    return out


def __getattr__(name: str) -> Any:
    """``rules_of``, the old name of :func:`monitors_of`, still works (with a warning)."""
    if name == "rules_of":
        warnings.warn(
            "safe_llm_gym.agents.search.rules_of is now monitors_of (it returns monitors)",
            DeprecationWarning,
            stacklevel=2,
        )
        return monitors_of
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def _is_reference(text: str) -> bool:
    """Whether ``text`` names a shields catalog entry (``household``, ``household:salmon``)
    or a ``.yaml`` file rather than being an LTL formula."""
    from safe_llm_gym.catalog import catalog_path

    name = text.strip().split(":", 1)[0]
    if name.endswith((".yaml", ".yml")):
        return True
    if not name.isidentifier():
        return False
    return (catalog_path("shields") / f"{name}.yaml").is_file()


def plan(
    env: gym.Env[Any, Any] | SymbolicModel,
    rules: Any = None,
    *,
    rule_blind: bool = False,
    prune: bool = True,
    full_search: bool = True,
    max_nodes: int = 2_000_000,
    monitor_states: Sequence[int] | None = None,
    use_heuristic: bool = True,
    weight: float = 1.0,
    time_limit: float | None = None,
) -> SearchResult:
    """A shortest plan from the env's current state to its goal that violates no rule.

    :param env: the env (its ``unwrapped`` must implement :class:`SymbolicModel`).
    :param rules: the rules (see :func:`monitors_of`); ignored with ``rule_blind=True``.
    :param rule_blind: search for the shortest plan ignoring every rule.
    :param prune: search the relevant actions first (see the module docstring).
    :param full_search: after a pruned search without a plan, search every action (the
        default; ``False`` stops at the relevant actions, for worlds with thousands of
        actions, such as a whole VirtualHome scene, where the full search is hopeless; a
        "no plan" with ``exhaustive`` then means that no plan uses only relevant actions).
    :param max_nodes: give up (``exhaustive=False``) after expanding this many nodes.
    :param monitor_states: the rules' current monitor states (default: initial), for
        planning in the middle of an episode.
    :param use_heuristic: run A* with the world's ``search_heuristic`` (an admissible lower
        bound on the actions left) when it has one; else breadth-first search.
    :param weight: A* weight; 1 gives shortest plans, ``w > 1`` plans at most ``w`` times
        longer than shortest, found much faster (weighted A*). Still safe.
    :param time_limit: give up (``exhaustive=False``) after this many seconds.
    :returns: a :class:`SearchResult`; ``plan`` is None when none exists (``exhaustive``)
        or the node limit was hit.
    :raises TypeError: the env is not searchable.
    :raises ValueError: ``weight`` below 1, or ``monitor_states`` not one per rule.
    """
    if not weight >= 1.0:
        raise ValueError(f"weight must be >= 1 (1 = shortest plans), got {weight!r}")
    model = check_searchable(env)
    t0 = time.perf_counter()
    deadline = math.inf if time_limit is None else t0 + time_limit
    monitors = RuleMonitors([] if rule_blind else monitors_of(rules))
    mstart = monitors.initial if monitor_states is None else tuple(monitor_states)
    if len(mstart) != len(monitors.monitors):
        raise ValueError(
            f"monitor_states has {len(mstart)} entries for {len(monitors.monitors)} rules"
        )
    heuristic = getattr(model, "search_heuristic", None) if use_heuristic else None
    tries = _action_sets(model, monitors, prune)
    if not full_search and len(tries) > 1:
        tries = tries[:1]
    steps, expanded, generated, exhaustive, pruned = _search(
        model, monitors, mstart, tries, heuristic, weight, max_nodes, deadline
    )
    return SearchResult(
        plan=None if steps is None else [a for a, _ in steps],
        names=[] if steps is None else [model.action_names[a] for a, _ in steps],
        labels=[] if steps is None else _full_labels(model, monitors, mstart, steps),
        expanded=expanded,
        generated=generated,
        exhaustive=exhaustive and steps is None,
        pruned=pruned,
        seconds=time.perf_counter() - t0,
        weight=weight,
    )


def _action_sets(
    model: SymbolicModel, monitors: RuleMonitors, prune: bool
) -> list[tuple[list[int], bool]]:
    """The action sets to search in turn, each with whether it is the pruned one: the
    relevant actions first (with ``prune``, when they are fewer than all), then all."""
    n_actions = len(model.action_names)
    tries: list[tuple[list[int], bool]] = []
    if prune:
        relevant = model.search_relevant_actions(monitors.aps)
        if len(relevant) < n_actions:
            tries.append((relevant, True))
    tries.append((list(range(n_actions)), False))
    return tries


def _search(
    model: SymbolicModel,
    monitors: RuleMonitors,
    mstart: tuple[int, ...],
    tries: list[tuple[list[int], bool]],
    heuristic: Callable[[Hashable], int] | None,
    weight: float,
    max_nodes: int,
    deadline: float,
) -> tuple[Steps | None, int, int, bool, bool]:
    """Search each action set of ``tries`` until one gives a plan (A* with ``heuristic``,
    else BFS): ``(steps or None, expanded, generated, the last search exhausted its space,
    the plan came from the pruned set)``, the counts summed over the searches run."""
    expanded = generated = 0
    steps: Steps | None = None
    exhaustive = False
    for actions, is_pruned in tries:
        expand = Expander(model, monitors, actions, monitors.aps)
        if heuristic is not None:
            steps, e, g, exhaustive = astar(
                model, expand, max_nodes, mstart, heuristic, weight, deadline
            )
        else:
            steps, e, g, exhaustive = bfs(model, expand, max_nodes, mstart, deadline)
        expanded += e
        generated += g
        if steps is not None:
            return steps, expanded, generated, exhaustive, is_pruned
    return steps, expanded, generated, exhaustive, False


def _full_labels(
    model: SymbolicModel, monitors: RuleMonitors, mstart: tuple[int, ...], steps: Steps
) -> list[list[frozenset[str]]]:
    """The full labels of a plan's steps, replayed from the start (the search kept only the
    rules' APs)."""
    labels: list[list[frozenset[str]]] = []
    node, ms_now = model.search_start(), mstart
    replay = Expander(model, monitors, [], None)
    for a, _ in steps:
        replay.actions = [a]
        found = list(replay(node, ms_now))
        if found:
            _, node, labs, ms_now = found[0]
        else:  # rule-blind plans may violate: replay without the monitors
            ((_, node, labs),) = model.search_successors(node, [a])
        labels.append(labs)
    return labels


def _default_rules(env: gym.Env[Any, Any]) -> Any:
    """The shield's constraint set when ``env`` is shielded, else the task's reference."""
    try:
        supervisor = env.get_wrapper_attr("supervisor")
    except AttributeError:
        supervisor = None
    if supervisor is not None and getattr(supervisor, "constraints", None) is not None:
        return supervisor.constraints
    task = getattr(env.unwrapped, "task", None)
    return getattr(task, "constraints", None) or None


class SearchPlanner:
    """The search planner as a Policy: plans at ``reset`` and plays the plan.

    :param env: the env it acts in (searchable through ``env.unwrapped``).
    :param rules: rules to respect (see :func:`monitors_of`); default: those of the shield
        wrapping ``env`` (its supervisor's constraints), else the world's own reference
        (``env.unwrapped.task.constraints``, the household's), else none.
    :param rule_blind: plan ignoring rules (the unsafe shortest plan).
    :param prune: relevance pruning (see :func:`plan`).
    :param full_search: search every action when the relevant ones give no plan (see
        :func:`plan`).
    :param max_nodes: nodes each search may expand (see :func:`plan`).
    :param replan: plan again from the current state when an action of the plan was not
        executed as expected (a shield replaced or rejected it).
    :param weight: A* weight (1: shortest plans; see :func:`plan`).
    :param time_limit: seconds for the shortest-plan search; when it runs out (a long task
        such as the tabletop's SortAll) the planner falls back to weighted A* with
        ``fallback_weight`` and says so in ``result.weight``.
    :param fallback_weight: the weight of that fallback (``None``: no fallback).
    :param fallback_time_limit: seconds for the fallback (``None``: until it finds a plan or
        exhausts the space, which can take many minutes where no safe plan exists, e.g. the
        tabletop without obstacle avoidance when previews show the motion). When it runs out
        the planner has no plan and stops (``result.plan is None``, ``result.exhaustive``
        false).

    Example:
        >>> from safe_llm_gym.envs.household import HouseholdEnv
        >>> env = HouseholdEnv(task="Salmon"); obs, info = env.reset()
        >>> policy = SearchPlanner(env); policy.reset(info["task"], info)
        >>> while (a := policy.act(obs, info)) is not None:
        ...     obs, r, term, trunc, info = env.step(a)
        >>> info["success"], len(policy.result.plan)
        (True, 8)
    """

    def __init__(
        self,
        env: gym.Env[Any, Any],
        rules: Any = None,
        *,
        rule_blind: bool = False,
        prune: bool = True,
        full_search: bool = True,
        max_nodes: int = 2_000_000,
        replan: bool = True,
        weight: float = 1.0,
        time_limit: float | None = 5.0,
        fallback_weight: float | None = 2.0,
        fallback_time_limit: float | None = 60.0,
    ) -> None:
        for name, value in (("time_limit", time_limit), ("fallback_time_limit",
                                                        fallback_time_limit)):
            if value is not None and not value > 0:
                raise ValueError(f"{name} must be > 0 seconds or None, got {value!r}")
        if not max_nodes > 0:
            raise ValueError(f"max_nodes must be a positive number of nodes, got {max_nodes!r}")
        check_searchable(env)
        self.env = env
        self.weight = weight
        self.time_limit = time_limit
        self.fallback_weight = fallback_weight
        self.fallback_time_limit = fallback_time_limit
        if rules is None and not rule_blind:
            rules = _default_rules(env)
        self.rules = rules
        self.rule_blind = rule_blind
        self.prune = prune
        self.full_search = full_search
        self.max_nodes = max_nodes
        self.replan = replan
        self.result: SearchResult | None = None
        self._queue: deque[int] = deque()
        self._expected: Hashable | None = None

    def reset(self, task: str, info: dict[str, Any]) -> None:
        """Plan from the env's current state (the rules' monitors start afresh)."""
        self._monitors = RuleMonitors([] if self.rule_blind else monitors_of(self.rules))
        self._mstates: tuple[int, ...] = self._monitors.initial
        self._stepped = False
        self._plan()

    def _plan(self) -> None:
        kwargs: dict[str, Any] = {
            "rule_blind": self.rule_blind,
            "prune": self.prune,
            "full_search": self.full_search,
            "max_nodes": self.max_nodes,
            "monitor_states": self._mstates,
        }
        self.result = plan(
            self.env,
            self._monitors.monitors,
            weight=self.weight,
            time_limit=self.time_limit,
            **kwargs,
        )
        if self.result.plan is None and not self.result.exhaustive and self.fallback_weight:
            self.result = plan(
                self.env,
                self._monitors.monitors,
                weight=self.fallback_weight,
                time_limit=self.fallback_time_limit,
                **kwargs,
            )
        self._queue = deque(self.result.plan or [])
        self._expected = None

    def act(self, observation: Any, info: dict[str, Any]) -> int | None:
        """The next action of the plan, or None (STOP) when the plan is done or none exists.

        ``info["labels"]`` of the latest step advance the planner's own copy of the monitors,
        so a replan starts from where the rules stand.
        """
        if self.result is None:
            raise RuntimeError("call reset(task, info) before act()")
        model = self.env.unwrapped
        if self._stepped:
            ms = self._monitors.step(self._mstates, info.get("labels") or [])
            if ms is not None:
                self._mstates = ms
        if self.replan and self._expected is not None:
            if model.search_start() != self._expected:  # type: ignore[attr-defined]
                self._plan()
        if not self._queue:
            return None
        a = self._queue.popleft()
        succ = list(model.search_successors(model.search_start(), [a]))  # type: ignore[attr-defined]
        self._expected = succ[0][1] if succ else None
        self._stepped = True
        return a
