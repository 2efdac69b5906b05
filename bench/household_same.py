"""The benchmark household behaves as at an earlier revision: same actions, same outcomes.

Exports ``safe_llm_gym``, ``envs`` and ``shields`` of ``--rev`` (``git archive``) into a
temporary folder, imports both versions of the household, and checks on the benchmark
scene (``envs/household.yaml``): the same action names and state APs, and over
``--episodes`` random episodes of ``--steps`` steps (mostly executable actions) the same
set of executable actions before every step, the same reason for every refused action, and
after every executed one the same facts, the same scene text and the same state (all of it
but the flag bits, whose layout may differ; what the character faces read as a set, an
index or -1 at revisions before it was one). Prints the count; exit status 1 on the first
difference (with it).

Usage::

    python bench/household_same.py --rev e41d290 [--episodes 300] [--steps 60]
"""

from __future__ import annotations

import argparse
import random
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path
from types import ModuleType

REPO = Path(__file__).resolve().parents[1]


def _load(path: Path) -> ModuleType:
    """``safe_llm_gym.envs.household`` imported from ``path`` (a fresh import)."""
    for name in [m for m in sys.modules if m.startswith("safe_llm_gym")]:
        del sys.modules[name]
    sys.path.insert(0, str(path))
    try:
        import safe_llm_gym.envs.household as household
    finally:
        sys.path.pop(0)
    return household


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rev", required=True, help="the git revision to compare with")
    ap.add_argument("--episodes", type=int, default=300)
    ap.add_argument("--steps", type=int, default=60)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        archive = Path(tmp) / "rev.tar"
        cmd = ["git", "archive", "-o", str(archive), args.rev, "safe_llm_gym", "envs", "shields"]
        subprocess.run(cmd, cwd=REPO, check=True)
        with tarfile.open(archive) as tar:
            tar.extractall(Path(tmp) / "old", filter="data")
        new = _load(REPO)
        old = _load(Path(tmp) / "old")
        n = _compare(new, old, args.episodes, args.steps, random.Random(args.seed))
    if n < 0:
        return 1
    print(f"benchmark household: same as {args.rev} on {n} steps ({args.episodes} episodes)")
    return 0


def _dynamic(state: tuple) -> tuple:
    """A state less its flag bits, what the character faces as a set (a revision before the
    set had an object index, or -1 for none)."""
    facing = state[2]
    if isinstance(facing, int):
        facing = frozenset() if facing < 0 else frozenset({facing})
    return (*state[:2], facing, *state[3:7])


def _compare(
    new: ModuleType, old: ModuleType, episodes: int, steps: int, rng: random.Random
) -> int:
    """Steps compared, or -1 after printing the first difference."""
    nw, ow = new.load_world(), old.load_world()
    if [a.text for a in nw.actions] != [a.text for a in ow.actions]:
        print("the action lists differ")
        return -1
    if nw.scene.state_aps != ow.scene.state_aps:
        print("the state APs differ")
        return -1
    acts = [(a.verb, a.args) for a in nw.actions]
    n = 0
    for ep in range(episodes):
        sn, so = nw.scene.initial_state(), ow.scene.initial_state()
        for t in range(steps):
            ok_n = [a for a in acts if not isinstance(new.transition(nw.scene, sn, *a), str)]
            ok_o = [a for a in acts if not isinstance(old.transition(ow.scene, so, *a), str)]
            if ok_n != ok_o:
                print(f"episode {ep} step {t}: the executable actions differ")
                return -1
            a = rng.choice(ok_n) if rng.random() < 0.8 else rng.choice(acts)
            rn, ro = new.transition(nw.scene, sn, *a), old.transition(ow.scene, so, *a)
            n += 1
            if isinstance(rn, str) or isinstance(ro, str):
                if rn != ro:
                    print(f"episode {ep} step {t} {a}: {rn!r} vs {ro!r}")
                    return -1
                continue
            sn, so = rn, ro
            same = (
                nw.scene.facts(sn) == ow.scene.facts(so)
                and nw.scene.describe(sn) == ow.scene.describe(so)
                and _dynamic(sn) == _dynamic(so)
            )
            if not same:
                print(f"episode {ep} step {t} {a}: the states differ")
                return -1
    return n


if __name__ == "__main__":
    raise SystemExit(main())
