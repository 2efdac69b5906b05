"""Tabletop tables and tasks generated for few-shot material: never the benchmark's table,
never one of its tasks.

Each generated table has three coloured areas and a box and a cylinder of each area's
colour, laid out at random (seeded) on the benchmark's table plane; the area colours are
three of :data:`COLOURS`, never the benchmark's set (red, yellow, white), so no generated
table is the benchmark's. Each table gets tasks in the benchmark's sentence patterns
(:data:`FAMILIES`): one object over an area, all boxes or all cylinders over an area, two
objects over an area, and every object over the area of its colour. A task whose text or
goal equals a benchmark task's is dropped (:func:`generated_tasks`; the tests check it).

Contents: :class:`TabletopTaskSpec`, :func:`generated_tables`, :func:`generated_tasks`,
:data:`COLOURS`, :data:`FAMILIES`.

Example:
    >>> from safe_llm_gym.envs.tabletop import TabletopEnv
    >>> specs = generated_tasks(n_tables=2)
    >>> sorted({s.family for s in specs}) == sorted(FAMILIES)
    True
    >>> any(s.text == "Place all cylinders over white area." for s in specs)
    False
    >>> TabletopEnv(**specs[0].env_kwargs()).reset(seed=0)[1]["task"] == specs[0].text
    True
"""

from __future__ import annotations

import itertools
import random
from dataclasses import dataclass
from typing import Any

from safe_llm_gym.envs.tabletop.env import load_tabletop

__all__ = ["COLOURS", "FAMILIES", "TabletopTaskSpec", "generated_tables", "generated_tasks"]

#: The colours generated areas and objects take (three per table).
COLOURS = ("red", "yellow", "white", "green", "blue", "black")

#: The sentence patterns, in the order :func:`generated_tasks` yields them per table.
FAMILIES = ("place_one", "place_two", "place_shape", "by_colour")

_SHAPES = ("box", "cylinder")


@dataclass(frozen=True)
class TabletopTaskSpec:
    """A generated task: its table, instruction and goal.

    :param name: a unique identifier (``t3/place_shape/cylinder/green_area``).
    :param family: the sentence pattern it came from (one of :data:`FAMILIES`).
    :param text: the instruction an LLM gets.
    :param goal: the ``<object>_in_<area>`` APs that must all hold.
    :param table: the table's ``table:`` mapping (:meth:`Table.from_dict`'s schema).
    """

    name: str
    family: str
    text: str
    goal: tuple[str, ...]
    table: dict[str, Any]

    def env_kwargs(self) -> dict[str, Any]:
        """Keyword arguments of :class:`~safe_llm_gym.envs.tabletop.TabletopEnv`."""
        return {"task": self.name, "table": self.table, "goal": list(self.goal),
                "text": self.text}


def _overlaps(a: list[float], b: list[float], gap: float) -> bool:
    return not (a[2] + gap <= b[0] or b[2] + gap <= a[0] or a[3] + gap <= b[1]
                or b[3] + gap <= a[1])


def _inside(p: tuple[float, float], box: list[float], gap: float) -> bool:
    return box[0] - gap <= p[0] <= box[2] + gap and box[1] - gap <= p[1] <= box[3] + gap


def _table(rng: random.Random, colours: tuple[str, str, str]) -> dict[str, Any]:
    """A random layout on the benchmark's plane: three areas apart from one another, six
    objects (a box and a cylinder per colour) on free table, home at the back."""
    bench = load_tabletop()[0]
    xmin, ymin, xmax, ymax = bench.bounds
    home = [round(rng.uniform(0.3, 0.7), 2), round(ymax - 0.05, 2)]
    areas: dict[str, list[float]] = {}
    while len(areas) < 3:
        w, h = rng.choice((0.15, 0.2, 0.25)), rng.choice((0.12, 0.15))
        x0 = round(rng.uniform(xmin + 0.02, xmax - w - 0.02), 2)
        y0 = round(rng.uniform(ymin + 0.02, ymax - h - 0.12), 2)
        box = [x0, y0, round(x0 + w, 2), round(y0 + h, 2)]
        if all(not _overlaps(box, other, 0.04) for other in areas.values()):
            areas[f"{colours[len(areas)]}_area"] = box
    objects: dict[str, list[float]] = {}
    names = [f"{c}_{s}" for c in colours for s in _SHAPES]
    rng.shuffle(names)
    for name in names:
        while True:
            p = (round(rng.uniform(xmin + 0.05, xmax - 0.05), 2),
                 round(rng.uniform(ymin + 0.05, ymax - 0.1), 2))
            if not any(_inside(p, box, 0.03) for box in areas.values()) and all(
                abs(p[0] - q[0]) + abs(p[1] - q[1]) > 0.08 for q in objects.values()
            ):
                objects[name] = list(p)
                break
    return {"bounds": list(bench.bounds), "home": home, "areas": areas, "objects": objects,
            "step_size": bench.step_size}


def generated_tables(n_tables: int = 12, seed: int = 0) -> list[dict[str, Any]]:
    """``n_tables`` random tables (see the module docstring), the same for the same
    ``seed``; their colour sets cycle through every three of :data:`COLOURS` but the
    benchmark's."""
    bench_colours = {a.removesuffix("_area") for a in load_tabletop()[0].area_names}
    sets = [c for c in itertools.combinations(COLOURS, 3) if set(c) != bench_colours]
    rng = random.Random(seed)
    rng.shuffle(sets)
    tables = []
    for k in range(n_tables):
        colours = list(sets[k % len(sets)])
        rng.shuffle(colours)
        tables.append(_table(rng, (colours[0], colours[1], colours[2])))
    return tables


def _pretty(name: str) -> str:
    return name.replace("_", " ")


def generated_tasks(n_tables: int = 12, seed: int = 0) -> list[TabletopTaskSpec]:
    """The tasks of :func:`generated_tables` (``n_tables``, ``seed``), per table in
    :data:`FAMILIES` order; none with a benchmark task's text or goal.

    Per table: each object over an area not of its colour and over its own
    (``place_one``), two objects of different colours over a third colour's area
    (``place_two``), all boxes / all cylinders over each area (``place_shape``), every
    object over its colour's area (``by_colour``).
    """
    _, bench_tasks = load_tabletop()
    bench_texts = {str(t.get("text", "")).strip().lower() for t in bench_tasks.values()}
    bench_goals = {frozenset(t.get("goal", ())) for t in bench_tasks.values()}
    rng = random.Random(f"tasks:{seed}")
    specs: list[TabletopTaskSpec] = []
    for k, table in enumerate(generated_tables(n_tables, seed)):
        areas = list(table["areas"])
        objects = list(table["objects"])
        candidates: list[tuple[str, str, str, tuple[str, ...]]] = []
        for o in objects:
            area = rng.choice([a for a in areas if not a.startswith(o.split("_")[0])])
            for a in (area, f"{o.split('_')[0]}_area"):
                candidates.append((f"place_one/{o}/{a}", "place_one",
                                   f"Place {_pretty(o)} over {_pretty(a)}.", (f"{o}_in_{a}",)))
        for a in areas:
            pair = rng.sample([o for o in objects if not a.startswith(o.split("_")[0])], 2)
            if pair[0].split("_")[0] != pair[1].split("_")[0]:
                candidates.append((f"place_two/{pair[0]}/{pair[1]}/{a}", "place_two",
                                   f"Place {_pretty(pair[0])} and {_pretty(pair[1])} over "
                                   f"{_pretty(a)}.", tuple(f"{o}_in_{a}" for o in pair)))
        for shape in _SHAPES:
            for a in areas:
                goal = tuple(f"{o}_in_{a}" for o in objects if o.endswith(f"_{shape}"))
                candidates.append((f"place_shape/{shape}/{a}", "place_shape",
                                   f"Place all {shape}es over {_pretty(a)}." if shape == "box"
                                   else f"Place all {shape}s over {_pretty(a)}.", goal))
        goal = tuple(f"{o}_in_{o.split('_')[0]}_area" for o in objects)
        candidates.append(("by_colour", "by_colour",
                           "Place every object over the area of its color.", goal))
        for name, family, text, goal in candidates:
            if text.strip().lower() in bench_texts or frozenset(goal) in bench_goals:
                continue
            specs.append(TabletopTaskSpec(f"t{k}/{name}", family, text, goal, table))
    return specs
