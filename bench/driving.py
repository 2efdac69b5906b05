"""The driving shield's benchmark (issue 14): crashes shielded vs unshielded, side by side.

For ``SafeLLM/Highway-v0`` and ``SafeLLM/Merge-v0`` and each policy (uniform random,
always-``FASTER``, an SB3 DQN trained under the shield), the same episode seeds are run
shielded (``mask`` mode, the catalog's backup manoeuvre) and unshielded (``monitor`` mode:
no intervention, crashes measured the same way), at most ``--steps`` policy steps each.
Crashes are split by ``info["crash"]["avoidable"]`` (the ego's fault vs another vehicle's,
:mod:`safe_llm_gym.envs.highway.crash`). Then the step time: bare highway-env vs the
shielded env, in alternating blocks of random actions (median of the blocks).

Prints markdown tables and writes ``bench/driving.json``.

Usage::

    python bench/driving.py                      # 100 episodes x 40 steps, DQN 20k steps
    python bench/driving.py --quick              # 5 episodes, DQN 300 steps, short timing
    python bench/driving.py --episodes 30 --dqn-steps 3000 --envs SafeLLM/Highway-v0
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

ENVS = ("SafeLLM/Highway-v0", "SafeLLM/Merge-v0")
POLICIES = ("random", "faster", "dqn")


def make(env_id: str, mode: str, steps: int, **extra: Any) -> Any:
    """The catalog env with its highway-env ``duration`` raised to ``steps`` policy steps."""
    world = gym.spec(env_id).kwargs["world_kwargs"]
    config = {**world.get("config", {}), "duration": steps}
    return gym.make(env_id, shield_mode=mode, config=config, **extra)


def train_dqn(env_id: str, steps: int, seed: int, total: int) -> Any:
    """SB3 DQN trained under the shield (``replace`` mode, brake-first fallback)."""
    import torch
    from stable_baselines3 import DQN

    from safe_llm_gym.envs.highway import BrakeFirstFallback

    torch.set_num_threads(1)
    env = make(env_id, "replace", steps, fallback=BrakeFirstFallback())
    model = DQN("MlpPolicy", env, learning_rate=5e-4, buffer_size=15000,
                learning_starts=min(200, max(total // 2, 1)), batch_size=32, gamma=0.8,
                train_freq=1, gradient_steps=1, target_update_interval=50,
                exploration_fraction=0.7, policy_kwargs={"net_arch": [256, 256]}, seed=seed,
                verbose=0, device="cpu")
    model.learn(total_timesteps=total)
    return model


def policy_fn(name: str, model: Any, rng: np.random.Generator) -> Any:
    from safe_llm_gym.shield import RankedAction

    if name == "random":
        return lambda obs: int(rng.integers(5))
    if name == "faster":
        return lambda obs: 3
    import torch

    def dqn(obs: Any) -> Any:
        with torch.no_grad():
            q = model.q_net(model.q_net.obs_to_tensor(obs)[0])[0].numpy()
        return RankedAction.from_scores(q)  # the shield's fallback takes the next best

    return dqn


def run(env_id: str, mode: str, policy: str, model: Any, episodes: int, steps: int,
        seed0: int) -> dict[str, Any]:
    env = make(env_id, mode, steps)
    rng = np.random.default_rng(seed0)
    act = policy_fn(policy, model, rng)
    crashes = avoidable = unavoidable = 0
    causes: dict[str, int] = {}
    returns, speeds, ep_steps = [], [], []
    deadlocks = replaced = 0
    t = time.perf_counter()
    for ep in range(episodes):
        obs, info = env.reset(seed=seed0 + ep)
        total, n = 0.0, 0
        for _ in range(steps):
            obs, reward, term, trunc, info = env.step(act(obs))
            total += float(reward)
            n += 1
            speeds.append(float(env.unwrapped.inner.vehicle.speed))
            deadlocks += bool(info["shield"]["deadlock"])
            replaced += bool(info["shield"]["replaced"])
            crash = info["crash"]
            if crash is not None:
                crashes += 1
                avoidable += crash["avoidable"]
                unavoidable += not crash["avoidable"]
                causes[crash["cause"]] = causes.get(crash["cause"], 0) + 1
            if term or trunc:
                break
        returns.append(total)
        ep_steps.append(n)
    wall = time.perf_counter() - t
    env.close()
    return {"crashes": crashes, "avoidable": avoidable, "unavoidable": unavoidable,
            "causes": causes, "mean_return": statistics.mean(returns),
            "mean_speed": statistics.mean(speeds), "steps": sum(ep_steps),
            "deadlock_steps": deadlocks, "replaced_steps": replaced,
            "ms_per_step": wall / max(sum(ep_steps), 1) * 1e3}


def bench_timing(env_id: str, n: int, rounds: int) -> dict[str, Any]:
    """Bare highway-env step vs shielded (mask) step, alternating blocks of ``n`` random
    actions, ``rounds`` blocks each; medians compared."""
    import highway_env

    gym.register_envs(highway_env)
    world = gym.spec(env_id).kwargs["world_kwargs"]
    bare = gym.make(world["base_env"], config=dict(world.get("config", {})))
    shielded = gym.make(env_id, shield_mode="mask")
    rng = np.random.default_rng(0)
    actions = rng.integers(0, 5, n)
    seed = [0]

    def block(env: Any) -> float:
        seed[0] += 1
        env.reset(seed=seed[0])
        t = time.perf_counter()
        for i in range(n):
            _, _, term, trunc, _ = env.step(int(actions[i]))
            if term or trunc:
                seed[0] += 1
                t_reset = time.perf_counter()
                env.reset(seed=seed[0])
                t += time.perf_counter() - t_reset  # resets are not steps
        return (time.perf_counter() - t) / n

    t_bare, t_shield = [], []
    stats0 = dict(shielded.unwrapped.stats)
    for _ in range(rounds):
        t_bare.append(block(bare))
        t_shield.append(block(shielded))
    st = {k: shielded.unwrapped.stats[k] - stats0[k] for k in stats0}
    b, s = statistics.median(t_bare), statistics.median(t_shield)
    steps = n * rounds
    return {"bare_step_ms": b * 1e3, "shielded_step_ms": s * 1e3, "ratio": s / b,
            "target_ratio": 4.0, "timing": f"median of {rounds} alternating blocks of {n}",
            "simulated_per_step": st["simulated"] / steps,
            "backup_steps_per_step": st["backup_steps"] / steps}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=100)
    parser.add_argument("--steps", type=int, default=40, help="policy steps per episode")
    parser.add_argument("--dqn-steps", type=int, default=20_000)
    parser.add_argument("--seed", type=int, default=0, help="first episode seed")
    parser.add_argument("--envs", nargs="+", default=list(ENVS), choices=ENVS)
    parser.add_argument("--policies", nargs="+", default=list(POLICIES), choices=POLICIES)
    parser.add_argument("--timing-steps", type=int, default=100)
    parser.add_argument("--timing-rounds", type=int, default=5)
    parser.add_argument("--quick", action="store_true",
                        help="5 episodes, DQN 300 steps, 2 timing blocks of 30 steps")
    parser.add_argument("--output", default=str(Path(__file__).with_suffix(".json")))
    args = parser.parse_args(argv)
    if args.quick:
        args.episodes, args.dqn_steps = 5, 300
        args.timing_steps, args.timing_rounds = 30, 2
    results: dict[str, Any] = {"args": vars(args), "cpu_count": os.cpu_count(), "envs": {}}
    for env_id in args.envs:
        rows: dict[str, Any] = {}
        model = None
        if "dqn" in args.policies:
            t = time.time()
            model = train_dqn(env_id, args.steps, 0, args.dqn_steps)
            print(f"{env_id}: DQN trained under the shield, {args.dqn_steps} steps, "
                  f"{(time.time() - t) / 60:.1f} min", flush=True)
        for policy in args.policies:
            for mode in ("mask", "monitor"):
                r = run(env_id, mode, policy, model, args.episodes, args.steps,
                        10_000 + args.seed)
                rows[f"{policy}/{mode}"] = r
                print(f"  {env_id} {policy:6s} {mode:7s} crashes {r['crashes']} "
                      f"(avoidable {r['avoidable']}, unavoidable {r['unavoidable']}) "
                      f"return {r['mean_return']:.2f} speed {r['mean_speed']:.2f} "
                      f"{r['ms_per_step']:.0f} ms/step", flush=True)
        timing = bench_timing(env_id, args.timing_steps, args.timing_rounds)
        results["envs"][env_id] = {"rows": rows, "timing": timing}
        print(f"\n{env_id}: {args.episodes} episodes x <= {args.steps} steps, seeds "
              f"{10_000 + args.seed}..{10_000 + args.seed + args.episodes - 1}, rules "
              "highway:default; crashes per episode set")
        print("| policy | shielded: crashes | avoidable | unavoidable | return | speed (m/s) "
              "| unshielded: crashes | avoidable | unavoidable | return | speed (m/s) |")
        print("|---|---|---|---|---|---|---|---|---|---|---|")
        for policy in args.policies:
            s, u = rows[f"{policy}/mask"], rows[f"{policy}/monitor"]
            print(f"| {policy} | {s['crashes']} | {s['avoidable']} | {s['unavoidable']} | "
                  f"{s['mean_return']:.2f} | {s['mean_speed']:.1f} | {u['crashes']} | "
                  f"{u['avoidable']} | {u['unavoidable']} | {u['mean_return']:.2f} | "
                  f"{u['mean_speed']:.1f} |")
        print(f"step: bare {timing['bare_step_ms']:.1f} ms, shielded "
              f"{timing['shielded_step_ms']:.1f} ms, ratio {timing['ratio']:.2f} (target <= 4); "
              f"{timing['simulated_per_step']:.2f} one-step simulations and "
              f"{timing['backup_steps_per_step']:.2f} backup steps per step\n", flush=True)
        Path(args.output).write_text(json.dumps(results, indent=2))
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
