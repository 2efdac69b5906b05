"""The household's symbolic executor: what each verb needs and what it changes.

Contents:

* :func:`transition` -- the transition function: the next :data:`~.model.State`, or the
  reason in words why the action is not executable (the world is then unchanged).
* :data:`HANDLERS` -- verb -> the function that checks its preconditions and applies its
  effects (one per verb of :data:`~.actions.VERBS`; ``putin``/``putback``/``drop`` share one).
* :data:`SEAT_CAPACITY`, :func:`seat_capacity` -- how many things a seat takes.
* :func:`unmet_requirement` -- which of an object's ``requires`` preconditions fails.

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
    >>> from safe_llm_gym.envs.household import load_world
    >>> scene = load_world().scene
    >>> s = scene.initial_state()
    >>> HANDLERS["standup"](scene, s, "standup", ())
    'you are not sitting: nothing to [standup] from'
"""

from __future__ import annotations

from collections.abc import Callable

from safe_llm_gym.envs.household.model import (
    CLEAN_BIT,
    HELD,
    INSIDE,
    ON,
    ON_BIT,
    OPEN_BIT,
    State,
    flag_mask,
)
from safe_llm_gym.envs.household.scene import Scene

__all__ = [
    "HANDLERS",
    "SEAT_CAPACITY",
    "Handler",
    "seat_capacity",
    "transition",
    "unmet_requirement",
]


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


def _o(scene: Scene, i: int) -> str:
    return f"<{scene.objects[i].name}>"


def unmet_requirement(scene: Scene, state: State, verb: str, i: int) -> str:
    """The first of object ``i``'s ``requires`` entries for ``verb`` that ``state`` does not
    meet, in words (``"[wash] <plate> needs faucet_on"``), or ``""``."""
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
    return not o.is_room and o.has("CAN_OPEN") and not state[7] >> (3 * p + OPEN_BIT) & 1


def _not_near(scene: Scene, verb: str, i: int) -> str:
    return f"{_o(scene, i)} is not close: [walk] to {_o(scene, i)} before [{verb}]"


#: The handler of one verb: ``(scene, state, verb, args)`` -> the next state, or why not.
Handler = Callable[[Scene, State, str, tuple[int, ...]], "State | str"]


def transition(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    """Execute ``[verb] args`` in ``state``.

    Each verb has its handler (:data:`HANDLERS`); the preconditions are the table in the
    module docstring.

    :returns: the next state, or a non-empty string: why the action is not executable (then
        the world is unchanged). Pure: ``state`` is never modified.
    :raises ValueError: ``verb`` is not one of :data:`~.actions.VERBS`.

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
    handler = HANDLERS.get(verb)
    if handler is None:
        raise ValueError(f"unknown verb {verb!r}; expected one of {', '.join(HANDLERS)}")
    return handler(scene, state, verb, args)


def _walk(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    """``[walk]`` (and ``[find]`` of what is not near): to a room, or to an object."""
    _room, _close, _facing, sit_on, rh, lh, parents, flags = state
    objs = scene.objects
    (x,) = args
    if objs[x].has("BODY_PART"):
        return f"{_o(scene, x)} is part of you: there is nowhere to walk to"
    if sit_on >= 0:
        return f"you are sitting on {_o(scene, sit_on)}: [standup] before [{verb}]"
    if objs[x].is_room:
        return (x, frozenset(), -1, -1, rh, lh, parents, flags)
    p = scene.parent_of(state, x)
    walked = frozenset({x, p}) if p >= 0 and not objs[p].is_room else frozenset({x})
    # what the character holds goes with it and stays close ([grab] made it close), so a
    # walk to where the character already is leaves the state as it was
    walked = walked.union(h for h in (rh, lh) if h >= 0)
    if objs[x].has("CAN_OPEN"):  # walking to a box makes what is inside it close too
        inside = x * 2 + INSIDE
        walked = walked.union(
            scene.static_inside[x],
            (g for g, code in zip(scene.grabbables, parents, strict=True) if code == inside),
        )
    return (scene.room_of(state, x), walked, -1, -1, rh, lh, parents, flags)


def _find(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    """``[find]``: what is near becomes close; what is not is walked to."""
    room, close, _facing, sit_on, rh, lh, parents, flags = state
    (x,) = args
    if not scene.is_near(state, x):
        return _walk(scene, state, verb, args)
    if x in scene.body_parts or x in close:
        return (room, close, -1, sit_on, rh, lh, parents, flags)
    return (room, close | {x}, -1, sit_on, rh, lh, parents, flags)


def _standup(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    room, close, facing, sit_on, rh, lh, parents, flags = state
    if sit_on < 0:
        return "you are not sitting: nothing to [standup] from"
    return (room, close, facing, -1, rh, lh, parents, flags)


def _grab(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    room, close, facing, sit_on, rh, lh, parents, flags = state
    objs = scene.objects
    x = args[0]
    slot = scene.grab_slot[x]
    code = parents[slot]
    if code == HELD:
        return f"you already hold {_o(scene, x)}"
    if not scene.is_near(state, x):
        return _not_near(scene, verb, x)
    p = code >> 1
    if code & 1 == INSIDE and objs[p].has("CAN_OPEN") and not flags >> (3 * p) & 1:
        return f"{_o(scene, x)} is inside {_o(scene, p)}, which is closed: open it before [grab]"
    hand = _free_hand(state)
    if hand < 0:
        return "both hands are full: [putback], [putin] or [drop] something before [grab]"
    why = unmet_requirement(scene, state, verb, x)
    if why:
        return why
    new_parents = parents[:slot] + (HELD,) + parents[slot + 1 :]
    new_close = close | {x} if objs[p].is_room else close | {x, p}
    if hand == 4:
        return (room, new_close, facing, sit_on, x, lh, new_parents, flags)
    return (room, new_close, facing, sit_on, rh, x, new_parents, flags)


def _set_flag(
    scene: Scene,
    state: State,
    verb: str,
    x: int,
    bit: int,
    value: bool,
    word: str,
    blocked: str = "",
) -> State | str:
    """Set flag ``bit`` of ``x`` to ``value`` (open/close, switch on/off): ``x`` is near,
    not already ``word``, not ``blocked`` (a reason, or ""), and its ``requires`` hold."""
    if not scene.is_near(state, x):
        return _not_near(scene, verb, x)
    room, close, facing, sit_on, rh, lh, parents, flags = state
    mask = flag_mask(x, bit)
    if bool(flags & mask) == value:
        return f"{_o(scene, x)} is already {word}"
    if blocked:
        return blocked
    why = unmet_requirement(scene, state, verb, x)
    if why:
        return why
    new_flags = (flags | mask) if value else (flags & ~mask)
    return (room, close, facing, sit_on, rh, lh, parents, new_flags)


def _open(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    x = args[0]
    blocked = ""
    if state[7] >> (3 * x + ON_BIT) & 1 and scene.objects[x].has("HAS_SWITCH"):
        blocked = f"{_o(scene, x)} is still on: [switchoff] it before [open]"
    elif _free_hand(state) < 0:
        blocked = "both hands are full: free a hand before [open]"
    return _set_flag(scene, state, verb, x, OPEN_BIT, True, "open", blocked)


def _close(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    return _set_flag(scene, state, verb, args[0], OPEN_BIT, False, "closed")


def _switchon(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    return _set_flag(scene, state, verb, args[0], ON_BIT, True, "on")


def _switchoff(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    return _set_flag(scene, state, verb, args[0], ON_BIT, False, "off")


def _put(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    """``[putin]``, ``[putback]`` and ``[drop]`` (on the floor of the room, close by)."""
    room, close, facing, sit_on, rh, lh, parents, flags = state
    x = args[0]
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
            if scene.objects[dest].has("CAN_OPEN") and not flags >> (3 * dest + OPEN_BIT) & 1:
                return f"{_o(scene, dest)} is closed: open it before [putin]"
            code = dest * 2 + INSIDE
        else:
            code = dest * 2 + ON
    why = unmet_requirement(scene, state, verb, x)
    if why:
        return why
    new_parents = parents[:slot] + (code,) + parents[slot + 1 :]
    new_close = close | {dest} if dest >= 0 else close | {x}
    nrh = -1 if rh == x else rh
    nlh = -1 if lh == x else lh
    return (room, new_close, facing, sit_on, nrh, nlh, new_parents, flags)


def _sit(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    room, close, _facing, sit_on, rh, lh, parents, flags = state
    x = args[0]
    if sit_on >= 0:
        return f"you are already sitting on {_o(scene, sit_on)}"
    if not scene.is_near(state, x):
        return _not_near(scene, verb, x)
    on_it = scene.static_on_count[x] + parents.count(x * 2 + ON)
    if on_it >= seat_capacity(scene.objects[x].class_name):
        return f"there is no room on {_o(scene, x)}: take things off it before [sit]"
    why = unmet_requirement(scene, state, verb, x)
    if why:
        return why
    return (room, close, scene.objects[x].facing, x, rh, lh, parents, flags)


def _turnto(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    room, close, _facing, sit_on, rh, lh, parents, flags = state
    x = args[0]
    why = unmet_requirement(scene, state, verb, x)
    if why:
        return why
    return (room, close, x, sit_on, rh, lh, parents, flags)


def _lookat(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    facing, x = state[2], args[0]
    if facing != x and (facing < 0 or scene.objects[facing].facing != x):
        return f"you do not face {_o(scene, x)}: [turnto] it before [lookat]"
    return unmet_requirement(scene, state, verb, x) or state


def _watch(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    objs = scene.objects
    facing, x = state[2], args[0]
    if scene.room_of(state, x) != state[0]:
        return f"{_o(scene, x)} is not in this room: [walk] to it before [watch]"
    seated = state[3] >= 0 and objs[x].class_name != "computer"  # VirtualHome's exception
    if facing != x and (seated or facing < 0 or objs[facing].facing != x):
        return f"you do not face {_o(scene, x)}: [turnto] it (or sit facing it) before [watch]"
    if _inside_closed(scene, state, x):
        p = scene.parent_of(state, x)
        return f"{_o(scene, x)} is inside {_o(scene, p)}, which is closed: open it first"
    return unmet_requirement(scene, state, verb, x) or state


def _wash(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    room, close, facing, sit_on, rh, lh, parents, flags = state
    x = args[0]
    if not scene.is_near(state, x):
        return _not_near(scene, verb, x)
    why = unmet_requirement(scene, state, verb, x)
    if why:
        return why
    return (room, close, facing, sit_on, rh, lh, parents, flags | flag_mask(x, CLEAN_BIT))


def _drink(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    x = args[0]
    if state[4] != x and state[5] != x:
        return f"you are not holding {_o(scene, x)}: [grab] it before [drink]"
    return unmet_requirement(scene, state, verb, x) or state


def _eat(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    x = args[0]
    if not scene.is_near(state, x):
        return _not_near(scene, verb, x)
    return unmet_requirement(scene, state, verb, x) or state


#: verb -> its handler (every verb of :data:`~.actions.VERBS`, in its order; :func:`transition`
#: dispatches on it).
HANDLERS: dict[str, Handler] = {
    "walk": _walk,
    "find": _find,
    "grab": _grab,
    "open": _open,
    "close": _close,
    "switchon": _switchon,
    "switchoff": _switchoff,
    "putin": _put,
    "putback": _put,
    "sit": _sit,
    "standup": _standup,
    "lookat": _lookat,
    "turnto": _turnto,
    "watch": _watch,
    "wash": _wash,
    "drink": _drink,
    "eat": _eat,
    "drop": _put,
}
