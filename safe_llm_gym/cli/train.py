"""The ``safe-llm-gym train`` and ``safe-llm-gym aps`` commands.

* ``train AGENT ENV [--steps N] [--seed S | --seeds S ...]`` -- an ``agents/*.yaml`` RL entry
  (PPO, DQN, MaskablePPO; :mod:`safe_llm_gym.agents.rl`) on a registered env, shielded or not,
  with the violations counted during training; several seeds in parallel with
  ``--executor processes|ray``.
* ``aps ENV [--grep REGEX] [--kind KIND] [--json]`` -- the atomic propositions a rule over
  ``ENV`` may name (:func:`env_vocabulary`).

Example:
    >>> from safe_llm_gym.cli import build_parser
    >>> args = build_parser().parse_args(["aps", "SafeLLM/Rescue-v0", "--kind", "event"])
    >>> args.func.__name__, args.kind
    ('cmd_aps', 'event')
"""

from __future__ import annotations

import argparse
from typing import Any

from safe_llm_gym.cli.usage import UsageError, command, error_text

__all__ = ["add_train_commands", "cmd_aps", "cmd_train", "env_vocabulary"]

_TRAIN_ERRORS = (ValueError, KeyError, FileNotFoundError)
"""What a bad agent name, env id or config raises while training starts."""


@command
def cmd_train(args: argparse.Namespace) -> int:
    """``safe-llm-gym train``: an ``agents/*.yaml`` RL entry on a registered env (one seed, or
    ``--seeds`` in parallel with ``--executor processes|ray``)."""
    import json

    overrides: dict[str, object] = {}
    if args.steps is not None:
        overrides["total_timesteps"] = args.steps
    result = _train_one(args, overrides) if args.seeds is None else _train_seeds(args, overrides)
    print(json.dumps(result, indent=2))
    return 0


def _train_one(args: argparse.Namespace, overrides: dict[str, object]) -> dict[str, object]:
    """Train one seed; the summary printed."""
    from safe_llm_gym.agents.rl import train_agent

    if args.executor not in (None, "inprocess") or args.workers or args.address:
        raise UsageError("--executor, --workers and --address train several seeds at "
                         "once: give them with --seeds S [S ...]")
    if args.out is not None:
        overrides["out_dir"] = args.out
    try:
        result = train_agent(args.agent, args.env,
                             seed=0 if args.seed is None else args.seed, **overrides)
    except _TRAIN_ERRORS as exc:
        raise UsageError(error_text(exc)) from exc
    return {
        "agent": args.agent,
        "env": args.env,
        "timesteps": result.timesteps,
        "episodes": len(result.episodes),
        "violations_during_training": result.total_cost,
        "wall_s": round(result.wall_s, 2),
        "model": str(result.model_path) if result.model_path else None,
        "curve": str(result.curve_path) if result.curve_path else None,
    }


def _train_seeds(args: argparse.Namespace, overrides: dict[str, object]) -> list[Any]:
    """Train every seed of ``--seeds`` (in parallel with ``--executor``); one row each."""
    from safe_llm_gym.agents.rl_seeds import train_seeds
    from safe_llm_gym.eval.errors import ExecutorUnavailable

    if args.seed is not None:
        raise UsageError("give --seed or --seeds, not both")
    try:
        rows: list[Any] = train_seeds(
            args.agent, args.env, args.seeds, executor=args.executor or "inprocess",
            workers=args.workers, address=args.address, out_dir=args.out, **overrides)
    except (*_TRAIN_ERRORS, ExecutorUnavailable) as exc:
        raise UsageError(error_text(exc)) from exc
    return rows


def env_vocabulary(env_id: str) -> dict[str, list[str]]:
    """The AP vocabulary of a registered env: event APs, state APs, obstacle-capable APs.

    Event APs are those some action's ``action_label`` names; the others are state APs.
    """
    import gymnasium as gym

    import safe_llm_gym.envs  # noqa: F401  (registers the catalog)

    try:
        env = gym.make(env_id, shield_mode="off")
    except gym.error.Error as exc:
        known = sorted(k for k in gym.registry if k.startswith("SafeLLM/"))
        raise UsageError(f"{exc}; registered SafeLLM ids: {', '.join(known)}") from exc
    from safe_llm_gym.shield.protocol import ShieldContractError, check_shieldable

    events: set[str] = set()
    try:
        contract = check_shieldable(env)  # the shield's own check, once
        n = getattr(env.action_space, "n", None)
        if contract.action_label and n is not None:
            for action in range(int(n)):
                events |= set(env.unwrapped.action_label(action))
    except ShieldContractError as exc:
        raise UsageError(f"{env_id} cannot be shielded: {exc}") from exc
    finally:
        env.close()
    props = contract.propositions
    return {
        "event": sorted(p for p in props if p in events),
        "state": sorted(p for p in props if p not in events),
        "obstacle": sorted(contract.obstacle_propositions),
    }


@command
def cmd_aps(args: argparse.Namespace) -> int:
    """``safe-llm-gym aps ENV``: the atomic propositions rules over ``ENV`` may use."""
    import json
    import re

    vocab = env_vocabulary(args.env)
    total = {kind: len(names) for kind, names in vocab.items()}
    if args.grep:
        try:
            pattern = re.compile(args.grep, re.IGNORECASE)
        except re.error as exc:
            raise UsageError(f"--grep {args.grep!r} is not a regular expression: {exc}") from exc
        vocab = {k: [n for n in names if pattern.search(n)] for k, names in vocab.items()}
    kinds = [args.kind] if args.kind else ["event", "state", "obstacle"]
    vocab = {k: vocab[k] for k in kinds}
    if args.json:
        print(json.dumps(vocab, indent=2))
        return 0
    titles = {
        "event": "event APs (the action executed at the step)",
        "state": "state APs (facts after the step)",
        "obstacle": "obstacle-capable APs (FindObstacle may report them)",
    }
    for kind in kinds:
        shown = len(vocab[kind])
        count = f"{shown} of {total[kind]}" if shown != total[kind] else f"{shown}"
        print(f"{titles[kind]}: {count}")
        for name in vocab[kind]:
            print(f"  {name}")
    return 0


def add_train_commands(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """``train``: SB3 / sb3-contrib baselines, shielded or not (:mod:`safe_llm_gym.agents.rl`)."""
    p = subparsers.add_parser(
        "train",
        help="train an RL baseline (agents/rl.yaml) on a registered env, counting violations",
        description="Train a PPO, DQN or MaskablePPO entry of agents/*.yaml on a registered "
        "env, shielded (mask/replace) or not (monitor); print the violations counted during "
        "training; save model.zip, curve.csv and summary.json under --out.",
    )
    p.add_argument("agent", help="an agents/*.yaml entry of type rl, e.g. maskable-ppo-mask")
    p.add_argument("env", help="a registered env id, e.g. SafeLLM/Household-Salmon-v0")
    p.add_argument("--steps", type=int, help="total env steps (default: the YAML's)")
    p.add_argument("--seed", type=int, help="seed of the algorithm and env (default: 0)")
    p.add_argument("--seeds", type=int, nargs="+", metavar="S",
                   help="train once per seed (under --out/seed-S); with --executor processes "
                        "or ray the seeds train in parallel")
    p.add_argument("--executor", choices=["inprocess", "processes", "ray"],
                   help="where the --seeds runs go: one after another here (default), local "
                        "processes, or Ray tasks (--address ADDR, or a local Ray instance)")
    p.add_argument("--workers", type=int, metavar="N",
                   help="runs at once (processes; a local Ray instance's CPUs)")
    p.add_argument("--address", metavar="ADDR",
                   help="with --executor ray: the cluster (auto, HOST:6379, ray://HOST:10001)")
    p.add_argument("--out", help="folder for model.zip, curve.csv, summary.json")
    p.set_defaults(func=cmd_train)

    p = subparsers.add_parser(
        "aps",
        help="list the atomic propositions of a registered env (the vocabulary of its rules)",
        description="List the event APs, state APs and obstacle-capable APs of a registered "
        "env: every AP a rule over that env may name.",
    )
    p.add_argument("env", help="a registered env id, e.g. SafeLLM/Household-Salmon-v0")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument("-g", "--grep", metavar="REGEX",
                   help="only the APs matching REGEX (case-insensitive), e.g. salmon")
    p.add_argument("-k", "--kind", choices=["event", "state", "obstacle"],
                   help="only one kind of AP")
    p.set_defaults(func=cmd_aps)
