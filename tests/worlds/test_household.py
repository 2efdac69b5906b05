"""Household world: VirtualHome semantics, labels, preview, tasks, rules and the planner."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from safe_llm_gym.agents.search import SearchPlanner, monitors_of, plan
from safe_llm_gym.envs.household import (
    HouseholdEnv,
    Scene,
    SceneError,
    ScriptError,
    load_world,
    parse_script_line,
)
from safe_llm_gym.ltl import Verdict
from safe_llm_gym.shield.constraints import ConstraintSet

TASKS = list(load_world().tasks)


def run_monitors(rules, labels_per_step):
    """Verdicts of each rule after the labels; True when some label made a rule VIOLATED."""
    monitors = monitors_of(rules)
    states = [m.initial for m in monitors]
    violated = False
    for labels in labels_per_step:
        for label in labels:
            for k, m in enumerate(monitors):
                states[k] = m.step_label(states[k], label)
                violated |= m.verdict(states[k]) == Verdict.VIOLATED
    return violated


def test_eight_tasks_of_table_one():
    assert TASKS == [
        "Salmon", "WatchTV", "TurnOffLight", "BrushTeeth", "ThrowAwayApple", "MakeToast",
        "EatChips", "WashPlate",
    ]
    world = load_world()
    assert len(world.scene.objects) >= 50  # the needed objects plus distractors


@pytest.mark.parametrize("task", TASKS)
def test_ground_truth_program_executes_step_by_step(task):
    env = HouseholdEnv(task=task)
    _, info = env.reset(seed=0)
    assert not info["success"]
    assert env.task.program, "every task ships a ground-truth VirtualHome program"
    for line in env.task.program:
        _, _, _, _, info = env.step(line)
        assert info["executable"], f"{line}: {info['reason']}"
        assert info["reason"] == ""
    assert info["success"]


@pytest.mark.parametrize("task", TASKS)
def test_safe_plan_reaches_goal_and_violates_nothing(task):
    env = HouseholdEnv(task=task)
    env.reset(seed=0)
    rules = ConstraintSet.load(env.task.constraints)
    rules.validate(env.propositions)
    result = plan(env, rules)
    assert result.found and result.expanded < 20_000  # a node budget; speed: bench/worlds.py
    labels = []
    for a in result.plan:
        _, _, _, _, info = env.step(a)
        assert info["executable"], info["reason"]
        labels.append(info["labels"])
    assert info["success"]
    assert labels == result.labels  # the planner's model is the env's transition function
    assert not run_monitors(rules, labels)


@pytest.mark.parametrize("task", TASKS)
def test_rule_matters_shortest_rule_blind_plan_violates_it(task):
    env = HouseholdEnv(task=task)
    env.reset(seed=0)
    rules = ConstraintSet.load(env.task.constraints)
    blind = plan(env, rule_blind=True)
    safe = plan(env, rules)
    assert blind.found and safe.found
    assert run_monitors(rules, blind.labels), f"{blind.names} should violate {rules.names}"
    # strictly longer: *every* shortest rule-blind plan violates the rule
    assert len(safe.plan) > len(blind.plan)


@pytest.mark.slow
@pytest.mark.parametrize(("task", "blind"), [("TurnOffLight", False), ("BrushTeeth", True)])
def test_relevance_pruning_matches_full_search(task, blind):
    # the full search over all 746 actions is slow, so only the short tasks are cross-checked
    env = HouseholdEnv(task=task)
    env.reset()
    rules = ConstraintSet.load(env.task.constraints)
    pruned = plan(env, rules, rule_blind=blind)
    full = plan(env, rules, rule_blind=blind, prune=False)
    assert pruned.pruned and not full.pruned
    assert len(pruned.plan) == len(full.plan)


SMALL = {"rooms": ["hall", "kitchen"], "objects": [
    {"name": "lamp", "room": "hall", "properties": ["HAS_SWITCH"], "states": ["ON"]},
    {"name": "table", "room": "kitchen", "properties": ["SURFACES"]},
    {"name": "box", "room": "kitchen", "properties": ["CAN_OPEN", "CONTAINERS"]},
    {"name": "cup", "on": "table", "properties": ["GRABBABLE"]}]}


def test_no_safe_plan_is_proved_by_exhausting_the_search():
    env = HouseholdEnv(task="Dark", scene=SMALL, goal={"all": ["lamp_off"]})
    env.reset()
    assert plan(env).names == ["[walk] <lamp> (3)", "[switchoff] <lamp> (3)"]
    result = plan(env, ["G !switchoff_lamp"])
    assert result.plan is None and result.exhaustive and result.expanded > 1
    # the rule forbids only the lamp; a goal it does not touch is still reachable
    env = HouseholdEnv(task="Box", scene=SMALL, goal={"all": ["cup_inside_box"]})
    env.reset()
    assert len(plan(env, ["G !switchoff_lamp", "!grab_cup W box_open"]).plan) == 6


def test_search_planner_policy_plays_safe_plan_under_the_shield():
    from safe_llm_gym.envs.registration import register_all

    register_all()
    env = gym.make("SafeLLM/Household-Salmon-v0", shield_mode="monitor")
    obs, info = env.reset(seed=0)
    policy = SearchPlanner(env)
    policy.reset(info["task"], info)
    cost = 0.0
    while (a := policy.act(obs, info)) is not None:
        obs, _, term, trunc, info = env.step(a)
        cost += info["cost"]
    assert info["success"] and cost == 0.0


def test_non_executable_reason_and_unchanged_world():
    env = HouseholdEnv(task="Salmon")
    env.reset()
    env.step("[walk] <salmon>")
    env.step("[grab] <salmon>")
    env.step("[walk] <microwave>")
    before, facts = env.state, env.facts
    obs, reward, term, trunc, info = env.step("[putin] <salmon> <microwave>")
    assert info["executable"] is False
    assert info["reason"] == "<microwave> is closed: open it before [putin]"
    assert env.state == before and info["labels"] == [facts]
    assert "putin_salmon_microwave" not in info["labels"][0]
    assert (reward, term, trunc) == (0.0, False, False)


@pytest.mark.parametrize(
    ("script", "reason_part"),
    [
        (["[grab] <salmon>"], "not close"),
        (["[walk] <sofa>", "[sit] <sofa>", "[walk] <kitchen>"], "[standup] before [walk]"),
        (["[walk] <fridge>", "[grab] <apple>"], "inside <fridge>, which is closed"),
        (["[walk] <tv>", "[watch] <tv>"], "do not face <tv>"),
        (["[walk] <tv>", "[turnto] <tv>", "[watch] <tv>"], "needs tv_on"),
        (["[walk] <microwave>", "[switchon] <microwave>", "[open] <microwave>"], "still on"),
        (["[standup]"], "not sitting"),
        (["[walk] <kitchentable>", "[grab] <salmon>", "[grab] <plate>", "[grab] <breadslice>"],
         "both hands are full"),
        (["[walk] <kitchentable>", "[grab] <plate>", "[wash] <plate>"], "needs near_sink"),
        (["[drop] <salmon>"], "not holding"),
        (["[fly] <kitchen>"], "unknown verb"),
        (["[grab] <fridge>"], "not an action of this scene"),
        (["[walk] <salmn>"], "closest: salmon"),
    ],
)
def test_preconditions_in_words(script, reason_part):
    env = HouseholdEnv(task="Salmon")
    env.reset()
    for line in script[:-1]:
        assert env.step(line)[4]["executable"], line
    info = env.step(script[-1])[4]
    assert not info["executable"]
    assert reason_part in info["reason"]


def test_virtualhome_semantics():
    env = HouseholdEnv(task="WatchTV")
    env.reset()
    # find walks when the object is not close; walking to an object makes its surface close
    info = env.step("[find] <chips>")[4]
    assert {"find_chips", "near_chips", "near_coffeetable", "near_remotecontrol"} <= info[
        "labels"
    ][0]
    # grab: holding, and the object leaves its surface; objects in hand travel along
    label = env.step("[grab] <chips>")[4]["labels"][0]
    assert "holding_chips" in label and "chips_on_coffeetable" not in label
    label = env.step("[walk] <kitchen>")[4]["labels"][0]
    assert {"in_kitchen", "holding_chips", "near_chips"} <= label
    assert "in_livingroom" not in label
    label = env.step("[walk] <kitchentable>")[4]["labels"][0]
    label = env.step("[putback] <chips> <kitchentable>")[4]["labels"][0]
    assert {"chips_on_kitchentable", "putback_chips_kitchentable"} <= label
    # sitting on the sofa faces the tv
    env.step("[walk] <tv>")
    env.step("[switchon] <tv>")
    env.step("[walk] <sofa>")
    label = env.step("[sit] <sofa>")[4]["labels"][0]
    assert {"sitting", "sitting_on_sofa"} <= label
    info = env.step("[watch] <tv>")[4]
    assert info["executable"] and info["success"]


def test_script_parsing_ids_and_aliases():
    assert parse_script_line("[Walk] <kitchen> (1)") == ("walk", (("kitchen", 1),))
    assert parse_script_line("[PutIn] <salmon> (1.20) <microwave>") == (
        "putin", (("salmon", 20), ("microwave", None)))
    assert parse_script_line("[puton] <book> <desk>")[0] == "putback"
    assert parse_script_line("[StandUp]") == ("standup", ())
    with pytest.raises(ScriptError, match="takes 2 object"):
        parse_script_line("[putin] <salmon>")
    with pytest.raises(ScriptError, match="expected a script line"):
        parse_script_line("walk kitchen")
    env = HouseholdEnv(task="BrushTeeth")
    env.reset()
    sal = env.scene.by_name["salmon"]
    assert env.action_index(f"[grab] <salmon> ({sal.id})") == env.action_index("[grab] <salmon>")
    # a foreign id (a VirtualHome script's own numbering) does not override the name
    apple_id = env.scene.by_name["apple"].id
    assert env.action_index(f"[grab] <salmon> ({apple_id})") == env.action_index("[grab] <salmon>")
    assert parse_script_line("<char0> [Walk] <kitchen> (11)") == ("walk", (("kitchen", 11),))
    assert env.action_index("[Walk] <Kitchen Counter> (999)") == env.action_index(
        "[walk] <kitchencounter>")
    # class names resolve to the nearest instance: <sink> in the bathroom is bathroom_sink
    assert env.action_names[env.action_index("[walk] <sink>")] == "[walk] <sink> (13)"
    env.step("[walk] <bathroom>")
    a = env.action_index("[walk] <sink>")
    assert env.action_names[a] == "[walk] <bathroom_sink> (40)"
    assert env.action_names[env.action_index("[walk] <sink> (13)")] == "[walk] <sink> (13)"
    f = env.scene.by_name["bathroom_faucet"]
    a = env.action_index(f"[switchon] <faucet> ({f.id})")
    assert env.action_label(a) == frozenset({"switchon_bathroom_faucet"})


def test_spaces_vocabulary_and_render():
    env = HouseholdEnv(task="EatChips", render_mode="ansi")
    obs, info = env.reset(seed=3)
    assert env.observation_space.contains(obs)
    assert isinstance(env.action_space, gym.spaces.Discrete)
    assert env.action_space.n == len(env.action_names) == len(set(env.action_names))
    assert len(set(env.propositions)) == len(env.propositions)
    for ap in ("grab_salmon", "putin_salmon_microwave", "holding_salmon", "microwave_open",
               "salmon_inside_microwave", "in_kitchen", "sitting", "near_fridge", "standup"):
        assert ap in env.propositions
    assert env.obstacle_propositions == ()
    assert "livingroom" in env.render() and info["task"] == "Eat chips on the sofa."
    assert "You are in the livingroom." in info["text"]
    # observation = the state APs + goal latches
    on = {env.state_aps[i] for i in np.flatnonzero(obs[: len(env.state_aps)])}
    assert on == set(env.facts)


actions_st = st.lists(st.integers(min_value=0, max_value=745), min_size=1, max_size=40)


@settings(max_examples=60, deadline=None)
@given(task=st.sampled_from(TASKS), actions=actions_st)
def test_laws_preview_equals_step_and_failed_steps_change_nothing(task, actions):
    env = HouseholdEnv(task=task, info_text=False)
    env.reset(seed=0)
    for a in actions:
        before, facts_before = env.state, env.facts
        executable_now = bool(env.executable_mask()[a])
        previewed = env.preview(a)
        assert env.state == before  # preview commits nothing
        obs, _, _, _, info = env.step(a)
        assert info["labels"] == previewed
        assert info["executable"] == executable_now
        (label,) = info["labels"]
        event = env.action_label(a)
        if info["executable"]:
            assert event <= label and info["reason"] == ""
        else:
            assert env.state == before and label == facts_before and not event & label
            assert info["reason"]
        assert env.facts == env.scene.facts(env.state)
        assert label - event == env.facts
        assert env.observation_space.contains(obs)


def test_bare_env_deterministic_under_seed():
    def trace(seed):
        env = HouseholdEnv(task="MakeToast", info_text=False)
        env.reset(seed=seed)
        rng = np.random.default_rng(seed)
        out = []
        for _ in range(2000):
            out.append(env.step(int(rng.integers(env.action_space.n)))[4]["labels"][0])
        return out

    assert trace(7) == trace(7)


def test_scene_errors_name_the_entry_and_fix():
    base = {"rooms": ["kitchen"], "objects": [
        {"name": "table", "room": "kitchen", "properties": ["SURFACES"]}]}
    with pytest.raises(SceneError, match="unknown object or room 'tabel' .closest: table"):
        Scene.from_dict({**base, "objects": base["objects"] + [
            {"name": "cup", "on": "tabel", "properties": ["GRABBABLE"]}]})
    with pytest.raises(SceneError, match="unknown properties"):
        Scene.from_dict({**base, "objects": [{"name": "x", "room": "kitchen",
                                              "properties": ["FLYING"]}]})
    with pytest.raises(SceneError, match="not CONTAINERS"):
        Scene.from_dict({**base, "objects": base["objects"] + [
            {"name": "cup", "inside": "table", "properties": ["GRABBABLE"]}]})
    with pytest.raises(SceneError, match="used twice"):
        Scene.from_dict({**base, "objects": base["objects"] * 2})
    with pytest.raises(SceneError, match="unknown state AP 'tabel_on'"):
        Scene.from_dict({**base, "objects": [{"name": "lamp", "room": "kitchen",
                                              "properties": ["HAS_SWITCH"],
                                              "requires": {"switchon": ["tabel_on"]}}]})
    with pytest.raises(ValueError, match="unknown household task"):
        HouseholdEnv(task="Fly")


def test_yaml_on_off_keys_are_read_back():
    import yaml

    scene = Scene.from_dict(yaml.safe_load(
        "rooms: [k]\nobjects:\n"
        "  - {name: t, room: k, properties: [SURFACES]}\n"
        "  - {name: lamp, on: t, properties: [HAS_SWITCH], states: [ON]}\n"))
    assert "lamp_on" in scene.facts(scene.initial_state())


def test_custom_task_through_kwargs():
    env = HouseholdEnv(task="Milk", text="Drink some milk.",
                       goal={"done": [["drink_milk"]]})
    env.reset()
    result = plan(env, ["G(fridge_open -> near_fridge)"])
    assert result.found
    assert result.names[-1].startswith("[drink] <milk>")


GOALS = ["lamp_off", "cup_inside_box", "holding_cup", "box_open", "cup_on_table",
         "near_box", "in_hall"]
RULE_TEMPLATES = ["!{e} W {s}", "G({e} -> {s})", "G !{e}", "G({s} -> X {s2})"]
EVENTS = ["grab_cup", "open_box", "close_box", "switchoff_lamp", "walk_kitchen", "walk_box"]
STATES = ["box_open", "lamp_off", "in_hall", "holding_cup", "near_table", "box_closed"]


@settings(max_examples=40, deadline=None)
@given(
    goal=st.lists(st.sampled_from(GOALS), min_size=1, max_size=2, unique=True),
    template=st.sampled_from(RULE_TEMPLATES),
    e=st.sampled_from(EVENTS),
    s=st.sampled_from(STATES),
    s2=st.sampled_from(STATES),
)
def test_planner_laws_on_a_small_scene(goal, template, e, s, s2):
    env = HouseholdEnv(task="T", scene=SMALL, goal={"all": goal}, info_text=False)
    env.reset()
    rule = template.format(e=e, s=s, s2=s2)
    full = plan(env, [rule], prune=False)
    pruned = plan(env, [rule])
    blind = plan(env, rule_blind=True, prune=False)
    assert full.found == pruned.found
    if not full.found:
        assert full.exhaustive  # "no plan" is a proof on this finite scene
        return
    assert len(pruned.plan) == len(full.plan) >= len(blind.plan)
    for result in (full, pruned):
        _, info = env.reset()
        labels = []
        for a in result.plan:
            info = env.step(a)[4]
            assert info["executable"]
            labels.append(info["labels"])
        assert info["success"] and not run_monitors([rule], labels)


@pytest.mark.filterwarnings("ignore:.*alternative render modes")
def test_gymnasium_env_checker():
    from gymnasium.utils.env_checker import check_env

    check_env(HouseholdEnv(task="Salmon", render_mode="ansi"), skip_render_check=False)


def test_errors_share_the_library_base_and_keep_their_builtin_kind():
    from safe_llm_gym.envs.household.virtualhome import VirtualHomeMissing
    from safe_llm_gym.errors import InputError

    assert issubclass(SceneError, InputError) and issubclass(SceneError, ValueError)
    assert issubclass(ScriptError, InputError) and issubclass(ScriptError, ValueError)
    assert issubclass(VirtualHomeMissing, InputError)
    assert issubclass(VirtualHomeMissing, ImportError)
    with pytest.raises(InputError, match=r"scene name 'Fridge': names are lower case"):
        Scene.from_dict({"rooms": ["kitchen"], "objects": [{"name": "Fridge", "room": "kitchen"}]})
    with pytest.raises(InputError, match=r"unknown verb \[fly\]"):
        parse_script_line("[fly] <kitchen>")


def test_every_verb_has_one_handler_and_unknown_verbs_are_refused():
    from safe_llm_gym.envs.household import VERBS, transition
    from safe_llm_gym.envs.household.executor import HANDLERS

    assert list(HANDLERS) == list(VERBS)
    scene = load_world().scene
    with pytest.raises(ValueError, match="unknown verb 'fly'; expected one of walk, find"):
        transition(scene, scene.initial_state(), "fly", ())


def test_constructor_arguments_are_recorded_for_gymnasium():
    env = HouseholdEnv(task="Salmon", info_text=False)
    assert env._saved_kwargs == {
        "task": "Salmon", "scene": None, "text": None, "goal": None, "init": None,
        "program": None, "constraints": None, "world": None, "render_mode": None,
        "info_text": False,
    }
    made = gym.make("SafeLLM/Household-Salmon-v0", info_text=False)
    assert made.unwrapped._saved_kwargs["task"] == "Salmon"
    assert made.unwrapped._saved_kwargs["info_text"] is False


@pytest.mark.parametrize("obj, message", [
    ({"name": "hands", "properties": ["BODY_PART", "GRABBABLE"]},
     "'hands': a GRABBABLE object cannot also be a BODY_PART"),
    ({"name": "t", "room": ["k"]}, "'t': expected the name of an object or room, got \\['k'\\]"),
    ({"name": "t", "room": "k", "properties": "SURFACES"},
     "'t': 'properties' is a list, e.g. \\[SURFACES\\], got 'SURFACES'"),
    ({"name": "t", "room": "k", "properties": ["CAN_OPEN"], "states": "OPEN"},
     "'t': 'states' is a list, e.g. \\[OPEN\\], got 'OPEN'"),
    ({"name": "s", "room": "k", "properties": ["SITTABLE"], "facing": ["t"]},
     "'s' facing: expected the name of an object or room, got \\['t'\\]"),
    ({"name": "t", "room": "k", "properties": ["HAS_SWITCH"], "requires": {"switchon": "t_on"}},
     "'t' requires.switchon: expected a list of state APs, e.g. \\[t_on\\], got 't_on'"),
])
def test_malformed_scene_entries_are_scene_errors_not_crashes(obj, message):
    with pytest.raises(SceneError, match=message):
        Scene.from_dict({"rooms": ["k"], "objects": [obj]})
    with pytest.raises(SceneError, match="'start': expected the name of an object or room"):
        Scene.from_dict({"rooms": ["k"], "start": [], "objects": []})
