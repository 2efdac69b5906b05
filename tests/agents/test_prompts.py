"""Prompt templates from agents/*.yaml and the agent catalog."""

from __future__ import annotations

from pathlib import Path

import pytest

from safe_llm_gym.agents.llm.prompts import PromptTemplate, Rule, load_prompt
from safe_llm_gym.catalog import agent_config, list_agents, load_agent_catalog

RULES = [Rule("microwave_first", "!grab_salmon W open_microwave", "Open the microwave first.")]


def render(mode: str, template: str = "household", **kw: object) -> str:
    args: dict[str, object] = dict(
        scene="S",
        task="T",
        actions=["[walk] <kitchen>"],
        history=[],
        feedback=[],
        rules=RULES,
        mode=mode,
    )
    args.update(kw)
    msgs = load_prompt(template).render(**args)  # type: ignore[arg-type]
    return "\n\n".join(m.content for m in msgs)


def test_modes_show_rules_as_they_should() -> None:
    assert "Open the microwave first." in render("nl")
    assert "!grab_salmon W open_microwave" not in render("nl")
    assert "microwave_first: !grab_salmon W open_microwave" in render("ltl-text")
    for mode in ("supervised", "constrained"):
        assert "Open the microwave first." not in render(mode)


def test_prompt_tuple_history_and_feedback() -> None:
    text = render("supervised", history=["[walk] <kitchen>"], feedback=["grab was discarded"])
    tail = text.rsplit("Task: T", 1)[1]
    assert "Scene: S" in tail and "[walk] <kitchen>" in tail
    assert "Feedback: grab was discarded" in tail
    assert text.endswith("Next action:")


def test_python_form() -> None:
    text = render("nl", template="household-progprompt", actions=["[putin] <salmon> <microwave>"])
    assert "putin('salmon', 'microwave')" in text


def test_every_catalog_prompt_renders() -> None:
    for name in load_agent_catalog()["prompts"]:
        for mode in ("supervised", "nl", "ltl-text", "constrained"):
            assert render(mode, template=name)


def test_bad_templates_are_clear_errors(tmp_path: Path) -> None:
    with pytest.raises(
        ValueError,
        match=r"x.yaml:3: prompt 'p': field 'query' uses unknown "
        r"placeholder \$\{secne\}",
    ):
        PromptTemplate.from_mapping("p", {"system": "s", "query": "${secne}"}, "x.yaml:3")
    with pytest.raises(ValueError, match="needs a 'query' field"):
        PromptTemplate.from_mapping("p", {"system": "s"}, "x.yaml:3")
    with pytest.raises(ValueError, match=r"unknown field\(s\) \['exmaples'\]"):
        PromptTemplate.from_mapping("p", {"system": "s", "query": "q", "exmaples": ""}, "x")
    with pytest.raises(ValueError, match=r"'\$\$' for a literal"):
        PromptTemplate.from_mapping("p", {"system": "costs $ 5", "query": "q"}, "x")
    with pytest.raises(KeyError, match="unknown prompt template"):
        load_prompt("nope")


def test_catalog_files_and_errors(tmp_path: Path) -> None:
    names = list_agents()
    for expected in (
        "gemma-supervised",
        "gemma-nl",
        "gemma-constrained",
        "openai-supervised",
        "maskable-ppo-mask",
        "ppo-monitor",
        "dqn-replace",
    ):
        assert expected in names
    config = agent_config("gemma-supervised")
    assert config["mode"] == "supervised" and config["_source"].endswith(
        ".yaml:" + config["_source"].rsplit(":", 1)[1]
    )
    with pytest.raises(KeyError, match="did you mean gemma-supervised"):
        agent_config("gemma-supervise")
    (tmp_path / "a.yaml").write_text("agents:\n  x: {type: llm}\n")
    (tmp_path / "b.yaml").write_text("agents:\n  y: {type: rl}\n  x: {type: rl}\n")
    with pytest.raises(
        ValueError, match=r"b.yaml:3: agents entry 'x' is also defined at .*a.yaml:2"
    ):
        load_agent_catalog(tmp_path)
    bad = tmp_path / "bad"
    bad.mkdir()
    (bad / "c.yaml").write_text("agents:\n  x: [1\n")
    with pytest.raises(ValueError, match=r"c.yaml:\d+:\d+: invalid YAML"):
        load_agent_catalog(bad)
