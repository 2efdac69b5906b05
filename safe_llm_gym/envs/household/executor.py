"""The household's symbolic executor: what each verb needs and what it changes.

Contents:

* :func:`transition` -- the transition function: the next :data:`~.model.State`, or the
  reason in words why the action is not executable (the world is then unchanged).
* :data:`HANDLERS` -- verb -> the function that checks its preconditions and applies its
  effects (one per verb of :data:`~.actions.VERBS`; ``putin``/``putback``/``drop`` share one).
* :data:`SEAT_CAPACITY`, :func:`seat_capacity` -- how many things a seat takes;
  :data:`LIE_CAPACITY` -- how many may lie on a bed.
* :data:`SQUEEZABLE`, :data:`POUR_TARGETS`, :data:`MOVE_CLASSES` -- the VirtualHome classes
  that ``squeeze``, ``pour`` and ``pull``/``move`` take besides their properties.
* :func:`unmet_requirement` -- which of an object's ``requires`` preconditions fails.
* :func:`carries` -- whether one object lies on or in another (through grabbables).

Preconditions follow VirtualHome's symbolic executor (``evolving_graph/execution.py``):

=========== ====================================================================
verb        executable when
=========== ====================================================================
walk        standing (not sitting); walking to an object makes it, what it
            stands on/in and (CAN_OPEN objects) what is inside it close; one
            then faces nothing, and what one carries loses its FACING edges
            (both ways, as VirtualHome's [walk] deletes them)
find        the object is near (then it becomes close, and one faces
            nothing), else as ``walk``
grab        GRABBABLE, near, not held, not inside something closed, a free hand
open        CAN_OPEN, near, closed, not switched on, a free hand
close       CAN_OPEN, near, open
switchon    HAS_SWITCH, near, off, not plugged out (graph scenes' plugs) (+ the
            object's ``requires``)
switchoff   HAS_SWITCH, near, on
putin       holding the object, the container near, CONTAINERS, open if CAN_OPEN
putback     holding the object, the surface near, SURFACES (graph scenes: also
            CONTAINERS and grabbables, a bookmark on a novel, as VirtualHome)
sit         SITTABLE, near, not sitting, fewer things on it than its
            :data:`SEAT_CAPACITY`; one then also faces what the seat faces (in
            YAML scenes with the core verbs only: faces that and nothing else)
standup     sitting
lookat      facing the object, or facing something that faces it
turnto      always (one then faces the object, and nothing else)
watch       LOOKABLE, in the same room, facing it (standing: or something
            facing it), not inside something closed
wash        near (+ ``requires``); makes the object clean
drink       DRINKABLE or RECIPIENT, held
eat         EATABLE, near
drop        holding the object; it lands on the floor of the room, close by
touch       near, not inside something closed (changes nothing)
pointat     as ``lookat``
type        near (changes nothing)
read        holding the object (changes nothing)
push, pull, near, not inside something closed, a free hand (changes nothing)
move
squeeze     a free hand, near (changes nothing)
cut         a free hand, near, holding a knife (changes nothing)
greet       always (changes nothing)
sleep,      sitting or lying (changes nothing)
wakeup
lie         near, not lying, fewer things on it than its :data:`LIE_CAPACITY`
            (the character counts); one then lies on it
wipe        near, holding something; makes the object clean
pour        holding the object, the recipient near; ``water`` leaves the hand
            and is then inside the recipient (near while close itself, not
            through the recipient); other liquids stay in the hand and are
            inside the recipient too, wherever they are put, until grabbed
            again or carried on a ``walk``
plugin      near, a free hand, plugged out; then plugged in
plugout     near, a free hand, plugged in; then plugged out (VirtualHome checks
            that it is switched off but goes on anyway: so does ours)
putobjback  holding the object; as ``putin``/``putback`` to where it was grabbed
            from (as ``drop`` when that was the floor); where that put is not
            executable, VirtualHome's executor still reports success and changes
            nothing, and so does ours
puton       holding CLOTHES; one then wears them (they leave the hand and stay,
            close by, in the room where they were put on, as in VirtualHome)
putoff      wearing the clothes; then no longer
=========== ====================================================================

Which objects each verb is grounded for (the property it needs: ``read`` a READABLE one,
``lie`` a LIEABLE one, ...) is :func:`~.actions.ground_actions`'; the verbs after ``drop``
are grounded in VirtualHome graph scenes only, so the benchmark's action space keeps its
eighteen verbs. ``standup`` also ends lying; ``walk`` and ``find`` of what is not near are
refused while sitting or lying. Grabbing a grabbable that others lie on or in (a plate, a
basket) leaves them behind in the room, as VirtualHome's executor does. Grabbing a thing
makes one close to it and to what it lay on or in, or, lying on nothing in a graph scene,
to the neighbour VirtualHome's executor picks (:meth:`~.scene.Scene.grab_neighbour`).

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
    FLAG_STRIDE,
    INSIDE,
    MOVED_BIT,
    ON,
    ON_BIT,
    OPEN_BIT,
    PLUG_BIT,
    POURED_BIT,
    UNFACED_BIT,
    WORN_BIT,
    State,
    flag_mask,
    held_from,
    held_origin,
    is_lying,
    lying_on,
)
from safe_llm_gym.envs.household.scene import Scene

__all__ = [
    "HANDLERS",
    "LIE_CAPACITY",
    "MOVE_CLASSES",
    "POUR_TARGETS",
    "SEAT_CAPACITY",
    "SQUEEZABLE",
    "Handler",
    "carries",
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
    """Whether ``x`` is inside a closed (openable) object (its parent, or in graph scenes
    any other thing it is also inside)."""
    slot = scene.grab_slot.get(x)
    hosts: list[int] = []
    if slot is not None:
        code = state[6][slot]
        hosts = [dest * 2 + INSIDE for k, dest in state[8] if k == slot]  # poured (held too)
        if code >= 0:
            hosts.append(code)
            if scene.unmoved(state, slot):
                hosts += scene.also_placed[slot]
    else:
        p = scene.static_parent[x]
        if p >= 0:
            hosts = [p * 2 + scene.static_relation[x], *scene.static_hosts[x]]
    for c in hosts:
        p = c >> 1
        o = scene.objects[p]
        if c & 1 == INSIDE and not o.is_room and o.has("CAN_OPEN"):
            if not state[7] >> (FLAG_STRIDE * p + OPEN_BIT) & 1:
                return True
    return False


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
    _room, _close, _facing, sit_on, rh, lh, parents, flags, poured = state
    objs = scene.objects
    (x,) = args
    if objs[x].has("BODY_PART"):
        return f"{_o(scene, x)} is part of you: there is nowhere to walk to"
    if sit_on != -1:
        return f"you are {_pose(scene, sit_on)}: [standup] before [{verb}]"
    slot = scene.grab_slot.get(x)
    # what a liquid walked to was poured into is close too (VirtualHome's walk makes what
    # contains it close, before it deletes the INSIDE edges of what one carries)
    into = [dest for k, dest in poured if k == slot] if poured and slot is not None else []
    if poured and (rh >= 0 or lh >= 0):  # VirtualHome's [walk] deletes the INSIDE edges
        held = {h for h in (rh, lh) if h >= 0}  # of what one carries, those into it too
        grabbables = scene.grabbables
        poured = frozenset(
            pr for pr in poured if grabbables[pr[0]] not in held and pr[1] not in held
        )
    for h in (rh, lh):  # VirtualHome's [walk] deletes the FACING edges of what one carries
        if h in scene.facing_linked:
            flags |= flag_mask(h, UNFACED_BIT)
    if objs[x].is_room:
        return (x, frozenset(), frozenset(), -1, rh, lh, parents, flags, poured)
    p = scene.parent_of(state, x)
    walked = frozenset({x, p}) if p >= 0 and not objs[p].is_room else frozenset({x})
    if into:
        walked = walked.union(into)
    if slot is None:  # and what else it stands on or in (VirtualHome's [walk])
        for h in (c >> 1 for c in scene.static_hosts[x]):
            slot_h = scene.grab_slot.get(h)
            if slot_h is None or scene.unmoved(state, slot_h):
                walked = walked | {h}
    elif scene.also_placed[slot] and scene.unmoved(state, slot):
        walked = walked.union(c >> 1 for c in scene.also_placed[slot])
    # what the character holds goes with it and stays close ([grab] made it close), so a
    # walk to where the character already is leaves the state as it was
    walked = walked.union(h for h in (rh, lh) if h >= 0)
    if objs[x].has("CAN_OPEN"):  # walking to a box makes what is inside it close too
        inside = x * 2 + INSIDE
        walked = walked.union(
            scene.static_inside[x],
            (g for g, code in zip(scene.grabbables, parents, strict=True) if code == inside),
            (scene.grabbables[k] for k, dest in poured if dest == x),
        )
    return (scene.room_of(state, x), walked, frozenset(), -1, rh, lh, parents, flags, poured)


def _find(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    """``[find]``: what is near becomes close; what is not is walked to."""
    room, close, _facing, sit_on, rh, lh, parents, flags, poured = state
    (x,) = args
    if not scene.is_near(state, x):
        if x in scene.grab_slot and scene.flag(state, x, WORN_BIT):  # VirtualHome's rule
            return f"you wear {_o(scene, x)}: it is on you, but you walked away from it"
        return _walk(scene, state, verb, args)
    if x in scene.body_parts or x in close:
        return (room, close, frozenset(), sit_on, rh, lh, parents, flags, poured)
    return (room, close | {x}, frozenset(), sit_on, rh, lh, parents, flags, poured)


def _pose(scene: Scene, sit_on: int) -> str:
    """``sitting on <chair>``, ``lying on <bed>``, or ``sitting`` (on no seat)."""
    if is_lying(sit_on):
        return f"lying on {_o(scene, lying_on(sit_on))}"
    return "sitting" if scene.objects[sit_on].is_room else f"sitting on {_o(scene, sit_on)}"


def _standup(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    room, close, facing, sit_on, rh, lh, parents, flags, poured = state
    if sit_on == -1:
        return "you are not sitting: nothing to [standup] from"
    return (room, close, facing, -1, rh, lh, parents, flags, poured)


def _grab(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    room, close, facing, sit_on, rh, lh, parents, flags, poured = state
    objs = scene.objects
    x = args[0]
    slot = scene.grab_slot[x]
    code = parents[slot]
    if code < 0:
        return f"you already hold {_o(scene, x)}"
    if scene.flag(state, x, WORN_BIT):
        return f"you wear {_o(scene, x)}: [putoff] it before [grab]"
    if not scene.is_near(state, x):
        return _not_near(scene, verb, x)
    p = code >> 1
    if code & 1 == INSIDE and objs[p].has("CAN_OPEN") and not flags >> (FLAG_STRIDE * p) & 1:
        return f"{_o(scene, x)} is inside {_o(scene, p)}, which is closed: open it before [grab]"
    if poured and _inside_closed(scene, state, x):  # poured into what is closed now
        return f"{_o(scene, x)} is inside something closed: open it before [grab]"
    hand = _free_hand(state)
    if hand < 0:
        return "both hands are full: [putback], [putin] or [drop] something before [grab]"
    why = unmet_requirement(scene, state, verb, x)
    if why:
        return why
    held = held_from(code if scene.remembers_grabs and not objs[p].is_room else -1)
    new_parents = parents[:slot] + (held,) + parents[slot + 1 :]
    if x * 2 + ON in parents or x * 2 + INSIDE in parents:  # a plate: what is on it stays
        floor = scene.room_of(state, x) * 2 + INSIDE  # behind, in the room (VirtualHome's)
        new_parents = tuple(floor if c >= 0 and c >> 1 == x else c for c in new_parents)
    new_close = close | {x} if objs[p].is_room else close | {x, p}
    if objs[p].is_room:  # and close to what VirtualHome finds it next to (graph scenes)
        n = scene.grab_neighbour(state, x)
        new_close = new_close if n < 0 else new_close | {n}
    if sit_on == x:  # grabbing the mat one sits on: still sitting, on nothing
        sit_on = room
    elif sit_on == lying_on(x):  # or lies on: still lying, on nothing
        sit_on = lying_on(room)
    if scene.remembers_grabs:  # VirtualHome's [grab] deletes its graph edges for good
        flags = flags & ~flag_mask(x, POURED_BIT) | flag_mask(x, MOVED_BIT)
    if poured:  # and the INSIDE edges of its pours
        poured = frozenset(pair for pair in poured if pair[0] != slot)
    if hand == 4:
        return (room, new_close, facing, sit_on, x, lh, new_parents, flags, poured)
    return (room, new_close, facing, sit_on, rh, x, new_parents, flags, poured)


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
    room, close, facing, sit_on, rh, lh, parents, flags, poured = state
    mask = flag_mask(x, bit)
    if bool(flags & mask) == value:
        return f"{_o(scene, x)} is already {word}"
    if blocked:
        return blocked
    why = unmet_requirement(scene, state, verb, x)
    if why:
        return why
    new_flags = (flags | mask) if value else (flags & ~mask)
    return (room, close, facing, sit_on, rh, lh, parents, new_flags, poured)


def _open(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    x = args[0]
    blocked = ""
    if state[7] >> (FLAG_STRIDE * x + ON_BIT) & 1 and scene.objects[x].has("HAS_SWITCH"):
        blocked = f"{_o(scene, x)} is still on: [switchoff] it before [open]"
    elif _free_hand(state) < 0:
        blocked = "both hands are full: free a hand before [open]"
    return _set_flag(scene, state, verb, x, OPEN_BIT, True, "open", blocked)


def _close(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    return _set_flag(scene, state, verb, args[0], OPEN_BIT, False, "closed")


def _switchon(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    x = args[0]
    blocked = ""
    if scene.has_plug[x] and not scene.flag(state, x, PLUG_BIT):  # VirtualHome's rule
        blocked = f"{_o(scene, x)} is unplugged: [plugin] it before [switchon]"
    return _set_flag(scene, state, verb, x, ON_BIT, True, "on", blocked)


def _switchoff(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    return _set_flag(scene, state, verb, args[0], ON_BIT, False, "off")


def _put(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    """``[putin]``, ``[putback]`` and ``[drop]`` (on the floor of the room, close by)."""
    room, close, facing, sit_on, rh, lh, parents, flags, poured = state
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
        if carries(scene, state, x, dest):
            return f"{_o(scene, dest)} is on or in {_o(scene, x)}: take it off first"
        if verb == "putin":
            if (
                scene.objects[dest].has("CAN_OPEN")
                and not flags >> (FLAG_STRIDE * dest + OPEN_BIT) & 1
            ):
                return f"{_o(scene, dest)} is closed: open it before [putin]"
            code = dest * 2 + INSIDE
        else:
            code = dest * 2 + ON
    why = unmet_requirement(scene, state, verb, x)
    if why:
        return why
    new_parents = parents[:slot] + (code,) + parents[slot + 1 :]
    new_close = close | {dest} if dest >= 0 else close | {x}
    if dest in scene.grab_slot:  # put on or in a grabbable: close to it too, until one walks
        new_close = new_close | {x}
    nrh = -1 if rh == x else rh
    nlh = -1 if lh == x else lh
    return (room, new_close, facing, sit_on, nrh, nlh, new_parents, flags, poured)


def carries(scene: Scene, state: State, x: int, y: int) -> bool:
    """Whether ``y`` lies on or in ``x``, directly or through other grabbables."""
    slot = scene.grab_slot.get(y)
    for _ in range(len(scene.grabbables)):
        if slot is None:
            return False
        code = state[6][slot]
        if code < 0:
            return False
        if code >> 1 == x:
            return True
        slot = scene.grab_slot.get(code >> 1)
    return False


def _putobjback(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    """``[putobjback]``: put what one holds back where it was grabbed from (as ``[putin]``
    or ``[putback]`` there); grabbed from the floor, it is dropped; a put-back that cannot
    be done changes nothing (and is executable, as in VirtualHome)."""
    x = args[0]
    if state[4] != x and state[5] != x:
        return f"you are not holding {_o(scene, x)}: [grab] it before [{verb}]"
    origin = held_origin(state[6][scene.grab_slot[x]])
    if origin < 0:
        return _put(scene, state, "drop", (x,))
    again = "putin" if origin & 1 == INSIDE else "putback"
    nxt = _put(scene, state, again, (x, origin >> 1))
    return state if isinstance(nxt, str) else nxt  # VirtualHome's: a failed put-back is a no-op


def _puton(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    """``[puton]`` clothes one holds (they leave the hand; one wears them where one stands)."""
    room, close, facing, sit_on, rh, lh, parents, flags, poured = state
    x = args[0]
    if rh != x and lh != x:
        return f"you are not holding {_o(scene, x)}: [grab] it before [puton]"
    why = unmet_requirement(scene, state, verb, x)
    if why:
        return why
    slot = scene.grab_slot[x]
    new_parents = parents[:slot] + (room * 2 + INSIDE,) + parents[slot + 1 :]
    nrh, nlh = (-1 if rh == x else rh), (-1 if lh == x else lh)
    worn = flags | flag_mask(x, WORN_BIT)
    return (room, close | {x}, facing, sit_on, nrh, nlh, new_parents, worn, poured)


def _putoff(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    """``[putoff]`` clothes one wears (they stay where they were put on)."""
    x = args[0]
    if not scene.flag(state, x, WORN_BIT):
        return f"you do not wear {_o(scene, x)}: [puton] it before [putoff]"
    why = unmet_requirement(scene, state, verb, x)
    if why:
        return why
    room, close, facing, sit_on, rh, lh, parents, flags, poured = state
    flags &= ~flag_mask(x, WORN_BIT)
    return (room, close, facing, sit_on, rh, lh, parents, flags, poured)


def _sit(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    room, close, faced, sit_on, rh, lh, parents, flags, poured = state
    x = args[0]
    if sit_on >= 0:
        return f"you are already {_pose(scene, sit_on)}"
    if not scene.is_near(state, x):
        return _not_near(scene, verb, x)
    on_it = _on_count(scene, state, x)
    if on_it >= seat_capacity(scene.objects[x].class_name):
        return f"there is no room on {_o(scene, x)}: take things off it before [sit]"
    why = unmet_requirement(scene, state, verb, x)
    if why:
        return why
    facing = scene.faced_by(state, x)
    if scene.vh_aps:  # VirtualHome's [sit] adds what the seat faces to what one faced
        facing = faced | facing
    return (room, close, facing, x, rh, lh, parents, flags, poured)


def _turnto(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    room, close, _facing, sit_on, rh, lh, parents, flags, poured = state
    x = args[0]
    why = unmet_requirement(scene, state, verb, x)
    if why:
        return why
    return (room, close, frozenset({x}), sit_on, rh, lh, parents, flags, poured)


def _faces_through(scene: Scene, state: State, x: int) -> bool:
    """Whether something the character faces faces ``x`` (VirtualHome's second way of
    facing an object: a seat one sits on, a wall one turned to, that faces it)."""
    return any(x in scene.faced_by(state, f) for f in state[2])


def _lookat(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    x = args[0]
    if x not in state[2] and not _faces_through(scene, state, x):
        return f"you do not face {_o(scene, x)}: [turnto] it before [lookat]"
    return unmet_requirement(scene, state, verb, x) or state


def _watch(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    objs = scene.objects
    x = args[0]
    if scene.room_of(state, x) != state[0]:
        return f"{_o(scene, x)} is not in this room: [walk] to it before [watch]"
    seated = state[3] != -1 and objs[x].class_name != "computer"  # VirtualHome's exception
    if x not in state[2] and (seated or not _faces_through(scene, state, x)):
        return f"you do not face {_o(scene, x)}: [turnto] it (or sit facing it) before [watch]"
    if _inside_closed(scene, state, x):
        p = scene.parent_of(state, x)
        return f"{_o(scene, x)} is inside {_o(scene, p)}, which is closed: open it first"
    return unmet_requirement(scene, state, verb, x) or state


def _wash(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    room, close, facing, sit_on, rh, lh, parents, flags, poured = state
    x = args[0]
    if not scene.is_near(state, x):
        return _not_near(scene, verb, x)
    why = unmet_requirement(scene, state, verb, x)
    if why:
        return why
    return (room, close, facing, sit_on, rh, lh, parents, flags | flag_mask(x, CLEAN_BIT), poured)


def _on_count(scene: Scene, state: State, x: int) -> int:
    """How many things are on ``x``: static objects, grabbables, the character lying on it."""
    lying = 1 if state[3] == lying_on(x) else 0
    slot = scene.grab_slot.get(x)
    unmoved = slot is None or scene.unmoved(state, slot)
    also = len(scene.also_on_it[x]) if unmoved else 0  # a bed also ON the mat
    on = x * 2 + ON  # and grabbables also ON it where they started (a mouse on the pad)
    also += sum(
        1
        for k, codes in enumerate(scene.also_placed)
        if on in codes and scene.unmoved(state, k)
    )
    return scene.static_on_count[x] + state[6].count(x * 2 + ON) + lying + also


#: How many may lie on a bed or couch of a VirtualHome class; others take 1 (VirtualHome's
#: numbers, ``LieExecutor._MAX_OCCUPANCIES`` in ``evolving_graph``).
LIE_CAPACITY: dict[str, int] = {
    "couch": 2,
    "bathtub": 2,
    "bed": 3,
    "loveseat": 2,
    "sofa": 2,
    "bench": 1,
}

#: The VirtualHome classes one can [squeeze] besides clothes (``SqueezeExecutor``'s list).
SQUEEZABLE = frozenset(
    {
        "cleaning_solution",
        "tooth_paste",
        "shampoo",
        "food_peanut_butter",
        "dish_soap",
        "soap",
        "towel",
        "rag",
        "paper",
        "sponge",
        "food_lemon",
        "check",
    }
)

#: What one may [pour] into besides RECIPIENT objects (``PourExecutor``'s list).
POUR_TARGETS = frozenset({"hands_both", "sponge", "face"})

#: What one may [pull] or [move] besides MOVABLE objects ([push] takes anything).
MOVE_CLASSES = frozenset({"button", "chair", "curtain"})


def _reach(scene: Scene, state: State, verb: str, x: int, hand: bool = False) -> str:
    """Why ``x`` cannot be reached for ``verb`` (not near, inside something closed, no free
    hand when ``hand``), or ``""``."""
    if not scene.is_near(state, x):
        return _not_near(scene, verb, x)
    if _inside_closed(scene, state, x):
        p = scene.parent_of(state, x)
        return f"{_o(scene, x)} is inside {_o(scene, p)}, which is closed: open it first"
    if hand and _free_hand(state) < 0:
        return f"both hands are full: free a hand before [{verb}]"
    return ""


def _touch(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    """``[touch]``: near and not inside something closed; changes nothing."""
    x = args[0]
    return _reach(scene, state, verb, x) or unmet_requirement(scene, state, verb, x) or state


def _move(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    """``[push]``, ``[pull]``, ``[move]``: reachable with a free hand; changes nothing."""
    x = args[0]
    why = _reach(scene, state, verb, x, hand=True)
    return why or unmet_requirement(scene, state, verb, x) or state


def _near_only(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    """``[eat]``, ``[type]``: the object is near; changes nothing."""
    x = args[0]
    if not scene.is_near(state, x):
        return _not_near(scene, verb, x)
    return unmet_requirement(scene, state, verb, x) or state


def _held_only(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    """``[drink]``, ``[read]``: holding the object; changes nothing."""
    x = args[0]
    if state[4] != x and state[5] != x:
        return f"you are not holding {_o(scene, x)}: [grab] it before [{verb}]"
    return unmet_requirement(scene, state, verb, x) or state


def _handy(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    """``[squeeze]``, ``[cut]``: a free hand, near (``[cut]``: holding a knife)."""
    x = args[0]
    if _free_hand(state) < 0:
        return f"both hands are full: free a hand before [{verb}]"
    if not scene.is_near(state, x):
        return _not_near(scene, verb, x)
    if verb == "cut" and not any(
        h >= 0 and "knife" in scene.objects[h].class_name for h in state[4:6]
    ):
        return "you hold no knife: [grab] one before [cut]"
    return unmet_requirement(scene, state, verb, x) or state


def _greet(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    """``[greet]`` a PERSON; changes nothing."""
    return unmet_requirement(scene, state, verb, args[0]) or state


def _rest(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    """``[sleep]``, ``[wakeup]``: sitting or lying; changes nothing."""
    if state[3] == -1:
        return f"you are neither sitting nor lying: [sit] or [lie] before [{verb}]"
    return state


def _lie(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    """``[lie]`` on a LIEABLE object: near, not lying, room on it; one then lies on it."""
    room, close, facing, sit_on, rh, lh, parents, flags, poured = state
    x = args[0]
    if not scene.is_near(state, x):
        return _not_near(scene, verb, x)
    if is_lying(sit_on):
        return f"you are already {_pose(scene, sit_on)}"
    cap = LIE_CAPACITY.get(scene.objects[x].class_name, 1)
    if _on_count(scene, state, x) + (1 if sit_on == x else 0) >= cap:
        return f"there is no room on {_o(scene, x)}: take things off it before [lie]"
    why = unmet_requirement(scene, state, verb, x)
    if why:
        return why
    return (room, close, facing, lying_on(x), rh, lh, parents, flags, poured)


def _wipe(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    """``[wipe]``: near, holding something (a cloth); makes the object clean."""
    room, close, facing, sit_on, rh, lh, parents, flags, poured = state
    x = args[0]
    if not scene.is_near(state, x):
        return _not_near(scene, verb, x)
    if rh < 0 and lh < 0:
        return "you hold nothing to wipe with: [grab] a cloth before [wipe]"
    why = unmet_requirement(scene, state, verb, x)
    if why:
        return why
    return (room, close, facing, sit_on, rh, lh, parents, flags | flag_mask(x, CLEAN_BIT), poured)


def _pour(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    """``[pour]`` what one holds into a near recipient (water leaves the hand, into it)."""
    room, close, facing, sit_on, rh, lh, parents, flags, poured = state
    x, dest = args
    if rh != x and lh != x:
        return f"you are not holding {_o(scene, x)}: [grab] it before [pour]"
    if not scene.is_near(state, dest):
        return _not_near(scene, verb, dest)
    why = unmet_requirement(scene, state, verb, x)
    if why:
        return why
    slot = scene.grab_slot[x]
    if scene.objects[x].class_name != "water":  # the bottle stays in the hand, the liquid is
        poured = poured | {(slot, dest)}  # inside the recipient too (VirtualHome's one node)
        return (room, close, facing, sit_on, rh, lh, parents, flags, poured)
    new_parents = parents[:slot] + (dest * 2 + INSIDE,) + parents[slot + 1 :]
    nrh, nlh = (-1 if rh == x else rh), (-1 if lh == x else lh)
    wet = flags | flag_mask(x, POURED_BIT)  # inside, with no CLOSE edge to the recipient
    return (room, close | {x}, facing, sit_on, nrh, nlh, new_parents, wet, poured)


def _plug(scene: Scene, state: State, verb: str, args: tuple[int, ...]) -> State | str:
    """``[plugin]``/``[plugout]``: near, a free hand, plugged out/in (out: switched off)."""
    x = args[0]
    plug_in = verb == "plugin"
    if not scene.is_near(state, x):
        return _not_near(scene, verb, x)
    if _free_hand(state) < 0:
        return f"both hands are full: free a hand before [{verb}]"
    if not scene.has_plug[x]:
        return f"{_o(scene, x)} has no plug state: it is neither plugged in nor out"
    word = "plugged in" if plug_in else "plugged out"
    return _set_flag(scene, state, verb, x, PLUG_BIT, plug_in, word)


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
    "drink": _held_only,
    "eat": _near_only,
    "drop": _put,
    "touch": _touch,
    "pointat": _lookat,
    "type": _near_only,
    "read": _held_only,
    "push": _move,
    "pull": _move,
    "move": _move,
    "squeeze": _handy,
    "cut": _handy,
    "greet": _greet,
    "sleep": _rest,
    "wakeup": _rest,
    "lie": _lie,
    "wipe": _wipe,
    "pour": _pour,
    "plugin": _plug,
    "plugout": _plug,
    "putobjback": _putobjback,
    "puton": _puton,
    "putoff": _putoff,
}
