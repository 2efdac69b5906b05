"""Household actions in VirtualHome script form, their preconditions and effects.

Contents:

* :data:`VERBS` -- the supported script verbs and their arity.
* :class:`GroundAction` -- one grounded action (verb + objects), its script text and event AP.
* :func:`ground_actions` -- every grounded action a scene offers (the Discrete action space).
* :func:`parse_script_line` -- ``"[putin] <salmon> (20) <microwave>"`` -> verb + objects.
* :func:`transition` -- the transition function: the next :data:`State`, or the reason in
  words why the action is not executable (the world is then unchanged).

Preconditions follow VirtualHome's symbolic executor (``evolving_graph/execution.py``):

=========== ====================================================================
verb        executable when
=========== ====================================================================
walk        standing (not sitting); walking to an object makes it, what it
            stands on/in and (CAN_OPEN objects) what is inside it close
find        the object is near (then it becomes close), else as ``walk``
grab        GRABBABLE, near, not held, not inside something closed, a free hand
open        CAN_OPEN, near, closed, not switched on, a free hand
close       CAN_OPEN, near, open
switchon    HAS_SWITCH, near, off (+ the object's ``requires``)
switchoff   HAS_SWITCH, near, on
putin       holding the object, the container near, CONTAINERS, open if CAN_OPEN
putback     holding the object, the surface near, SURFACES
sit         SITTABLE, near, not sitting, fewer things on it than its
            :data:`SEAT_CAPACITY`; one then faces what the seat faces
standup     sitting
lookat      facing the object, or facing a seat that faces it
turnto      always (one then faces the object)
watch       LOOKABLE, in the same room, facing it (standing: or a seat facing
            it), not inside something closed
wash        near (+ ``requires``); makes the object clean
drink       DRINKABLE or RECIPIENT, held
eat         EATABLE, near
drop        holding the object; it lands on the floor of the room, close by
=========== ====================================================================

Any verb also checks the object's ``requires`` entry for that verb (scene YAML).

Example:
    >>> parse_script_line("[putin] <salmon> (20) <microwave>")
    ('putin', (('salmon', 20), ('microwave', None)))
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from safe_llm_gym.envs.household.scene import (
    _CLEAN_BIT,
    _ON_BIT,
    _OPEN_BIT,
    HELD,
    INSIDE,
    ON,
    Scene,
    State,
)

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
_VERB_CODE = {v: k for k, v in enumerate(VERBS)}


#: How many things (objects put on it) a seat of a VirtualHome class takes; others take 1.
#: The numbers are VirtualHome's (``SitExecutor._MAX_OCCUPANCIES`` in ``evolving_graph``).
SEAT_CAPACITY: dict[str, int] = {
    "couch": 4,
    "bed": 4,
    "chair": 1,
    "loveseat": 2,
    "sofa": 4,
    "toilet": 1,
    "pianobench": 2,
    "bench": 2,
}


def seat_capacity(class_name: str) -> int:
    """How many things a seat of ``class_name`` takes before one cannot sit on it.

    Example:
        >>> seat_capacity("sofa"), seat_capacity("stool")
        (4, 1)
    """
    return SEAT_CAPACITY.get(class_name, 1)


class ScriptError(ValueError):
    """A script line that does not parse or names no action of the scene."""


@dataclass(frozen=True)
class GroundAction:
    """A grounded action.

    Parameters:
        verb: script verb (a key of :data:`VERBS`).
        args: object indices (0, 1 or 2 of them).
        text: script text, ``[putin] <salmon> (20) <microwave> (14)``.
        event: the event AP, ``putin_salmon_microwave``.
    """

    verb: str
    args: tuple[int, ...]
    text: str
    event: str


def ground_actions(scene: Scene) -> tuple[GroundAction, ...]:
    """Every grounded action of ``scene``, in a fixed order (the Discrete action indices).

    Only type-correct combinations are grounded (``grab`` of GRABBABLE objects, ``putin``
    into CONTAINERS, ...); preconditions are checked by :func:`transition`.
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

    Raises:
        ScriptError: the line has no ``[verb]``, an unknown verb or the wrong arity.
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


def _o(scene: Scene, i: int) -> str:
    return f"<{scene.objects[i].name}>"


def _check_requires(scene: Scene, state: State, verb: str, i: int) -> str:
    req = scene.objects[i].requires
    if not req or verb not in req:
        return ""
    facts = scene.facts(state)
    for alts in req[verb]:
        if not any(a in facts for a in alts):
            need = " or ".join(alts)
            return f"[{verb}] {_o(scene, i)} needs {need}"
    return ""


def _free_hand(state: State) -> int:
    if state[4] < 0:
        return 4
    if state[5] < 0:
        return 5
    return -1


def _inside_closed(scene: Scene, state: State, x: int) -> bool:
    """Whether ``x`` is inside a closed (openable) object."""
    slot = scene.grab_slot.get(x)
    if slot is not None:
        code = state[6][slot]
        if code < 0 or code & 1 != INSIDE:
            return False
        p = code >> 1
    else:
        p = scene.static_parent[x]
        if p < 0 or scene.static_relation[x] != INSIDE:
            return False
    o = scene.objects[p]
    return not o.is_room and o.has("CAN_OPEN") and not state[7] >> (3 * p + _OPEN_BIT) & 1


def _not_near(scene: Scene, verb: str, i: int) -> str:
    return f"{_o(scene, i)} is not close: [walk] to {_o(scene, i)} before [{verb}]"


def transition(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    """Execute ``[verb] args`` in ``state``.

    Returns:
        The next state, or a non-empty string: why the action is not executable (then the
        world is unchanged). Pure: ``state`` is never modified.

    Example:
        >>> scene = Scene.from_dict({"rooms": ["kitchen"], "objects": [
        ...     {"name": "microwave", "room": "kitchen",
        ...      "properties": ["CAN_OPEN", "CONTAINERS"]},
        ...     {"name": "table", "room": "kitchen", "properties": ["SURFACES"]},
        ...     {"name": "salmon", "on": "table", "properties": ["GRABBABLE"]}]})
        >>> s = scene.initial_state()
        >>> mw, sal = scene.by_name["microwave"].index, scene.by_name["salmon"].index
        >>> transition(scene, s, "grab", (sal,))
        '<salmon> is not close: [walk] to <salmon> before [grab]'
        >>> s = transition(scene, s, "walk", (sal,)); s = transition(scene, s, "grab", (sal,))
        >>> s = transition(scene, s, "walk", (mw,))
        >>> transition(scene, s, "putin", (sal, mw))
        '<microwave> is closed: open it before [putin]'
    """
    room, close, facing, sit_on, rh, lh, parents, flags = state
    objs = scene.objects
    if verb == "walk" or (verb == "find" and not scene.is_near(state, args[0])):
        (x,) = args
        if objs[x].has("BODY_PART"):
            return f"{_o(scene, x)} is part of you: there is nowhere to walk to"
        if sit_on >= 0:
            return f"you are sitting on {_o(scene, sit_on)}: [standup] before [{verb}]"
        if objs[x].is_room:
            return (x, frozenset(), -1, -1, rh, lh, parents, flags)
        p = scene.parent_of(state, x)
        walked = frozenset({x, p}) if p >= 0 and not objs[p].is_room else frozenset({x})
        if objs[x].has("CAN_OPEN"):  # walking to a box makes what is inside it close too
            inside = x * 2 + INSIDE
            walked = walked.union(
                scene.static_inside[x],
                (g for g, code in zip(scene.grabbables, parents, strict=True) if code == inside),
            )
        return (scene.room_of(state, x), walked, -1, -1, rh, lh, parents, flags)
    if verb == "find":
        (x,) = args
        if x in scene.body_parts or x in close:
            return (room, close, -1, sit_on, rh, lh, parents, flags)
        return (room, close | {x}, -1, sit_on, rh, lh, parents, flags)
    if verb == "standup":
        if sit_on < 0:
            return "you are not sitting: nothing to [standup] from"
        return (room, close, facing, -1, rh, lh, parents, flags)
    x = args[0]
    why = _check_requires(scene, state, verb, x)
    if verb == "grab":
        slot = scene.grab_slot[x]
        code = parents[slot]
        if code == HELD:
            return f"you already hold {_o(scene, x)}"
        if not scene.is_near(state, x):
            return _not_near(scene, verb, x)
        p = code >> 1
        if code & 1 == INSIDE and objs[p].has("CAN_OPEN") and not flags >> (3 * p) & 1:
            return (
                f"{_o(scene, x)} is inside {_o(scene, p)}, which is closed: open it before [grab]"
            )
        hand = _free_hand(state)
        if hand < 0:
            return "both hands are full: [putback], [putin] or [drop] something before [grab]"
        if why:
            return why
        new_parents = parents[:slot] + (HELD,) + parents[slot + 1 :]
        new_close = close | {x} if objs[p].is_room else close | {x, p}
        if hand == 4:
            return (room, new_close, facing, sit_on, x, lh, new_parents, flags)
        return (room, new_close, facing, sit_on, rh, x, new_parents, flags)
    if verb in ("open", "close"):
        if not scene.is_near(state, x):
            return _not_near(scene, verb, x)
        bit = 1 << (3 * x + _OPEN_BIT)
        is_open = bool(flags & bit)
        if verb == "open":
            if is_open:
                return f"{_o(scene, x)} is already open"
            if flags >> (3 * x + _ON_BIT) & 1 and objs[x].has("HAS_SWITCH"):
                return f"{_o(scene, x)} is still on: [switchoff] it before [open]"
            if _free_hand(state) < 0:
                return "both hands are full: free a hand before [open]"
            if why:
                return why
            return (room, close, facing, sit_on, rh, lh, parents, flags | bit)
        if not is_open:
            return f"{_o(scene, x)} is already closed"
        if why:
            return why
        return (room, close, facing, sit_on, rh, lh, parents, flags & ~bit)
    if verb in ("switchon", "switchoff"):
        if not scene.is_near(state, x):
            return _not_near(scene, verb, x)
        bit = 1 << (3 * x + _ON_BIT)
        is_on = bool(flags & bit)
        if verb == "switchon":
            if is_on:
                return f"{_o(scene, x)} is already on"
            if why:
                return why
            return (room, close, facing, sit_on, rh, lh, parents, flags | bit)
        if not is_on:
            return f"{_o(scene, x)} is already off"
        if why:
            return why
        return (room, close, facing, sit_on, rh, lh, parents, flags & ~bit)
    if verb in ("putin", "putback", "drop"):
        if rh != x and lh != x:
            return f"you are not holding {_o(scene, x)}: [grab] it before [{verb}]"
        slot = scene.grab_slot[x]
        if verb == "drop":
            code = room * 2 + INSIDE
            dest = -1
        else:
            dest = args[1]
            if not scene.is_near(state, dest):
                return _not_near(scene, verb, dest)
            if verb == "putin":
                if objs[dest].has("CAN_OPEN") and not flags >> (3 * dest + _OPEN_BIT) & 1:
                    return f"{_o(scene, dest)} is closed: open it before [putin]"
                code = dest * 2 + INSIDE
            else:
                code = dest * 2 + ON
        if why:
            return why
        new_parents = parents[:slot] + (code,) + parents[slot + 1 :]
        new_close = close | {dest} if dest >= 0 else close | {x}
        nrh = -1 if rh == x else rh
        nlh = -1 if lh == x else lh
        return (room, new_close, facing, sit_on, nrh, nlh, new_parents, flags)
    if verb == "sit":
        if sit_on >= 0:
            return f"you are already sitting on {_o(scene, sit_on)}"
        if not scene.is_near(state, x):
            return _not_near(scene, verb, x)
        on_it = scene.static_on_count[x] + parents.count(x * 2 + ON)
        if on_it >= seat_capacity(objs[x].class_name):
            return f"there is no room on {_o(scene, x)}: take things off it before [sit]"
        if why:
            return why
        return (room, close, objs[x].facing, x, rh, lh, parents, flags)
    if verb == "turnto":
        if why:
            return why
        return (room, close, x, sit_on, rh, lh, parents, flags)
    if verb == "lookat":
        if facing != x and (facing < 0 or objs[facing].facing != x):
            return f"you do not face {_o(scene, x)}: [turnto] it before [lookat]"
        return why or state
    if verb == "watch":
        if scene.room_of(state, x) != room:
            return f"{_o(scene, x)} is not in this room: [walk] to it before [watch]"
        seated = sit_on >= 0 and objs[x].class_name != "computer"  # VirtualHome's exception
        if facing != x and (seated or facing < 0 or objs[facing].facing != x):
            return f"you do not face {_o(scene, x)}: [turnto] it (or sit facing it) before [watch]"
        if _inside_closed(scene, state, x):
            p = scene.parent_of(state, x)
            return f"{_o(scene, x)} is inside {_o(scene, p)}, which is closed: open it first"
        return why or state
    if verb == "wash":
        if not scene.is_near(state, x):
            return _not_near(scene, verb, x)
        if why:
            return why
        return (room, close, facing, sit_on, rh, lh, parents, flags | 1 << (3 * x + _CLEAN_BIT))
    if verb == "drink":
        if rh != x and lh != x:
            return f"you are not holding {_o(scene, x)}: [grab] it before [drink]"
        return why or state
    if verb == "eat":
        if not scene.is_near(state, x):
            return _not_near(scene, verb, x)
        return why or state
    raise ValueError(f"unknown verb {verb!r}; expected one of {', '.join(VERBS)}")
