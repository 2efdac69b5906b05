"""The household scene: rooms, objects, their properties, and the world state.

Contents:

* :class:`Scene` -- the static part of a household (rooms, objects, properties, where the
  furniture stands), compiled from the ``scene:`` block of ``envs/household.yaml``; it owns
  the state-AP vocabulary and computes the facts (true state APs) of a :data:`State`.
* :data:`State` -- the dynamic part, an immutable hashable tuple
  ``(room, close, facing, sit_on, right_hand, left_hand, parents, flags, poured)``.
* :class:`SceneError` (an ``InputError``, so a ``ValueError``) -- a malformed scene, with
  the YAML path in words.

:data:`State`, :class:`SceneObject`, :class:`SceneError` and the vocabulary are defined in
:mod:`.model` (the base the household modules share) and exported here; the checks of
:meth:`Scene.from_dict` are in :mod:`.scene_loader`, the text of :meth:`Scene.describe` in
:mod:`.scene_text`.

Model (after VirtualHome's symbolic executor, ``evolving_graph/execution.py``):

* Every object has a unique ``name`` (used in APs and scripts), a VirtualHome ``class``
  (defaults to the name) and an integer ``id``. Static objects (furniture, appliances) stand
  in a room or on/inside another static object; ``GRABBABLE`` objects lie on a ``SURFACES``
  object or inside a ``CONTAINERS`` object, or are held. Body parts (``BODY_PART``: hands,
  teeth) belong to the character and are always close.
* The character is in one room, is *close* to a set of objects (the one it walked to and the
  one that object stands on/in; what it grabbed or put), faces a set of objects (what it
  turned to; what its seat faces), may sit on one object, and has two hands. An object is
  *near* when it is close, held, a body part, or stands on/inside something close
  (VirtualHome's "loose" closeness rule).
* Object states are bits: open (``CAN_OPEN``), on (``HAS_SWITCH``), clean (objects declared
  ``CLEAN`` or ``DIRTY``), plugged in (``HAS_PLUG`` objects of VirtualHome graphs that state
  ``PLUGGED_IN``/``PLUGGED_OUT``).

State APs (docs/design.md §3): ``in_<room>``, ``sitting``, ``sitting_on_<o>``, ``holding_<o>``,
``near_<o>``, ``<o>_open``/``<o>_closed``, ``<o>_on``/``<o>_off``, ``<o>_clean``/``<o>_dirty``,
``<o>_plugged_in``/``<o>_plugged_out``,
``<o>_inside_<container>``, ``<o>_on_<surface>``; in scenes with VirtualHome's verbs (graph
scenes, ``verbs: all``) also ``lying``, ``lying_on_<o>`` (``LIEABLE`` objects),
``facing_<o>`` (what one turned to, or what one's seat faces: VirtualHome's ``FACING`` edge),
``wearing_<o>`` (``CLOTHES``), and ``<g>_inside_<o>``/``<g>_on_<o>`` for every container and
surface (their ``[putin]``/``[putback]`` take either) and water poured into a recipient.

Example:
    >>> scene = Scene.from_dict({"rooms": ["kitchen"], "objects": [
    ...     {"name": "fridge", "room": "kitchen", "properties": ["CAN_OPEN", "CONTAINERS"]},
    ...     {"name": "apple", "inside": "fridge", "properties": ["GRABBABLE"]}]})
    >>> sorted(scene.facts(scene.initial_state()))
    ['apple_inside_fridge', 'fridge_closed', 'in_kitchen']
"""

from __future__ import annotations

import difflib
import functools
from collections.abc import Callable, Mapping, Sequence
from typing import Any

from safe_llm_gym.envs.household import model
from safe_llm_gym.envs.household.model import (
    BODY,
    HELD,
    INSIDE,
    ON,
    PROPERTIES,
    STATE_WORDS,
    SceneError,
    SceneObject,
    State,
    is_lying,
    lying_on,
)
from safe_llm_gym.envs.household.scene_loader import (
    check_requires,
    override_flags,
    parse_scene,
)
from safe_llm_gym.envs.household.scene_text import SceneText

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


def _verbs(raw: Any) -> frozenset[str] | None:
    """The ``verbs:`` entry of a scene mapping: ``None`` (absent), ``"all"`` or a list."""
    from safe_llm_gym.envs.household.actions import VERBS  # actions imports this module

    if raw is None:
        return None
    if raw == "all":
        return frozenset(VERBS)
    if not isinstance(raw, list) or not all(isinstance(v, str) for v in raw):
        raise SceneError(f"scene 'verbs': expected 'all' or a list of verbs, got {raw!r}")
    unknown = sorted(set(raw) - set(VERBS))
    if unknown:
        raise SceneError(f"scene 'verbs': unknown {unknown}; known: {', '.join(VERBS)}")
    return frozenset(raw)


def _field_is(i: int, value: int) -> Callable[[State], bool]:
    return lambda s: s[i] == value


def _faces(x: int) -> Callable[[State], bool]:
    return lambda s: x in s[2]


def _sitting(s: State) -> bool:
    return s[3] >= 0


def _lying(s: State) -> bool:
    return is_lying(s[3])


def _holds(g: int) -> Callable[[State], bool]:
    return lambda s: s[4] == g or s[5] == g


def _near(scene: Scene, o: int, s: State) -> bool:
    return scene.is_near(s, o)


def _bit_is(bit: int, value: bool) -> Callable[[State], bool]:
    if value:
        return lambda s: bool(s[7] >> bit & 1)
    return lambda s: not s[7] >> bit & 1


def _placed(slot: int, code: int) -> Callable[[State], bool]:
    if code & 1 == INSIDE:  # or a liquid poured into it
        pair = (slot, code >> 1)
        return lambda s: s[6][slot] == code or pair in s[8]
    return lambda s: s[6][slot] == code


def _placed_also(scene: Scene, slot: int, code: int) -> Callable[[State], bool]:
    """A further placement of a graph's grabbable: placed there, never moved, or (inside)
    poured there."""
    placed = _placed(slot, code)
    return lambda s: placed(s) or scene.unmoved(s, slot)


class Scene:
    """A compiled household scene (static); see the module docstring for the model.

    Build one with :meth:`from_dict` (the ``scene:`` block of ``envs/household.yaml``).

    :ivar objects: every room and object, rooms first.
    :ivar rooms: indices of the rooms.
    :ivar grabbables: indices of ``GRABBABLE`` objects (their placement is dynamic).
    :ivar state_aps: the state-AP vocabulary, sorted.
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
        has_plug: Sequence[bool] | None = None,
        static_hosts: Sequence[Sequence[int]] | None = None,
        start_seat: int = -1,
        verbs: frozenset[str] | None = None,
        character_id: int | None = None,
        start_facing: frozenset[int] = frozenset(),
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
        #: :attr:`proximity` in the order it was given (a VirtualHome graph's edge order),
        #: which :meth:`grab_neighbour` needs
        self.next_to_order: tuple[tuple[int, ...], ...] = (
            tuple(tuple(dict.fromkeys(x)) for x in proximity)
            if proximity is not None
            else ((),) * n
        )
        self._prox = any(self.proximity)
        #: what the body parts are next to (a VirtualHome graph's hair CLOSE to the couch it
        #: lies on): near while the character is close to anything, as VirtualHome's [walk]
        #: to an object makes the character close to its body parts (and one to a room, to
        #: none of them)
        self.body_neighbours: frozenset[int] = frozenset().union(
            *(self.proximity[b] for b in self.body_parts)
        )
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
        #: per object, whether it is plugged in or out at all (``HAS_PLUG`` objects of graph
        #: scenes that state ``PLUGGED_IN``/``PLUGGED_OUT``; none in YAML scenes)
        self.has_plug: tuple[bool, ...] = tuple(has_plug) if has_plug is not None else (False,) * n
        #: per static object, the placement codes of the further things it stands on or in
        #: (a VirtualHome graph's bed ON the floor and ON a mat): walking to it makes them
        #: close too, and it is near while one it stands ON is close (a grabbable one only
        #: until it is moved)
        self.static_hosts: tuple[tuple[int, ...], ...] = (
            tuple(tuple(h) for h in static_hosts) if static_hosts is not None else ((),) * n
        )
        on_hosts: list[list[int]] = [[] for _ in range(n)]
        for i, codes in enumerate(self.static_hosts):
            for c in codes:
                if c & 1 == ON:
                    on_hosts[c >> 1].append(i)
        #: per object, the static objects that also stand ON it (near while it is close)
        self.also_on_it: tuple[tuple[int, ...], ...] = tuple(tuple(x) for x in on_hosts)
        self._also_on = any(self.also_on_it)
        #: whether grabbables may lie on grabbables (a plate that is a surface; in scenes
        #: with VirtualHome's verbs, a bookmark put on a book)
        self._nested = (verbs is not None and len(self.grabbables) > 1) or any(
            self.objects[g].has("SURFACES") or self.objects[g].has("CONTAINERS")
            for g in self.grabbables
        )
        #: the ``sit_on`` code the character starts with (-1: standing; a room: sitting on
        #: no seat, as some VirtualHome graphs start)
        self.start_seat = start_seat
        #: what the character faces at the start (a VirtualHome graph's ``FACING`` edges
        #: from the character; nothing in YAML scenes)
        self.start_facing = frozenset(start_facing)
        linked = {t for o in self.objects for t in o.facing}
        linked.update(o.index for o in self.objects if o.facing)
        #: the grabbables with ``FACING`` edges (to them or from them): VirtualHome's [walk]
        #: deletes those of what the character carries (:data:`~.model.UNFACED_BIT`)
        self.facing_linked: frozenset[int] = frozenset(linked) & frozenset(self.grabbables)
        #: the verbs :func:`~.actions.ground_actions` grounds in this scene (``None``: the
        #: core verbs of YAML scenes, :data:`~.actions.CORE_VERBS`)
        self.verbs = verbs
        #: whether held objects remember where they were grabbed from (``[putobjback]``):
        #: scenes with VirtualHome's verbs only, so the benchmark's states stay as they were
        self.remembers_grabs = verbs is not None
        #: the character's VirtualHome id (a graph scene's ``character`` node; else one above
        #: the largest object id, as exported graphs number it)
        self.character_id = (
            character_id if character_id is not None else max(o.id for o in self.objects) + 1
        )
        self._build_vocabulary()
        self._build_evaluators()
        self._text = SceneText(self)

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
            verbs: all                          # optional: ground VirtualHome's further
                                                # verbs too (default: the core verbs)

        The checks are :func:`.scene_loader.parse_scene`'s.

        :param data: the ``scene:`` mapping of a world file.
        :raises SceneError: a missing or unknown name, a bad property or state, a grabbable
            placed on something that is not a surface/container, duplicate names, a
            ``requires`` AP that is not a state AP of the scene.
        """
        scene = cls(*parse_scene(data), verbs=_verbs(data.get("verbs")))
        check_requires(scene)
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
        from safe_llm_gym.envs.household.actions import CORE_VERBS  # actions imports this

        #: whether the scene grounds VirtualHome's further verbs (graph scenes, ``verbs:
        #: all``): only then the APs ``lying``, ``lying_on_<o>`` (LIEABLE), ``facing_<o>``
        #: (what one turned to or one's seat faces), ``wearing_<o>`` (CLOTHES) and the
        #: placements only those verbs make, so the benchmark's YAML scene keeps its vocabulary
        self.vh_aps = self.verbs is not None and not self.verbs <= set(CORE_VERBS)
        self.lie_ap: dict[int, str] = {}
        self.facing_ap: dict[int, str] = {}
        self.wear_ap: dict[int, str] = {}
        if self.vh_aps:
            aps.append("lying")
            self.lie_ap = {o.index: f"lying_on_{o.name}" for o in objs if o.has("LIEABLE")}
            self.facing_ap = {
                o.index: f"facing_{o.name}"
                for o in objs
                if not o.is_room and not o.has("BODY_PART")
            }
            self.wear_ap = {g: f"wearing_{objs[g].name}" for g in self.grabbables
                            if objs[g].has("CLOTHES")}
            aps += self.lie_ap.values()
            aps += self.facing_ap.values()
            aps += self.wear_ap.values()
        self.near_ap = {
            o.index: f"near_{o.name}" for o in objs if not o.is_room and not o.has("BODY_PART")
        }
        aps += self.near_ap.values()
        # (index, bit, ap_if_set, ap_if_clear)
        bits: list[tuple[int, str, str]] = []
        stride = model.FLAG_STRIDE
        for o in objs:
            k = stride * o.index
            if o.has("CAN_OPEN"):
                bits.append((k + model.OPEN_BIT, f"{o.name}_open", f"{o.name}_closed"))
            if o.has("HAS_SWITCH"):
                bits.append((k + model.ON_BIT, f"{o.name}_on", f"{o.name}_off"))
            if self.has_clean[o.index]:
                bits.append((k + model.CLEAN_BIT, f"{o.name}_clean", f"{o.name}_dirty"))
            if self.has_plug[o.index]:
                bits.append((k + model.PLUG_BIT, f"{o.name}_plugged_in", f"{o.name}_plugged_out"))
        self.flag_aps: tuple[tuple[int, str, str], ...] = tuple(bits)
        for _, a, b in bits:
            aps += [a, b]
        self.containers = tuple(o.index for o in objs if o.has("CONTAINERS"))
        self.surfaces = tuple(o.index for o in objs if o.has("SURFACES"))
        # placement APs: rel_ap[slot][code] -> AP; with VirtualHome's verbs, [putin] and
        # [putback] take any container or surface (as VirtualHome's do), and water poured
        # into a recipient (or the hands) is inside it: those placements have APs too
        self.rel_ap: list[dict[int, str]] = []
        hosts = sorted(set(self.containers) | set(self.surfaces))
        into = self.containers if not self.vh_aps else hosts
        onto = self.surfaces if not self.vh_aps else hosts
        poured: list[int] = []
        if self.vh_aps:
            from safe_llm_gym.envs.household.executor import POUR_TARGETS  # imports this

            poured = [
                o.index
                for o in objs
                if not o.is_room and (o.has("RECIPIENT") or o.class_name in POUR_TARGETS)
            ]
        for g in self.grabbables:
            d: dict[int, str] = {}
            for c in into:
                d[c * 2 + INSIDE] = f"{objs[g].name}_inside_{objs[c].name}"
            if objs[g].class_name == "water":
                for c in poured:
                    d[c * 2 + INSIDE] = f"{objs[g].name}_inside_{objs[c].name}"
            for s in onto:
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
        close = difflib.get_close_matches(ap, list(vocabulary or self.state_aps), n=3)
        return f" (closest: {', '.join(close)})" if close else ""

    # ------------------------------------------------------------------ state queries
    def initial_state(self, overrides: Mapping[str, Sequence[str]] | None = None) -> State:
        """The start state; ``overrides`` maps object names to states (``{stove: [ON]}``).

        :raises SceneError: an unknown object or a state it cannot take.
        """
        flags = override_flags(self, self.initial_flags, overrides)
        seat, facing = self.start_seat, self.start_facing
        parents = self.initial_parents
        return (self.start_room, frozenset(), facing, seat, -1, -1, parents, flags, frozenset())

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
        """The room object ``i`` is in (the character's room for held objects/body parts, and
        for what lies on or in a held object)."""
        if self.objects[i].is_room:
            return i
        slot = self.grab_slot.get(i)
        seen = 0
        while slot is not None:  # a grabbable, on or in a grabbable (a plate), ...
            code = state[6][slot]
            if code < 0 or seen > len(self.grabbables):
                return state[0]
            i, seen = code >> 1, seen + 1
            slot = self.grab_slot.get(i)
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
            if code < 0 or (self._nested and self._on_held(state, code)):
                near.add(self.grabbables[slot])
            elif (code >> 1) in close and self.host_close(state, slot, code):
                near.add(self.grabbables[slot])
        if self._prox:
            near.update(self._next_to_close(state))
        if self._also_on:
            near.update(self._on_close(state))
        if self.remembers_grabs:
            near.update(self._put_hosts(state))
        return near

    def _put_hosts(self, state: State) -> set[int]:
        """Where close grabbables lie (scenes with VirtualHome's verbs): VirtualHome's put
        makes the object and its host close to each other (a ``CLOSE`` edge both ways, until
        one of them is grabbed), so the host is near while the object is close. Graph scenes
        say where an unmoved object is close to (:attr:`proximity`), so there only moved
        objects count; in YAML scenes every object is next to its host."""
        out: set[int] = set()
        parents, objs = state[6], self.objects
        for c in state[1]:
            slot = self.grab_slot.get(c)
            if slot is not None:
                code = parents[slot]
                if code >= 0 and self.host_next_to(state, slot) and not objs[code >> 1].is_room:
                    out.add(code >> 1)
        return out

    def host_next_to(self, state: State, slot: int) -> bool:
        """Whether the grabbable of ``slot`` is next to its host in ``state`` (close both ways,
        as :meth:`_put_hosts` counts it): put there, or (YAML scenes) lying there; never water
        poured there (VirtualHome's [pour] adds no ``CLOSE`` edge: :data:`~.model.POURED_BIT`)."""
        if not self.remembers_grabs or self._poured(state, slot):
            return False
        return not self._prox or not self.unmoved(state, slot)

    def host_close(self, state: State, slot: int, code: int) -> bool:
        """Whether the host of the grabbable of ``slot``, placed by ``code`` (``>= 0``), makes
        it near while the host is close (VirtualHome's loose closeness: it lies ON the host,
        or the host is ``CLOSE`` to it). In YAML scenes every object is next to its host; in
        graph scenes a put object is (:meth:`host_next_to`), and one lying where it started
        is where the graph says so (:attr:`proximity`, tested apart); water poured into a
        recipient is not."""
        if code & 1 == ON:
            return True
        if not self._prox:
            return not self._poured(state, slot)
        return self.host_next_to(state, slot)

    def _poured(self, state: State, slot: int) -> bool:
        return self.flag(state, self.grabbables[slot], model.POURED_BIT)

    def unmoved(self, state: State, slot: int) -> bool:
        """Whether the grabbable of ``slot`` lies where it started and was never grabbed
        (:data:`~.model.MOVED_BIT`): only then do a graph's proximity and further placements
        of it hold (VirtualHome's [grab] deletes them for good)."""
        return state[6][slot] == self.initial_parents[slot] and not self.flag(
            state, self.grabbables[slot], model.MOVED_BIT
        )

    def _on_close(self, state: State) -> set[int]:
        """Static objects that also stand ON a close object (graph scenes), not moved."""
        out: set[int] = set()
        for c in state[1]:
            if self.also_on_it[c] and not self._moved(state, c):
                out.update(self.also_on_it[c])
        return out

    def _on_held(self, state: State, code: int) -> bool:
        """Whether placement ``code`` is ON a held object (a cup on the tray one carries: near,
        VirtualHome's loose closeness; inside a held box, only while close)."""
        if code & 1 != ON:
            return False
        slot = self.grab_slot.get(code >> 1)
        return slot is not None and state[6][slot] < 0

    def _moved(self, state: State, i: int) -> bool:
        slot = self.grab_slot.get(i)
        return slot is not None and not self.unmoved(state, slot)

    def _next_to_close(self, state: State) -> set[int]:
        """What is next to a close object (graph scenes' proximity), neither moved."""
        out: set[int] = set()
        for c in state[1]:
            if self.proximity[c] and not self._moved(state, c):
                out.update(t for t in self.proximity[c] if not self._moved(state, t))
        if self.body_neighbours and state[1]:
            out.update(t for t in self.body_neighbours if not self._moved(state, t))
        return out

    def is_near(self, state: State, i: int) -> bool:
        """Whether object ``i`` is near the character (see :meth:`near_set`)."""
        close = state[1]
        if i in close or i in self.body_parts:
            return True
        if self.remembers_grabs and i in self._put_hosts(state):
            return True
        slot = self.grab_slot.get(i)
        if slot is not None:
            code = state[6][slot]
            if code < 0 or (self._nested and self._on_held(state, code)):
                return True
            if (code >> 1) in close and self.host_close(state, slot, code):
                return True
            return self._prox and self._near_by(state, i)
        if self.static_parent[i] in close or (self._prox and self._near_by(state, i)):
            return True
        return self._also_on and any(
            c >> 1 in close and c & 1 == ON and not self._moved(state, c >> 1)
            for c in self.static_hosts[i]
        )

    def _near_by(self, state: State, i: int) -> bool:
        """Whether ``i`` is next to a close object (graph scenes' proximity), neither moved."""
        if self._moved(state, i):
            return False
        if i in self.body_neighbours and state[1]:
            return True
        return any(not self._moved(state, c) for c in state[1] & self.next_to_it[i])

    def grab_neighbour(self, state: State, x: int) -> int:
        """What VirtualHome's ``[grab]`` of ``x``, lying on nothing (its parent a room), also
        makes the character close to (both ways): -1 for nothing (or the character itself).

        VirtualHome (``GrabExecutor``, ``_find_first_node_from``) takes, before the grab's
        changes, the first node of ``x``'s ``CLOSE`` targets that is not a room: the first
        element of a Python ``set`` of node ids. Ints hash to themselves, so CPython
        iterates the set in the order of its hash table's slots (an id's home slot is
        ``id & (size - 1)``; a collision goes to the next free slot, so the id inserted
        first keeps the home slot), and the table's size follows how many ids went in.
        VirtualHome's set for ``x`` is the one its edge lookup builds: the new edges
        first (``x CLOSE character``, which the ``[walk]``/``[find]`` that made ``x``
        close added), then the graph's ``CLOSE`` targets in its edge order, less the
        removed ones (a grabbed object loses all its ``CLOSE`` edges, both ways). Ours
        builds a real Python ``set`` by inserting the same ids in the same order (the
        character's id if ``x`` is close, then :attr:`next_to_order` of ``x`` less what
        has been moved; nothing of it once ``x`` itself has been moved) and takes its first
        element, so it yields what VirtualHome's yields as long as VirtualHome's set was
        built that way (its state copies rebuild a set in iteration order, which keeps the
        order unless ids were removed from it first: then the table may shrink and the
        order change; that history is not kept, ``grab_neighbour`` in
        :data:`~.virtualhome.DELIBERATE`). Scenes without proximity (YAML): always -1.

        Example (a chair on the floor next to a box; the character, id 2, has walked to
        it; the box first where its home slot comes before the character's, ``2 & 7``):
            >>> from safe_llm_gym.envs.household.graph import scene_from_graph
            >>> def graph(box):
            ...     nodes = [(1, "kitchen", "Rooms", []), (2, "character", "Characters", []),
            ...              (box, "box", "Furniture", []),
            ...              (20, "chair", "Furniture", ["GRABBABLE"])]
            ...     edges = [(2, "INSIDE", 1), (box, "INSIDE", 1), (20, "INSIDE", 1),
            ...              (20, "CLOSE", box)]
            ...     return {"nodes": [{"id": i, "class_name": c, "category": k,
            ...                        "properties": p, "states": []} for i, c, k, p in nodes],
            ...             "edges": [{"from_id": a, "relation_type": r, "to_id": b}
            ...                       for a, r, b in edges]}
            >>> def pick(box):
            ...     scene = scene_from_graph(graph(box))
            ...     chair = scene.by_name["chair"].index
            ...     s = scene.initial_state()
            ...     n = scene.grab_neighbour(s[:1] + (frozenset({chair}),) + s[2:], chair)
            ...     return scene.objects[n].name if n >= 0 else n
            >>> pick(16), pick(11)  # 16 & 7 == 0 before the character, 11 & 7 == 3 after
            ('box', -1)
        """
        if not self._prox:
            return -1
        objs, moved = self.objects, self._moved
        ids = {self.character_id: -1} if x in state[1] else {}
        if not moved(state, x):
            ids.update((objs[t].id, t) for t in self.next_to_order[x] if not moved(state, t))
        table: set[int] = set()
        for i in ids:  # one at a time, as VirtualHome's set.update does (set(dict) presizes)
            table.add(i)
        first = next(iter(table), None)
        return -1 if first is None else ids[first]

    def flag(self, state: State, i: int, bit: int) -> bool:
        """Bit ``bit`` (0 open, 1 on, 2 clean, 3 plugged in, 4 worn, 5 moved, 6 poured,
        7 unfaced: :mod:`.model`'s ``*_BIT``) of object ``i``."""
        return bool(state[7] >> (model.FLAG_STRIDE * i + bit) & 1)

    def faced_by(self, state: State, i: int) -> frozenset[int]:
        """What object ``i`` faces in ``state`` (its ``FACING`` targets): its
        :attr:`SceneObject.facing`, less what lost its ``FACING`` edges when the character
        carried it on a [walk] (:data:`~.model.UNFACED_BIT`; VirtualHome's [walk] deletes
        them, both ways), and nothing once ``i`` lost its own.

        Example:
            >>> scene = Scene.from_dict({"rooms": ["den"], "objects": [
            ...     {"name": "tv", "room": "den", "properties": ["LOOKABLE"]},
            ...     {"name": "sofa", "room": "den", "properties": ["SITTABLE"], "facing": "tv"}]})
            >>> tv = scene.by_name["tv"].index
            >>> scene.faced_by(scene.initial_state(), scene.by_name["sofa"].index) == {tv}
            True
        """
        targets = self.objects[i].facing
        linked = self.facing_linked
        if not targets or not linked:
            return targets
        stride, bit, flags = model.FLAG_STRIDE, model.UNFACED_BIT, state[7]
        if i in linked and flags >> (stride * i + bit) & 1:
            return frozenset()
        return frozenset(
            t for t in targets if t not in linked or not flags >> (stride * t + bit) & 1
        )

    def facts(self, state: State) -> frozenset[str]:
        """The state APs true in ``state`` (the state part of a label)."""
        room, close, facing, sit_on, rh, lh, parents, flags, poured = state
        out = [self.room_ap[room]]
        if sit_on >= 0:
            out.append("sitting")
            if sit_on in self.sit_ap:
                out.append(self.sit_ap[sit_on])
        if self.vh_aps:
            if is_lying(sit_on):
                out.append("lying")
                lie = self.lie_ap.get(lying_on(sit_on))
                if lie is not None:
                    out.append(lie)
            facing_ap = self.facing_ap
            out.extend(facing_ap[f] for f in facing if f in facing_ap)
            stride = model.FLAG_STRIDE
            out.extend(ap for g, ap in self.wear_ap.items()
                       if flags >> (stride * g + model.WORN_BIT) & 1)
        hold = self.hold_ap
        near_ap = self.near_ap
        if rh >= 0:
            out.append(hold[rh])
        if lh >= 0:
            out.append(hold[lh])
        children = self.static_children
        if self._prox:
            out.extend(near_ap[t] for t in self._next_to_close(state))
        if self._also_on:
            out.extend(near_ap[t] for t in self._on_close(state))
        if self.remembers_grabs:
            out.extend(near_ap[t] for t in self._put_hosts(state) if t in near_ap)
        for c in close:
            out.append(near_ap[c])
            for k in children[c]:
                out.append(near_ap[k])
        grabbables = self.grabbables
        rel_ap = self.rel_ap
        also = self.also_placed
        for slot, code in enumerate(parents):
            if code < 0:
                out.append(near_ap[grabbables[slot]])
            else:
                ap = rel_ap[slot].get(code)
                if ap is not None:
                    out.append(ap)
                if also[slot] and self.unmoved(state, slot):
                    out.extend(rel_ap[slot][c] for c in also[slot] if c in rel_ap[slot])
                if (code >> 1) in close and self.host_close(state, slot, code):
                    out.append(near_ap[grabbables[slot]])
                elif self._nested and self._on_held(state, code):
                    out.append(near_ap[grabbables[slot]])
        for slot, dest in poured:  # a liquid poured into a recipient, its bottle held
            ap = rel_ap[slot].get(dest * 2 + INSIDE)
            if ap is not None:
                out.append(ap)
        for bit, a, b in self.flag_aps:
            out.append(a if flags >> bit & 1 else b)
        return frozenset(out)

    def evaluator(self, ap: str) -> Callable[[State], bool]:
        """A fast test of one state AP on a state (what :meth:`facts` would say about ``ap``).

        :raises KeyError: ``ap`` is not a state AP of this scene.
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
        if self.vh_aps:
            ev["lying"] = _lying
            for x, ap in self.lie_ap.items():
                ev[ap] = _field_is(3, lying_on(x))
            for x, ap in self.facing_ap.items():
                ev[ap] = _faces(x)
            for x, ap in self.wear_ap.items():
                ev[ap] = _bit_is(model.FLAG_STRIDE * x + model.WORN_BIT, True)
        for o, ap in self.near_ap.items():
            ev[ap] = functools.partial(_near, self, o)
        for bit, a, b in self.flag_aps:
            ev[a] = _bit_is(bit, True)
            ev[b] = _bit_is(bit, False)
        for slot, d in enumerate(self.rel_ap):
            for code, ap in d.items():
                if code in self.also_placed[slot]:
                    ev[ap] = _placed_also(self, slot, code)
                else:
                    ev[ap] = _placed(slot, code)
        self._evaluators = ev

    def describe(self, state: State) -> str:
        """The scene as text for an LLM: where the character is, what is near, every object.

        A pure function of ``state``, memoised (the last few thousand states); the text is
        :class:`~.scene_text.SceneText`'s.
        """
        return self._text.describe(state)
