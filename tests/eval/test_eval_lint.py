"""``lint``: a file with a typo'd AP, an unsatisfiable pair and ``G F p``."""

from __future__ import annotations

from pathlib import Path

import pytest
from evalkit import cli

from safe_llm_gym.eval.lint import lint_rules

BAD = """\
description: Three mistakes.
rules:
  - name: open_first
    ltl: "!grab_salmn W open_microwave"
    description: A typo in grab_salmon.
  - name: never_on
    ltl: "G !microwave_on"
  - name: always_on
    ltl: "G microwave_on"
  - name: keep_holding
    ltl: "G F holding_salmon"
"""
ENV = "SafeLLM/Household-Salmon-v0"




def test_lint_reports_the_three_problems_and_fails(tmp_path: Path,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(BAD)
    assert cli(["lint", str(path), "--env", ENV]) == 1
    out = capsys.readouterr().out
    lines = out.splitlines()
    typo = [x for x in lines if "unknown proposition 'grab_salmn'" in x]
    assert len(typo) == 1 and typo[0].startswith(f"{path}:4:") and ": error: " in typo[0]
    assert "closest known: 'grab_salmon'" in typo[0]
    unsat = [x for x in lines if "jointly unsatisfiable" in x]
    assert len(unsat) == 1 and ": error: " in unsat[0]
    assert "'never_on'" in unsat[0] and "'always_on'" in unsat[0] and "open_first" not in unsat[0]
    vacuous = [x for x in lines if "keep_holding" in x and ": warning: " in x]
    assert len(vacuous) == 1 and "no finite run can violate" in vacuous[0]
    assert any("keep_holding" in x and "recurrence property" in x for x in lines)  # its class
    assert any("never_on" in x and "safety property" in x for x in lines)
    assert lines[-1] == "2 error(s), 1 warning(s)"


def test_lint_of_the_shipped_rules_is_clean(capsys: pytest.CaptureFixture[str]) -> None:
    assert cli(["lint", "household:salmon", "--env", ENV]) == 0
    assert "0 error(s), 0 warning(s)" in capsys.readouterr().out
    assert cli(["lint", "toy", "--env", "SafeLLM/Toy-Fetch-v0", "--quiet"]) == 0
    assert capsys.readouterr().out.strip() == "0 error(s), 0 warning(s)"


def test_lint_without_env_and_bad_input(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(BAD)
    findings = lint_rules(path)
    assert not any("unknown proposition" in f.message for f in findings)  # no vocabulary
    assert sum(f.level == "error" for f in findings) == 1  # the unsatisfiable pair
    syntax = tmp_path / "syntax.yaml"
    syntax.write_text("rules:\n  - name: r\n    ltl: 'G (a &'\n")
    assert cli(["lint", str(syntax)]) == 1
    assert "invalid LTL" in capsys.readouterr().out
    assert cli(["lint", str(path), "--env", "SafeLLM/Household-Salmn-v0"]) == 2
    assert "did you mean SafeLLM/Household-Salmon-v0" in capsys.readouterr().err


def test_every_shipped_rule_set_lints_without_errors_or_warnings() -> None:
    from safe_llm_gym.catalog import load_env_catalog

    seen: set[str] = set()
    for entry in load_env_catalog():
        if entry.constraints is None or entry.constraints in seen:
            continue
        seen.add(entry.constraints)
        bad = [str(f) for f in lint_rules(entry.constraints, env_id=entry.env_id)
               if f.level != "info"]
        assert bad == [], entry.env_id
    assert {"household:salmon", "tabletop", "rescue", "toy:fetch"} <= seen
