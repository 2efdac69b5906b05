"""The formal core: LTL formulas, Büchi automata and three-valued (LTL3) monitors.

Nothing here imports gymnasium; numpy is the only dependency.

Contents:

* :func:`parse`, :class:`LTLSyntaxError`, :class:`Formula` and its constructors -- formulas.
* :func:`nnf`, :func:`simplify` -- normal forms.
* :func:`translate`, :class:`Automaton` -- LTL to Büchi automata; HOA v1 in and out.
* :func:`build_monitor`, :class:`Monitor`, :class:`Verdict` -- deterministic minimal LTL3
  monitors; :func:`violation_monitor` -- the automaton of the prefixes that can still
  satisfy a formula (what ``ltl2tgba -M -D`` prints).
* :func:`is_satisfiable`, :func:`is_valid`, :func:`diagnose`, :class:`Diagnosis` -- what a
  rule author needs to know about a rule.
* :class:`BudgetExceeded` -- a translation over its budget (``max_states``, ``timeout``);
  :mod:`~safe_llm_gym.ltl.budget` has the limits, :mod:`~safe_llm_gym.ltl.compose` the exact
  decomposition of conjunctions over disjoint APs that monitors and diagnoses use.

Example:
    >>> m = build_monitor("!grab_salmon W open_microwave")
    >>> m.verdict(m.step_label(m.initial, {"grab_salmon"})).name
    'VIOLATED'
    >>> s = m.step_label(m.initial, {"open_microwave"})
    >>> m.verdict(m.step_label(s, {"grab_salmon"})).name
    'SATISFIED'
"""

from .automaton import Automaton, sccs
from .budget import BudgetExceeded
from .diagnose import Diagnosis, diagnose, is_satisfiable, is_valid
from .formula import (
    FALSE,
    TRUE,
    And,
    Equiv,
    F,
    Formula,
    G,
    Implies,
    M,
    Not,
    Or,
    R,
    U,
    W,
    X,
    Xor,
    ap,
)
from .monitor import Monitor, Verdict, build_monitor, violation_monitor
from .parser import LTLSyntaxError, parse
from .simplify import nnf, simplify
from .translate import translate

__all__ = [
    "Automaton", "sccs", "BudgetExceeded", "Diagnosis", "diagnose", "is_satisfiable", "is_valid",
    "FALSE", "TRUE", "And", "Equiv", "F", "Formula", "G", "Implies", "M", "Not", "Or", "R",
    "U", "W", "X", "Xor", "ap", "Monitor", "Verdict", "build_monitor", "violation_monitor",
    "LTLSyntaxError", "parse", "nnf", "simplify", "translate",
]
