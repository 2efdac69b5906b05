"""Interchange formats of automata: Hanoi Omega-Automata (HOA v1) and Graphviz DOT.

The public face of the four HOA modules: :mod:`~safe_llm_gym.ltl.hoa_write` writes,
:mod:`~safe_llm_gym.ltl.hoa_lex` cuts text into tokens, :mod:`~safe_llm_gym.ltl.hoa_parse`
reads the grammar and :mod:`~safe_llm_gym.ltl.hoa_build` assembles the automaton. Import from
here.

Contents:

* :func:`to_hoa` -- an :class:`~safe_llm_gym.ltl.automaton.Automaton` as HOA v1 text, laid out
  as Spot's ``ltl2tgba`` prints it (explicit edge labels, state- or transition-based marks).
* :func:`from_hoa` -- read exactly one automaton from HOA v1 text.
* :func:`iter_hoa` / :func:`from_hoa_all` -- read a stream of automata (``ltl2tgba -F`` prints
  them one after another; an automaton cut short by ``--ABORT--`` is skipped).
* :func:`to_dot` -- an automaton in Graphviz DOT.
* :class:`HOASyntaxError` -- raised on bad HOA text; names the source, line and column and says
  what was expected there.

The reader implements the HOA v1 grammar (http://adl.github.io/hoaf/): header items in any
order, nested ``/* */`` comments, C-like quoted strings, several ``Start:`` lines (several
initial states), ``AP:``, ``Alias:`` (``@name``), ``Acceptance:``, ``acc-name:``, ``tool:``,
``name:``, ``properties:`` and unknown lower-case headers (ignored); a body with state labels or
explicit edge labels (Boolean expressions over AP numbers, aliases, ``t``, ``f``, ``!``, ``&``,
``|`` and parentheses) or implicit labels, state-based or transition-based acceptance marks.
Supported acceptance conditions are the ones an :class:`Automaton` represents: ``t`` (every run
accepts), ``f`` (none does) and conjunctions of ``Inf(i)`` (Büchi, generalized Büchi).
Alternation (``Start: 0&1``, an edge to ``1&2``), ``Fin``, complemented sets and disjunctions
are rejected with an error saying so. ``HOA: v1.1`` is read too (negated properties).

Example:
    >>> from safe_llm_gym.ltl.guards import Alphabet
    >>> from safe_llm_gym.ltl.automaton import Automaton
    >>> ab = Alphabet(1)
    >>> p = ab.literal(0)
    >>> gfa = Automaton(("a",), [[(p, 0, 1), (ab.negated(0), 0, 0)]], (0,), name="GFa")
    >>> print(to_hoa(gfa))
    HOA: v1
    name: "GFa"
    States: 1
    Start: 0
    AP: 1 "a"
    acc-name: Buchi
    Acceptance: 1 Inf(0)
    properties: trans-labels explicit-labels trans-acc complete deterministic
    --BODY--
    State: 0
    [0] 0 {0}
    [!0] 0
    --END--
    >>> back = from_hoa(to_hoa(gfa))
    >>> back.accepts_lasso([], [{"a"}]), back.accepts_lasso([], [set()])
    (True, False)
    >>> from_hoa("HOA: v1 States: x", source="gfa.hoa")
    Traceback (most recent call last):
    ...
    safe_llm_gym.ltl.hoa_lex.HOASyntaxError: gfa.hoa:1:17: expected the number of states (an \
integer) after 'States:', got 'x'
      HOA: v1 States: x
                      ^
"""

from __future__ import annotations

from .hoa_lex import HOASyntaxError
from .hoa_parse import from_hoa, from_hoa_all, iter_hoa
from .hoa_write import to_dot, to_hoa

__all__ = ["HOASyntaxError", "from_hoa", "from_hoa_all", "iter_hoa", "to_dot", "to_hoa"]
