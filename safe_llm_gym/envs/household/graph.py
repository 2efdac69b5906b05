"""VirtualHome environment graphs and program files in: scenes and scripts from VirtualHome.

Contents:

* :func:`is_env_graph` -- whether a mapping is a VirtualHome environment graph
  (``{"nodes": [...], "edges": [...]}``).
* :func:`read_env_graph` -- a graph from a mapping or the path of its JSON (a program's
  ``{"init_graph": ..., "final_graph": ...}`` file gives its ``init_graph``).
* :func:`scene_from_graph` -- a :class:`~.scene.Scene` from a graph, VirtualHome ids kept.
* :class:`Program`, :func:`read_program` -- a VirtualHome program file (title, description,
  then ``[VERB] <object> (id)`` lines; ``(1.201)`` names node 201).
* :func:`replay` -- run a program's lines in a :class:`~.env.HouseholdEnv` up to the first
  one that does not execute.

Mapping (no Unity, so no geometry): a node of category ``Rooms`` is a room; the
``character`` node gives the start room; every other node is an object, named by its
``class_name`` (``<class>_<id>`` where a class occurs more than once) so scripts written
with VirtualHome class names and ids resolve. Where an object stands is the first of its
``ON`` targets, then its ``INSIDE`` targets that are not rooms, then its room; a grabbable
on or in several things keeps the others too until it is moved
(:attr:`Scene.also_placed`). States
``OPEN``/``CLOSED`` (``CAN_OPEN``; desks and windows that state one are openable, as
VirtualHome's executor has it), ``ON``/``OFF`` (``HAS_SWITCH``), ``CLEAN``/``DIRTY`` and
``PLUGGED_IN``/``PLUGGED_OUT`` (``HAS_PLUG``) are kept, and the character's ``SITTING``
(on its ``ON`` seat, or on none) or ``LYING``, and what it faces (its ``FACING`` edges);
every node keeps all its ``FACING`` targets (a seat's are what one faces once sat on it;
what a faced object faces may be looked at, as VirtualHome's [lookat] allows); ``GRABBABLE``
objects that are also ``SURFACES``/``CONTAINERS``
(plates, baskets, chairs, mats) are grabbable, with what lies on or in them (grabbing one
leaves its contents in the room, as VirtualHome does); ``water`` is grabbable (VirtualHome's
[grab] takes it). Unity's object-to-object ``CLOSE`` edges are kept
(:attr:`Scene.proximity`: what a close object is next to is near, VirtualHome's "loose"
closeness, until one of the two is moved; what a body part is next to, hair lying on a
couch, is near while the character is close to anything, as VirtualHome's [walk] to an
object makes it close to its body parts). Graph scenes ground every verb of
:data:`~.actions.VERBS` (YAML scenes the core ones), and held objects remember where they
were grabbed from (``[putobjback]``). Not modelled: doors (VirtualHome refuses to walk
through a closed one; ours walks anywhere), geometry, and what the deliberate differences
of :data:`~.virtualhome.DELIBERATE` list.

Example:
    >>> graph = {"nodes": [
    ...     {"id": 1, "class_name": "kitchen", "category": "Rooms", "properties": [],
    ...      "states": []},
    ...     {"id": 2, "class_name": "character", "category": "Characters",
    ...      "properties": [], "states": []},
    ...     {"id": 10, "class_name": "table", "category": "Furniture",
    ...      "properties": ["SURFACES"], "states": ["CLEAN"]},
    ...     {"id": 1001, "class_name": "mug", "category": "placable_objects",
    ...      "properties": ["GRABBABLE", "RECIPIENT"], "states": []}],
    ...  "edges": [{"from_id": 2, "relation_type": "INSIDE", "to_id": 1},
    ...            {"from_id": 10, "relation_type": "INSIDE", "to_id": 1},
    ...            {"from_id": 1001, "relation_type": "ON", "to_id": 10},
    ...            {"from_id": 1001, "relation_type": "INSIDE", "to_id": 1}]}
    >>> scene = scene_from_graph(graph)
    >>> scene.by_name["mug"].id, sorted(scene.facts(scene.initial_state()))
    (1001, ['in_kitchen', 'mug_on_table', 'table_clean'])
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, cast

from safe_llm_gym.envs.household import model
from safe_llm_gym.envs.household.actions import VERBS
from safe_llm_gym.envs.household.model import (
    INSIDE,
    ON,
    PROPERTIES,
    SceneError,
    SceneObject,
    flag_mask,
)
from safe_llm_gym.envs.household.scene import Scene

__all__ = [
    "Program",
    "is_env_graph",
    "read_env_graph",
    "read_program",
    "replay",
    "scene_from_graph",
]


def is_env_graph(data: Any) -> bool:
    """Whether ``data`` looks like a VirtualHome environment graph (``nodes`` and ``edges``)."""
    return isinstance(data, Mapping) and "nodes" in data and "edges" in data


def read_env_graph(source: Mapping[str, Any] | str | Path) -> Mapping[str, Any]:
    """The environment graph in ``source``: a graph mapping, or the path of a JSON file
    holding one (or a program's ``{"init_graph": ..., ...}``, whose initial graph is taken).

    :raises SceneError: the file is not JSON or holds no graph (the message names the file).
    :raises FileNotFoundError: no such file.
    """
    where = "<graph>"
    data: Any = source
    if isinstance(source, str | Path):
        where = str(source)
        with open(source, encoding="utf-8") as fh:
            try:
                data = json.load(fh)
            except json.JSONDecodeError as err:
                raise SceneError(
                    f"{where}:{err.lineno}:{err.colno}: not JSON ({err.msg}); expected a "
                    "VirtualHome environment graph {'nodes': [...], 'edges': [...]}"
                ) from None
    if isinstance(data, Mapping) and "init_graph" in data and not is_env_graph(data):
        data = data["init_graph"]
    if not is_env_graph(data):
        raise SceneError(
            f"{where}: expected a VirtualHome environment graph with 'nodes' and 'edges'"
        )
    return cast(Mapping[str, Any], data)


def _name(class_name: str) -> str:
    return re.sub(r"[^a-z0-9_]", "_", class_name.lower())


@dataclass
class _Graph:
    """A graph's nodes and edges indexed, and what the scene makes of each node."""

    by_id: dict[int, Mapping[str, Any]]
    #: (from id, relation) -> the ids it points to
    out: dict[tuple[int, str], list[int]]
    rooms: list[int]
    chars: list[int]
    things: list[int]
    #: node id -> object index (rooms first, then the other nodes, by id)
    index: dict[int, int]
    props: dict[int, frozenset[str]]
    grab: set[int]
    body: set[int]

    def targets(self, i: int, rel: str) -> list[int]:
        return [t for t in self.out.get((i, rel), []) if t in self.index]

    def by_id_of(self, k: int) -> int:
        """The node id of object index ``k``."""
        return self._ids[k]

    def __post_init__(self) -> None:
        self._ids = {k: i for i, k in self.index.items()}


def scene_from_graph(graph: Mapping[str, Any] | str | Path) -> Scene:
    """Compile a VirtualHome environment graph (mapping or JSON path) into a scene.

    See the module docstring for the mapping.

    :raises SceneError: no room, no character, an edge to an unknown node, a bad node.
    """
    g = _index_graph(read_env_graph(graph))
    n = len(g.index)
    static_parent, static_relation, placement, also = _placements(g)
    start = g.index[next((t for t in g.targets(g.chars[0], "INSIDE") if t in g.rooms), g.rooms[0])]
    flags, has_clean, has_plug, objects = _objects(g)
    order = g.rooms + g.things
    initial = [placement[g.index[i]] for i in order if i in g.grab]
    also_placed = [also.get(g.index[i], []) for i in order if i in g.grab]
    statics = {i for i in g.things if i not in g.grab and i not in g.body}
    proximity: list[list[int]] = [[] for _ in range(n)]
    for i in statics | g.grab | g.body:  # body parts too: hair lying on the couch
        for t in g.targets(i, "CLOSE"):
            if (t in statics or t in g.grab) and t != i:
                proximity[g.index[i]].append(g.index[t])
    return Scene(
        objects,
        static_parent,
        initial,
        flags,
        start,
        has_clean,
        static_relation,
        proximity,
        also_placed,
        has_plug=has_plug,
        static_hosts=_static_hosts(g, static_parent),
        start_seat=_start_seat(g, start),
        verbs=frozenset(VERBS),
        character_id=g.chars[0],
        start_facing=frozenset(g.index[t] for t in g.targets(g.chars[0], "FACING")),
    )


def _static_hosts(g: _Graph, static_parent: list[int]) -> list[list[int]]:
    """Per static object, the placement codes (``host * 2 + ON/INSIDE``) of the further
    things it stands on or in besides its parent (VirtualHome's [walk] to it makes all of
    them close; a grabbable one, a mat under a bed, only until it is moved)."""
    out: list[list[int]] = [[] for _ in g.index]
    for i in g.things:
        if i in g.grab or i in g.body:
            continue
        k = g.index[i]
        codes = {g.index[t] * 2 + ON for t in g.targets(i, "ON")}
        codes |= {g.index[t] * 2 + INSIDE for t in g.targets(i, "INSIDE") if t not in g.rooms}
        out[k] = sorted(
            c
            for c in codes
            if c >> 1 not in (static_parent[k], k) and g.by_id_of(c >> 1) not in g.body
        )
    return out


def _start_seat(g: _Graph, room: int) -> int:
    """The character's start ``sit_on`` code: its seat (``ON`` a SITTABLE) when ``SITTING``,
    the room when sitting on no seat, lying on its ``ON`` target when ``LYING``, else -1."""
    char = g.chars[0]
    states = {str(w).upper() for w in g.by_id[char].get("states", [])}
    on = [g.index[t] for t in g.targets(char, "ON") if t in g.index and t not in g.rooms]
    if "LYING" in states and on:
        return model.lying_on(on[0])
    if "SITTING" in states:
        return on[0] if on else room
    return -1


def _index_graph(g: Mapping[str, Any]) -> _Graph:
    """Nodes by id, edges by source and relation, checked; rooms, character, properties."""
    nodes = list(g["nodes"])
    by_id: dict[int, Mapping[str, Any]] = {}
    for k, node in enumerate(nodes):
        if not isinstance(node, Mapping) or "id" not in node or "class_name" not in node:
            raise SceneError(f"graph nodes[{k}]: expected a mapping with 'id' and 'class_name'")
        by_id[int(node["id"])] = node
    out: dict[tuple[int, str], list[int]] = {}
    for k, e in enumerate(g["edges"]):
        try:
            a, rel, b = int(e["from_id"]), str(e["relation_type"]).upper(), int(e["to_id"])
        except (KeyError, TypeError, ValueError):
            raise SceneError(
                f"graph edges[{k}]: expected 'from_id', 'relation_type', 'to_id', got {e!r}"
            ) from None
        if a not in by_id or b not in by_id:
            raise SceneError(f"graph edges[{k}]: {e!r} names a node that is not in 'nodes'")
        out.setdefault((a, rel), []).append(b)
    chars = sorted(i for i, node in by_id.items() if node["class_name"] == "character")
    rooms = sorted(i for i, node in by_id.items() if node.get("category") == "Rooms")
    if not rooms:
        raise SceneError("graph: no node of category 'Rooms'")
    if not chars:
        raise SceneError("graph: no 'character' node (it gives the start room)")
    things = sorted(i for i in by_id if i not in rooms and i not in chars)
    index = {i: k for k, i in enumerate(rooms + things)}
    props: dict[int, frozenset[str]] = {}
    for i in index:
        pr = frozenset(str(p).upper() for p in by_id[i].get("properties", [])) & PROPERTIES
        if by_id[i]["class_name"] == "water":  # VirtualHome's [grab] takes water too
            pr = pr | {"GRABBABLE"}
        words = {str(w).upper() for w in by_id[i].get("states", [])}
        if by_id[i]["class_name"] in ("desk", "window") and words & {"OPEN", "CLOSED"}:
            pr = pr | {"CAN_OPEN"}  # VirtualHome's [open] takes desks and windows too
        if "GRABBABLE" in pr and "BODY_PART" in pr:
            pr = pr - {"GRABBABLE"}
        props[i] = pr
    grab = {i for i in things if "GRABBABLE" in props[i]}
    body = {i for i in things if "BODY_PART" in props[i]}
    return _Graph(by_id, out, rooms, chars, things, index, props, grab, body)


def _placements(g: _Graph) -> tuple[list[int], list[int], dict[int, int], dict[int, list[int]]]:
    """(static parent, static relation, grabbable placement, grabbables' further placements):
    the first ``ON`` target, then the ``INSIDE`` targets that are not rooms, then the room."""
    n = len(g.index)
    static_parent = [-1] * n
    static_relation = [INSIDE] * n
    placement: dict[int, int] = {}
    also: dict[int, list[int]] = {}
    index, rooms = g.index, g.rooms
    for i in g.things:
        k = index[i]
        if i in g.body:  # the character's: no placement
            continue
        ons = [t for t in g.targets(i, "ON") if t in index and t not in rooms]
        ins = [t for t in g.targets(i, "INSIDE") if t in index and t not in rooms]
        room_of = [t for t in g.targets(i, "INSIDE") if t in rooms]
        hosts = [(t, ON) for t in ons if t not in g.grab | g.body]
        hosts += [(t, INSIDE) for t in ins if t not in g.grab | g.body]
        if i in g.grab:  # grabbables may also lie on or in grabbables (food on a plate)
            hosts += [(t, ON) for t in ons if t in g.grab and t != i]
            hosts += [(t, INSIDE) for t in ins if t in g.grab and t != i]
            good = [
                (t, r) for t, r in hosts if "SURFACES" in g.props[t] or "CONTAINERS" in g.props[t]
            ]
            pick = good or hosts
            if pick:
                placement[k] = index[pick[0][0]] * 2 + pick[0][1]
                also[k] = [index[t] * 2 + r for t, r in pick[1:]]
            else:
                placement[k] = index[room_of[0] if room_of else rooms[0]] * 2 + INSIDE
            continue
        for t, r in hosts:
            j, seen = index[t], {k}
            while j >= 0 and j not in seen:  # no cycles
                seen.add(j)
                j = static_parent[j]
            if j < 0:
                static_parent[k], static_relation[k] = index[t], r
                break
        else:
            static_parent[k] = index[room_of[0] if room_of else rooms[0]]
    node_of = {k: i for i, k in index.items()}
    for k in list(placement):  # grabbables on grabbables in a ring: the first to the floor
        j, seen = placement[k] >> 1, {k}
        while j in placement and j not in seen:
            seen.add(j)
            j = placement[j] >> 1
        if j in seen:
            room = [t for t in g.targets(node_of[k], "INSIDE") if t in rooms]
            placement[k] = index[room[0] if room else rooms[0]] * 2 + INSIDE
    return static_parent, static_relation, placement, also


def _objects(g: _Graph) -> tuple[int, list[bool], list[bool], list[SceneObject]]:
    """(start flags, which objects are clean or dirty, which plugged in or out, the objects)
    from the nodes."""
    flags = 0
    has_clean = [False] * len(g.index)
    has_plug = [False] * len(g.index)
    counts: dict[str, int] = {}
    for i in g.index:
        c = _name(g.by_id[i]["class_name"])
        counts[c] = counts.get(c, 0) + 1
    objects: list[SceneObject] = []
    for i, k in g.index.items():
        node = g.by_id[i]
        states = {str(s).upper() for s in node.get("states", [])}
        pr = g.props[i]
        if "CAN_OPEN" in pr and "OPEN" in states:
            flags |= flag_mask(k, model.OPEN_BIT)
        if "HAS_SWITCH" in pr and "ON" in states:
            flags |= flag_mask(k, model.ON_BIT)
        if states & {"CLEAN", "DIRTY"} and i not in g.rooms:
            has_clean[k] = True
            if "CLEAN" in states:
                flags |= flag_mask(k, model.CLEAN_BIT)
        if "CLOTHES" in pr and any(c in g.chars for c in g.out.get((i, "ON"), [])):
            flags |= flag_mask(k, model.WORN_BIT)  # clothes ON the character: worn
        if "HAS_PLUG" in pr and states & {"PLUGGED_IN", "PLUGGED_OUT"}:
            has_plug[k] = True
            if "PLUGGED_IN" in states:
                flags |= flag_mask(k, model.PLUG_BIT)
        facing = frozenset(g.index[t] for t in g.targets(i, "FACING"))
        c = _name(node["class_name"])
        objects.append(
            SceneObject(
                index=k,
                name=c if counts[c] == 1 else f"{c}_{i}",
                class_name=c,
                id=i,
                properties=pr,
                is_room=i in g.rooms,
                facing=facing,
            )
        )
    return flags, has_clean, has_plug, objects


@dataclass(frozen=True)
class Program:
    """A VirtualHome program file.

    :param title: its first line (``Drink``).
    :param description: its second line, in words.
    :param lines: the script lines (``[WALK] <dining_room> (1.201)``).
    """

    title: str
    description: str
    lines: tuple[str, ...]


def read_program(source: str | Path) -> Program:
    """Read a VirtualHome program (a path, or the text itself when it holds a newline).

    Example:
        >>> p = read_program("Drink\\nI drink.\\n\\n[WALK] <kitchen> (1.11)\\n")
        >>> p.title, p.lines
        ('Drink', ('[WALK] <kitchen> (1.11)',))
    """
    text = source if isinstance(source, str) and "\n" in source else Path(source).read_text()
    rows = text.splitlines()
    head = [r.strip() for r in rows if r.strip() and not r.strip().startswith("[")]
    lines = tuple(r.strip() for r in rows if r.strip().startswith("["))
    return Program(
        title=head[0] if head else "",
        description=head[1] if len(head) > 1 else "",
        lines=lines,
    )


def replay(env: Any, lines: Sequence[str]) -> tuple[int, str]:
    """Step ``env`` (a reset :class:`~.env.HouseholdEnv`) through script ``lines``.

    Lines are resolved as :meth:`~.env.HouseholdEnv.action_index` says (class names,
    VirtualHome ids; a verb the household does not know is a reason, not an error).

    :returns: (how many lines executed, the reason the next one did not: ``""`` when all
        did).

    Example:
        >>> from safe_llm_gym.envs.household import HouseholdEnv
        >>> env = HouseholdEnv(task="Salmon"); _ = env.reset()
        >>> replay(env, ["[walk] <salmon>", "[grab] <salmon>", "[eat] <tv>"])
        (2, "[eat] <tv> is not an action of this scene: ...")
    """
    for k, line in enumerate(lines):
        info = env.step(line)[4]
        if not info["executable"]:
            return k, str(info["reason"])
    return len(lines), ""
