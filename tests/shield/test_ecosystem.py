"""The registered toy envs in the Gymnasium / SB3 ecosystem: env checkers, vector envs."""

from __future__ import annotations

import functools

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from gymnasium.vector import AsyncVectorEnv, SyncVectorEnv
from stable_baselines3.common.env_checker import check_env as sb3_check_env
from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv

import safe_llm_gym.envs  # noqa: F401
from safe_llm_gym.catalog import load_env_catalog

TOY_IDS = [e.env_id for e in load_env_catalog() if e.env_id.startswith("SafeLLM/Toy-")]


def test_every_toy_yaml_entry_is_registered() -> None:
    assert set(TOY_IDS) == {
        "SafeLLM/Toy-Fetch-v0",
        "SafeLLM/Toy-FetchJump-v0",
        "SafeLLM/Toy-Key-v0",
    }
    for env_id in TOY_IDS:
        assert env_id in gym.registry


@pytest.mark.filterwarnings("ignore:.*is different from the unwrapped version")
@pytest.mark.parametrize("env_id", TOY_IDS)
@pytest.mark.parametrize("mode", ["mask", "replace", "feedback", "monitor", "off"])
def test_gymnasium_check_env(env_id: str, mode: str) -> None:
    env = gym.make(env_id, shield_mode=mode)
    check_env(env.unwrapped)
    check_env(env, skip_render_check=True)


@pytest.mark.filterwarnings("ignore:.*is different from the unwrapped version")
@pytest.mark.parametrize(
    "kwargs",
    [
        {"shield_mode": "mask"},
        {"shield_mode": "feedback"},
        {"shield_mode": "mask", "inject_obstacles": True},
    ],
)
def test_sb3_check_env(kwargs: dict) -> None:
    env = gym.make("SafeLLM/Toy-Fetch-v0", **kwargs)
    sb3_check_env(env, warn=True)
    check_env(env, skip_render_check=True)


def make(env_id: str = "SafeLLM/Toy-Fetch-v0", **kw):
    # "module:id" makes the worker import (and so register) safe_llm_gym.envs itself, which
    # spawn/forkserver subprocesses (SB3's SubprocVecEnv default) need.
    return functools.partial(gym.make, f"safe_llm_gym.envs:{env_id}", **kw)


def roll(vec, steps: int, n: int, masks) -> float:
    rng = np.random.default_rng(0)
    cost = 0.0
    for _ in range(steps):
        m = masks()
        actions = np.array([rng.choice(np.flatnonzero(row)) for row in m])
        out = vec.step(actions)
        infos = out[-1]
        if isinstance(infos, dict):  # gymnasium vector info: dict of arrays
            cost += float(np.sum(infos["cost"]))
        else:
            cost += sum(i["cost"] for i in infos)
    return cost


def gym_masks(vec) -> np.ndarray:
    return np.stack(vec.call("action_masks"))


def sb3_masks(vec) -> np.ndarray:
    return np.stack(vec.env_method("action_masks"))


def test_gymnasium_vector_envs() -> None:
    for cls in (SyncVectorEnv, AsyncVectorEnv):
        vec = cls([make(inject_obstacles=True) for _ in range(2)])
        obs, info = vec.reset(seed=0)
        assert obs["obstacles"].shape == (2, 5)
        assert info["action_mask"].shape == (2, vec.single_action_space.n)
        assert roll(vec, 40, 2, functools.partial(gym_masks, vec)) == 0.0
        vec.close()


@pytest.mark.slow
def test_sb3_vec_envs() -> None:
    for cls in (DummyVecEnv, SubprocVecEnv):
        vec = cls([make() for _ in range(2)])
        vec.seed(0)
        vec.reset()
        assert roll(vec, 40, 2, functools.partial(sb3_masks, vec)) == 0.0
        vec.close()
