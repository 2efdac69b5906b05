"""The toy world itself: dynamics, preconditions, labels, preview == step, render."""

from __future__ import annotations

import copy

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from safe_llm_gym.envs.toy import ToyWorld


def act(env: ToyWorld, name: str):
    return env.step(env.action_names.index(name))


def test_fetch_plan_reaches_the_goal_and_preconditions_hold() -> None:
    env = ToyWorld(motion="jump")
    env.reset(seed=0)
    _, _, _, _, info = act(env, "grab_key")
    assert not info["executable"] and info["reason"] == "<key> is not here"
    assert info["labels"] == [frozenset({"key_at_tool", "gem_at_area2", "in_base"})]  # no event
    act(env, "go_to_tool")
    _, _, _, _, info = act(env, "grab_key")
    assert info["executable"] and {"grab_key", "holding_key"} <= info["labels"][-1]
    act(env, "go_to_area2")
    _, _, _, _, info = act(env, "grab_gem")
    assert info["reason"] == "<gem> is inside the closed <chest>: open it first"
    for name in ("open_chest", "grab_gem", "go_to_base"):
        _, _, term, _, info = act(env, name)
        assert info["executable"], name
    obs, reward, term, trunc, info = act(env, "drop_gem")
    assert term and not trunc and reward == 1.0 and info["success"]
    assert "gem_at_base" in info["labels"][-1] and env.observation_space.contains(obs)
    assert "The gem is in base." in info["text"]


@settings(max_examples=30, deadline=None)
@given(st.sampled_from(["steps", "jump"]), st.lists(st.integers(0, 11), max_size=30))
def test_preview_predicts_step_and_commits_nothing(motion: str, actions: list[int]) -> None:
    env = ToyWorld(motion=motion)
    env.reset(seed=0)
    for a in actions:
        before = copy.deepcopy(env.state_key())
        predicted = env.preview(a)
        assert env.state_key() == before
        assert env.preview_all()[a] == predicted
        _, _, term, _, info = env.step(a)
        assert info["labels"] == predicted
        assert all(lab <= frozenset(env.propositions) for lab in predicted)
        if term:
            break


def test_motion_steps_honour_obstacles_and_call_back() -> None:
    env = ToyWorld()
    env.reset(seed=0)
    seen: list[frozenset[str]] = []
    env.label_callback = seen.append
    env.obstacles = frozenset({"in_area1"})
    _, _, _, _, info = act(env, "go_to_tool")
    assert seen == info["labels"] and len(seen) == 8  # around area1 through row 2
    assert not any("in_area1" in lab for lab in seen) and "in_tool" in seen[-1]
    env.obstacles = frozenset({"in_base"})
    _, _, _, _, info = act(env, "go_to_base")
    assert not info["executable"] and "avoiding the obstacle" in info["reason"]


def test_render_and_argument_checks() -> None:
    env = ToyWorld(render_mode="ansi")
    env.reset(seed=0)
    text = env.render()
    assert text.splitlines()[4] == "@BAAATT" and "You are in base" in text
    assert ToyWorld().render() is None
    with pytest.raises(ValueError, match="motion must be"):
        ToyWorld(motion="fly")
    with pytest.raises(ValueError, match="not inside the"):
        ToyWorld(regions={"r": (0, 0, 9, 9)}, objects={}, chests={}, start="r", goal=())
    with pytest.raises(ValueError, match="goal names unknown state APs"):
        ToyWorld(goal=["at_moon"])
    with pytest.raises(ValueError, match=r"must be an integer in \[0, 12\), got 99"):
        ToyWorld().step(99)
    assert np.all(ToyWorld().reset(seed=1)[0] == ToyWorld().reset(seed=2)[0])
