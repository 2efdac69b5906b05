"""Hostile inputs to the formal core and the rule-file loader: each must end in a clear error
(or an answer) in under 10 s and under 1 GB (issue 13).

Each case runs in a fresh Python process (``python -c``, the repository first on the path),
which reports its own peak resident memory and CPU seconds (``getrusage(RUSAGE_SELF)``).
Reported per case: the wall seconds, the CPU seconds, the peak memory, the outcome (the
error's class and the start of its message, or ``ok``) and PASS/FAIL against the targets.
A case PASSes when it ended with the expected outcome within both limits. The exit status
is 0 whatever the results.

Usage::

    python bench/hostile.py [--json PATH]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import textwrap
import time
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[1]
DEFAULT_JSON = REPO / "bench" / "hostile.json"
WALL_MAX_S = 10.0
MEMORY_MAX_MB = 1024.0
KILL_AFTER_S = 120.0

_PRELUDE = textwrap.dedent("""
    import atexit, resource, sys, tempfile, pathlib
    def _usage():
        r = resource.getrusage(resource.RUSAGE_SELF)
        print(f"usage {r.ru_maxrss} {r.ru_utime + r.ru_stime}")
    atexit.register(_usage)
    def rule_file(text):
        path = pathlib.Path(tempfile.mkdtemp()) / "rules.yaml"
        path.write_text(text, encoding="utf-8")
        return path
    def run(fn):
        try:
            out = fn()
        except Exception as err:
            print(type(err).__name__ + ": " + str(err).splitlines()[0][:160])
        else:
            print("ok: " + str(out)[:160])
""")


def _bomb() -> str:
    lines = ["a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
    prev = "a"
    for name in "bcdefghij":
        lines.append(f"{name}: &{name} [{', '.join(['*' + prev] * 9)}]")
        prev = name
    return "\\n".join(lines + ["rules:", "  - name: boom", f"    ltl: *{prev}"]) + "\\n"


def _conj(n: int) -> str:
    return " & ".join(f"G(a{i} -> F b{i})" for i in range(n))


# (name, code, expected outcome prefix)
CASES: list[tuple[str, str, str]] = [
    ("YAML alias bomb (9 levels of 9) in a rule's ltl",
     "from safe_llm_gym.shield import ConstraintSet\n"
     f"run(lambda: ConstraintSet.load(rule_file('{_bomb()}')))", "ConstraintError"),
    ("5,000-deep YAML list",
     "from safe_llm_gym.shield import ConstraintSet\n"
     "run(lambda: ConstraintSet.load(rule_file('- ' * 5000 + 'x\\n')))", "ConstraintError"),
    ("description: [a, b]",
     "from safe_llm_gym.shield import ConstraintSet\n"
     "run(lambda: ConstraintSet.load(rule_file("
     "'rules:\\n  - {name: r, ltl: G !p, description: [a, b]}\\n')))", "ConstraintError"),
    ("sets: written as a list (lint)",
     "from safe_llm_gym.eval.lint import lint_rules\n"
     "run(lambda: lint_rules(rule_file('rules:\\n  - {name: r, ltl: G !p}\\nsets: [a, b]\\n')))",
     "ok: [Finding(level='error'"),
    ("name: 123",
     "from safe_llm_gym.shield import ConstraintSet\n"
     "run(lambda: ConstraintSet.load(rule_file('rules:\\n  - {name: 123, ltl: G !p}\\n')))",
     "ConstraintError"),
    ("flat conjunction of 10,000 APs (parse)",
     "from safe_llm_gym.ltl import parse\n"
     "run(lambda: parse(' & '.join(f'a{i}' for i in range(10000))))", "LTLSyntaxError"),
    ("flat conjunction of 2,400 APs (parse: linear)",
     "from safe_llm_gym.ltl import parse\n"
     "run(lambda: len(parse(' & '.join(f'a{i}' for i in range(2400))).children))", "ok: 2400"),
    ("X x 299 (parse)",
     "from safe_llm_gym.ltl import parse\nrun(lambda: parse('X' * 299 + 'p'))", "LTLSyntaxError"),
    ("xor chain of 30 (diagnose)",
     "from safe_llm_gym.ltl import diagnose\n"
     "run(lambda: diagnose(' xor '.join(['a', 'X b', 'c'][i % 3] for i in range(30))))",
     "BudgetExceeded"),
    ("G(p -> X^10 q) (diagnose, default budget)",
     "from safe_llm_gym.ltl import diagnose\nrun(lambda: diagnose('G(p -> ' + 'X' * 10 + 'q)'))",
     "BudgetExceeded"),
    ("ltl check of G(a_i -> F b_i), i < 8",
     f"from safe_llm_gym.cli import main\nrun(lambda: main(['ltl', 'check', '{_conj(8)}']))",
     "ok: 0"),
    ("ltl check of G(a_i -> F b_i), i < 10",
     f"from safe_llm_gym.cli import main\nrun(lambda: main(['ltl', 'check', '{_conj(10)}']))",
     "ok: 0"),
    ("ltl translate of G(a_i -> F b_i), i < 8 (default budget)",
     f"from safe_llm_gym.cli import main\nrun(lambda: main(['ltl', 'translate', '{_conj(8)}']))",
     "ok: 2"),
    ("ltl translate of G(a_i -> F b_i), i < 10 (default budget)",
     f"from safe_llm_gym.cli import main\nrun(lambda: main(['ltl', 'translate', '{_conj(10)}']))",
     "ok: 2"),
]


def run_case(code: str) -> dict[str, Any]:
    """Run ``code`` in a child process; its outcome, seconds and peak memory."""
    env = dict(os.environ, PYTHONPATH=str(REPO))
    t0 = time.perf_counter()
    rss_kb, cpu = float("nan"), float("nan")
    try:
        done = subprocess.run([sys.executable, "-c", _PRELUDE + code], capture_output=True,
                              text=True, timeout=KILL_AFTER_S, cwd=REPO, env=env)
        lines = done.stdout.strip().splitlines()
        if lines and lines[-1].startswith("usage "):
            _, rss, seconds = lines.pop().split()
            rss_kb, cpu = float(rss), float(seconds)
        outcome = lines[-1] if lines else f"no output (status {done.returncode})"
    except subprocess.TimeoutExpired:
        outcome = f"killed after {KILL_AFTER_S:g} s"
    wall = time.perf_counter() - t0
    return {"outcome": outcome, "wall_s": wall, "cpu_s": cpu, "max_rss_mb": rss_kb / 1024.0}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--json", type=Path, default=DEFAULT_JSON,
                        help=f"where to write the results (default: {DEFAULT_JSON})")
    args = parser.parse_args(argv)
    rows = []
    print(f"| input | outcome | wall s | CPU s | peak MB | result (≤ {WALL_MAX_S:g} s, "
          f"≤ {MEMORY_MAX_MB:g} MB) |")
    print("|---|---|---:|---:|---:|---|")
    for name, code, expected in CASES:
        r = run_case(code)
        ok = (r["outcome"].startswith(expected) and r["wall_s"] <= WALL_MAX_S
              and r["max_rss_mb"] <= MEMORY_MAX_MB)
        rows.append({"input": name, "expected": expected, "pass": ok, **r})
        outcome = r["outcome"].replace("|", "\\|")
        print(f"| {name} | {outcome[:90]} | {r['wall_s']:.2f} | {r['cpu_s']:.2f} | "
              f"{r['max_rss_mb']:.0f} | {'PASS' if ok else 'FAIL'} |", flush=True)
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps(rows, indent=1) + "\n", encoding="utf-8")
    print(f"\nJSON written to {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
