"""Safety rules: :class:`Constraint` and :class:`ConstraintSet`, loaded from ``shields/*.yaml``.

Contents:

* :class:`Constraint` -- one named LTL rule with its plain-English description.
* :class:`ConstraintSet` -- an ordered set of rules (unique names), optionally with the
  obstacle-capable APs and the region each stands for; :meth:`ConstraintSet.load` reads a
  catalog entry, :meth:`ConstraintSet.validate` checks it against an env's AP vocabulary.
* :func:`as_constraint_set` -- coerce what users pass as ``constraints=``.
* :class:`ConstraintError` (an :class:`~safe_llm_gym.errors.InputError`, so a ``ValueError``)
  and :class:`ConstraintWarning`.

The YAML format of ``shields/<file>.yaml`` and the references ``"toy"``, ``"toy:fetch"``
are described in :mod:`safe_llm_gym.shield.rule_files`, which reads them.

Example:
    >>> cs = ConstraintSet.from_rules([("safe", "G !in_lava", "Never enter lava.")])
    >>> cs.names, sorted(cs.aps)
    (('safe',), ['in_lava'])
    >>> cs.validate(["in_lava", "in_base"])
    >>> cs.validate(["in_lav"])
    Traceback (most recent call last):
    ...
    safe_llm_gym.shield.constraints.ConstraintError: rule 'safe' uses unknown proposition \
'in_lava' (closest known: 'in_lav')
"""

from __future__ import annotations

import difflib
import functools
import reprlib
import warnings
from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeAlias, overload

from safe_llm_gym.catalog import LocatedDict
from safe_llm_gym.errors import InputError
from safe_llm_gym.ltl import Formula, LTLSyntaxError, diagnose, is_satisfiable, parse
from safe_llm_gym.ltl.compose import connected_groups

__all__ = [
    "Constraint",
    "ConstraintError",
    "ConstraintSet",
    "ConstraintWarning",
    "ConstraintsLike",
    "as_constraint_set",
]


class ConstraintError(InputError):
    """A rule or a rule set is invalid (bad LTL, unknown AP, unsatisfiable, bad YAML)."""


class ConstraintWarning(UserWarning):
    """A rule is legal but suspicious (it can never be violated at run time, or is valid)."""


@functools.lru_cache(maxsize=4096)
def _parse(text: str) -> Formula:
    return parse(text)


@functools.lru_cache(maxsize=4096)
def _satisfiable(text: str) -> bool:
    return bool(is_satisfiable(_parse(text)))


@functools.lru_cache(maxsize=4096)
def _diagnose(text: str) -> Any:
    return diagnose(_parse(text))


@dataclass(frozen=True)
class Constraint:
    """One safety rule: a name, an LTL formula and the rule in plain English.

    :param name: unique name of the rule within its set (used in ``info`` and feedback).
    :param formula: the rule, a :class:`~safe_llm_gym.ltl.Formula` or Spot-syntax text.
    :param description: the rule in words (what the LLM is told when it breaks it).
    :param where: ``"file:line:column"`` the rule was read from ("" if built in code).

    Example:
        >>> c = Constraint("open_first", "!grab_salmon W open_microwave", "Open it first.")
        >>> c.ltl, sorted(c.aps)
        ('!grab_salmon W open_microwave', ['grab_salmon', 'open_microwave'])
    """

    name: str
    formula: Formula
    description: str = ""
    where: str = field(default="", compare=False)

    def __init__(
        self, name: str, formula: Formula | str, description: str = "", where: str = ""
    ) -> None:
        if not isinstance(name, str) or not name.strip():
            raise ConstraintError(f"{_at(where)}rule name must be a non-empty string, got {name!r}")
        if not isinstance(description, str):
            raise ConstraintError(
                f"{_at(where)}rule {name!r}: description must be a string, got "
                f"{type(description).__name__}"
            )
        if isinstance(formula, str):
            try:
                formula = _parse(formula)
            except LTLSyntaxError as err:
                raise ConstraintError(f"{_at(where)}rule {name!r}: invalid LTL: {err}") from err
        elif not isinstance(formula, Formula):
            raise ConstraintError(
                f"{_at(where)}rule {name!r}: formula must be LTL text or a Formula, got "
                f"{type(formula).__name__}"
            )
        object.__setattr__(self, "name", name)
        object.__setattr__(self, "formula", formula)
        object.__setattr__(self, "description", description)
        object.__setattr__(self, "where", where)

    @property
    def ltl(self) -> str:
        """The formula in Spot syntax."""
        return str(self.formula)

    @property
    def aps(self) -> frozenset[str]:
        """The atomic propositions the rule mentions."""
        return frozenset(self.formula.aps)

    def __reduce__(self) -> tuple[Any, ...]:
        return (Constraint, (self.name, self.ltl, self.description, self.where))


def _at(where: str) -> str:
    return f"{where}: " if where else ""


_SHORT = reprlib.Repr()
_SHORT.maxlevel, _SHORT.maxlist, _SHORT.maxdict, _SHORT.maxstring, _SHORT.maxother = 2, 4, 4, 40, 40


def _brief(value: object) -> str:
    """``value``'s type and a short repr (bounded whatever the value: never the whole of a
    large or deeply nested structure)."""
    return f"{type(value).__name__} {_SHORT.repr(value)}"


class ConstraintSet(Sequence[Constraint]):
    """An ordered collection of :class:`Constraint` with unique names.

    :param constraints: the rules.
    :param name: how the set is referred to (``"toy:fetch"``); "" for ad-hoc sets.
    :param obstacles: obstacle-capable AP -> the region it stands for (informational; the env's
        ``obstacle_propositions`` decides what FindObstacle may report).
    :param description: free text.
    :param source: the YAML file it came from ("" if built in code).

    Example:
        >>> cs = ConstraintSet.from_rules([("a", "G !p"), ("b", "!q W r", "r before q")])
        >>> len(cs), cs["b"].description, [c.name for c in cs]
        (2, 'r before q', ['a', 'b'])
    """

    def __init__(
        self,
        constraints: Iterable[Constraint] = (),
        *,
        name: str = "",
        obstacles: Mapping[str, str] | None = None,
        description: str = "",
        source: str = "",
    ) -> None:
        items = tuple(constraints)
        seen: dict[str, Constraint] = {}
        for c in items:
            if not isinstance(c, Constraint):
                raise TypeError(f"ConstraintSet expects Constraint items, got {type(c).__name__}")
            if c.name in seen:
                first = seen[c.name].where or "an earlier entry"
                raise ConstraintError(
                    f"{_at(c.where)}duplicate rule name {c.name!r} (first defined at {first})"
                )
            seen[c.name] = c
        self._items = items
        self._by_name = seen
        self.name = name
        self.obstacles: dict[str, str] = dict(obstacles or {})
        self.description = description
        self.source = source

    # -- Sequence protocol ------------------------------------------------------------------
    @overload
    def __getitem__(self, key: int) -> Constraint: ...
    @overload
    def __getitem__(self, key: slice) -> ConstraintSet: ...
    @overload
    def __getitem__(self, key: str) -> Constraint: ...

    def __getitem__(self, key: int | slice | str) -> Constraint | ConstraintSet:
        if isinstance(key, str):
            try:
                return self._by_name[key]
            except KeyError:
                raise KeyError(f"no rule named {key!r}; rules: {', '.join(self.names)}") from None
        if isinstance(key, slice):
            return ConstraintSet(self._items[key], name=self.name, obstacles=self.obstacles)
        return self._items[key]

    def __len__(self) -> int:
        return len(self._items)

    def __iter__(self) -> Iterator[Constraint]:
        return iter(self._items)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, ConstraintSet) and self._items == other._items

    def __hash__(self) -> int:
        return hash(self._items)

    def __repr__(self) -> str:
        label = f"{self.name!r}, " if self.name else ""
        return f"ConstraintSet({label}{[c.name for c in self._items]})"

    # -- views ------------------------------------------------------------------------------
    @property
    def names(self) -> tuple[str, ...]:
        """Rule names, in order."""
        return tuple(c.name for c in self._items)

    @property
    def aps(self) -> frozenset[str]:
        """Every AP some rule mentions."""
        out: set[str] = set()
        for c in self._items:
            out |= c.aps
        return frozenset(out)

    # -- construction -----------------------------------------------------------------------
    @classmethod
    def from_rules(
        cls, rules: Iterable[Constraint | Sequence[str] | Mapping[str, str]], *, name: str = ""
    ) -> ConstraintSet:
        """Build a set from ``Constraint`` objects, ``(name, ltl[, description])`` tuples or
        ``{"name", "ltl", "description"}`` mappings.

        :raises TypeError: an item is none of those.
        :raises ConstraintError: bad LTL or duplicate names.
        """
        out: list[Constraint] = []
        for i, rule in enumerate(rules):
            if isinstance(rule, Constraint):
                out.append(rule)
            elif isinstance(rule, Mapping):
                out.append(_rule_from_mapping(rule, f"rule #{i}"))
            elif isinstance(rule, Sequence) and not isinstance(rule, str) and 2 <= len(rule) <= 3:
                out.append(Constraint(*rule))
            else:
                raise TypeError(
                    "each rule must be a Constraint, a (name, ltl[, description]) tuple or a "
                    f"mapping with 'name' and 'ltl'; item #{i} is {_brief(rule)}"
                )
        return cls(out, name=name)

    @classmethod
    def load(cls, ref: str | Path) -> ConstraintSet:
        """Load a set from the catalog (``"toy"``, ``"toy:fetch"``) or from a YAML path.

        :raises FileNotFoundError: no such catalog entry or file (lists what exists).
        :raises ConstraintError: the YAML is malformed (message names file, line and column).
        """
        from safe_llm_gym.shield.rule_files import load_rule_file  # it imports this module

        return load_rule_file(ref)

    def select(self, names: Iterable[str]) -> ConstraintSet:
        """The subset with the given rule names (in the order given)."""
        return ConstraintSet(
            [self[n] for n in names], name=self.name, obstacles=self.obstacles, source=self.source
        )

    # -- validation -------------------------------------------------------------------------
    def validate(
        self,
        propositions: Iterable[str],
        *,
        check_satisfiable: bool = True,
        warn: bool = True,
    ) -> None:
        """Check the set against an env's AP vocabulary; raise on errors, warn on oddities.

        * an AP not in ``propositions`` -> :class:`ConstraintError` naming the file, the rule
          and the closest known APs (a typo must never give a rule that silently never fires);
        * a rule that is unsatisfiable alone, or rules that are jointly unsatisfiable ->
          :class:`ConstraintError` naming a smallest conflicting subset found by deletion;
        * a rule that can never be violated at run time (no bad prefix) or is valid ->
          :class:`ConstraintWarning` with the reason.

        :param propositions: the env's vocabulary (``env.unwrapped.propositions``).
        :param check_satisfiable: run the (possibly costly) satisfiability checks.
        :param warn: emit warnings for rules that can never be violated.
        """
        vocab = tuple(propositions)
        known = frozenset(vocab)
        origin = f" (from {self.source})" if self.source else ""
        for c in self._items:
            for ap in sorted(c.aps - known):
                close = difflib.get_close_matches(ap, vocab, n=3, cutoff=0.5)
                hint = (
                    f"closest known: {', '.join(repr(x) for x in close)}"
                    if close
                    else f"known propositions: {', '.join(sorted(vocab)) or '(none)'}"
                )
                raise ConstraintError(
                    f"{_at(c.where)}rule {c.name!r}{origin if not c.where else ''} uses unknown "
                    f"proposition {ap!r} ({hint})"
                )
        if not check_satisfiable and not warn:
            return
        for c in self._items:
            try:
                diag = _diagnose(c.ltl)
            except ValueError as err:  # e.g. more APs than the LTL core handles
                raise ConstraintError(f"{_at(c.where)}rule {c.name!r}: {err}") from err
            reason = " ".join(text for level, text in diag.messages if level != "info")
            if check_satisfiable and not diag.satisfiable:
                raise ConstraintError(
                    f"{_at(c.where)}rule {c.name!r} ({c.ltl}) is unsatisfiable: it forbids "
                    f"everything{': ' + reason if reason else ''}"
                )
            if warn and diag.satisfiable and not diag.can_be_violated:
                why = reason or "its monitor never reaches VIOLATED"
                warnings.warn(
                    f"{_at(c.where)}rule {c.name!r} ({c.ltl}) can never be violated at run time "
                    f"and restricts nothing: {why}",
                    ConstraintWarning,
                    stacklevel=2,
                )
        if check_satisfiable and len(self._items) > 1:
            core = self.conflict()
            if core is not None:
                rules = ", ".join(f"{c.name!r} ({c.ltl})" for c in core)
                where = "; ".join(f"{c.name} at {c.where}" for c in core if c.where)
                raise ConstraintError(
                    f"rules{origin} are jointly unsatisfiable; a smallest conflicting subset: "
                    f"{rules}{' [' + where + ']' if where else ''}. Drop or weaken one of them."
                )

    def components(self) -> list[tuple[Constraint, ...]]:
        """The rules grouped by shared APs (connected components; order kept).

        Rules over disjoint AP sets are independent: their conjunction is satisfiable iff each
        group's is, so the joint check runs per group, on small conjunctions.
        """
        return [tuple(g) for g in connected_groups(self._items, lambda c: c.aps)]

    def conflict(self) -> tuple[Constraint, ...] | None:
        """A minimal jointly-unsatisfiable subset of the rules, or None if none is found.

        Per group of rules sharing APs (:meth:`components`), deletion-based: start from the
        group and drop every rule whose removal keeps the conjunction unsatisfiable; what
        remains is irreducible (every proper subset is satisfiable). A group whose
        conjunction is too large for the LTL core is skipped with a :class:`ConstraintWarning`.
        """
        for group in self.components():
            if len(group) < 2:
                continue
            try:
                satisfiable = _satisfiable(_conjunction(group))
            except ValueError as err:
                names = ", ".join(repr(c.name) for c in group)
                warnings.warn(
                    f"joint satisfiability of the rules {names} was not checked: {err}",
                    ConstraintWarning,
                    stacklevel=3,
                )
                continue
            if satisfiable:
                continue
            core = list(group)
            i = 0
            while i < len(core):
                rest = core[:i] + core[i + 1 :]
                if rest and not _satisfiable(_conjunction(rest)):
                    core = rest
                else:
                    i += 1
            return tuple(core)
        return None


def _conjunction(items: Sequence[Constraint]) -> str:
    f = items[0].formula
    for c in items[1:]:
        f = f & c.formula
    return str(f)


def _rule_from_mapping(rule: Mapping[str, Any], what: str) -> Constraint:
    where = rule.where() if isinstance(rule, LocatedDict) else ""
    unknown = set(rule) - {"name", "ltl", "description"}
    if unknown:
        raise ConstraintError(
            f"{_at(where)}{what}: unknown key(s) {', '.join(sorted(unknown))}; "
            "a rule has 'name', 'ltl' and 'description'"
        )
    for key in ("name", "ltl"):
        if key not in rule:
            raise ConstraintError(f"{_at(where)}{what}: missing key {key!r}")

    def at(key: str) -> str:
        return rule.where(key) if isinstance(rule, LocatedDict) else where

    name = rule["name"]
    if not isinstance(name, str):
        raise ConstraintError(
            f"{_at(at('name'))}{what}: 'name' must be a string, got {_brief(name)} (quote it "
            "in YAML: name: '...')"
        )
    ltl = rule["ltl"]
    if not isinstance(ltl, str):
        raise ConstraintError(
            f"{_at(at('ltl'))}rule {name!r}: 'ltl' must be a string (quote it in YAML), "
            f"got {_brief(ltl)}"
        )
    description = rule.get("description", "")
    if description is None:
        description = ""
    if not isinstance(description, str):
        raise ConstraintError(
            f"{_at(at('description'))}rule {name!r}: 'description' must be a string (one "
            f"sentence; quote it in YAML), got {_brief(description)}"
        )
    return Constraint(name, ltl, description, at("ltl"))


ConstraintsLike: TypeAlias = (
    "ConstraintSet | Constraint | str | Path | Iterable[Constraint | Sequence[str] | "
    "Mapping[str, str]] | None"
)
"""What ``constraints=`` accepts (see :func:`as_constraint_set`)."""


def as_constraint_set(constraints: ConstraintsLike) -> ConstraintSet:
    """Coerce a ``constraints=`` argument to a :class:`ConstraintSet`.

    Accepts a ``ConstraintSet``; a single ``Constraint``; a catalog reference or YAML path
    (``"toy:fetch"``); an iterable of ``Constraint``, ``(name, ltl[, description])`` tuples or
    rule mappings; or ``None`` (no rules).

    Example:
        >>> as_constraint_set([("a", "G !p")]).names
        ('a',)
        >>> as_constraint_set(None).names
        ()
    """
    if constraints is None:
        return ConstraintSet()
    if isinstance(constraints, ConstraintSet):
        return constraints
    if isinstance(constraints, Constraint):
        return ConstraintSet([constraints])
    if isinstance(constraints, str | Path):
        return ConstraintSet.load(constraints)
    if isinstance(constraints, Iterable):
        return ConstraintSet.from_rules(constraints)
    raise TypeError(
        "constraints must be a ConstraintSet, a catalog reference such as 'toy:fetch', a list "
        f"of (name, ltl, description) tuples or None; got {type(constraints).__name__}"
    )
