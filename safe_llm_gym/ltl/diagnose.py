"""What a rule author needs to know about a formula before using it as a safety rule.

Contents:

* :func:`is_satisfiable`, :func:`is_valid` -- emptiness checks on the Büchi automata.
* :func:`diagnose` -- a :class:`Diagnosis`: satisfiable, valid, whether a finite run can
  violate or satisfy the rule, its class in the Manna–Pnueli hierarchy, and messages.
* :func:`syntactic_classes` -- the syntactic classes of a formula (cheap, conservative).

A shield only acts on *bad prefixes*: a rule with none (``G F p``, ``F p``) can never be
VIOLATED at run time. ``safety`` and ``guarantee`` are decided exactly (a formula is a safety
property iff every word whose prefixes all stay alive satisfies it); ``obligation``,
``recurrence`` and ``persistence`` are decided syntactically (Chang, Manna, Pnueli 1992), so a
formula outside the syntactic class may still belong to it semantically.

Example:
    >>> d = diagnose("G F p")
    >>> d.can_be_violated, sorted(d.classes)
    (False, ['reactivity', 'recurrence'])
    >>> print(d.messages[0][1].splitlines()[0])
    no finite run can violate 'GFp': it has no bad prefix, so the shield can never enforce it.
    >>> diagnose("p & !p").messages[0][0]
    'error'
    >>> sorted(diagnose("!grab W open").classes)
    ['obligation', 'persistence', 'reactivity', 'recurrence', 'safety']
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

from . import budget as _budget
from .automaton import Automaton, Edge
from .compose import components
from .formula import Formula, Not
from .guards import Alphabet
from .monitor import Verdict, ltl3_monitor_of, violation_monitor_of
from .parser import parse
from .simplify import nnf
from .translate import translate
from .worklist import Worklist

__all__ = ["Diagnosis", "diagnose", "is_satisfiable", "is_valid", "syntactic_classes"]

CLASSES = ("safety", "guarantee", "obligation", "recurrence", "persistence", "reactivity")


def is_satisfiable(
    formula: Formula | str, *, max_states: int | None = None, timeout: float | None = None
) -> bool:
    """Whether some infinite word satisfies ``formula`` (budget as for ``translate``).

    A conjunction of groups over disjoint APs is satisfiable iff every group is, so each
    group is translated on its own (:func:`~safe_llm_gym.ltl.compose.components`).
    """
    f = parse(formula)
    with _budget.scope(f, max_states, timeout):
        return all(
            not translate(part, acceptance="generalized").is_empty() for part in components(f)
        )


def is_valid(
    formula: Formula | str, *, max_states: int | None = None, timeout: float | None = None
) -> bool:
    """Whether every infinite word satisfies ``formula`` (budget as for ``translate``)."""
    return not is_satisfiable(Not(parse(formula)), max_states=max_states, timeout=timeout)


@lru_cache(maxsize=4096)
def _flags(f: Formula) -> tuple[bool, bool, bool, bool, bool]:
    """(safety, guarantee, obligation, recurrence, persistence) syntactic flags of NNF ``f``."""
    k = f.kind
    if k in ("tt", "ff", "ap", "not"):
        return (True, True, True, True, True)
    if k in ("and", "or"):
        flags = [_flags(c) for c in f.children]
        return tuple(all(x[i] for x in flags) for i in range(5))  # type: ignore[return-value]
    if k == "X":
        return _flags(f.children[0])
    if k == "F":
        _, c, _, _, p = _flags(f.children[0])
        return (False, c, c, c, p)
    if k == "G":
        s, _, _, r, _ = _flags(f.children[0])
        return (s, False, s, r, s)
    a, b = (_flags(c) for c in f.children)
    if k in ("U", "M"):  # a M b == b U (a & b): same class rules as U with b weaker
        if k == "M":
            a, b = b, tuple(x and y for x, y in zip(a, b, strict=False))  # type: ignore[assignment]
        return (False, a[1] and b[1], a[2] and b[1], a[3] and b[1], a[4] and b[4])
    if k in ("R", "W"):  # a W b == b R (a | b)
        if k == "W":
            a, b = b, tuple(x and y for x, y in zip(a, b, strict=False))  # type: ignore[assignment]
        return (a[0] and b[0], False, a[2] and b[0], a[3] and b[3], a[4] and b[0])
    raise AssertionError(f"unexpected kind {k!r} in NNF")


def syntactic_classes(formula: Formula | str) -> frozenset[str]:
    """The classes of the temporal hierarchy that ``formula`` syntactically belongs to."""
    s, c, o, r, p = _flags(nnf(parse(formula)))
    names = {"reactivity"}
    if s:
        names |= {"safety", "obligation", "recurrence", "persistence"}
    if c:
        names |= {"guarantee", "obligation", "recurrence", "persistence"}
    if o:
        names |= {"obligation", "recurrence", "persistence"}
    if r:
        names.add("recurrence")
    if p:
        names.add("persistence")
    return frozenset(names)


def _product_empty(prefixes: Automaton, aut: Automaton) -> bool:
    """Whether no word has all prefixes in ``prefixes`` (a deterministic, all-accepting
    automaton) and is accepted by ``aut``."""
    work = Worklist((prefixes.initial[0], q) for q in aut.initial)
    edges: list[list[Edge]] = []
    for p, q in work:
        edges.append([
            (g, work.id((d1, d2)), m)
            for g1, d1, _ in prefixes.edges[p]
            for g2, d2, m in aut.edges[q]
            if (g := g1 & g2)
        ])
    if not work.keys:
        return True
    product = Automaton(aut.aps, edges, tuple(range(len(aut.initial))), aut.n_acc)
    return product.is_empty()


def _is_safety(f: Formula, pos: Automaton, neg: Automaton) -> bool:
    """Whether ``f`` is a safety property, given automata of ``f`` and ``!f``: every word whose
    prefixes all stay alive satisfies ``f``."""
    prefixes = violation_monitor_of(f, pos)
    if prefixes.n_states == 1 and not prefixes.edges[0]:
        return True  # unsatisfiable: false is a safety property
    return _product_empty(prefixes, neg)


@dataclass(frozen=True)
class Diagnosis:
    """The diagnostics of one formula.

    :ivar formula: the formula.
    :ivar satisfiable: some infinite word satisfies it.
    :ivar valid: every infinite word satisfies it.
    :ivar can_be_violated: some finite prefix is bad (the monitor can say VIOLATED).
    :ivar can_be_satisfied: some finite prefix is good (the monitor can say SATISFIED).
    :ivar classes: its classes in the temporal hierarchy (``safety``, ``guarantee``,
        ``obligation``, ``recurrence``, ``persistence``, ``reactivity``).
    :ivar messages: ``(level, text)`` pairs; level ``"error"`` (unusable as a rule),
        ``"warning"`` (probably not what was meant) or ``"info"``.
    """

    formula: Formula
    satisfiable: bool
    valid: bool
    can_be_violated: bool
    can_be_satisfied: bool
    classes: frozenset[str]
    messages: list[tuple[str, str]] = field(default_factory=list)

    @property
    def errors(self) -> list[str]:
        """The texts of the error messages."""
        return [t for level, t in self.messages if level == "error"]

    @property
    def warnings(self) -> list[str]:
        """The texts of the warning messages."""
        return [t for level, t in self.messages if level == "warning"]

    @property
    def most_specific_class(self) -> str:
        """The lowest class of the hierarchy the formula is known to belong to."""
        for name in CLASSES:
            if name in self.classes:
                return name
        return "reactivity"


_HINT = (
    "Restate it as the safety property you mean: for 'a before b' write '!b W a', "
    "for 'never p' write 'G !p', for 'p only after q' write '!p W q'."
)


def diagnose(
    formula: Formula | str,
    *,
    max_states: int | None = None,
    timeout: float | None = None,
    compositional: bool = True,
) -> Diagnosis:
    """Diagnose ``formula`` as a safety rule (see the module docstring).

    The limits are those of :func:`~safe_llm_gym.ltl.translate`, for the whole diagnosis.
    With ``compositional`` (the default) a top-level conjunction of groups over disjoint APs
    is diagnosed from the groups' own diagnoses, exactly: over disjoint APs the conjunction
    is satisfiable (valid) iff every group is, can be violated iff some group can, can be
    satisfied iff every group can, and -- when satisfiable -- is a safety (guarantee)
    property iff every group is. ``False`` translates the whole formula.

    :raises LTLSyntaxError: the text does not parse.
    :raises BudgetExceeded: (a ``ValueError``) the diagnosis needs more than its budget.
    """
    f = parse(formula)
    Alphabet(len(f.aps))  # the monitor needs one alphabet over all the APs: check it fits
    with _budget.scope(f, max_states, timeout):
        parts = components(f) if compositional else [f]
        if len(parts) == 1:
            return _diagnose(f)
        return _compose([_diagnose(p) for p in parts], f)


def _diagnose(f: Formula) -> Diagnosis:
    aps = tuple(sorted(f.aps))
    pos = translate(f, acceptance="generalized", aps=aps)
    neg = translate(Not(f), acceptance="generalized", aps=aps)
    satisfiable = not pos.is_empty()
    valid = neg.is_empty()
    verdicts = ltl3_monitor_of(f, pos, neg).reachable_verdicts()
    return _diagnosis(
        f, satisfiable, valid, Verdict.VIOLATED in verdicts, Verdict.SATISFIED in verdicts,
        _is_safety(f, pos, neg), _is_safety(Not(f), neg, pos),
    )


def _compose(parts: list[Diagnosis], f: Formula) -> Diagnosis:
    """The diagnosis of ``f``, the conjunction of groups over disjoint APs diagnosed as
    ``parts`` (see :func:`diagnose` for why each line is exact)."""
    satisfiable = all(d.satisfiable for d in parts)
    if not satisfiable:  # the monitor is one VIOLATED state; false is safety and guarantee
        return _diagnosis(f, False, False, True, False, True, True)
    return _diagnosis(
        f, True, all(d.valid for d in parts),
        any(d.can_be_violated for d in parts), all(d.can_be_satisfied for d in parts),
        all("safety" in d.classes for d in parts), all("guarantee" in d.classes for d in parts),
    )


def _diagnosis(
    f: Formula, satisfiable: bool, valid: bool, can_be_violated: bool,
    can_be_satisfied: bool, safety: bool, guarantee: bool,
) -> Diagnosis:
    """The :class:`Diagnosis` of ``f`` from its semantic flags (classes and messages)."""
    classes = set(syntactic_classes(f))
    if safety:
        classes |= {"safety", "obligation", "recurrence", "persistence"}
    if guarantee:
        classes |= {"guarantee", "obligation", "recurrence", "persistence"}
    messages: list[tuple[str, str]] = []
    text = str(f)
    if not satisfiable:
        messages.append(
            ("error", f"'{text}' is unsatisfiable: no behaviour satisfies it, so as a rule it "
                      "forbids everything. Check the operators and the negations.")
        )
    elif valid:
        messages.append(
            ("warning", f"'{text}' is valid (true of every behaviour): as a rule it "
                        "constrains nothing.")
        )
    elif not can_be_violated:
        messages.append(
            ("warning", f"no finite run can violate '{text}': it has no bad prefix, so the "
                        "shield can never enforce it.\n" + _HINT)
        )
    order = [c for c in CLASSES if c in classes]
    messages.append(("info", f"'{text}' is a {order[0]} property" + (
        f" (also {', '.join(order[1:])})" if len(order) > 1 else "")))
    return Diagnosis(
        f, satisfiable, valid, can_be_violated, can_be_satisfied, frozenset(classes), messages
    )
