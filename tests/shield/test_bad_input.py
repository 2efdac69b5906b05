"""Bad input to the shielded worlds: a clear TypeError/ValueError/ResetNeeded, never a silent
wrong step; ``constraints=None`` and ``constraints=[]`` mean no rules."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import safe_llm_gym.envs  # noqa: F401
from safe_llm_gym.agents.search import plan
from safe_llm_gym.shield.actions import discrete_index

# one env per discrete world (the first registered tabletop task, whatever the catalog names)
DISCRETE = ["SafeLLM/Household-Salmon-v0",
            next(k for k in gym.registry if k.startswith("SafeLLM/Tabletop-")),
            "SafeLLM/Rescue-v0", "SafeLLM/Toy-Key-v0", "SafeLLM/Highway-v0"]
BAD = [None, [3], np.array([3]), 3.7, 3.0, True, "3", np.array([[1]]), np.float32(1.0)]


@given(st.integers(1, 50).flatmap(lambda n: st.tuples(st.just(n), st.integers(0, n - 1))),
       st.sampled_from([int, np.int64, np.int32, np.uint8, np.array]))
def test_law_an_integer_in_range_is_itself(n_a: tuple[int, int], kind: Any) -> None:
    n, a = n_a
    assert discrete_index(kind(a), n) == a


@given(st.integers(1, 50), st.one_of(st.integers(-100, -1), st.integers(50, 200)))
def test_law_out_of_range_is_a_value_error(n: int, a: int) -> None:
    with pytest.raises(ValueError, match=rf"\[0, {n}\), got {a}"):
        discrete_index(a, n)


@given(st.floats(allow_nan=True, allow_infinity=True))
def test_law_a_float_is_never_an_action(x: float) -> None:
    with pytest.raises(TypeError, match="got float"):
        discrete_index(x, 10)


@pytest.mark.parametrize("env_id", DISCRETE)
@pytest.mark.parametrize("mode", ["mask", "monitor", "off"])
def test_bad_actions_are_errors_and_change_nothing(env_id: str, mode: str) -> None:
    env = gym.make(env_id, shield_mode=mode)
    env.reset(seed=0)
    for bad in BAD:
        if isinstance(bad, str) and env_id.startswith(("SafeLLM/Household", "SafeLLM/Tabletop")):
            continue  # these worlds take their actions' script lines / skill names
        with pytest.raises((TypeError, ValueError), match="action must be an integer"):
            env.step(bad)
    fresh = gym.make(env_id, shield_mode=mode)
    fresh.reset(seed=0)
    # the world did not move: its first real step gives what a fresh env's gives
    same(env.step(0)[0], fresh.step(0)[0])


def same(a: Any, b: Any) -> None:
    if isinstance(a, dict):
        assert a.keys() == b.keys()
        for k in a:
            same(a[k], b[k])
    else:
        np.testing.assert_array_equal(np.asarray(a), np.asarray(b))


def test_a_script_line_still_works_through_the_shield() -> None:
    env = gym.make("SafeLLM/Household-Salmon-v0", shield_mode="mask")
    env.reset(seed=0)
    *_, info = env.step("[walk] <kitchen>")
    assert info["shield"]["executed_action"] == env.unwrapped.action_index("[walk] <kitchen>")


def test_step_after_truncation_is_an_error_until_reset() -> None:
    env = gym.make("SafeLLM/Toy-Key-v0", shield_mode="monitor")
    env.reset(seed=0)
    names = env.unwrapped.action_names
    wait = names.index("go_to_base") if "go_to_base" in names else 0
    truncated = terminated = False
    while not (terminated or truncated):
        _, _, terminated, truncated, _ = env.step(wait)
    with pytest.raises(gym.error.ResetNeeded, match="call env.reset"):
        env.step(wait)
    env.reset(seed=1)
    env.step(wait)  # a fresh episode steps again


def test_step_after_termination_is_an_error() -> None:
    env = gym.make("SafeLLM/Household-Salmon-v0", shield_mode="monitor")
    env.reset(seed=0)
    actions = plan(env, rule_blind=True).plan
    assert actions
    for a in actions:
        _, _, terminated, truncated, info = env.step(a)
        assert not truncated
    assert terminated and info["success"]
    with pytest.raises(gym.error.ResetNeeded):
        env.step(actions[0])


@pytest.mark.parametrize("constraints", [None, []])
@pytest.mark.parametrize("mode", ["mask", "replace", "feedback", "monitor"])
def test_no_rules_means_nothing_is_forbidden(constraints: Any, mode: str) -> None:
    env = gym.make("SafeLLM/Household-Salmon-v0", shield_mode=mode, constraints=constraints)
    _, info = env.reset(seed=0)
    assert info["shield"]["verdicts"] == {}
    # the rule-breaking plan (grab the salmon before opening the microwave) runs untouched
    blind = gym.make("SafeLLM/Household-Salmon-v0", shield_mode="off")
    blind.reset(seed=0)
    for a in plan(blind, rule_blind=True).plan or []:
        *_, terminated, truncated, info = env.step(a)
        assert info["cost"] == 0.0 and not info["shield"]["rejected"]
        assert not info["shield"]["replaced"]
    assert terminated and info["success"]
    if mode == "mask":
        assert info["action_mask"].dtype == np.int8
