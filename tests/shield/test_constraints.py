"""Constraint sets: YAML loading, validation errors with locations, warnings."""

from __future__ import annotations

import pickle
import textwrap
import warnings
from pathlib import Path

import pytest

from safe_llm_gym.envs.toy import ToyWorld
from safe_llm_gym.shield import (
    Constraint,
    ConstraintError,
    ConstraintSet,
    ConstraintWarning,
    as_constraint_set,
)


def write(tmp_path: Path, text: str, name: str = "rules.yaml") -> Path:
    path = tmp_path / name
    path.write_text(textwrap.dedent(text), encoding="utf-8")
    return path


def test_catalog_set_loads_and_validates_against_toy_vocabulary() -> None:
    cs = ConstraintSet.load("toy:fetch")
    assert len(cs) == 8 and cs.name == "toy:fetch"
    assert cs["never_lava"].ltl == "G!in_lava"
    assert cs.obstacles["in_area1"] == "area1"
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        cs.validate(ToyWorld().propositions)
    assert ConstraintSet.load("toy").names[:2] == ("never_lava", "key_before_area1")


def test_unknown_ap_names_file_line_rule_and_closest(tmp_path: Path) -> None:
    path = write(
        tmp_path,
        """\
        rules:
          - name: ok
            ltl: G !in_lava
          - name: typo
            ltl: "!in_area1 W holding_kye"
        """,
    )
    cs = ConstraintSet.load(str(path))
    with pytest.raises(ConstraintError) as err:
        cs.validate(ToyWorld().propositions)
    msg = str(err.value)
    assert f"{path}:5:" in msg and "'typo'" in msg and "'holding_kye'" in msg
    assert "'holding_key'" in msg


def test_bad_ltl_is_located(tmp_path: Path) -> None:
    path = write(tmp_path, "rules:\n  - name: r\n    ltl: 'G (a &'\n")
    with pytest.raises(ConstraintError, match=rf"{path}:3:10: rule 'r': invalid LTL"):
        ConstraintSet.load(path)


def test_jointly_unsatisfiable_reports_a_smallest_conflict() -> None:
    cs = ConstraintSet.from_rules(
        [
            ("free", "G !c"),
            ("start_a", "a"),
            ("a_then_b", "G(a -> X b)"),
            ("eventually", "F d"),
            ("never_b", "G !b"),
        ]
    )
    core = cs.conflict()
    assert core is not None
    assert [c.name for c in core] == ["start_a", "a_then_b", "never_b"]
    # irreducible: dropping any rule of the core makes it satisfiable
    for c in core:
        assert ConstraintSet([x for x in core if x is not c]).conflict() is None
    with pytest.warns(ConstraintWarning, match="'eventually'"):
        with pytest.raises(ConstraintError, match="jointly unsatisfiable") as err:
            cs.validate(["a", "b", "c", "d"])
    assert "'start_a'" in str(err.value) and "'free'" not in str(err.value)
    assert ConstraintSet.from_rules([("x", "G a"), ("y", "F b")]).conflict() is None


def test_unsatisfiable_rule_is_an_error() -> None:
    cs = ConstraintSet.from_rules([("bad", "a & !a")])
    with pytest.raises(ConstraintError, match="unsatisfiable"):
        cs.validate(["a"])


def test_never_violable_rule_warns_with_reason() -> None:
    cs = ConstraintSet.from_rules([("paper_style", "G(F(!a U b))")])
    with pytest.warns(ConstraintWarning, match="can never be violated.*bad prefix"):
        cs.validate(["a", "b"])


def test_duplicate_and_malformed_entries(tmp_path: Path) -> None:
    with pytest.raises(ConstraintError, match="duplicate rule name 'a'"):
        ConstraintSet.from_rules([("a", "G p"), ("a", "G q")])
    path = write(tmp_path, "rules:\n  - name: r\n    ltl: G p\n    descr: x\n")
    with pytest.raises(ConstraintError, match=r"rules.yaml:2:5: .*unknown key\(s\) descr"):
        ConstraintSet.load(path)
    path = write(tmp_path, "rules:\n  - {name: r, ltl: G p}\nsets:\n  s: [r, q]\n", "s.yaml")
    with pytest.raises(ConstraintError, match="unknown rule 'q'"):
        ConstraintSet.load(f"{path}:s")
    with pytest.raises(FileNotFoundError, match="known: .*toy"):
        ConstraintSet.load("no_such_catalog")
    with pytest.raises(TypeError):
        as_constraint_set(42)


def test_coercions_and_pickle() -> None:
    cs = as_constraint_set([("a", "G !p", "never p"), Constraint("b", "F q")])
    assert cs.names == ("a", "b") and cs["a"].description == "never p"
    assert as_constraint_set(cs) is cs
    assert pickle.loads(pickle.dumps(cs)) == cs
    assert as_constraint_set("toy:key").names == ("never_lava", "key_before_area1")


def test_joint_check_runs_per_group_of_rules_sharing_aps() -> None:
    wide = [f"a{i}" for i in range(12)]
    rules = [
        ("left", "G(" + " | ".join(wide) + ")"),  # 12 APs
        ("right", "G !(" + " & ".join(f"b{i}" for i in range(12)) + ")"),  # 12 other APs
        ("clash_1", "G c"),
        ("clash_2", "F !c"),
    ]
    cs = ConstraintSet.from_rules(rules)
    assert [[c.name for c in g] for g in cs.components()] == [
        ["left"],
        ["right"],
        ["clash_1", "clash_2"],
    ]
    assert [c.name for c in cs.conflict() or ()] == ["clash_1", "clash_2"]
    ok = ConstraintSet.from_rules(rules[:2])  # 24 APs together: still checked (per group)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert ok.conflict() is None


def test_rule_over_too_many_aps_is_a_located_error(tmp_path: Path) -> None:
    aps = " | ".join(f"p{i}" for i in range(25))
    path = write(tmp_path, f"rules:\n  - name: huge\n    ltl: 'G({aps})'\n")
    cs = ConstraintSet.load(path)
    with pytest.raises(ConstraintError, match=rf"{path}:3:10: rule 'huge': .*at most"):
        cs.validate([f"p{i}" for i in range(25)])


# --- hostile and malformed rule files (issue 13) ------------------------------------------


def _alias_bomb(levels: int = 9) -> str:
    lines = ["a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
    prev = "a"
    for name in "bcdefghijk"[:levels]:
        lines.append(f"{name}: &{name} [{', '.join(['*' + prev] * 9)}]")
        prev = name
    lines += ["rules:", "  - name: boom", f"    ltl: *{prev}"]
    return "\n".join(lines) + "\n"


def test_an_alias_bomb_is_rejected_before_it_expands(tmp_path: Path) -> None:
    path = write(tmp_path, _alias_bomb(), "bomb.yaml")
    with pytest.raises(ConstraintError) as info:
        ConstraintSet.load(path)
    message = str(info.value)
    assert message.startswith(f"{path}:") and "max_alias_nodes" in message
    assert "lol" not in message and len(message) < 400  # nothing expanded into the message


def test_a_small_alias_is_read_and_a_non_string_ltl_is_named_briefly(tmp_path: Path) -> None:
    path = write(tmp_path, "rules:\n  - {name: r, ltl: &f 'G !p'}\n  - {name: s, ltl: *f}\n",
                 "alias.yaml")
    assert ConstraintSet.load(path)["s"].ltl == "G!p"
    path = write(tmp_path, "rules:\n  - name: r\n    ltl: [" + ", ".join(["[a, b, c]"] * 50)
                 + "]\n", "list.yaml")
    with pytest.raises(ConstraintError, match=r"list.yaml:3:10: rule 'r': 'ltl' must be a "
                                              r"string .*got list \[") as info:
        ConstraintSet.load(path)
    assert len(str(info.value)) < 300


@pytest.mark.parametrize("text", ["- " * 5000 + "x\n", "[" * 5000 + "]" * 5000 + "\n",
                                  "rules:\n  - name: r\n    ltl: " + "[" * 5000 + "]" * 5000])
def test_deep_nesting_is_a_clear_error_not_a_recursion_error(tmp_path: Path, text: str) -> None:
    path = write(tmp_path, text, "deep.yaml")
    with pytest.raises(ConstraintError, match=r"deep.yaml:\d+:\d+: .*nested more than 64 "
                                              r"levels deep.*max_depth=N"):
        ConstraintSet.load(path)


def test_a_list_description_is_an_error_not_a_string(tmp_path: Path) -> None:
    path = write(tmp_path, "rules:\n  - name: r\n    ltl: G !p\n    description: [a, b]\n")
    with pytest.raises(ConstraintError, match=r"rules.yaml:4:18: rule 'r': 'description' must "
                                              r"be a string .*got list \['a', 'b'\]"):
        ConstraintSet.load(path)
    path = write(tmp_path, "description: {x: 1}\nrules:\n  - {name: r, ltl: G !p}\n", "d.yaml")
    with pytest.raises(ConstraintError, match=r"d.yaml:1:14: the file's 'description' must be"):
        ConstraintSet.load(path)


def test_a_numeric_name_is_an_error_at_its_position(tmp_path: Path) -> None:
    path = write(tmp_path, "rules:\n  - name: 123\n    ltl: G !p\n")
    with pytest.raises(ConstraintError, match=r"rules.yaml:2:11: rule #0: 'name' must be a "
                                              r"string, got int 123 \(quote it"):
        ConstraintSet.load(path)
    path = write(tmp_path, "rules:\n  - {name: '123', ltl: G !p}\nsets:\n  s: [123]\n", "n.yaml")
    with pytest.raises(ConstraintError, match=r"n.yaml:4:6: set 's' must list rule names "
                                              r"\(strings\), got int 123"):
        ConstraintSet.load(f"{path}:s")


@pytest.mark.parametrize("sets", ["sets: [a, b]", "sets: a", "sets:\n  s: {rules: [r], x: 1}",
                                  "sets:\n  s: {description: d}", "sets:\n  s: nope"])
def test_malformed_sets_are_errors_even_without_naming_a_set(tmp_path: Path, sets: str) -> None:
    path = write(tmp_path, "rules:\n  - {name: r, ltl: G !p}\n" + sets + "\n")
    with pytest.raises(ConstraintError, match=r"rules.yaml:\d+:\d+: .*(sets|set 's')"):
        ConstraintSet.load(path)


def test_lint_reports_a_list_of_sets(tmp_path: Path) -> None:
    from safe_llm_gym.eval.lint import lint_rules

    path = write(tmp_path, "rules:\n  - {name: r, ltl: G !p}\nsets: [a, b]\n")
    findings = lint_rules(path)
    assert [f.level for f in findings] == ["error"]
    assert "rules.yaml:3:7" in str(findings[0]) and "'sets' must map" in str(findings[0])


def test_an_obstacle_region_must_be_a_string(tmp_path: Path) -> None:
    path = write(tmp_path, "obstacles:\n  in_lava: [1]\nrules:\n  - {name: r, ltl: G !in_lava}\n")
    with pytest.raises(ConstraintError, match=r"rules.yaml:2:12: obstacle 'in_lava' must name"):
        ConstraintSet.load(path)


def test_a_set_name_that_cannot_be_referred_to_is_an_error(tmp_path: Path) -> None:
    path = write(tmp_path, "rules:\n  - {name: r, ltl: G !p}\nsets:\n  ':s': [r]\n")
    with pytest.raises(ConstraintError, match=r"rules.yaml:4:9: set name ':s' must be non-empty"):
        ConstraintSet.load(path)
