"""Conjunctions over disjoint APs, taken apart: the same monitors and diagnoses as the whole.

The oracle is the library's own monolithic construction (``compositional=False``), itself
checked against the lasso oracle in test_monitor.py and test_diagnose.py; the laws are exact,
so the two must agree on every formula.
"""

from __future__ import annotations

from collections import deque

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from safe_llm_gym.ltl import And, Monitor, Verdict, build_monitor, diagnose, parse, translate
from safe_llm_gym.ltl.budget import BudgetExceeded
from safe_llm_gym.ltl.compose import components
from safe_llm_gym.ltl.diagnose import is_satisfiable

from .strategies import formulas

RANDOM = settings(max_examples=60, deadline=None)
WHOLE = 600.0  # seconds allowed to the monolithic oracle (a test must not depend on speed)

# Three groups over disjoint APs; a group may still use only some of its APs. Small, since
# the monolithic oracle is exponential in the whole formula.
conjunctions = st.tuples(
    formulas(("a", "b"), max_leaves=3),
    formulas(("c", "d"), max_leaves=3),
    formulas(("e",), max_leaves=2),
).map(lambda parts: And(*parts))


def equivalent(m1: Monitor, m2: Monitor) -> str | None:
    """None when the two monitors give the same verdict after every word, else a witness."""
    assert m1.aps == m2.aps
    start = (m1.initial, m2.initial)
    seen = {start: ()}
    queue = deque([start])
    while queue:
        q1, q2 = queue.popleft()
        word = seen[(q1, q2)]
        if m1.verdict(q1) != m2.verdict(q2):
            return f"after letters {word}: {m1.verdict(q1)} vs {m2.verdict(q2)}"
        for x in range(1 << len(m1.aps)):
            nxt = (m1.step(q1, x), m2.step(q2, x))
            if nxt not in seen:
                seen[nxt] = (*word, x)
                queue.append(nxt)
    return None


@RANDOM
@given(conjunctions)
def test_components_partition_the_conjuncts_by_aps(f: object) -> None:
    parts = components(f)  # type: ignore[arg-type]
    assert And(*parts) is f
    for i, p in enumerate(parts):
        for q in parts[i + 1:]:
            assert not p.aps & q.aps


@RANDOM
@given(conjunctions)
def test_compositional_monitor_is_the_minimal_monitor(f: object) -> None:
    whole = build_monitor(f, compositional=False, timeout=WHOLE)  # type: ignore[arg-type]
    parts = build_monitor(f)  # type: ignore[arg-type]
    assert parts.n_states == whole.n_states  # both minimal: isomorphic
    assert equivalent(parts, whole) is None


@RANDOM
@given(conjunctions)
def test_compositional_diagnosis_is_the_whole_diagnosis(f: object) -> None:
    whole = diagnose(f, compositional=False, timeout=WHOLE)  # type: ignore[arg-type]
    parts = diagnose(f)  # type: ignore[arg-type]
    assert parts == whole
    assert is_satisfiable(f) == whole.satisfiable  # type: ignore[arg-type]


def test_constant_parts_drop_out() -> None:
    undecided = build_monitor("G F a & G !b")  # G F a: one UNDECIDED state
    assert undecided.n_states == 2
    assert undecided.verdict(undecided.step_label(undecided.initial, {"b"})) == Verdict.VIOLATED
    assert build_monitor("G F a & (b U c)").reachable_verdicts() == {
        Verdict.UNDECIDED, Verdict.VIOLATED}  # never SATISFIED: G F a stays open
    dead = build_monitor("G F a & F b & G !b")  # the second group is unsatisfiable
    assert dead.n_states == 1 and dead.verdict(0) == Verdict.VIOLATED


TEN = " & ".join(f"G(a{i} -> F b{i})" for i in range(10))


def test_ten_response_rules_have_a_one_state_monitor() -> None:
    m = build_monitor(TEN)
    assert len(m.aps) == 20 and m.n_states == 1 and m.verdict(0) == Verdict.UNDECIDED
    assert m.run([{"a3"}, {"a3", "b7"}, set()]) == 0
    d = diagnose(TEN)
    assert d.satisfiable and not d.valid and not d.can_be_violated
    assert "recurrence" in d.classes and "safety" not in d.classes
    assert any("no finite run can violate" in w for w in d.warnings)


def test_a_safety_part_still_fires_among_nineteen_aps() -> None:
    f = " & ".join(f"G(a{i} -> F b{i})" for i in range(9)) + " & G !crash"
    m = build_monitor(f)
    assert len(m.aps) == 19 and m.n_states == 2
    s = m.step_label(m.initial, {"a0", "b4"})
    assert m.verdict(s) == Verdict.UNDECIDED
    assert m.verdict(m.step_label(s, {"crash"})) == Verdict.VIOLATED
    assert diagnose(f).can_be_violated


def test_translating_the_ten_rules_stops_with_the_budget_error() -> None:
    # 20 APs: a guard is 128 KiB, so the guard memory runs out first
    with pytest.raises(BudgetExceeded, match=r"max_bytes=268435456 bytes .*20 APs") as info:
        translate(TEN)
    assert info.value.limit == "max_bytes" and "G(a0 -> Fb0)" in str(info.value)
    eight = " & ".join(f"G(a{i} -> F b{i})" for i in range(8))
    with pytest.raises(BudgetExceeded, match=r"max_states=50 .*--max-states N") as info:
        translate(eight, max_states=50)
    assert info.value.limit == "max_states"


def test_connected_conjuncts_stay_one_group() -> None:
    f = parse("G(a -> F b) & G(b -> F c) & G !d")
    assert [str(p) for p in components(f)] == ["G!d", "G(a -> Fb) & G(b -> Fc)"]
    assert components(parse("a U b")) == [parse("a U b")]


def test_more_aps_than_one_monitor_holds_is_an_error_for_diagnosis_too() -> None:
    eleven = " & ".join(f"G(a{i} -> F b{i})" for i in range(11))  # 22 APs
    for analyse in (diagnose, build_monitor):
        with pytest.raises(ValueError, match="at most 20 atomic propositions, got 22"):
            analyse(eleven)
