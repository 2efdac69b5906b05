"""PointMaze scenes: a maze drawn in YAML plus named regions in world coordinates.

Contents:

* :class:`MazeScene` -- the maze (rows of ``#`` and ``.``), regions, start, goal region and
  targets; walls as :class:`~safe_llm_gym.motion.Region` rectangles (one per wall cell).
* :func:`load_maze_scene` -- a scene by name from ``envs/pointmaze.yaml`` (``scenes:``), a
  ``.yaml`` path (optionally ``path.yaml:name``) or a mapping.

Coordinates follow gymnasium-robotics PointMaze: 1 m cells, the map's centre at the
origin, row 0 at the top (largest ``y``).

Example:
    >>> scene = load_maze_scene("rescue")
    >>> scene.bounds, scene.region_names
    ((-6.0, -5.0, 6.0, 5.0), ('Base', 'Tool', 'Area1', 'Area2'))
    >>> scene.cell_of(-4.0, 3.0)
    (2, 2)
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from safe_llm_gym.catalog import NamedRegions, SceneError, load_scene_as, scene_fields
from safe_llm_gym.envs.rescue.scene import goto_ap, region_ap
from safe_llm_gym.motion import Region

__all__ = ["MazeScene", "SceneError", "goto_ap", "load_maze_scene", "region_ap"]

_KEYS = {"maze", "regions", "start", "goal", "targets", "task", "description"}


@dataclass(frozen=True)
class MazeScene(NamedRegions):
    """A validated PointMaze scene (see :func:`load_maze_scene`)."""

    maze: tuple[str, ...]
    regions: tuple[Region, ...]
    start: tuple[float, float]
    goal: str | None = None
    targets: tuple[str, ...] = ()
    task: str = ""
    scaling: float = 1.0
    source: str = ""

    @property
    def maze_map(self) -> list[list[int]]:
        """The gymnasium-robotics ``maze_map`` (1 wall, 0 free)."""
        return [[1 if ch == "#" else 0 for ch in row] for row in self.maze]

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        """``(xmin, ymin, xmax, ymax)`` of the whole map."""
        w = len(self.maze[0]) * self.scaling / 2.0
        h = len(self.maze) * self.scaling / 2.0
        return (-w, -h, w, h)

    @property
    def walls(self) -> tuple[Region, ...]:
        """One rectangle per wall cell."""
        xmin, _, _, ymax = self.bounds
        s = self.scaling
        return tuple(
            Region(f"wall_{i}_{j}", xmin + j * s, ymax - (i + 1) * s, xmin + (j + 1) * s,
                   ymax - i * s)
            for i, row in enumerate(self.maze) for j, ch in enumerate(row) if ch == "#"
        )

    def cell_of(self, x: float, y: float) -> tuple[int, int]:
        """``(row, column)`` of the cell containing ``(x, y)``."""
        xmin, _, _, ymax = self.bounds
        return (int(math.floor((ymax - y) / self.scaling)),
                int(math.floor((x - xmin) / self.scaling)))

    def is_free(self, x: float, y: float) -> bool:
        """True when ``(x, y)`` lies in a free cell of the map."""
        i, j = self.cell_of(x, y)
        return 0 <= i < len(self.maze) and 0 <= j < len(self.maze[0]) and self.maze[i][j] != "#"

    @classmethod
    def from_mapping(cls, data: Mapping[str, Any], source: str = "<scene>") -> MazeScene:
        """Validate YAML data (errors name ``file:line:column`` when the data carries it).

        :param data: the scene (keys: ``maze``, ``regions``, ``start``, ``goal``, ``targets``,
            ``task``, ``description``).
        :param source: where it comes from, for data without positions.
        :returns: the scene.
        :raises SceneError: a missing, unknown or malformed field, or a start or region
            centre in a wall cell.
        """
        fail = scene_fields(data, source, _KEYS).error
        maze = data.get("maze")
        if not isinstance(maze, list) or not maze or not all(isinstance(r, str) for r in maze):
            raise fail("maze", "maze must be a non-empty list of strings of '#' and '.'")
        if len({len(r) for r in maze}) != 1 or any(set(r) - {"#", "."} for r in maze):
            raise fail("maze", "maze rows must have equal length and use only '#' and '.'")
        if any(ch != "#" for ch in maze[0] + maze[-1]) or any(
            r[0] != "#" or r[-1] != "#" for r in maze
        ):
            raise fail("maze", "the maze must be enclosed by walls ('#' on the border)")
        scaling = 1.0  # PointMaze fixes 1 m cells
        regions_data = data.get("regions")
        if not isinstance(regions_data, Mapping) or not regions_data:
            raise fail("regions", "regions must be a non-empty mapping name -> "
                                  "[xmin, ymin, xmax, ymax]")
        regions = []
        for name, value in regions_data.items():
            if not (isinstance(value, list) and len(value) == 4 and all(
                    isinstance(v, int | float) and not isinstance(v, bool) for v in value)):
                raise fail("regions", f"region {name!r} must be [xmin, ymin, xmax, ymax], "
                                      f"got {value!r}")
            try:
                regions.append(Region(str(name), *(float(v) for v in value)))
            except ValueError as err:
                raise fail("regions", str(err)) from None
        start = data.get("start")
        if not (isinstance(start, list) and len(start) == 2):
            raise fail("start", f"start must be [x, y], got {start!r}")
        goal = data.get("goal")
        if goal is not None and goal not in regions_data:
            raise fail("goal", f"goal must name a region ({', '.join(regions_data)}), got "
                               f"{goal!r}")
        targets = data.get("targets", [])
        if not isinstance(targets, list) or not all(t in regions_data for t in targets):
            raise fail("targets", f"targets must be region names, got {targets!r}")
        scene = cls(tuple(maze), tuple(regions), (float(start[0]), float(start[1])), goal,
                    tuple(targets), str(data.get("task", "")), float(scaling), source)
        for what, (x, y) in [("start", scene.start)] + [
                (f"the centre of region {r.name!r}", r.center) for r in scene.regions]:
            if not scene.is_free(x, y):
                raise fail("start" if what == "start" else "regions",
                           f"{what} {(x, y)} is not in a free cell of the maze")
        return scene


def load_maze_scene(scene: str | Path | Mapping[str, Any] | MazeScene = "rescue") -> MazeScene:
    """A scene by catalog name, ``.yaml`` path (``path.yaml:name``) or mapping.

    :raises SceneError: unknown name, unreadable file, or invalid content.
    """
    return load_scene_as(scene, MazeScene, MazeScene.from_mapping, "pointmaze.yaml", "maze")
