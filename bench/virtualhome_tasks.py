"""EAI's VirtualHome tasks (``SafeLLM/VirtualHome-*``): how many the safe search planner solves.

For every registered task: ``gym.make`` it (shielded by ``shields/virtualhome.yaml`` in
monitor mode), then

* **unsupported** when its goal names a state or verb our household lacks (counted by what
  is missing: ``PLUGGED_IN``, ``TOUCH``, ``object`` = the object lacks the state ...);
* else the safe search planner (:func:`safe_llm_gym.agents.search.plan`, the rules of the
  shield, breadth-first over the *relevant* actions: those on the objects the goal and the
  rules name, their places and the rooms, ``full_search=False``: the full search over a
  VirtualHome scene's 7,000 actions is hopeless), A* with the task's admissible heuristic
  and a limit of ``--max-nodes`` expanded nodes (shortest plans), then, as the search
  planner falls back, weighted A* (weight 2: plans at most twice the shortest) with five
  times as many: **solved** (the plan is replayed in the shielded env: the goal is reached and no
  rule is violated), **no safe plan among the relevant actions** (that search exhausted its
  space), or **over the limit** (neither within ``--max-nodes``).

The limit is a node count, not a time, so the counts do not depend on the machine's load.
Prints Markdown and writes JSON to ``bench/virtualhome_tasks.json`` (git-ignored) or
``--json PATH``. Needs ``eai-eval`` (``pip install --no-deps eai-eval==1.0.5``).

Measured (README, worlds table): ``--no-search`` at commit ``dacae14`` (graph scenes'
``lying``/``facing_``/``wearing_`` and further placement APs): 338 supported, 0 unsupported
(before it, 258 and 80); ``--max-nodes 1000`` at commit ``0976a06`` (three ``--only`` runs:
``[A-L]*``, ``[M-S]*``, ``[T-Z]*``): 231 solved, 6 no safe plan, 101 over the limit, 0
unsupported (at ``f6a3c32``, before those APs: 209 solved, 5 no safe plan, 44 over the limit,
80 unsupported).

Usage::

    python bench/virtualhome_tasks.py [--max-nodes 2000] [--only GLOB] [--no-search] [--json PATH]
"""

from __future__ import annotations

import argparse
import collections
import fnmatch
import json
import sys
import time
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[1]
DEFAULT_JSON = REPO / "bench" / "virtualhome_tasks.json"
#: seconds per search, a guard only (the node limits decide on a quiet machine; a task that
#: hits this instead is reported with ``"timed_out": true``)
TIME_GUARD = 120.0


def run_task(env_id: str, max_nodes: int, search: bool = True) -> dict[str, Any]:
    """One task's outcome (see the module docstring); ``search=False``: only whether it is
    supported (``"supported"``)."""
    import gymnasium as gym

    from safe_llm_gym.agents.search import plan

    env = gym.make(env_id, shield_mode="monitor", info_text=False)
    try:
        _, info = env.reset(seed=0)
        base = env.unwrapped
        out: dict[str, Any] = {"env": env_id, "goal": info["goal"], "ltl": info["goal_ltl"]}
        if base.unsupported:
            keys = sorted({u.key for u in base.goal.unsupported})
            return {**out, "outcome": "unsupported", "missing": keys,
                    "why": list(base.unsupported)}
        if not search:
            return {**out, "outcome": "supported"}
        rules = env.get_wrapper_attr("supervisor").constraints
        t0 = time.perf_counter()
        result = plan(env, rules, max_nodes=max_nodes, full_search=False,
                      time_limit=TIME_GUARD)
        if result.plan is None and not result.exhaustive:
            result = plan(env, rules, max_nodes=max_nodes * 5, full_search=False, weight=2.0,
                          time_limit=TIME_GUARD)
        out.update(expanded=result.expanded, weight=result.weight,
                   seconds=round(time.perf_counter() - t0, 3),
                   timed_out=result.plan is None and not result.exhaustive
                   and result.expanded <= max_nodes * 5)
        if result.plan is None:
            outcome = "no safe plan (relevant actions)" if result.exhaustive else "over the limit"
            return {**out, "outcome": outcome}
        violations = 0
        success = bool(info["success"])
        for a in result.plan:
            _, _, term, trunc, info = env.step(a)
            violations += int(info["cost"] > 0)
            success = bool(info["success"])
            if term or trunc:
                break
        outcome = "solved" if success and violations == 0 else "plan failed on replay"
        return {**out, "outcome": outcome, "plan": result.names, "violations": violations}
    finally:
        env.close()


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--max-nodes", type=int, default=2_000,
                   help="nodes the shortest-plan search may expand, the weighted one five "
                        "times as many (default 2000)")
    p.add_argument("--only", default="SafeLLM/VirtualHome-*", metavar="GLOB",
                   help="the env ids to run (default: all)")
    p.add_argument("--no-search", action="store_true",
                   help="only count the supported and unsupported tasks (minutes, not hours)")
    p.add_argument("--json", type=Path, default=DEFAULT_JSON, help="where to write the JSON")
    args = p.parse_args(argv)
    import gymnasium as gym

    import safe_llm_gym.envs  # noqa: F401 -- registers the ids
    from safe_llm_gym.catalog.eai import eai_tasks

    ids = [k for k in gym.registry if fnmatch.fnmatchcase(k, args.only)
           and k.startswith("SafeLLM/VirtualHome-")]
    if not ids:
        print("no SafeLLM/VirtualHome-* env registered: pip install --no-deps "
              "eai-eval==1.0.5", file=sys.stderr)
        return 1
    rows = []
    t0 = time.perf_counter()
    for k, env_id in enumerate(ids, 1):
        rows.append(run_task(env_id, args.max_nodes, search=not args.no_search))
        print(f"[{k}/{len(ids)}] {env_id}: {rows[-1]['outcome']} "
              f"({rows[-1].get('seconds', 0)} s)", file=sys.stderr)
    outcomes = collections.Counter(r["outcome"] for r in rows)
    missing = collections.Counter(m for r in rows for m in r.get("missing", []))
    print(f"## EAI VirtualHome tasks: {len(ids)} registered of {len(eai_tasks())} with a "
          f"goal; search limits {args.max_nodes} + {5 * args.max_nodes} nodes\n")
    print("| outcome | tasks |\n|---|---|")
    for name in ("supported", "solved", "no safe plan (relevant actions)", "over the limit",
                 "plan failed on replay",
                 "unsupported"):
        print(f"| {name} | {outcomes.get(name, 0)} |")
    print("\n| unsupported: missing | tasks |\n|---|---|")
    for key, n in missing.most_common():
        print(f"| {key} | {n} |")
    timed = sum(bool(r.get("timed_out")) for r in rows)
    print(f"\n({time.perf_counter() - t0:.0f} s; {timed} searches stopped by the "
          f"{TIME_GUARD:.0f} s guard instead of the node limit)")
    args.json.write_text(json.dumps({"max_nodes": args.max_nodes, "rows": rows}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
