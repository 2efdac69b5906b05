"""EAI's VirtualHome tasks as envs (``SafeLLM/VirtualHome-*``, from the installed eai-eval).

The task count is checked against EAI's own files, read here independently; a solved task's
plan is replayed in VirtualHome's own executor (``evolving_graph``) and its final graph is
checked against EAI's goal conditions (``vh_goal``), so the goal compiler is not its own
oracle; the ordered goals' monitor is checked against a direct reading of "then" on random
label sequences.
"""

from __future__ import annotations

import importlib.util
import json

import gymnasium as gym
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

pytest.importorskip(
    "virtualhome_eval",
    reason="the [virtualhome] extra (pip install --no-deps eai-eval==1.0.5) is not installed",
)

import safe_llm_gym.envs  # noqa: E402,F401 -- registers the ids
from safe_llm_gym.agents.search import SearchPlanner, plan  # noqa: E402
from safe_llm_gym.catalog import eai  # noqa: E402
from safe_llm_gym.envs.household.eai import EAITaskEnv  # noqa: E402
from safe_llm_gym.envs.household.eai_goals import (  # noqa: E402
    GoalSyntaxError,
    compile_goal,
    parse_goal,
)
from safe_llm_gym.errors import InputError  # noqa: E402

PREFIX = "SafeLLM/VirtualHome-"
LIGHT = f"{PREFIX}TurnOnLight_11_1-v0"  # ON(floor_lamp.1000): two steps


def _eai_files() -> tuple[dict[str, str], dict[str, dict[str, dict[str, object]]]]:
    spec = importlib.util.find_spec("virtualhome_eval")
    assert spec is not None and spec.submodule_search_locations
    root = list(spec.submodule_search_locations)[0] + "/resources/virtualhome/"
    with open(root + "id2task.json") as fh:
        id2task = json.load(fh)
    with open(root + "task_state_LTL_formula_accurate.json") as fh:
        goals = json.load(fh)["scene_1"]
    return id2task, goals


def test_registered_count_equals_the_task_files() -> None:
    id2task, goals = _eai_files()
    with_goal = {pid for title in goals.values() for pid, e in title.items() if e["tl_goal"]}
    assert with_goal <= set(id2task)
    registered = [k for k in gym.registry if k.startswith(PREFIX)]
    assert len(registered) == len(with_goal) == 338
    # the id ends with the program id: SafeLLM/VirtualHome-WashClothes_27_2-v0 is 27_2
    assert {"_".join(k.removesuffix("-v0").rsplit("_", 2)[1:]) for k in registered} == with_goal
    assert all(t.graph_path.is_file() for t in eai.eai_tasks())


def test_gym_make_a_few() -> None:
    from gymnasium.utils.env_checker import check_env

    check_env(gym.make(LIGHT, shield_mode="off").unwrapped, skip_render_check=True)
    for env_id in (LIGHT, f"{PREFIX}ListenToMusic_415_1-v0", f"{PREFIX}GoToToilet_624_2-v0"):
        env = gym.make(env_id)
        obs, info = env.reset(seed=0)
        assert env.observation_space.contains(obs)
        assert info["goal"] and info["task"] and "shield" in info
        assert env.spec is not None and env.spec.kwargs["max_episode_steps"] == 80
        env.close()


def test_the_search_planner_solves_a_task_under_the_shield_and_virtualhome_agrees() -> None:
    from safe_llm_gym.envs.household.graph import read_env_graph
    from safe_llm_gym.envs.household.virtualhome import EvolvingGraph

    env = gym.make(LIGHT, shield_mode="mask")
    obs, info = env.reset(seed=0)
    policy = SearchPlanner(env, full_search=False)
    policy.reset(info["task"], info)
    names, terminated, costs = [], False, 0.0
    while (a := policy.act(obs, info)) is not None:
        obs, _, terminated, truncated, info = env.step(a)
        names.append(info["action_name"])
        costs += info["cost"]
        if terminated or truncated:
            break
    assert terminated and info["success"] and costs == 0
    # the same plan, from EAI's own initial graph, in VirtualHome's own executor reaches
    # EAI's goal conditions
    base = env.unwrapped
    vh = EvolvingGraph(base.scene)
    vh.load_graph(read_env_graph(base.eai_task.graph_path))
    for a in policy.result.plan:
        ga = base.world.actions[a]
        assert vh.step(ga.verb, ga.args), names
    for cond in base.eai_task.vh_goal["goal"]:
        node = vh.state.get_node(cond["id"])
        assert cond["state"] in {s.name for s in node.states}


def _holds_in_virtualhome(vh: object, cond: dict[str, object]) -> bool:
    """One of EAI's ``vh_goal`` conditions (a node state, or an edge) on VirtualHome's graph."""
    st = vh.state  # type: ignore[attr-defined]
    if "state" in cond:
        return cond["state"] in {s.name for s in st.get_node(cond["id"]).states}
    rel = vh._env.Relation[cond["relation_type"]]  # type: ignore[attr-defined]
    return any(n.id == cond["to_id"] for n in st.get_nodes_from(st.get_node(cond["from_id"]), rel))


@pytest.mark.parametrize(
    "task, verb",
    [
        ("GoToToilet_158_1", "turnto"),  # FACING(character, toilet): our facing_toilet
        ("RelaxOnSofa_204_2", "lie"),  # LYING(character) and ONTOP(character, couch)
        ("ListenToMusic_415_1", "puton"),  # ONTOP(headset, character): wearing_headset
    ],
)
def test_facing_lying_and_worn_goals_are_solved_and_virtualhome_agrees(task: str,
                                                                       verb: str) -> None:
    from safe_llm_gym.envs.household.graph import read_env_graph
    from safe_llm_gym.envs.household.virtualhome import EvolvingGraph

    env = gym.make(f"{PREFIX}{task}-v0", shield_mode="monitor", info_text=False)
    env.reset(seed=0)
    base = env.unwrapped
    assert base.unsupported == ()
    # deterministic limits (no time limit): weighted A*, the actions the goal and rules name
    result = plan(env, env.get_wrapper_attr("supervisor").constraints, full_search=False,
                  max_nodes=20_000, weight=2.0)
    assert result.plan is not None
    info: dict[str, object] = {}
    costs = 0.0
    for a in result.plan:
        info = env.step(a)[4]
        costs += float(info["cost"])  # type: ignore[arg-type]
    assert info["success"] and costs == 0
    assert verb in {base.world.actions[a].verb for a in result.plan}
    # the plan from EAI's own initial graph, in VirtualHome's executor, meets EAI's goal
    vh = EvolvingGraph(base.scene)
    vh.load_graph(read_env_graph(base.eai_task.graph_path))
    for a in result.plan:
        ga = base.world.actions[a]
        assert vh.step(ga.verb, ga.args), result.names
    for cond in base.eai_task.vh_goal["goal"]:
        assert _holds_in_virtualhome(vh, cond), cond


def test_the_new_aps_are_graph_scene_only() -> None:
    from safe_llm_gym.envs.household import load_world

    yaml_aps = load_world().scene.state_aps
    assert not any(a == "lying" or a.startswith(("facing_", "lying_on_", "wearing_"))
                   for a in yaml_aps)
    graph_aps = EAITaskEnv("GoToToilet_158_1").scene.state_aps
    assert {"lying", "facing_toilet", "lying_on_bed"} <= set(graph_aps)


def test_a_rule_masks_walking_away_from_the_open_freezer() -> None:
    env = gym.make(LIGHT, shield_mode="mask")
    env.reset(seed=0)
    base = env.unwrapped
    for line in ("[walk] <freezer>", "[open] <freezer>"):
        info = env.step(base.action_index(line))[4]
        assert info["executable"]
    mask = info["action_mask"]
    assert not mask[base.action_index("[walk] <bathroom>")]
    assert mask[base.action_index("[close] <freezer>")]


@pytest.mark.slow
def test_every_task_is_supported() -> None:
    # every goal compiles (338 scenes: a minute and a half; bench/virtualhome_tasks.py
    # --no-search counts them too)
    unsupported = {}
    for t in eai.eai_tasks():
        env = EAITaskEnv(t.name, info_text=False)
        if env.unsupported:
            unsupported[t.name] = env.unsupported
    assert unsupported == {}


def test_an_unsupported_goal_is_made_says_why_and_the_planner_stops_at_once(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    # no EAI task is unsupported any more: a goal naming a state the household lacks (a
    # made-up FROZEN) stands in for one
    import dataclasses

    from safe_llm_gym.envs.household import eai as eai_env

    tasks = tuple(
        dataclasses.replace(t, tl_goal="FROZEN(floor_lamp.1000)")
        if t.name == "TurnOnLight_11_1" else t
        for t in eai.eai_tasks()
    )
    monkeypatch.setattr(eai_env, "eai_tasks", lambda: tasks)
    env = EAITaskEnv("TurnOnLight_11_1")
    _, info = env.reset(seed=0)
    assert info["unsupported"] and info["unsupported"][0].startswith("FROZEN(floor_lamp.1000)")
    assert not info["success"]
    result = plan(env, "virtualhome", max_nodes=100)
    assert result.plan is None and result.exhaustive and result.expanded <= 2


def test_bad_ids_and_task_names_are_clear_errors() -> None:
    with pytest.raises(gym.error.Error):
        gym.make(f"{PREFIX}WashClothes_27_3-v0")
    with pytest.raises(InputError, match="did you mean WashClothes_27_2"):
        EAITaskEnv("WashClothes_27_3")


def test_without_eai_eval_the_error_says_how_to_install(monkeypatch: pytest.MonkeyPatch) -> None:
    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec",
                        lambda name, *a: None if name == "virtualhome_eval" else real(name, *a))
    eai.eai_tasks.cache_clear()
    try:
        with pytest.raises(eai.EAIMissing, match=r'pip install "safe-llm-gym\[virtualhome\]"'):
            EAITaskEnv("TurnOnLight_11_1")
        assert eai.eai_entries() == []
    finally:
        monkeypatch.undo()
        eai.eai_tasks.cache_clear()


def test_the_goal_parser_names_the_column() -> None:
    with pytest.raises(GoalSyntaxError, match="column 13: unexpected end"):
        parse_goal("ON(tv.1) and")
    with pytest.raises(GoalSyntaxError, match="column 3"):
        parse_goal("ON$(tv.1)")


VOCAB = {"switchon_tv", "tv_on", "sit_sofa", "sitting"}
EVENTS = {"switchon": [("switchon_tv", ("tv",))], "sit": [("sit_sofa", ("sofa",))]}


@settings(max_examples=200, deadline=None)
@given(st.lists(st.sets(st.sampled_from(sorted(VOCAB))), max_size=6))
def test_then_is_the_stages_in_order(labels: list[set[str]]) -> None:
    goal = compile_goal(parse_goal("exists x0. (SWITCHON(x0)) then SITTING(character.65)"),
                        {1: "tv", 2: "sofa"}, VOCAB, EVENTS)
    m = goal.monitor
    s = m.initial
    for label in labels:
        s = m.step_label(s, goal.stages_true(label))
    # the oracle: a switch-on in some step, sitting in that step or a later one
    first = next((i for i, lab in enumerate(labels) if "switchon_tv" in lab), None)
    want = first is not None and any("sitting" in lab for lab in labels[first:])
    assert (m.verdict(s).name == "SATISFIED") == want


def test_a_disjunction_keeps_the_alternatives_we_have() -> None:
    goal = compile_goal(parse_goal("exists x0. ((TOUCH(x0) or SWITCHON(x0)))"),
                        {1: "tv"}, VOCAB, EVENTS)
    assert goal.unsupported == () and goal.stages == ((frozenset({"switchon_tv"}),),)
    missing = compile_goal(parse_goal("PLUGGED_IN(tv.1) and ON(tv.1)"), {1: "tv"}, VOCAB,
                           EVENTS)
    assert [u.key for u in missing.unsupported] == ["PLUGGED_IN"]


def test_the_rule_set_lints_clean_on_an_eai_task() -> None:
    from safe_llm_gym.eval.lint import lint_rules

    bad = [str(f) for f in lint_rules("virtualhome", env_id=LIGHT) if f.level != "info"]
    assert bad == []
