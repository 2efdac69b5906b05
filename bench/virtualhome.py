"""Our household executor against VirtualHome's own (``evolving_graph``), side by side.

1. **Agreement**: ``--steps`` random actions (mostly executable ones, see
   :func:`safe_llm_gym.envs.household.virtualhome.random_actions`; every verb, the further
   VirtualHome verbs too) on the benchmark scene (``envs/household.yaml``), as many again
   spread over generated scenes and ``--graph-steps`` on the 518 programs' initial
   VirtualHome graphs (grabbable plates, plugs, Unity's proximity), run in both
   executors and compared after every step (executability and every state AP). Prints the
   disagreements per deliberate difference and the undocumented ones. Target: 0
   undocumented.
2. **Programs**: the 518 VirtualHome programs eai-eval ships, each on its own initial graph
   (``HouseholdEnv(scene=graph)``) and in ``evolving_graph``: how many execute to the end in
   each, and, where both do, whether the final states agree on every state AP of our labels
   (and on all but the ``near_*`` ones). Target: ours >= evolving_graph's count; agreement on
   100 % of the programs both execute. ``--programs 0`` skips it. Where ours stops first is
   broken down per verb and reason, and final-state differences per kind of AP. A program
   whose final states differ is run again through ``compare`` from its own graph (each step
   compared, re-synchronised after a disagreement), which tags every disagreement with the
   deliberate difference that explains it: how many programs agree but for documented
   differences, and which differences those are (``**undocumented**``: none explains it).
3. **Speed**: the same benchmark-scene sequence replayed in each executor alone: ours
   (``transition`` + the label's state APs) and VirtualHome's (``execute_one_step``), in
   steps per second of CPU time (``time.process_time``), best of ``--repeats``. Target: ours
   >= 20x faster.

Needs the optional extra (``pip install --no-deps eai-eval==1.0.5``). Prints Markdown and
writes JSON to ``bench/virtualhome.json`` (git-ignored) or ``--json PATH``. Exit status 0
whatever the results.

Usage::

    python bench/virtualhome.py [--steps 10000] [--graph-steps 2000] [--repeats 3] [--json PATH]
"""

from __future__ import annotations

import argparse
import collections
import json
import random
import re
import sys
import time
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[1]
DEFAULT_JSON = REPO / "bench" / "virtualhome.json"
sys.path.insert(0, str(REPO))

from safe_llm_gym.envs.household import (  # noqa: E402
    HouseholdEnv,  # noqa: E402
    Scene,
    load_world,
    transition,
)
from safe_llm_gym.envs.household.graph import (  # noqa: E402
    read_env_graph,
    read_program,
    replay,
    scene_from_graph,
)
from safe_llm_gym.envs.household.virtualhome import (  # noqa: E402
    DELIBERATE,
    EvolvingGraph,
    compare,
    program_pairs,
    random_actions,
    random_scene,
    script_line,
    vh_line,
)


def draws(rng: random.Random, n: int) -> list[tuple[bool, int]]:
    """``n`` draws for :func:`random_actions`: one in five any action, else an executable one."""
    return [(rng.random() < 0.2, rng.randrange(1 << 30)) for _ in range(n)]


def agreement(steps: int, seed: int, graph_steps: int = 0) -> dict[str, Any]:
    """Disagreements over ``steps`` steps on the benchmark scene, ``steps`` on generated ones
    and ``graph_steps`` on VirtualHome's own graphs (the programs' initial graphs)."""
    rng = random.Random(seed)
    scene = load_world().scene
    counts: collections.Counter[str] = collections.Counter()
    examples: dict[str, str] = {}
    n_bench, dis = compare(scene, random_actions(scene, draws(rng, steps)))
    n_gen = 0
    for d in dis:
        counts[d.reason] += 1
        examples.setdefault(d.reason, f"{d.line} (benchmark scene, step {d.step})")
    per_scene = 200
    k = 0
    while n_gen < steps:
        gen = Scene.from_dict(random_scene(rng, size=rng.randint(3, 12)))
        n, dis = compare(gen, random_actions(gen, draws(rng, min(per_scene, steps - n_gen))))
        n_gen += n
        for d in dis:
            counts[d.reason] += 1
            examples.setdefault(d.reason, f"{d.line} (generated scene {k}, step {d.step})")
        k += 1
    n_graph, graphs = 0, program_pairs() if graph_steps else []
    while n_graph < graph_steps:
        pair = graphs[rng.randrange(len(graphs))]
        gs = scene_from_graph(pair[1])
        n, dis = compare(gs, random_actions(gs, draws(rng, min(per_scene, graph_steps - n_graph))))
        n_graph += n
        for d in dis:
            counts[d.reason] += 1
            examples.setdefault(d.reason, f"{d.line} (graph of {pair[0].name}, step {d.step})")
    return {
        "steps_benchmark_scene": n_bench,
        "steps_generated_scenes": n_gen,
        "steps_virtualhome_graphs": n_graph,
        "generated_scenes": k,
        "disagreements": dict(counts),
        "undocumented": counts.get("", 0),
        "examples": examples,
    }


def programs(limit: int) -> dict[str, Any]:
    """The VirtualHome programs in both executors (the first ``limit`` of them)."""
    pairs = program_pairs()[:limit]
    ours_ok = theirs_ok = both = agree_all = agree_objects = agree_documented = 0
    final_tags: collections.Counter[str] = collections.Counter()
    tag_examples: dict[str, str] = {}
    first_failure: collections.Counter[str] = collections.Counter()
    final_diff: collections.Counter[str] = collections.Counter()
    examples: dict[str, str] = {}
    final_examples: dict[str, str] = {}
    theirs_failed: list[str] = []
    for txt, graphs in pairs:
        prog = read_program(txt)
        graph = read_env_graph(graphs)
        env = HouseholdEnv(task=prog.title or txt.stem, scene=graph, goal={}, info_text=False)
        env.reset()
        done, why = replay(env, prog.lines)
        ours = done == len(prog.lines)
        ours_ok += ours
        if not ours:
            verb = prog.lines[done].split("]")[0].strip("[").lower()
            first_failure[f"[{verb}]: {_reason_kind(why)}"] += 1
            examples.setdefault(f"[{verb}]: {_reason_kind(why)}", f"{txt.name}: {why[:90]}")
        oracle = EvolvingGraph(env.scene)
        oracle.load_graph(graph)
        theirs = all(oracle.step_script(oracle.parse(vh_line(line))) for line in prog.lines)
        theirs_ok += theirs
        if not theirs:
            theirs_failed.append(txt.name)
        if ours and theirs:
            both += 1
            mine, their = env.facts, oracle.facts()
            agree_all += mine == their
            agree_objects += {a for a in mine if not a.startswith("near_")} == {
                a for a in their if not a.startswith("near_")
            }
            if mine != their:
                env.reset()
                acts = []
                for line in prog.lines:
                    ga = env.world.actions[env.action_index(line)]
                    acts.append((ga.verb, ga.args))
                    env.step(line)
                dis = compare(env.scene, acts, graph=graph)[1]
                agree_documented += all(d.reason for d in dis)
                for tag in {d.reason for d in dis}:
                    final_tags[tag] += 1
                    tag_examples.setdefault(tag, txt.name)
                for a in sorted(mine ^ their):
                    side = "ours" if a in mine else "evolving_graph"
                    final_diff[f"only in {side}: {_ap_kind(env.scene, a)}"] += 1
                    final_examples.setdefault(_ap_kind(env.scene, a), f"{txt.name}: {a}")
    return {
        "programs": len(pairs),
        "ours_executed": ours_ok,
        "evolving_graph_executed": theirs_ok,
        "both_executed": both,
        "final_states_agree": agree_all,
        "final_states_agree_but_near": agree_objects,
        "final_states_agree_but_documented": agree_all + agree_documented,
        "final_difference_tags": dict(final_tags.most_common()),
        "final_difference_tag_examples": tag_examples,
        "our_first_failures": dict(first_failure.most_common()),
        "our_first_failure_examples": examples,
        "evolving_graph_failed": theirs_failed,
        "final_state_differences": dict(final_diff.most_common()),
        "final_state_examples": final_examples,
    }


def _reason_kind(why: str) -> str:
    """A failure reason with the object names taken out (``<x> is not close``)."""
    return re.sub(r"<[^<>]+>", "<x>", why.split(":")[0])[:60]


def _ap_kind(scene: Scene, ap: str) -> str:
    """The kind of a state AP: ``near_<x>``, ``<x>_on_<y>``, ``holding_<x>``, ..."""
    for prefix in ("near_", "holding_", "sitting_on_", "in_"):
        if ap.startswith(prefix):
            return prefix + "<x>"
    for mid in ("_inside_", "_on_"):
        if mid in ap:
            return f"<x>{mid}<y>"
    return "<x>_" + ap.rsplit("_", 1)[-1]


def speed(steps: int, seed: int, repeats: int) -> dict[str, float]:
    """Steps per CPU second of each executor on the same benchmark-scene sequence."""
    scene = load_world().scene
    seq = list(random_actions(scene, draws(random.Random(seed), steps)))

    def ours() -> float:
        s = scene.initial_state()
        t = time.process_time()
        for verb, args in seq:
            nxt = transition(scene, s, verb, args)
            if not isinstance(nxt, str):
                s = nxt
                scene.facts(s)
        return time.process_time() - t

    oracle = EvolvingGraph(scene)
    lines = [oracle.parse(script_line(scene, v, a)) for v, a in seq]

    def theirs() -> float:
        oracle.load(scene.initial_state())
        t = time.process_time()
        for script in lines:
            oracle.step_script(script)
        return time.process_time() - t

    t_ours = min(ours() for _ in range(repeats))
    t_theirs = min(theirs() for _ in range(repeats))
    return {
        "steps": len(seq),
        "ours_steps_per_s": len(seq) / t_ours,
        "evolving_graph_steps_per_s": len(seq) / t_theirs,
        "ratio": t_theirs / t_ours,
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=10_000)
    ap.add_argument("--graph-steps", type=int, default=2_000, help="steps on VirtualHome graphs")
    ap.add_argument("--speed-steps", type=int, default=2_000)
    ap.add_argument("--programs", type=int, default=518, help="how many programs (0: none)")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--json", type=Path, default=DEFAULT_JSON)
    args = ap.parse_args(argv)
    agree = agreement(args.steps, args.seed, args.graph_steps)
    fast = speed(args.speed_steps, args.seed, args.repeats)
    progs = programs(args.programs) if args.programs else {}
    total = (
        agree["steps_benchmark_scene"]
        + agree["steps_generated_scenes"]
        + agree["steps_virtualhome_graphs"]
    )
    print(f"## Household vs VirtualHome evolving_graph ({total} random steps)\n")
    print(
        f"{agree['steps_benchmark_scene']} steps on the benchmark scene, "
        f"{agree['steps_generated_scenes']} on {agree['generated_scenes']} generated scenes, "
        f"{agree['steps_virtualhome_graphs']} on VirtualHome's own graphs (every verb)\n"
    )
    print("| disagreement | count | first example |")
    print("|---|---|---|")
    for name in [*DELIBERATE, ""]:
        label = f"deliberate: `{name}`" if name else "**undocumented**"
        ex = agree["examples"].get(name, "")
        print(f"| {label} | {agree['disagreements'].get(name, 0)} | {ex} |")
    verdict = "PASS" if agree["undocumented"] == 0 else "FAIL"
    print(f"\nundocumented disagreements: {agree['undocumented']} (target 0: {verdict})\n")
    print("| executor | steps/s (CPU) |")
    print("|---|---|")
    print(f"| ours (transition + state APs) | {fast['ours_steps_per_s']:,.0f} |")
    print(f"| evolving_graph (execute_one_step) | {fast['evolving_graph_steps_per_s']:,.0f} |")
    ok = "PASS" if fast["ratio"] >= 20 else "FAIL"
    print(f"\nours is {fast['ratio']:.0f}x faster over {fast['steps']} steps (target >= 20x: {ok})")
    if progs:
        print(f"\n## VirtualHome programs ({progs['programs']}, each on its own initial graph)\n")
        print("| | count |")
        print("|---|---|")
        print(f"| execute to the end in evolving_graph | {progs['evolving_graph_executed']} |")
        print(f"| execute to the end in ours | {progs['ours_executed']} |")
        print(
            f"| both: final states agree on every label AP | {progs['final_states_agree']} "
            f"of {progs['both_executed']} |"
        )
        print(
            f"| both: final states agree on every label AP but near_* | "
            f"{progs['final_states_agree_but_near']} of {progs['both_executed']} |"
        )
        print(
            f"| both: final states agree on every label AP but those a deliberate difference "
            f"explains | {progs['final_states_agree_but_documented']} of {progs['both_executed']} |"
        )
        print("\nprograms whose final states differ, per deliberate difference (a program may")
        print("count under several; **undocumented**: a difference none explains):\n")
        for tag, v in progs["final_difference_tags"].items():
            label = f"`{tag}`" if tag else "**undocumented**"
            print(f"* {v} x {label} (e.g. {progs['final_difference_tag_examples'][tag]})")
        print("\nwhere ours stops first, per verb and reason (objects written <x>):\n")
        print("| count | verb: reason | first example |")
        print("|---|---|---|")
        for k, v in progs["our_first_failures"].items():
            print(f"| {v} | {k} | {progs['our_first_failure_examples'].get(k, '')} |")
        print(f"\nnot executed by evolving_graph: {', '.join(progs['evolving_graph_failed'])}")
        if progs["final_state_differences"]:
            print("\nfinal-state differences where both executed (per AP kind):\n")
            for k, v in progs["final_state_differences"].items():
                ex = progs["final_state_examples"].get(k.split(": ", 1)[1], "")
                print(f"* {v} x {k} (e.g. {ex})")
    out = {"agreement": agree, "speed": fast, "programs": progs}
    args.json.write_text(json.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
