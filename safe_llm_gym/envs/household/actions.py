"""Household actions in VirtualHome script form: the verbs, the grounded actions, the parser.

Contents:

* :data:`VERBS` -- the supported script verbs and their arity; :data:`CORE_VERBS` -- the
  eighteen grounded in YAML scenes (the benchmark's), the others only in VirtualHome graphs.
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
from collections.abc import Iterable
from dataclasses import dataclass

from safe_llm_gym.envs.household.executor import (
    MOVE_CLASSES,
    POUR_TARGETS,
    SEAT_CAPACITY,
    SQUEEZABLE,
    seat_capacity,
    transition,
)
from safe_llm_gym.envs.household.scene import Scene, SceneObject
from safe_llm_gym.errors import InputError

__all__ = [
    "CORE_VERBS",
    "SEAT_CAPACITY",
    "VERBS",
    "GroundAction",
    "ScriptError",
    "ground_actions",
    "parse_script_line",
    "seat_capacity",
    "transition",
]

#: verb -> number of object arguments (the core verbs, then VirtualHome's further ones).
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
    "touch": 1,
    "pointat": 1,
    "type": 1,
    "read": 1,
    "push": 1,
    "pull": 1,
    "move": 1,
    "squeeze": 1,
    "cut": 1,
    "greet": 1,
    "sleep": 0,
    "wakeup": 0,
    "lie": 1,
    "wipe": 1,
    "pour": 2,
    "plugin": 1,
    "plugout": 1,
    "putobjback": 1,
    "puton": 1,
    "putoff": 1,
}

#: The verbs grounded in YAML scenes (``envs/household.yaml``: the benchmark's action space):
#: the first eighteen of :data:`VERBS`. VirtualHome graph scenes ground all of them
#: (:attr:`Scene.verbs`).
CORE_VERBS: tuple[str, ...] = tuple(VERBS)[:18]

_ALIASES = {
    "walktowards": "walk",
    "run": "walk",
    "puton": "putback",
    "release": "drop",
    "rinse": "wash",
    "scrub": "wash",
    "pickup": "grab",
    "wake_up": "wakeup",
    "plug_in": "plugin",
    "plug_out": "plugout",
    "point_at": "pointat",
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


def ground_actions(scene: Scene, verbs: Iterable[str] | None = None) -> tuple[GroundAction, ...]:
    """Every grounded action of ``scene``, in a fixed order (the Discrete action indices).

    :param verbs: the verbs to ground; default the scene's (:attr:`Scene.verbs`; YAML
        scenes: :data:`CORE_VERBS`).

    Only type-correct combinations of the verbs are grounded (``grab`` of GRABBABLE
    objects, ``putin`` into CONTAINERS, ``plugin`` of HAS_PLUG objects, ...);
    preconditions are checked by :func:`~.executor.transition`. Where verbs beyond
    :data:`CORE_VERBS` are grounded (VirtualHome graph scenes), so is what VirtualHome's
    executor allows beyond the types: ``putback`` onto containers and onto other grabbables
    (a bookmark on a book, as VirtualHome's programs do), ``putin`` into surfaces, ``find``,
    ``touch``, ``wipe``, ... of body parts. (VirtualHome puts anything on anything; ours
    puts on surfaces, containers and grabbables, and in surfaces and containers.)

    Example:
        >>> from safe_llm_gym.envs.household import load_world
        >>> acts = ground_actions(load_world().scene)
        >>> sorted({a.verb for a in acts}) == sorted(CORE_VERBS)
        True
    """
    objs = scene.objects
    if verbs is None:
        verbs = CORE_VERBS if scene.verbs is None else scene.verbs
    verbs = set(verbs)
    vh = not verbs <= set(CORE_VERBS)
    things = [o for o in objs if not o.is_room and not o.has("BODY_PART")]
    grabs = [objs[g] for g in scene.grabbables]
    hosts = sorted(set(scene.containers) | set(scene.surfaces))
    out: list[tuple[str, tuple[int, ...]]] = []
    out += [("walk", (o.index,)) for o in objs if not o.has("BODY_PART")]
    out += [("find", (o.index,)) for o in (objs if vh else things) if not o.is_room]
    out += [("grab", (o.index,)) for o in grabs]
    for verb in ("open", "close"):
        out += [(verb, (o.index,)) for o in things if o.has("CAN_OPEN")]
    for verb in ("switchon", "switchoff"):
        out += [(verb, (o.index,)) for o in things if o.has("HAS_SWITCH")]
    into = hosts if vh else scene.containers
    onto = sorted(set(hosts) | set(scene.grabbables)) if vh else scene.surfaces
    out += [("putin", (g.index, c)) for g in grabs for c in into if c != g.index]
    out += [("putback", (g.index, s)) for g in grabs for s in onto if s != g.index]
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
    out += _further(scene, [o for o in objs if not o.is_room] if vh else things, grabs)
    return tuple(_ground(scene, verb, args) for verb, args in out if verb in verbs)


def _further(
    scene: Scene, things: list[SceneObject], grabs: list[SceneObject]
) -> list[tuple[str, tuple[int, ...]]]:
    """The groundings of the verbs after :data:`CORE_VERBS` (VirtualHome's affordances)."""
    objs = scene.objects
    out: list[tuple[str, tuple[int, ...]]] = []
    for verb in ("touch", "pointat", "push"):
        out += [(verb, (o.index,)) for o in things]
    out += [
        ("type", (o.index,)) for o in things if o.has("HAS_SWITCH") or o.class_name == "keyboard"
    ]
    out += [("read", (o.index,)) for o in grabs if o.has("READABLE")]
    for verb in ("pull", "move"):
        out += [
            (verb, (o.index,)) for o in things if o.has("MOVABLE") or o.class_name in MOVE_CLASSES
        ]
    out += [
        ("squeeze", (o.index,)) for o in things if o.has("CLOTHES") or o.class_name in SQUEEZABLE
    ]
    out += [("cut", (o.index,)) for o in things if o.has("EATABLE") and o.has("CUTTABLE")]
    out += [("greet", (o.index,)) for o in things if o.has("PERSON")]
    out += [("sleep", ()), ("wakeup", ())]
    out += [("lie", (o.index,)) for o in things if o.has("LIEABLE")]
    out += [("wipe", (o.index,)) for o in things]
    pourable = [g for g in grabs if g.has("POURABLE") or g.has("DRINKABLE")]
    into = [
        o for o in objs if not o.is_room and (o.has("RECIPIENT") or o.class_name in POUR_TARGETS)
    ]
    out += [("pour", (g.index, d.index)) for g in pourable for d in into if d.index != g.index]
    for verb in ("plugin", "plugout"):
        out += [(verb, (o.index,)) for o in things if o.has("HAS_PLUG")]
    if scene.remembers_grabs:  # it needs to know where a held object came from
        out += [("putobjback", (g.index,)) for g in grabs]
    for verb in ("puton", "putoff"):
        out += [(verb, (g.index,)) for g in grabs if g.has("CLOTHES")]
    return out


def _ground(scene: Scene, verb: str, args: tuple[int, ...]) -> GroundAction:
    objs = scene.objects
    text = " ".join([f"[{verb}]"] + [objs[a].script() for a in args])
    event = "_".join([verb] + [objs[a].name for a in args])
    return GroundAction(verb, args, text, event)


_LINE = re.compile(r"^\s*(?:<\s*char\d+\s*>\s*)?\[\s*([A-Za-z_]+)\s*\]\s*(.*?)\s*$")
_ARG = re.compile(r"<\s*([^<>]+?)\s*>\s*(?:\(\s*(\d+)(?:\.(\d+))?\s*\))?")


def parse_script_line(line: str) -> tuple[str, tuple[tuple[str, int | None], ...]]:
    """Split a VirtualHome script line into its verb and ``(name, id or None)`` arguments.

    Accepts ``[Walk] <kitchen>``, ``[putin] <salmon> (1) <microwave> (2)``, VirtualHome's
    ``(1.20)`` ids (node 20: its program files write ``(1.<id>)``), the multi-agent prefix
    ``<char0> [walk] ...``, a few verb aliases (``[puton]`` with two objects =
    ``[putback]``; with one it puts clothes on), and ``<Kitchen Table>`` (lower-cased,
    spaces become ``_``).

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
    if verb == "putback" and m.group(1).lower() == "puton" and len(args) == 1:
        verb = "puton"  # [puton] <clothes>: wear them; [puton] <x> <table>: [putback]
    if len(args) != VERBS[verb]:
        raise ScriptError(f"[{verb}] takes {VERBS[verb]} object(s), got {len(args)} in {line!r}")
    return verb, tuple(args)
