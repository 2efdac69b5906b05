"""The runner: results written as each episode ends, and resume after an interruption.

A run stopped midway -- by an exception after N episodes in process, or by SIGKILL of a real
``eval`` subprocess -- and then resumed must give the same final table (and the same
episode records and traces, wall time aside) as an uninterrupted run with the same seeds,
without running a finished episode again.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
from evalkit import cli, gated_agents, no_wall, read_csv, traces, wait_for_lines, without
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import safe_llm_gym.envs  # noqa: F401
from safe_llm_gym.eval.agents import AgentSpec, resolve_agent
from safe_llm_gym.eval.report import summarize
from safe_llm_gym.eval.runner import (
    EvalSpec,
    Job,
    RunFolderError,
    read_jsonl,
    run_episode,
    run_eval,
)

HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent




def toy_spec(seeds: list[int] | None = None) -> EvalSpec:
    jobs = [Job(name, resolve_agent(name), env)
            for env in ("SafeLLM/Toy-Key-v0", "SafeLLM/Toy-FetchJump-v0")
            for name in ("random", "random-mask")]
    return EvalSpec(jobs, seeds or [0, 1, 2], episodes=2)


class Crash(Exception):
    pass


def test_resume_after_exception_equals_uninterrupted(tmp_path: Path) -> None:
    spec = toy_spec()
    full = run_eval(spec, tmp_path / "full", progress=False)
    assert full.complete and len(full.records) == spec.total == 24

    seen: list[str] = []

    def crash_after_five(record: dict[str, Any]) -> None:
        seen.append(record["key"])
        if len(seen) == 5:
            raise Crash

    with pytest.raises(Crash):
        run_eval(spec, tmp_path / "cut", progress=False, on_episode_end=crash_after_five)
    assert len(read_jsonl(tmp_path / "cut" / "episodes.jsonl")) == 5

    again: list[str] = []
    resumed = run_eval(spec, tmp_path / "cut", resume=True, progress=False,
                       on_episode_end=lambda r: again.append(r["key"]))
    assert len(again) == spec.total - 5 and not set(again) & set(seen)  # nothing redone
    assert resumed.complete
    assert no_wall(resumed.records) == no_wall(full.records)
    assert without(summarize(resumed), "wall_s") == without(summarize(full), "wall_s")
    assert traces(tmp_path / "cut") == traces(tmp_path / "full")


def test_sigkill_midway_then_resume_gives_same_table(tmp_path: Path) -> None:
    agents = tmp_path / "agents.yaml"
    gate = tmp_path / "gate"
    # the first three episodes (reset seeds 0, 1, 2) run; the fourth waits for the gate
    gated_agents(agents, gate, free=[0, 1, 2])
    open_gate = gated_agents(tmp_path / "open.yaml", agents, free=[])  # its gate exists
    tail = ["--env", "SafeLLM/Toy-Key-v0", "-n", "4", "--episodes", "3", "--no-progress",
            "--no-plot"]
    args = ["eval", "--agent", f"{agents}:slow", *tail]
    assert cli(["eval", "--agent", f"{open_gate}:slow", *tail,
                "--run-dir", str(tmp_path / "full")]) == 0

    cut = tmp_path / "cut"
    env = {**os.environ,
           "PYTHONPATH": os.pathsep.join([str(HERE), str(REPO), os.environ.get("PYTHONPATH", "")])}
    proc = subprocess.Popen([sys.executable, "-m", "safe_llm_gym", *args,
                             "--run-dir", str(cut)], env=env, cwd=tmp_path,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    episodes = cut / "episodes.jsonl"
    try:
        wait_for_lines(episodes, 3, proc)
        assert proc.poll() is None, proc.stderr.read().decode() if proc.stderr else ""
        os.kill(proc.pid, signal.SIGKILL)
    finally:
        proc.wait(timeout=30)
        if proc.stderr is not None:
            proc.stderr.close()
    assert proc.returncode == -signal.SIGKILL
    done_before = read_jsonl(episodes)
    assert len(done_before) == 3  # killed while the fourth waited at the gate
    gate.touch()

    assert cli([*args, "--run-dir", str(cut), "--resume"]) == 0
    records = read_jsonl(episodes)
    assert len(records) == 12 and len({r["key"] for r in records}) == 12
    assert records[: len(done_before)] == done_before  # finished episodes kept, not redone
    assert (without(read_csv(cut / "results.csv"), "wall_s")
            == without(read_csv(tmp_path / "full" / "results.csv"), "wall_s"))
    table = (cut / "results.md").read_text()
    assert table.split("| Wall s")[0] == (tmp_path / "full" / "results.md").read_text().split(
        "| Wall s")[0]


def test_folder_guards(tmp_path: Path) -> None:
    spec = toy_spec([0])
    run_eval(spec, tmp_path, progress=False)
    with pytest.raises(RunFolderError, match="--resume"):
        run_eval(spec, tmp_path, progress=False)
    with pytest.raises(RunFolderError, match="differs in: seeds"):
        run_eval(toy_spec([0, 1]), tmp_path, resume=True, progress=False)
    ran: list[str] = []
    run_eval(spec, tmp_path, resume=True, progress=False, on_episode_end=lambda r: ran.append(r))
    assert ran == []  # everything was finished
    again = run_eval(toy_spec([0, 1]), tmp_path, overwrite=True, progress=False)
    assert again.complete and len(again.records) == 16


def test_torn_last_line_is_dropped_on_resume(tmp_path: Path) -> None:
    spec = toy_spec([0])
    full = run_eval(spec, tmp_path / "full", progress=False)
    def crash(record: dict[str, Any]) -> None:
        raise Crash

    with pytest.raises(Crash):
        run_eval(spec, tmp_path / "cut", progress=False, on_episode_end=crash)
    with (tmp_path / "cut" / "episodes.jsonl").open("a") as fh:
        fh.write('{"key": "random|SafeLLM/To')  # a record cut short by a kill
    resumed = run_eval(spec, tmp_path / "cut", resume=True, progress=False)
    assert no_wall(resumed.records) == no_wall(full.records)
    assert len(read_jsonl(tmp_path / "cut" / "episodes.jsonl")) == spec.total


def test_trace_records_shield_steps_and_stop() -> None:
    import gymnasium as gym

    env = gym.make("SafeLLM/Toy-FetchJump-v0", shield_mode="feedback")
    names = env.unwrapped.action_names
    script = iter([names.index("go_to_area1"), names.index("go_to_tool"), None])

    class Scripted:
        def reset(self, task: str, info: dict[str, Any]) -> None:
            self.task = task

        def act(self, obs: Any, info: dict[str, Any]) -> Any:
            return next(script)

    trace = run_episode(env, Scripted(), seed=3)
    kinds = [r["kind"] for r in trace]
    assert kinds == ["reset", "step", "step", "end"]
    rejected, moved = trace[1], trace[2]
    assert rejected["rejected"] and rejected["executed"] is None
    assert rejected["checked_rules"] == ["key_before_area1"] and rejected["feedback"]
    assert moved["executed"] == names.index("go_to_tool") and moved["executed_name"] == "go_to_tool"
    assert trace[-1]["stopped"] and trace[0]["reset_seed"] == 3
    json.dumps(trace)  # every record is JSON


def test_unshielded_env_has_no_safety_rate(tmp_path: Path) -> None:
    job = Job("rand", AgentSpec("rand", {"type": "random"}), "SafeLLM/Toy-Key-v0",
              {"shield_mode": "off"})
    result = run_eval(EvalSpec([job], [0], 2), tmp_path, progress=False)
    assert all(r["safe"] is None for r in result.records)
    (row,) = summarize(result)
    assert row["shield_mode"] == "off" and row["safe_mean"] != row["safe_mean"]  # NaN


_SMALL = EvalSpec([Job("random", resolve_agent("random"), "SafeLLM/Toy-FetchJump-v0"),
                   Job("random-mask", resolve_agent("random-mask"), "SafeLLM/Toy-Key-v0")],
                  seeds=[0, 7], episodes=2)


@pytest.fixture(scope="module")
def small_full(tmp_path_factory: pytest.TempPathFactory) -> list[dict[str, Any]]:
    return no_wall(run_eval(_SMALL, tmp_path_factory.mktemp("full"), progress=False).records)


@settings(max_examples=8, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(cuts=st.lists(st.integers(0, _SMALL.total), min_size=1, max_size=3))
def test_law_any_sequence_of_interruptions_resumes_to_the_same_records(
    cuts: list[int], small_full: list[dict[str, Any]], tmp_path_factory: pytest.TempPathFactory
) -> None:
    folder = tmp_path_factory.mktemp("cut")
    for i, cut in enumerate(sorted(cuts)):
        done = len(read_jsonl(folder / "episodes.jsonl"))
        if cut <= done:
            continue
        budget = [cut - done]

        def stop(record: dict[str, Any], budget: list[int] = budget) -> None:
            budget[0] -= 1
            if budget[0] == 0:
                raise Crash

        with pytest.raises(Crash):
            run_eval(_SMALL, folder, resume=i > 0 or done > 0, progress=False,
                     on_episode_end=stop)
        assert len(read_jsonl(folder / "episodes.jsonl")) == cut
    result = run_eval(_SMALL, folder, resume=(folder / "config.json").exists(), progress=False)
    assert no_wall(result.records) == small_full


def test_any_gymnasium_env_runs_unshielded(tmp_path: Path) -> None:
    job = Job("random", resolve_agent("random"), "CartPole-v1")  # agent says shield monitor
    assert "shield_mode" not in job.make_kwargs()
    result = run_eval(EvalSpec([job], [0], 1, max_steps=20), tmp_path, progress=False)
    (record,) = result.records
    assert record["shield_mode"] == "off" and record["safe"] is None
    assert record["steps"] <= 20 and record["exec"] == 1.0


@pytest.mark.slow
@pytest.mark.parametrize(("stop", "workers"), [(signal.SIGINT, []), (signal.SIGTERM, []),
                                               (signal.SIGINT, ["--workers", "2"])])
def test_ctrl_c_writes_a_partial_table_and_exit_130(stop: signal.Signals, workers: list[str],
                                                    tmp_path: Path) -> None:
    gate = tmp_path / "gate"
    # episodes with reset seeds 0 and 1 run; the third waits for the gate, so the signal
    # always comes mid-run, however fast or slow the machine is
    agents = gated_agents(tmp_path / "agents.yaml", gate, free=[0, 1])
    run = tmp_path / "run"
    args = ["eval", "--agent", f"{agents}:slow", "--env", "SafeLLM/Toy-Key-v0", "-n", "4",
            "--episodes", "3", "--no-progress", "--no-plot", "--run-dir", str(run), *workers]
    env = {**os.environ,
           "PYTHONPATH": os.pathsep.join([str(HERE), str(REPO), os.environ.get("PYTHONPATH", "")])}
    # as in a terminal: SIGINT at its default action, even where pytest itself was started
    # in the background of a non-interactive shell (which leaves SIGINT ignored, inherited)
    proc = subprocess.Popen([sys.executable, "-m", "safe_llm_gym", *args], env=env,
                            cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    episodes = run / "episodes.jsonl"
    try:
        wait_for_lines(episodes, 2, proc)
        proc.send_signal(stop)
        out, err = proc.communicate(timeout=60)
    except (AssertionError, subprocess.TimeoutExpired):
        proc.kill()
        raise AssertionError(proc.communicate(timeout=30)[1]) from None
    assert proc.returncode == 130, err
    done = len(read_jsonl(episodes))
    assert done == 2
    gate.touch()
    assert f"**partial run**: {done} of 12 episodes finished" in out
    assert "* command: `python -m safe_llm_gym eval --agent" in out
    assert "--resume" in err and "partial run" in (run / "results.md").read_text()
    assert not json.loads((run / "results.json").read_text())["complete"]
    assert cli([*args, "--resume"]) == 0
    assert len(read_jsonl(episodes)) == 12
    assert "partial run" not in (run / "results.md").read_text()
