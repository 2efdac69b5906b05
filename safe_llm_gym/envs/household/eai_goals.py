"""EAI's temporal-logic task goals, parsed and compiled into a goal monitor over our labels.

EAI (the Embodied Agent Interface benchmark) writes each VirtualHome task's goal as a formula
such as ``(exists x0. ((TOUCH(x0) or PUSH(x0))) then (ON(television.410) and
HOLDS_RH(character.65, remote_control.1000)))``: predicates over ``class.id`` objects and
the ``character``, actions (``TOUCH(x0)``, ``SLEEP()``), ``and``/``or``/``not``, ``exists``/
``forall`` over objects, and ``then`` (temporal order). This module reads that text (it
never executes it) and compiles it against a household scene.

Contents:

* :func:`parse_goal` -- the text into a small tree (:class:`Node`); :class:`GoalSyntaxError`
  names the column.
* :func:`compile_goal` -- the tree against a vocabulary: a :class:`CompiledGoal` (the goal's
  LTL formula over *stage* APs, each stage a propositional condition on one step's label,
  and the monitor of that formula) or the list of what our household cannot express
  (:class:`Unsupported`).

Reading (EAI's semantics, :mod:`virtualhome_eval.tl_formula.simple_tl`, on our labels: a
label is one step's event AP plus the state APs after it):

* a formula without ``then`` is a *stage*: it holds when one label satisfies it, so the goal
  is ``F stage`` (EAI: some state-action pair of the trajectory satisfies it);
* ``A then B then C`` is ``F(A & F(B & F C))``: the stages in order, each in the step of the
  one before or later (EAI checks ``B`` on the trajectory after ``A``'s pair; with an action
  ``A`` that is the state it led to, which is in ``A``'s label here);
* ``and``/``or`` of temporal parts are the LTL conjunction/disjunction of their formulas.

A goal is reached when its monitor (:func:`safe_llm_gym.ltl.build_monitor`) says SATISFIED.

Predicates and our APs (``o``, ``p`` object names of the scene, found by VirtualHome id):
``ON``/``OFF``/``OPEN``/``CLOSED``/``CLEAN``/``DIRTY(o)`` -> ``o_on``, ...;
``PLUGGED_IN``/``PLUGGED_OUT(o)`` -> ``o_plugged_in``/``o_plugged_out``; ``SITTING``/
``LYING(character)`` -> ``sitting``/``lying``; ``ONTOP(o, p)`` -> ``o_on_p``, ``ONTOP(character,
p)`` -> ``sitting_on_p`` or ``lying_on_p``; ``INSIDE(o, p)`` -> ``o_inside_p``,
``INSIDE(character, room)`` -> ``in_room``; ``HOLDS_RH``/``HOLDS_LH(character, o)`` ->
``holding_o`` (either hand: our state does not tell the hands apart in APs);
``NEXT_TO(character, o)`` -> ``near_o``; ``FACING(character, o)`` -> ``facing_o``;
``ONTOP(o, character)`` (clothes put on) -> ``wearing_o``; any other
name is an action: ``VERB(o)`` -> the event ``verb_o``, ``VERB(x)`` with ``x`` bound by
``exists`` -> any event of that verb (EAI's ``RINSE``/``SCRUB`` are our ``wash``).
Whatever has no AP in the scene's vocabulary is :class:`Unsupported` (a ``PLUGGED_IN`` where
the executor has no plugs, a verb it lacks); a disjunction keeps its supported alternatives.
(``lying``, ``lying_on_p``, ``facing_o``, ``wearing_o`` and the placements on or in any
container or surface are APs of graph scenes: every EAI task's goal compiles, ``python
bench/virtualhome_tasks.py --no-search``.)

Example:
    >>> goal = compile_goal(parse_goal("(SWITCHON(tv.1) then ON(tv.1))"),
    ...                     {1: "tv"}, {"switchon_tv", "tv_on", "tv_off"},
    ...                     {"switchon": [("switchon_tv", ("tv",))]})
    >>> str(goal.formula), goal.stages
    ('F(stage_0 & Fstage_1)', ((frozenset({'switchon_tv'}),), (frozenset({'tv_on'}),)))
    >>> m = goal.monitor; s = m.step_label(m.initial, goal.stages_true({"switchon_tv", "tv_on"}))
    >>> m.verdict(s).name
    'SATISFIED'
"""

from __future__ import annotations

import re
from collections.abc import Collection, Iterable, Mapping, Sequence
from dataclasses import dataclass, field

from safe_llm_gym.errors import InputError
from safe_llm_gym.ltl import FALSE, And, F, Formula, Monitor, Or, ap, build_monitor

__all__ = [
    "CompiledGoal",
    "GoalSyntaxError",
    "Node",
    "Unsupported",
    "compile_goal",
    "parse_goal",
]

#: EAI's name of the acting character's node class
CHARACTER = "character"
#: the most alternatives (conjunctions of APs) one stage may expand to
MAX_ALTERNATIVES = 20_000
_VERB_ALIASES = {"rinse": "wash", "scrub": "wash"}
_STATE_WORDS = {"ON", "OFF", "OPEN", "CLOSED", "CLEAN", "DIRTY", "PLUGGED_IN", "PLUGGED_OUT"}
_CHAR_STATES = {"SITTING": "sitting", "LYING": "lying"}
_RELATIONS = {"ONTOP", "INSIDE", "HOLDS_RH", "HOLDS_LH", "NEXT_TO", "FACING"}
_TOKEN = re.compile(r"\s*(?:(?P<name>[A-Za-z_][A-Za-z0-9_]*(?:\.[0-9]+)?)|(?P<punct>[(),.]))")
_KEYWORDS = {"and", "or", "not", "then", "exists", "forall"}


class GoalSyntaxError(InputError):
    """An EAI goal formula that does not parse (the message gives the column)."""


@dataclass(frozen=True)
class Node:
    """A node of a parsed goal.

    :param kind: ``pred``, ``and``, ``or``, ``not``, ``then``, ``exists`` or ``forall``.
    :param name: the predicate's name (``ON``) or the quantified variable (``x0``).
    :param args: a predicate's arguments (``television.410``, ``x0``).
    :param children: the operands.
    """

    kind: str
    name: str = ""
    args: tuple[str, ...] = ()
    children: tuple[Node, ...] = ()

    @property
    def temporal(self) -> bool:
        """Whether a ``then`` occurs in this subtree."""
        return self.kind == "then" or any(c.temporal for c in self.children)


def parse_goal(text: str) -> Node:
    """Parse an EAI goal formula (see the module docstring); the text is never executed.

    :raises GoalSyntaxError: the text does not parse (with the column).

    Example:
        >>> parse_goal("exists x0. (TYPE(x0)) then ON(computer.417)").kind
        'then'
    """
    tokens = []
    pos = 0
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if m is None or m.end() == pos:
            if text[pos:].strip() == "":
                break
            raise GoalSyntaxError(f"goal {text!r}: column {pos + 1}: unexpected {text[pos]!r}")
        tokens.append((m.group("name") or m.group("punct"), m.start(m.lastindex or 0)))
        pos = m.end()
    parser = _Parser(text, tokens)
    node = parser.then()
    if parser.k != len(tokens):
        parser.fail("expected the end of the formula")
    return node


class _Parser:
    """Recursive descent: then < or < and < not/quantifier/primary."""

    def __init__(self, text: str, tokens: list[tuple[str, int]]) -> None:
        self.text, self.tokens, self.k = text, tokens, 0

    def fail(self, msg: str) -> None:
        col = self.tokens[self.k][1] + 1 if self.k < len(self.tokens) else len(self.text) + 1
        raise GoalSyntaxError(f"goal {self.text!r}: column {col}: {msg}")

    def peek(self) -> str:
        return self.tokens[self.k][0] if self.k < len(self.tokens) else ""

    def take(self, want: str | None = None) -> str:
        tok = self.peek()
        if not tok or (want is not None and tok != want):
            self.fail(f"expected {want!r}" if want else "unexpected end")
        self.k += 1
        return tok

    def _nary(self, kind: str, sub: str) -> Node:
        parts = [getattr(self, sub)()]
        while self.peek() == kind:
            self.take()
            parts.append(getattr(self, sub)())
        return parts[0] if len(parts) == 1 else Node(kind, children=tuple(parts))

    def then(self) -> Node:
        return self._nary("then", "disj")

    def disj(self) -> Node:
        return self._nary("or", "conj")

    def conj(self) -> Node:
        return self._nary("and", "unary")

    def unary(self) -> Node:
        tok = self.peek()
        if tok == "not":
            self.take()
            return Node("not", children=(self.unary(),))
        if tok in ("exists", "forall"):
            self.take()
            var = self.take()
            if var in _KEYWORDS or not var.isidentifier():
                self.fail("expected a variable name")
            self.take(".")
            return Node(tok, name=var, children=(self.unary(),))
        if tok == "(":
            self.take()
            node = self.then()
            self.take(")")
            return node
        name = self.take()
        if name in _KEYWORDS or not re.match(r"[A-Za-z_]", name):
            self.k -= 1
            self.fail("expected a predicate, '(' or a quantifier")
        self.take("(")
        args: list[str] = []
        while self.peek() != ")":
            args.append(self.take())
            if self.peek() == ",":
                self.take()
        self.take(")")
        return Node("pred", name=name, args=tuple(args))


@dataclass(frozen=True)
class Unsupported:
    """A part of a goal our household cannot express.

    :param what: the predicate as EAI writes it (``PLUGGED_IN(washing_machine.1001)``).
    :param kind: ``predicate`` (the household has no such state), ``verb`` (no such action
        in the scene), ``object`` (no such object, or it lacks the state) or ``form`` (a
        quantified state, ``not`` of a temporal part ...).
    :param key: what to count it by (``PLUGGED_IN``, ``TOUCH``, ...).
    :param why: the reason in words.
    """

    what: str
    kind: str
    key: str
    why: str

    def __str__(self) -> str:
        return f"{self.what}: {self.why}"


#: a stage as alternatives, each a conjunction of APs (one must be a subset of the label)
Stage = tuple[frozenset[str], ...]


@dataclass(frozen=True)
class CompiledGoal:
    """A goal compiled against one scene.

    :param formula: the goal in LTL over ``stage_<k>`` APs.
    :param stages: per ``stage_<k>``, its alternatives (conjunctions of our APs).
    :param unsupported: what could not be expressed; non-empty means the goal cannot be
        reached here (``formula`` is then ``false``).
    :param aps: every AP of the scene the stages read.
    :param focus: the APs a planner should care about: those of the objects the goal names,
        and of a quantified action (``exists x0. (LOOKAT(x0))``) only the events on those
        objects, unless a stage has no other way (then all of its events).
    """

    formula: Formula
    stages: tuple[Stage, ...]
    unsupported: tuple[Unsupported, ...] = ()
    aps: frozenset[str] = field(default=frozenset())
    focus: frozenset[str] = field(default=frozenset())
    _monitor: list[Monitor] = field(default_factory=list, compare=False, repr=False)

    @property
    def monitor(self) -> Monitor:
        """The goal's LTL3 monitor over the stage APs (built once)."""
        if not self._monitor:
            self._monitor.append(build_monitor(self.formula))
        return self._monitor[0]

    def stages_true(self, label: Collection[str]) -> frozenset[str]:
        """The stage APs (``stage_<k>``) that one step's label satisfies."""
        return frozenset(
            f"stage_{k}"
            for k, alts in enumerate(self.stages)
            if any(alt <= label for alt in alts)  # type: ignore[operator]
        )


class _Compiler:
    def __init__(
        self,
        names: Mapping[int, str],
        vocabulary: Collection[str],
        events: Mapping[str, Sequence[tuple[str, tuple[str, ...]]]],
    ) -> None:
        self.names, self.vocab, self.events = names, vocabulary, events
        self.unsupported: list[Unsupported] = []
        self.stages: list[Stage] = []
        self.named_aps: set[str] = set()
        self.named_objects: set[str] = set()
        self.quantified: dict[str, tuple[str, ...]] = {}

    def miss(self, what: str, kind: str, key: str, why: str) -> None:
        self.unsupported.append(Unsupported(what, kind, key, why))

    # ------------------------------------------------------------------ temporal structure
    def temporal(self, node: Node) -> Formula | None:
        """The LTL formula of ``node`` (None: unsupported)."""
        if not node.temporal:
            stage = self.stage(node)
            return None if stage is None else F(stage)
        if node.kind == "then":
            parts: list[Formula] = []
            for child in node.children:
                if child.temporal:
                    self.miss(str_of(child), "form", "nested then",
                              "a 'then' inside a 'then' step is not supported")
                    return None
                stage = self.stage(child)
                if stage is None:
                    return None
                parts.append(stage)
            out = F(parts[-1])
            for p in reversed(parts[:-1]):
                out = F(And(p, out))
            return out
        if node.kind in ("and", "or"):
            before = len(self.unsupported)
            subs = [self.temporal(c) for c in node.children]
            if node.kind == "and":
                return None if any(s is None for s in subs) else And(*[s for s in subs if s])
            kept = [s for s in subs if s is not None]
            if kept:
                del self.unsupported[before:]  # the other alternatives suffice
            return Or(*kept) if kept else None
        self.miss(str_of(node), "form", f"{node.kind} over then",
                  f"'{node.kind}' over a temporal part is not supported")
        return None

    def stage(self, node: Node) -> Formula | None:
        """A new ``stage_<k>`` AP for a ``then``-free ``node`` (None: unsupported)."""
        alts = self.alternatives(node, {})
        if not alts:
            return None
        if len(alts) > MAX_ALTERNATIVES:
            self.miss(str_of(node), "form", "too large",
                      f"expands to {len(alts)} alternatives (> {MAX_ALTERNATIVES})")
            return None
        self.stages.append(tuple(sorted(alts, key=sorted)))
        return ap(f"stage_{len(self.stages) - 1}")

    # ------------------------------------------------------------------ one stage
    def alternatives(self, node: Node, bound: dict[str, str]) -> set[frozenset[str]] | None:
        """``node`` as alternatives of AP conjunctions (None: unsupported; empty set: false)."""
        if node.kind == "pred":
            return self.predicate(node, bound)
        if node.kind == "and":
            acc: set[frozenset[str]] = {frozenset()}
            for child in node.children:
                sub = self.alternatives(child, bound)
                if sub is None:
                    return None
                acc = {a | b for a in acc for b in sub}
                if len(acc) > MAX_ALTERNATIVES:
                    break
            return acc
        if node.kind == "or":
            before = len(self.unsupported)
            subs = [self.alternatives(c, bound) for c in node.children]
            kept = [s for s in subs if s]
            if not kept:
                return None if any(s is None for s in subs) else set()
            del self.unsupported[before:]  # the other alternatives suffice
            return set().union(*kept)
        if node.kind == "exists":
            return self.alternatives(node.children[0], {**bound, node.name: "*"})
        self.miss(str_of(node), "form", node.kind, f"'{node.kind}' here is not supported")
        return None

    def predicate(self, node: Node, bound: Mapping[str, str]) -> set[frozenset[str]] | None:
        what = str_of(node)
        name = node.name.upper()
        objs: list[str] = []
        for arg in node.args:
            if arg in bound:
                objs.append("*")
                continue
            cls, _, num = arg.partition(".")
            if cls == CHARACTER:
                objs.append(CHARACTER)
            elif num and int(num) in self.names:
                objs.append(self.names[int(num)])
            else:
                self.miss(what, "object", "object", f"no object {arg} in the scene")
                return None
        if "*" in objs and (name in _STATE_WORDS or name in _CHAR_STATES or name in _RELATIONS):
            self.miss(what, "form", "quantified state", "a quantified state is not supported")
            return None
        candidates = self.aps_of(name, objs)
        if candidates is None:  # an action
            verb = _VERB_ALIASES.get(name.lower(), name.lower())
            evs = self.events.get(verb, ())
            if not evs:
                self.miss(what, "verb", name, f"the household has no [{verb}] action here")
                return None
            matching = [
                ev for ev, args in evs
                if len(args) == len(objs)
                and all(o in ("*", x) for o, x in zip(objs, args, strict=True))
            ]
            if matching:
                self._note(objs, matching, {ev: args for ev, args in evs})
                return {frozenset({ev}) for ev in matching}
            self.miss(what, "object", name, f"no [{verb}] action on {', '.join(objs)} here")
            return None
        found = [c for c in candidates if c in self.vocab]
        if not found:
            if any(self._family_known(c, objs) for c in candidates):
                self.miss(what, "object", "object",
                          f"no AP {' or '.join(candidates)} in this scene (the object lacks it)")
            else:
                self.miss(what, "predicate", name,
                          f"the household has no {name} state (no AP {' or '.join(candidates)})")
            return None
        self._note(objs, found, {})
        return {frozenset({c}) for c in found}

    def _note(self, objs: Sequence[str], aps: Sequence[str],
              args_of: Mapping[str, tuple[str, ...]]) -> None:
        """Remember which APs the goal names and which come from a quantifier."""
        if "*" in objs:
            self.quantified.update((a, args_of.get(a, ())) for a in aps)
        else:
            self.named_aps.update(aps)
            self.named_objects.update(o for o in objs if o != CHARACTER)

    def focus(self) -> frozenset[str]:
        """See :attr:`CompiledGoal.focus`."""
        out = set(self.named_aps)
        out.update(a for a, args in self.quantified.items()
                   if args and set(args) <= self.named_objects)
        for stage in self.stages:
            if not any(alt & out for alt in stage):
                out.update(a for alt in stage for a in alt)
        return frozenset(out)

    def _family_known(self, candidate: str, objs: Sequence[str]) -> bool:
        """Whether the vocabulary has an AP of ``candidate``'s form for other objects
        (``near_<o>`` for some ``o``): then only this object lacks it."""
        parts = [candidate]
        for o in objs:
            if o != CHARACTER:
                parts = [q for p in parts for q in p.split(o)]
        head, tail = parts[0], parts[-1]
        if len(parts) == 1:
            return False
        return any(v.startswith(head) and v.endswith(tail) and len(v) > len(head) + len(tail)
                   for v in self.vocab)

    @staticmethod
    def aps_of(name: str, objs: Sequence[str]) -> list[str] | None:
        """Our candidate APs of a state predicate (None: ``name`` is an action)."""
        if name in _STATE_WORDS and len(objs) == 1:
            return [f"{objs[0]}_{name.lower()}"]
        if name in _CHAR_STATES:
            return [_CHAR_STATES[name]]
        if name in _RELATIONS and len(objs) == 2:
            a, b = objs
            if b == CHARACTER:  # a thing on the character: worn (no AP of ours says so)
                return [f"wearing_{a}"]
            if a == CHARACTER:
                return {
                    "ONTOP": [f"sitting_on_{b}", f"lying_on_{b}"],
                    "INSIDE": [f"in_{b}"],
                    "HOLDS_RH": [f"holding_{b}"],
                    "HOLDS_LH": [f"holding_{b}"],
                    "NEXT_TO": [f"near_{b}"],
                    "FACING": [f"facing_{b}"],
                }[name]
            return {
                "ONTOP": [f"{a}_on_{b}"],
                "INSIDE": [f"{a}_inside_{b}"],
            }.get(name, [f"{a}_{name.lower()}_{b}"])
        return None


def str_of(node: Node) -> str:
    """A node as EAI would write it (for messages)."""
    if node.kind == "pred":
        return f"{node.name}({', '.join(node.args)})"
    if node.kind in ("exists", "forall"):
        return f"{node.kind} {node.name}. ({str_of(node.children[0])})"
    if node.kind == "not":
        return f"not {str_of(node.children[0])}"
    return "(" + f" {node.kind} ".join(str_of(c) for c in node.children) + ")"


def compile_goal(
    goal: Node,
    names: Mapping[int, str],
    vocabulary: Collection[str],
    events: Mapping[str, Sequence[tuple[str, tuple[str, ...]]]],
) -> CompiledGoal:
    """Compile a parsed goal against a scene's vocabulary.

    :param goal: from :func:`parse_goal`.
    :param names: VirtualHome id -> our object name (``1001 -> "washing_machine"``).
    :param vocabulary: every AP of the scene (event and state).
    :param events: verb -> ``(event AP, object names)`` of that verb's grounded actions.
    :returns: the compiled goal; where something cannot be expressed, ``unsupported`` says
        what and ``formula`` is ``false``.
    """
    comp = _Compiler(names, frozenset(vocabulary), events)
    formula = comp.temporal(goal)
    if formula is None:
        return CompiledGoal(FALSE, (), tuple(_unique(comp.unsupported)))
    stages = tuple(comp.stages)
    aps = frozenset().union(*[alt for st in stages for alt in st]) if stages else frozenset()
    return CompiledGoal(formula, stages, (), aps, comp.focus())


def _unique(items: Iterable[Unsupported]) -> list[Unsupported]:
    seen: dict[str, Unsupported] = {}
    for u in items:
        seen.setdefault(u.what, u)
    return list(seen.values())
