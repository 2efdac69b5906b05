"""Spot (PyPI ``spottl``, module ``spot``) as an independent oracle for the translator.

On formulas that hypothesis generates, and on the benchmark patterns:

* our Büchi automaton (read into Spot from our HOA) and Spot's automaton of the same formula
  are language-equivalent (Spot decides it with products against complements);
* our violation monitor has the language and the number of states of Spot's minimal
  deterministic monitor (:func:`spot_prefix_monitor`);
* every state of our LTL3 monitor has the verdict Spot's monitors give its access word:
  VIOLATED iff Spot's monitor of ``f`` has no run on it, SATISFIED iff Spot's monitor of
  ``!f`` has none.

Skipped only where the ``spottl`` wheel cannot be imported (it is in the ``test`` extra).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

import pytest
from hypothesis import given, settings

from safe_llm_gym.ltl import (
    Formula,
    Verdict,
    build_monitor,
    parse,
    translate,
    violation_monitor,
)

from .omega import label_of, monitor_states
from .strategies import formulas

spot = pytest.importorskip("spot", reason="the spottl wheel cannot be imported here")
buddy = pytest.importorskip("buddy", reason="the spottl wheel cannot be imported here")

ORACLE = settings(max_examples=150, deadline=None)
BUDGET = {"timeout": 600.0}  # generous: a test must not depend on speed


def spot_formula(f: Formula) -> Any:
    return spot.formula(str(f))


def spot_prefix_monitor(g: Any) -> Any:
    """Spot's minimal deterministic monitor of the prefixes of ``g``'s models: its Büchi
    automaton with the SCCs that reach no acceptance removed, every state made accepting,
    then ``minimize_monitor``. (``spot.translate(g, "monitor", "det")`` alone is not exact:
    for ``GFb & (a xor Fb)`` it keeps a ``G!b`` state whose suffix language is empty, and
    accepts the prefix ``{a}``, which no model of the formula starts with.)"""
    aut = spot.scc_filter(spot.translate(g, "BA"), True)
    aut.set_acceptance(0, spot.acc_code.t())
    aut.prop_state_acc(True)
    return spot.minimize_monitor(aut)


def counterexample(ours: Any, theirs: Any) -> str:
    word = ours.exclusive_word(theirs)
    return "none" if word is None else str(word)


def has_run(aut: Any, word: Sequence[Iterable[str]]) -> bool:
    """Whether Spot's deterministic monitor ``aut`` has a run on the finite ``word`` that can
    go on forever (its states all can, except the lone edgeless state of an empty language)."""
    bdict = aut.get_dict()
    variables = [(str(ap), buddy.bdd_ithvar(bdict.varnum(ap))) for ap in aut.ap()]
    state = aut.get_init_state_number()
    for label in word:
        names = set(label)
        letter = buddy.bddtrue
        for name, var in variables:
            letter = buddy.bdd_and(letter, var if name in names else buddy.bdd_not(var))
        for edge in aut.out(state):
            if buddy.bdd_and(edge.cond, letter) != buddy.bddfalse:
                state = edge.dst
                break
        else:
            return False
    return any(True for _ in aut.out(state))


def check_buchi(f: Formula) -> None:
    ours = spot.automaton(translate(f, **BUDGET).to_hoa())
    theirs = spot.translate(spot_formula(f), "BA")
    assert spot.are_equivalent(ours, theirs), (
        f"{f}: our Büchi automaton and Spot's differ, e.g. on {counterexample(ours, theirs)}")


def check_violation_monitor(f: Formula) -> None:
    vm = violation_monitor(f, **BUDGET)
    ours = spot.automaton(vm.to_hoa())
    theirs = spot_prefix_monitor(spot_formula(f))
    assert spot.are_equivalent(ours, theirs), (
        f"{f}: our violation monitor and Spot's differ, e.g. on {counterexample(ours, theirs)}")
    assert vm.n_states == theirs.num_states(), f"{f}: ours is not minimal"


def check_ltl3_monitor(f: Formula) -> None:
    m = build_monitor(f, **BUDGET)
    good = spot_prefix_monitor(spot_formula(f))
    bad = spot_prefix_monitor(spot.formula.Not(spot_formula(f)))
    for state, access in monitor_states(m).items():
        word = [label_of(m.aps, x) for x in access]
        if not has_run(good, word):
            expected = Verdict.VIOLATED
        elif not has_run(bad, word):
            expected = Verdict.SATISFIED
        else:
            expected = Verdict.UNDECIDED
        assert m.verdict(state) == expected, f"{f}: after {word} ours {m.verdict(state)}"


@ORACLE
@given(formulas(max_leaves=7))
def test_buchi_automata_are_equivalent_to_spots(f: Formula) -> None:
    check_buchi(f)


@ORACLE
@given(formulas(max_leaves=7))
def test_violation_monitors_are_spots_minimal_monitors(f: Formula) -> None:
    check_violation_monitor(f)


@pytest.mark.slow
@ORACLE
@given(formulas(max_leaves=7))
def test_ltl3_verdicts_are_spots(f: Formula) -> None:
    check_ltl3_monitor(f)


@pytest.mark.slow
@ORACLE
@given(formulas(("a", "b"), max_leaves=4), formulas(("c", "d"), max_leaves=4))
def test_compositional_monitors_of_disjoint_conjunctions_are_spots(f: Formula,
                                                                   g: Formula) -> None:
    check_ltl3_monitor(f & g)


@pytest.mark.slow
def test_the_benchmark_patterns_against_spot(pattern_texts: list[str]) -> None:
    from safe_llm_gym.ltl import parse

    for i, text in enumerate(pattern_texts, start=1):
        f = parse(text, source=f"patterns.ltl:{i}")
        check_buchi(f)
        check_violation_monitor(f)


def test_a_formula_where_spots_monitor_option_is_not_exact() -> None:
    """Found by hypothesis: after ``{a}`` no model of ``GFb & (a xor Fb)`` is possible (``a``
    asks for ``G!b``, which ``GFb`` forbids); ours says VIOLATED, as the exact oracle does."""
    f = parse("GFb & (a xor Fb)")
    check_violation_monitor(f)
    check_ltl3_monitor(f)
