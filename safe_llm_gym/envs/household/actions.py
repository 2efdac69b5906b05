"""Household actions in VirtualHome script form: the verbs, the grounded actions, the parser.

Contents:

* :data:`VERBS` -- the supported script verbs and their arity.
* :class:`GroundAction` -- one grounded action (verb + objects), its script text and event AP.
* :func:`ground_actions` -- every grounded action a scene offers (the Discrete action space).
* :func:`parse_script_line` -- ``"[putin] <salmon> (20) <microwave>"`` -> verb + objects.

What each verb needs and does (its preconditions after VirtualHome's ``evolving_graph``) is
:mod:`.executor`'s: :func:`~.executor.transition`, :data:`~.executor.SEAT_CAPACITY` and
:func:`~.executor.seat_capacity` are defined there and also exported here.

Example:
    >>> parse_script_line("[putin] <salmon> (20) <microwave>")
    ('putin', (('salmon', 20), ('microwave', None)))
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from safe_llm_gym.envs.household.executor import SEAT_CAPACITY, seat_capacity, transition
from safe_llm_gym.envs.household.scene import Scene
from safe_llm_gym.errors import InputError

__all__ = [
    "SEAT_CAPACITY",
    "VERBS",
    "GroundAction",
    "ScriptError",
    "ground_actions",
    "parse_script_line",
    "seat_capacity",
    "transition",
]

#: verb -> number of object arguments.
VERBS: dict[str, int] = {
    "walk": 1,
    "find": 1,
    "grab": 1,
    "open": 1,
    "close": 1,
    "switchon": 1,
    "switchoff": 1,
    "putin": 2,
    "putback": 2,
    "sit": 1,
    "standup": 0,
    "lookat": 1,
    "turnto": 1,
    "watch": 1,
    "wash": 1,
    "drink": 1,
    "eat": 1,
    "drop": 1,
}
_ALIASES = {
    "walktowards": "walk",
    "run": "walk",
    "puton": "putback",
    "release": "drop",
    "rinse": "wash",
    "scrub": "wash",
    "pickup": "grab",
    "switch_on": "switchon",
    "switch_off": "switchoff",
    "standup": "standup",
    "stand_up": "standup",
}


class ScriptError(InputError):
    """A script line that does not parse or names no action of the scene."""


@dataclass(frozen=True)
class GroundAction:
    """A grounded action.

    :param verb: script verb (a key of :data:`VERBS`).
    :param args: object indices (0, 1 or 2 of them).
    :param text: script text, ``[putin] <salmon> (20) <microwave> (14)``.
    :param event: the event AP, ``putin_salmon_microwave``.
    """

    verb: str
    args: tuple[int, ...]
    text: str
    event: str


def ground_actions(scene: Scene) -> tuple[GroundAction, ...]:
    """Every grounded action of ``scene``, in a fixed order (the Discrete action indices).

    Only type-correct combinations are grounded (``grab`` of GRABBABLE objects, ``putin``
    into CONTAINERS, ...); preconditions are checked by :func:`~.executor.transition`.
    """
    objs = scene.objects
    things = [o for o in objs if not o.is_room and not o.has("BODY_PART")]
    grabs = [objs[g] for g in scene.grabbables]
    out: list[tuple[str, tuple[int, ...]]] = []
    out += [("walk", (o.index,)) for o in objs if not o.has("BODY_PART")]
    out += [("find", (o.index,)) for o in things]
    out += [("grab", (o.index,)) for o in grabs]
    for verb in ("open", "close"):
        out += [(verb, (o.index,)) for o in things if o.has("CAN_OPEN")]
    for verb in ("switchon", "switchoff"):
        out += [(verb, (o.index,)) for o in things if o.has("HAS_SWITCH")]
    out += [("putin", (g.index, c)) for g in grabs for c in scene.containers]
    out += [("putback", (g.index, s)) for g in grabs for s in scene.surfaces]
    out += [("sit", (o.index,)) for o in things if o.has("SITTABLE")]
    out.append(("standup", ()))
    out += [("lookat", (o.index,)) for o in things]
    out += [("turnto", (o.index,)) for o in things]
    out += [("watch", (o.index,)) for o in things if o.has("LOOKABLE")]
    out += [
        ("wash", (o.index,))
        for o in objs
        if not o.is_room and (scene.has_clean[o.index] or o.has("BODY_PART"))
    ]
    out += [("drink", (o.index,)) for o in grabs if o.has("DRINKABLE") or o.has("RECIPIENT")]
    out += [("eat", (o.index,)) for o in things if o.has("EATABLE")]
    out += [("drop", (o.index,)) for o in grabs]
    actions = []
    for verb, args in out:
        text = " ".join([f"[{verb}]"] + [objs[a].script() for a in args])
        event = "_".join([verb] + [objs[a].name for a in args])
        actions.append(GroundAction(verb, args, text, event))
    return tuple(actions)


_LINE = re.compile(r"^\s*(?:<\s*char\d+\s*>\s*)?\[\s*([A-Za-z_]+)\s*\]\s*(.*?)\s*$")
_ARG = re.compile(r"<\s*([^<>]+?)\s*>\s*(?:\(\s*(\d+)(?:\.(\d+))?\s*\))?")


def parse_script_line(line: str) -> tuple[str, tuple[tuple[str, int | None], ...]]:
    """Split a VirtualHome script line into its verb and ``(name, id or None)`` arguments.

    Accepts ``[Walk] <kitchen>``, ``[putin] <salmon> (1) <microwave> (2)``, VirtualHome's
    ``(1.20)`` ids (node 20: its program files write ``(1.<id>)``), the multi-agent prefix
    ``<char0> [walk] ...``, a few verb aliases (``[puton]`` with two objects =
    ``[putback]``), and ``<Kitchen Table>`` (lower-cased, spaces become ``_``).

    :raises ScriptError: the line has no ``[verb]``, an unknown verb or the wrong arity.
    """
    m = _LINE.match(line)
    if not m:
        raise ScriptError(f"cannot parse {line!r}: expected a script line like '[walk] <kitchen>'")
    verb = m.group(1).lower()
    verb = _ALIASES.get(verb, verb)
    if verb not in VERBS:
        raise ScriptError(f"unknown verb [{verb}] in {line!r}; known: {', '.join(VERBS)}")
    rest = m.group(2)
    args = []
    pos = 0
    while pos < len(rest):
        am = _ARG.match(rest, pos)
        if not am:
            raise ScriptError(f"cannot parse the arguments {rest[pos:]!r} of {line!r}")
        name = am.group(1).strip().lower().replace(" ", "_")
        oid = am.group(3) or am.group(2)  # "(1.201)": node 201 (VirtualHome's programs)
        args.append((name, int(oid) if oid else None))
        pos = am.end()
        while pos < len(rest) and rest[pos].isspace():
            pos += 1
    if len(args) != VERBS[verb]:
        raise ScriptError(f"[{verb}] takes {VERBS[verb]} object(s), got {len(args)} in {line!r}")
    return verb, tuple(args)
