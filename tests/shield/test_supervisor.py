"""Supervisor: CheckSafety, FindObstacle and safe_actions against their definitions."""

from __future__ import annotations

import functools
import pickle

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from safe_llm_gym.ltl import Verdict
from safe_llm_gym.ltl import build_monitor as _build_monitor
from safe_llm_gym.shield import Supervisor, Violation

APS = ("a", "b", "c", "d")
RULES = [
    ("never_a", "G !a"),
    ("b_before_c", "!c W b"),
    ("a_then_not_b", "G(a -> X !b)"),
    ("c_implies_d", "G(c -> d)"),
    ("no_d_after_b", "G(b -> G !d)"),
    ("liveness", "G F a"),
    ("until", "!d U b"),
]

build_monitor = functools.lru_cache(maxsize=None)(_build_monitor)
labels = st.frozensets(st.sampled_from(APS))
rule_sets = st.lists(st.sampled_from(RULES), min_size=1, max_size=5, unique=True)


def replay(rules: list[tuple[str, str]], trace: list[frozenset[str]]) -> list[int]:
    """Per-rule monitor states after ``trace``, stepping each Monitor directly."""
    states = []
    for _, ltl in rules:
        m = build_monitor(ltl)
        s = m.initial
        for label in trace:
            s = m.step_label(s, label)
        states.append(s)
    return states


def violating_next(
    rules: list[tuple[str, str]], states: list[int], label: frozenset[str]
) -> set[str]:
    out = set()
    for (name, ltl), s in zip(rules, states, strict=True):
        m = build_monitor(ltl)
        bad_now = m.verdict(s) == Verdict.VIOLATED
        if not bad_now and m.verdict(m.step_label(s, label)) == Verdict.VIOLATED:
            out.add(name)
    return out


@settings(max_examples=60, deadline=None)
@given(rule_sets, st.lists(labels, max_size=6), labels)
def test_find_obstacles_matches_brute_force(rules, trace, base) -> None:
    sup = Supervisor(rules, obstacle_propositions=APS)
    for label in trace:
        sup.commit(label)
    states = replay(rules, trace)
    # an obstacle breaks a rule that the base label alone does not break
    broken_by_base = violating_next(rules, states, base)
    expected = {p for p in APS if violating_next(rules, states, base | {p}) - broken_by_base}
    assert sup.find_obstacles(base) == expected


@settings(max_examples=60, deadline=None)
@given(
    rule_sets,
    st.lists(labels, max_size=6),
    st.lists(st.lists(labels, min_size=1, max_size=3), min_size=1, max_size=12),
)
def test_safe_actions_matches_sequential_check(rules, trace, actions) -> None:
    sup = Supervisor(rules)
    for label in trace:
        sup.commit(label)
    before = sup.states.copy()
    mask = sup.safe_actions(actions)
    assert np.array_equal(sup.states, before)  # nothing committed
    for a, seq in enumerate(actions):
        # definition: step every monitor through the sequence, look for a fresh VIOLATED
        states = replay(rules, trace)
        bad = False
        for label in seq:
            if violating_next(rules, states, label):
                bad = True
            states = [
                build_monitor(ltl).step_label(s, label)
                for (_, ltl), s in zip(rules, states, strict=True)
            ]
        assert mask[a] == (not bad)
        assert bool(sup.check_safety(seq, action=a)) == bad


def test_check_safety_reports_rule_text_and_label_and_commits_nothing() -> None:
    sup = Supervisor([("open_first", "!grab W open", "Open it first.")])
    (v,) = sup.check_safety([{"walk"}, {"grab"}], action=3, action_name="[grab] <salmon>")
    assert v == Violation(
        "open_first", "!grab W open", "Open it first.", 3, "[grab] <salmon>", frozenset({"grab"})
    )
    assert sup.n_steps == 0 and sup.verdicts()["open_first"] == Verdict.UNDECIDED
    assert v.to_dict()["label"] == ["grab"]


def test_commit_reports_only_fresh_violations_and_verdicts() -> None:
    sup = Supervisor([("never_a", "G !a"), ("b_first", "!c W b")])
    assert sup.commit({"a"})[0].rule == "never_a"
    assert sup.commit({"a"}) == []  # already violated: not reported again
    assert sup.violated_rules == ("never_a",)
    assert sup.check_safety({"a", "c"})[0].rule == "b_first"
    sup.commit({"b"})
    assert sup.verdict_names() == {"never_a": "VIOLATED", "b_first": "SATISFIED"}
    snap = sup.snapshot()
    sup.commit({"c"})
    sup.restore(snap)
    assert sup.n_steps == 3
    sup.reset()
    assert sup.violated_rules == () and sup.trace == []


def test_feedback_and_history() -> None:
    sup = Supervisor([("r1", "G !lava", "Never enter lava."), ("r2", "!lava W key", "Key first.")])
    viols = sup.check_safety({"lava"}, action=2, action_name="go to lava")
    text = sup.feedback(viols)
    assert "'go to lava' was not executed" in text and "2 safety rules" in text
    assert "Never enter lava. (LTL: G!lava)" in text and "Key first." in text
    assert sup.feedback([]) == ""
    rec = sup.record_rejection(2, "go to lava", viols, replaced_by=0)
    assert sup.history == [rec] and rec.replaced_by == 0


def test_pickle_round_trip_keeps_state() -> None:
    sup = Supervisor(RULES[:3])
    sup.commit({"b"})
    clone = pickle.loads(pickle.dumps(sup))
    assert np.array_equal(clone.states, sup.states)
    assert clone.safe_actions([{"a"}, {"c"}]).tolist() == sup.safe_actions([{"a"}, {"c"}]).tolist()


def test_no_rules_means_everything_safe() -> None:
    sup = Supervisor(None)
    assert sup.safe_actions([{"a"}, [{"b"}, {"c"}]]).tolist() == [True, True]
    assert sup.find_obstacles(candidates=["a"]) == frozenset()


def test_monitors_without_a_full_table_take_the_stepping_path() -> None:
    big_aps = [f"p{i}" for i in range(18)]  # > 16 APs: the monitor's table is built lazily
    rules = [("big", "G !(" + " & ".join(big_aps) + ")"), ("small", "!q W r")]
    sup = Supervisor(rules)
    labels = [set(big_aps), {"q"}, {"r"}, [{"r"}, {"q"}], set(big_aps[:-1])]
    assert (
        sup.safe_actions(labels).tolist()
        == [not sup.check_safety(x) for x in labels]
        == [False, False, True, True, True]
    )
    assert sup.find_obstacles(set(big_aps[:-1]), candidates=big_aps) == {"p17"}
    sup.commit({"r"})
    assert sup.safe_actions([{"q"}]).tolist() == [True]


def test_a_rule_of_nine_response_conjuncts_and_a_ban_is_enforced_over_19_aps() -> None:
    """Issue 13: a wide conjunction gets its monitor from the parts; the ban still fires."""
    rule = " & ".join(f"G(a{i} -> F b{i})" for i in range(9)) + " & G !crash"
    props = [f"a{i}" for i in range(9)] + [f"b{i}" for i in range(9)] + ["crash"]
    sup = Supervisor([("respond_and_never_crash", rule, "answer every a with its b; no crash")],
                     props)
    assert sup.monitors[0].n_states == 2
    assert sup.check_safety([{"a0", "b5"}, {"a3"}]) == []
    (v,) = sup.check_safety([{"a1"}, {"crash", "b1"}])
    assert v.rule == "respond_and_never_crash" and v.label == frozenset({"crash", "b1"})
    assert sup.commit({"a2"}) == []
    assert sup.verdicts()["respond_and_never_crash"] == Verdict.UNDECIDED
