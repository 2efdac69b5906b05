"""The tabletop plan library (Table II's few-shot material): generated tables and tasks,
their plans, and that the benchmark's table, tasks and rules never leak into it."""

from __future__ import annotations

import pytest

from safe_llm_gym.agents.llm.library import (
    PlanExample,
    build_tabletop_library,
    load_library,
    word_pairs,
)
from safe_llm_gym.agents.llm.rules import parse_aps
from safe_llm_gym.envs.tabletop import TabletopEnv
from safe_llm_gym.envs.tabletop.env import load_tabletop
from safe_llm_gym.envs.tabletop.generate import (
    FAMILIES,
    generated_tables,
    generated_tasks,
)
from safe_llm_gym.ltl.monitor import Verdict, build_monitor
from safe_llm_gym.shield.constraints import ConstraintSet

BENCH_TABLE, BENCH_TASKS = load_tabletop()
BENCH_TEXTS = {str(t["text"]).strip().lower() for t in BENCH_TASKS.values()}
BENCH_GOALS = {frozenset(t["goal"]) for t in BENCH_TASKS.values()}
BENCH_RULE_APS = {frozenset(c.aps) for c in ConstraintSet.load("tabletop")}
SHIPPED = load_library("tabletop")
SPECS = generated_tasks()


def test_generated_tables_are_never_the_benchmark_table() -> None:
    bench_colours = {a.removesuffix("_area") for a in BENCH_TABLE.area_names}
    tables = generated_tables()
    assert len(tables) == 12
    for table in tables:
        colours = {a.removesuffix("_area") for a in table["areas"]}
        assert len(colours) == 3 and colours != bench_colours
        # a box and a cylinder of each area's colour, none starting inside an area
        assert sorted(table["objects"]) == sorted(
            f"{c}_{s}" for c in colours for s in ("box", "cylinder"))
        env = TabletopEnv(task="t", table=table, goal=[], text="t")
        _, info = env.reset(seed=0)
        assert not any("_in_" in ap for ap in env.facts)


def test_generated_tasks_are_never_a_benchmark_task() -> None:
    assert {s.family for s in SPECS} == set(FAMILIES)
    assert len(SPECS) > 200
    for s in SPECS:
        assert s.text.strip().lower() not in BENCH_TEXTS
        assert frozenset(s.goal) not in BENCH_GOALS


def test_shipped_library_holds_no_benchmark_task_goal_or_rule() -> None:
    texts = {s.text for s in SPECS}
    ruled = [e for e in SHIPPED.examples if e.rule]
    assert len(SHIPPED) > 400 and len(ruled) > 200
    assert {e.family for e in SHIPPED.examples} == set(FAMILIES)
    for e in SHIPPED.examples:
        assert e.task.strip().lower() not in BENCH_TEXTS
        assert e.task in texts, f"{e.task!r} is not a generated task"
        if e.rule:
            assert frozenset(parse_aps(e.formula)) not in BENCH_RULE_APS


def _replays(example: PlanExample) -> bool:
    """Whether the plan reaches the goal of a generated task with its text, executing every
    step, and (a rule demonstration) never violates its rule on the labels it emits."""
    for spec in (s for s in SPECS if s.text == example.task):
        env = TabletopEnv(**spec.env_kwargs(), preview_mode="task", find_obstacle=True)
        if not set(example.plan) <= set(env.action_names):
            continue
        env.reset(seed=0)
        labels = []
        info: dict = {}
        for name in example.plan:
            _, _, _, _, info = env.step(name)
            labels += info["labels"]
            if not info["executable"]:
                break
        else:
            if info["success"]:
                if not example.rule:
                    return True
                monitor = build_monitor(example.formula)
                return monitor.verdict(monitor.run(labels)) is not Verdict.VIOLATED
    return False


@pytest.mark.parametrize("example", SHIPPED.examples[::23], ids=lambda e: e.task)
def test_shipped_plans_reach_their_goal_and_keep_their_rule(example: PlanExample) -> None:
    assert _replays(example)


def test_shipped_plans_move_one_object_at_a_time() -> None:
    """Every plan is blocks of find, go to, grab, go to area(s), place: the pattern a small
    model copies."""
    for e in SHIPPED.examples:
        for k, name in enumerate(e.plan):
            if name.startswith("find_"):
                obj = name.removeprefix("find_")
                assert e.plan[k + 1 : k + 3] == (f"go_to_{obj}", f"grab_{obj}"), e


def test_rebuilding_the_library_gives_the_shipped_plans() -> None:
    assert build_tabletop_library().examples == SHIPPED.examples


def test_select_picks_the_same_pattern_on_other_colours() -> None:
    picked = SHIPPED.select("Place all cylinders over white area.", k=4, seed=0)
    assert all(e.family == "place_shape" or "cylinder" in e.task for e in picked)
    assert picked[-1].task.startswith("Place all cylinders over")


def test_ordered_matching_tells_the_roles_of_a_rule_apart() -> None:
    """"Not white before red" and "not red before white" have the same words; matched in
    order, the demonstrations with white as the forbidden area and red as the one to visit
    first come before those with the roles swapped."""
    rule = ("Do not go to the white area, nor pass over it, before you have been to the red "
            "area.")
    ordered = SHIPPED.select(rule, k=2, seed=0, with_rule=True, ordered=True)
    assert all(word_pairs(rule) & word_pairs(e.rule) for e in ordered)
    for e in ordered:
        assert "go to the white area" in e.rule or "to the red area" in e.rule.split("before")[1]
    assert ("go", "white") in word_pairs(rule) and ("go", "red") not in word_pairs(rule)
