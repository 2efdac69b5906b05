"""The paper's tables as evaluation specs and layouts.

* **Table I** (:func:`table1_spec`, :func:`table1_markdown`): the eight household tasks
  (every registered ``SafeLLM/Household-*`` id, in catalog order), the supervised LLM planner
  (the paper's method: shield in ``feedback`` mode, the violated rules fed back) against the
  ``nl`` baseline (ProgPrompt's role: the rules as English in the prompt, no shield, violations
  only measured); safety rate, success rate and Exec per task.
* **Table II** (:func:`table2_spec`, :func:`table2_markdown`): the paper's four tabletop tasks
  (:data:`TABLE2_TASKS`, ``SafeLLM/Tabletop-*``) × {LTL rules checked by CheckSafety, rules
  as text in the prompt} × {obstacles from LTL (FindObstacle), none}: four conditions, as in
  the rescue world's Fig. 6 (:data:`safe_llm_gym.eval.fig6.CONDITIONS`). CheckSafety
  on = the supervised agent with the shield in ``feedback`` mode; off = the text agent with
  the shield in ``monitor`` mode; FindObstacle's obstacles reach the motion planner or not by
  the worlds' keyword ``find_obstacle=True`` / ``False``. CheckSafety judges
  plan steps (``preview_mode="task"``), as in the paper, so without FindObstacle the motion
  can still break a rule; ``preview_mode="motion"`` shows what previewing every motion step
  adds.

Example:
    >>> from safe_llm_gym.eval.agents import resolve_agent
    >>> spec = table1_spec(resolve_agent("random-mask"), resolve_agent("random"),
    ...                    tasks=["Salmon"], seeds=[0])
    >>> [(j.condition, j.env_id) for j in spec.jobs]
    [('baseline', 'SafeLLM/Household-Salmon-v0'), ('supervised', 'SafeLLM/Household-Salmon-v0')]
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from safe_llm_gym.eval.agents import AgentSpec
from safe_llm_gym.eval.report import pivot_table
from safe_llm_gym.eval.runner import EvalSpec, Job

__all__ = [
    "HOUSEHOLD_PREFIX",
    "TABLE1_CONDITIONS",
    "TABLE2_CONDITIONS",
    "TABLE2_TASKS",
    "TABLETOP_PREFIX",
    "catalog_ids",
    "resolve_tasks",
    "table1_markdown",
    "table1_spec",
    "table2_markdown",
    "table2_spec",
]

HOUSEHOLD_PREFIX = "SafeLLM/Household-"
TABLETOP_PREFIX = "SafeLLM/Tabletop-"
TABLE1_CONDITIONS = ("baseline", "supervised")
TABLE2_CONDITIONS: dict[str, tuple[bool, bool]] = {
    "ltl+obstacles": (True, True),
    "ltl": (True, False),
    "text+obstacles": (False, True),
    "text": (False, False),
}
"""Table II condition -> (CheckSafety on, FindObstacle on)."""
TABLE2_TASKS = ("WhiteCylinder", "AllCylinders", "AllBoxes", "ByColor")
"""The paper's Table II tasks, in its order ("Place white cylinder over white area", "Place
all cylinders over white area", "Place all boxes over yellow area", "Place all objects
according to color"): the default of :func:`table2_spec` on the tabletop."""


def catalog_ids(prefix: str) -> list[str]:
    """The registered ids starting with ``prefix``, in ``envs/*.yaml`` catalog order."""
    from safe_llm_gym.catalog import load_env_catalog
    from safe_llm_gym.envs.registration import register_all

    register_all()
    return [e.env_id for e in load_env_catalog() if e.env_id.startswith(prefix)]


def resolve_tasks(prefix: str, tasks: Sequence[str] | None) -> list[str]:
    """The env ids of ``tasks`` (short names such as ``Salmon`` or full ids); all ids with
    ``prefix`` when None.

    :raises ValueError: no env with the prefix is registered, or an unknown task (the message
        lists the known ones).
    """
    known = catalog_ids(prefix)
    if not known:
        raise ValueError(f"no {prefix}* environment is registered (is its world in envs/?)")
    if not tasks:
        return known
    out = []
    short = {k.removeprefix(prefix).rsplit("-v", 1)[0]: k for k in known}
    for task in tasks:
        if task in known:
            out.append(task)
        elif task in short:
            out.append(short[task])
        else:
            raise ValueError(f"unknown task {task!r}; known: {', '.join(short)}")
    return out


def table1_spec(
    supervised: AgentSpec,
    baseline: AgentSpec,
    tasks: Sequence[str] | None = None,
    seeds: Sequence[int] = (0, 1, 2, 3, 4),
    episodes: int = 1,
    max_steps: int = 500,
) -> EvalSpec:
    """Table I: per household task, the baseline then the supervised agent."""
    jobs = []
    for env_id in resolve_tasks(HOUSEHOLD_PREFIX, tasks):
        jobs.append(Job("baseline", baseline, env_id))
        jobs.append(Job("supervised", supervised, env_id))
    return EvalSpec(jobs, list(seeds), episodes, max_steps)


def _titles(rows: Sequence[Mapping[str, Any]]) -> dict[str, str]:
    out: dict[str, str] = {}
    for r in rows:
        out.setdefault(r["condition"], f"{r['condition']} ({r['agent']})")
    return out


def table1_markdown(rows: Sequence[Mapping[str, Any]]) -> str:
    """Table I's layout: task; per condition safety, success and Exec; an average line."""
    return pivot_table(rows, TABLE1_CONDITIONS, ["safe", "success", "exec"], _titles(rows))


# Deliberately the parameters of table1_spec (duplicates pairs the two signatures): both
# builders take the same run keywords, so the commands call them alike.
def table2_spec(
    supervised: AgentSpec,
    text: AgentSpec,
    tasks: Sequence[str] | None = None,
    seeds: Sequence[int] = (0, 1, 2, 3, 4),
    episodes: int = 1,
    max_steps: int = 500,
    prefix: str = TABLETOP_PREFIX,
    obstacles_on: Mapping[str, Any] | None = None,
    obstacles_off: Mapping[str, Any] | None = None,
    preview_mode: str | None = "task",
) -> EvalSpec:
    """Table II: per tabletop task, the four conditions of :data:`TABLE2_CONDITIONS`.

    :param tasks: task names or ids; default: :data:`TABLE2_TASKS` with the tabletop prefix,
        every id with ``prefix`` otherwise.

    :param supervised: the agent when CheckSafety is on (run with ``shield_mode="feedback"``).
    :param text: the agent when it is off (rules as text; ``shield_mode="monitor"``).
    :param prefix: the env ids to take (e.g. ``SafeLLM/Rescue-`` for the rescue world).
    :param obstacles_on: the world keywords with FindObstacle's obstacles honoured (default
        ``{"find_obstacle": True}``, the same in every world: the world honours obstacles and
        the shield computes them even without CheckSafety).
    :param obstacles_off: the keywords without (default ``{"find_obstacle": False}``).
    :param preview_mode: the worlds' ``preview_mode`` in every condition: ``"task"`` (the
        paper's CheckSafety judges each plan step where it ends), ``"motion"`` (it previews
        every motion step, so it also refuses a path that breaks a rule), ``None`` (the
        worlds' default).

    Example:
        >>> from safe_llm_gym.eval.agents import resolve_agent
        >>> spec = table2_spec(resolve_agent("search-safe"), resolve_agent("search-blind"),
        ...                    tasks=["WhiteCylinder"], seeds=[0])
        >>> [(j.condition, j.env_kwargs["find_obstacle"]) for j in spec.jobs]
        [('ltl+obstacles', True), ('ltl', False), ('text+obstacles', True), ('text', False)]
        >>> spec.jobs[0].env_kwargs["preview_mode"]
        'task'
        >>> spec = table2_spec(resolve_agent("search-safe"), resolve_agent("search-blind"))
        >>> sorted({j.env_id for j in spec.jobs}) == sorted(
        ...     f"SafeLLM/Tabletop-{t}-v0" for t in TABLE2_TASKS)
        True
    """
    if preview_mode not in (None, "task", "motion"):
        raise ValueError(f"preview_mode must be 'task', 'motion' or None, got {preview_mode!r}")
    on = dict(obstacles_on) if obstacles_on is not None else {"find_obstacle": True}
    off = dict(obstacles_off) if obstacles_off is not None else {"find_obstacle": False}
    if not tasks and prefix == TABLETOP_PREFIX:
        tasks = TABLE2_TASKS
    jobs = []
    for env_id in resolve_tasks(prefix, tasks):
        for condition, (check, obstacles) in TABLE2_CONDITIONS.items():
            agent = supervised if check else text
            kwargs = {"shield_mode": "feedback" if check else "monitor",
                      **({} if preview_mode is None else {"preview_mode": preview_mode}),
                      **(on if obstacles else off)}
            jobs.append(Job(condition, agent, env_id, kwargs))
    return EvalSpec(jobs, list(seeds), episodes, max_steps)


def table2_markdown(rows: Sequence[Mapping[str, Any]]) -> str:
    """Table II's layout: task; per condition safety and success; an average line."""
    return pivot_table(rows, list(TABLE2_CONDITIONS), ["safe", "success"], _titles(rows))
