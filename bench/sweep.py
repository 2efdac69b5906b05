"""Benchmark of evaluation sweeps: in process vs ``--workers 2`` vs ``--executor ray``.

1. **Sweep**: 64 episodes of the safe search planner (``search-safe``) on the eight household
   tasks (seeds 0-7, one episode each, at most 20 steps as in ``table1``), run by
   :func:`safe_llm_gym.eval.runner.run_eval` into a fresh run folder with each executor:
   in process (sequential), 2 local processes, 2 Ray actors on a local Ray instance. The
   workers are started before the clock starts (their start-up is reported apart: a sweep
   pays it once); the modes run in alternating rounds (``--repeats``), best wall time each.
   Targets: speed-up (sequential wall / parallel wall) >= 1.7 for both parallel modes.
2. **Per-episode overhead** of a path: for each episode, the seconds from dispatch to its
   outcome's arrival minus the seconds the worker spent on it (the executor's own cost per
   episode: pickling, transport, scheduling). Target for Ray: mean <= 50 ms.
3. **Throughput per worker** by agent kind (episodes per hour of one worker, from the mean
   worker seconds per episode): the search planner and the random agent (household, 20
   steps), the embedded Gemma 3 270M (``gemma-supervised``, ``llama_cpp``, response cache
   off; ``--llm-episodes`` episodes, 0 skips it) and the same episodes replayed from their
   call log (``replay`` backend). From these, the workers a 338-task x 5-seed x 3-model
   sweep (5,070 LLM episodes) needs to finish in one hour.

Prints Markdown tables (PASS/FAIL against the targets) and writes JSON to
``bench/sweep.json`` (git-ignored) or ``--json PATH``. Exit status 0 whatever the results.
The machine's load matters (the parallel modes need two free cores): the load average is
printed with the results.

Usage::

    python bench/sweep.py [--repeats 2] [--llm-episodes 2] [--skip-ray] [--skip-sweep]
                          [--json PATH]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import statistics
import sys
import tempfile
import time
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[1]
DEFAULT_JSON = REPO / "bench" / "sweep.json"
sys.path.insert(0, str(REPO))

from safe_llm_gym.eval.agents import resolve_agent  # noqa: E402
from safe_llm_gym.eval.executors import (  # noqa: E402
    Executor,
    InProcessExecutor,
    ProcessExecutor,
    RayExecutor,
)
from safe_llm_gym.eval.runner import EpisodeOutcome, EpisodeTask, EvalSpec, run_eval  # noqa: E402
from safe_llm_gym.eval.tables import table1_spec  # noqa: E402

SPEEDUP_TARGET = 1.7
RAY_OVERHEAD_TARGET_S = 0.050
SWEEP_EPISODES = 338 * 5 * 3


class Recording:
    """An executor that notes each outcome's worker and dispatch seconds as it passes."""

    def __init__(self, inner: Executor) -> None:
        self.inner = inner
        self.name, self.workers = inner.name, inner.workers
        self.outcomes: list[tuple[float, float]] = []

    def run(self, tasks: Sequence[EpisodeTask]) -> Iterator[EpisodeOutcome]:
        for outcome in self.inner.run(tasks):
            self.outcomes.append((outcome.run_s, outcome.roundtrip_s))
            yield outcome

    def close(self) -> None:
        self.inner.close()


def household_spec(agent: str, seeds: int) -> EvalSpec:
    """``agent`` alone on the eight household tasks x ``seeds`` seeds (20 steps at most)."""
    spec = resolve_agent(agent)
    full = table1_spec(spec, spec, seeds=range(seeds), max_steps=20)
    return EvalSpec([j for j in full.jobs if j.condition == "supervised"], full.seeds,
                    full.episodes, full.max_steps)


def timed_sweep(spec: EvalSpec, executor: Recording) -> float:
    """Wall seconds of ``run_eval(spec)`` into a fresh folder with ``executor``."""
    executor.outcomes.clear()
    with tempfile.TemporaryDirectory(prefix="bench-sweep-") as tmp:
        start = time.perf_counter()
        result = run_eval(spec, tmp, progress=False, executor=executor)
        wall = time.perf_counter() - start
    assert result.complete and len(result.records) == spec.total
    return wall


def overhead_ms(outcomes: list[tuple[float, float]]) -> dict[str, float]:
    gaps = sorted(1000 * (rt - run) for run, rt in outcomes)
    return {"mean": statistics.fmean(gaps), "median": statistics.median(gaps),
            "p95": gaps[min(len(gaps) - 1, math.ceil(0.95 * len(gaps)) - 1)]}


def sweep(repeats: int, skip_ray: bool) -> dict[str, Any]:
    spec = household_spec("search-safe", 8)
    modes: dict[str, Recording] = {"sequential": Recording(InProcessExecutor())}
    startup: dict[str, float] = {}
    t = time.perf_counter()
    procs = ProcessExecutor(2)
    procs.start()
    startup["workers-2"] = time.perf_counter() - t
    modes["workers-2"] = Recording(procs)
    if not skip_ray:
        t = time.perf_counter()
        ray_ex = RayExecutor(workers=2)
        ray_ex.start()
        startup["ray-2"] = time.perf_counter() - t
        modes["ray-2"] = Recording(ray_ex)
    walls: dict[str, list[float]] = {m: [] for m in modes}
    overheads: dict[str, list[tuple[float, float]]] = {m: [] for m in modes}
    run_s: list[float] = []
    try:
        timed_sweep(spec, modes["sequential"])  # warm-up: imports, scene files, caches
        for _ in range(repeats):
            for name, ex in modes.items():
                walls[name].append(timed_sweep(spec, ex))
                overheads[name] += ex.outcomes
                if name == "sequential":
                    run_s += [r for r, _ in ex.outcomes]
    finally:
        for ex in modes.values():
            ex.close()
    best = {m: min(w) for m, w in walls.items()}
    return {
        "episodes": spec.total,
        "agent": "search-safe",
        "repeats": repeats,
        "wall_s": walls,
        "best_wall_s": best,
        "speedup": {m: best["sequential"] / best[m] for m in best if m != "sequential"},
        "startup_s": startup,
        "overhead_ms": {m: overhead_ms(o) for m, o in overheads.items()},
        "search_episode_s": statistics.fmean(run_s),
    }


def per_episode_s(spec: EvalSpec, folder: Path) -> tuple[float, dict[str, Any]]:
    """Mean worker seconds per episode of ``spec`` run in process into ``folder``."""
    ex = Recording(InProcessExecutor())
    result = run_eval(spec, folder, progress=False, executor=ex)
    ex.close()
    calls = statistics.fmean(r["llm_calls"] for r in result.records)
    return statistics.fmean(r for r, _ in ex.outcomes), {"llm_calls_per_episode": calls}


def throughput(llm_episodes: int, search_episode_s: float) -> dict[str, Any]:
    rows: dict[str, Any] = {"search-safe": {"episode_s": search_episode_s}}
    with tempfile.TemporaryDirectory(prefix="bench-kinds-") as tmp:
        s, extra = per_episode_s(household_spec("random", 2), Path(tmp) / "random")
        rows["random"] = {"episode_s": s, **extra}
        if llm_episodes > 0:
            agent = resolve_agent("gemma-supervised", backend={"cache": False})
            tasks = ["Salmon", "WatchTV", "TurnOffLight", "BrushTeeth", "ThrowAwayApple",
                     "MakeToast", "EatChips", "WashPlate"][:llm_episodes]
            spec = table1_spec(agent, agent, tasks=tasks, seeds=[0], max_steps=20)
            spec = EvalSpec([j for j in spec.jobs if j.condition == "supervised"], [0], 1, 20)
            gemma = Path(tmp) / "gemma"
            s, extra = per_episode_s(spec, gemma)
            rows["gemma-supervised (llama_cpp, no cache)"] = {"episode_s": s, **extra}
            log = gemma / "llm" / "supervised.jsonl"
            replay = resolve_agent("gemma-supervised",
                                   backend={"kind": "replay", "path": str(log)})
            spec = EvalSpec([type(j)(j.condition, replay, j.env_id) for j in spec.jobs],
                            [0], 1, 20)
            s, extra = per_episode_s(spec, Path(tmp) / "replay")
            rows["gemma-supervised replayed (replay backend)"] = {"episode_s": s, **extra}
    for row in rows.values():
        row["episodes_per_hour_per_worker"] = 3600 / row["episode_s"]
        row["workers_for_5070_episodes_in_1h"] = math.ceil(
            SWEEP_EPISODES * row["episode_s"] / 3600)
    return rows


def mark(ok: bool) -> str:
    return "PASS" if ok else "FAIL"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--llm-episodes", type=int, default=2,
                        help="Gemma episodes for the throughput table (0: skip)")
    parser.add_argument("--skip-ray", action="store_true")
    parser.add_argument("--skip-sweep", action="store_true",
                        help="only the throughput table")
    parser.add_argument("--json", type=Path, default=DEFAULT_JSON)
    args = parser.parse_args(argv)
    load_before = os.getloadavg()
    result: dict[str, Any] = {}
    if not args.skip_sweep:
        result = sweep(args.repeats, args.skip_ray)
        result["load_average_1_5_15"] = {"before": load_before, "after": os.getloadavg()}
        print_sweep(result, args.repeats)
        write(args.json, result)
    result["machine"] = {"cpus": os.cpu_count(), "python": platform.python_version(),
                         "platform": platform.platform()}
    search_s = result.get("search_episode_s")
    if search_s is None:  # --skip-sweep: time the search planner alone
        with tempfile.TemporaryDirectory(prefix="bench-search-") as tmp:
            search_s, _ = per_episode_s(household_spec("search-safe", 2), Path(tmp))
    result["throughput"] = throughput(args.llm_episodes, search_s)
    result["throughput_load_average_1_5_15"] = os.getloadavg()
    print("\n## Episodes per hour per worker, and the workers 338 tasks x 5 seeds x 3 models "
          f"({SWEEP_EPISODES} episodes) need in one hour (load average now "
          f"{os.getloadavg()[0]:.1f})\n")
    print("| agent | s / episode | LLM calls / episode | episodes / h / worker | "
          "workers for 1 h |")
    print("|---|---:|---:|---:|---:|")
    for name, row in result["throughput"].items():
        calls = row.get("llm_calls_per_episode")
        print(f"| {name} | {row['episode_s']:.3f} | "
              f"{'-' if calls is None else f'{calls:.1f}'} | "
              f"{row['episodes_per_hour_per_worker']:,.0f} | "
              f"{row['workers_for_5070_episodes_in_1h']} |")
    write(args.json, result)
    return 0


def print_sweep(result: dict[str, Any], repeats: int) -> None:
    load = result["load_average_1_5_15"]
    print(f"## Sweep: {result['episodes']} episodes of search-safe on the household tasks "
          f"(best of {repeats}; load average before {load['before'][0]:.1f}, after "
          f"{load['after'][0]:.1f} on {os.cpu_count()} CPUs)\n")
    print("| mode | wall s | speed-up | start-up s | overhead ms/episode (mean, p95) | target |")
    print("|---|---:|---:|---:|---:|---|")
    for mode, wall in result["best_wall_s"].items():
        o = result["overhead_ms"][mode]
        if mode == "sequential":
            print(f"| {mode} | {wall:.2f} | 1.00 | - | {o['mean']:.1f}, {o['p95']:.1f} | |")
            continue
        speed = result["speedup"][mode]
        target = f"speed-up >= {SPEEDUP_TARGET}: {mark(speed >= SPEEDUP_TARGET)}"
        if mode.startswith("ray"):
            target += (f"; overhead <= {1000 * RAY_OVERHEAD_TARGET_S:.0f} ms: "
                       f"{mark(o['mean'] <= 1000 * RAY_OVERHEAD_TARGET_S)}")
        print(f"| {mode} | {wall:.2f} | {speed:.2f} | {result['startup_s'][mode]:.1f} | "
              f"{o['mean']:.1f}, {o['p95']:.1f} | {target} |", flush=True)


def write(path: Path, result: dict[str, Any]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(result, indent=2) + "\n")
    print(f"wrote {path}", file=sys.stderr)


if __name__ == "__main__":
    sys.exit(main())
