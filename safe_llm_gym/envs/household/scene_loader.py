"""The scene loader: the ``scene:`` mapping of a world file, checked, as a scene's parts.

Contents:

* :class:`SceneParts` -- what :class:`~.scene.Scene` is built from (its constructor's
  arguments, in order).
* :func:`parse_scene` -- the ``scene:`` mapping (schema in :meth:`.scene.Scene.from_dict`)
  checked and compiled into :class:`SceneParts`; every mistake is a
  :class:`~.model.SceneError` naming the entry and the fix.
* :func:`check_requires` -- every ``requires`` AP of a built scene is one of its state APs.
* :func:`override_flags` -- a task's ``init`` overrides (``{stove: [ON]}``) applied to the
  flags of a start state.

:meth:`.scene.Scene.from_dict` is the public entry point; this module holds its checks so
that the scene module keeps to the model.

Example:
    >>> parts = parse_scene({"rooms": ["kitchen"], "objects": [
    ...     {"name": "fridge", "room": "kitchen", "properties": ["CAN_OPEN", "CONTAINERS"]},
    ...     {"name": "apple", "inside": "fridge", "properties": ["GRABBABLE"]}]})
    >>> [o.name for o in parts.objects], parts.static_parent, parts.initial_parents
    (['kitchen', 'fridge', 'apple'], [-1, 0, -1], [3])
    >>> try:
    ...     parse_scene({"rooms": ["kitchen"], "objects": [{"name": "Fridge", "room": "kitchen"}]})
    ... except ValueError as err:
    ...     print(err)
    scene name 'Fridge': names are lower case letters, digits and '_'
"""

from __future__ import annotations

import difflib
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any, NamedTuple

from safe_llm_gym.envs.household import model
from safe_llm_gym.envs.household.model import (
    INSIDE,
    ON,
    PROPERTIES,
    STATE_WORDS,
    WORD_BITS,
    SceneObject,
    flag_mask,
    scene_error,
    state_word,
)

if TYPE_CHECKING:
    from safe_llm_gym.envs.household.scene import Scene

__all__ = ["SceneParts", "check_requires", "override_flags", "parse_scene"]

_PLACES = ("room", "on", "inside")


class SceneParts(NamedTuple):
    """The arguments of :class:`~.scene.Scene` (in its constructor's order) for one scene.

    :param objects: every room and object, rooms first.
    :param static_parent: the parent of every static object (-1: rooms, grabbables, body).
    :param initial_parents: the start placement code of each grabbable.
    :param initial_flags: the start flags (open, on, clean bits).
    :param start_room: the index of the room the character starts in.
    :param has_clean: per object, whether it is clean or dirty at all.
    :param static_relation: how each static object stands on its parent (``ON``/``INSIDE``).
    """

    objects: list[SceneObject]
    static_parent: list[int]
    initial_parents: list[int]
    initial_flags: int
    start_room: int
    has_clean: list[bool]
    static_relation: list[int]


def parse_scene(data: Mapping[str, Any]) -> SceneParts:
    """Check and compile a scene mapping (schema in :meth:`.scene.Scene.from_dict`).

    :param data: the ``scene:`` mapping of a world file.
    :returns: the scene's parts; ``Scene(*parts)`` builds it (then :func:`check_requires`).
    :raises SceneError: a missing or unknown name, a bad property or state, a grabbable
        placed on something that is not a surface/container, duplicate names.
    """
    rooms, names, specs = _read_specs(data)
    index = _index_names(names)
    props = [_properties(nm, spec) for nm, spec in zip(names, specs, strict=True)]
    ids = _ids(names, specs)
    static_parent, static_relation, placement = _placements(
        names, specs, props, index, len(rooms)
    )
    _check_cycles(names, static_parent)
    start_room = _ref(index, "'start'", data.get("start", rooms[0]))
    flags, has_clean = _flags(names, specs, props)
    objects = [
        _object(i, names, specs[i], props[i], ids[i], index) for i in range(len(names))
    ]
    grabbables = [o.index for o in objects if o.has("GRABBABLE")]
    initial_parents = [placement[g] for g in grabbables]
    return SceneParts(
        objects, static_parent, initial_parents, flags, start_room, has_clean, static_relation
    )


def _read_specs(data: Any) -> tuple[list[Any], list[str], list[Mapping[str, Any]]]:
    """The rooms, then every name and spec (rooms first, as ``{"_room": True}``)."""
    if not isinstance(data, Mapping):
        raise scene_error("", f"expected a mapping with 'rooms' and 'objects', got {data!r}")
    rooms = data.get("rooms")
    if not isinstance(rooms, list) or not rooms:
        raise scene_error("'rooms'", "expected a non-empty list of room names")
    raw = data.get("objects")
    if not isinstance(raw, list):
        raise scene_error("'objects'", "expected a list of objects")
    names: list[str] = [str(r) for r in rooms]
    specs: list[Mapping[str, Any]] = [{"name": str(r), "_room": True} for r in rooms]
    for k, spec in enumerate(raw):
        if not isinstance(spec, Mapping) or "name" not in spec:
            raise scene_error(f"objects[{k}]", f"expected a mapping with a 'name', got {spec!r}")
        # YAML 1.1 reads the key `on` as True: take it back
        spec = {("on" if key is True else key): v for key, v in spec.items()}
        if isinstance(spec.get("states"), list):
            spec["states"] = [state_word(x) for x in spec["states"]]
        names.append(str(spec["name"]))
        specs.append(spec)
    return rooms, names, specs


def _index_names(names: Sequence[str]) -> dict[str, int]:
    """Name -> index, every name checked (lower case letters, digits, '_'; unique)."""
    index: dict[str, int] = {}
    for i, nm in enumerate(names):
        if not nm or not all(c.isalnum() or c == "_" for c in nm) or nm.lower() != nm:
            raise scene_error(f"name {nm!r}", "names are lower case letters, digits and '_'")
        if nm in index:
            raise scene_error(f"name {nm!r}", "is used twice; names must be unique")
        index[nm] = i
    return index


def _ref(index: Mapping[str, int], where: str, nm: Any) -> int:
    """The index of the object or room ``nm`` (a :class:`SceneError` with the closest names)."""
    if not isinstance(nm, str):
        raise scene_error(where, f"expected the name of an object or room, got {nm!r}")
    if nm not in index:
        close = difflib.get_close_matches(str(nm), list(index), n=3)
        hint = f" (closest: {', '.join(close)})" if close else ""
        raise scene_error(where, f"unknown object or room {nm!r}{hint}")
    return index[nm]


def _word_list(where: str, key: str, spec: Mapping[str, Any]) -> list[Any]:
    """``spec[key]`` (default: empty), which must be a list (of properties, of states)."""
    words = spec.get(key, [])
    if not isinstance(words, list):
        raise scene_error(where, f"'{key}' is a list, e.g. [{words}], got {words!r}")
    return words


def _properties(name: str, spec: Mapping[str, Any]) -> frozenset[str]:
    pr = frozenset(str(x) for x in _word_list(f"object {name!r}", "properties", spec))
    bad = pr - PROPERTIES
    if bad:
        raise scene_error(
            f"object {name!r}",
            f"unknown properties {sorted(bad)}; expected some of {sorted(PROPERTIES)}",
        )
    if "GRABBABLE" in pr and "BODY_PART" in pr:
        raise scene_error(f"object {name!r}", "a GRABBABLE object cannot also be a BODY_PART")
    return pr


def _ids(names: Sequence[str], specs: Sequence[Mapping[str, Any]]) -> list[int]:
    """Each object's id (default: its position + 1), checked unique."""
    ids: list[int] = []
    used: set[int] = set()
    for i, spec in enumerate(specs):
        oid = spec.get("id", i + 1)
        if not isinstance(oid, int) or oid in used:
            raise scene_error(f"object {names[i]!r}", f"id {oid!r} must be a unique integer")
        used.add(oid)
        ids.append(oid)
    return ids


def _placements(
    names: Sequence[str],
    specs: Sequence[Mapping[str, Any]],
    props: Sequence[frozenset[str]],
    index: Mapping[str, int],
    n_rooms: int,
) -> tuple[list[int], list[int], dict[int, int]]:
    """(static parent, static relation, grabbable placement codes) from room/on/inside."""
    n = len(names)
    static_parent = [-1] * n
    static_relation = [INSIDE] * n
    placement: dict[int, int] = {}
    for i, spec in enumerate(specs):
        if spec.get("_room"):
            continue
        where = f"object {names[i]!r}"
        keys = [k for k in _PLACES if k in spec]
        if "BODY_PART" in props[i]:
            if keys:
                raise scene_error(where, "a BODY_PART belongs to the character: no room/on/inside")
            continue
        if len(keys) != 1:
            raise scene_error(where, "needs exactly one of 'room', 'on', 'inside'")
        key = keys[0]
        p = _ref(index, where, spec[key])
        if key == "room" and p >= n_rooms:
            raise scene_error(where, f"'room: {spec[key]}' is not a room")
        if key != "room" and p < n_rooms:
            raise scene_error(where, f"'{key}: {spec[key]}' is a room: write 'room: {spec[key]}'")
        if "GRABBABLE" in props[i]:
            _check_host(where, key, names[p], props[p])
            placement[i] = p * 2 + (ON if key == "on" else INSIDE)
        else:
            if "GRABBABLE" in props[p]:
                raise scene_error(
                    where, f"{key} {names[p]!r}, which is GRABBABLE: only grabbables lie on it"
                )
            static_parent[i] = p
            static_relation[i] = ON if key == "on" else INSIDE
    for i in placement:  # a plate on a tray on that plate
        j, seen = placement[i] >> 1, {i}
        while j in placement and j not in seen:
            seen.add(j)
            j = placement[j] >> 1
        if j in seen:
            raise scene_error(f"object {names[i]!r}", "lies on or in itself (through others)")
    return static_parent, static_relation, placement


def _check_host(where: str, key: str, host: str, host_props: frozenset[str]) -> None:
    """A grabbable lies ``on`` a surface or ``inside`` a container (which may itself be
    grabbable: food on a plate)."""
    if key == "room":
        raise scene_error(where, "a GRABBABLE object lies 'on' a surface or 'inside' a container")
    need = "SURFACES" if key == "on" else "CONTAINERS"
    if need not in host_props:
        raise scene_error(where, f"{key} {host!r}, which is not {need}")


def _check_cycles(names: Sequence[str], static_parent: Sequence[int]) -> None:
    for i in range(len(names)):
        seen = set()
        j = i
        while j >= 0:
            if j in seen:
                raise scene_error(f"object {names[i]!r}", "static placement forms a cycle")
            seen.add(j)
            j = static_parent[j]


def _flags(
    names: Sequence[str], specs: Sequence[Mapping[str, Any]], props: Sequence[frozenset[str]]
) -> tuple[int, list[bool]]:
    """The start flags from the ``states`` words, and which objects are clean or dirty."""
    flags = 0
    has_clean = [False] * len(names)
    for i, spec in enumerate(specs):
        states = [str(s) for s in _word_list(f"object {names[i]!r}", "states", spec)]
        bad_s = set(states) - STATE_WORDS
        if bad_s:
            raise scene_error(f"object {names[i]!r}", f"unknown states {sorted(bad_s)}")
        if ("OPEN" in states or "CLOSED" in states) and "CAN_OPEN" not in props[i]:
            raise scene_error(f"object {names[i]!r}", "OPEN/CLOSED needs property CAN_OPEN")
        if ("ON" in states or "OFF" in states) and "HAS_SWITCH" not in props[i]:
            raise scene_error(f"object {names[i]!r}", "ON/OFF needs property HAS_SWITCH")
        if "OPEN" in states:
            flags |= flag_mask(i, model.OPEN_BIT)
        if "ON" in states:
            flags |= flag_mask(i, model.ON_BIT)
        if "CLEAN" in states or "DIRTY" in states:
            has_clean[i] = True
            if "CLEAN" in states:
                flags |= flag_mask(i, model.CLEAN_BIT)
    return flags, has_clean


def _object(
    i: int,
    names: Sequence[str],
    spec: Mapping[str, Any],
    props: frozenset[str],
    oid: int,
    index: Mapping[str, int],
) -> SceneObject:
    """Object ``i`` with its ``facing`` (seats only) and ``requires`` entries."""
    facing: frozenset[int] = frozenset()
    if "facing" in spec:
        if "SITTABLE" not in props:
            raise scene_error(f"object {names[i]!r}", "'facing' is only for SITTABLE objects")
        facing = frozenset({_ref(index, f"object {names[i]!r} facing", spec["facing"])})
    req_raw = spec.get("requires", {}) or {}
    if not isinstance(req_raw, Mapping):
        raise scene_error(f"object {names[i]!r}", "'requires' maps a verb to a list of APs")
    for verb, items in req_raw.items():
        if not isinstance(items, list):
            raise scene_error(
                f"object {names[i]!r} requires.{verb}",
                f"expected a list of state APs, e.g. [{items}], got {items!r}",
            )
    req = {
        str(verb): tuple(tuple(alt.strip() for alt in str(item).split("|")) for item in items)
        for verb, items in req_raw.items()
    }
    return SceneObject(
        index=i,
        name=names[i],
        class_name=str(spec.get("class", names[i])),
        id=oid,
        properties=props,
        is_room=bool(spec.get("_room", False)),
        facing=facing,
        requires=req or None,
    )


def check_requires(scene: Scene) -> None:
    """Every AP a ``requires`` entry names is a state AP of ``scene``.

    :raises SceneError: an unknown AP (with the closest state APs).
    """
    for o in scene.objects:
        for verb, alts in (o.requires or {}).items():
            for alt in alts:
                for ap in alt:
                    if ap not in scene.state_index:
                        raise scene_error(
                            f"object {o.name!r} requires.{verb}",
                            f"unknown state AP {ap!r}{scene.suggest(ap)}",
                        )


def override_flags(
    scene: Scene, flags: int, overrides: Mapping[str, Sequence[str]] | None
) -> int:
    """``flags`` with a task's ``init`` overrides (object name -> state words) applied.

    :raises SceneError: an unknown object or a state it cannot take.
    """
    for name, states in (overrides or {}).items():
        if name not in scene.by_name:
            raise scene_error(
                f"init {name!r}", f"unknown object{scene.suggest(name, list(scene.by_name))}"
            )
        o = scene.by_name[name]
        for s in map(state_word, states):
            bit = WORD_BITS.get(str(s))
            if bit is None:
                raise scene_error(
                    f"init {name!r}", f"unknown state {s!r}; expected {sorted(STATE_WORDS)}"
                )
            b, prop, val = bit
            if (prop and not o.has(prop)) or (not prop and not scene.has_clean[o.index]):
                raise scene_error(f"init {name!r}", f"{name} cannot be {s}")
            mask = flag_mask(o.index, b)
            flags = flags | mask if val else flags & ~mask
    return flags
