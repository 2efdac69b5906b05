"""Bridge to VirtualHome's own symbolic executor (``evolving_graph``), used as a test oracle.

Contents:

* :func:`export_graph` -- a household :data:`~.scene.State` as a VirtualHome environment
  graph (``{"nodes": [...], "edges": [...]}``: nodes with ``id``, ``class_name``,
  ``category``, ``properties``, ``states``; edges ``INSIDE``, ``ON``, ``CLOSE``, ``FACING``,
  ``HOLDS_RH``/``HOLDS_LH``).
* :func:`script_line` -- a grounded action as a VirtualHome script line with ids
  (``[putin] <salmon> (20) <microwave> (9)``).
* :class:`EvolvingGraph` -- VirtualHome's ``ScriptExecutor`` on one exported graph, stepped
  one script line at a time; :meth:`EvolvingGraph.facts` reads our state APs off its graph.
* :func:`compare` -- runs one action sequence in both executors and lists every step where
  they disagree (executability, or a state AP), each tagged with the deliberate difference
  of :data:`DELIBERATE` that explains it, or ``""`` (an undocumented disagreement: a bug).
* :class:`VirtualHomeMissing` -- the optional extra is not installed: the same class as
  :class:`~safe_llm_gym.catalog.eai.EAIMissing` (an ``ImportError`` and an
  :class:`~safe_llm_gym.errors.InputError`), with the same install hint.
* :func:`random_scene`, :func:`random_actions` -- the random material :func:`compare` is
  run on (defined in :mod:`.random_scenes`, exported here).

``evolving_graph`` comes from the PyPI package ``eai-eval`` (MIT; module
``virtualhome_eval.simulation.evolving_graph``), the optional extra
``pip install "safe-llm-gym[virtualhome]"``; this module imports it only when an oracle is
built, so the library never needs it.

Example:
    >>> from safe_llm_gym.envs.household import load_world
    >>> scene = load_world().scene
    >>> graph = export_graph(scene, scene.initial_state())
    >>> len(graph["nodes"]) == len(scene.objects) + 1     # every object and the character
    True
    >>> sal = scene.by_name["salmon"].index
    >>> script_line(scene, "grab", (sal,))
    '[grab] <salmon> (17)'
"""

from __future__ import annotations

import importlib
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from safe_llm_gym.catalog.eai import INSTALL_HINT, EAIMissing, eai_root
from safe_llm_gym.envs.household.executor import carries, transition, unmet_requirement
from safe_llm_gym.envs.household.model import (
    CLEAN_BIT,
    HELD,
    INSIDE,
    ON,
    ON_BIT,
    OPEN_BIT,
    PLUG_BIT,
    WORN_BIT,
    held_origin,
    is_lying,
    lying_on,
)
from safe_llm_gym.envs.household.random_scenes import random_actions, random_scene
from safe_llm_gym.envs.household.scene import Scene, State

__all__ = [
    "DELIBERATE",
    "Disagreement",
    "EvolvingGraph",
    "VirtualHomeMissing",
    "compare",
    "dataset_dir",
    "export_graph",
    "program_pairs",
    "random_actions",
    "random_scene",
    "script_line",
    "vh_line",
]

_EG = "virtualhome_eval.simulation.evolving_graph"


#: ``eai-eval`` is not installed: one error for the oracle and the EAI tasks alike
VirtualHomeMissing = EAIMissing


def _import(sub: str) -> Any:
    try:
        return importlib.import_module(f"{_EG}.{sub}")
    except ImportError as err:
        raise VirtualHomeMissing(
            f"VirtualHome's evolving_graph is not installed ({err}): {INSTALL_HINT}"
        ) from None


def dataset_dir() -> Path:
    """The folder of the 518 VirtualHome programs eai-eval ships
    (``programs_processed_precond_nograb_morepreconds``: ``executable_programs/**.txt`` and
    their ``init_and_final_graphs/**.json``).

    :raises VirtualHomeMissing: ``eai-eval`` is not installed.
    """
    _import("utils")
    return eai_root() / "dataset" / "programs_processed_precond_nograb_morepreconds"


def program_pairs() -> list[tuple[Path, Path]]:
    """``(program .txt, its graphs .json)`` for every program of :func:`dataset_dir`."""
    root = dataset_dir()
    out = []
    for txt in sorted((root / "executable_programs").rglob("*.txt")):
        rel = txt.relative_to(root / "executable_programs").with_suffix(".json")
        out.append((txt, root / "init_and_final_graphs" / rel))
    return out


def vh_line(line: str) -> str:
    """A program line as VirtualHome's own parser takes it: ``(1.201)`` becomes ``(201)``.

    Example:
        >>> vh_line("[PUTBACK] <glass> (1.1000) <cupboard> (1.229)")
        '[PUTBACK] <glass> (1000) <cupboard> (229)'
    """
    return re.sub(r"\(\s*\d+\.(\d+)\s*\)", r"(\1)", line)


def char_id(scene: Scene) -> int:
    """The id the character gets in exported graphs (:attr:`Scene.character_id`: a graph
    scene's character keeps its id; else one above the largest object id)."""
    return scene.character_id


#: (state word if the flag is set, if clear, the property the object needs or "" for clean)
_WORD_PAIRS = (
    ("OPEN", "CLOSED", "CAN_OPEN", OPEN_BIT),
    ("ON", "OFF", "HAS_SWITCH", ON_BIT),
    ("CLEAN", "DIRTY", "", CLEAN_BIT),
    ("PLUGGED_IN", "PLUGGED_OUT", "", PLUG_BIT),
)


def _states(scene: Scene, state: State, i: int) -> list[str]:
    """Object ``i``'s VirtualHome state words in ``state`` (``OPEN``/``CLOSED``, ...)."""
    o = scene.objects[i]
    out = []
    for yes, no, prop, bit in _WORD_PAIRS:
        kept = scene.has_plug[i] if bit == PLUG_BIT else scene.has_clean[i]
        if o.has(prop) if prop else kept:
            out.append(yes if scene.flag(state, i, bit) else no)
    return out


def export_graph(scene: Scene, state: State) -> dict[str, list[dict[str, Any]]]:
    """``state`` of ``scene`` as a VirtualHome environment graph.

    Rooms get category ``Rooms``, the character (class ``character``, id
    :func:`char_id`) ``Characters``. Every object is ``INSIDE`` its room (held objects:
    the character's room), and ``ON``/``INSIDE`` what it stands on or in, which is ``CLOSE``
    to it (one way, parent to child: VirtualHome's "loose" closeness then makes what stands
    on or in something close near, as ours does). The character is ``CLOSE`` to the objects
    it is close to, to what it holds and to its body parts (both ways), ``FACING`` what it
    faces, ``ON`` its seat (state ``SITTING``); objects face what :meth:`.Scene.faced_by`
    says (a YAML seat its ``facing``, a graph node its ``FACING`` targets that no [walk]
    deleted). Graph scenes' furniture is ``CLOSE`` to what it is next to, in the graph's
    order, and the character's edges come first: the order of an object's ``CLOSE`` targets
    is the order :meth:`Scene.grab_neighbour` reads VirtualHome's set in.
    """
    cid = char_id(scene)
    nodes: list[dict[str, Any]] = [
        {
            "id": o.id,
            "class_name": o.class_name,
            "category": "Rooms" if o.is_room else "Objects",
            "properties": sorted(o.properties),
            "states": _states(scene, state, o.index),
        }
        for o in scene.objects
    ]
    nodes.append(
        {
            "id": cid,
            "class_name": "character",
            "category": "Characters",
            "properties": [],
            "states": ["SITTING"] if state[3] >= 0 else ["LYING"] if is_lying(state[3]) else [],
        }
    )
    # the character's edges first: an object's CLOSE targets then start with the character,
    # as in VirtualHome's own set after a [walk] to it (Scene.grab_neighbour)
    edges = _character_edges(scene, state, cid) + _object_edges(scene, state)
    edges += [
        (scene.objects[g].id, "ON", cid)
        for g in scene.grabbables
        if scene.flag(state, g, WORN_BIT)  # clothes one wears are ON the character
    ]
    return {
        "nodes": nodes,
        "edges": [{"from_id": a, "relation_type": r, "to_id": b} for a, r, b in edges],
    }


def _object_edges(scene: Scene, state: State) -> list[tuple[int, str, int]]:
    """Where every object stands (``INSIDE`` its room, ``ON``/``INSIDE`` its parent, which is
    ``CLOSE`` to it), what objects face, and graph scenes' furniture next to furniture."""
    objs = scene.objects
    parents = state[6]
    ids = [o.id for o in objs]
    edges: list[tuple[int, str, int]] = []
    for o in objs:
        i = o.index
        edges += [(ids[i], "FACING", ids[t]) for t in sorted(scene.faced_by(state, i))]
        if o.is_room or i in scene.body_parts:
            continue
        slot = scene.grab_slot.get(i)
        if slot is None:
            p = scene.static_parent[i]
            edges.append((ids[i], "INSIDE", ids[scene.static_room[i]]))
            if p >= 0 and not objs[p].is_room:
                rel = "ON" if scene.static_relation[i] == ON else "INSIDE"
                edges += [(ids[i], rel, ids[p]), (ids[p], "CLOSE", ids[i])]
            for c in scene.static_hosts[i]:  # graph scenes: a bed also ON a mat
                h = c >> 1
                slot_h = scene.grab_slot.get(h)
                if slot_h is None or scene.unmoved(state, slot_h):
                    edges.append((ids[i], "ON" if c & 1 == ON else "INSIDE", ids[h]))
            continue
        code = parents[slot]
        if code < 0:
            edges.append((ids[i], "INSIDE", ids[state[0]]))
            continue
        p, rel_code = code >> 1, code & 1
        if objs[p].is_room:
            edges.append((ids[i], "INSIDE", ids[p]))
            continue
        edges.append((ids[i], "INSIDE", ids[scene.room_of(state, p)]))
        edges.append((ids[i], "ON" if rel_code == ON else "INSIDE", ids[p]))
        if scene.host_close(state, slot, code):  # (inside what one carries: [walk] drops
            edges.append((ids[p], "CLOSE", ids[i]))  # it, the INSIDE edge too: "carried_contents")
        if scene.host_next_to(state, slot):
            edges.append((ids[i], "CLOSE", ids[p]))  # put there: close both ways, as a put
        if scene.unmoved(state, slot):
            for c in scene.also_placed[slot]:
                edges.append((ids[i], "ON" if c & 1 == ON else "INSIDE", ids[c >> 1]))
    for slot, dest in state[8]:  # a liquid poured into a recipient, its bottle in the hand
        edges.append((ids[scene.grabbables[slot]], "INSIDE", ids[dest]))
    moved = {g for slot, g in enumerate(scene.grabbables) if not scene.unmoved(state, slot)}
    for i, next_to in enumerate(scene.next_to_order):  # graph scenes: furniture next to
        if i not in moved:  # furniture, in the graph's order
            edges += [(ids[i], "CLOSE", ids[t]) for t in next_to if t not in moved]
    return edges


def _character_edges(scene: Scene, state: State, cid: int) -> list[tuple[int, str, int]]:
    """The character's edges: its room, what it is close to (both ways), faces, sits on and
    holds."""
    ids = [o.id for o in scene.objects]
    room, close, facing, sit_on, rh, lh = state[:6]
    edges = [(cid, "INSIDE", ids[room])]
    # body parts: close after a [walk] to an object, not after one to a room (VirtualHome's)
    body = scene.body_parts if close else frozenset()
    near = set(close) | set(body) | {h for h in (rh, lh) if h >= 0}
    for c in sorted(near):
        edges += [(cid, "CLOSE", ids[c]), (ids[c], "CLOSE", cid)]
    edges += [(cid, "FACING", ids[f]) for f in sorted(facing)]
    if sit_on >= 0 and not scene.objects[sit_on].is_room:
        edges.append((cid, "ON", ids[sit_on]))
    elif is_lying(sit_on):
        edges.append((cid, "ON", ids[lying_on(sit_on)]))
    if rh >= 0:
        edges.append((cid, "HOLDS_RH", ids[rh]))
    if lh >= 0:
        edges.append((cid, "HOLDS_LH", ids[lh]))
    return edges


def script_line(scene: Scene, verb: str, args: Sequence[int]) -> str:
    """``[verb] <class> (id) ...``: a grounded action as VirtualHome reads it (by id)."""
    objs = scene.objects
    return " ".join([f"[{verb}]"] + [f"<{objs[a].class_name}> ({objs[a].id})" for a in args])


class EvolvingGraph:
    """VirtualHome's ``ScriptExecutor`` on an exported household state.

    :param scene: the household scene whose states are exported.
    :param state: the state to start from (default: the scene's initial state).
    :raises VirtualHomeMissing: ``eai-eval`` is not installed.
    """

    def __init__(self, scene: Scene, state: State | None = None) -> None:
        self._env = _import("environment")
        self._exe = _import("execution")
        self._scripts = _import("scripts")
        self._utils = _import("utils")
        self.scene = scene
        self._name_eq = self._utils.load_name_equivalence()
        self._cid = char_id(scene)
        self._index = {o.id: o.index for o in scene.objects}
        self.load(scene.initial_state() if state is None else state)

    def load(self, state: State) -> None:
        """Replace VirtualHome's state by the export of ``state``."""
        self._cid = char_id(self.scene)
        self._load_graph(export_graph(self.scene, state), state)

    def load_graph(self, graph: Mapping[str, Any]) -> None:
        """Replace VirtualHome's state by ``graph`` itself (a VirtualHome environment graph
        whose scene this is, e.g. the initial graph :func:`~.graph.scene_from_graph` read)."""
        chars = sorted(int(n["id"]) for n in graph["nodes"] if n["class_name"] == "character")
        self._cid = chars[0]
        self._load_graph(graph, None)

    def _load_graph(self, data: Mapping[str, Any], state: State | None) -> None:
        env = self._env
        graph = env.EnvironmentGraph(data)
        self._executor = self._exe.ScriptExecutor(graph, self._name_eq)
        self.state = env.EnvironmentState(graph, self._name_eq, instance_selection=True)
        # what VirtualHome remembers of a grab (it refuses to grab a held object twice)
        if state is None:
            return
        grab = self._scripts.Action.GRAB
        char = self.state.get_node(self._cid)
        objs = self.scene.objects
        for h in (state[4], state[5]):
            if h >= 0:
                origin = held_origin(state[6][self.scene.grab_slot[h]])
                memo = (char, env.Relation.CLOSE)  # grabbed from the floor: close to oneself
                if origin >= 0:
                    rel = env.Relation.INSIDE if origin & 1 == INSIDE else env.Relation.ON
                    memo = (self.state.get_node(objs[origin >> 1].id), rel)
                self.state.executor_data[(grab, objs[h].id)] = memo
        for g in self.scene.grabbables:  # clothes one wears: [puton] keeps the memory
            if self.scene.flag(state, g, WORN_BIT):
                self.state.executor_data[(grab, objs[g].id)] = (char, env.Relation.CLOSE)

    def parse(self, line: str) -> Any:
        """A script line as VirtualHome's parser reads it (a one-line ``Script``)."""
        return self._scripts.read_script_from_list_string([line])

    def step_script(self, script: Any) -> bool:
        """Execute a parsed one-line script (:meth:`parse`); whether it was executable."""
        ok, nxt = self._executor.execute_one_step(script, self.state)
        if ok:
            self.state = nxt
        return bool(ok)

    def step(self, verb: str, args: Sequence[int]) -> bool:
        """Execute one action; whether VirtualHome found it executable (else unchanged)."""
        return self.step_script(self.parse(script_line(self.scene, verb, args)))

    def remembers_grab(self, i: int) -> bool:
        """Whether VirtualHome remembers object ``i`` as grabbed (its ``executor_data``)."""
        key = (self._scripts.Action.GRAB, self.scene.objects[i].id)
        return self.state.executor_data.get(key, (None, None))[0] is not None

    def room_of(self, i: int, state: Any = None) -> int:
        """The room (our index) VirtualHome places object ``i`` in (-1: none), in its
        current state or in ``state`` (one of its earlier states)."""
        st = self.state if state is None else state
        room = self._exe._get_room_node(st, st.get_node(self.scene.objects[i].id))
        return -1 if room is None else self._index.get(room.id, -1)

    def lost_contents(self, state: State) -> frozenset[int]:
        """The grabbables (our indices) ``state`` has inside a grabbable that VirtualHome's
        graph has not inside it (its [walk] deleted the edge: ``carried_contents``)."""
        scene, st, rel = self.scene, self.state, self._env.Relation.INSIDE
        out = []
        for slot, code in enumerate(state[6]):
            if code >= 0 and code & 1 == INSIDE and code >> 1 in scene.grab_slot:
                node = st.get_node(scene.objects[scene.grabbables[slot]].id)
                host = scene.objects[code >> 1].id
                if host not in {n.id for n in st.get_nodes_from(node, rel)}:
                    out.append(scene.grabbables[slot])
        return frozenset(out)

    def faces(self) -> frozenset[int]:
        """What the character faces (our object indices) in VirtualHome's graph."""
        char = self.state.get_node(self._cid)
        faced = self.state.get_nodes_from(char, self._env.Relation.FACING)
        return frozenset(self._index[n.id] for n in faced if n.id in self._index)

    def seats(self) -> frozenset[int]:
        """The seats (our object indices) the character is ``ON`` in VirtualHome's graph."""
        char = self.state.get_node(self._cid)
        on = self.state.get_nodes_from(char, self._env.Relation.ON)
        return frozenset(self._index[n.id] for n in on if n.id in self._index)

    def facts(self) -> frozenset[str]:
        """Our state APs read off VirtualHome's current graph (the same vocabulary as
        :meth:`Scene.facts`): the character's room, seat, pose and what it faces (scenes
        with VirtualHome's verbs), hands, what is near (VirtualHome's own closeness test),
        open/on/clean states, and where each grabbable is."""
        env, exe, scene, st = self._env, self._exe, self.scene, self.state
        rel = env.Relation
        objs = scene.objects
        char = st.get_node(self._cid)
        out: list[str] = []
        for n in st.get_nodes_from(char, rel.INSIDE):
            i = self._index.get(n.id)
            if i is not None and objs[i].is_room:
                out.append(scene.room_ap[i])
        sitting = env.State.SITTING in char.states
        if sitting:
            out.append("sitting")
            for n in st.get_nodes_from(char, rel.ON):
                i = self._index.get(n.id)
                if i is not None and i in scene.sit_ap:
                    out.append(scene.sit_ap[i])
        if scene.vh_aps:  # lying (on what it is ON) and what it FACES
            if env.State.LYING in char.states:
                out.append("lying")
                for n in st.get_nodes_from(char, rel.ON):
                    i = self._index.get(n.id)
                    if i is not None and i in scene.lie_ap:
                        out.append(scene.lie_ap[i])
            for n in st.get_nodes_from(char, rel.FACING):
                i = self._index.get(n.id)
                if i is not None and i in scene.facing_ap:
                    out.append(scene.facing_ap[i])
            for g, ap in scene.wear_ap.items():  # clothes put on: ON the character
                on = st.get_nodes_from(st.get_node(objs[g].id), rel.ON)
                if any(n.id == self._cid for n in on):
                    out.append(ap)
        for r in (rel.HOLDS_RH, rel.HOLDS_LH):
            for n in st.get_nodes_from(char, r):
                i = self._index.get(n.id)
                if i is not None and i in scene.hold_ap:
                    out.append(scene.hold_ap[i])
        for i, ap in scene.near_ap.items():
            if exe._is_character_close_to(st, st.get_node(objs[i].id), 0):
                out.append(ap)
        for o in objs:
            node = st.get_node(o.id)
            words = {s.name for s in node.states}
            if o.has("CAN_OPEN"):
                out.append(f"{o.name}_open" if "OPEN" in words else f"{o.name}_closed")
            if o.has("HAS_SWITCH"):
                out.append(f"{o.name}_on" if "ON" in words else f"{o.name}_off")
            if scene.has_clean[o.index]:
                out.append(f"{o.name}_clean" if "CLEAN" in words else f"{o.name}_dirty")
            if scene.has_plug[o.index]:
                plugged = "PLUGGED_IN" in words
                out.append(f"{o.name}_plugged_in" if plugged else f"{o.name}_plugged_out")
        for slot, g in enumerate(scene.grabbables):
            node = st.get_node(objs[g].id)
            aps = scene.rel_ap[slot]
            for r, code in ((rel.INSIDE, INSIDE), (rel.ON, ON)):
                for n in st.get_nodes_from(node, r):
                    i = self._index.get(n.id)
                    if i is not None:
                        placed = aps.get(i * 2 + code)
                        if placed is not None:
                            out.append(placed)
        return frozenset(out)


@dataclass(frozen=True)
class Disagreement:
    """One step where our executor and VirtualHome's disagree.

    :param step: index of the action in the sequence.
    :param line: the action as a script line.
    :param ours: whether ours found it executable.
    :param theirs: whether VirtualHome did.
    :param only_ours: state APs true after the step in ours only.
    :param only_theirs: state APs true after the step in VirtualHome's only.
    :param reason: the name of the :data:`DELIBERATE` difference that explains it, or ``""``.
    """

    step: int
    line: str
    ours: bool
    theirs: bool
    only_ours: frozenset[str]
    only_theirs: frozenset[str]
    reason: str


#: The deliberate differences from ``evolving_graph`` (name -> why), listed in the household
#: module's docstring; :func:`compare` tags each disagreement with one of them or ``""``.
DELIBERATE: dict[str, str] = {
    "requires": (
        "a scene's per-object 'requires' preconditions (the faucet runs to wash the plate, "
        "the microwave door is shut to switch it on, the TV is on to watch it) are ours: "
        "VirtualHome has none, and executes such an action where ours refuses it"
    ),
    "held_object_room": (
        "VirtualHome's [walk] files what the character holds under the room it walked "
        "from (it reads the room before the move), and putting the object down adds its new "
        "room without removing the old one, so a later [walk]/[find] to such an object may "
        "take the character to a room the object is not in (and [watch] it may find it in "
        "another room); ours keeps held objects with the character and put-down objects "
        "in one room"
    ),
    "body_parts": (
        "VirtualHome's [walk] to a room leaves the character close to nothing, not even its "
        "own body parts, so [wash] <hands> right after walking into a room fails there; "
        "ours keeps the body parts always at hand (and near what they lie next to, hair on "
        "a couch, while the character is close to anything)"
    ),
    "stale_seat": (
        "VirtualHome never removes the character's ON edge to a seat ([standup] only drops "
        "the SITTING state), so after sitting on two seats it sits on both, and a one-person "
        "seat (chair, toilet) sat on before counts the character as an occupant and refuses "
        "[sit] (a bed or couch lain on before, [lie]); ours sits or lies on one thing at a time"
    ),
    "stale_grab": (
        "VirtualHome's [pour] of water and [puton] of clothes let go of the object but still "
        "remember it as grabbed, so VirtualHome refuses to [grab] it again (and executes a "
        "[putobjback] of it, changing nothing); ours lets one grab the water, or the clothes "
        "once taken off, and refuses [putobjback] of what one does not hold"
    ),
    "grab_neighbour": (
        "VirtualHome's [grab] of an object that lies on nothing (a chair, a mat) makes the "
        "character close to the first of the object's CLOSE targets as a Python set of node "
        "ids iterates them; ours builds that set afresh (the character first if close, then "
        "the graph's edge order, less what was moved) and picks the same, but VirtualHome's "
        "set keeps its hash table across the character's walks and the state copies (after "
        "a [walk] away and back, the character's id goes in after the ids read before and "
        "may lose its slot to one of them); where such a history changes the pick, "
        "VirtualHome is close to another neighbour (and near its neighbours) than ours"
    ),
    "floor_putobjback": (
        "VirtualHome's [putobjback] of a thing grabbed off the floor puts it back CLOSE to "
        "what its [grab] made the character close to (the grabbed thing's neighbour, or the "
        "character itself), and where that is no longer close (after a [walk]) it changes "
        "nothing and the thing stays in the hand; ours drops it on the floor where one stands"
    ),
    "worn_near": (
        "VirtualHome finds the clothes one wears near while the character is close to "
        "itself, a self-CLOSE edge its [grab] of something on the floor next to the "
        "character adds (the grabbed thing's first CLOSE neighbour is the character), until "
        "the next [walk]; ours finds worn clothes near only from [puton] to the next [walk]"
    ),
    "facing_core": (
        "in YAML scenes with the benchmark's core verbs only (envs/household.yaml, which has "
        "no facing_ APs), ours makes [sit] face what the seat faces and nothing else, as the "
        "benchmark always has; VirtualHome's [sit] adds the seat's FACING targets to what "
        "the character already faced, so after [turnto] <x>, [sit] <chair> it still lets one "
        "[lookat]/[pointat]/[watch] <x> where ours refuses (scenes with VirtualHome's verbs, "
        "graph scenes and 'verbs: all', add them as VirtualHome does)"
    ),
    "nesting_cycle": (
        "VirtualHome lets one put a plate on a tray that lies on that plate; ours refuses "
        "to put an object on or into something that lies on or in it"
    ),
    "carried_contents": (
        "VirtualHome's [walk] deletes every INSIDE edge of what the character carries, "
        "those into it too, so water poured into a glass in one's hand is no longer inside "
        "it (nor near) after the next walk; ours keeps what is inside a carried object inside"
    ),
}


def _explain(
    scene: Scene,
    before: State,
    verb: str,
    args: tuple[int, ...],
    ours: bool,
    theirs: bool,
    diff: frozenset[str],
    stale_seats: frozenset[int],
    their_room: int,
    remembered: bool = False,
    lost: frozenset[int] = frozenset(),
    their_faced: frozenset[int] = frozenset(),
) -> str:
    """The :data:`DELIBERATE` difference behind one disagreement, or ``""`` (``lost``: what
    VirtualHome no longer has inside the grabbable ours has it in; ``their_faced``: what
    VirtualHome's character faced before the step)."""
    if not ours and theirs and args and unmet_requirement(scene, before, verb, args[0]):
        return "requires"
    rooms = frozenset(scene.room_ap.values())
    if args and their_room != scene.room_of(before, args[0]):
        near_only = all(a.startswith("near_") for a in diff - rooms)  # (what is near there)
        if verb in ("walk", "find") and ours and theirs and diff & rooms and near_only:
            return "held_object_room"
        if verb == "watch" and ours and not theirs and not diff:  # "not in this room"
            return "held_object_room"
    if args and args[0] in scene.body_parts and ours and not theirs:
        return "body_parts"
    body_next = scene.body_neighbours
    if body_next and ours == theirs and diff and diff <= {scene.near_ap[t] for t in body_next}:
        return "body_parts"  # what hair lying on the couch is next to, after no [walk]
    if ours and not theirs and args and args[0] in body_next:
        return "body_parts"
    if verb in ("grab", "putobjback") and ours != theirs and remembered:
        return "stale_grab"
    slot = scene.grab_slot.get(args[0]) if verb == "putobjback" else None
    if slot is not None and before[6][slot] < 0 and held_origin(before[6][slot]) < 0:
        return "floor_putobjback"
    if verb == "grab" and ours and theirs and _grabbed_off_the_floor(scene, before, args[0]):
        if all(a.startswith("near_") for a in diff):
            return "grab_neighbour"
    worn = {scene.near_ap[g] for g in scene.grabbables if scene.flag(before, g, WORN_BIT)}
    if ours == theirs and diff and diff <= worn:
        return "worn_near"
    if verb in ("putin", "putback") and not ours and theirs and carries(scene, before, *args):
        return "nesting_cycle"
    if verb == "putobjback" and ours and theirs and args[0] in scene.grab_slot:
        origin = held_origin(before[6][scene.grab_slot[args[0]]])  # back onto what lies on it
        if origin >= 0 and carries(scene, before, args[0], origin >> 1):
            return "nesting_cycle"
    if verb in ("walk", "find") and ours and theirs and diff and diff <= _carried(scene, before):
        return "carried_contents"
    if lost:
        lost_aps = {scene.near_ap[g] for g in lost} | {scene.hold_ap[g] for g in lost}
        names = tuple(scene.objects[g].name + "_" for g in lost)
        lost_aps |= {a for a in diff if a.startswith(names)}
        if diff and diff <= lost_aps or (ours != theirs and args and args[0] in lost):
            return "carried_contents"
    looks = verb in ("lookat", "pointat", "watch")
    if looks and not scene.vh_aps and theirs and not ours and their_faced - before[2]:
        return "facing_core"
    seats = frozenset(scene.sit_ap.values()) | frozenset(scene.lie_ap.values())
    if stale_seats and verb in ("sit", "lie") and (diff <= seats or (ours and not theirs)):
        return "stale_seat"
    return ""


def _carried(scene: Scene, state: State) -> frozenset[str]:
    """The ``near_*`` and ``*_inside_*`` APs of what lies inside a held object."""
    out: list[str] = []
    for slot, code in enumerate(state[6]):
        if code >= 0 and code & 1 == INSIDE and scene.parent_of(state, code >> 1) == HELD:
            g = scene.grabbables[slot]
            out += [scene.near_ap[g], scene.rel_ap[slot].get(code, "")]
    return frozenset(out) - {""}


def _grabbed_off_the_floor(scene: Scene, state: State, x: int) -> bool:
    """Whether ``x`` lies on nothing (its parent is a room) where it started, next to
    something: where VirtualHome's set of its ``CLOSE`` targets may have a history that
    :meth:`Scene.grab_neighbour` does not rebuild (``grab_neighbour``)."""
    p, slot = scene.parent_of(state, x), scene.grab_slot[x]
    at_start = state[6][slot] == scene.initial_parents[slot]  # (grabbed before, too)
    return p >= 0 and scene.objects[p].is_room and at_start and bool(scene.proximity[x])


def compare(
    scene: Scene,
    actions: Iterable[tuple[str, tuple[int, ...]]],
    state: State | None = None,
    graph: Mapping[str, Any] | None = None,
) -> tuple[int, list[Disagreement]]:
    """Run ``actions`` (``(verb, args)`` pairs) in ours and in VirtualHome's executor.

    VirtualHome starts from the export of ``state`` (default: the scene's initial state),
    or from ``graph`` itself where given (the VirtualHome graph a graph scene was read from,
    whose initial state ``state`` then must be: a program on its own graph).

    After every step both the executability and every state AP are compared; after a
    disagreement VirtualHome is re-synchronised from our state (so one difference is counted
    once, not for every later step). Returns (number of steps, the disagreements).

    :raises VirtualHomeMissing: ``eai-eval`` is not installed.
    """
    s = scene.initial_state() if state is None else state
    oracle = EvolvingGraph(scene, s)
    if graph is not None:
        oracle.load_graph(graph)
    out: list[Disagreement] = []
    n = 0
    for n, (verb, args) in enumerate(actions, start=1):
        # lying on a bed: stale once one sits up; the seat one sits on, once one lies down
        stale = oracle.seats() - ({s[3]} if verb != "lie" else set())
        held = args and args[0] in (s[4], s[5])
        remembered = bool(args) and not held and oracle.remembers_grab(args[0])
        faced = oracle.faces()
        prev = oracle.state
        nxt = transition(scene, s, verb, args)
        ours = not isinstance(nxt, str)
        theirs = oracle.step(verb, args)
        after = nxt if not isinstance(nxt, str) else s
        mine, their = scene.facts(after), oracle.facts()
        if ours != theirs or mine != their:
            only_o, only_t = mine - their, their - mine
            their_room = oracle.room_of(args[0], prev) if args else -1
            lost = oracle.lost_contents(after)
            why = _explain(
                scene,
                s,
                verb,
                args,
                ours,
                theirs,
                only_o | only_t,
                stale,
                their_room,
                remembered,
                lost | oracle.lost_contents(s) if not theirs else lost,
                faced,
            )
            line = script_line(scene, verb, args)
            out.append(Disagreement(n - 1, line, ours, theirs, only_o, only_t, why))
            oracle.load(after)
        s = after
    return n, out

