"""Fuzzing the two doors of hand-written input: the formula parser and the rule-file loader.

Whatever the text, the only outcomes are a result or one of the library's own errors
(``LTLSyntaxError``, ``ConstraintError``, the translation ``BudgetExceeded``), each with a
message that names where -- never a ``RecursionError``, ``TypeError``, ``KeyError`` from deep
inside, or a hang. The time budget per example is the formal core's own (CPU seconds, so a
loaded machine cannot make an example fail) plus a hypothesis deadline far above what any
example needs, there only to turn a hang into a failure.
"""

from __future__ import annotations

import tempfile
import warnings
from datetime import timedelta
from pathlib import Path
from typing import Any

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from safe_llm_gym.eval.lint import lint_rules
from safe_llm_gym.ltl import LTLSyntaxError, diagnose, parse
from safe_llm_gym.ltl.budget import BudgetExceeded
from safe_llm_gym.shield import ConstraintError, ConstraintSet, ConstraintWarning

FUZZ = settings(max_examples=300, deadline=timedelta(seconds=60),
                suppress_health_check=[HealthCheck.too_slow])
CPU_BUDGET = 2.0  # CPU seconds of translation per example

# Characters of formulas (operators of every spelling, AP letters, digits, quotes, brackets)
# and some that are not.
FORMULA_CHARS = "()!~&|^*+-<>=[]/\\\"' \t\nFGXURWMVaxbp01_.tfrueolsé#"
formula_texts = st.one_of(
    st.text(alphabet=FORMULA_CHARS, max_size=60),
    st.lists(st.sampled_from(["G", "F", "X", "!", "(", ")", "a", "b", "c", " U ", " R ", " W ",
                              " M ", " & ", " | ", " -> ", " <-> ", " xor ", "true", "0", "[]",
                              "<>", '"x y"']), max_size=30).map("".join),
    st.text(max_size=40),
)


@FUZZ
@given(formula_texts)
def test_the_parser_returns_a_formula_or_a_located_syntax_error(text: str) -> None:
    try:
        f = parse(text)
    except LTLSyntaxError as err:
        assert 1 <= err.column <= len(text) + 1
        assert "at column" in str(err)
        return
    assert parse(str(f)) is f
    try:
        d = diagnose(f, timeout=CPU_BUDGET)
    except BudgetExceeded as err:
        assert err.limit in ("timeout", "max_states", "max_bytes")
        return
    except ValueError as err:  # more APs than an automaton may have
        assert "at most" in str(err)
        return
    assert d.formula is f


# --- rule files ----------------------------------------------------------------------------

KEYS = ["rules", "sets", "obstacles", "description", "name", "ltl", "x"]
scalars = st.one_of(
    st.none(), st.booleans(), st.integers(-5, 200), st.floats(allow_nan=False, width=16),
    st.sampled_from(["G !a", "a U b", "G(a -> F b)", "F", "!a W b", "r", "s", "", "G !in_lava"]),
    st.text(alphabet=FORMULA_CHARS, max_size=12),
)
documents = st.recursive(
    scalars,
    lambda inner: st.one_of(
        st.lists(inner, max_size=4),
        st.dictionaries(st.sampled_from(KEYS), inner, max_size=4),
    ),
    max_leaves=20,
)


@st.composite
def rule_files(draw: st.DrawFn) -> str:
    """YAML text: a dumped random document, one shaped like a rule file, or raw mutations."""
    kind = draw(st.integers(0, 2))
    if kind == 0:
        return yaml.safe_dump(draw(documents))
    if kind == 1:
        rules = draw(st.lists(st.dictionaries(st.sampled_from(["name", "ltl", "description"]),
                                              scalars, max_size=3), max_size=3))
        doc: dict[str, Any] = {"rules": rules}
        if draw(st.booleans()):
            doc["sets"] = draw(documents)
        if draw(st.booleans()):
            doc["obstacles"] = draw(documents)
        return yaml.safe_dump(doc)
    base = yaml.safe_dump({"rules": [{"name": "r", "ltl": "G !a"}], "sets": {"s": ["r"]}})
    cut = draw(st.integers(0, len(base)))
    noise = draw(st.text(alphabet="&*[]{}:-,'\"!|>#\n ab12", max_size=20))
    return base[:cut] + noise + base[cut:]


@FUZZ
@given(rule_files())
def test_the_loader_returns_rules_or_a_located_constraint_error(text: str) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "fuzz.yaml"
        path.write_text(text, encoding="utf-8")
        try:
            cs = ConstraintSet.load(path)
        except ConstraintError as err:
            assert str(path) in str(err)
            cs = None
        if cs is not None:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", ConstraintWarning)
                try:
                    cs.validate(sorted(cs.aps))
                except ConstraintError as err:
                    assert "rule" in str(err)
        findings = lint_rules(path)
        assert all(f.level in ("error", "warning", "info") for f in findings)
