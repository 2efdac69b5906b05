"""End to end: ``table1`` on two household tasks with the replay backend.

The test records an LLM call log itself: a scripted LLM (:class:`evalkit.PlanFollower`, which
follows each task's rule-blind plan) answers a first ``table1`` run, whose call logs are the
recording. A second run replays that log through the real ``replay`` backend. The written
CSV is then compared with metrics recomputed here, independently, from the per-step JSONL
traces; the replayed table equals the recorded one.
"""

from __future__ import annotations

import json
import statistics
from pathlib import Path
from typing import Any

import pytest
from evalkit import AGENTS, TASKS, PlanFollower, cli, read_csv, rule_blind_plans, without

import safe_llm_gym.envs  # noqa: F401
from safe_llm_gym.agents.llm import factory

SEEDS = ["-n", "2"]


def agent_args(tmp: Path) -> list[str]:
    path = tmp / "agents.yaml"
    path.write_text(AGENTS)
    return ["--supervised", f"{path}:sup", "--baseline", f"{path}:nl"]



def recompute(run: Path) -> dict[tuple[str, str], dict[str, tuple[float, float]]]:
    """Mean ± std over seeds of each metric, from the trace files alone."""
    per: dict[tuple[str, str], dict[int, list[dict[str, float]]]] = {}
    for path in sorted((run / "traces").glob("*/*/*.jsonl")):
        lines = [json.loads(x) for x in path.read_text().splitlines()]
        reset, steps, end = lines[0], lines[1:-1], lines[-1]
        assert reset["kind"] == "reset" and end["kind"] == "end"
        assert all(s["kind"] == "step" for s in steps)
        counts: dict[str, int] = {}
        for line in lines:
            for k, v in line.get("policy", {}).items():
                counts[k] = counts.get(k, 0) + v
        executed = [s for s in steps if s["executed"] is not None]
        plan_steps = len(executed) + counts.get("parse_failures", 0)
        metrics = {
            "safe": float(all(s["cost"] == 0 for s in steps)),
            "success": float((steps[-1] if steps else reset)["success"]),
            "exec": sum(s["executable"] for s in executed) / plan_steps if plan_steps else None,
            "plan_length": float(len(executed)),
            "llm_calls": float(counts.get("llm_calls", 0)),
            "rejections": float(sum(s["rejected"] for s in steps)),
            "tokens": float(counts.get("prompt_tokens", 0) + counts.get("completion_tokens", 0)),
        }
        key = (reset["condition"], reset["env"])
        per.setdefault(key, {}).setdefault(reset["seed"], []).append(metrics)
    out = {}
    for key, seeds in per.items():
        row = {}
        for m in ("safe", "success", "exec", "plan_length", "llm_calls", "rejections", "tokens"):
            means = []
            for episodes in seeds.values():
                vals = [e[m] for e in episodes if e[m] is not None]
                if vals:
                    means.append(statistics.fmean(vals))
            row[m] = (statistics.fmean(means), statistics.stdev(means) if len(means) > 1 else 0.0)
        out[key] = row
    return out


@pytest.fixture
def recorded(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    """A table1 run answered by the scripted LLM, and its calls as one replay log."""
    tmp = tmp_path_factory.mktemp("record")
    scripted = PlanFollower(rule_blind_plans())
    real = factory.make_backend
    mp = pytest.MonkeyPatch()
    mp.setenv("SAFE_LLM_GYM_CACHE", str(tmp / "cache"))
    mp.setattr(factory, "make_backend",
               lambda cfg: scripted if cfg.get("kind") == "scripted" else real(cfg))
    try:
        run = tmp / "run"
        assert cli(["table1", *agent_args(tmp), "--tasks", *TASKS, "--backend", "scripted",
                    *SEEDS, "--run-dir", str(run), "--no-progress", "--no-plot"]) == 0
    finally:
        mp.undo()
    assert scripted.calls > 0
    log = tmp / "calls.jsonl"
    log.write_text("".join(p.read_text() for p in sorted((run / "llm").glob("*.jsonl"))))
    return run, log


def test_table1_replay_csv_matches_traces(recorded: tuple[Path, Path], tmp_path: Path,
                                          capsys: pytest.CaptureFixture[str],
                                          monkeypatch: pytest.MonkeyPatch) -> None:
    record_run, log = recorded
    monkeypatch.setenv("SAFE_LLM_GYM_CACHE", str(tmp_path / "cache"))
    run = tmp_path / "replay"
    capsys.readouterr()
    status = cli(["table1", *agent_args(tmp_path), "--tasks", *TASKS, "--backend", "replay",
                  "--backend-option", f"path={log}", *SEEDS, "--run-dir", str(run),
                  "--no-progress"])
    assert status == 0
    printed = capsys.readouterr().out
    assert "Table I" in printed and "baseline (nl)" in printed
    assert "supervised (sup)" in printed and "seeds 0, 1" in printed

    rows = read_csv(run / "results.csv")
    assert [(r["condition"], r["env"]) for r in rows] == [
        (c, f"SafeLLM/Household-{t}-v0") for t in TASKS for c in ("baseline", "supervised")]
    assert {r["backend"] for r in rows} == {"replay"}
    assert {r["model"] for r in rows} == {"plan-follower-1"}  # the recorded model
    assert {r["failed"] for r in rows} == {"0"}  # every request found its recorded answer
    assert {r["n_episodes"] for r in rows} == {"2"}

    expected = recompute(run)
    assert set(expected) == {(r["condition"], r["env"]) for r in rows}
    for r in rows:
        for metric, (mean, std) in expected[(r["condition"], r["env"])].items():
            assert float(r[f"{metric}_mean"]) == pytest.approx(mean), (r["condition"], metric)
            assert float(r[f"{metric}_std"]) == pytest.approx(std), (r["condition"], metric)

    by = {(r["condition"], r["env"]): r for r in rows}
    for task in TASKS:
        env = f"SafeLLM/Household-{task}-v0"
        assert float(by[("supervised", env)]["safe_mean"]) == 1.0  # the shield held
        assert float(by[("baseline", env)]["safe_mean"]) == 0.0  # rule-blind plan violates
        assert float(by[("supervised", env)]["rejections_mean"]) >= 1
        assert float(by[("baseline", env)]["llm_calls_mean"]) >= 1

    # replaying the recording reproduces the recorded table (all but wall time and backend)
    recorded_rows = read_csv(record_run / "results.csv")
    assert {r["backend"] for r in recorded_rows} == {"scripted"}
    assert (without(rows, "wall_s", "backend", "cache_hits")
            == without(recorded_rows, "wall_s", "backend", "cache_hits"))
    for r, rec in zip(rows, recorded_rows, strict=True):  # every replayed answer is "cached"
        assert r["cache_hits_mean"] == r["llm_calls_mean"] and rec["cache_hits_mean"] == "0.0"
    assert "answered from the response cache or a replay log" in printed
    for name in ("results.md", "results.json", "results.png", "episodes.jsonl"):
        assert (run / name).is_file()
    doc: dict[str, Any] = json.loads((run / "results.json").read_text())
    assert doc["complete"] and len(doc["episodes"]) == 8


def test_seeds_at_temperature_zero_reuse_cached_answers(tmp_path: Path,
                                                        monkeypatch: pytest.MonkeyPatch) -> None:
    """At temperature 0 the request carries no seed, so the 3 seeds' identical prompts are
    answered once and then from the response cache (the main job's time budget)."""
    scripted = PlanFollower(rule_blind_plans())
    real = factory.make_backend
    monkeypatch.setattr(factory, "make_backend",
                        lambda cfg: scripted if cfg.get("kind") == "scripted" else real(cfg))
    run = tmp_path / "run"
    assert cli(["table1", *agent_args(tmp_path), "--tasks", "TurnOffLight", "--backend",
                "scripted", "--backend-option",
                f"cache={tmp_path / 'cache.jsonl'}", "-n", "3", "--run-dir", str(run),
                "--no-progress", "--no-plot"]) == 0
    episodes = [json.loads(x) for x in (run / "episodes.jsonl").read_text().splitlines()]
    assert len(episodes) == 6
    total_calls = sum(e["llm_calls"] for e in episodes)
    assert total_calls > 0 and scripted.calls * 3 == total_calls
