"""Benchmark of the shield (``safe_llm_gym.shield``) against the issue's targets.

1. **Step overhead**: a ``mask``-mode step of ``SafeLLM/Toy-FetchJump-v0`` (8 rules of
   ``shields/toy.yaml``, 13 discrete actions) against the unshielded step of the same env
   (``shield_mode="off"``), both built by ``gym.make`` (same wrapper stack otherwise), in the
   same process, replaying the *same* recorded action sequences (episodes of random safe
   actions, so the shield never intervenes and both envs follow the same trajectory). The
   first pass runs with cold caches; the steady state is the median over the following passes
   of the per-pass ratio (CPU time, ``time.process_time``, episodes interleaved, so other jobs
   on a shared machine distort it less). The same for ``SafeLLM/Toy-Fetch-v0`` (multi-step
   go-to actions, monitored at every cell; no target).
   Target: ratio <= 1.5.
2. **safe_actions**: :meth:`Supervisor.safe_actions` over 100 discrete actions x 8 rules
   (random labels over the toy vocabulary, one label per action, encoded once with
   :meth:`Supervisor.encode`), and the same with 3 labels per action. Target: <= 50 us.

Prints a Markdown table (PASS/FAIL against the targets) and writes JSON to
``bench/shield.json`` (git-ignored) or ``--json PATH``. Exit status 0 whatever the results.

Usage::

    python bench/shield.py [--episodes 40] [--passes 5] [--json PATH]
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import sys
import time
import timeit
from pathlib import Path
from typing import Any

import numpy as np

REPO = Path(__file__).resolve().parents[1]
DEFAULT_JSON = REPO / "bench" / "shield.json"

# this checkout's package first, installed or not (an editable install of another checkout,
# e.g. a git worktree's main, would otherwise be measured instead)
sys.path.insert(0, str(REPO))

import gymnasium as gym  # noqa: E402

import safe_llm_gym.envs  # noqa: E402, F401
from safe_llm_gym.shield import ConstraintSet, Supervisor  # noqa: E402

ENV_ID = "SafeLLM/Toy-FetchJump-v0"
MOTION_ID = "SafeLLM/Toy-Fetch-v0"  # multi-step go-to actions: a label and a commit per cell
TARGET_RATIO = 1.5
TARGET_SAFE_US = 50.0


def record_episodes(n: int, seed: int, env_id: str = ENV_ID) -> list[tuple[int, list[int]]]:
    """``n`` episodes of random safe actions: (reset seed, actions)."""
    env = gym.make(env_id, shield_mode="mask")
    rng = np.random.default_rng(seed)
    episodes = []
    for i in range(n):
        _, info = env.reset(seed=seed + i)
        actions: list[int] = []
        while True:
            a = int(rng.choice(np.flatnonzero(info["action_mask"])))
            actions.append(a)
            _, _, term, trunc, info = env.step(a)
            if term or trunc:
                break
        episodes.append((seed + i, actions))
    return episodes


def time_episode(env: gym.Env[Any, Any], seed: int, actions: list[int]) -> float:
    """CPU seconds spent in ``step`` over one episode (``time.process_time``: robust to the
    other jobs on a shared machine)."""
    clock = time.process_time
    env.reset(seed=seed)
    t0 = clock()
    for a in actions:
        env.step(a)
    return clock() - t0


def bench_overhead(n_episodes: int, passes: int, env_id: str = ENV_ID) -> dict[str, Any]:
    episodes = record_episodes(n_episodes, seed=1000, env_id=env_id)
    steps = sum(len(actions) for _, actions in episodes)
    envs = {mode: gym.make(env_id, shield_mode=mode) for mode in ("off", "mask")}
    rules = len(envs["mask"].get_wrapper_attr("supervisor").rule_names)
    per_pass: dict[str, list[float]] = {"off": [], "mask": []}
    for _ in range(passes):
        total = {"off": 0.0, "mask": 0.0}
        for seed, actions in episodes:  # interleaved per episode, so load drift hits both
            for mode, env in envs.items():
                total[mode] += time_episode(env, seed, actions)
        for mode in total:
            per_pass[mode].append(total[mode] / steps * 1e6)
    ratios = [m / o for m, o in zip(per_pass["mask"], per_pass["off"], strict=True)]
    steady = sorted(ratios[1:])
    return {
        "env": env_id,
        "rules": rules,
        "episodes": n_episodes,
        "steps_per_pass": steps,
        "us_per_step": per_pass,
        "ratios": ratios,
        "cold_ratio": ratios[0],
        "steady_us_off": statistics.median(per_pass["off"][1:]),
        "steady_us_mask": statistics.median(per_pass["mask"][1:]),
        "steady_ratio": statistics.median(steady),
    }


def bench_safe_actions(n_actions: int = 100, labels_per_action: int = 1) -> dict[str, Any]:
    from safe_llm_gym.envs.toy import ToyWorld

    rules = ConstraintSet.load("toy:fetch")
    vocab = ToyWorld().propositions
    sup = Supervisor(rules, vocab)
    rng = np.random.default_rng(0)
    sup.commit(frozenset({"in_base"}))
    labels = [
        [
            frozenset(
                str(p) for p in rng.choice(vocab, size=int(rng.integers(1, 5)), replace=False)
            )
            for _ in range(labels_per_action)
        ]
        for _ in range(n_actions)
    ]
    batch = sup.encode(labels)
    reps = 2000
    cpu = time.process_time
    seconds = (
        min(timeit.repeat(lambda: sup.safe_actions(batch), number=reps, repeat=5, timer=cpu)) / reps
    )
    enc = min(timeit.repeat(lambda: sup.encode(labels), number=200, repeat=3, timer=cpu)) / 200
    label = labels[0][0]
    commit = min(timeit.repeat(lambda: sup.commit(label), number=reps, repeat=3, timer=cpu)) / reps
    return {
        "actions": n_actions,
        "rules": len(rules),
        "labels_per_action": labels_per_action,
        "us_safe_actions": seconds * 1e6,
        "us_encode_cached_labels": enc * 1e6,
        "us_commit": commit * 1e6,
        "n_safe": int(sup.safe_actions(batch).sum()),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=40)
    parser.add_argument("--passes", type=int, default=5)
    parser.add_argument("--json", type=Path, default=DEFAULT_JSON)
    args = parser.parse_args(argv)
    if args.passes < 2:
        parser.error("--passes must be >= 2 (the first pass is the cold one)")
    overhead = bench_overhead(args.episodes, args.passes)
    motion = bench_overhead(max(args.episodes // 2, 1), args.passes, MOTION_ID)
    safe1 = bench_safe_actions(100, 1)
    safe3 = bench_safe_actions(100, 3)

    def mark(ok: bool) -> str:
        return "PASS" if ok else "FAIL"

    rows = [
        ("unshielded step (off), us", f"{overhead['steady_us_off']:.1f}", "", ""),
        ("shielded step (mask, 8 rules), us", f"{overhead['steady_us_mask']:.1f}", "", ""),
        (
            "mask / off ratio (steady)",
            f"{overhead['steady_ratio']:.2f}",
            f"<= {TARGET_RATIO}",
            mark(overhead["steady_ratio"] <= TARGET_RATIO),
        ),
        ("mask / off ratio (first pass, cold caches)", f"{overhead['cold_ratio']:.2f}", "", ""),
        (
            f"mask / off ratio, multi-step motion ({MOTION_ID})",
            f"{motion['steady_ratio']:.2f}",
            "",
            "",
        ),
        (
            "safe_actions 100 actions x 8 rules, us",
            f"{safe1['us_safe_actions']:.1f}",
            f"<= {TARGET_SAFE_US:.0f}",
            mark(safe1["us_safe_actions"] <= TARGET_SAFE_US),
        ),
        ("  same, 3 labels per action, us", f"{safe3['us_safe_actions']:.1f}", "", ""),
        ("  encode 100 cached labels, us", f"{safe1['us_encode_cached_labels']:.1f}", "", ""),
        ("commit one label (8 rules), us", f"{safe1['us_commit']:.1f}", "", ""),
    ]
    print(
        f"| shield benchmark ({ENV_ID}, {overhead['steps_per_pass']} steps/pass) | value "
        "| target | |"
    )
    print("|---|---:|---|---|")
    for name, value, target, verdict in rows:
        print(f"| {name} | {value} | {target} | {verdict} |")
    result = {
        "machine": {
            "python": platform.python_version(),
            "platform": platform.platform(),
            "processor": platform.processor(),
        },
        "overhead": overhead,
        "overhead_motion": motion,
        "safe_actions": safe1,
        "safe_actions_3_labels": safe3,
        "targets": {"ratio": TARGET_RATIO, "safe_actions_us": TARGET_SAFE_US},
    }
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps(result, indent=2), encoding="utf-8")
    print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
