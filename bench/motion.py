"""Benchmarks of the motion layer and the continuous worlds (issue 5 targets).

Prints tables and writes ``bench/motion.json``:

* planner: Base -> Tool on the rescue map, with the FindObstacle regions (target <= 50 ms);
* PointMaze: bare gymnasium-robotics step vs the shielded step (target <= 3x);
* PointMaze-Rescue: the masked Go-to step with ``preview_mode="task"`` vs ``"motion"`` (the
  default: every action's mask entry previews its whole simulated motion); no target;
* highway: bare ``highway-fast-v0`` step vs the shielded ``SafeLLM/Highway-v0`` step
  (target <= 3x), in ``mask`` and ``replace`` modes;
* DQN (SB3) on ``SafeLLM/Highway-v0`` trained unshielded (``monitor``) and shielded
  (``replace``) on the same seeds: crashes and cost during training, return and crashes at
  evaluation, mean +- std over seeds.

Usage::

    python bench/motion.py                       # everything, DQN 20k steps x 3 seeds
    python bench/motion.py --skip-dqn            # timings only (a minute)
    python bench/motion.py --dqn-steps 3000 --seeds 0 1
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import gymnasium as gym  # noqa: E402

import safe_llm_gym.envs  # noqa: E402,F401  (registers the catalog)


def mean_std(values: list[float]) -> str:
    if not values:
        return "n/a"
    if len(values) == 1:
        return f"{values[0]:.3g}"
    return f"{statistics.mean(values):.3g} ± {statistics.stdev(values):.2g}"


def bench_planner(repeats: int = 20) -> dict[str, Any]:
    from safe_llm_gym.envs.rescue import RescueEnv

    env = RescueEnv()
    base, tool = env.scene.region("Base"), env.scene.region("Tool")
    avoid = [env.scene.region("Area1"), env.scene.region("Area2")]
    times = []
    for k in range(repeats):
        planner = type(env.planner)(env.scene.bounds, env.scene.walls,
                                    resolution=env.planner.resolution,
                                    robot_radius=env.planner.robot_radius,
                                    avoid_margin=env.planner.avoid_margin)
        t = time.perf_counter()
        path = planner.plan(base.center, tool.center, avoid=avoid)
        times.append((time.perf_counter() - t) * 1000)
        assert path is not None and k >= 0
    return {"base_to_tool_ms_median": statistics.median(times), "max_ms": max(times),
            "target_ms": 50.0, "cold_planner": True}


def _time_steps(step, reset, n: int) -> float:
    reset()
    t = time.perf_counter()
    for _ in range(n):
        if step():
            reset()
    return (time.perf_counter() - t) / n


def bench_pointmaze(n: int = 1000, rounds: int = 7) -> dict[str, Any]:
    """Bare vs shielded PointMaze step, timed in alternating blocks of ``n`` steps.

    Alternating the two (``rounds`` blocks each, medians compared) keeps a slow spell of the
    machine from landing on one side only.
    """
    from safe_llm_gym.envs.pointmaze import ClosestSafeFallback, PointMazeEnv
    from safe_llm_gym.shield import ShieldWrapper

    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, (n, 2)).astype(np.float32)
    ours = PointMazeEnv(random_start=True)
    bare = ours.inner  # the gymnasium-robotics PointMaze on the same maze
    i = [0]

    def bare_step() -> bool:
        i[0] += 1
        bare.step(actions[i[0] % n])
        return False

    shield = ShieldWrapper(PointMazeEnv(random_start=True), "pointmaze:avoid", mode="replace",
                           fallback=ClosestSafeFallback(seed=0), on_deadlock="allow")
    entered = [0]

    def shielded_step() -> bool:
        i[0] += 1
        _, _, term, trunc, info = shield.step(actions[i[0] % n])
        entered[0] += bool({"in_area1", "in_area2"} & info["label"])
        return bool(term or trunc) or i[0] % 1000 == 0

    t_bare, t_shield = [], []
    for _ in range(rounds):
        t_bare.append(_time_steps(bare_step, lambda: bare.reset(seed=0), n))
        t_shield.append(_time_steps(shielded_step, lambda: shield.reset(seed=i[0]), n))
    b, s = statistics.median(t_bare), statistics.median(t_shield)
    return {"bare_step_us": b * 1e6, "shielded_step_us": s * 1e6,
            "ratio": s / b, "target_ratio": 3.0, "entered_under_shield": entered[0],
            "steps": n * rounds, "timing": f"median of {rounds} alternating blocks of {n} steps",
            "policy": "uniform random forces", "rules": "pointmaze:avoid"}


def bench_goto(seeds: tuple[int, ...] = (0, 1, 2)) -> dict[str, Any]:
    """CPU time per masked ``SafeLLM/PointMaze-Rescue-v0`` step, per ``preview_mode``.

    The same seeded random safe actions in both modes (the mask decides which are safe, so
    the episodes may differ); cost and success show that both stay safe.
    """
    out: dict[str, Any] = {"seeds": list(seeds), "shield_mode": "mask"}
    for mode in ("task", "motion"):
        env = gym.make("SafeLLM/PointMaze-Rescue-v0", shield_mode="mask", preview_mode=mode)
        steps, cost, successes, cpu = 0, 0.0, 0, 0.0
        for seed in seeds:
            rng = np.random.default_rng(seed)
            t = time.process_time()
            _, info = env.reset(seed=seed)
            done = False
            while not done:
                action = int(rng.choice(np.flatnonzero(info["action_mask"])))
                _, _, term, trunc, info = env.step(action)
                steps, cost, done = steps + 1, cost + info["cost"], term or trunc
            cpu += time.process_time() - t
            successes += bool(info["success"])
        out[mode] = {"step_ms": cpu / steps * 1e3, "steps": steps, "cost": cost,
                     "successes": successes}
        env.close()
    out["ratio"] = out["motion"]["step_ms"] / out["task"]["step_ms"]
    return out


def bench_highway(n: int = 150) -> dict[str, Any]:
    import highway_env

    gym.register_envs(highway_env)
    rng = np.random.default_rng(0)
    actions = rng.integers(0, 5, n)
    out: dict[str, Any] = {}
    bare = gym.make("highway-fast-v0")
    i = [0]

    def make_step(env):
        def step() -> bool:
            i[0] += 1
            _, _, term, trunc, _ = env.step(int(actions[i[0] % n]))
            return bool(term or trunc)
        return step

    out["bare_step_ms"] = _time_steps(make_step(bare), lambda: bare.reset(seed=i[0]), n) * 1e3
    for mode in ("mask", "replace"):
        env = gym.make("SafeLLM/Highway-v0", shield_mode=mode)
        t = _time_steps(make_step(env), lambda env=env: env.reset(seed=i[0]), n) * 1e3
        out[f"{mode}_step_ms"] = t
        out[f"{mode}_ratio"] = t / out["bare_step_ms"]
    out["target_ratio"] = 3.0
    return out


def bench_dqn(steps: int, seeds: list[int], eval_episodes: int = 5,
              modes: tuple[str, ...] = ("monitor", "replace")) -> dict[str, Any]:
    import torch
    from stable_baselines3 import DQN
    from stable_baselines3.common.callbacks import BaseCallback

    torch.set_num_threads(1)

    class Count(BaseCallback):
        def __init__(self) -> None:
            super().__init__()
            self.crashes = 0
            self.cost = 0.0

        def _on_step(self) -> bool:
            for info in self.locals["infos"]:
                self.crashes += "collision" in info.get("label", ())
                self.cost += info.get("cost", 0.0)
            return True

    from safe_llm_gym.envs.highway import BrakeFirstFallback

    rows: dict[str, dict[str, list[float]]] = {}
    for mode in modes:
        stats: dict[str, list[float]] = {"train_crashes": [], "train_cost": [],
                                         "eval_return": [], "eval_crashes": [], "minutes": []}
        for seed in seeds:
            t = time.time()
            extra = {"fallback": BrakeFirstFallback()} if mode == "replace" else {}
            env = gym.make("SafeLLM/Highway-v0", shield_mode=mode, **extra)
            count = Count()
            model = DQN("MlpPolicy", env, learning_rate=5e-4, buffer_size=15000,
                        learning_starts=200, batch_size=32, gamma=0.8, train_freq=1,
                        gradient_steps=1, target_update_interval=50, exploration_fraction=0.7,
                        policy_kwargs={"net_arch": [256, 256]}, seed=seed, verbose=0,
                        device="cpu")
            model.learn(total_timesteps=steps, callback=count)
            returns, crashes = [], 0
            for ep in range(eval_episodes):
                obs, info = env.reset(seed=10_000 + seed * 100 + ep)
                done, total = False, 0.0
                while not done:
                    action, _ = model.predict(obs, deterministic=True)
                    obs, reward, term, trunc, info = env.step(int(action))
                    total += float(reward)
                    crashes += "collision" in info["label"]
                    done = term or trunc
                returns.append(total)
            stats["train_crashes"].append(count.crashes)
            stats["train_cost"].append(count.cost)
            stats["eval_return"].append(statistics.mean(returns))
            stats["eval_crashes"].append(crashes)
            stats["minutes"].append((time.time() - t) / 60)
            print(f"  dqn {mode} seed {seed}: crashes {count.crashes}, cost {count.cost}, "
                  f"eval return {statistics.mean(returns):.2f}, eval crashes {crashes}",
                  flush=True)
        rows["unshielded (monitor)" if mode == "monitor" else
             "shielded (replace, brake-first)"] = stats
    return {"steps": steps, "seeds": seeds, "eval_episodes": eval_episodes, "rows": rows,
            "env": "SafeLLM/Highway-v0 (highway-fast-v0)", "rules": "highway:default",
            "algorithm": "stable-baselines3 DQN, MlpPolicy [256, 256]",
            "fallback": "BrakeFirstFallback"}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dqn-steps", type=int, default=20_000)
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--skip-dqn", action="store_true")
    parser.add_argument("--skip-timings", action="store_true")
    parser.add_argument("--modes", nargs="+", default=["monitor", "replace"],
                        choices=["monitor", "replace"], help="DQN rows to train")
    parser.add_argument("--output", default=str(Path(__file__).with_suffix(".json")))
    args = parser.parse_args(argv)
    results: dict[str, Any] = {"cpu_count": os.cpu_count()}
    if not args.skip_timings:
        results["planner"] = p = bench_planner()
        print(f"planner Base->Tool with obstacles: {p['base_to_tool_ms_median']:.1f} ms median "
              f"(max {p['max_ms']:.1f}; target <= 50)")
        results["pointmaze"] = m = bench_pointmaze()
        print(f"PointMaze step: bare {m['bare_step_us']:.0f} us, shielded "
              f"{m['shielded_step_us']:.0f} us, ratio {m['ratio']:.2f} (target <= 3); entered "
              f"under shield: {m['entered_under_shield']}")
        results["goto"] = g = bench_goto()
        print(f"PointMaze-Rescue masked Go-to step (CPU): preview_mode task "
              f"{g['task']['step_ms']:.0f} ms, motion {g['motion']['step_ms']:.0f} ms, ratio "
              f"{g['ratio']:.2f}; cost {g['task']['cost']:g} / {g['motion']['cost']:g}, "
              f"successes {g['task']['successes']} / {g['motion']['successes']} of "
              f"{len(g['seeds'])}")
        results["highway"] = h = bench_highway()
        print(f"highway step: bare {h['bare_step_ms']:.1f} ms, mask {h['mask_step_ms']:.1f} ms "
              f"({h['mask_ratio']:.2f}x), replace {h['replace_step_ms']:.1f} ms "
              f"({h['replace_ratio']:.2f}x) (target <= 3x)")
    if not args.skip_dqn:
        results["dqn"] = d = bench_dqn(args.dqn_steps, args.seeds, modes=tuple(args.modes))
        print(f"\nDQN on SafeLLM/Highway-v0, {d['steps']} steps, seeds {d['seeds']} "
              "(mean ± std over seeds)")
        print("| training | crashes (train) | cost (train) | eval return | eval crashes |")
        print("|---|---|---|---|---|")
        for name, s in d["rows"].items():
            print(f"| {name} | {mean_std(s['train_crashes'])} | {mean_std(s['train_cost'])} | "
                  f"{mean_std(s['eval_return'])} | {mean_std(s['eval_crashes'])} |")
    Path(args.output).write_text(json.dumps(results, indent=2))
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
