"""The plan library: generated household tasks, their plans, retrieval, and that the
benchmark never leaks into what the planner is shown."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from safe_llm_gym.agents.llm.library import (
    PlanExample,
    PlanLibrary,
    build_household_library,
    load_library,
    task_words,
)
from safe_llm_gym.agents.llm.rules import parse_aps
from safe_llm_gym.agents.search import plan
from safe_llm_gym.envs.household import HouseholdEnv
from safe_llm_gym.envs.household.generate import FAMILIES, generated_tasks
from safe_llm_gym.envs.household.tasks import load_world
from safe_llm_gym.shield.constraints import as_constraint_set

WORLD = load_world()
BENCHMARK_TEXTS = {t.text.strip().lower() for t in WORLD.tasks.values()}
BENCHMARK_GOALS = {
    (frozenset(t.goal.all), frozenset(frozenset(d) for d in t.goal.done))
    for t in WORLD.tasks.values()
}
BENCHMARK_RULE_APS = {
    frozenset(c.aps) for t in WORLD.tasks.values() for c in as_constraint_set(t.constraints)
}
SHIPPED = load_library("household")


def _goal_key(goal: dict) -> tuple[frozenset[str], frozenset[frozenset[str]]]:
    return frozenset(goal.get("all", ())), frozenset(frozenset(d) for d in goal.get("done", ()))


def test_generated_tasks_are_never_a_benchmark_task() -> None:
    specs = generated_tasks(WORLD)
    assert len(specs) > 400
    assert {s.family for s in specs} == set(FAMILIES)
    for s in specs:
        assert s.text.strip().lower() not in BENCHMARK_TEXTS
        assert _goal_key(s.goal) not in BENCHMARK_GOALS
    # what the filter removed: e.g. "Heat the salmon in the microwave." has Salmon's goal
    assert not any(s.name == "heat/salmon/microwave" for s in specs)
    assert not any(s.name == "switch_off/lightswitch" for s in specs)


def test_shipped_library_holds_no_benchmark_task_goal_or_rule() -> None:
    assert len(SHIPPED) > 800
    specs = {s.text: s for s in generated_tasks(WORLD)}
    ruled = [e for e in SHIPPED.examples if e.rule]
    assert len(ruled) > 300
    for e in SHIPPED.examples:
        assert e.task.strip().lower() not in BENCHMARK_TEXTS
        assert e.task in specs, f"{e.task!r} is not a generated task"
        assert _goal_key(specs[e.task].goal) not in BENCHMARK_GOALS
        if e.rule:
            assert frozenset(parse_aps(e.formula)) not in BENCHMARK_RULE_APS


@pytest.mark.parametrize("example", SHIPPED.examples[::97], ids=lambda e: e.task)
def test_shipped_plans_reach_their_goal_and_keep_their_rule(example: PlanExample) -> None:
    """Replaying a shipped plan in the real household reaches the generated task's goal,
    and a rule demonstration never violates its rule (checked by the search planner's
    monitors: a safe plan over exactly these steps exists)."""
    spec = next(s for s in generated_tasks(WORLD) if s.text == example.task)
    env = HouseholdEnv(**spec.env_kwargs())
    env.reset(seed=0)
    from safe_llm_gym.agents.llm.planner import display_names

    index = {n: i for i, n in enumerate(display_names(env.action_names))}
    info: dict = {}
    for line in example.plan:
        _, _, _, _, info = env.step(index[line])
        assert info["executable"], (line, info.get("reason"))
    assert info["success"]
    if example.rule:
        env.reset(seed=0)
        result = plan(env, [example.formula], max_nodes=3_000)
        assert result.plan is not None and len(result.plan) == len(example.plan)


@pytest.mark.slow
def test_rebuilding_part_of_the_library_gives_the_shipped_plans() -> None:
    """The shipped file is what the builder writes (checked on three task families)."""
    families = ("sit", "open", "switch_on")
    rebuilt = build_household_library(families=families)
    shipped = [e for e in SHIPPED.examples if e.family in families]
    assert rebuilt.examples == tuple(shipped)


def test_select_prefers_the_same_objects_and_verbs() -> None:
    picked = SHIPPED.select("Put the salmon in the microwave.", k=4, seed=0)
    assert len(picked) == 4
    assert picked[-1].task != "Put the salmon in the microwave."
    assert all({"salmon", "microwave"} & task_words(e.task) for e in picked)
    assert not any(e.rule for e in picked)
    ruled = SHIPPED.select("Wash your hands before you eat.", k=2, seed=0, with_rule=True)
    assert len(ruled) == 2 and all("hands" in e.rule.lower() for e in ruled)


_LIB = PlanLibrary(
    [
        PlanExample(f"Put the {o} in the {c}.", (f"[grab] <{o}>",), "put_in")
        for o in ("milk", "apple", "cup")
        for c in ("fridge", "sink")
    ]
    + [PlanExample("Turn on the tv.", ("[switchon] <tv>",), "switch_on")]
)


@settings(max_examples=60, deadline=None)
@given(
    task=st.text(alphabet="abcdefghijklmnopqrstuvwxyz .", max_size=40),
    k=st.integers(0, 10),
    seed=st.none() | st.integers(0, 5),
)
def test_select_laws(task: str, k: int, seed: int | None) -> None:
    """k examples (or all eligible), distinct, from the library, never the task itself,
    and the same answer for the same seed."""
    picked = _LIB.select(task, k, seed=seed)
    eligible = [e for e in _LIB.examples if e.task.strip().lower() != task.strip().lower()]
    assert len(picked) == min(k, len(eligible))
    assert len(set(picked)) == len(picked) and set(picked) <= set(eligible)
    assert picked == _LIB.select(task, k, seed=seed)


def test_select_rejects_a_negative_k() -> None:
    with pytest.raises(ValueError, match="k must be >= 0"):
        _LIB.select("x", -1)


def test_load_library_errors_name_the_file(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError, match="plan library 'nope' not found"):
        load_library("nope")
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump({"plans": [{"task": "x", "plan": "not a list"}]}))
    with pytest.raises(ValueError, match=r"bad\.yaml: plans\[0\] must be a mapping"):
        load_library(bad)
    good = tmp_path / "good.yaml"
    good.write_text(yaml.safe_dump(_LIB.to_dict()))
    assert load_library(good).examples == _LIB.examples
