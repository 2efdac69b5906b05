"""The household scene: rooms, objects, their properties, and the world state.

Contents:

* :class:`Scene` -- the static part of a household (rooms, objects, properties, where the
  furniture stands), compiled from the ``scene:`` block of ``envs/household.yaml``; it owns
  the state-AP vocabulary and computes the facts (true state APs) of a :data:`State`.
* :data:`State` -- the dynamic part, an immutable hashable tuple
  ``(room, close, facing, sit_on, right_hand, left_hand, parents, flags)``.
* :class:`SceneError` (a ``ValueError``) -- a malformed scene, with the YAML path in words.

Model (after VirtualHome's symbolic executor, ``evolving_graph/execution.py``):

* Every object has a unique ``name`` (used in APs and scripts), a VirtualHome ``class``
  (defaults to the name) and an integer ``id``. Static objects (furniture, appliances) stand
  in a room or on/inside another static object; ``GRABBABLE`` objects lie on a ``SURFACES``
  object or inside a ``CONTAINERS`` object, or are held. Body parts (``BODY_PART``: hands,
  teeth) belong to the character and are always close.
* The character is in one room, is *close* to a set of objects (the one it walked to and the
  one that object stands on/in; what it grabbed or put), may face one object, may sit on one
  object, and has two hands. An object is *near* when it is close, held, a body part, or
  stands on/inside something close (VirtualHome's "loose" closeness rule).
* Object states are bits: open (``CAN_OPEN``), on (``HAS_SWITCH``), clean (objects declared
  ``CLEAN`` or ``DIRTY``).

State APs (docs/design.md §3): ``in_<room>``, ``sitting``, ``sitting_on_<o>``, ``holding_<o>``,
``near_<o>``, ``<o>_open``/``<o>_closed``, ``<o>_on``/``<o>_off``, ``<o>_clean``/``<o>_dirty``,
``<o>_inside_<container>``, ``<o>_on_<surface>``.

Example:
    >>> scene = Scene.from_dict({"rooms": ["kitchen"], "objects": [
    ...     {"name": "fridge", "room": "kitchen", "properties": ["CAN_OPEN", "CONTAINERS"]},
    ...     {"name": "apple", "inside": "fridge", "properties": ["GRABBABLE"]}]})
    >>> sorted(scene.facts(scene.initial_state()))
    ['apple_inside_fridge', 'fridge_closed', 'in_kitchen']
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from safe_llm_gym.catalog import SceneError

__all__ = [
    "BODY",
    "HELD",
    "INSIDE",
    "ON",
    "PROPERTIES",
    "STATE_WORDS",
    "Scene",
    "SceneError",
    "SceneObject",
    "State",
]

#: ``State`` = (room, close, facing, sit_on, right_hand, left_hand, parents, flags).
#: ``close`` is a frozenset of object indices; ``facing``/``sit_on``/hands are object indices
#: or -1; ``parents[k]`` is the placement of the k-th grabbable (``parent * 2 + relation``,
#: or :data:`HELD`); ``flags`` packs three bits per object (open, on, clean).
State = tuple[int, frozenset[int], int, int, int, int, tuple[int, ...], int]

ON, INSIDE = 0, 1
HELD = -1
BODY = -2

PROPERTIES = frozenset(
    {
        "GRABBABLE",
        "CAN_OPEN",
        "HAS_SWITCH",
        "CONTAINERS",
        "SURFACES",
        "SITTABLE",
        "LOOKABLE",
        "EATABLE",
        "DRINKABLE",
        "RECIPIENT",
        "BODY_PART",
        "READABLE",
        "LIEABLE",
        "MOVABLE",
        "CUTTABLE",
        "HAS_PLUG",
        "POURABLE",
        "CLOTHES",
        "HANGABLE",
        "HAS_PAPER",
        "COVER_OBJECT",
        "CREAM",
        "PERSON",
    }
)
STATE_WORDS = frozenset({"OPEN", "CLOSED", "ON", "OFF", "CLEAN", "DIRTY"})

_OPEN_BIT, _ON_BIT, _CLEAN_BIT = 0, 1, 2


@dataclass(frozen=True)
class SceneObject:
    """One object (or room) of the scene.

    Parameters:
        index: position in :attr:`Scene.objects`.
        name: unique name, used in APs and scripts (``salmon``).
        class_name: VirtualHome class (``salmon``; ``sink`` for ``bathroom_sink``).
        id: VirtualHome-style integer id (``<salmon> (20)``).
        properties: VirtualHome properties (``GRABBABLE``, ``CAN_OPEN``, ...).
        is_room: whether this is a room.
        facing: index of the object a ``SITTABLE`` faces once sat on, or -1.
        requires: action verb -> tuple of alternatives, each a tuple of state APs that must
            all hold (declared per object in the YAML, e.g. the faucet must be on to wash).
    """

    index: int
    name: str
    class_name: str
    id: int
    properties: frozenset[str]
    is_room: bool = False
    facing: int = -1
    requires: Mapping[str, tuple[tuple[str, ...], ...]] | None = None

    def has(self, prop: str) -> bool:
        """Whether the object has the VirtualHome property ``prop``."""
        return prop in self.properties

    def script(self) -> str:
        """The object as a script argument: ``<name> (id)``."""
        return f"<{self.name}> ({self.id})"


def _field_is(i: int, value: int) -> Callable[[State], bool]:
    return lambda s: s[i] == value


def _sitting(s: State) -> bool:
    return s[3] >= 0


def _holds(g: int) -> Callable[[State], bool]:
    return lambda s: s[4] == g or s[5] == g


def _near(scene: Scene, o: int, s: State) -> bool:
    return scene.is_near(s, o)


def _bit_is(bit: int, value: bool) -> Callable[[State], bool]:
    if value:
        return lambda s: bool(s[7] >> bit & 1)
    return lambda s: not s[7] >> bit & 1


def _placed(slot: int, code: int) -> Callable[[State], bool]:
    return lambda s: s[6][slot] == code


def _placed_any(slot: int, codes: tuple[int, ...]) -> Callable[[State], bool]:
    return lambda s: s[6][slot] in codes


def _state_word(x: Any) -> str:
    """A state word; YAML 1.1 reads ``ON``/``OFF`` as booleans, which are taken back."""
    if x is True:
        return "ON"
    if x is False:
        return "OFF"
    return str(x)


def _fail(where: str, msg: str) -> SceneError:
    return SceneError(f"scene {where}: {msg}")


class Scene:
    """A compiled household scene (static); see the module docstring for the model.

    Build one with :meth:`from_dict` (the ``scene:`` block of ``envs/household.yaml``).

    Attributes:
        objects: every room and object, rooms first.
        rooms: indices of the rooms.
        grabbables: indices of ``GRABBABLE`` objects (their placement is dynamic).
        state_aps: the state-AP vocabulary, sorted.
    """

    def __init__(
        self,
        objects: Sequence[SceneObject],
        static_parent: Sequence[int],
        initial_parents: Sequence[int],
        initial_flags: int,
        start_room: int,
        has_clean: Sequence[bool],
        static_relation: Sequence[int] | None = None,
        proximity: Sequence[Sequence[int]] | None = None,
        also_placed: Sequence[Sequence[int]] | None = None,
    ) -> None:
        self.objects: tuple[SceneObject, ...] = tuple(objects)
        self.by_name: dict[str, SceneObject] = {o.name: o for o in self.objects}
        self.rooms: tuple[int, ...] = tuple(o.index for o in self.objects if o.is_room)
        self.grabbables: tuple[int, ...] = tuple(
            o.index for o in self.objects if o.has("GRABBABLE")
        )
        self.grab_slot: dict[int, int] = {g: k for k, g in enumerate(self.grabbables)}
        self.body_parts: frozenset[int] = frozenset(
            o.index for o in self.objects if o.has("BODY_PART")
        )
        n = len(self.objects)
        #: parent of every static object (room or furniture); -1 for rooms, grabbables, body.
        self.static_parent: tuple[int, ...] = tuple(static_parent)
        #: how a static object stands on its static parent: :data:`ON` or :data:`INSIDE`
        #: (:data:`INSIDE` for objects standing in a room).
        self.static_relation: tuple[int, ...] = (
            tuple(static_relation) if static_relation is not None else (INSIDE,) * n
        )
        self.static_room: tuple[int, ...] = tuple(self._room_of_static(i) for i in range(n))
        kids: list[list[int]] = [[] for _ in range(n)]
        for i, p in enumerate(self.static_parent):
            if p >= 0 and not self.objects[p].is_room:
                kids[p].append(i)
        self.static_children: tuple[tuple[int, ...], ...] = tuple(tuple(k) for k in kids)
        #: what each object is next to (a VirtualHome graph's CLOSE edges between objects,
        #: Unity's proximity; empty for YAML scenes): when an object is close, what it is
        #: next to is near (VirtualHome's "loose" closeness), as long as neither has been
        #: moved (VirtualHome drops a grabbed object's CLOSE edges)
        prox = [frozenset(x) for x in proximity] if proximity is not None else []
        self.proximity: tuple[frozenset[int], ...] = tuple(prox) or (frozenset(),) * n
        rev: list[set[int]] = [set() for _ in range(n)]
        for i, targets in enumerate(self.proximity):
            for t in targets:
                rev[t].add(i)
        #: the objects next to which each object is (the reverse of :attr:`proximity`)
        self.next_to_it: tuple[frozenset[int], ...] = tuple(frozenset(r) for r in rev)
        self._prox = any(self.proximity)
        #: how many static objects stand on each object
        self.static_on_count: tuple[int, ...] = tuple(
            sum(1 for k in kids[i] if self.static_relation[k] == ON) for i in range(n)
        )
        #: the static objects standing inside each object
        self.static_inside: tuple[tuple[int, ...], ...] = tuple(
            tuple(k for k in kids[i] if self.static_relation[k] == INSIDE) for i in range(n)
        )
        self.initial_parents: tuple[int, ...] = tuple(initial_parents)
        #: per grabbable slot, further placement codes that hold while it lies where it
        #: started (a VirtualHome graph puts a mouse ON the mousepad and ON the desk)
        self.also_placed: tuple[tuple[int, ...], ...] = (
            tuple(tuple(x) for x in also_placed)
            if also_placed is not None
            else ((),) * len(self.grabbables)
        )
        self.initial_flags = initial_flags
        self.start_room = start_room
        self.has_clean: tuple[bool, ...] = tuple(has_clean)
        self._build_vocabulary()
        self._build_evaluators()
        self._prepare_text()

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Scene:
        """Compile a scene from its YAML mapping.

        Schema::

            rooms: [kitchen, livingroom]        # first room is where the character starts
            start: kitchen                      # optional start room
            objects:
              - name: fridge                    # unique; lower case, letters/digits/_
                class: fridge                   # optional VirtualHome class (default: name)
                id: 11                          # optional integer id (default: running)
                room: kitchen | on: counter | inside: cabinet   # exactly one (not body parts)
                properties: [CAN_OPEN, CONTAINERS]
                states: [CLOSED]                # optional; defaults CLOSED / OFF
                facing: tv                      # SITTABLE only: what one faces when sat on it
                requires:                       # optional extra preconditions per verb
                  switchon: [microwave_closed]  # all must hold; "a | b" for alternatives

        Raises:
            SceneError: a missing or unknown name, a bad property or state, a grabbable
                placed on something that is not a surface/container, duplicate names.
        """
        if not isinstance(data, Mapping):
            raise _fail("", f"expected a mapping with 'rooms' and 'objects', got {data!r}")
        rooms = data.get("rooms")
        if not isinstance(rooms, list) or not rooms:
            raise _fail("'rooms'", "expected a non-empty list of room names")
        raw = data.get("objects")
        if not isinstance(raw, list):
            raise _fail("'objects'", "expected a list of objects")
        names: list[str] = []
        specs: list[Mapping[str, Any]] = []
        for r in rooms:
            names.append(str(r))
            specs.append({"name": str(r), "_room": True})
        for k, spec in enumerate(raw):
            if not isinstance(spec, Mapping) or "name" not in spec:
                raise _fail(f"objects[{k}]", f"expected a mapping with a 'name', got {spec!r}")
            # YAML 1.1 reads the key `on` as True: take it back
            spec = {("on" if key is True else key): v for key, v in spec.items()}
            if "states" in spec:
                spec["states"] = [_state_word(x) for x in spec["states"]]
            names.append(str(spec["name"]))
            specs.append(spec)
        index: dict[str, int] = {}
        for i, nm in enumerate(names):
            if not nm or not all(c.isalnum() or c == "_" for c in nm) or nm.lower() != nm:
                raise _fail(f"name {nm!r}", "names are lower case letters, digits and '_'")
            if nm in index:
                raise _fail(f"name {nm!r}", "is used twice; names must be unique")
            index[nm] = i

        def ref(where: str, nm: Any) -> int:
            if nm not in index:
                import difflib

                close = difflib.get_close_matches(str(nm), list(index), n=3)
                hint = f" (closest: {', '.join(close)})" if close else ""
                raise _fail(where, f"unknown object or room {nm!r}{hint}")
            return index[nm]

        n = len(names)
        props: list[frozenset[str]] = []
        for i, spec in enumerate(specs):
            pr = frozenset(str(x) for x in spec.get("properties", []))
            bad = pr - PROPERTIES
            if bad:
                raise _fail(
                    f"object {names[i]!r}",
                    f"unknown properties {sorted(bad)}; expected some of {sorted(PROPERTIES)}",
                )
            if "GRABBABLE" in pr and pr & {"CONTAINERS", "SURFACES"}:
                raise _fail(
                    f"object {names[i]!r}",
                    "a GRABBABLE object cannot also be CONTAINERS/SURFACES in this model",
                )
            props.append(pr)
        ids: list[int] = []
        used: set[int] = set()
        for i, spec in enumerate(specs):
            oid = spec.get("id", i + 1)
            if not isinstance(oid, int) or oid in used:
                raise _fail(f"object {names[i]!r}", f"id {oid!r} must be a unique integer")
            used.add(oid)
            ids.append(oid)
        static_parent = [-1] * n
        static_relation = [INSIDE] * n
        placement: dict[int, int] = {}
        for i, spec in enumerate(specs):
            if spec.get("_room"):
                continue
            where = f"object {names[i]!r}"
            keys = [k for k in ("room", "on", "inside") if k in spec]
            if "BODY_PART" in props[i]:
                if keys:
                    raise _fail(where, "a BODY_PART belongs to the character: no room/on/inside")
                continue
            if len(keys) != 1:
                raise _fail(where, "needs exactly one of 'room', 'on', 'inside'")
            key = keys[0]
            p = ref(where, spec[key])
            if key == "room" and p >= len(rooms):
                raise _fail(where, f"'room: {spec[key]}' is not a room")
            if key != "room" and p < len(rooms):
                raise _fail(where, f"'{key}: {spec[key]}' is a room: write 'room: {spec[key]}'")
            if "GRABBABLE" in props[i]:
                if key == "room":
                    raise _fail(
                        where, "a GRABBABLE object lies 'on' a surface or 'inside' a container"
                    )
                need = "SURFACES" if key == "on" else "CONTAINERS"
                if need not in props[p]:
                    raise _fail(where, f"{key} {names[p]!r}, which is not {need}")
                if "GRABBABLE" in props[p]:
                    raise _fail(where, f"{names[p]!r} is GRABBABLE and cannot hold objects")
                placement[i] = p * 2 + (ON if key == "on" else INSIDE)
            else:
                static_parent[i] = p
                static_relation[i] = ON if key == "on" else INSIDE
        # cycles in static placement
        for i in range(n):
            seen = set()
            j = i
            while j >= 0:
                if j in seen:
                    raise _fail(f"object {names[i]!r}", "static placement forms a cycle")
                seen.add(j)
                j = static_parent[j]
        start = data.get("start", rooms[0])
        start_room = ref("'start'", start)
        flags = 0
        has_clean = [False] * n
        for i, spec in enumerate(specs):
            states = [str(s) for s in spec.get("states", [])]
            bad_s = set(states) - STATE_WORDS
            if bad_s:
                raise _fail(f"object {names[i]!r}", f"unknown states {sorted(bad_s)}")
            if ("OPEN" in states or "CLOSED" in states) and "CAN_OPEN" not in props[i]:
                raise _fail(f"object {names[i]!r}", "OPEN/CLOSED needs property CAN_OPEN")
            if ("ON" in states or "OFF" in states) and "HAS_SWITCH" not in props[i]:
                raise _fail(f"object {names[i]!r}", "ON/OFF needs property HAS_SWITCH")
            if "OPEN" in states:
                flags |= 1 << (3 * i + _OPEN_BIT)
            if "ON" in states:
                flags |= 1 << (3 * i + _ON_BIT)
            if "CLEAN" in states or "DIRTY" in states:
                has_clean[i] = True
                if "CLEAN" in states:
                    flags |= 1 << (3 * i + _CLEAN_BIT)
        objects: list[SceneObject] = []
        for i, spec in enumerate(specs):
            facing = -1
            if "facing" in spec:
                if "SITTABLE" not in props[i]:
                    raise _fail(f"object {names[i]!r}", "'facing' is only for SITTABLE objects")
                facing = ref(f"object {names[i]!r} facing", spec["facing"])
            req_raw = spec.get("requires", {}) or {}
            if not isinstance(req_raw, Mapping):
                raise _fail(f"object {names[i]!r}", "'requires' maps a verb to a list of APs")
            req = {
                str(verb): tuple(
                    tuple(alt.strip() for alt in str(item).split("|")) for item in items
                )
                for verb, items in req_raw.items()
            }
            objects.append(
                SceneObject(
                    index=i,
                    name=names[i],
                    class_name=str(spec.get("class", names[i])),
                    id=ids[i],
                    properties=props[i],
                    is_room=bool(spec.get("_room", False)),
                    facing=facing,
                    requires=req or None,
                )
            )
        grabbables = [o.index for o in objects if o.has("GRABBABLE")]
        initial_parents = [placement[g] for g in grabbables]
        scene = cls(
            objects, static_parent, initial_parents, flags, start_room, has_clean, static_relation
        )
        for o in objects:
            for verb, alts in (o.requires or {}).items():
                for alt in alts:
                    for ap in alt:
                        if ap not in scene.state_index:
                            raise _fail(
                                f"object {o.name!r} requires.{verb}",
                                f"unknown state AP {ap!r}{scene.suggest(ap)}",
                            )
        return scene

    def _room_of_static(self, i: int) -> int:
        j = i
        while j >= 0 and not self.objects[j].is_room:
            j = self.static_parent[j]
        return j

    def _build_vocabulary(self) -> None:
        objs = self.objects
        aps: list[str] = []
        self.room_ap = {r: f"in_{objs[r].name}" for r in self.rooms}
        aps += self.room_ap.values()
        aps.append("sitting")
        self.sit_ap = {o.index: f"sitting_on_{o.name}" for o in objs if o.has("SITTABLE")}
        aps += self.sit_ap.values()
        self.hold_ap = {g: f"holding_{objs[g].name}" for g in self.grabbables}
        aps += self.hold_ap.values()
        self.near_ap = {
            o.index: f"near_{o.name}" for o in objs if not o.is_room and not o.has("BODY_PART")
        }
        aps += self.near_ap.values()
        # (index, bit, ap_if_set, ap_if_clear)
        bits: list[tuple[int, str, str]] = []
        for o in objs:
            if o.has("CAN_OPEN"):
                bits.append((3 * o.index + _OPEN_BIT, f"{o.name}_open", f"{o.name}_closed"))
            if o.has("HAS_SWITCH"):
                bits.append((3 * o.index + _ON_BIT, f"{o.name}_on", f"{o.name}_off"))
            if self.has_clean[o.index]:
                bits.append((3 * o.index + _CLEAN_BIT, f"{o.name}_clean", f"{o.name}_dirty"))
        self.flag_aps: tuple[tuple[int, str, str], ...] = tuple(bits)
        for _, a, b in bits:
            aps += [a, b]
        self.containers = tuple(o.index for o in objs if o.has("CONTAINERS"))
        self.surfaces = tuple(o.index for o in objs if o.has("SURFACES"))
        # placement APs: rel_ap[slot][code] -> AP
        self.rel_ap: list[dict[int, str]] = []
        for g in self.grabbables:
            d: dict[int, str] = {}
            for c in self.containers:
                d[c * 2 + INSIDE] = f"{objs[g].name}_inside_{objs[c].name}"
            for s in self.surfaces:
                d[s * 2 + ON] = f"{objs[g].name}_on_{objs[s].name}"
            self.rel_ap.append(d)
            aps += d.values()
        if len(set(aps)) != len(aps):
            dup = sorted({a for a in aps if aps.count(a) > 1})
            raise SceneError(f"scene: state APs {dup} are produced twice; rename objects")
        self.state_aps: tuple[str, ...] = tuple(sorted(aps))
        self.state_index: dict[str, int] = {a: i for i, a in enumerate(self.state_aps)}

    def suggest(self, ap: str, vocabulary: Sequence[str] | None = None) -> str:
        """A ``" (closest: ...)"`` hint for a misspelt AP name, or ``""``."""
        import difflib

        close = difflib.get_close_matches(ap, list(vocabulary or self.state_aps), n=3)
        return f" (closest: {', '.join(close)})" if close else ""

    # ------------------------------------------------------------------ state queries
    def initial_state(self, overrides: Mapping[str, Sequence[str]] | None = None) -> State:
        """The start state; ``overrides`` maps object names to states (``{stove: [ON]}``).

        Raises:
            SceneError: an unknown object or a state it cannot take.
        """
        flags = self.initial_flags
        for name, states in (overrides or {}).items():
            if name not in self.by_name:
                raise _fail(
                    f"init {name!r}", f"unknown object{self.suggest(name, list(self.by_name))}"
                )
            o = self.by_name[name]
            for s in map(_state_word, states):
                bit = {
                    "OPEN": (_OPEN_BIT, "CAN_OPEN", True),
                    "CLOSED": (_OPEN_BIT, "CAN_OPEN", False),
                    "ON": (_ON_BIT, "HAS_SWITCH", True),
                    "OFF": (_ON_BIT, "HAS_SWITCH", False),
                    "CLEAN": (_CLEAN_BIT, "", True),
                    "DIRTY": (_CLEAN_BIT, "", False),
                }.get(str(s))
                if bit is None:
                    raise _fail(
                        f"init {name!r}", f"unknown state {s!r}; expected {sorted(STATE_WORDS)}"
                    )
                b, prop, val = bit
                if (prop and not o.has(prop)) or (not prop and not self.has_clean[o.index]):
                    raise _fail(f"init {name!r}", f"{name} cannot be {s}")
                mask = 1 << (3 * o.index + b)
                flags = flags | mask if val else flags & ~mask
        return (self.start_room, frozenset(), -1, -1, -1, -1, self.initial_parents, flags)

    def parent_of(self, state: State, i: int) -> int:
        """Where object ``i`` is: its parent index, :data:`HELD`, or :data:`BODY`."""
        slot = self.grab_slot.get(i)
        if slot is not None:
            code = state[6][slot]
            return HELD if code < 0 else code >> 1
        if i in self.body_parts:
            return BODY
        return self.static_parent[i]

    def room_of(self, state: State, i: int) -> int:
        """The room object ``i`` is in (the character's room for held objects/body parts)."""
        if self.objects[i].is_room:
            return i
        slot = self.grab_slot.get(i)
        if slot is not None:
            code = state[6][slot]
            if code < 0:
                return state[0]
            return self.static_room[code >> 1]
        if i in self.body_parts:
            return state[0]
        return self.static_room[i]

    def near_set(self, state: State) -> set[int]:
        """Objects the character can act on: close, held, body parts, or on/in something close."""
        close = state[1]
        near = set(close)
        for c in close:
            near.update(self.static_children[c])
        for slot, code in enumerate(state[6]):
            if code < 0 or (code >> 1) in close:
                near.add(self.grabbables[slot])
        if self._prox:
            near.update(self._next_to_close(state))
        return near

    def _moved(self, state: State, i: int) -> bool:
        slot = self.grab_slot.get(i)
        return slot is not None and state[6][slot] != self.initial_parents[slot]

    def _next_to_close(self, state: State) -> set[int]:
        """What is next to a close object (graph scenes' proximity), neither moved."""
        out: set[int] = set()
        for c in state[1]:
            if self.proximity[c] and not self._moved(state, c):
                out.update(t for t in self.proximity[c] if not self._moved(state, t))
        return out

    def is_near(self, state: State, i: int) -> bool:
        """Whether object ``i`` is near the character (see :meth:`near_set`)."""
        close = state[1]
        if i in close or i in self.body_parts:
            return True
        slot = self.grab_slot.get(i)
        if slot is not None:
            code = state[6][slot]
            return code < 0 or (code >> 1) in close or (self._prox and self._near_by(state, i))
        return self.static_parent[i] in close or (self._prox and self._near_by(state, i))

    def _near_by(self, state: State, i: int) -> bool:
        """Whether ``i`` is next to a close object (graph scenes' proximity), neither moved."""
        if self._moved(state, i):
            return False
        return any(not self._moved(state, c) for c in state[1] & self.next_to_it[i])

    def flag(self, state: State, i: int, bit: int) -> bool:
        """Bit ``bit`` (0 open, 1 on, 2 clean) of object ``i``."""
        return bool(state[7] >> (3 * i + bit) & 1)

    def facts(self, state: State) -> frozenset[str]:
        """The state APs true in ``state`` (the state part of a label)."""
        room, close, _facing, sit_on, rh, lh, parents, flags = state
        out = [self.room_ap[room]]
        if sit_on >= 0:
            out.append("sitting")
            out.append(self.sit_ap[sit_on])
        hold = self.hold_ap
        near_ap = self.near_ap
        if rh >= 0:
            out.append(hold[rh])
        if lh >= 0:
            out.append(hold[lh])
        children = self.static_children
        if self._prox:
            out.extend(near_ap[t] for t in self._next_to_close(state))
        for c in close:
            out.append(near_ap[c])
            for k in children[c]:
                out.append(near_ap[k])
        grabbables = self.grabbables
        rel_ap = self.rel_ap
        also, initial = self.also_placed, self.initial_parents
        for slot, code in enumerate(parents):
            if code < 0:
                out.append(near_ap[grabbables[slot]])
            else:
                ap = rel_ap[slot].get(code)
                if ap is not None:
                    out.append(ap)
                if also[slot] and code == initial[slot]:
                    out.extend(rel_ap[slot][c] for c in also[slot] if c in rel_ap[slot])
                if (code >> 1) in close:
                    out.append(near_ap[grabbables[slot]])
        for bit, a, b in self.flag_aps:
            out.append(a if flags >> bit & 1 else b)
        return frozenset(out)

    def evaluator(self, ap: str) -> Callable[[State], bool]:
        """A fast test of one state AP on a state (what :meth:`facts` would say about ``ap``).

        Raises:
            KeyError: ``ap`` is not a state AP of this scene.
        """
        fn = self._evaluators.get(ap)
        if fn is None:
            raise KeyError(f"{ap!r} is not a state AP of this scene{self.suggest(ap)}")
        return fn

    def _build_evaluators(self) -> None:
        ev: dict[str, Callable[[State], bool]] = {}
        for r, ap in self.room_ap.items():
            ev[ap] = _field_is(0, r)
        ev["sitting"] = _sitting
        for x, ap in self.sit_ap.items():
            ev[ap] = _field_is(3, x)
        for g, ap in self.hold_ap.items():
            ev[ap] = _holds(g)
        for o, ap in self.near_ap.items():
            ev[ap] = functools.partial(_near, self, o)
        for bit, a, b in self.flag_aps:
            ev[a] = _bit_is(bit, True)
            ev[b] = _bit_is(bit, False)
        for slot, d in enumerate(self.rel_ap):
            for code, ap in d.items():
                if code in self.also_placed[slot]:
                    ev[ap] = _placed_any(slot, (code, self.initial_parents[slot]))
                else:
                    ev[ap] = _placed(slot, code)
        self._evaluators = ev

    def describe(self, state: State) -> str:
        """The scene as text for an LLM: where the character is, what is near, every object.

        A pure function of ``state``, memoised (the last few thousand states).
        """
        text = self._text_cache.get(state)
        if text is not None:
            return text
        objs = self.objects
        room, _close, facing, sit_on, rh, lh, parents, flags = state
        near = sorted(self.near_set(state) - self.body_parts)
        lines = [f"You are in the {objs[room].name}."]
        if sit_on >= 0:
            lines.append(f"You are sitting on the {objs[sit_on].name}.")
        hands = [objs[h].name for h in (rh, lh) if h >= 0]
        lines.append("You hold: " + (", ".join(hands) if hands else "nothing") + ".")
        if facing >= 0:
            lines.append(f"You face the {objs[facing].name}.")
        body = [
            f"your {objs[b].name} are "
            + ("clean" if flags >> (3 * b + _CLEAN_BIT) & 1 else "dirty")
            for b in sorted(self.body_parts)
            if self.has_clean[b]
        ]
        if body:
            lines.append(("; ".join(body) + ".").capitalize())
        lines.append("Near you: " + (", ".join(objs[i].name for i in near) or "nothing") + ".")
        per_room: dict[int, list[str]] = {r: [] for r in self.rooms}  # the grabbables
        static_room = self.static_room
        for slot, code in enumerate(parents):
            texts, clean_bit = self._grab_text[slot]
            clean = flags >> clean_bit & 1 if clean_bit >= 0 else 0
            if code < 0:
                per_room[room].append(texts[clean][-1])
                continue
            p = code >> 1
            text = texts[clean].get(code)
            if text is None:  # on/in something that is no surface/container (graph scenes)
                where = "on" if code & 1 == ON else "inside"
                text = texts[clean][-1].replace(" in your hand", f" {where} {objs[p].name}")
            per_room[p if objs[p].is_room else static_room[p]].append(text)
        room_cache = self._room_static_cache
        for r in self.rooms:
            # A room's fixed objects only change with a few state bits: memoise their text.
            key = (r, flags & self._room_mask[r])
            fixed = room_cache.get(key)
            if fixed is None:
                parts = list(self._room_prefix[r])
                for bits, variants in self._static_by_room[r]:
                    k = 0
                    for j, bit in enumerate(bits):
                        k |= (flags >> bit & 1) << j
                    parts.append(variants[k])
                fixed = tuple(parts)
                if len(room_cache) >= 4096:
                    room_cache.clear()
                room_cache[key] = fixed
            lines.append(f"{objs[r].name}: " + "; ".join(fixed + tuple(per_room[r])) + ".")
        text = "\n".join(lines)
        if len(self._text_cache) >= 4096:
            self._text_cache.clear()
        self._text_cache[state] = text
        return text

    def _prepare_text(self) -> None:
        """Precompute every text variant of every object, so :meth:`describe` only looks up."""
        self._text_cache: dict[State, str] = {}
        objs = self.objects
        static = []
        for o in objs:
            if o.is_room or o.has("BODY_PART") or o.has("GRABBABLE"):
                continue
            words = []
            if o.has("CAN_OPEN"):
                words.append((3 * o.index + _OPEN_BIT, "open", "closed"))
            if o.has("HAS_SWITCH"):
                words.append((3 * o.index + _ON_BIT, "on", "off"))
            if self.has_clean[o.index]:
                words.append((3 * o.index + _CLEAN_BIT, "clean", "dirty"))
            p = self.static_parent[o.index]
            where = f" on {objs[p].name}" if p >= 0 and not objs[p].is_room else ""
            variants = []
            for k in range(1 << len(words)):
                parts = [w[1] if k >> j & 1 else w[2] for j, w in enumerate(words)]
                variants.append(o.name + (f" ({', '.join(parts)})" if parts else "") + where)
            bits = tuple(w[0] for w in words)
            static.append((o.index, self.static_room[o.index], bits, tuple(variants)))
        # objects without state words never change their text: one prefix string per room
        stateless: dict[int, list[str]] = {r: [] for r in self.rooms}
        for _i, r, bits, variant_texts in static:
            if not bits:
                stateless[r].append(variant_texts[0])
        self._room_prefix: dict[int, tuple[str, ...]] = {
            r: ("; ".join(v),) if v else () for r, v in stateless.items()
        }
        self._static_text = tuple(x for x in static if x[2])
        self._static_by_room: dict[int, list[tuple[tuple[int, ...], tuple[str, ...]]]] = {
            r: [] for r in self.rooms
        }
        self._room_mask: dict[int, int] = {r: 0 for r in self.rooms}
        for _i, r, bits, variant_texts in self._static_text:
            self._static_by_room[r].append((bits, variant_texts))
            for bit in bits:
                self._room_mask[r] |= 1 << bit
        self._room_static_cache: dict[tuple[int, int], tuple[str, ...]] = {}
        grab = []
        for g in self.grabbables:
            o = objs[g]
            clean_bit = 3 * g + _CLEAN_BIT if self.has_clean[g] else -1
            per_clean = []
            for clean in (0, 1):
                name = o.name
                if clean_bit >= 0:
                    name += " (clean)" if clean else " (dirty)"
                texts: dict[int, str] = {-1: name + " in your hand"}
                for r in self.rooms:
                    texts[r * 2 + INSIDE] = name + " on the floor"
                for c in self.containers:
                    texts[c * 2 + INSIDE] = f"{name} inside {objs[c].name}"
                for sf in self.surfaces:
                    texts[sf * 2 + ON] = f"{name} on {objs[sf].name}"
                per_clean.append(texts)
            grab.append((tuple(per_clean), clean_bit))
        self._grab_text = tuple(grab)
