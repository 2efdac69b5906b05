"""Benchmark of the LLM planner on the embedded model: seconds per planner step and LLM
calls per episode, for each mode of the household Gemma agents.

For each agent (``gemma-supervised``, ``gemma-nl``, ``gemma-ltl-text``, ``gemma-constrained``
of ``agents/llm.yaml``) and each task, one episode per seed is run through the real
``make_agent`` → shielded ``gym.make`` path with the response cache off (every call reaches
the model), at most ``--max-steps`` env steps. A planner step is one ``act`` call: the model
calls it makes (one per proposal, re-asks included) and the time it takes. Printed: the
median and 95th percentile of the step time, LLM calls per episode, and success; JSON goes to
``bench/planner.json`` (git-ignored) or ``--json PATH``.

There is no speed target in the issue; the numbers say what a step costs (the README quotes
them). Times are wall-clock on whatever the machine is doing: compare rows of one run.

Usage::

    python bench/planner.py [--tasks Salmon TurnOffLight] [--seeds 0] [--max-steps 12]
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import sys
import time
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[1]
DEFAULT_JSON = REPO / "bench" / "planner.json"

try:
    import safe_llm_gym  # noqa: F401
except ImportError:  # a checkout that is not installed
    sys.path.insert(0, str(REPO))

import gymnasium as gym  # noqa: E402

import safe_llm_gym.envs  # noqa: E402, F401
from safe_llm_gym.agents import make_agent  # noqa: E402
from safe_llm_gym.agents.factory import shield_mode_of  # noqa: E402
from safe_llm_gym.catalog import agent_config  # noqa: E402

AGENTS = ("gemma-supervised", "gemma-nl", "gemma-ltl-text", "gemma-constrained")


def run_episode(agent_name: str, task: str, seed: int, max_steps: int) -> dict[str, Any]:
    config = dict(agent_config(agent_name))
    config["cache"] = False
    env = gym.make(f"SafeLLM/Household-{task}-v0", shield_mode=shield_mode_of(agent_name))
    planner = make_agent(config, env, episode_seed=seed)
    obs, info = env.reset(seed=seed)
    planner.reset(info["task"], info)
    step_times: list[float] = []
    steps = 0
    while steps < max_steps:
        start = time.perf_counter()
        action = planner.act(obs, info)
        step_times.append(time.perf_counter() - start)
        if action is None:
            break
        obs, _, terminated, truncated, info = env.step(action)
        steps += 1
        if terminated or truncated:
            break
    return {
        "agent": agent_name,
        "task": task,
        "seed": seed,
        "steps": steps,
        "step_s": step_times,
        "llm_calls": planner.stats.llm_calls,
        "rejections": planner.stats.rejections,
        "success": bool(info.get("success")),
    }


def _p95(values: list[float]) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(0.95 * (len(ordered) - 1))))]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--tasks", nargs="+", default=["Salmon", "TurnOffLight", "EatChips"])
    parser.add_argument("--seeds", nargs="+", type=int, default=[0])
    parser.add_argument("--agents", nargs="+", default=list(AGENTS))
    parser.add_argument("--max-steps", type=int, default=12)
    parser.add_argument("--json", type=Path, default=DEFAULT_JSON)
    args = parser.parse_args(argv)
    episodes = [
        run_episode(agent, task, seed, args.max_steps)
        for agent in args.agents
        for task in args.tasks
        for seed in args.seeds
    ]
    print("| agent | median s/step | p95 s/step | LLM calls/episode | success |")
    print("|---|---|---|---|---|")
    rows = []
    for agent in args.agents:
        mine = [e for e in episodes if e["agent"] == agent]
        times = [t for e in mine for t in e["step_s"]]
        row = {
            "agent": agent,
            "median_s": statistics.median(times),
            "p95_s": _p95(times),
            "calls_per_episode": statistics.mean(e["llm_calls"] for e in mine),
            "success": statistics.mean(e["success"] for e in mine),
        }
        rows.append(row)
        print(
            f"| {agent} | {row['median_s']:.2f} | {row['p95_s']:.2f} | "
            f"{row['calls_per_episode']:.1f} | {row['success']:.2f} |"
        )
    args.json.write_text(
        json.dumps(
            {"machine": platform.processor() or platform.machine(), "rows": rows,
             "episodes": episodes, "argv": sys.argv[1:]},
            indent=1,
        )
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
