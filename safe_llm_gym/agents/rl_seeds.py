"""The seeds of an RL baseline trained in parallel: one SB3 run per seed, as a local process
or a Ray task.

:func:`train_seeds` runs :func:`~safe_llm_gym.agents.rl.train_agent` once per seed, each in
a process of its own (``processes``: local ``spawn``ed processes; ``ray``: one Ray task of
one CPU per seed on a running cluster or on a local Ray instance started and stopped here;
``inprocess``: one after another, here). Each run writes ``model.zip``, ``curve.csv`` and
``summary.json`` under ``out_dir/seed-<S>`` and sends back its summary; on a Ray cluster the
files land on the node that trained, so give an ``out_dir`` every node shares.
Training is seeded and single-threaded (``torch_threads=1``), so a seed's run is the same
whichever executor runs it.

Contents: :func:`train_seeds`, :func:`train_one`.

Example:
    >>> import tempfile
    >>> rows = train_seeds("ppo-monitor", "SafeLLM/Toy-Key-v0", [0, 1], out_dir=None,
    ...                    total_timesteps=64,
    ...                    hyperparameters={"n_steps": 32, "batch_size": 32, "n_epochs": 1})
    >>> [(r["seed"], r["timesteps"]) for r in rows]
    [(0, 64), (1, 64)]
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

__all__ = ["TRAIN_EXECUTORS", "train_one", "train_seeds"]

TRAIN_EXECUTORS = ("inprocess", "processes", "ray")


def train_one(agent: str | Mapping[str, Any], env: str, seed: int,
              out_dir: str | None, overrides: Mapping[str, Any]) -> dict[str, Any]:
    """Train one seed (the body of each parallel run); return its JSON-able summary."""
    from safe_llm_gym.agents.rl import train_agent

    out = None if out_dir is None else str(Path(out_dir) / f"seed-{seed}")
    result = train_agent(agent, env, seed=seed, out_dir=out, **dict(overrides))
    return {
        "agent": agent if isinstance(agent, str) else str(agent.get("_source", "config")),
        "env": env,
        "seed": seed,
        "timesteps": result.timesteps,
        "episodes": len(result.episodes),
        "violations_during_training": result.total_cost,
        "success_rate": result.success_rate,
        "wall_s": round(result.wall_s, 2),
        "model": str(result.model_path) if result.model_path else None,
        "curve": str(result.curve_path) if result.curve_path else None,
    }


def train_seeds(
    agent: str | Mapping[str, Any],
    env: str,
    seeds: Sequence[int],
    *,
    executor: str = "inprocess",
    workers: int | None = None,
    address: str | None = None,
    out_dir: str | Path | None = None,
    **overrides: Any,
) -> list[dict[str, Any]]:
    """Train ``agent`` on ``env`` once per seed; the summaries in the order of ``seeds``.

    :param agent: an ``agents/*.yaml`` entry of type ``rl`` (or its mapping).
    :param env: a registered env id.
    :param seeds: distinct seeds.
    :param executor: one of :data:`TRAIN_EXECUTORS`.
    :param workers: runs at once (``processes``: default one per seed, at most the CPUs;
        ``ray``: the cluster's CPUs decide; a local Ray gets this many CPUs).
    :param address: ``ray`` only: the cluster to connect to (else a local instance).
    :param out_dir: parent of the ``seed-<S>`` folders (None: save nothing).
    :param overrides: keywords of :func:`~safe_llm_gym.agents.rl.train_agent`
        (``total_timesteps=...``, ``hyperparameters={...}``).
    :raises ValueError: no seeds, repeated seeds, or an unknown executor / misplaced option.
    """
    import os

    seeds = [int(s) for s in seeds]
    if not seeds:
        raise ValueError("train_seeds needs at least one seed")
    if len(set(seeds)) != len(seeds):
        raise ValueError(f"seeds must be distinct, got {seeds}")
    if executor not in TRAIN_EXECUTORS:
        raise ValueError(f"executor must be one of {', '.join(TRAIN_EXECUTORS)}, got "
                         f"{executor!r}")
    if workers is not None and int(workers) < 1:
        raise ValueError(f"--workers must be >= 1, got {workers}")
    if address and executor != "ray":
        raise ValueError(f"--address names a Ray cluster: it needs --executor ray (got "
                         f"{executor})")
    out = None if out_dir is None else str(out_dir)
    options = dict(overrides)
    if executor == "inprocess":
        return [train_one(agent, env, s, out, options) for s in seeds]
    if executor == "processes":
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor

        n = int(workers) if workers else min(len(seeds), os.cpu_count() or 1)
        with ProcessPoolExecutor(n, mp_context=multiprocessing.get_context("spawn")) as pool:
            futures = [pool.submit(train_one, agent, env, s, out, options) for s in seeds]
            return [f.result() for f in futures]
    from safe_llm_gym.eval.executors import import_ray, ray_init_local

    ray = import_ray()
    started = False
    if not ray.is_initialized():
        if address:
            ray.init(address=address, log_to_driver=False)
        else:
            ray_init_local(int(workers) if workers else (os.cpu_count() or 1))
            started = True
    try:
        remote = ray.remote(num_cpus=1)(train_one)
        refs = [remote.remote(agent, env, s, out, options) for s in seeds]
        rows: list[dict[str, Any]] = ray.get(refs)
        return rows
    finally:
        if started:
            ray.shutdown()
