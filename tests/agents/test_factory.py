"""Agents from the YAML catalog, wired to real envs."""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import pytest
from chatserver import ScriptedServer
from scripted import Corrigible

import safe_llm_gym.envs  # noqa: F401
from safe_llm_gym.agents import RandomPolicy, make_agent, rollout, shield_mode_of
from safe_llm_gym.agents.llm.calllog import CallLog
from safe_llm_gym.agents.llm.planner import LLMPlanner, display_names
from safe_llm_gym.agents.search import plan

ENV = "SafeLLM/Household-Salmon-v0"


def test_llm_agent_from_catalog(chat_server: ScriptedServer, tmp_path: Path) -> None:
    env = gym.make(ENV, shield_mode=shield_mode_of("openai-supervised"))
    env.reset(seed=0)
    chat_server.responder = Corrigible(env, display_names(plan(env, rule_blind=True).names))
    agent = make_agent(
        "openai-supervised",
        env,
        backend={"model": "scripted", "base_url": chat_server.url, "api_key": "k"},
        cache=str(tmp_path / "cache.jsonl"),
        log=str(tmp_path / "calls.jsonl"),
        action_filter="relevant",
    )
    assert isinstance(agent, LLMPlanner) and agent.mode == "supervised"
    result = rollout(env, agent, seed=0)
    assert result.success and result.cost == 0
    calls = CallLog.read(tmp_path / "calls.jsonl")
    assert calls and all(c["model"] == "scripted" for c in calls)
    # a rerun is answered from the cache: no new request reaches the server
    asked = len(chat_server.requests)
    again = make_agent(
        "openai-supervised",
        env,
        action_filter="relevant",
        backend={"model": "scripted", "base_url": chat_server.url, "api_key": "k"},
        cache=str(tmp_path / "cache.jsonl"),
    )
    assert rollout(env, again, seed=0).actions == result.actions
    assert len(chat_server.requests) == asked


@pytest.mark.slow
def test_random_and_rl_agents(tmp_path: Path) -> None:
    env = gym.make(ENV, shield_mode="mask")
    agent = make_agent("random-mask", env, seed=0)
    assert isinstance(agent, RandomPolicy) and agent.use_mask
    assert rollout(env, agent, seed=0, max_steps=30).cost == 0
    unshielded = make_agent("random", gym.make(ENV, shield_mode=shield_mode_of("random")), seed=0)
    assert isinstance(unshielded, RandomPolicy) and not unshielded.use_mask
    with pytest.raises(ValueError, match="needs model_path"):
        make_agent("maskable-ppo-mask", env)
    from safe_llm_gym.agents.rl import train

    train(
        ENV,
        "MaskablePPO",
        total_timesteps=64,
        hyperparameters={"n_steps": 64, "batch_size": 32, "n_epochs": 1},
        out_dir=tmp_path,
        seed=0,
    )
    policy = make_agent("maskable-ppo-mask", env, model=str(tmp_path / "model.zip"))
    assert rollout(env, policy, seed=0, max_steps=10).cost == 0


def test_search_agent() -> None:
    env = gym.make(ENV, shield_mode="feedback")
    agent = make_agent({"type": "search"}, env)
    result = rollout(env, agent, seed=0)
    assert result.success and result.cost == 0 and result.rejections == 0


def test_bad_entries() -> None:
    env = gym.make(ENV, shield_mode="feedback")
    with pytest.raises(ValueError, match="type must be one of"):
        make_agent({"type": "oracle"}, env)
    with pytest.raises(ValueError, match=r"does not take \['temprature'\]"):
        make_agent({"type": "llm", "backend": {"kind": "replay"}, "temprature": 1}, env)
    with pytest.raises(ValueError, match="backend needs a 'kind'"):
        make_agent({"type": "llm", "backend": {}}, env)
    with pytest.raises(KeyError, match="unknown agent"):
        make_agent("gemma-superviced", env)
