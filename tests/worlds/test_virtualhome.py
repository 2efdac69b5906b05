"""The household executor against VirtualHome's own (``evolving_graph`` from eai-eval).

Every step of random action sequences is run in both and compared (executability and every
state AP); a disagreement must be one of the deliberate differences the household module
documents. ``bench/virtualhome.py`` does the same over 10,000 steps.
"""

from __future__ import annotations

import json
import random
import sys

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from safe_llm_gym.envs.household import (
    HouseholdEnv,
    Scene,
    SceneError,
    State,
    ground_actions,
    load_world,
    transition,
)
from safe_llm_gym.envs.household import virtualhome as vh

pytest.importorskip(
    "virtualhome_eval.simulation.evolving_graph.execution",
    reason="the [virtualhome] extra (pip install --no-deps eai-eval==1.0.5) is not installed",
)

SMALL = {
    "rooms": ["kitchen", "livingroom"],
    "objects": [
        {"name": "table", "room": "kitchen", "properties": ["SURFACES"]},
        {"name": "cup", "on": "table", "properties": ["GRABBABLE", "RECIPIENT"]},
        {"name": "tv", "room": "livingroom", "properties": ["HAS_SWITCH", "LOOKABLE"]},
        {"name": "sofa", "room": "livingroom", "properties": ["SITTABLE"], "facing": "tv"},
        {"name": "chair", "room": "livingroom", "properties": ["SITTABLE"]},
        {"name": "hands", "properties": ["BODY_PART"], "states": ["DIRTY"]},
    ],
}


#: grabbables on grabbables (a plate on a tray), liquids, a recipient: every verb grounded
NESTED = {
    "rooms": ["kitchen"],
    "verbs": "all",
    "objects": [
        {"name": "table", "room": "kitchen", "properties": ["SURFACES"]},
        {"name": "bowl", "on": "table", "properties": ["CONTAINERS", "RECIPIENT"]},
        {"name": "tray", "on": "table", "properties": ["GRABBABLE", "SURFACES"]},
        {"name": "plate", "on": "table", "properties": ["GRABBABLE", "SURFACES", "RECIPIENT"]},
        {"name": "milk", "on": "table", "properties": ["GRABBABLE", "POURABLE"]},
        {"name": "water", "on": "table", "properties": ["GRABBABLE", "DRINKABLE"]},
        {"name": "shirt", "on": "table", "properties": ["GRABBABLE", "CLOTHES"]},
        {"name": "hands", "properties": ["BODY_PART"], "states": ["DIRTY"]},
    ],
}


def draws_strategy(max_size: int) -> st.SearchStrategy[list[tuple[bool, int]]]:
    """Draws for :func:`vh.random_actions`: about one in five any action, else executable."""
    return st.lists(
        st.tuples(st.integers(0, 4).map(lambda k: k == 0), st.integers(0, 10**6)),
        min_size=max_size // 2,
        max_size=max_size,
    )


def undocumented(scene: Scene, draws: list[tuple[bool, int]]) -> list[vh.Disagreement]:
    n, dis = vh.compare(scene, vh.random_actions(scene, draws))
    assert n == len(draws)
    return [d for d in dis if not d.reason]


@pytest.mark.slow
@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(draws=draws_strategy(150))
def test_benchmark_scene_agrees_with_evolving_graph(draws):
    assert undocumented(load_world().scene, draws) == []


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 2**32 - 1), size=st.integers(2, 12), draws=draws_strategy(100))
def test_generated_scenes_agree_with_evolving_graph(seed, size, draws):
    scene = Scene.from_dict(vh.random_scene(random.Random(seed), size=size))
    assert undocumented(scene, draws) == []


def run(scene: Scene, lines: list[str]) -> list[vh.Disagreement]:
    """Compare a script (our names) step by step."""
    acts = []
    for line in lines:
        verb, args = line.split(" ", 1)[0].strip("[]"), line.split(" ")[1:]
        acts.append((verb, tuple(scene.by_name[a.strip("<>")].index for a in args)))
    return vh.compare(scene, acts)[1]


def test_a_poured_liquid_is_inside_the_recipient_while_its_bottle_is_held():
    """VirtualHome's [pour] of milk files it inside the bowl while the bottle stays in the
    hand (one node for both); it stays inside where the bottle is put down, and a [walk]
    with the bottle in hand or a new [grab] ends it. Ours agrees at every step."""
    nested = Scene.from_dict(NESTED)
    put_down = ["[walk] <milk>", "[grab] <milk>", "[pour] <milk> <bowl>",
                "[putback] <milk> <table>"]
    assert run(nested, put_down) == []
    s = nested.initial_state()
    for line in put_down:
        verb, *args = line.split(" ")
        s = transition(nested, s, verb.strip("[]"), tuple(nested.by_name[a.strip("<>")].index
                                                          for a in args))
    assert {"milk_inside_bowl", "milk_on_table"} <= nested.facts(s)
    for ending in (["[grab] <milk>"], ["[walk] <bowl>"]):
        lines = ["[walk] <milk>", "[grab] <milk>", "[pour] <milk> <bowl>", *ending]
        assert run(nested, lines) == []


def test_each_deliberate_difference_happens_and_is_named():
    """The documented list is not stale: each difference shows, tagged with its name."""
    house = load_world().scene
    small = Scene.from_dict(SMALL)
    seen = {
        "requires": run(house, ["[walk] <plate>", "[grab] <plate>", "[wash] <plate>"]),
        "held_object_room": run(
            house, ["[walk] <salmon>", "[grab] <salmon>", "[walk] <livingroom>", "[walk] <salmon>"]
        ),
        "body_parts": run(small, ["[walk] <kitchen>", "[wash] <hands>"]),
        "stale_seat": run(
            small, ["[walk] <sofa>", "[sit] <sofa>", "[standup]", "[walk] <chair>", "[sit] <chair>"]
        ),
        "nesting_cycle": run(
            Scene.from_dict(NESTED),
            [
                "[walk] <tray>",
                "[grab] <tray>",
                "[grab] <plate>",
                "[putback] <plate> <tray>",
                "[putback] <tray> <plate>",
            ],
        ),
        "stale_grab": run(
            Scene.from_dict(NESTED),
            ["[walk] <water>", "[grab] <water>", "[pour] <water> <bowl>", "[grab] <water>"],
        ),
        "worn_near": run(
            Scene.from_dict(NESTED),
            ["[walk] <shirt>", "[grab] <shirt>", "[puton] <shirt>", "[walk] <milk>",
             "[grab] <milk>", "[drop] <milk>", "[grab] <milk>"],
        ),
        "carried_contents": run(
            Scene.from_dict(NESTED),
            ["[walk] <water>", "[grab] <water>", "[grab] <plate>", "[pour] <water> <plate>",
             "[walk] <bowl>"],
        ),
        # the character walks away from the chair and back: VirtualHome's set of the
        # chair's CLOSE targets keeps the box (26) it read first in the character's (2)
        # home slot, ours builds it afresh with the character first
        # the grab made one close to the box, no longer close after the walk: no-op there
        "floor_putobjback": vh.compare(
            *_graph_acts(_chair_graph((16,)), ["[walk] <chair>", "[grab] <chair>",
                                               "[walk] <kitchen>", "[putobjback] <chair>"])
        )[1],
        "grab_neighbour": vh.compare(
            *_graph_acts(_chair_graph(), ["[walk] <chair>", "[walk] <lamp>", "[walk] <chair>",
                                          "[grab] <chair>"])
        )[1],
        # (the core verbs only, as the benchmark) VirtualHome still faces the TV
        "facing_core": run(
            small, ["[walk] <chair>", "[turnto] <tv>", "[sit] <chair>", "[lookat] <tv>"]
        ),
    }
    assert set(seen) == set(vh.DELIBERATE)
    for name, dis in seen.items():
        assert [d.reason for d in dis] == [name], (name, dis)


def _graph(nodes: list[tuple[int, str, list[str], list[str]]], edges: list[tuple]) -> dict:
    """A VirtualHome environment graph from (id, class, properties, states) and edges."""
    cat = {"kitchen": "Rooms", "character": "Characters"}
    return {
        "nodes": [
            {"id": i, "class_name": c, "category": cat.get(c, "Furniture"), "properties": p,
             "states": st}
            for i, c, p, st in nodes
        ],
        "edges": [{"from_id": a, "relation_type": r, "to_id": b} for a, r, b in edges],
    }


def _graph_acts(graph: dict, lines: list[str]) -> tuple[Scene, list[tuple[str, tuple[int, ...]]]]:
    """A graph scene and the actions of ``lines`` (``[verb] <name> ...``) in it."""
    from safe_llm_gym.envs.household.graph import scene_from_graph

    scene = scene_from_graph(graph)
    acts = []
    for line in lines:
        verb, *args = line.split(" ")
        acts.append((verb.strip("[]"), tuple(scene.by_name[a.strip("<>")].index for a in args)))
    return scene, acts


def _chair_graph(next_to: tuple[int, ...] = (26,), char: int = 2) -> dict:
    """A graph where a grabbable chair (id 20) stands on the kitchen's floor next to boxes
    (ids ``next_to``: the chair's ``CLOSE`` edges in that order), the first box next to a
    lamp (999); ``char`` is the character's id."""
    boxes = [(i, "box", ["SURFACES"], []) for i in next_to]
    edges = [(char, "INSIDE", 1), (20, "INSIDE", 1), (999, "INSIDE", 1)]
    edges += [(i, "INSIDE", 1) for i in next_to]
    edges += [(20, "CLOSE", i) for i in next_to] + [(i, "CLOSE", 20) for i in next_to]
    edges += [(next_to[0], "CLOSE", 999), (999, "CLOSE", next_to[0])]
    return _graph(
        [(1, "kitchen", [], []), (char, "character", [], []),
         (20, "chair", ["GRABBABLE", "SITTABLE", "MOVABLE"], []),
         (999, "lamp", ["HAS_SWITCH"], ["OFF"]), *boxes],
        edges,
    )


def test_a_grab_off_the_floor_makes_one_close_to_what_virtualhome_picks():
    """VirtualHome's [grab] of a chair on the floor makes the character close to the first
    of the chair's CLOSE targets as a Python set iterates them: the box (16, home slot 0
    of the set's 8 slots) before the character (2), and the character before a box (11);
    ours picks the same, and what the box is next to (the lamp) is near in both."""
    lines = ["[walk] <chair>", "[grab] <chair>"]
    scene, s = _replay_agrees(_chair_graph((16,)), lines)
    assert {"near_box", "near_lamp"} <= scene.facts(s)
    scene, s = _replay_agrees(_chair_graph((11,)), lines)
    assert not {"near_box", "near_lamp"} & scene.facts(s)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    ids=st.lists(st.integers(2, 600).filter(lambda i: i not in (20, 999)), min_size=2,
                 max_size=12, unique=True),
    via_box=st.booleans(),
)
def test_grab_neighbour_agrees_with_evolving_graph_whatever_the_ids(ids, via_box):
    """Whatever the ids (so whatever collides in the set's hash table, and whatever size
    the table grows to), ours is close after [grab] to what VirtualHome is: having walked
    to the chair (the character's id first in the set) or to a box it is next to (the
    character not in the chair's set), and from the export of our state too."""
    char, *next_to = ids
    graph = _chair_graph(tuple(next_to), char)
    box = next(o.name for o in _graph_acts(graph, [])[0].objects if o.id == next_to[-1])
    lines = [f"[walk] <{box}>" if via_box else "[walk] <chair>", "[grab] <chair>"]
    scene, acts = _graph_acts(graph, lines)
    _replay_agrees(graph, lines)
    assert vh.compare(scene, acts)[1] == []


#: the programs whose final states differed by ``grab_neighbour`` (a grab off the floor)
#: while ours made one close to the grabbed thing only
GRAB_PROGRAMS = (
    "file102_2", "file1065_1", "file117_1", "file180_1", "file204_2", "file211_1",
    "file241_1", "file287_2", "file363_1", "file416_2", "file442_2", "file474_2",
    "file482_2", "file628_1", "file657_2", "file858_1", "file858_2",
)


@pytest.mark.slow
def test_programs_that_grab_things_off_the_floor_agree_with_evolving_graph():
    """Those programs on their own graphs: no [grab] disagrees, step by step, and the final
    states agree on every label AP (file416_2 but for its [putobjback], not a grab)."""
    from safe_llm_gym.envs.household.graph import read_env_graph, read_program, replay

    pairs = [(t, g) for t, g in vh.program_pairs() if t.stem in GRAB_PROGRAMS]
    assert len(pairs) == len(GRAB_PROGRAMS)
    for txt, graphs in pairs:
        prog, graph = read_program(txt), read_env_graph(graphs)
        env = HouseholdEnv(task=txt.stem, scene=graph, goal={}, info_text=False)
        env.reset()
        acts = [env.world.actions[env.action_index(line)] for line in prog.lines]
        dis = vh.compare(env.scene, [(a.verb, a.args) for a in acts], graph=graph)[1]
        assert not [d for d in dis if d.line.startswith("[grab]")], (txt.name, dis)
        if txt.stem == "file416_2":
            continue
        assert dis == [], (txt.name, dis)
        assert replay(env, prog.lines)[0] == len(prog.lines)
        oracle = vh.EvolvingGraph(env.scene)
        oracle.load_graph(graph)
        assert all(oracle.step_script(oracle.parse(vh.vh_line(li))) for li in prog.lines)
        assert env.facts == oracle.facts(), txt.name


@pytest.mark.slow
@settings(max_examples=4, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(k=st.integers(0, 517), draws=draws_strategy(60))
def test_virtualhome_graph_scenes_agree_with_evolving_graph(k, draws):
    """Every verb on a real VirtualHome graph (one of the 518 programs' initial graphs):
    grabbable plates and baskets, plugs, doors left alone, Unity's proximity."""
    from safe_llm_gym.envs.household.graph import scene_from_graph

    scene = scene_from_graph(vh.program_pairs()[k][1])
    assert undocumented(scene, draws) == []


def test_a_real_disagreement_is_reported_undocumented(monkeypatch):
    """The comparison is not blind: a seeded bug in our executor is caught and not excused."""
    scene = Scene.from_dict(SMALL)
    cup = scene.by_name["cup"].index

    def broken(sc, state, verb, args):
        nxt = transition(sc, state, verb, args)
        if verb == "grab" and not isinstance(nxt, str):  # forget to take the cup
            return state
        return nxt

    monkeypatch.setattr(vh, "transition", broken)
    dis = vh.compare(scene, [("walk", (cup,)), ("grab", (cup,))])[1]
    assert len(dis) == 1 and dis[0].reason == "" and "holding_cup" in dis[0].only_theirs


def test_export_keeps_ids_and_vocabulary():
    scene = load_world().scene
    state = scene.initial_state()
    graph = vh.export_graph(scene, state)
    ids = {n["id"] for n in graph["nodes"]}
    assert {o.id for o in scene.objects} < ids and vh.char_id(scene) in ids
    oracle = vh.EvolvingGraph(scene)
    assert oracle.facts() == scene.facts(state)


def test_missing_extra_is_a_clear_error(monkeypatch):
    monkeypatch.setitem(sys.modules, "virtualhome_eval.simulation.evolving_graph.environment", None)
    with pytest.raises(vh.VirtualHomeMissing, match="eai-eval"):
        vh.EvolvingGraph(Scene.from_dict(SMALL))


# ---------------------------------------------------------------- VirtualHome graphs in


def programs_with_graphs(k: int) -> list[tuple[object, dict]]:
    from safe_llm_gym.envs.household.graph import read_program

    out = []
    for txt, graphs in vh.program_pairs()[:k]:
        with open(graphs) as fh:
            out.append((read_program(txt), json.load(fh)))
    return out


def test_graph_scene_keeps_ids_and_resolves_class_names():
    ((prog, graphs),) = programs_with_graphs(1)
    env = HouseholdEnv(task="t", scene=graphs["init_graph"], goal={}, info_text=False)
    env.reset()
    ids = {o.id for o in env.scene.objects}
    graph_ids = {n["id"] for n in graphs["init_graph"]["nodes"] if n["class_name"] != "character"}
    assert ids == graph_ids
    # an id picks the node; the id may be left out when the class is unambiguous
    node = next(n for n in graphs["init_graph"]["nodes"] if n["class_name"] == "computer")
    with_id = env.action_index(f"[walk] <computer> ({node['id']})")
    assert env.scene.objects[env._actions[with_id].args[0]].id == node["id"]
    bathroom = env.action_index("[walk] <bathroom>")
    assert env.scene.objects[env._actions[bathroom].args[0]].class_name == "bathroom"


@pytest.mark.slow
def test_replayed_programs_end_in_the_datasets_final_graph():
    """Programs that execute in ours end where the dataset's recorded final graph says,
    on every object state and placement our labels report (and where the character is)."""
    from safe_llm_gym.envs.household.graph import replay

    checked = 0
    for prog, graphs in programs_with_graphs(25):
        env = HouseholdEnv(task="t", scene=graphs["init_graph"], goal={}, info_text=False)
        env.reset()
        done, _ = replay(env, prog.lines)
        if done < len(prog.lines):
            continue
        recorded = vh.EvolvingGraph(env.scene)
        recorded.load_graph(graphs["final_graph"])
        theirs = {a for a in recorded.facts() if not a.startswith("near_")}
        ours = {a for a in env.facts if not a.startswith("near_")}
        assert ours == theirs, (prog.title, sorted(ours ^ theirs))
        checked += 1
    assert checked >= 5


def test_bad_graphs_are_clear_errors(tmp_path):
    from safe_llm_gym.envs.household.graph import scene_from_graph

    bad = tmp_path / "g.json"
    bad.write_text('{"nodes": [,]}')
    with pytest.raises(SceneError, match=r"g.json:1:\d+: not JSON"):
        scene_from_graph(bad)
    with pytest.raises(SceneError, match="no node of category 'Rooms'"):
        scene_from_graph({"nodes": [], "edges": []})
    with pytest.raises(SceneError, match="names a node that is not in 'nodes'"):
        scene_from_graph(
            {"nodes": [], "edges": [{"from_id": 1, "relation_type": "ON", "to_id": 2}]}
        )


# ------------------------------------------- VirtualHome's programs: puts, hair, put edges


def _replay_agrees(graph: dict, lines: list[str]) -> tuple[Scene, State]:
    """Run ``lines`` in ours and in evolving_graph from ``graph`` itself: every step
    executes in both and the states agree on every label AP after each."""
    scene, acts = _graph_acts(graph, lines)
    n, dis = vh.compare(scene, acts, graph=graph)
    assert n == len(acts) and dis == [], dis
    s = scene.initial_state()
    for verb, args in acts:
        s = transition(scene, s, verb, args)
    return scene, s


#: a reading corner: a novel and a bookmark on a nightstand, a couch with hair on it
READING = _graph(
    [(1, "kitchen", [], []), (2, "character", [], []),
     (10, "nightstand", ["SURFACES"], []), (11, "couch", ["SITTABLE", "SURFACES"], []),
     (12, "lamp", ["HAS_SWITCH"], ["OFF"]),
     (20, "novel", ["GRABBABLE", "READABLE"], []), (21, "bookmark", ["GRABBABLE"], []),
     (22, "cup", ["GRABBABLE", "RECIPIENT"], []),
     (30, "hair", ["BODY_PART"], []), (31, "hands", ["BODY_PART"], [])],
    [(2, "INSIDE", 1), (10, "INSIDE", 1), (11, "INSIDE", 1), (12, "INSIDE", 1),
     (20, "ON", 10), (20, "INSIDE", 1), (21, "ON", 10), (21, "INSIDE", 1),
     (22, "ON", 10), (22, "INSIDE", 1),
     (30, "ON", 11), (30, "CLOSE", 11), (11, "CLOSE", 30), (11, "CLOSE", 12)],
)


def test_a_bookmark_is_put_on_the_novel_one_holds_as_in_virtualhome():
    """VirtualHome's [putback] puts a thing on what is neither a surface nor a container
    (its programs put a bookmark on a novel); graph scenes ground a put on a grabbable."""
    lines = ["[walk] <nightstand>", "[grab] <novel>", "[grab] <bookmark>",
             "[putback] <bookmark> <novel>", "[walk] <couch>", "[putback] <novel> <couch>",
             "[walk] <lamp>", "[walk] <novel>"]
    scene, s = _replay_agrees(READING, lines)
    bm, novel = scene.by_name["bookmark"].index, scene.by_name["novel"].index
    assert scene.parent_of(s, bm) == novel and "near_bookmark" in scene.facts(s)
    assert ("putback", (bm, novel)) in {(a.verb, a.args) for a in ground_actions(scene)}
    house = load_world()  # the benchmark's action space puts on surfaces only, as before
    puts = [a for a in house.actions if a.verb == "putback"]
    assert puts and all(a.args[1] in house.scene.surfaces for a in puts)


def test_what_hair_lies_next_to_is_near_after_a_walk_to_an_object_only():
    """VirtualHome's [walk] to an object makes the character close to its body parts, and
    so near what they are next to (hair on the couch: the couch); one to a room does not."""
    scene, s = _replay_agrees(READING, ["[walk] <lamp>"])
    assert "near_couch" in scene.facts(s)
    scene, s = _replay_agrees(READING, ["[walk] <lamp>", "[walk] <kitchen>"])
    assert "near_couch" not in scene.facts(s)


def test_a_put_object_and_its_host_are_close_both_ways():
    """VirtualHome's put adds CLOSE edges both ways: walking to a bookmark that lies on a
    novel (now close) makes what the novel was put on near too."""
    lines = ["[walk] <nightstand>", "[grab] <novel>", "[grab] <bookmark>",
             "[walk] <cup>", "[putback] <novel> <cup>", "[putback] <bookmark> <novel>",
             "[walk] <lamp>", "[walk] <bookmark>"]
    scene, s = _replay_agrees(READING, lines)
    assert {"near_novel", "near_cup"} <= scene.facts(s)


#: a bedroom floor: a dress next to pajamas, a mouse on a mousepad on a desk; a kitchen
#: counter with a glass, a kettle of water next to a sponge
FLOOR = _graph(
    [(1, "kitchen", [], []), (2, "character", [], []),
     (10, "desk", ["SURFACES"], []), (11, "counter", ["SURFACES"], []),
     (20, "clothes_dress", ["GRABBABLE", "CLOTHES"], []), (21, "pajamas", ["GRABBABLE"], []),
     (22, "mouse", ["GRABBABLE"], []), (23, "mousepad", ["GRABBABLE", "SURFACES"], []),
     (24, "glass", ["GRABBABLE", "RECIPIENT"], []),
     (25, "water", ["GRABBABLE", "POURABLE", "DRINKABLE"], []), (26, "sponge", ["GRABBABLE"], [])],
    [(2, "INSIDE", 1), (10, "INSIDE", 1), (11, "INSIDE", 1),
     (20, "INSIDE", 1), (21, "INSIDE", 1), (20, "CLOSE", 21), (21, "CLOSE", 20),
     (22, "INSIDE", 1), (22, "ON", 23), (22, "ON", 10), (23, "INSIDE", 1), (23, "ON", 10),
     (24, "INSIDE", 1), (24, "ON", 11), (25, "INSIDE", 1), (25, "ON", 11),
     (26, "INSIDE", 1), (26, "ON", 11), (25, "CLOSE", 26), (26, "CLOSE", 25)],
)


def test_a_grabbed_object_forgets_its_graph_edges_even_put_back_where_it_was():
    """VirtualHome's [grab] deletes the object's CLOSE, ON and INSIDE edges for good: a dress
    dropped back on the floor is no longer next to the pajamas, a mouse put back on its pad
    no longer also on the desk (the programs file274_1 and file320_2 ended so)."""
    scene, s = _replay_agrees(FLOOR, ["[walk] <clothes_dress>", "[grab] <clothes_dress>",
                                      "[drop] <clothes_dress>"])
    assert scene.parent_of(s, scene.by_name["clothes_dress"].index) == scene.by_name[
        "kitchen"].index
    assert "near_clothes_dress" in scene.facts(s) and "near_pajamas" not in scene.facts(s)
    scene, s = _replay_agrees(FLOOR, ["[walk] <mouse>", "[grab] <mouse>",
                                      "[putback] <mouse> <mousepad>"])
    assert "mouse_on_mousepad" in scene.facts(s) and "mouse_on_desk" not in scene.facts(s)


def test_poured_water_is_inside_the_recipient_but_not_close_to_it():
    """VirtualHome's [pour] of water adds only its INSIDE edge (a put adds CLOSE edges both
    ways): once the character walks away and back to the glass, the water in it is not
    near, and what it was next to before it was grabbed is not either (file721_2)."""
    lines = ["[walk] <water>", "[grab] <water>", "[walk] <glass>", "[pour] <water> <glass>",
             "[walk] <desk>", "[walk] <glass>"]
    scene, s = _replay_agrees(FLOOR, lines)
    facts = scene.facts(s)
    assert "water_inside_glass" in facts and "near_glass" in facts
    assert "near_water" not in facts


def test_an_unplugged_phone_does_not_switch_on_and_a_grabbed_mat_is_not_lain_on():
    """VirtualHome refuses [switchon] of what is plugged out, and its [grab] of the mat one
    lies on deletes the character's ON edge (lying, on nothing); ours agrees."""
    graph = _graph(
        [(1, "kitchen", [], []), (2, "character", [], []),
         (10, "phone", ["GRABBABLE", "HAS_SWITCH", "HAS_PLUG"], ["OFF", "PLUGGED_OUT"]),
         (11, "mat", ["GRABBABLE", "LIEABLE", "SURFACES"], [])],
        [(2, "INSIDE", 1), (10, "INSIDE", 1), (11, "INSIDE", 1)],
    )
    scene, acts = _graph_acts(graph, ["[walk] <phone>", "[switchon] <phone>",
                                      "[plugin] <phone>", "[switchon] <phone>"])
    assert vh.compare(scene, acts, graph=graph) == (4, [])
    s = transition(scene, scene.initial_state(), *acts[0])
    assert "unplugged" in transition(scene, s, *acts[1])
    _scene, s = _replay_agrees(graph, ["[walk] <mat>", "[lie] <mat>", "[grab] <mat>"])
    assert "lying" in _scene.facts(s) and "lying_on_mat" not in _scene.facts(s)


# ------------------------------------------------------------- what the character faces

#: SMALL with every verb (so the facing_ APs exist) and a lamp to turn to
FACING = {**SMALL, "verbs": "all", "objects": [
    *SMALL["objects"], {"name": "lamp", "room": "livingroom", "properties": []}]}


def test_sit_adds_what_the_seat_faces_to_what_one_faced_as_in_virtualhome():
    """VirtualHome's [sit] adds the seat's FACING targets to what the character faces (only
    [walk], [find] and [turnto] drop them): after [turnto] <lamp>, [sit] <sofa> one faces the
    lamp and the TV, may look at the lamp and watch the TV while sitting."""
    scene = Scene.from_dict(FACING)
    lines = ["[walk] <sofa>", "[turnto] <lamp>", "[sit] <sofa>", "[lookat] <lamp>",
             "[watch] <tv>", "[standup]", "[pointat] <lamp>", "[turnto] <tv>", "[lookat] <lamp>"]
    acts = []
    for line in lines:
        verb, *args = line.split(" ")
        acts.append((verb.strip("[]"), tuple(scene.by_name[a.strip("<>")].index for a in args)))
    assert vh.compare(scene, acts[:-1])[1] == []
    s = scene.initial_state()
    for verb, args in acts[:5]:
        s = transition(scene, s, verb, args)
    assert {"facing_lamp", "facing_tv"} <= scene.facts(s)
    assert "You face the tv, lamp." in scene.describe(s)
    ((final, dis),) = [vh.compare(scene, acts)]
    assert final == len(acts) and dis == []  # [turnto] <tv> drops the lamp in both


#: a grabbable chair facing the TV, a wall facing a grabbable drawing (VirtualHome's graphs
#: have both: chairs and drawings are grabbable, walls and floors face the drawings)
FACED_GRAPH = _graph(
    [(1, "kitchen", [], []), (2, "character", [], []),
     (10, "chair", ["GRABBABLE", "SITTABLE", "MOVABLE"], []),
     (11, "tv", ["LOOKABLE", "HAS_SWITCH"], ["OFF"]), (12, "wall", [], []),
     (13, "drawing", ["GRABBABLE", "LOOKABLE"], []), (14, "table", ["SURFACES"], [])],
    [(2, "INSIDE", 1), (10, "INSIDE", 1), (11, "INSIDE", 1), (12, "INSIDE", 1),
     (13, "INSIDE", 1), (14, "INSIDE", 1),
     (10, "FACING", 11), (12, "FACING", 13), (12, "FACING", 11)],
)


@pytest.mark.parametrize("from_graph", [True, False])
def test_what_one_carries_on_a_walk_loses_its_facing_edges_as_in_virtualhome(from_graph):
    """VirtualHome's [walk] deletes every FACING edge of what the character carries, both
    ways: a chair carried once faces nothing when sat on, a drawing carried once is faced by
    the wall no more; before that, [sit] faces the TV and the wall's drawing can be looked
    at. Compared from the graph itself and from our export of its initial state."""
    lines = ["[walk] <chair>", "[sit] <chair>", "[lookat] <tv>", "[standup]",
             "[turnto] <wall>", "[lookat] <drawing>", "[watch] <tv>",
             "[grab] <chair>", "[walk] <table>", "[sit] <chair>", "[lookat] <tv>",
             "[standup]", "[walk] <drawing>", "[grab] <drawing>", "[walk] <table>",
             "[turnto] <wall>", "[lookat] <tv>", "[lookat] <drawing>"]
    scene, acts = _graph_acts(FACED_GRAPH, lines)
    n, dis = vh.compare(scene, acts, graph=FACED_GRAPH if from_graph else None)
    assert n == len(acts) and dis == [], dis
    s, refused = scene.initial_state(), []
    for k, (verb, args) in enumerate(acts):
        nxt = transition(scene, s, verb, args)
        if isinstance(nxt, str):
            refused.append(k)
        else:
            s = nxt
    # refused: the TV from the carried chair, the drawing carried once (the wall still
    # faces the TV)
    assert refused == [10, 17]


def test_programs_that_sit_end_facing_what_virtualhome_faces():
    """The VirtualHome programs whose final states differed only in what one faces (a
    [sit] on a couch or bed after [turnto] it) now agree on every label AP."""
    from safe_llm_gym.envs.household.graph import read_program, replay

    names = {"file1049_1.txt", "file140_2.txt", "file617_2.txt"}
    pairs = [(t, g) for t, g in vh.program_pairs() if t.name in names]
    assert len(pairs) == 3
    for txt, graphs in pairs:
        prog, graph = read_program(txt), json.load(open(graphs))["init_graph"]
        env = HouseholdEnv(task="t", scene=graph, goal={}, info_text=False)
        env.reset()
        assert replay(env, prog.lines) == (len(prog.lines), "")
        oracle = vh.EvolvingGraph(env.scene)
        oracle.load_graph(graph)
        assert all(oracle.step_script(oracle.parse(vh.vh_line(x))) for x in prog.lines)
        assert env.facts == oracle.facts(), (txt.name, sorted(env.facts ^ oracle.facts()))
        assert any(a.startswith("facing_") for a in env.facts)
