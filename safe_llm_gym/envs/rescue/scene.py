"""The rescue map: bounds, walls, named regions, start pose, robot and planner settings.

Contents:

* :class:`RescueScene` -- a validated map; :meth:`RescueScene.from_mapping` builds one from
  YAML data, :func:`load_scene` finds one by name in the catalog (``envs/rescue.yaml``,
  section ``scenes``), in a ``.yaml`` file, or takes a mapping (the finding is
  :mod:`safe_llm_gym.catalog.scenes`', shared with PointMaze; errors are its
  :class:`~safe_llm_gym.catalog.SceneError`).
* :func:`region_ap` -- the AP of a region (``"Area1"`` -> ``"in_area1"``) and
  :func:`goto_ap` -- the event AP of going there (``"go_to_area1"``).

Schema of one scene (all lengths in metres, angles in radians)::

    bounds: [0, 0, 10, 8]              # xmin, ymin, xmax, ymax; the outside is a wall
    start: [1.0, 7.0, -1.57]           # x, y[, theta] of the robot at reset
    task: Cover Area1 and Area2        # the task text handed to planners
    targets: [Area1, Area2]            # regions the task must cover (reach)
    regions:                           # name -> [xmin, ymin, xmax, ymax]; action order
      Base: [0.5, 0.5, 2.0, 2.0]
    walls:                             # list of [xmin, ymin, xmax, ymax]
      - [2.8, 2.8, 7.0, 3.1]
    robot: {radius: 0.15, max_speed: 0.5, max_turn_rate: 2.0, dt: 0.2}   # optional
    planner: {resolution: 0.1, avoid_margin: 0.05}                       # optional

Example:
    >>> scene = load_scene("fig5")
    >>> scene.region_names
    ('Base', 'Tool', 'Area1', 'Area2')
    >>> region_ap("Area1"), goto_ap("Area1")
    ('in_area1', 'go_to_area1')
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from safe_llm_gym.catalog import (
    NamedRegions,
    SceneError,
    SceneFields,
    load_scene_as,
    scene_fields,
)
from safe_llm_gym.motion import Region

__all__ = ["RescueScene", "SceneError", "goto_ap", "load_scene", "region_ap"]

_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")
_KEYS = {"bounds", "start", "task", "targets", "regions", "walls", "robot", "planner",
         "description"}
_OPTIONS = (("robot", ("radius", "max_speed", "max_turn_rate", "dt")),
            ("planner", ("resolution", "avoid_margin")))


def _ap_word(name: str) -> str:
    return re.sub(r"[^a-z0-9]+", "_", name.lower()).strip("_")


def region_ap(name: str) -> str:
    """The state AP that holds while the robot's centre is in region ``name``."""
    return f"in_{_ap_word(name)}"


def goto_ap(name: str) -> str:
    """The event AP of the action "Go to ``name``"."""
    return f"go_to_{_ap_word(name)}"


@dataclass(frozen=True)
class RescueScene(NamedRegions):
    """A validated rescue map (see the module docstring for the YAML schema)."""

    bounds: tuple[float, float, float, float]
    regions: tuple[Region, ...]
    walls: tuple[Region, ...]
    start: tuple[float, float, float]
    task: str = "Cover Area1 and Area2"
    targets: tuple[str, ...] = ()
    robot: Mapping[str, float] = field(default_factory=dict)
    planner: Mapping[str, float] = field(default_factory=dict)
    source: str = ""

    @classmethod
    def from_mapping(cls, data: Mapping[str, Any], source: str = "<scene>") -> RescueScene:
        """Validate YAML data; errors name ``file:line:column`` when ``data`` carries them.

        :param data: the scene (schema in the module docstring).
        :param source: where it comes from, for data without positions.
        :returns: the scene.
        :raises SceneError: a missing, unknown or malformed field, or a start or region
            centre inside a wall or too close to the bounds.
        """
        fields = scene_fields(data, source, _KEYS)
        if "bounds" not in data or "regions" not in data:
            raise fields.error(None, "a scene needs 'bounds' and 'regions'")
        bounds = _bounds(fields)
        regions = _regions(fields)
        walls_data = data.get("walls", [])
        if not isinstance(walls_data, list):
            raise fields.error("walls", f"walls must be a list of [xmin, ymin, xmax, ymax], "
                                        f"got {walls_data!r}")
        walls = [fields.rectangle(v, "walls", f"wall{k + 1}") for k, v in enumerate(walls_data)]
        s = fields.numbers(data.get("start", list(regions[0].center)), (2, 3), "start",
                           "start ([x, y] or [x, y, theta])")
        task = data.get("task", "")
        if not isinstance(task, str):
            raise fields.error("task", f"task must be a string, got {task!r}")
        targets = data.get("targets", [])
        if not isinstance(targets, list) or not all(t in data["regions"] for t in targets):
            raise fields.error("targets", f"targets must be a list of region names (known: "
                                          f"{', '.join(data['regions'])}), got {targets!r}")
        robot, planner = (_options(fields, key, allowed) for key, allowed in _OPTIONS)
        scene = cls(bounds, tuple(regions), tuple(walls),
                    (s[0], s[1], s[2] if len(s) == 3 else 0.0), task, tuple(targets),
                    robot, planner, source)
        scene._check_geometry(fields.where)
        return scene

    def _check_geometry(self, where: Callable[[str], str]) -> None:
        radius = self.robot.get("radius", 0.15)
        xmin, ymin, xmax, ymax = self.bounds
        points = [("start", self.start[:2], "start")]
        points += [(f"the centre of region {r.name!r}", r.center, "regions") for r in self.regions]
        for what, (x, y), key in points:
            if not (xmin + radius < x < xmax - radius and ymin + radius < y < ymax - radius):
                raise SceneError(f"{where(key)}: {what} {(x, y)} is not inside the bounds "
                                 f"{self.bounds} by more than the robot radius {radius}")
            for wall in self.walls:
                if wall.distance(x, y) <= radius:
                    raise SceneError(f"{where(key)}: {what} {(x, y)} is within the robot radius "
                                     f"{radius} of {wall.name} {wall.as_tuple()}")


def _bounds(fields: SceneFields) -> tuple[float, float, float, float]:
    """The scene's ``bounds``, checked to be a non-empty rectangle."""
    b = fields.numbers(fields.data["bounds"], (4,), "bounds", "bounds ([xmin, ymin, xmax, ymax])")
    if not (b[0] < b[2] and b[1] < b[3]):
        raise fields.error("bounds", f"bounds must satisfy xmin < xmax and ymin < ymax, got {b}")
    return (b[0], b[1], b[2], b[3])


def _regions(fields: SceneFields) -> list[Region]:
    """The scene's ``regions``, in order, with names that map to distinct APs."""
    regions_data = fields.data["regions"]
    if not isinstance(regions_data, Mapping) or not regions_data:
        raise fields.error("regions", "regions must be a non-empty mapping name -> "
                                      "[xmin, ymin, xmax, ymax]")
    regions = []
    aps: dict[str, str] = {}
    for name, value in regions_data.items():
        if not isinstance(name, str) or not _NAME.match(name):
            raise fields.error(name, f"region name {name!r} must start with a letter and "
                                     "contain only letters, digits and '_'", regions_data)
        ap = region_ap(name)
        if ap in aps:
            raise fields.error(name, f"regions {aps[ap]!r} and {name!r} both map to the AP "
                                     f"{ap!r}; rename one", regions_data)
        aps[ap] = name
        regions.append(fields.rectangle(value, name, name, regions_data))
    return regions


def _options(fields: SceneFields, key: str, allowed: tuple[str, ...]) -> dict[str, float]:
    """The ``robot`` or ``planner`` settings: known names, non-negative numbers."""
    value = fields.data.get(key, {})
    if not isinstance(value, Mapping):
        raise fields.error(key, f"{key} must be a mapping, got {value!r}")
    for k, v in value.items():
        if k not in allowed:
            raise fields.error(k, f"unknown {key} setting {k!r}; expected one of "
                                  f"{', '.join(allowed)}", value)
        if isinstance(v, bool) or not isinstance(v, int | float) or not v >= 0:
            raise fields.error(k, f"{key}.{k} must be a non-negative number, got {v!r}", value)
    return {k: float(v) for k, v in value.items()}


def load_scene(scene: str | Path | Mapping[str, Any] | RescueScene = "fig5") -> RescueScene:
    """A scene by catalog name (``envs/rescue.yaml`` ``scenes:``), ``.yaml`` path, or mapping.

    A path may end in ``:name`` to pick a scene from a file with a ``scenes:`` section.

    :raises SceneError: unknown name, unreadable file, or invalid content.
    """
    return load_scene_as(scene, RescueScene, RescueScene.from_mapping, "rescue.yaml", "rescue")
