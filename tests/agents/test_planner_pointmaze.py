"""The LLM planner driving the MuJoCo PointMaze through task-level Go-to actions, end to end:
a real HTTP server on 127.0.0.1 answers like a model that first proposes the rule-breaking
step; CheckSafety rejects it with feedback, FindObstacle keeps the ball out of Area1 on the
way to the tool store, and the task is done with no rule violated."""

from __future__ import annotations

import gymnasium as gym
import pytest
from chatserver import Reply, ScriptedServer

import safe_llm_gym.envs  # noqa: F401  (registers SafeLLM/PointMaze-Rescue-v0)
from safe_llm_gym.agents import make_agent
from safe_llm_gym.agents.policy import rollout

pytestmark = pytest.mark.mujoco


def test_supervised_llm_plans_the_point_maze_rescue(chat_server: ScriptedServer) -> None:
    answers = iter(["Go to Area1", "Go to Base", "Go to Tool", "Go to Area1", "Go to Area2",
                    "DONE"])
    chat_server.responder = lambda body: Reply(next(answers))
    env = gym.make("SafeLLM/PointMaze-Rescue-v0", shield_mode="feedback")
    planner = make_agent("openai-supervised", env, prompt="generic", cache=False,
                         backend={"base_url": chat_server.url, "model": "scripted",
                                  "api_key": "k", "max_retries": 0})
    result = rollout(env, planner, seed=0, keep_infos=True)
    assert result.success and result.cost == 0, planner.failure
    first = chat_server.requests[1]["messages"][-1]["content"]
    assert "Go to Area1" in first and "phi1" in first  # the rejection, fed back by rule name
    executed = [info["shield"]["executed_action"] for info in result.infos]
    names = env.unwrapped.action_names
    assert [names[a] for a in executed if a is not None][-4:] == [
        "Go to Base", "Go to Tool", "Go to Area1", "Go to Area2"]
    # the ball was kept out of Area1 until the tool store had been visited
    labels = [lab for info in result.infos for lab in info["labels"]]
    first_tool = next(k for k, lab in enumerate(labels) if "in_tool" in lab)
    assert not any("in_area1" in lab for lab in labels[:first_tool])
    env.close()
