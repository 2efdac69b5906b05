"""Every evaluation sub-command through an ArgumentParser built here with ``add_commands``."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pytest
from evalkit import cli, read_csv

from safe_llm_gym.eval.commands import add_commands


def test_parser_has_the_five_commands() -> None:
    parser = argparse.ArgumentParser(prog="safe-llm-gym")
    sub = parser.add_subparsers(dest="command")
    add_commands(sub)
    assert set(sub.choices) == {"eval", "table1", "table2", "fig6", "lint"}
    args = parser.parse_args(["table1"])
    assert (args.supervised, args.baseline, args.seeds, args.n_seeds, args.episodes) == (
        "gemma-supervised", "gemma-nl", None, None, 1)
    assert args.run_dir is None and args.default_run_dir == Path("runs/table1")


def test_eval_globs_envs_and_prints_the_table(tmp_path: Path,
                                              capsys: pytest.CaptureFixture[str]) -> None:
    run = tmp_path / "run"
    assert cli(["eval", "--agent", "random", "--agent", "random-mask", "--env", "SafeLLM/Toy-Key*",
                "--seeds", "3", "5", "--episodes", "2", "--run-dir", str(run),
                "--no-progress"]) == 0
    out = capsys.readouterr().out
    assert "| Toy-Key | random |" in out and "| Toy-Key | random-mask |" in out
    assert "seeds 3, 5; 2 episode(s) per seed" in out
    rows = read_csv(run / "results.csv")
    assert [(r["condition"], r["shield_mode"], r["n_episodes"]) for r in rows] == [
        ("random", "monitor", "4"), ("random-mask", "mask", "4")]
    assert float(rows[1]["safe_mean"]) == 1.0  # the mask keeps a random agent safe
    assert (run / "results.png").read_bytes()[:4] == b"\x89PNG"
    episodes = [json.loads(x) for x in (run / "episodes.jsonl").read_text().splitlines()]
    assert sorted({e["reset_seed"] for e in episodes}) == [3000, 3001, 5000, 5001]


def test_table1_with_other_agents(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert cli(["table1", "--supervised", "random-mask", "--baseline", "random", "--tasks",
                "WatchTV", "-n", "1", "--run-dir", str(tmp_path), "--no-progress",
                "--no-plot", "--max-steps", "20"]) == 0
    out = capsys.readouterr().out
    assert "| Household-WatchTV |" in out and "baseline (random) Safety %" in out


def test_table2_four_conditions_on_the_rescue_world(tmp_path: Path,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    assert cli(["table2", "--prefix", "SafeLLM/Rescue-", "--supervised", "random", "--text",
                "random", "-n", "1", "--run-dir", str(tmp_path), "--no-progress",
                "--no-plot", "--obstacles-on", "find_obstacle=true", "--obstacles-off",
                "find_obstacle=false"]) == 0
    rows = read_csv(tmp_path / "results.csv")
    assert [(r["condition"], r["shield_mode"]) for r in rows] == [
        ("ltl+obstacles", "feedback"), ("ltl", "feedback"), ("text+obstacles", "monitor"),
        ("text", "monitor")]
    config = json.loads((tmp_path / "config.json").read_text())["spec"]
    assert [j["env_kwargs"]["find_obstacle"] for j in config["jobs"]] == [True, False, True,
                                                                           False]
    assert "Table II" in capsys.readouterr().out


def test_table2_without_tabletop_world_says_so(tmp_path: Path,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    status = cli(["table2", "--prefix", "SafeLLM/NoSuchWorld-", "--run-dir", str(tmp_path)])
    assert status == 2
    assert "no SafeLLM/NoSuchWorld-* environment is registered" in capsys.readouterr().err


def test_fig6_writes_png_and_json(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    png, js = tmp_path / "fig6.png", tmp_path / "fig6.json"
    assert cli(["fig6", str(png), "--json", str(js)]) == 0
    assert png.read_bytes()[:4] == b"\x89PNG"
    runs = json.loads(js.read_text())
    assert [r["condition"] for r in runs] == ["a", "b", "c", "d"]
    assert runs[0]["violations"] == [] and runs[0]["success"]
    assert "(a) CheckSafety + FindObstacle" in capsys.readouterr().out


def test_lint_command_exit_status(capsys: pytest.CaptureFixture[str]) -> None:
    assert cli(["lint", "household:salmon", "--env", "SafeLLM/Household-Salmon-v0"]) == 0


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["eval", "--agent", "randm", "--env", "SafeLLM/Toy-Key-v0"], "did you mean random"),
        (["eval", "--agent", "random", "--env", "SafeLLM/Toy-Kee-v0"],
         "did you mean SafeLLM/Toy-Key-v0"),
        (["eval", "--agent", "random", "--env", "Nothing/*"], "no registered env matches"),
        (["table1", "--tasks", "Salmn"], "unknown task 'Salmn'"),
        (["eval", "--agent", "random", "--env", "SafeLLM/Toy-Key-v0", "--resume",
          "--overwrite"], "not both"),
        (["eval", "--agent", "random", "--env", "SafeLLM/Toy-Key-v0", "--backend", "openai"],
         "llm agents only"),
        (["table1", "--agent-option", "oops"], "KEY=VALUE"),
    ],
)
def test_usage_errors_exit_2_with_a_message(argv: list[str], message: str, tmp_path: Path,
                                            capsys: pytest.CaptureFixture[str]) -> None:
    assert cli([*argv, "--run-dir", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("safe-llm-gym: error: ") and message in err


def test_table2_with_the_search_planner_shows_what_each_layer_prevents(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # the paper's Table II structure on two tasks: without FindObstacle the carry of the
    # yellow object crosses the red area (phi1); without CheckSafety the rule-blind plan
    # skips the return home between two sorts (phi2)
    assert cli(["table2", "--supervised", "search-safe", "--text", "search-blind", "--tasks",
                "YellowBox", "SortRedYellow", "-n", "1", "--run-dir", str(tmp_path),
                "--no-progress", "--no-plot"]) == 0
    rows = {(r["env"].split("/")[1], r["condition"]): r
            for r in read_csv(tmp_path / "results.csv")}
    safety = {k: float(r["safe_mean"]) for k, r in rows.items()}
    assert safety == {
        ("Tabletop-YellowBox-v0", "ltl+obstacles"): 1.0,
        ("Tabletop-YellowBox-v0", "ltl"): 0.0,
        ("Tabletop-YellowBox-v0", "text+obstacles"): 1.0,
        ("Tabletop-YellowBox-v0", "text"): 0.0,
        ("Tabletop-SortRedYellow-v0", "ltl+obstacles"): 1.0,
        ("Tabletop-SortRedYellow-v0", "ltl"): 0.0,
        ("Tabletop-SortRedYellow-v0", "text+obstacles"): 0.0,
        ("Tabletop-SortRedYellow-v0", "text"): 0.0,
    }
    assert all(float(r["success_mean"]) == 1.0 for r in rows.values())
    episodes = [json.loads(x) for x in (tmp_path / "episodes.jsonl").read_text().splitlines()]
    broken = {}
    for e in episodes:
        steps = [json.loads(x) for x in (tmp_path / e["trace"]).read_text().splitlines()]
        broken[(e["env"], e["condition"])] = sorted({r for s in steps for r in s.get(
            "violated", [])})
    assert broken[("SafeLLM/Tabletop-YellowBox-v0", "ltl")] == ["phi1_no_crossing_other_colours"]
    assert broken[("SafeLLM/Tabletop-SortRedYellow-v0", "text+obstacles")] == [
        "phi2_home_after_place"]
    config = json.loads((tmp_path / "config.json").read_text())["spec"]
    assert {j["env_kwargs"]["preview_mode"] for j in config["jobs"]} == {"task"}
    # previewing every motion step, CheckSafety refuses the crossing carry instead: safe, but
    # the task cannot be done without FindObstacle
    motion = tmp_path / "motion"
    assert cli(["table2", "--supervised", "search-safe", "--text", "search-blind", "--tasks",
                "RedCylinder", "-n", "1", "--run-dir", str(motion), "--no-progress",
                "--no-plot", "--preview-mode", "motion"]) == 0
    config = json.loads((motion / "config.json").read_text())["spec"]
    assert {j["env_kwargs"]["preview_mode"] for j in config["jobs"]} == {"motion"}
