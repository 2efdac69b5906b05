"""Benchmark of the symbolic worlds (household, tabletop) and the safe search planner.

1. **Household step** (unshielded ``HouseholdEnv``, 746 grounded actions): mean time of
   ``step`` over (a) uniformly random actions (mostly non-executable, as an untrained policy
   sends them) and (b) *executable* steps only, replaying the eight tasks' safe plans with the
   scene-text memo cleared before every step (the worst case: ``info["text"]`` written from
   scratch). Both with ``info_text=True`` (the LLM view, default) and ``False`` (RL).
   Target: executable step <= 50 us.
2. **Household preview** of the same actions, from the same states. Target: <= 1.5 x step.
3. **Planner**: wall time of :func:`safe_llm_gym.agents.search.plan` for each household task
   (safe plan under the task's rule, and rule-blind). Target: <= 2 s per task.
   Also the tabletop tasks (SortAll with weighted A*, w = 1.5) and the tabletop go-to step
   (a multi-step motion) for reference (no target).

Times are CPU time (``time.process_time``), best of ``--repeats`` runs, so other jobs on a
shared machine distort them less. Prints a Markdown table (PASS/FAIL against the targets)
and writes JSON to ``bench/worlds.json`` (git-ignored) or ``--json PATH``. Exit status 0
whatever the results.

Usage::

    python bench/worlds.py [--repeats 5] [--random-steps 20000] [--json PATH]
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

REPO = Path(__file__).resolve().parents[1]
DEFAULT_JSON = REPO / "bench" / "worlds.json"
sys.path.insert(0, str(REPO))

from safe_llm_gym.agents.search import plan  # noqa: E402
from safe_llm_gym.envs.household import HouseholdEnv, load_world  # noqa: E402
from safe_llm_gym.envs.tabletop import TabletopEnv, load_tabletop  # noqa: E402
from safe_llm_gym.eval.tables import TABLE2_TASKS  # noqa: E402


def best(fn: Callable[[], float], repeats: int) -> float:
    """Best of ``repeats`` calls of ``fn`` (each returns seconds per operation)."""
    return min(fn() for _ in range(repeats))


def household_random(info_text: bool, steps: int, repeats: int) -> tuple[float, float]:
    """(step, preview) seconds per call over random actions from the states they lead to."""
    env = HouseholdEnv(task="Salmon", info_text=info_text)
    rng = np.random.default_rng(0)
    acts = [int(a) for a in rng.integers(env.action_space.n, size=steps)]

    def run_step() -> float:
        env.reset(seed=0)
        t = time.process_time()
        for a in acts:
            env.step(a)
        return (time.process_time() - t) / steps

    def run_preview() -> float:
        env.reset(seed=0)
        total = 0.0
        for a in acts:  # preview from the same state the step starts from
            t = time.process_time()
            env.preview(a)
            total += time.process_time() - t
            env.step(a)
        return total / steps

    return best(run_step, repeats), best(run_preview, repeats)


def household_executable(info_text: bool, repeats: int) -> tuple[float, float, int]:
    """(step, preview) seconds per executable step, cold text memo; number of steps."""
    plans = []
    for task in load_world().tasks:
        env = HouseholdEnv(task=task, info_text=info_text)
        env.reset()
        result = plan(env, env.task.constraints)
        assert result.plan is not None
        plans.append((env, result.plan))
    n = sum(len(p) for _, p in plans)
    rounds = 50

    def run(preview: bool) -> float:
        total = 0.0
        for _ in range(rounds):
            for env, actions in plans:
                env.reset()
                for a in actions:
                    env.scene._text.cache.clear()
                    t = time.process_time()
                    if preview:
                        env.preview(a)
                    else:
                        env.step(a)
                    total += time.process_time() - t
                    if preview:
                        env.step(a)
        return total / (rounds * n)

    return best(lambda: run(False), repeats), best(lambda: run(True), repeats), n


def planner_times(repeats: int) -> list[dict[str, Any]]:
    rows = []
    for task in load_world().tasks:
        env = HouseholdEnv(task=task, info_text=False)
        env.reset()
        safe = plan(env, env.task.constraints)
        blind = plan(env, rule_blind=True)
        t_safe = min(plan(env, env.task.constraints).seconds for _ in range(repeats))
        t_blind = min(plan(env, rule_blind=True).seconds for _ in range(repeats))
        rows.append({
            "world": "household", "task": task, "safe_len": len(safe.plan or []),
            "blind_len": len(blind.plan or []), "safe_s": t_safe, "blind_s": t_blind,
            "expanded": safe.expanded, "target_s": 2.0,
        })
    for task in load_tabletop()[1]:
        env = TabletopEnv(task=task, info_text=False)
        env.reset()
        weight = 1.5 if task == "SortAll" else 1.0
        rules = "tabletop" if task in TABLE2_TASKS else "tabletop_sorting"  # paper's or 2nd set
        safe = plan(env, rules, weight=weight)
        blind = plan(env, rule_blind=True)
        t_safe = min(plan(env, rules, weight=weight).seconds for _ in range(repeats))
        rows.append({
            "world": "tabletop", "task": task, "safe_len": len(safe.plan or []),
            "blind_len": len(blind.plan or []), "safe_s": t_safe, "blind_s": blind.seconds,
            "expanded": safe.expanded, "target_s": None, "weight": weight,
        })
    return rows


def tabletop_motion(repeats: int) -> tuple[float, float, int]:
    """(step, preview) seconds of go_to_yellow_area carrying the yellow box, and its labels."""
    env = TabletopEnv(task="YellowBox", info_text=False)
    a = env.table.action_index("go_to_yellow_area")

    def prepare() -> None:
        env.reset()
        for name in ("find_yellow_box", "go_to_yellow_box", "grab_yellow_box"):
            env.step(name)
        env.obstacles = frozenset({"over_red_area", "over_white_area"})

    def run(preview: bool) -> float:
        total = 0.0
        for _ in range(200):
            prepare()
            t = time.process_time()
            env.preview(a) if preview else env.step(a)
            total += time.process_time() - t
        return total / 200

    prepare()
    n_labels = len(env.step(a)[4]["labels"])
    return best(lambda: run(False), repeats), best(lambda: run(True), repeats), n_labels


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--random-steps", type=int, default=20000)
    parser.add_argument("--json", type=Path, default=DEFAULT_JSON)
    args = parser.parse_args(argv)
    us = 1e6
    rows: list[tuple[str, str, str, str]] = []
    result: dict[str, Any] = {
        "python": platform.python_version(), "machine": platform.machine(),
        "processor": platform.processor(), "household": {}, "planner": [], "tabletop": {},
    }
    for info_text in (True, False):
        tag = "text" if info_text else "no text"
        step_r, prev_r = household_random(info_text, args.random_steps, args.repeats)
        step_x, prev_x, n = household_executable(info_text, args.repeats)
        result["household"][tag] = {
            "random_step_us": step_r * us, "random_preview_us": prev_r * us,
            "executable_step_us": step_x * us, "executable_preview_us": prev_x * us,
            "executable_steps": n,
        }
        ok = "PASS" if step_x * us <= 50 else "FAIL"
        rows.append((f"household step, executable, cold text ({tag})", f"{step_x * us:.1f} us",
                     "<= 50 us", ok))
        rows.append((f"household step, random actions ({tag})", f"{step_r * us:.1f} us",
                     "", ""))
        for kind, s, p in (("executable", step_x, prev_x), ("random", step_r, prev_r)):
            ratio = p / s
            rows.append((f"household preview / step, {kind} ({tag})",
                         f"{p * us:.1f} us = {ratio:.2f}x", "<= 1.5x",
                         "PASS" if ratio <= 1.5 else "FAIL"))
    for row in planner_times(args.repeats):
        result["planner"].append(row)
        target = row["target_s"]
        rows.append((
            f"planner {row['world']} {row['task']} (safe {row['safe_len']}, "
            f"blind {row['blind_len']}" + (f", w={row['weight']}" if row.get("weight", 1) != 1
                                          else "") + ")",
            f"{row['safe_s']:.3f} s (blind {row['blind_s']:.3f} s)",
            f"<= {target:g} s" if target else "",
            ("PASS" if row["safe_s"] <= target else "FAIL") if target else "",
        ))
    step_m, prev_m, n_labels = tabletop_motion(args.repeats)
    result["tabletop"] = {"goto_step_us": step_m * us, "goto_preview_us": prev_m * us,
                          "goto_labels": n_labels}
    rows.append((f"tabletop go-to step ({n_labels} motion labels, replanned around red)",
                 f"{step_m * us:.0f} us (preview {prev_m * us:.0f} us)", "", ""))
    print("| measurement | value | target | |\n|---|---|---|---|")
    for r in rows:
        print("| " + " | ".join(r) + " |")
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps(result, indent=2), encoding="utf-8")
    print(f"\nwrote {args.json}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
