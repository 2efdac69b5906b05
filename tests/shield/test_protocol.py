"""The env contract: check_shieldable finds what the shipped worlds offer, and names every
member an env gets wrong, once, with the env's class, before the wrapper touches it."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import safe_llm_gym.envs  # noqa: F401  (registers the SafeLLM ids)
from safe_llm_gym.envs.toy import ToyWorld
from safe_llm_gym.errors import InputError
from safe_llm_gym.shield import (
    LabellingWrapper,
    MotionEnv,
    ShieldableEnv,
    ShieldContractError,
    ShieldWrapper,
    check_shieldable,
)


class Bare(gym.Env):  # type: ignore[type-arg]
    """A one-action env; the tests add or break members on subclasses."""

    observation_space = gym.spaces.Discrete(1)
    action_space = gym.spaces.Discrete(2)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        return 0, {}

    def step(self, action):
        return 0, 0.0, False, False, {"labels": [frozenset({"hot"} if action else ())]}


def test_the_shipped_worlds_follow_the_contract() -> None:
    toy = check_shieldable(ToyWorld(motion="jump"))
    assert (toy.env_name, toy.preview, toy.state_key, toy.action_label, toy.motion) == (
        "ToyWorld", True, True, True, False)
    walk = ToyWorld(motion="steps")
    assert check_shieldable(walk).motion and isinstance(walk, MotionEnv)
    household = check_shieldable(gym.make("SafeLLM/Household-Salmon-v0", shield_mode="off"))
    assert household.preview_all and household.action_index and not household.motion
    assert isinstance(ToyWorld(), ShieldableEnv)


def test_a_wrapper_supplies_the_vocabulary() -> None:
    env = LabellingWrapper(gym.make("CartPole-v1"), ["left"], lambda *a: set(), ["left"])
    contract = check_shieldable(env)
    assert contract.propositions == ("left",) and contract.obstacle_propositions == ("left",)
    assert not contract.preview and contract.env_name == "CartPoleEnv"
    assert check_shieldable(gym.make("CartPole-v1"), propositions=["p"]).propositions == ("p",)


def test_every_problem_is_named_at_once() -> None:
    class Broken(Bare):
        propositions = "hot"  # a string, not a sequence of names
        preview = 3
        state_key = "key"
        obstacles = frozenset()  # a motion env without label_callback

    with pytest.raises(ShieldContractError) as err:
        check_shieldable(Broken())
    text = str(err.value)
    assert text.startswith("Broken does not follow the shield's env contract:")
    lines = text.splitlines()[1:]
    assert len(lines) == 4 and all(line.startswith("- ") for line in lines)
    for member in ("'propositions'", "'preview'", "'state_key'", "'label_callback'"):
        assert member in text
    assert "preview(action) ->" in text and "state_key() ->" in text
    assert isinstance(err.value, InputError) and isinstance(err.value, ValueError)


def test_wrong_members_are_named_with_what_they_should_be() -> None:
    class BadNames(Bare):
        propositions = ("hot", 3)
        obstacle_propositions = "hot"
        action_names = 7

    with pytest.raises(ShieldContractError) as err:
        check_shieldable(BadNames())
    text = str(err.value)
    assert "'propositions' holds 3 (int)" in text
    assert "'obstacle_propositions' is str" in text
    assert "'action_names' is int" in text


def test_none_means_absent() -> None:
    class NoPreview(Bare):
        propositions = ("hot",)
        preview = None

    contract = check_shieldable(NoPreview())
    assert not contract.preview and contract.propositions == ("hot",)


def test_the_wrapper_checks_the_contract_before_it_builds_anything() -> None:
    class HalfMotion(Bare):
        propositions = ("hot",)
        label_callback = None

    with pytest.raises(ShieldContractError, match="has 'label_callback' but no 'obstacles'"):
        ShieldWrapper(HalfMotion(), [("cool", "G !hot")])

    class Fine(Bare):
        propositions = ("hot",)

    env = ShieldWrapper(Fine(), [("cool", "G !hot")], mode="mask")
    _, info = env.reset(seed=0)
    assert env.contract.env_name == "Fine" and info["action_mask"].tolist() == [1, 0]
    _, _, _, _, info = env.step(np.int64(1))
    assert info["shield"]["replaced"] and info["shield"]["executed_action"] == 0


def test_the_envs_default_fallback_is_used_when_none_is_given() -> None:
    class PrefersZero:
        def __call__(self, proposed, safe, shield):
            return 0 if safe is not None and safe[0] else None

    class WithFallback(Bare):
        propositions = ("hot",)

        @property
        def default_fallback(self) -> PrefersZero:
            return PrefersZero()

    env = ShieldWrapper(WithFallback(), [("cool", "G !hot")], mode="replace")
    assert isinstance(env.fallback, PrefersZero)
    env.reset(seed=0)
    assert env.step(1)[-1]["shield"]["executed_action"] == 0

    class BadFallback(Bare):
        propositions = ("hot",)
        default_fallback = "brake"

    with pytest.raises(ShieldContractError, match="'default_fallback' is str"):
        check_shieldable(BadFallback())
