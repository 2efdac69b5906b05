"""Every registered catalog env (all worlds) passes Gymnasium's and SB3's env checkers, shielded
in its default mode and bare."""

from __future__ import annotations

import warnings

import gymnasium as gym
import pytest
from gymnasium.utils.env_checker import check_env
from stable_baselines3.common.env_checker import check_env as sb3_check_env

import safe_llm_gym.envs  # noqa: F401
from safe_llm_gym.catalog import load_env_catalog

ALL_IDS = [e.env_id for e in load_env_catalog()]


@pytest.mark.filterwarnings("ignore")
@pytest.mark.parametrize("env_id", ALL_IDS)
def test_registered_env_passes_the_checkers(env_id: str) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        env = gym.make(env_id)
        check_env(env.unwrapped, skip_render_check=True)
        check_env(env, skip_render_check=True)
        sb3_check_env(env, warn=False)
        assert "shield" in env.reset(seed=0)[1]
        bare = gym.make(env_id, shield_mode="off")
        check_env(bare, skip_render_check=True)
