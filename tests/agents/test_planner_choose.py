"""The planner's choose mode (SayCan-style choice among the listed actions), its sampling
from scores, revisit avoidance, example plans and the rules it learns from feedback.

The backend here scores each choice by a fixed preference table (a real Backend object,
called through the real LLMClient and response cache); the real model's scores are tested
in test_llama_cpp.py."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import safe_llm_gym.envs  # noqa: F401
from safe_llm_gym.agents.llm.backend import ChatRequest, Completion
from safe_llm_gym.agents.llm.calllog import LLMClient, ResponseCache
from safe_llm_gym.agents.llm.planner import LLMPlanner


class TableScorer:
    """Scores choices with ``prefer(choice, prompt)`` (higher is better); records requests."""

    name = "table"
    model = "table"

    def __init__(self, prefer: Callable[[str, str], float]) -> None:
        self.prefer = prefer
        self.requests: list[ChatRequest] = []

    def complete(self, request: ChatRequest) -> Completion:
        self.requests.append(request)
        assert request.choices is not None, "choose mode must send choices"
        prompt = request.prompt_text()
        scores = {c: float(self.prefer(c, prompt)) for c in request.choices}
        best = max(request.choices, key=lambda c: scores[c])
        return Completion(text=best, backend=self.name, model=self.model,
                          extra={"choice_method": "score", "scores": scores})


def _planner(env: gym.Env, backend: TableScorer, mode: str = "supervised", **kw) -> LLMPlanner:
    return LLMPlanner.for_env(
        env, LLMClient(backend), mode=mode, prompt="household-plans", action_filter="relevant",
        choose=True, library="household", **kw,
    )


def _run(env: gym.Env, planner: LLMPlanner, steps: int = 12, seed: int = 0) -> list[str]:
    obs, info = env.reset(seed=seed)
    planner.reset(info["task"], info)
    names = []
    for _ in range(steps):
        action = planner.act(obs, info)
        if action is None:
            break
        names.append(planner.action_names[action])
        obs, _, terminated, truncated, info = env.step(action)
        if terminated or truncated:
            break
    return names


def test_choose_lists_executable_actions_and_deterministic_requests() -> None:
    env = gym.make("SafeLLM/Household-Salmon-v0", shield_mode="feedback")
    backend = TableScorer(lambda c, p: -len(c))
    planner = _planner(env, backend, temperature=0.7, seed=3)
    obs, info = env.reset(seed=0)
    planner.reset(info["task"], info)
    planner.act(obs, info)
    request = backend.requests[-1]
    executable = set(np.flatnonzero(env.unwrapped.executable_mask()))
    listed = {planner.action_names.index(c) for c in request.choices}
    assert listed <= executable
    # scores are asked for deterministically, so the cache serves every seed alike
    assert request.temperature == 0.0 and request.seed is None


def test_sampling_from_scores_follows_the_seed(tmp_path: Path) -> None:
    """At temperature > 0 the planner samples from the backend's scores with its own seeded
    generator: the same seed gives the same plan; seeds differ; the cache is shared."""
    env = gym.make("SafeLLM/Household-TurnOffLight-v0", shield_mode="feedback")
    backend = TableScorer(lambda c, p: 0.0)  # every choice equally good
    cache = ResponseCache(tmp_path / "cache.jsonl")

    def plan_of(seed: int) -> list[str]:
        planner = LLMPlanner.for_env(
            env, LLMClient(backend, cache=cache), mode="supervised", prompt="household-plans",
            action_filter="relevant", choose=True, temperature=1.0, seed=seed,
        )
        return _run(env, planner, steps=4)

    plans = [plan_of(s) for s in range(6)]
    assert plan_of(0) == plans[0]
    assert len({tuple(p) for p in plans}) > 1
    assert len(cache) < sum(len(p) for p in plans)  # identical prompts were scored once


def test_revisits_are_not_listed_while_something_new_is() -> None:
    """A no-op (walking to where the robot stands) or an undo (closing what it just opened)
    leads back to a visited state and is not offered."""
    env = gym.make("SafeLLM/Household-Salmon-v0", shield_mode="feedback")
    prefer = {"[walk] <kitchencounter>": 5.0, "[open] <microwave>": 4.0, "[close] <microwave>": 3.0}
    backend = TableScorer(lambda c, p: prefer.get(c, 0.0))
    names = _run(env, _planner(env, backend), steps=3)
    assert names[:2] == ["[walk] <kitchencounter>", "[open] <microwave>"]
    assert names[2] not in ("[walk] <kitchencounter>", "[close] <microwave>")


def test_a_rejection_teaches_the_rule_and_retrieves_rule_demonstrations() -> None:
    """Supervised: after CheckSafety rejects [grab] <salmon>, the rule's description stays in
    the prompt ("Rule: ...") with example plans that keep a similar rule, and the planner
    goes on; nl states every rule from the start; ltl-text and constrained never in words."""
    env = gym.make("SafeLLM/Household-Salmon-v0", shield_mode="feedback")
    order = ["[walk] <kitchentable>", "[grab] <salmon>", "[walk] <kitchencounter>"]
    backend = TableScorer(lambda c, p: -order.index(c) if c in order else -10.0)
    planner = _planner(env, backend)
    names = _run(env, planner, steps=3)
    assert names[:2] == ["[walk] <kitchentable>", "[grab] <salmon>"]
    assert planner.stats.rejections == 1
    prompt = backend.requests[-1].prompt_text()
    rule = "Rule: Open the microwave before you grab the salmon"
    assert rule in prompt
    assert prompt.count("Rule:") >= 2  # the learned rule plus at least one demonstration
    first = backend.requests[0].prompt_text()
    assert "Rule:" not in first

    for mode, kw, shown in (
        ("nl", {}, True),
        ("ltl-text", {}, False),
        ("constrained", {}, False),
        ("supervised", {"rules_text": True}, True),  # nl's prompt plus the shield
        ("constrained", {"rules_text": True}, True),
    ):
        backend.requests.clear()
        _run(env, _planner(env, backend, mode=mode, **kw), steps=1)
        text = backend.requests[0].prompt_text()
        assert (rule in text) is shown, (mode, kw)
        assert ("Safety rules the robot must follow" in text) is shown, (mode, kw)


def test_a_rejected_action_stays_out_while_its_rule_reads_the_same() -> None:
    """[grab] <salmon> is rejected (microwave closed): it is not offered again while the
    rule's propositions keep their truth values, and is offered again once the microwave is
    open -- and the shield then accepts it."""
    env = gym.make("SafeLLM/Household-Salmon-v0", shield_mode="feedback")
    order = [
        "[walk] <kitchentable>", "[grab] <salmon>", "[walk] <kitchencounter>",
        "[open] <microwave>",
    ]
    backend = TableScorer(lambda c, p: -order.index(c) if c in order else -10.0)
    planner = _planner(env, backend)
    names = _run(env, planner, steps=6)
    assert names[:2] == ["[walk] <kitchentable>", "[grab] <salmon>"]  # proposed, rejected
    # then the best action still allowed: not the grab again, though it scores second best
    assert names[2] == "[walk] <kitchencounter>"
    assert names[3] == "[open] <microwave>"
    assert "[grab] <salmon>" not in backend.requests[3].choices
    assert "[grab] <salmon>" not in names[2:4]
    # with the microwave open the grab is back (after walking back to the table)
    assert planner.stats.rejections == 1
    later = [c for r in backend.requests[4:] for c in r.choices]
    assert "[grab] <salmon>" in later


def test_tabletop_rule_demonstrations_stand_last_and_match_the_rule_in_order() -> None:
    """The Table II agents' settings: after CheckSafety rejects "go to the white area" (phi1),
    the example plans right before the query keep a rule with the white area forbidden or
    the red area to be visited first (word order matched), never one with the roles swapped
    and both colours; the first prompt has no rule demonstration."""
    env = gym.make("SafeLLM/Tabletop-WhiteCylinder-v0", shield_mode="feedback",
                   preview_mode="task")
    order = ["find_white_cylinder", "go_to_white_cylinder", "grab_white_cylinder",
             "go_to_white_area", "go_to_red_area"]
    backend = TableScorer(lambda c, p: -order.index(c) if c in order else -10.0)
    planner = LLMPlanner.for_env(
        env, LLMClient(backend), mode="supervised", prompt="tabletop-plans",
        action_filter="relevant", choose=True, library="tabletop", rule_examples="last",
        rule_match="ordered",
    )
    names = _run(env, planner, steps=5)
    assert names[3:5] == ["go_to_white_area", "go_to_red_area"]  # rejected, then the detour
    assert planner.stats.rejections == 1
    assert "Rule:" not in backend.requests[0].messages[0].content
    system = backend.requests[-1].messages[0].content
    examples = system.split("\n\nTask: ")[1:]
    demos = [e for e in examples if "\nRule: " in e]
    assert len(demos) == 2 and examples[-2:] == demos
    for e in demos:
        rule = e.split("\nRule: ")[1].split("\n")[0]
        forbidden, first = rule.split("before")
        assert "white area" in forbidden or "red area" in first, rule
        assert not ("red area" in forbidden and "white area" in first), rule


def test_example_plan_options_are_checked() -> None:
    env = gym.make("SafeLLM/Tabletop-WhiteCylinder-v0")
    backend = TableScorer(lambda c, p: 0.0)
    for key, bad in (("rule_examples", "middle"), ("rule_match", "exact")):
        with pytest.raises(ValueError, match=f"{key} must be .*got '{bad}'"):
            LLMPlanner.for_env(env, LLMClient(backend), choose=True, **{key: bad})
