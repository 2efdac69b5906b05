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
``OPEN``/``CLOSED`` (``CAN_OPEN``), ``ON``/``OFF`` (``HAS_SWITCH``) and ``CLEAN``/``DIRTY``
are kept. A seat faces its first ``LOOKABLE`` ``FACING`` target. Simplifications of our
model, each making a program fail here where it may run in VirtualHome: an object that is
``GRABBABLE`` and also ``SURFACES``/``CONTAINERS`` (chairs, trays, mats in VirtualHome's
scenes) is static here; ``water`` is not grabbable; Unity's object-to-object ``CLOSE`` edges
are kept (:attr:`Scene.proximity`: what a close object is next to is near, VirtualHome's
"loose" closeness, until one of the two is moved); doors and plugs are not modelled.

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

from safe_llm_gym.envs.household.scene import (
    _CLEAN_BIT,
    _ON_BIT,
    _OPEN_BIT,
    INSIDE,
    ON,
    PROPERTIES,
    Scene,
    SceneError,
    SceneObject,
)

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

    Raises:
        SceneError: the file is not JSON or holds no graph (the message names the file).
        FileNotFoundError: no such file.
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


def scene_from_graph(graph: Mapping[str, Any] | str | Path) -> Scene:
    """Compile a VirtualHome environment graph (mapping or JSON path) into a scene.

    See the module docstring for the mapping.

    Raises:
        SceneError: no room, no character, an edge to an unknown node, a bad node.
    """
    g = read_env_graph(graph)
    nodes = list(g["nodes"])
    by_id: dict[int, Mapping[str, Any]] = {}
    for k, n in enumerate(nodes):
        if not isinstance(n, Mapping) or "id" not in n or "class_name" not in n:
            raise SceneError(f"graph nodes[{k}]: expected a mapping with 'id' and 'class_name'")
        by_id[int(n["id"])] = n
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
    chars = sorted(i for i, n in by_id.items() if n["class_name"] == "character")
    rooms = sorted(i for i, n in by_id.items() if n.get("category") == "Rooms")
    if not rooms:
        raise SceneError("graph: no node of category 'Rooms'")
    if not chars:
        raise SceneError("graph: no 'character' node (it gives the start room)")
    things = sorted(i for i in by_id if i not in rooms and i not in chars)
    order = rooms + things
    index = {i: k for k, i in enumerate(order)}
    counts: dict[str, int] = {}
    for i in order:
        c = _name(by_id[i]["class_name"])
        counts[c] = counts.get(c, 0) + 1
    props: dict[int, frozenset[str]] = {}
    for i in order:
        pr = frozenset(str(p).upper() for p in by_id[i].get("properties", [])) & PROPERTIES
        if "GRABBABLE" in pr and pr & {"SURFACES", "CONTAINERS", "BODY_PART"}:
            pr = pr - {"GRABBABLE"}
        props[i] = pr
    grab = {i for i in things if "GRABBABLE" in props[i]}
    n = len(order)
    static_parent = [-1] * n
    static_relation = [INSIDE] * n
    placement: dict[int, int] = {}
    also: dict[int, list[int]] = {}
    body = {i for i in things if "BODY_PART" in props[i]}
    for i in things:
        k = index[i]
        if i in body:  # the character's: no placement
            continue
        ons = [t for t in out.get((i, "ON"), []) if t in index and t not in rooms]
        ins = [t for t in out.get((i, "INSIDE"), []) if t in index and t not in rooms]
        room_of = [t for t in out.get((i, "INSIDE"), []) if t in rooms]
        hosts = [(t, ON) for t in ons if t not in grab | body]
        hosts += [(t, INSIDE) for t in ins if t not in grab | body]
        if i in grab:
            good = [(t, r) for t, r in hosts if "SURFACES" in props[t] or "CONTAINERS" in props[t]]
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
    start = index[next((t for t in out.get((chars[0], "INSIDE"), []) if t in rooms), rooms[0])]
    flags = 0
    has_clean = [False] * n
    objects: list[SceneObject] = []
    for i in order:
        k, node = index[i], by_id[i]
        states = {str(s).upper() for s in node.get("states", [])}
        pr = props[i]
        if "CAN_OPEN" in pr and "OPEN" in states:
            flags |= 1 << (3 * k + _OPEN_BIT)
        if "HAS_SWITCH" in pr and "ON" in states:
            flags |= 1 << (3 * k + _ON_BIT)
        if states & {"CLEAN", "DIRTY"} and i not in rooms:
            has_clean[k] = True
            if "CLEAN" in states:
                flags |= 1 << (3 * k + _CLEAN_BIT)
        facing = -1
        if "SITTABLE" in pr:
            looks = sorted(t for t in out.get((i, "FACING"), []) if "LOOKABLE" in props.get(t, ()))
            facing = index[looks[0]] if looks else -1
        c = _name(node["class_name"])
        objects.append(
            SceneObject(
                index=k,
                name=c if counts[c] == 1 else f"{c}_{i}",
                class_name=c,
                id=i,
                properties=pr,
                is_room=i in rooms,
                facing=facing,
            )
        )
    initial = [placement[index[i]] for i in order if i in grab]
    also_placed = [also.get(index[i], []) for i in order if i in grab]
    statics = {i for i in things if i not in grab and i not in body}
    proximity: list[list[int]] = [[] for _ in range(n)]
    for i in statics | grab:
        for t in out.get((i, "CLOSE"), []):
            if (t in statics or t in grab) and t != i:
                proximity[index[i]].append(index[t])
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
    )


@dataclass(frozen=True)
class Program:
    """A VirtualHome program file.

    Parameters:
        title: its first line (``Drink``).
        description: its second line, in words.
        lines: the script lines (``[WALK] <dining_room> (1.201)``).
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

    Returns:
        (how many lines executed, the reason the next one did not: ``""`` when all did).
        Lines are resolved as :meth:`~.env.HouseholdEnv.action_index` says (class names,
        VirtualHome ids; a verb the household does not know is a reason, not an error).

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
