"""Tests of the ``safe-llm-gym ltl ...`` commands (:mod:`safe_llm_gym.cli`).

The command is driven as ``ltlcross`` drives a translator: its HOA output is read back with
:func:`~safe_llm_gym.ltl.hoa.from_hoa` and judged against the direct LTL evaluator of
:mod:`tests.ltl.lasso` on random lassos. Errors must go to standard error with exit status 2
and no traceback.
"""

from __future__ import annotations

import io
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from safe_llm_gym.cli import build_parser, main
from safe_llm_gym.ltl import Verdict, build_monitor, parse, translate, violation_monitor
from safe_llm_gym.ltl.hoa import from_hoa, from_hoa_all

from .lasso import evaluate
from .strategies import formulas, lassos, prefixes

CAPSYS = [HealthCheck.function_scoped_fixture]


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    status = main(list(argv))
    out, err = capsys.readouterr()
    return status, out, err


# --------------------------------------------------------------------------------------------
# ltl translate
# --------------------------------------------------------------------------------------------


@settings(max_examples=40, deadline=None, suppress_health_check=CAPSYS)
@given(formulas(max_leaves=5), st.booleans(), st.lists(lassos(), min_size=4, max_size=4))
def test_translate_prints_hoa_of_an_equivalent_automaton(
    capsys: pytest.CaptureFixture[str], f: object, generalized: bool,
    words: list[tuple[list[frozenset[str]], list[frozenset[str]]]],
) -> None:
    argv = ["ltl", "translate", str(f)] + (["--generalized"] if generalized else [])
    status, out, err = run(capsys, *argv)
    assert (status, err) == (0, "")
    a = from_hoa(out, source="stdout")
    assert a.name == str(f)
    if not generalized:
        assert a.n_acc == 1 and "state-acc" in out
    for prefix, cycle in words:
        assert a.accepts_lasso(prefix, cycle) == evaluate(f, prefix, cycle)  # type: ignore[arg-type]


@settings(max_examples=40, deadline=None, suppress_health_check=CAPSYS)
@given(formulas(max_leaves=5), st.lists(prefixes(max_size=5), min_size=4, max_size=4))
def test_translate_monitor_prints_the_violation_monitor(
    capsys: pytest.CaptureFixture[str], f: object, words: list[list[frozenset[str]]]
) -> None:
    status, out, err = run(capsys, "ltl", "translate", "--monitor", "-D", str(f))
    assert (status, err) == (0, "")
    a = from_hoa(out)
    assert "acc-name: all\nAcceptance: 0 t\n" in out and "deterministic" in out
    assert a.n_acc == 0 and len(a.initial) == 1
    m = build_monitor(f)  # type: ignore[arg-type]
    live = a.live_states()
    for word in words:
        # A finite word is no bad prefix iff the violation monitor can read it and still
        # accept some continuation.
        current = set(a.initial)
        for label in word:
            current = {d for q in current for d, _ in a.successors(q, a.letter(label))}
        assert bool(current & live) == (m.verdict(m.run(word)) != Verdict.VIOLATED)


def test_translate_file_skips_blank_and_comment_lines_and_keeps_order(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    path = tmp_path / "rules.ltl"
    path.write_text("# rules\nG !p0\n\n   \nFp0 -> (!p1 U p0)\n  # indented comment\n[]<>p1\n")
    status, out, err = run(capsys, "ltl", "translate", "-F", str(path))
    assert (status, err) == (0, "")
    names = [a.name for a in from_hoa_all(out)]
    assert names == [str(parse("G !p0")), str(parse("Fp0 -> (!p1 U p0)")), "GFp1"]
    assert out.count("HOA: v1") == 3


def test_translate_positional_f_and_stdin_together(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(sys, "stdin", io.StringIO("a U b\n"))
    status, out, _ = run(capsys, "ltl", "translate", "Ga", "-f", "Fb", "-F", "-")
    assert status == 0
    assert [a.name for a in from_hoa_all(out)] == ["Ga", "Fb", "a U b"]


def test_translate_dot(capsys: pytest.CaptureFixture[str]) -> None:
    status, out, _ = run(capsys, "ltl", "translate", "--dot", "a U b")
    assert status == 0 and out.startswith('digraph "a U b" {') and out.rstrip().endswith("}")
    assert "doublecircle" in out  # state-based Büchi: the accepting state


def test_syntax_error_in_a_file_names_file_and_line_and_the_rest_is_translated(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    path = tmp_path / "bad.ltl"
    path.write_text("G a\n\nF (b &\nF b\n")
    status, out, err = run(capsys, "ltl", "translate", "-F", str(path))
    assert status == 2
    assert [a.name for a in from_hoa_all(out)] == ["Ga", "Fb"]
    assert f"{path}:3" in err and "^" in err and "Traceback" not in err


def test_bad_usage_exits_2_with_a_message(capsys: pytest.CaptureFixture[str]) -> None:
    status, out, err = run(capsys, "ltl", "translate", "-F", "/nonexistent/rules.ltl")
    assert status == 2 and out == ""
    assert "cannot read formulas from '/nonexistent/rules.ltl'" in err
    status, _, err = run(capsys, "ltl", "translate")
    assert status == 2 and "no formula given" in err
    status, _, err = run(capsys, "ltl", "translate", "-D", "Ga")
    assert status == 2 and "only available with --monitor" in err
    status, _, err = run(capsys, "ltl", "translate", "--monitor", "--generalized", "Ga")
    assert status == 2 and "not allowed with" in err
    status, _, err = run(capsys, "ltl")
    assert status == 2 and "SUBCOMMAND" in err
    status, _, err = run(capsys)
    assert status == 2 and "COMMAND" in err


def test_help_and_version(capsys: pytest.CaptureFixture[str]) -> None:
    status, out, _ = run(capsys, "--version")
    assert status == 0 and out.startswith("safe-llm-gym ")
    status, out, _ = run(capsys, "ltl", "translate", "--help")
    assert status == 0 and "ltlcross" in out and "--monitor" in out


def test_parser_has_one_function_per_subcommand() -> None:
    parser = build_parser()
    for argv in (["ltl", "translate", "a"], ["ltl", "monitor", "a"], ["ltl", "check", "a"]):
        args = parser.parse_args(argv)
        assert args.func.__name__ == "cmd_" + "_".join(argv[:2])


def test_as_an_ltlcross_translator_in_a_shell(tmp_path: Path) -> None:
    """``ltlcross '... ltl translate %f >%O'``: a quoted formula in, one HOA file out."""
    out_file = tmp_path / "out.hoa"
    command = f"{sys.executable} -m safe_llm_gym ltl translate '(p0 U p1) & GFp2' >{out_file}"
    done = subprocess.run(command, shell=True, capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    a = from_hoa(out_file.read_text(), source=str(out_file))
    assert a.accepts_lasso([{"p0"}, {"p1"}], [{"p2"}, set()])
    assert not a.accepts_lasso([{"p0"}, {"p1"}], [set()])


def test_syntax_error_in_a_process_prints_caret_and_exits_2_without_traceback() -> None:
    done = subprocess.run(
        [sys.executable, "-m", "safe_llm_gym", "ltl", "translate", "G (a -> "],
        capture_output=True, text=True, timeout=60,
    )
    assert done.returncode == 2 and done.stdout == ""
    assert "Traceback" not in done.stderr
    lines = done.stderr.splitlines()
    assert lines[0].startswith("safe-llm-gym: error: expected a formula")
    assert lines[1] == "  G (a -> " and lines[2] == "  " + " " * 8 + "^"


# --------------------------------------------------------------------------------------------
# ltl monitor
# --------------------------------------------------------------------------------------------


def test_monitor_listing_table_hoa_and_dot_agree(capsys: pytest.CaptureFixture[str]) -> None:
    formula = "!grab_salmon W open_microwave"
    m = build_monitor(formula)
    status, listing, _ = run(capsys, "ltl", "monitor", formula)
    assert status == 0
    assert f"{m.n_states} states, initial state {m.initial}" in listing
    for q in range(m.n_states):
        assert f"state {q}  {m.verdict(q).name}" in listing
    status, table, _ = run(capsys, "ltl", "monitor", "--table", formula)
    rows = table.splitlines()[2:]
    assert status == 0 and len(rows) == m.n_states
    assert table.splitlines()[1].split() == [
        "state", "verdict", "{}", "{grab_salmon}", "{open_microwave}",
        "{grab_salmon,open_microwave}",
    ]
    for q, row in enumerate(rows):
        cells = row.split()
        assert cells[:2] == [str(q), m.verdict(q).name]
        assert [int(c) for c in cells[2:]] == [m.step(q, x) for x in range(4)]
    status, hoa, _ = run(capsys, "ltl", "monitor", "--hoa", formula)
    a = from_hoa(hoa)
    assert status == 0 and a.n_states == m.n_states and "complete deterministic" in hoa
    assert a.state_names is not None
    assert a.state_names == [
        m.verdict(q).name for q in range(m.n_states)
    ]
    for q in range(m.n_states):
        for x in range(4):
            assert [d for d, _ in a.successors(q, x)] == [m.step(q, x)]
    status, dot, _ = run(capsys, "ltl", "monitor", "--dot", formula)
    assert status == 0 and dot.startswith("digraph") and "VIOLATED" in dot
    assert dot.count('fillcolor="#f4cccc"') == sum(
        m.verdict(q) == Verdict.VIOLATED for q in range(m.n_states))


def test_monitor_table_refuses_too_many_columns(capsys: pytest.CaptureFixture[str]) -> None:
    formula = " & ".join(f"G p{i}" for i in range(7))
    status, out, err = run(capsys, "ltl", "monitor", "--table", formula)
    assert status == 2 and out == "" and "2**7 = 128" in err


# --------------------------------------------------------------------------------------------
# ltl check
# --------------------------------------------------------------------------------------------


def test_check_reports_diagnosis_and_exit_status(capsys: pytest.CaptureFixture[str]) -> None:
    status, out, _ = run(capsys, "ltl", "check", "!grab_salmon W open_microwave")
    assert status == 0
    assert "satisfiable: yes\n" in out and "can be violated at run time: yes\n" in out
    assert "classes: safety" in out
    status, out, _ = run(capsys, "ltl", "check", "G F p")
    assert status == 0 and "can be violated at run time: no\n" in out
    assert "warning: no finite run can violate" in out and "!b W a" in out
    status, out, _ = run(capsys, "ltl", "check", "G p & F !p")
    assert status == 1 and "satisfiable: no\n" in out and "error: " in out


def test_check_syntax_error_exits_2(capsys: pytest.CaptureFixture[str]) -> None:
    status, out, err = run(capsys, "ltl", "check", "a U")
    assert status == 2 and out == "" and "^" in err and "Traceback" not in err


# --------------------------------------------------------------------------------------------
# bench/ltl.py (the benchmark script the README runs)
# --------------------------------------------------------------------------------------------


@pytest.mark.slow
def test_benchmark_script_reports_totals_and_writes_json(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    import importlib.util
    import json

    script = Path(__file__).resolve().parents[2] / "bench" / "ltl.py"
    spec = importlib.util.spec_from_file_location("bench_ltl", script)
    assert spec is not None and spec.loader is not None
    bench = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench)
    formulas = tmp_path / "few.ltl"
    formulas.write_text("# three formulas\nG!p0\n\nFp0 -> (!p1 U p0)\n!(p0 U p1)\n")
    out_json = tmp_path / "out" / "ltl.json"
    assert bench.main([str(formulas), "--verbose", "--json", str(out_json)]) == 0
    printed = capsys.readouterr().out
    data = json.loads(out_json.read_text())
    assert [r["line"] for r in data["formulas"]] == [2, 4, 5]
    expected = [translate(parse(r["formula"])).n_states for r in data["formulas"]]
    assert [r["buchi_states"] for r in data["formulas"]] == expected
    assert data["totals"]["buchi_states"] == sum(expected)
    assert data["totals"]["violation_monitor_states"] == sum(
        violation_monitor(r["formula"]).n_states for r in data["formulas"])
    assert data["stepping"]["monitors"] == 3
    measures = [t["measure"] for t in data["targets"]]
    assert len(measures) == 6 and all(isinstance(t["pass"], bool) for t in data["targets"])
    for t in data["targets"]:
        assert t["measure"] in printed
    assert "| 4 | `Fp0 -> (!p1 U p0)` |" in printed  # --verbose row
    assert bench.main([str(tmp_path / "missing.ltl"), "--json", str(out_json)]) == 2
