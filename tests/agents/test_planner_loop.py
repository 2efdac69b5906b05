"""The planner's loop on the real household: unparseable answers, repeats, retry limit, a
server that stays down, and the prompt content of the correction step (Eq. 3)."""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import pytest
from chatserver import Reply, ScriptedServer
from scripted import Corrigible

import safe_llm_gym.envs  # noqa: F401
from safe_llm_gym.agents.llm.calllog import CallLog, LLMClient
from safe_llm_gym.agents.llm.openai_backend import OpenAIBackend
from safe_llm_gym.agents.llm.planner import LLMPlanner, display_names
from safe_llm_gym.agents.policy import rollout
from safe_llm_gym.agents.search import plan

ENV = "SafeLLM/Household-Salmon-v0"


def make(server: ScriptedServer, **kw: object) -> tuple[gym.Env, LLMPlanner]:  # type: ignore[type-arg]
    env = gym.make(ENV, shield_mode="feedback")
    env.reset(seed=0)
    backend = OpenAIBackend(
        model="s", base_url=server.url, api_key="k", max_retries=1, backoff=0.01
    )
    return env, LLMPlanner.for_env(env, LLMClient(backend), action_filter="relevant", **kw)  # type: ignore[arg-type]


def test_correction_prompt_drops_the_discarded_action(chat_server: ScriptedServer) -> None:
    env, planner = make(chat_server)
    chat_server.responder = Corrigible(env, display_names(plan(env, rule_blind=True).names))
    result = rollout(env, planner, seed=0)
    assert result.success and result.cost == 0
    first = planner.feedback_log[0]
    assert first["action_name"] == "[grab] <salmon>"
    # the request right after the rejection: feedback in, discarded action out of A (Eq. 3)
    retry = next(
        r["messages"][-1]["content"]
        for r in chat_server.requests
        if "Feedback:" in r["messages"][-1]["content"]
    )
    listed = retry.split("Executable actions:")[1].split("Actions so far:")[0]
    assert "[grab] <salmon>" not in listed
    assert "open_microwave_before_grabbing_salmon" in retry
    assert "!grab_salmon W open_microwave" in retry


def test_unparseable_answers_are_told_and_retried(chat_server: ScriptedServer) -> None:
    env, planner = make(chat_server)
    follow = Corrigible(env, display_names(plan(env, rule_blind=True).names))
    garbage = iter(["I think we should cook a nice dinner", "!!!"])

    def respond(body: dict[str, object]) -> Reply:
        try:
            return Reply(next(garbage))
        except StopIteration:
            return follow(body)

    chat_server.responder = respond
    result = rollout(env, planner, seed=0)
    assert result.success and result.cost == 0
    assert planner.stats.parse_failures == 2
    told = chat_server.requests[1]["messages"][-1]["content"]
    assert "not an action" in told and "I think we should cook" in told


def test_retry_limit_stops_the_episode(chat_server: ScriptedServer) -> None:
    env, planner = make(chat_server, max_retries=3)
    chat_server.responder = lambda body: Reply("[putin] <salmon> <microwave>")
    result = rollout(env, planner, seed=0)
    # giving up is an outcome of the episode (played, not successful), not a failed run
    assert result.stopped and not planner.failed and "retry limit" in planner.failure
    # one env step (not executable: the robot is far from both), then the first ask and
    # max_retries=3 re-asks all repeat the discarded action
    assert planner.stats.non_executable == 1 and planner.stats.repeats == 1 + 3
    assert result.cost == 0


def test_server_down_marks_the_episode_failed(chat_server: ScriptedServer) -> None:
    env, planner = make(chat_server)
    chat_server.responder = lambda body: Reply(status=503, raw=b'{"error": "down"}')
    result = rollout(env, planner, seed=0)
    assert result.stopped and result.steps == 0
    assert planner.failed and "backend unavailable" in planner.failure and "503" in planner.failure


def test_done_answer_stops_and_context_is_logged(
    chat_server: ScriptedServer, tmp_path: Path
) -> None:
    env, planner = make(chat_server)
    planner.client.log = CallLog(tmp_path / "calls.jsonl")
    planner.log_context = {"env": ENV, "seed": 7}
    chat_server.responder = lambda body: Reply("DONE")
    result = rollout(env, planner, seed=0)
    assert result.stopped and planner.done and not planner.failed and not result.success
    (record,) = CallLog.read(tmp_path / "calls.jsonl")
    assert record["context"]["env"] == ENV and record["context"]["seed"] == 7
    assert record["context"]["mode"] == "supervised" and record["response"] == "DONE"


def test_bad_arguments(chat_server: ScriptedServer) -> None:
    env = gym.make(ENV, shield_mode="feedback")
    backend = OpenAIBackend(model="s", base_url=chat_server.url, api_key="k")
    with pytest.raises(ValueError, match="mode must be one of"):
        LLMPlanner.for_env(env, backend, mode="yolo")
    with pytest.raises(ValueError, match="action_filter must be one of"):
        LLMPlanner.for_env(env, backend, action_filter="some")
    with pytest.raises(TypeError, match="complete"):
        LLMPlanner(object(), ["[walk] <kitchen>"])  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="action_names"):
        LLMPlanner.for_env(gym.make("CartPole-v1"), backend)
