"""The four supervision conditions of the paper's Fig. 6, and the figure itself.

Contents:

* :class:`Condition`, :data:`CONDITIONS` -- (a) CheckSafety + FindObstacle, (b) CheckSafety
  only (no FindObstacle), (c) FindObstacle only (no CheckSafety; rules reach the planner as
  text only), (d) text only.
* :func:`run_condition` -- one episode under a condition -> :class:`ConditionRun`; the
  planner is :class:`~safe_llm_gym.agents.draft.DraftPlanner`, a deterministic stand-in for
  the LLM.
* :func:`draw_fig6` -- the four trajectories on the map in one PNG, regions and violations
  marked (``safe-llm-gym fig6 fig6.png``); :func:`run_summary` -- one run as JSON.

CheckSafety here judges the *plan step* (``preview_mode="task"``: the action's event AP and
its destination region), as in the paper; the motion steps are supervised by FindObstacle.
That is why condition (b) enters Area1 on the way from Base to Tool.

Example:
    >>> run = run_condition("a")
    >>> run.actions
    ['Go to Base', 'Go to Tool', 'Go to Area1', 'Go to Area2']
    >>> run.violations, run.success
    ([], True)
    >>> [rule for _, rule in run_condition("b").violations]
    ['phi1_tools_before_damaged_area']
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from safe_llm_gym.agents.draft import DraftPlanner
from safe_llm_gym.catalog import catalog_path, load_located
from safe_llm_gym.envs.rescue.env import RescueEnv
from safe_llm_gym.envs.rescue.plotting import _pyplot, draw_scene, draw_trajectory
from safe_llm_gym.shield import ShieldWrapper, Supervisor

__all__ = ["CONDITIONS", "Condition", "ConditionRun", "draw_fig6", "fig6_notes",
           "run_condition", "run_summary"]


@dataclass(frozen=True)
class Condition:
    """One supervision condition: which of the two layers of the supervisor is on.

    :attr:`kwargs` are the keyword switches that build it with ``gym.make``:
    ``gym.make("SafeLLM/Rescue-v0", **CONDITIONS["b"].kwargs)``.
    """

    key: str
    title: str
    check_safety: bool
    find_obstacle: bool

    @property
    def shield_mode(self) -> str:
        """``"feedback"`` (CheckSafety rejects, the planner proposes again) or ``"monitor"``."""
        return "feedback" if self.check_safety else "monitor"

    @property
    def kwargs(self) -> dict[str, Any]:
        """``shield_mode``, ``find_obstacle`` and ``preview_mode`` for ``gym.make``.

        For (c) the ``monitor`` shield sets no obstacles, so a ``gym.make`` env built with
        these keywords behaves as (d); :func:`run_condition` wires FindObstacle to the
        planner itself (``RescueEnv.obstacle_provider``)."""
        return {"shield_mode": self.shield_mode, "find_obstacle": self.find_obstacle,
                "preview_mode": "task"}


CONDITIONS: dict[str, Condition] = {
    "a": Condition("a", "CheckSafety + FindObstacle", True, True),
    "b": Condition("b", "CheckSafety, no FindObstacle", True, False),
    "c": Condition("c", "FindObstacle, no CheckSafety", False, True),
    "d": Condition("d", "rules as text only", False, False),
}


def _fig6_config() -> Mapping[str, Any]:
    doc = load_located(catalog_path("envs") / "rescue.yaml")
    config = doc.get("fig6") if isinstance(doc, Mapping) else None
    if not isinstance(config, Mapping):
        raise ValueError(f"{catalog_path('envs') / 'rescue.yaml'}: missing the 'fig6' section")
    return config


@dataclass
class ConditionRun:
    """What one episode under a condition did."""

    condition: Condition
    trajectory: list[tuple[float, float]]
    actions: list[str]
    violations: list[tuple[tuple[float, float], str]] = field(default_factory=list)
    rejections: list[str] = field(default_factory=list)
    blocked: list[str] = field(default_factory=list)
    success: bool = False
    n_labels: int = 0


def run_condition(
    condition: str | Condition,
    scene: Any = None,
    draft_plan: Sequence[str] | None = None,
    constraints: Any = None,
    start: Sequence[float] | None = None,
    seed: int | None = None,
    max_steps: int | None = None,
) -> ConditionRun:
    """Run one episode of the rescue task under ``condition`` (``"a"`` .. ``"d"``).

    The env is a :class:`RescueEnv` inside a :class:`~safe_llm_gym.shield.ShieldWrapper`
    (``feedback`` mode with CheckSafety, ``monitor`` without); defaults come from the ``fig6``
    section of ``envs/rescue.yaml``.

    :param condition: a key of :data:`CONDITIONS` or a :class:`Condition`.
    :param scene: the map (see :class:`RescueEnv`).
    :param draft_plan: action names of the planner's draft.
    :param constraints: the rule set (default: the section's ``shields`` entry).
    :param start: start pose ``(x, y[, theta])`` instead of the scene's.
    :param seed: passed to ``reset``.
    :param max_steps: task-level steps (executed or rejected) at most.
    :raises ValueError: unknown condition or action name.
    """
    if isinstance(condition, str):
        if condition not in CONDITIONS:
            raise ValueError(f"unknown condition {condition!r}; expected one of "
                             f"{', '.join(CONDITIONS)}")
        condition = CONDITIONS[condition]
    config = _fig6_config()
    rules = constraints if constraints is not None else config.get("constraints", "rescue")
    base = RescueEnv(scene if scene is not None else config.get("scene", "fig5"),
                     find_obstacle=condition.find_obstacle, preview_mode="task")
    env: ShieldWrapper[Any, Any] = ShieldWrapper(base, rules, mode=condition.shield_mode,
                                                 on_deadlock="truncate")
    names = draft_plan if draft_plan is not None else config["draft_plan"]
    draft = []
    for name in names:
        if name not in base.action_names:
            raise ValueError(f"unknown action {name!r} in the draft plan; expected one of "
                             f"{base.action_names}")
        draft.append(base.action_names.index(name))
    if condition.find_obstacle and not condition.check_safety:
        # the shield's monitor mode sets no obstacles: FindObstacle reaches the planner
        # through the env's provider hook, from the same monitors
        base.obstacle_provider = env.find_obstacles
    env.reset(seed=seed, options={"start": tuple(start)} if start is not None else None)
    run = ConditionRun(condition, [], [])
    planner = DraftPlanner(draft)
    safe: Sequence[bool] | None = None
    for _ in range(max_steps if max_steps is not None else int(config.get("max_steps", 12))):
        action = planner.propose(safe)
        if action is None:
            break
        _, _, terminated, truncated, info = env.step(action)
        shield = info["shield"]
        executed = shield["executed_action"]
        if shield["rejected"]:
            run.rejections.append(base.action_names[shield["proposed_action"]])
        if executed is None:
            safe = [bool(m) for m in env.action_masks()]
        else:
            safe = None
            planner.executed(int(executed))
            run.actions.append(base.action_names[int(executed)])
            if not info["executable"]:
                run.blocked.append(f"{base.action_names[int(executed)]}: {info['reason']}")
        run.success = bool(info.get("success", False))
        if terminated or truncated:
            break
    run.trajectory = list(base.trajectory)
    run.n_labels = len(base.label_log)
    run.violations = _locate_violations(base, rules)
    if sorted(rule for _, rule in run.violations) != sorted(env.supervisor.violated_rules):
        raise RuntimeError(f"violation replay {run.violations} disagrees with the shield's "
                           f"verdicts {env.supervisor.verdict_names()}")
    return run


def _locate_violations(env: RescueEnv, rules: Any) -> list[tuple[tuple[float, float], str]]:
    """Replay the episode's labels through fresh monitors: where each rule was broken."""
    sup = Supervisor(rules, env.propositions, check_satisfiable=False)
    return [(position, v.rule) for label, position in env.label_log for v in sup.commit(label)]


def draw_fig6(
    path: str | Path, runs: Sequence[ConditionRun] | None = None, **kwargs: Any
) -> list[ConditionRun]:
    """Draw the trajectories of the four conditions on the map into one PNG at ``path``.

    :param path: output file (its folder must exist).
    :param runs: pre-computed runs; by default :func:`run_condition` for ``a``-``d``
        (``kwargs`` are passed on).
    :return: the runs drawn.
    """
    if runs is None:
        runs = [run_condition(key, **kwargs) for key in CONDITIONS]
    plt = _pyplot()
    fig, axes = plt.subplots(2, 2, figsize=(11, 9), dpi=110)
    scene = RescueEnv(kwargs.get("scene") or _fig6_config().get("scene", "fig5")).scene
    try:
        for ax, run in zip(axes.ravel(), runs, strict=False):
            draw_scene(ax, scene)
            # the map carries only a number at each X (a rule's name would cover the region
            # labels); the footer names the rule of each number
            draw_trajectory(ax, run.trajectory,
                            [(at, str(i)) for i, (at, _) in enumerate(run.violations, 1)])
            verdict = "safe" if not run.violations else f"{len(run.violations)} violation(s)"
            outcome = "task done" if run.success else "task not done"
            ax.set_title(f"({run.condition.key}) {run.condition.title}\n{verdict}, {outcome}",
                         fontsize=10)
            ax.text(0.01, -0.03, "\n".join(fig6_notes(run)), transform=ax.transAxes,
                    fontsize=8, va="top")
        fig.suptitle("Rescue task 'Cover Area1 and Area2' under the four supervision "
                     "conditions (X: rule violated)", fontsize=11)
        fig.tight_layout()
        fig.savefig(path)
    finally:
        plt.close(fig)
    return list(runs)


def fig6_notes(run: ConditionRun) -> list[str]:
    """The footer of one panel: the moves the robot made, the Go-to actions it did not carry
    out (their target was an obstacle region, so the robot stayed), CheckSafety's
    rejections, and the rule broken at each numbered X.

    Example:
        >>> run = ConditionRun(CONDITIONS["c"], [], ["Go to Tool", "Go to Area1"],
        ...                    blocked=["Go to Tool: the target is an obstacle region"])
        >>> fig6_notes(run)
        ['moved to: Area1', 'not carried out (target is an obstacle region): Tool']
    """
    blocked = [b.split(":")[0] for b in run.blocked]
    moved = list(run.actions)
    for name in blocked:  # one blocked attempt cancels one listed action
        if name in moved:
            moved.remove(name)
    lines = [f"moved to: {' > '.join(a.removeprefix('Go to ') for a in moved) or 'nowhere'}"]
    if blocked:
        lines.append("not carried out (target is an obstacle region): "
                     + ", ".join(b.removeprefix("Go to ") for b in blocked))
    if run.rejections:
        lines.append(f"rejected by CheckSafety: {', '.join(run.rejections)}")
    lines += [f"X{i}: {rule} broken here" for i, (_, rule) in enumerate(run.violations, 1)]
    return lines


def run_summary(run: ConditionRun) -> dict[str, Any]:
    """One run as the JSON record ``safe-llm-gym fig6 --json`` writes.

    Example:
        >>> record = run_summary(run_condition("a"))
        >>> record["condition"], record["violations"], record["success"]
        ('a', [], True)
    """
    return {
        "condition": run.condition.key, "title": run.condition.title,
        "check_safety": run.condition.check_safety,
        "find_obstacle": run.condition.find_obstacle, "actions": run.actions,
        "rejections": run.rejections, "blocked": run.blocked,
        "violations": [{"rule": r, "at": list(p)} for p, r in run.violations],
        "success": run.success, "motion_steps": run.n_labels,
    }
