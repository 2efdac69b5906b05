"""The executors: local processes and Ray give the sequential runner's results, episode for
episode, and a worker killed mid-sweep (SIGKILL of its process) loses and duplicates nothing.

The oracle is always the in-process runner on the same spec (the default executor, the one
the main job uses); records are compared whole except for wall time, and so are the per-step
trace files. Ray runs on a local instance on this machine (loopback, no dashboard, 2 CPUs),
started once for the module and shut down at its end.
"""

from __future__ import annotations

import json
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from evalkit import (
    AGENTS,
    TASKS,
    PlanFollower,
    cli,
    no_wall,
    read_csv,
    rule_blind_plans,
    traces,
    without,
)

import safe_llm_gym.envs  # noqa: F401
from safe_llm_gym.agents.llm import factory
from safe_llm_gym.agents.llm.backend import ChatRequest, Message
from safe_llm_gym.agents.llm.calllog import CallLog
from safe_llm_gym.eval.agents import AgentSpec, resolve_agent
from safe_llm_gym.eval.executors import (
    ExecutorUnavailable,
    InProcessExecutor,
    ProcessExecutor,
    RayExecutor,
    WorkerLost,
    make_executor,
)
from safe_llm_gym.eval.runner import EvalSpec, Job, read_jsonl, reset_seed, run_eval

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "agents"))  # chatserver: the real 127.0.0.1 server
from chatserver import Reply, serve  # noqa: E402

pytestmark = pytest.mark.slow

# a cheap agent on two worlds, and the search planner (the bench's agent) on two household
# tasks: 2 x 2 x 2 + 2 x 2 = 12 episodes
MIXED = EvalSpec(
    [Job(name, resolve_agent(name), env)
     for env in ("SafeLLM/Toy-Key-v0", "SafeLLM/Toy-FetchJump-v0")
     for name in ("random", "random-mask")]
    + [Job("search-safe", resolve_agent("search-safe"), f"SafeLLM/Household-{task}-v0")
       for task in ("Salmon", "TurnOffLight")],
    seeds=[0, 1], episodes=2)


@pytest.fixture(scope="module")
def sequential(tmp_path_factory: pytest.TempPathFactory) -> Path:
    run = tmp_path_factory.mktemp("sequential")
    result = run_eval(MIXED, run, progress=False)
    assert result.complete
    return run


@pytest.fixture(scope="module")
def ray_local() -> Iterator[Any]:
    """A local Ray instance: 2 CPUs, 127.0.0.1 only, no dashboard; shut down at the end."""
    ray = pytest.importorskip("ray", reason="the [ray] extra is not installed")
    from safe_llm_gym.eval.executors import ray_init_local

    ray_init_local(num_cpus=2)
    try:
        yield ray
    finally:
        ray.shutdown()


def same_run(run: Path, oracle: Path) -> None:
    records = read_jsonl(run / "episodes.jsonl")
    keys = [r["key"] for r in records]
    assert len(keys) == len(set(keys)), "an episode was committed twice"
    by_key = {r["key"]: r for r in read_jsonl(oracle / "episodes.jsonl")}
    assert set(keys) == set(by_key), "an episode is missing"
    assert no_wall(records) == no_wall([by_key[k] for k in keys])
    assert traces(run) == traces(oracle)
    assert not list(run.rglob("*.part"))


def test_workers_2_match_the_sequential_runner_episode_for_episode(
        sequential: Path, tmp_path: Path) -> None:
    with ProcessExecutor(2) as ex:
        result = run_eval(MIXED, tmp_path, progress=False, executor=ex)
    assert result.complete
    same_run(tmp_path, sequential)
    assert no_wall(result.records) == no_wall(
        run_eval(MIXED, sequential, resume=True, progress=False).records)


def test_ray_matches_the_sequential_runner_episode_for_episode(
        ray_local: Any, sequential: Path, tmp_path: Path) -> None:
    with RayExecutor(workers=2) as ex:
        result = run_eval(MIXED, tmp_path, progress=False, executor=ex)
    assert result.complete
    same_run(tmp_path, sequential)
    assert ray_local.is_initialized()  # the executor leaves a Ray it did not start running


def killer_spec(marker: Path | str, at: int) -> EvalSpec:
    agent = AgentSpec("killer", {
        "type": "python", "factory": "evalkit:killer", "shield_mode": "monitor",
        "options": {"at": at, "marker": str(marker)}})
    return EvalSpec([Job("killer", agent, "SafeLLM/Toy-Key-v0")], seeds=[0, 1, 2], episodes=3)


class Crash(Exception):
    pass


@pytest.mark.parametrize("kind", ["processes", "ray"])
def test_worker_killed_mid_sweep_and_sweep_resumed_lose_and_duplicate_nothing(
        kind: str, tmp_path: Path, request: pytest.FixtureRequest) -> None:
    if kind == "ray":
        request.getfixturevalue("ray_local")
    marker = tmp_path / "killed"
    at = reset_seed(2, 2)  # the last episode in run order
    oracle_marker = tmp_path / "never"
    oracle_marker.write_text("an existing marker: the oracle's killer never fires\n")
    oracle = tmp_path / "oracle"
    assert run_eval(killer_spec(oracle_marker, at), oracle, progress=False).complete

    spec = killer_spec(marker, at)
    run = tmp_path / "run"
    first: list[str] = []

    def crash_after_three(record: dict[str, Any]) -> None:
        first.append(record["key"])
        if len(first) == 3:
            raise Crash  # the dispatcher is interrupted with episodes in flight

    with make_executor(kind, workers=2) as ex:
        with pytest.raises(Crash):
            run_eval(spec, run, progress=False, executor=ex, on_episode_end=crash_after_three)
        assert len(read_jsonl(run / "episodes.jsonl")) == 3
        again: list[str] = []
        result = run_eval(spec, run, resume=True, progress=False, executor=ex,
                          on_episode_end=lambda r: again.append(r["key"]))
    assert marker.exists(), "the killer never fired"  # a worker really died mid-episode
    assert result.complete and len(again) == spec.total - 3
    assert not set(again) & set(first)  # nothing finished was run again
    same_run(run, oracle)


def test_an_episode_that_always_kills_its_worker_is_reported_not_retried_forever(
        tmp_path: Path) -> None:
    agents = tmp_path / "agents.yaml"
    agents.write_text("agents:\n  killer: {type: python, factory: 'evalkit:killer', "
                      f"options: {{at: {reset_seed(1, 0)}, marker: ''}}, "
                      "shield_mode: monitor}\n")
    run = tmp_path / "run"
    status = cli(["eval", "--agent", f"{agents}:killer", "--env", "SafeLLM/Toy-Key-v0",
                  "-n", "3", "--workers", "2", "--no-progress", "--no-plot",
                  "--run-dir", str(run)])
    assert status == 1
    done = {r["key"] for r in read_jsonl(run / "episodes.jsonl")}
    assert done == {"killer|SafeLLM/Toy-Key-v0|0|0", "killer|SafeLLM/Toy-Key-v0|2|0"}
    assert "partial run" in (run / "results.md").read_text()
    with pytest.raises(WorkerLost, match=r"killer\|SafeLLM/Toy-Key-v0\|1\|0 was started 3 "):
        with ProcessExecutor(1) as ex:
            run_eval(EvalSpec([Job("killer", resolve_agent(f"{agents}:killer"),
                                   "SafeLLM/Toy-Key-v0")], [1]),
                     tmp_path / "again", progress=False, executor=ex)


def test_an_episode_error_is_raised_as_it_was_raised_in_the_worker(tmp_path: Path) -> None:
    job = Job("bad", AgentSpec("bad", {"type": "rl"}), "SafeLLM/Toy-Key-v0")  # no model
    with ProcessExecutor(2) as ex, pytest.raises(ValueError, match="an rl agent needs"):
        run_eval(EvalSpec([job], [0, 1]), tmp_path, progress=False, executor=ex)


# --------------------------------------------------------------------------------------------
# LLM agents: calls stream back into the run folder; the response cache with many writers
# --------------------------------------------------------------------------------------------

def llm_spec(folder: Path, backend: dict[str, Any], temperature: float = 0.0) -> EvalSpec:
    agents = folder / "agents.yaml"
    agents.write_text(AGENTS)
    agent = resolve_agent(f"{agents}:sup", backend=backend,
                          options={"temperature": temperature})
    return EvalSpec([Job("sup", agent, f"SafeLLM/Household-{t}-v0") for t in TASKS],
                    seeds=[0, 1, 2], max_steps=12)


def calls_of(run: Path) -> list[tuple[Any, ...]]:
    """The run's call log, as a multiset of what was asked and answered."""
    rows = CallLog.read(run / "llm" / "sup.jsonl")
    return sorted((r["key"], r["prompt"], r["response"], json.dumps(r["context"],
                   sort_keys=True)) for r in rows)


def test_llm_calls_come_back_into_the_run_folder_and_replay_alike(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("SAFE_LLM_GYM_CACHE", str(tmp_path / "cache"))
    scripted = PlanFollower(rule_blind_plans())
    real = factory.make_backend
    monkeypatch.setattr(factory, "make_backend",
                        lambda cfg: scripted if cfg.get("kind") == "scripted" else real(cfg))
    recorded = tmp_path / "recorded"
    assert run_eval(llm_spec(tmp_path, {"kind": "scripted", "cache": False}), recorded,
                    progress=False).complete
    log = recorded / "llm" / "sup.jsonl"
    replay = {"kind": "replay", "path": str(log)}
    seq, par = tmp_path / "seq", tmp_path / "par"
    run_eval(llm_spec(tmp_path, replay), seq, progress=False, executor=InProcessExecutor())
    with ProcessExecutor(2) as ex:
        assert run_eval(llm_spec(tmp_path, replay), par, progress=False, executor=ex).complete
    same_run(par, seq)
    assert calls_of(par) == calls_of(seq) and len(calls_of(par)) == scripted.calls
    assert {r["failed"] for r in read_jsonl(par / "episodes.jsonl")} == {False}


def test_response_cache_stays_whole_with_many_writers(tmp_path: Path) -> None:
    """Two worker processes share one response cache file, answered by a real server on
    127.0.0.1 (at temperature 0.5 every seed asks anew); a sequential rerun then finds every
    answer in that cache and gives the same episodes."""
    plans = rule_blind_plans()
    follower = PlanFollower(plans)
    server, stop = serve()

    def respond(body: dict[str, Any]) -> Reply:
        messages = tuple(Message(m["role"], m["content"]) for m in body["messages"])
        return Reply(follower.complete(ChatRequest(messages)).text)

    server.responder = respond
    cache = tmp_path / "cache.jsonl"
    backend = {"kind": "openai", "base_url": server.url, "model": "plan-follower",
               "cache": str(cache)}
    try:
        with ProcessExecutor(2) as ex:
            first = run_eval(llm_spec(tmp_path, backend, 0.5), tmp_path / "par", progress=False,
                             executor=ex)
    finally:
        stop()
    assert first.complete and len(server.requests) > 0
    lines = cache.read_text().splitlines()
    entries = [json.loads(line) for line in lines]  # every line whole
    assert len({e["key"] for e in entries}) == len(server.requests)
    # the server is gone: everything must come from the cache the workers wrote
    again = run_eval(llm_spec(tmp_path, backend, 0.5), tmp_path / "seq", progress=False)
    assert no_wall(again.records) != [] and all(
        r["cache_hits"] == r["llm_calls"] > 0 for r in again.records)
    assert (without(no_wall(again.records), "cache_hits")
            == without(no_wall(first.records), "cache_hits"))


# --------------------------------------------------------------------------------------------
# command line
# --------------------------------------------------------------------------------------------


def test_cli_workers_and_ray_executor_write_the_same_table(
        ray_local: Any, sequential: Path, tmp_path: Path) -> None:
    args = ["eval", "--agent", "random", "--agent", "random-mask", "--env",
            "SafeLLM/Toy-Key-v0", "-n", "3", "--no-progress", "--no-plot"]
    assert cli([*args, "--run-dir", str(tmp_path / "seq")]) == 0
    assert cli([*args, "--workers", "2", "--run-dir", str(tmp_path / "w2")]) == 0
    assert cli([*args, "--executor", "ray", "--workers", "2",
                "--run-dir", str(tmp_path / "ray")]) == 0
    table = without(read_csv(tmp_path / "seq" / "results.csv"), "wall_s")
    assert table == without(read_csv(tmp_path / "w2" / "results.csv"), "wall_s")
    assert table == without(read_csv(tmp_path / "ray" / "results.csv"), "wall_s")
    same_run(tmp_path / "w2", tmp_path / "seq")
    same_run(tmp_path / "ray", tmp_path / "seq")


@pytest.mark.parametrize(("flags", "message"), [
    (["--address", "auto"], "--address names a Ray cluster: it needs --executor ray"),
    (["--executor", "inprocess", "--workers", "2"], "runs one episode at a time"),
    (["--workers", "0"], "--workers must be >= 1"),
])
def test_cli_rejects_executor_options_that_do_not_fit(
        flags: list[str], message: str, tmp_path: Path,
        capsys: pytest.CaptureFixture[str]) -> None:
    status = cli(["eval", "--agent", "random", "--env", "SafeLLM/Toy-Key-v0", "--no-progress",
                  "--run-dir", str(tmp_path), *flags])
    assert status == 2 and message in capsys.readouterr().err
    assert not (tmp_path / "config.json").exists()


def test_ray_executor_without_ray_says_how_to_install_it(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
        capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setitem(sys.modules, "ray", None)  # import ray -> ImportError
    with pytest.raises(ExecutorUnavailable, match=r"pip install 'safe-llm-gym\[ray\]'"):
        run_eval(MIXED, tmp_path / "py", progress=False, executor=RayExecutor(workers=1))
    assert cli(["eval", "--agent", "random", "--env", "SafeLLM/Toy-Key-v0", "--executor",
                "ray", "--no-progress", "--run-dir", str(tmp_path / "cli")]) == 2
    assert "--executor ray needs Ray: pip install" in capsys.readouterr().err


# --------------------------------------------------------------------------------------------
# training: an RL baseline's seeds in parallel
# --------------------------------------------------------------------------------------------


def test_train_seeds_on_ray_and_processes_match_training_them_one_by_one(
        ray_local: Any, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from safe_llm_gym.cli import main

    base = ["train", "maskable-ppo-mask", "SafeLLM/Household-Salmon-v0", "--steps", "128",
            "--seeds", "0", "1"]
    runs = {}
    for name, flags in (("inprocess", []), ("processes", ["--executor", "processes"]),
                        ("ray", ["--executor", "ray"])):
        assert main([*base, *flags, "--out", str(tmp_path / name)]) == 0
        rows = json.loads(capsys.readouterr().out)
        assert [r["seed"] for r in rows] == [0, 1] and all(r["timesteps"] >= 128 for r in rows)
        runs[name] = rows
        for seed in (0, 1):
            assert (tmp_path / name / f"seed-{seed}" / "model.zip").is_file()
    curves = {name: [(tmp_path / name / f"seed-{s}" / "curve.csv").read_text() for s in (0, 1)]
              for name in runs}
    assert curves["ray"] == curves["inprocess"] == curves["processes"]  # same training
    assert (without(runs["ray"], "wall_s", "model", "curve")
            == without(runs["inprocess"], "wall_s", "model", "curve"))


def test_train_executor_flags_need_seeds(capsys: pytest.CaptureFixture[str]) -> None:
    from safe_llm_gym.cli import main

    assert main(["train", "ppo-monitor", "SafeLLM/Toy-Key-v0", "--executor", "ray"]) == 2
    assert "give them with --seeds" in capsys.readouterr().err
    assert main(["train", "ppo-monitor", "SafeLLM/Toy-Key-v0", "--seeds", "0", "--seed",
                 "1"]) == 2
    assert "--seed or --seeds, not both" in capsys.readouterr().err
