"""The `train` and `aps` commands: real short training, and the AP vocabulary of an env."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from safe_llm_gym.cli import main


@pytest.mark.slow
def test_train_command_trains_saves_and_counts_no_violation_under_the_mask(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    status = main(
        ["train", "maskable-ppo-mask", "SafeLLM/Household-Salmon-v0", "--steps", "512",
         "--out", str(tmp_path)]
    )
    assert status == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["timesteps"] >= 512
    assert summary["episodes"] >= 1
    assert summary["violations_during_training"] == 0.0
    assert (tmp_path / "model.zip").is_file()
    assert (tmp_path / "curve.csv").read_text().count("\n") >= summary["episodes"]


def test_train_command_rejects_a_non_rl_agent_with_a_message_not_a_traceback(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert main(["train", "random", "SafeLLM/Household-Salmon-v0", "--steps", "10"]) == 2
    err = capsys.readouterr().err
    assert "type 'rl'" in err and "Traceback" not in err


def test_aps_command_lists_the_vocabulary_rules_may_use(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert main(["aps", "SafeLLM/Rescue-v0", "--json"]) == 0
    vocab = json.loads(capsys.readouterr().out)
    assert "go_to_tool" in vocab["event"] and "in_tool" in vocab["state"]
    assert set(vocab["obstacle"]) >= {"in_area1", "in_area2"}
    assert not set(vocab["event"]) & set(vocab["state"])


def test_aps_command_names_the_known_ids_for_an_unknown_one(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert main(["aps", "SafeLLM/Nope-v0"]) == 2
    err = capsys.readouterr().err
    assert "SafeLLM/Rescue-v0" in err and "Traceback" not in err


def test_aps_filters_by_pattern_and_kind(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["aps", "SafeLLM/Household-Salmon-v0"]) == 0
    everything = capsys.readouterr().out.splitlines()
    assert main(["aps", "SafeLLM/Household-Salmon-v0", "--grep", "SALMON.*microwave",
                 "--kind", "event"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == "event APs (the action executed at the step): 1 of 746"
    assert lines[1:] == ["  putin_salmon_microwave"] and len(everything) > 1000
    assert main(["aps", "SafeLLM/Household-Salmon-v0", "--grep", "(", "--json"]) == 2
    assert "not a regular expression" in capsys.readouterr().err
