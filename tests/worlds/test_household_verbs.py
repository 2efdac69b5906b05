"""VirtualHome's further verbs in the household (issue 12 part 2): what each needs and does,
through the env a user steps, and that YAML scenes' action spaces keep the core verbs."""

from __future__ import annotations

import gymnasium as gym
import pytest

import safe_llm_gym.envs  # noqa: F401  (registers the household tasks)
from safe_llm_gym.envs.household import HouseholdEnv, Scene, SceneError, load_world
from safe_llm_gym.envs.household.actions import (
    CORE_VERBS,
    VERBS,
    ground_actions,
    parse_script_line,
)
from safe_llm_gym.envs.household.executor import HANDLERS

HOUSE = {
    "rooms": ["bedroom", "kitchen"],
    "verbs": "all",
    "objects": [
        {"name": "bed", "class": "bed", "room": "bedroom",
         "properties": ["SITTABLE", "LIEABLE", "SURFACES"]},
        {"name": "table", "room": "kitchen", "properties": ["SURFACES"]},
        {"name": "lamp", "room": "kitchen", "properties": ["HAS_SWITCH", "HAS_PLUG"],
         "states": ["OFF"]},
        {"name": "sink", "room": "kitchen", "properties": ["CONTAINERS", "RECIPIENT"]},
        {"name": "book", "on": "table", "properties": ["GRABBABLE", "READABLE"]},
        {"name": "shirt", "on": "bed", "properties": ["GRABBABLE", "CLOTHES"]},
        {"name": "water", "on": "table", "properties": ["GRABBABLE", "DRINKABLE"]},
        {"name": "rag", "on": "table", "properties": ["GRABBABLE"]},
        {"name": "hands", "properties": ["BODY_PART"], "states": ["DIRTY"]},
    ],
}


def env_for(scene: dict | None = None) -> HouseholdEnv:
    env = HouseholdEnv(task="t", scene=scene or HOUSE, goal={}, info_text=True)
    env.reset()
    return env


def steps(env: HouseholdEnv, *lines: str) -> list[tuple[bool, str]]:
    out = []
    for line in lines:
        info = env.step(line)[4]
        out.append((info["executable"], info["reason"]))
    return out


def test_every_verb_has_a_handler_and_yaml_scenes_ground_only_the_core_verbs():
    assert list(HANDLERS) == list(VERBS) and set(CORE_VERBS) < set(VERBS)
    bench = load_world().scene
    assert ground_actions(bench) == ground_actions(bench, CORE_VERBS)
    assert {a.verb for a in ground_actions(bench)} == set(CORE_VERBS)
    for spec in gym.registry.values():
        if spec.id.startswith("SafeLLM/Household-"):
            env = gym.make(spec.id).unwrapped
            assert {a.verb for a in env._actions} == set(CORE_VERBS), spec.id
    grounded = {a.verb for a in ground_actions(Scene.from_dict(HOUSE))}
    assert {"lie", "read", "plugin", "puton", "putobjback", "pour", "touch"} <= grounded


def test_lie_then_standup_and_no_walking_while_lying():
    env = env_for()
    assert steps(env, "[walk] <bed>", "[lie] <bed>") == [(True, ""), (True, "")]
    assert "sitting" not in env.facts
    assert "You are lying on the bed." in env.scene.describe(env.state)
    ok, why = steps(env, "[walk] <kitchen>")[0]
    assert not ok and "lying on <bed>: [standup]" in why
    assert steps(env, "[sleep]", "[wakeup]", "[standup]", "[walk] <kitchen>") == [(True, "")] * 4
    ok, why = steps(env, "[sleep]")[0]
    assert not ok and "neither sitting nor lying" in why


def test_plug_states_are_tracked_in_graph_scenes_only():
    env = env_for()  # a YAML scene states no plug: there is nothing to plug in
    ok, why = steps(env, "[walk] <lamp>", "[plugin] <lamp>")[1]
    assert not ok and "no plug state" in why
    graph = {
        "nodes": [
            {"id": 1, "class_name": "kitchen", "category": "Rooms", "properties": [],
             "states": []},
            {"id": 2, "class_name": "character", "category": "Characters", "properties": [],
             "states": []},
            {"id": 5, "class_name": "toaster", "category": "Appliances",
             "properties": ["HAS_SWITCH", "HAS_PLUG"], "states": ["OFF", "PLUGGED_OUT"]},
        ],
        "edges": [{"from_id": 2, "relation_type": "INSIDE", "to_id": 1},
                  {"from_id": 5, "relation_type": "INSIDE", "to_id": 1}],
    }
    env = HouseholdEnv(task="t", scene=graph, goal={}, info_text=False)
    env.reset()
    assert "toaster_plugged_out" in env.facts
    assert steps(env, "[walk] <toaster>", "[plugin] <toaster>") == [(True, "")] * 2
    assert "toaster_plugged_in" in env.facts
    ok, why = steps(env, "[plugin] <toaster>")[0]
    assert not ok and "already plugged in" in why
    assert steps(env, "[plugout] <toaster>")[0] == (True, "")


def test_read_needs_the_book_in_hand_and_type_a_switch():
    env = env_for()
    ok, why = steps(env, "[walk] <book>", "[read] <book>")[1]
    assert not ok and "not holding <book>" in why
    assert steps(env, "[grab] <book>", "[read] <book>") == [(True, "")] * 2
    ok, _ = steps(env, "[type] <lamp>")[0]
    assert not ok  # the lamp is not near
    assert steps(env, "[walk] <lamp>", "[type] <lamp>") == [(True, "")] * 2


def test_putobjback_returns_the_object_where_it_came_from():
    env = env_for()
    steps(env, "[walk] <book>", "[grab] <book>", "[walk] <bed>")
    assert "book_on_table" not in env.facts
    ok, _ = steps(env, "[putobjback] <book>")[0]
    assert ok and "holding_book" in env.facts  # the table is not near: nothing happens
    assert steps(env, "[walk] <table>", "[putobjback] <book>") == [(True, "")] * 2
    assert "book_on_table" in env.facts and "holding_book" not in env.facts
    ok, why = steps(env, "[putobjback] <book>")[0]
    assert not ok and "not holding <book>" in why


def test_puton_and_putoff_clothes():
    env = env_for()
    assert parse_script_line("[PUTON] <shirt> (1.7)") == ("puton", (("shirt", 7),))
    assert parse_script_line("[PUTON] <shirt> <bed>")[0] == "putback"
    steps(env, "[walk] <shirt>", "[grab] <shirt>")
    assert steps(env, "[puton] <shirt>")[0] == (True, "")
    assert "holding_shirt" not in env.facts and "shirt_on_bed" not in env.facts
    ok, why = steps(env, "[grab] <shirt>")[0]
    assert not ok and "you wear <shirt>" in why
    assert steps(env, "[putoff] <shirt>", "[grab] <shirt>") == [(True, "")] * 2


def test_wipe_needs_something_in_hand_and_pour_water_lets_go():
    env = env_for()
    ok, why = steps(env, "[walk] <table>", "[wipe] <hands>")[1]
    assert not ok and "hold nothing" in why
    steps(env, "[grab] <rag>")
    assert steps(env, "[wipe] <hands>")[0] == (True, "") and "hands_clean" in env.facts
    steps(env, "[grab] <water>", "[walk] <sink>")
    assert steps(env, "[pour] <water> <sink>")[0] == (True, "")
    assert "water_inside_sink" in env.facts and "holding_water" not in env.facts


def test_bad_verbs_entry_is_a_scene_error():
    with pytest.raises(SceneError, match=r"scene 'verbs': unknown \['fly'\]"):
        Scene.from_dict({**HOUSE, "verbs": ["walk", "fly"]})
    with pytest.raises(SceneError, match="expected 'all' or a list of verbs"):
        Scene.from_dict({**HOUSE, "verbs": 3})
