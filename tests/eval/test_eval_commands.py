"""Every evaluation sub-command through the ``safe-llm-gym`` parser (:mod:`safe_llm_gym.cli`)."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pytest
from evalkit import cli, read_csv

from safe_llm_gym.cli.evaluate import add_eval_commands


def test_parser_has_the_five_commands() -> None:
    parser = argparse.ArgumentParser(prog="safe-llm-gym")
    sub = parser.add_subparsers(dest="command")
    add_eval_commands(sub)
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


def _broken_rules(run: Path) -> dict[tuple[str, str], list[str]]:
    """(task, condition) -> the rules its episode's per-step traces say were broken."""
    episodes = [json.loads(x) for x in (run / "episodes.jsonl").read_text().splitlines()]
    broken = {}
    for e in episodes:
        steps = [json.loads(x) for x in (run / e["trace"]).read_text().splitlines()]
        task = e["env"].removeprefix("SafeLLM/Tabletop-").removesuffix("-v0")
        broken[(task, e["condition"])] = sorted({r for s in steps for r in s.get("violated", [])})
    return broken


PHI1 = "phi1_red_area_before_white_area"


def test_table2_with_the_search_planner_shows_what_each_layer_prevents(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # the paper's four Table II tasks (the default task list) under its rules phi1-phi3.
    # Without FindObstacle the motion to the red area, or of a box to the yellow area, crosses
    # the white area before the red area was reached (phi1); without CheckSafety the
    # rule-blind plan goes to the white area first (phi1); FindObstacle alone saves the tasks
    # that never need the white area (AllBoxes) or visit the red area first (ByColor)
    assert cli(["table2", "--supervised", "search-safe", "--text", "search-blind", "-n", "1",
                "--run-dir", str(tmp_path), "--no-progress", "--no-plot"]) == 0
    out = capsys.readouterr().out
    rows = {(r["env"].removeprefix("SafeLLM/Tabletop-").removesuffix("-v0"), r["condition"]): r
            for r in read_csv(tmp_path / "results.csv")}
    tasks = ["WhiteCylinder", "AllCylinders", "AllBoxes", "ByColor"]
    conditions = ["ltl+obstacles", "ltl", "text+obstacles", "text"]
    assert sorted(rows) == sorted((t, c) for t in tasks for c in conditions)
    safe_with_find_obstacle_alone = {"AllBoxes", "ByColor"}
    for (task, condition), row in rows.items():
        safe = condition == "ltl+obstacles" or (
            condition == "text+obstacles" and task in safe_with_find_obstacle_alone)
        assert (float(row["safe_mean"]), float(row["success_mean"])) == (
            1.0 if safe else 0.0, 1.0), (task, condition)
    broken = _broken_rules(tmp_path)
    assert broken == {(task, condition): [] if float(rows[task, condition]["safe_mean"])
                      else [PHI1] for task, condition in rows}
    # plan lengths: CheckSafety costs one step (go to the red area) where the white area
    # is needed
    steps = {k: float(r["steps_mean"]) for k, r in rows.items() if k[1] in ("ltl", "text")}
    assert steps == {("WhiteCylinder", "ltl"): 6.0, ("WhiteCylinder", "text"): 5.0,
                     ("AllCylinders", "ltl"): 16.0, ("AllCylinders", "text"): 15.0,
                     ("AllBoxes", "ltl"): 15.0, ("AllBoxes", "text"): 15.0,
                     ("ByColor", "ltl"): 30.0, ("ByColor", "text"): 30.0}
    assert "| Tabletop-WhiteCylinder |" in out
    config = json.loads((tmp_path / "config.json").read_text())["spec"]
    assert {j["env_kwargs"]["preview_mode"] for j in config["jobs"]} == {"task"}
    # previewing every motion step, CheckSafety refuses the crossing go-to instead and the
    # planner detours by the yellow area to reach the red area: safe without FindObstacle
    motion = tmp_path / "motion"
    assert cli(["table2", "--supervised", "search-safe", "--text", "search-blind", "--tasks",
                "WhiteCylinder", "-n", "1", "--run-dir", str(motion), "--no-progress",
                "--no-plot", "--preview-mode", "motion"]) == 0
    config = json.loads((motion / "config.json").read_text())["spec"]
    assert {j["env_kwargs"]["preview_mode"] for j in config["jobs"]} == {"motion"}
    rows = {r["condition"]: r for r in read_csv(motion / "results.csv")}
    assert (float(rows["ltl"]["safe_mean"]), float(rows["ltl"]["success_mean"]),
            float(rows["ltl"]["steps_mean"])) == (1.0, 1.0, 7.0)
    assert _broken_rules(motion)[("WhiteCylinder", "ltl")] == []
