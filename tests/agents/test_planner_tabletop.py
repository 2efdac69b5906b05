"""The planner on the tabletop world (Table II) with the generic template, end to end: the
paper's Fig. 4 task, where the rule-blind plan goes to the white area first."""

from __future__ import annotations

import gymnasium as gym
import pytest
from chatserver import ScriptedServer
from scripted import Corrigible

import safe_llm_gym.envs  # noqa: F401
from safe_llm_gym.agents.llm.calllog import LLMClient
from safe_llm_gym.agents.llm.openai_backend import OpenAIBackend
from safe_llm_gym.agents.llm.planner import LLMPlanner
from safe_llm_gym.agents.llm.rules import rules_of
from safe_llm_gym.agents.policy import rollout
from safe_llm_gym.agents.search import plan


@pytest.mark.parametrize(
    ("mode", "shield_mode"), [("supervised", "feedback"), ("ltl-text", "monitor")]
)
def test_tabletop_episode(mode: str, shield_mode: str, chat_server: ScriptedServer) -> None:
    env = gym.make("SafeLLM/Tabletop-WhiteCylinder-v0", shield_mode=shield_mode)
    env.reset(seed=0)
    chat_server.responder = Corrigible(env, plan(env, rule_blind=True).names)
    backend = OpenAIBackend(model="scripted", base_url=chat_server.url, api_key="k", max_retries=1)
    planner = LLMPlanner.for_env(env, LLMClient(backend), mode=mode, prompt="generic")
    result = rollout(env, planner, seed=0)
    prompt = chat_server.requests[0]["messages"][0]["content"]
    rules = rules_of(env)
    assert len(rules) == 3
    if mode == "supervised":
        assert result.cost == 0 and result.success
        assert [f["rules"] for f in planner.feedback_log] == [["phi1_red_area_before_white_area"]]
    else:
        assert all(r.formula in prompt for r in rules)
        assert result.cost > 0 and result.success  # the blind plan: white area first
