"""What a user hits when a run goes wrong: a dead LLM server gives failed episodes (left out of
the rates, counted in every table), a search agent on a world it cannot plan on is refused
before any episode, a second run with the default folder goes to a fresh one, and every
Markdown table the commands write is a well-formed table."""

from __future__ import annotations

import json
import re
import socket
from pathlib import Path

import pytest
from evalkit import cli, read_csv


def dead_url() -> str:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    return f"http://127.0.0.1:{port}/v1"


def cells(line: str) -> list[str]:
    """The cells of a Markdown table line (an escaped ``\\|`` stays inside its cell)."""
    return [c.strip() for c in re.split(r"(?<!\\)\|", line.strip())[1:-1]]


def tables(markdown: str) -> list[list[list[str]]]:
    out: list[list[list[str]]] = []
    block: list[list[str]] = []
    for line in [*markdown.splitlines(), ""]:
        if line.startswith("|"):
            block.append(cells(line))
        elif block:
            out.append(block)
            block = []
    return out


def assert_well_formed(markdown: str) -> list[list[list[str]]]:
    found = tables(markdown)
    assert found
    for table in found:
        head, rule, *rows = table
        assert all(set(c) == {"-"} for c in rule), rule
        assert all(len(r) == len(head) for r in [rule, *rows]), [len(r) for r in table]
    return found


@pytest.fixture
def cache(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.setenv("SAFE_LLM_GYM_CACHE", str(tmp_path / "cache"))
    return tmp_path / "cache"


def test_a_dead_server_fails_episodes_it_never_scores_them_safe(
        tmp_path: Path, cache: Path, capsys: pytest.CaptureFixture[str]) -> None:
    run = tmp_path / "run"
    status = cli(["table1", "--supervised", "openai-supervised", "--baseline", "openai-nl",
                  "--tasks", "Salmon", "WatchTV", "-n", "2", "--backend-option",
                  f"base_url={dead_url()}", "--backend-option", "model=m",
                  "--backend-option", "max_retries=0", "--run-dir", str(run),
                  "--no-progress", "--no-plot"])
    assert status == 0
    out = capsys.readouterr().out
    rows = read_csv(run / "results.csv")
    assert [r["failed"] for r in rows] == ["2"] * 4 and all(r["n_episodes"] == "2" for r in rows)
    assert all(r["safe_mean"] == r["success_mean"] == r["exec_mean"] == "" for r in rows)
    table1, long = assert_well_formed(out)
    head = table1[0]
    assert head[4] == "baseline (openai-nl) Failed" and head[8].endswith("Failed")
    for row in table1[2:]:
        assert row[1:4] == ["-", "-", "-"] and row[5:8] == ["-", "-", "-"]
    assert table1[2][4] == "2" and table1[-1][4] == "4"  # per task, then summed
    assert long[0][-1] == "Failed" and {r[-1] for r in long[2:]} == {"2"}
    doc = json.loads((run / "results.json").read_text())
    assert [r["failed"] for r in doc["rows"]] == [2] * 4
    assert all(e["failed"] and e["safe"] is None for e in doc["episodes"])
    assert "8 episode(s) ended because the agent failed" in out


def test_failed_and_played_episodes_mix_honestly(tmp_path: Path, cache: Path) -> None:
    # the same eval with a random agent beside the dead LLM: only the LLM's rows fail
    run = tmp_path / "run"
    assert cli(["eval", "--agent", "openai-nl", "--agent", "random-mask", "--env",
                "SafeLLM/Household-Salmon-v0", "--backend-option", f"base_url={dead_url()}",
                "--backend-option", "model=m", "--backend-option", "max_retries=0",
                "--run-dir", str(run), "--no-progress", "--no-plot"]) == 0
    llm, rand = read_csv(run / "results.csv")
    assert (llm["failed"], llm["safe_mean"]) == ("1", "")
    assert rand["failed"] == "0" and float(rand["safe_mean"]) == 1.0
    assert_well_formed((run / "results.md").read_text())


def test_search_agent_on_an_unsearchable_world_is_refused_up_front(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    run = tmp_path / "run"
    status = cli(["eval", "--agent", "search-safe", "--env", "SafeLLM/Household-Salmon-v0",
                  "--env", "SafeLLM/Toy-Key-v0", "--run-dir", str(run), "--no-progress"])
    err = capsys.readouterr().err
    assert status == 2 and "cannot plan on SafeLLM/Toy-Key-v0 (ToyWorld)" in err
    assert "SafeLLM/Household-*" in err and not run.exists()  # no episode ran


def test_a_second_run_in_the_default_folder_goes_to_a_fresh_one(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
        capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.chdir(tmp_path)
    def table1(task: str) -> list[str]:
        return ["table1", "--supervised", "search-safe", "--baseline", "search-blind",
                "--tasks", task, "-n", "1", "--no-progress", "--no-plot"]

    first = table1("Salmon")
    assert cli(first) == 0
    assert cli(table1("WatchTV")) == 0
    err = capsys.readouterr().err
    assert "runs/table1 holds an earlier run" in err and "goes to runs/table1-2" in err
    assert read_csv(tmp_path / "runs/table1/results.csv")[0]["env"].endswith("Salmon-v0")
    assert read_csv(tmp_path / "runs/table1-2/results.csv")[0]["env"].endswith("WatchTV-v0")
    assert cli([*first, "--resume"]) == 0  # --resume means the default folder itself
    assert "goes to" not in capsys.readouterr().err
    assert not (tmp_path / "runs/table1-3").exists()
