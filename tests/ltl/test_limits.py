"""Limits on hostile formulas, checked before the work they protect (issue 13, item 3).

No test here asserts on time: each input is one that, unchecked, ran for minutes or
exhausted the stack; now it must end in the library's own error naming the limit and how to
raise it (or, for the linear parser, in the right result).
"""

from __future__ import annotations

import pytest

from safe_llm_gym.ltl import LTLSyntaxError, build_monitor, diagnose, parse, translate
from safe_llm_gym.ltl import budget as ltl_budget
from safe_llm_gym.ltl.budget import Budget, BudgetExceeded
from safe_llm_gym.ltl.parser import MAX_TOKENS, MAX_X_DEPTH
from safe_llm_gym.shield import ConstraintError, ConstraintSet


def test_a_flat_conjunction_of_thousands_of_aps_is_one_node() -> None:
    f = parse(" & ".join(f"a{i}" for i in range(2400)))
    assert f.kind == "and" and len(f.children) == 2400
    g = parse(" | ".join(f"(a{i} & b{i})" for i in range(800)))
    assert g.kind == "or" and len(g.children) == 800


def test_a_conjunction_of_ten_thousand_aps_is_rejected_by_the_tokenizer() -> None:
    text = " & ".join(f"a{i}" for i in range(10_000))
    with pytest.raises(LTLSyntaxError, match=rf"at most {MAX_TOKENS} tokens.*max_tokens=N") as e:
        parse(text)
    assert len(str(e.value)) < 600  # the text is excerpted, not repeated whole
    assert parse(text, max_tokens=30_000).kind == "and"


def test_long_texts_and_deep_x_chains_are_rejected_with_the_limit() -> None:
    with pytest.raises(LTLSyntaxError, match=r"at most 100000 characters.*max_chars=N"):
        parse('"' + "x" * 200_000 + '"')
    with pytest.raises(LTLSyntaxError, match=rf"at most {MAX_X_DEPTH} nested 'X'.*max_x_depth"):
        parse("X" * 299 + "p")
    with pytest.raises(LTLSyntaxError, match=r"nested 'X'") as e:
        parse("G(a -> " + "X(b & " * (MAX_X_DEPTH + 1) + "c" + ")" * (MAX_X_DEPTH + 2))
    assert e.value.column > 1
    assert parse("X" * MAX_X_DEPTH + "p").size == MAX_X_DEPTH + 1
    assert parse("X" * 60 + "p", max_x_depth=60).size == 61


def test_a_long_xor_chain_is_a_depth_error_and_a_short_one_a_size_error() -> None:
    with pytest.raises(LTLSyntaxError, match="nested at most 300 operators deep"):
        parse(" xor ".join(["a", "X b", "c"][i % 3] for i in range(1500)))
    chain = parse(" xor ".join(["a", "X b", "c"][i % 3] for i in range(30)))
    with pytest.raises(BudgetExceeded, match=r"negation normal form of more than 20000 nodes"):
        diagnose(chain)


def test_an_exponential_rule_stops_at_the_state_budget() -> None:
    f = "G(p -> X X X X X X X X X X q)"  # 2**10 states
    with pytest.raises(BudgetExceeded, match=r"max_states=200 automaton states.*--max-states"):
        translate(f, max_states=200)
    with pytest.raises(BudgetExceeded, match=r"max_states=200"):
        build_monitor(f, max_states=200)
    with pytest.raises(BudgetExceeded, match=r"timeout=0.2 CPU seconds.*--timeout SECONDS") as e:
        diagnose(f, timeout=0.2)  # needs far more than 0.2 CPU s
    assert e.value.limit == "timeout"


def test_the_budget_error_names_the_rule() -> None:
    cs = ConstraintSet.from_rules([("late", "G(p -> X X X X X X X X X X q)", "q ten steps on")])
    with ltl_budget.scope("rules", max_states=200), pytest.raises(
        ConstraintError, match=r"rule 'late': translating .* max_states=200"
    ):
        cs.validate(["p", "q"])


@pytest.mark.parametrize("kwargs", [{"max_states": 0}, {"timeout": -1}, {"timeout": True},
                                    {"max_bytes": 1.5}])
def test_budget_limits_must_be_positive(kwargs: dict[str, object]) -> None:
    with pytest.raises(ValueError, match="must be a positive"):
        Budget("f", **kwargs)  # type: ignore[arg-type]
