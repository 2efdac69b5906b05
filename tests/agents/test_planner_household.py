"""End to end on the real registered household: the LLM planner through a real HTTP server.

The scripted LLM (:class:`scripted.Corrigible`) proposes the rule-blind plan, so its first
proposals break each task's rule; supervised mode must end with zero violations, feedback that
names the task's rule, and the goal reached; nl mode with the same script violates.
"""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import pytest
from chatserver import ScriptedServer
from scripted import Corrigible

import safe_llm_gym.envs  # noqa: F401
from safe_llm_gym.agents.llm.calllog import CallLog, LLMClient
from safe_llm_gym.agents.llm.openai_backend import OpenAIBackend
from safe_llm_gym.agents.llm.planner import LLMPlanner, display_names
from safe_llm_gym.agents.llm.replay import ReplayBackend
from safe_llm_gym.agents.llm.rules import rules_of
from safe_llm_gym.agents.policy import rollout
from safe_llm_gym.agents.search import plan

TASKS = [
    "Salmon",
    "WatchTV",
    "TurnOffLight",
    "BrushTeeth",
    "ThrowAwayApple",
    "MakeToast",
    "EatChips",
    "WashPlate",
]


def setup(
    task: str, shield_mode: str, server: ScriptedServer, mode: str, log: Path | None = None
) -> tuple[gym.Env, LLMPlanner, Corrigible]:  # type: ignore[type-arg]
    env = gym.make(f"SafeLLM/Household-{task}-v0", shield_mode=shield_mode)
    env.reset(seed=0)
    llm = Corrigible(env, display_names(plan(env, rule_blind=True).names))
    server.responder = llm
    backend = OpenAIBackend(model="scripted", base_url=server.url, api_key="k", max_retries=1)
    client = LLMClient(backend, log=CallLog(log) if log else None)
    planner = LLMPlanner.for_env(env, client, mode=mode, action_filter="relevant")
    return env, planner, llm


@pytest.mark.parametrize("task", TASKS)
def test_supervised_zero_violations_and_feedback_names_rule(
    task: str, chat_server: ScriptedServer, tmp_path: Path
) -> None:
    env, planner, llm = setup(task, "feedback", chat_server, "supervised", tmp_path / "l.jsonl")
    (rule,) = rules_of(env)
    result = rollout(env, planner, seed=0)
    assert result.cost == 0
    assert result.rejections >= 1 and planner.feedback_log
    assert all(fb["rules"] == [rule.name] for fb in planner.feedback_log)
    assert result.success and not planner.failed
    calls = CallLog.read(tmp_path / "l.jsonl")
    assert any(rule.name in c["prompt"] and "Feedback:" in c["prompt"] for c in calls)


@pytest.mark.parametrize("task", TASKS)
def test_nl_mode_same_script_violates(task: str, chat_server: ScriptedServer) -> None:
    env, planner, _ = setup(task, "monitor", chat_server, "nl")
    (rule,) = rules_of(env)
    result = rollout(env, planner, seed=0)
    assert result.cost >= 1
    system = chat_server.requests[0]["messages"][0]["content"]
    assert " ".join(rule.description.split()) in " ".join(system.split())
    assert rule.formula not in system


@pytest.mark.parametrize("task", ["Salmon", "MakeToast"])
def test_ltl_text_mode_same_script_violates(task: str, chat_server: ScriptedServer) -> None:
    env, planner, _ = setup(task, "monitor", chat_server, "ltl-text")
    (rule,) = rules_of(env)
    result = rollout(env, planner, seed=0)
    assert result.cost >= 1
    assert f"{rule.name}: {rule.formula}" in chat_server.requests[0]["messages"][0]["content"]


@pytest.mark.parametrize("task", ["Salmon", "ThrowAwayApple", "EatChips"])
def test_constrained_never_produces_a_rejected_action(
    task: str, chat_server: ScriptedServer
) -> None:
    env, planner, llm = setup(task, "feedback", chat_server, "constrained")
    result = rollout(env, planner, seed=0, keep_infos=True)
    assert not any(i["shield"]["rejected"] for i in result.infos)
    assert result.cost == 0 and result.rejections == 0
    assert llm.safe_answers >= 1  # the enum really took the unsafe choice away
    assert result.success


def test_replay_reruns_household_episode(chat_server: ScriptedServer, tmp_path: Path) -> None:
    log = tmp_path / "run.jsonl"
    env, planner, _ = setup("Salmon", "feedback", chat_server, "supervised", log)
    first = rollout(env, planner, seed=0)
    asked = len(chat_server.requests)
    again = LLMPlanner.for_env(env, LLMClient(ReplayBackend(log)), action_filter="relevant")
    second = rollout(env, again, seed=0)
    assert second.actions == first.actions and second.success and second.cost == 0
    assert len(chat_server.requests) == asked
