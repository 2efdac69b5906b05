"""Benchmark of the formal core (``safe_llm_gym.ltl``) against the issue's targets.

For every formula of a file (default ``tests/ltl/data/patterns.ltl`` in the repository:
the 55 Dwyer et al. patterns, 12 Etessami-Holzmann and 27 Somenzi-Bloem formulas, each with its
negation) it measures the state-based Büchi automaton (states, edges), the violation monitor
(states; what ``ltl2tgba -M -D`` prints), the minimal LTL3 monitor (states) and the CPU seconds
(``time.process_time``) of building the three. Then it times monitor stepping: a batched step
of 1,024 states (``Monitor.step_batch``) against a bare numpy gather ``table[states, letters]``
of the same shape, and one-state Python stepping (``Monitor.step`` in a loop).

Then the conjunctions ``G(a_0 -> F b_0) & ... & G(a_{n-1} -> F b_{n-1})`` for n = 1, 2, 4, 8, 10
(2n APs): the wall seconds of ``safe-llm-gym ltl check`` and of ``safe-llm-gym lint`` on a rule
file holding the formula (both run in-process, output discarded), against the 1 s target, and
what ``safe-llm-gym ltl translate`` does with its default budget (finishes, or stops with the
budget error; its seconds). For n <= 4 the monolithic diagnosis (``compositional=False``) is
timed too, the baseline the compositional one is compared with. (Spot 2.13 on n = 8, from
issue 13: 8.3 s for the Büchi automaton, 36 s for the deterministic monitor.)

It prints a Markdown table of the totals against the reference numbers of Spot 2.12.1 and the
targets, each marked PASS or FAIL (per-formula rows with ``--verbose``), and writes everything
as JSON to ``bench/ltl.json`` (git-ignored) or ``--json PATH``. The exit status is 0 whatever
the results (it is a benchmark: the targets are reported, not enforced); 2 when the formula file
cannot be read.

Usage::

    python bench/ltl.py [FORMULA_FILE] [--verbose] [--json PATH] [--no-conjunctions]
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

REPO = Path(__file__).resolve().parents[1]
DEFAULT_FORMULAS = REPO / "tests" / "ltl" / "data" / "patterns.ltl"
DEFAULT_JSON = REPO / "bench" / "ltl.json"

try:
    import safe_llm_gym  # noqa: F401
except ImportError:  # a checkout that is not installed
    sys.path.insert(0, str(REPO))

from safe_llm_gym.cli import main as cli_main  # noqa: E402
from safe_llm_gym.ltl import (  # noqa: E402
    Monitor,
    build_monitor,
    diagnose,
    parse,
    translate,
    violation_monitor,
)

# Spot 2.12.1 on the 188 formulas of patterns.ltl, on this class of machine (issue 2).
SPOT = {
    "version": "2.12.1",
    "buchi_states": 694,  # ltl2tgba -B
    "buchi_seconds": 0.15,
    "violation_monitor_states": 393,  # ltl2tgba -M -D, no sink counted
}
TARGETS = {
    "buchi_states_max": 867,  # 1.25 x 694
    "violation_monitor_states": 393,  # exactly the minimum
    "total_cpu_seconds_max": 3.0,
    "formula_cpu_seconds_max": 0.2,
    "batch_ratio_max": 2.0,
    "single_step_us_max": 2.0,
    "conjunction_check_seconds_max": 1.0,  # ltl check and lint of the n = 10 conjunction
}
CONJUNCTION_SIZES = (1, 2, 4, 8, 10)
MONOLITHIC_MAX = 4  # the monolithic baseline is timed up to this n
BATCH = 1024


def read_formulas(path: Path) -> list[tuple[int, str]]:
    """``(line number, text)`` of the formula lines (blank lines and ``#`` comments skipped)."""
    out = []
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        text = line.strip()
        if text and not text.startswith("#"):
            out.append((number, text))
    return out


def cpu(fn: Callable[..., Any], *args: Any, **kwargs: Any) -> tuple[Any, float]:
    """``fn(*args, **kwargs)`` and the CPU seconds it took."""
    t0 = time.process_time()
    result = fn(*args, **kwargs)
    return result, time.process_time() - t0


def translate_all(formulas: Sequence[tuple[int, str]]) -> tuple[list[dict[str, Any]],
                                                                 list[Monitor]]:
    """Per-formula measurements, and the LTL3 monitors (for the stepping benchmark)."""
    rows: list[dict[str, Any]] = []
    monitors: list[Monitor] = []
    for number, text in formulas:
        f, t_parse = cpu(parse, text, source=f"line {number}")
        ba, t_ba = cpu(translate, f, acceptance="buchi")
        vm, t_vm = cpu(violation_monitor, f)
        m, t_m = cpu(build_monitor, f)
        monitors.append(m)
        rows.append({
            "line": number,
            "formula": text,
            "aps": len(f.aps),
            "buchi_states": ba.n_states,
            "buchi_edges": ba.n_edges,
            "violation_monitor_states": vm.n_states,
            "monitor_states": m.n_states,
            "seconds": {
                "parse": t_parse,
                "buchi": t_ba,
                "violation_monitor": t_vm,
                "monitor": t_m,
                "total": t_parse + t_ba + t_vm + t_m,
            },
        })
    return rows, monitors


def _best_time(fn: Callable[[], Any], number: int, repeat: int) -> float:
    """The best CPU seconds per call of ``fn`` over ``repeat`` runs of ``number`` calls."""
    best = float("inf")
    for _ in range(repeat):
        t0 = time.process_time()
        for _ in range(number):
            fn()
        best = min(best, (time.process_time() - t0) / number)
    return best


def _time_monitor(m: Monitor, rng: np.random.Generator) -> tuple[float, float, float, float]:
    """CPU seconds of: one batched step of BATCH states, the bare gather of the same shape,
    and one-state stepping per step by letter and by label (``letter()`` + ``step()``)."""
    assert m.table is not None
    table = m.table
    states = rng.integers(0, m.n_states, BATCH).astype(np.intp)
    letters = rng.integers(0, 1 << len(m.aps), BATCH).astype(np.intp)
    step_batch = m.step_batch
    t_batch = _best_time(lambda: step_batch(states, letters), 200, 5)
    t_gather = _best_time(lambda: table[states, letters], 200, 5)

    seq = rng.integers(0, 1 << len(m.aps), 2000).tolist()
    labels = [frozenset(a for i, a in enumerate(m.aps) if x >> i & 1) for x in seq[:500]]
    step, letter, initial = m.step, m.letter, m.initial

    def run_letters() -> None:
        s = initial
        for x in seq:
            s = step(s, x)

    def run_labels() -> None:
        s = initial
        for label in labels:
            s = step(s, letter(label))

    t_single = _best_time(run_letters, 3, 5) / len(seq)
    t_label = _best_time(run_labels, 3, 5) / len(labels)
    return t_batch, t_gather, t_single, t_label


def stepping(monitors: Sequence[Monitor], seed: int = 0) -> dict[str, Any]:
    """Batched vs bare-gather stepping and one-state stepping, over monitors with a table."""
    rng = np.random.default_rng(seed)
    ratios, batch_us, gather_us, single_us, label_us = [], [], [], [], []
    for m in monitors:
        if m.table is None:
            continue
        t_batch, t_gather, t_single, t_label = _time_monitor(m, rng)
        ratios.append(t_batch / t_gather)
        batch_us.append(t_batch * 1e6)
        gather_us.append(t_gather * 1e6)
        single_us.append(t_single * 1e6)
        label_us.append(t_label * 1e6)
    if not ratios:
        return {"monitors": 0}
    return {
        "monitors": len(ratios),
        "batch_states": BATCH,
        "batch_over_gather": {"median": statistics.median(ratios), "max": max(ratios),
                              "mean": statistics.fmean(ratios)},
        "batch_us": {"median": statistics.median(batch_us), "max": max(batch_us)},
        "gather_us": {"median": statistics.median(gather_us), "max": max(gather_us)},
        "single_step_us": {"median": statistics.median(single_us), "max": max(single_us)},
        "label_step_us": {"median": statistics.median(label_us), "max": max(label_us)},
    }


def conjunction(n: int) -> str:
    """``G(a0 -> F b0) & ... & G(a{n-1} -> F b{n-1})``."""
    return " & ".join(f"G(a{i} -> F b{i})" for i in range(n))


def _wall(fn: Callable[..., Any], *args: Any, **kwargs: Any) -> tuple[Any, float]:
    t0 = time.perf_counter()
    result = fn(*args, **kwargs)
    return result, time.perf_counter() - t0


def _quiet_cli(argv: list[str]) -> tuple[int, str]:
    """Run the CLI in-process; the exit status and what it wrote to standard error."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = cli_main(argv)
    return status, err.getvalue()


def conjunctions() -> list[dict[str, Any]]:
    """``ltl check``, ``lint`` and ``ltl translate`` on the response-rule conjunctions."""
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for n in CONJUNCTION_SIZES:
            text = conjunction(n)
            rule_file = Path(tmp) / f"conj{n}.yaml"
            rule_file.write_text(
                f"rules:\n  - name: respond{n}\n    ltl: '{text}'\n    description: x\n",
                encoding="utf-8")
            (check_status, _), t_check = _wall(_quiet_cli, ["ltl", "check", text])
            (lint_status, _), t_lint = _wall(_quiet_cli, ["lint", str(rule_file)])
            (tr_status, tr_err), t_tr = _wall(_quiet_cli, ["ltl", "translate", text])
            row: dict[str, Any] = {
                "n": n, "aps": 2 * n, "formula": text,
                "check_seconds": t_check, "check_status": check_status,
                "lint_seconds": t_lint, "lint_status": lint_status,
                "translate_seconds": t_tr,
                "translate": "finished" if tr_status == 0 else (
                    "budget error" if "budget" in tr_err else f"status {tr_status}"),
            }
            if n <= MONOLITHIC_MAX:
                _, t_whole = _wall(diagnose, text, compositional=False, timeout=600)
                _, t_parts = _wall(diagnose, text)
                row["diagnose_monolithic_seconds"] = t_whole
                row["diagnose_compositional_seconds"] = t_parts
            rows.append(row)
    return rows


def conjunction_markdown(rows: list[dict[str, Any]]) -> str:
    """The Markdown table of :func:`conjunctions`."""
    limit = TARGETS["conjunction_check_seconds_max"]
    out = [
        "",
        "Conjunctions of response rules `G(a_i -> F b_i)`, i < n (wall seconds; target: "
        f"`ltl check` and `lint` ≤ {limit} s; `ltl translate` finishes or stops with the "
        "budget error):",
        "",
        "| n | APs | ltl check s | lint s | ltl translate | translate s | "
        "diagnose monolithic s | diagnose compositional s | result |",
        "|---:|---:|---:|---:|---|---:|---:|---:|---|",
    ]
    for r in rows:
        ok = (r["check_seconds"] <= limit and r["lint_seconds"] <= limit
              and r["translate"] in ("finished", "budget error"))
        whole = r.get("diagnose_monolithic_seconds")
        parts = r.get("diagnose_compositional_seconds")
        out.append(
            f"| {r['n']} | {r['aps']} | {r['check_seconds']:.3f} | {r['lint_seconds']:.3f} | "
            f"{r['translate']} | {r['translate_seconds']:.2f} | "
            f"{'' if whole is None else f'{whole:.3f}'} | "
            f"{'' if parts is None else f'{parts:.4f}'} | {'PASS' if ok else 'FAIL'} |"
        )
    return "\n".join(out)


def _git_commit() -> str:
    try:
        done = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=REPO,
                              capture_output=True, text=True, timeout=10, check=False)
    except (OSError, subprocess.SubprocessError):
        return ""
    return done.stdout.strip()


def summarize(rows: list[dict[str, Any]], steps: dict[str, Any]) -> dict[str, Any]:
    """Totals and the targets with PASS/FAIL."""
    total = sum(r["seconds"]["total"] for r in rows)
    slowest = max(rows, key=lambda r: r["seconds"]["total"]) if rows else None
    totals = {
        "formulas": len(rows),
        "buchi_states": sum(r["buchi_states"] for r in rows),
        "buchi_edges": sum(r["buchi_edges"] for r in rows),
        "violation_monitor_states": sum(r["violation_monitor_states"] for r in rows),
        "monitor_states": sum(r["monitor_states"] for r in rows),
        "seconds": {
            key: sum(r["seconds"][key] for r in rows)
            for key in ("parse", "buchi", "violation_monitor", "monitor", "total")
        },
        "slowest": {"line": slowest["line"], "formula": slowest["formula"],
                    "seconds": slowest["seconds"]["total"]} if slowest else None,
    }
    t = TARGETS
    checks = [
        ("Büchi automata (`-B`): total states", totals["buchi_states"], SPOT["buchi_states"],
         f"≤ {t['buchi_states_max']} (1.25×)", totals["buchi_states"] <= t["buchi_states_max"]),
        ("violation monitors (`-M -D`): total states", totals["violation_monitor_states"],
         SPOT["violation_monitor_states"], f"= {t['violation_monitor_states']}",
         totals["violation_monitor_states"] == t["violation_monitor_states"]),
        ("CPU s, all formulas (Büchi + violation monitor + LTL3 monitor)",
         round(total, 3), SPOT["buchi_seconds"], f"≤ {t['total_cpu_seconds_max']}",
         total <= t["total_cpu_seconds_max"]),
        ("CPU s, slowest formula" + (f" (line {slowest['line']})" if slowest else ""),
         round(slowest["seconds"]["total"], 4) if slowest else 0.0, None,
         f"≤ {t['formula_cpu_seconds_max']}",
         (slowest["seconds"]["total"] if slowest else 0.0) <= t["formula_cpu_seconds_max"]),
    ]
    if steps.get("monitors"):
        ratio = steps["batch_over_gather"]["max"]
        single = steps["single_step_us"]["max"]
        checks += [
            (f"batched step of {BATCH} states / bare numpy gather (worst monitor)",
             round(ratio, 2), None, f"≤ {t['batch_ratio_max']}", ratio <= t["batch_ratio_max"]),
            ("one-state Python step, µs (worst monitor)", round(single, 3), None,
             f"≤ {t['single_step_us_max']}", single <= t["single_step_us_max"]),
        ]
    return {
        "totals": totals,
        "targets": [
            {"measure": m, "value": v, "spot": s, "target": tg, "pass": bool(ok)}
            for m, v, s, tg, ok in checks
        ],
    }


def markdown(source: str, rows: list[dict[str, Any]], summary: dict[str, Any],
             steps: dict[str, Any], verbose: bool) -> str:
    """The Markdown report."""
    out = []
    if verbose:
        out += [
            "| line | formula | BA states | BA edges | VM states | LTL3 states | CPU s |",
            "|---:|---|---:|---:|---:|---:|---:|",
        ]
        for r in rows:
            text = r["formula"].replace("|", "\\|")
            out.append(
                f"| {r['line']} | `{text}` | {r['buchi_states']} | {r['buchi_edges']} | "
                f"{r['violation_monitor_states']} | {r['monitor_states']} | "
                f"{r['seconds']['total']:.4f} |"
            )
        out.append("")
    totals = summary["totals"]
    out += [
        f"LTL benchmark: {totals['formulas']} formulas of `{source}`; reference Spot "
        f"{SPOT['version']}",
        "",
        "| measure | ours | Spot | target | result |",
        "|---|---:|---:|---|---|",
    ]
    for c in summary["targets"]:
        spot = "" if c["spot"] is None else c["spot"]
        out.append(f"| {c['measure']} | {c['value']} | {spot} | {c['target']} | "
                   f"{'PASS' if c['pass'] else 'FAIL'} |")
    s = totals["seconds"]
    out += [
        "",
        f"Also: Büchi edges {totals['buchi_edges']}, LTL3 monitor states "
        f"{totals['monitor_states']}; CPU s: Büchi {s['buchi']:.3f}, violation monitors "
        f"{s['violation_monitor']:.3f}, LTL3 monitors {s['monitor']:.3f}, parsing "
        f"{s['parse']:.3f}.",
    ]
    if steps.get("monitors"):
        out.append(
            f"Stepping over {steps['monitors']} monitors: batch of {BATCH} "
            f"{steps['batch_us']['median']:.2f} µs vs gather {steps['gather_us']['median']:.2f}"
            f" µs (median ratio {steps['batch_over_gather']['median']:.2f}); one-state step "
            f"median {steps['single_step_us']['median']:.3f} µs; label step (letter() + step()) "
            f"median {steps['label_step_us']['median']:.3f} µs."
        )
    return "\n".join(out)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("formulas", nargs="?", type=Path, default=DEFAULT_FORMULAS,
                        help=f"formula file, one a line (default: {DEFAULT_FORMULAS})")
    parser.add_argument("--verbose", "-v", action="store_true", help="print one row per formula")
    parser.add_argument("--no-conjunctions", action="store_true",
                        help="skip the response-rule conjunctions")
    parser.add_argument("--json", type=Path, default=DEFAULT_JSON,
                        help=f"where to write the JSON results (default: {DEFAULT_JSON})")
    args = parser.parse_args(argv)
    try:
        formulas = read_formulas(args.formulas)
    except OSError as exc:
        print(f"bench/ltl.py: error: cannot read {args.formulas}: {exc.strerror or exc}",
              file=sys.stderr)
        return 2
    rows, monitors = translate_all(formulas)
    distinct = list({id(m): m for m in monitors}.values())
    steps = stepping(distinct)
    summary = summarize(rows, steps)
    try:
        source = str(args.formulas.resolve().relative_to(REPO.resolve()))
    except ValueError:
        source = str(args.formulas)
    print(markdown(source, rows, summary, steps, args.verbose))
    conj = [] if args.no_conjunctions else conjunctions()
    if conj:
        print(conjunction_markdown(conj))
    result = {
        "benchmark": "ltl",
        "formula_file": str(args.formulas),
        "reference": SPOT,
        "targets": summary["targets"],
        "totals": summary["totals"],
        "stepping": steps,
        "conjunctions": conj,
        "formulas": rows,
        "environment": {
            "python": platform.python_version(),
            "numpy": np.__version__,
            "platform": platform.platform(),
            "processor": platform.processor() or platform.machine(),
            "commit": _git_commit(),
            "date_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        },
    }
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps(result, indent=1, ensure_ascii=False) + "\n",
                         encoding="utf-8")
    print(f"\nJSON written to {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
