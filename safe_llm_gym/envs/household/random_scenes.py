"""Random household scenes and action sequences: the material of the differential tests.

Contents:

* :func:`random_scene` -- a random scene mapping (schema of :meth:`.scene.Scene.from_dict`).
* :func:`random_actions` -- random action sequences that mostly execute.

The VirtualHome oracle tests (``tests/worlds/test_virtualhome.py``) and
``bench/virtualhome.py`` run them in ours and in VirtualHome's ``evolving_graph``
(:func:`.virtualhome.compare`); :mod:`.virtualhome` exports both names too.

Example:
    >>> from safe_llm_gym.envs.household.actions import VERBS
    >>> scene = Scene.from_dict(random_scene(random.Random(1), size=4))
    >>> actions = list(random_actions(scene, [(False, k) for k in range(5)]))
    >>> len(actions), all(verb in VERBS for verb, _ in actions)
    (5, True)
"""

from __future__ import annotations

import random
from collections.abc import Iterable, Iterator
from typing import Any

from safe_llm_gym.envs.household.actions import VERBS, ground_actions
from safe_llm_gym.envs.household.executor import transition
from safe_llm_gym.envs.household.scene import Scene, State

__all__ = ["random_actions", "random_scene"]

_SEAT_CLASSES = ("chair", "sofa", "bench", "toilet", "stool", "bed", "couch")
_STATIC_PROPS = (
    "CAN_OPEN",
    "CONTAINERS",
    "SURFACES",
    "HAS_SWITCH",
    "LOOKABLE",
    "EATABLE",
    "MOVABLE",
    "HAS_PLUG",
    "RECIPIENT",
)
_GRAB_PROPS = (
    "EATABLE",
    "DRINKABLE",
    "RECIPIENT",
    "LOOKABLE",
    "READABLE",
    "POURABLE",
    "CLOTHES",
    "CUTTABLE",
    "MOVABLE",
)
#: classes some random grabbables get: VirtualHome gives them verbs ([cut] needs a knife,
#: [squeeze] a sponge or soap, [pour] water leaves the hand)
_GRAB_CLASSES = ("knife", "sponge", "soap", "water", "button")


def random_scene(rng: random.Random, size: int = 10) -> dict[str, Any]:
    """A random household scene mapping (schema of :meth:`Scene.from_dict`) for tests.

    One to three rooms (every verb grounded: ``verbs: all``); about ``size`` static
    objects with random VirtualHome properties (some standing on or inside another static
    object, some seats facing something lookable, some beds, people and computers),
    grabbables on the surfaces and in the containers (some clean/dirty, some knives,
    sponges, water), hands, and now and then a ``requires`` precondition.

    Example:
        >>> scene = Scene.from_dict(random_scene(random.Random(0)))
        >>> len(scene.rooms) >= 1 and any(o.has("BODY_PART") for o in scene.objects)
        True
    """
    rooms = [f"room{k}" for k in range(rng.randint(1, 3))]
    objects: list[dict[str, Any]] = []
    statics: list[dict[str, Any]] = []
    for k in range(max(2, size)):
        props = {p for p in _STATIC_PROPS if rng.random() < 0.35}
        if k < 2:
            props.add("SURFACES" if k == 0 else "CONTAINERS")
        spec: dict[str, Any] = {"name": f"thing{k}", "properties": sorted(props)}
        roll = rng.random()
        if roll < 0.15:
            spec["class"] = "computer"
            props |= {"HAS_SWITCH", "LOOKABLE"}
        elif roll < 0.35:
            spec["class"] = rng.choice(_SEAT_CLASSES)
            props.add("SITTABLE")
            if rng.random() < 0.5:
                props.add("LIEABLE")
        elif roll < 0.4:
            props.add("PERSON")
        spec["properties"] = sorted(props)
        hosts = [o for o in statics if {"SURFACES", "CONTAINERS"} & set(o["properties"])]
        if hosts and rng.random() < 0.3:
            host = rng.choice(hosts)
            key = "on" if "SURFACES" in host["properties"] else "inside"
            spec[key] = host["name"]
        else:
            spec["room"] = rng.choice(rooms)
        states = []
        if "CAN_OPEN" in props:
            states.append(rng.choice(["OPEN", "CLOSED"]))
        if "HAS_SWITCH" in props:
            states.append(rng.choice(["ON", "OFF"]))
            if "CAN_OPEN" in props and rng.random() < 0.5:
                spec["requires"] = {"switchon": [f"thing{k}_closed"]}
        if rng.random() < 0.2:
            states.append(rng.choice(["CLEAN", "DIRTY"]))
        spec["states"] = states
        statics.append(spec)
    lookables = [o["name"] for o in statics if "LOOKABLE" in o["properties"]]
    for o in statics:
        if "SITTABLE" in o["properties"] and lookables and rng.random() < 0.7:
            o["facing"] = rng.choice(lookables)
    objects += statics
    surfaces = [o["name"] for o in statics if "SURFACES" in o["properties"]]
    containers = [o["name"] for o in statics if "CONTAINERS" in o["properties"]]
    for k in range(rng.randint(2, max(3, size))):
        props = {"GRABBABLE"} | {p for p in _GRAB_PROPS if rng.random() < 0.3}
        spec = {"name": f"item{k}", "properties": sorted(props)}
        if rng.random() < 0.2:
            spec["class"] = rng.choice(_GRAB_CLASSES)
        if containers and (not surfaces or rng.random() < 0.4):
            spec["inside"] = rng.choice(containers)
        else:
            spec["on"] = rng.choice(surfaces)
        if rng.random() < 0.3:
            spec["states"] = [rng.choice(["CLEAN", "DIRTY"])]
        objects.append(spec)
    objects.append({"name": "hands", "properties": ["BODY_PART"], "states": ["DIRTY"]})
    return {"rooms": rooms, "objects": objects, "verbs": "all"}


def random_actions(
    scene: Scene, draws: Iterable[tuple[bool, int]], state: State | None = None
) -> Iterator[tuple[str, tuple[int, ...]]]:
    """Random action sequences that mostly execute: for each draw ``(any, k)``, the ``k``-th
    (modulo) of all grounded actions when ``any``, else of those executable now in ours.
    Every verb of :data:`~.actions.VERBS` is grounded, also in YAML scenes (whose own action
    space has the core verbs only).

    Uniform draws over the grounded actions are almost all not executable (nothing is close
    at first); drawing mostly executable ones walks the world through its states.

    Example:
        >>> from safe_llm_gym.envs.household import load_world
        >>> scene = load_world().scene
        >>> [(v, scene.objects[a[0]].name) for v, a in random_actions(scene, [(False, 0)])]
        [('walk', 'livingroom')]
    """
    acts = [(a.verb, a.args) for a in ground_actions(scene, VERBS)]  # all, as documented
    s = scene.initial_state() if state is None else state
    for anything, k in draws:
        if anything:
            pick = acts[k % len(acts)]
        else:
            ok = [a for a in acts if not isinstance(transition(scene, s, *a), str)]
            pick = ok[k % len(ok)] if ok else acts[k % len(acts)]
        nxt = transition(scene, s, *pick)
        if not isinstance(nxt, str):
            s = nxt
        yield pick
