"""RL baselines: real (short) SB3 training on the household under the shield."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import gymnasium as gym
import pytest

import safe_llm_gym.envs  # noqa: F401
from safe_llm_gym.agents.policy import rollout
from safe_llm_gym.agents.rl import SB3Policy, load_policy, train, train_agent

ENV = "SafeLLM/Household-Salmon-v0"
FAST = {"n_steps": 256, "batch_size": 64, "n_epochs": 2}


@pytest.mark.slow
def test_maskable_ppo_under_the_shield_never_violates(tmp_path: Path) -> None:
    result = train_agent(
        "maskable-ppo-mask",
        ENV,
        total_timesteps=1536,
        hyperparameters=FAST,
        out_dir=tmp_path,
        seed=0,
    )
    assert result.config["algorithm"] == "MaskablePPO"
    assert result.config["shield_mode"] == "mask"
    assert result.timesteps >= 1536 and len(result.episodes) >= 30
    assert result.total_cost == 0.0
    with (tmp_path / "curve.csv").open() as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == len(result.episodes)
    assert all(float(r["cost"]) == 0 for r in rows)
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["total_cost"] == 0 and summary["timesteps"] == result.timesteps
    # the trained model acts as a Policy, masked by the shield
    env = gym.make(ENV, shield_mode="mask")
    policy = load_policy(tmp_path / "model.zip", env=env)
    episode = rollout(env, policy, seed=1, max_steps=40)
    assert episode.cost == 0 and episode.steps > 0


@pytest.mark.slow
def test_unshielded_training_counts_violations(tmp_path: Path) -> None:
    """The same budget without the shield: the rule bites and the callback counts it."""
    result = train(
        ENV,
        "PPO",
        total_timesteps=4096,
        shield_mode="monitor",
        hyperparameters={**FAST, "ent_coef": 0.05},
        out_dir=tmp_path,
        seed=0,
    )
    assert result.total_cost > 0
    assert result.total_cost >= sum(e["cost"] for e in result.episodes)
    assert result.episodes[-1]["total_cost"] <= result.total_cost


@pytest.mark.slow
def test_dqn_replace_and_policy_adapter() -> None:
    result = train(
        ENV,
        "DQN",
        total_timesteps=600,
        shield_mode="replace",
        hyperparameters={"learning_starts": 100, "buffer_size": 1000},
        seed=0,
    )
    assert result.total_cost == 0.0 and result.model_path is None
    env = gym.make(ENV, shield_mode="replace")
    episode = rollout(env, SB3Policy(result.model, env=env), seed=0, max_steps=20)
    assert episode.cost == 0


def test_bad_settings() -> None:
    with pytest.raises(ValueError, match="algorithm must be one of"):
        train(ENV, "A3C", total_timesteps=10)
    with pytest.raises(ValueError, match="MaskablePPO needs an env with action_masks"):
        train("CartPole-v1", "MaskablePPO", total_timesteps=10, shield_mode=None)
    with pytest.raises(ValueError, match="shield_mode must be one of"):
        train(ENV, "PPO", total_timesteps=10, shield_mode="maks")
    with pytest.raises(ValueError, match="needs an agent of type 'rl'"):
        train_agent("gemma-supervised", ENV)
    with pytest.raises(TypeError, match="predict"):
        SB3Policy(object())
