"""8-connected grid A* with robot-radius inflation and wall-safe path shortcutting.

Contents:

* :class:`GridPlanner` -- plans collision-free polylines in an axis-aligned 2-D world with
  rectangular walls, avoiding extra rectangular regions given per query (the obstacles
  FindObstacle reports).

Guarantee (what the tests check): every segment of a returned path keeps a Euclidean
clearance ``> robot_radius`` from every wall and from the outer bounds, and ``>
avoid_margin`` from every avoid region (with ``avoid_margin = 0`` the path never touches a
closed avoid region). Completeness: whenever the start and goal connect through the
8-connected graph of *free cells* (cells whose whole closed square has that clearance),
a path is returned; ``None`` means no such connection and no free straight segment.

Example:
    >>> from safe_llm_gym.motion import Region
    >>> planner = GridPlanner((0, 0, 4, 4), walls=[Region("wall", 1.9, 0, 2.1, 3)],
    ...                       resolution=0.1)
    >>> path = planner.plan((1, 1), (3, 1))
    >>> path[0], path[-1]
    ((1.0, 1.0), (3.0, 1.0))
    >>> planner.path_is_free(path)
    True
    >>> planner.plan((1, 1), (3, 1), avoid=[Region("area", 0, 3.2, 4, 4)]) is None
    True
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Iterable, Sequence

import numpy as np
from numpy.typing import NDArray

from safe_llm_gym.motion.geometry import (
    Point,
    Region,
    regions_array,
    segment_rect_distance,
)

__all__ = ["GridPlanner"]

_EPS = 1e-9
_SQRT2 = math.sqrt(2.0)


def _as_point(value: Sequence[float], what: str) -> Point:
    try:
        x, y = (float(v) for v in value)
    except (TypeError, ValueError):
        raise TypeError(f"{what} must be a pair of numbers (x, y), got {value!r}") from None
    if not (math.isfinite(x) and math.isfinite(y)):
        raise ValueError(f"{what} must be finite, got {value!r}")
    return (x, y)


class GridPlanner:
    """Grid A* planner over an axis-aligned world with rectangular walls.

    :param bounds: ``(xmin, ymin, xmax, ymax)`` of the world; the outside is a wall.
    :param walls: rectangles the robot's body must never touch.
    :param resolution: target cell size in metres; the actual cell size is adjusted so an
        integer number of cells fills the bounds exactly (see :attr:`cell_size`).
    :param robot_radius: the robot's radius; walls and bounds are inflated by it.
    :param avoid_margin: clearance kept from avoid regions (the robot's *centre* decides
        region membership, so 0 is exact; a positive margin absorbs tracking error).
    :param smooth: shortcut the grid path into few straight segments (each checked exactly).

    :raises ValueError: empty bounds, non-positive resolution, negative radius or margin.
    :raises TypeError: a wall is not a :class:`Region`.
    """

    def __init__(
        self,
        bounds: Sequence[float],
        walls: Iterable[Region] = (),
        resolution: float = 0.05,
        robot_radius: float = 0.0,
        avoid_margin: float = 0.0,
        smooth: bool = True,
    ) -> None:
        try:
            xmin, ymin, xmax, ymax = (float(b) for b in bounds)
        except (TypeError, ValueError):
            raise TypeError(
                f"bounds must be (xmin, ymin, xmax, ymax) numbers, got {bounds!r}"
            ) from None
        if not (xmin < xmax and ymin < ymax):
            raise ValueError(f"bounds must satisfy xmin < xmax and ymin < ymax, got {bounds!r}")
        if not (resolution > 0 and math.isfinite(resolution)):
            raise ValueError(f"resolution must be a positive number, got {resolution!r}")
        if not robot_radius >= 0:
            raise ValueError(f"robot_radius must be >= 0, got {robot_radius!r}")
        if not avoid_margin >= 0:
            raise ValueError(f"avoid_margin must be >= 0, got {avoid_margin!r}")
        self.bounds = (xmin, ymin, xmax, ymax)
        self.walls: tuple[Region, ...] = tuple(walls)
        self._wall_rects = regions_array(self.walls)
        self.robot_radius = float(robot_radius)
        self.avoid_margin = float(avoid_margin)
        self.smooth = bool(smooth)
        self.nx = max(1, round((xmax - xmin) / resolution))
        self.ny = max(1, round((ymax - ymin) / resolution))
        self.cell_size = ((xmax - xmin) / self.nx, (ymax - ymin) / self.ny)
        self.resolution = float(resolution)
        cx = xmin + (np.arange(self.nx) + 0.5) * self.cell_size[0]
        cy = ymin + (np.arange(self.ny) + 0.5) * self.cell_size[1]
        # cell arrays indexed [i, j] with i along x, j along y
        self._cx, self._cy = np.meshgrid(cx, cy, indexing="ij")
        self._xs: list[float] = cx.tolist()
        self._ys: list[float] = cy.tolist()
        self._wall_free = self._clear_cells(self._wall_rects, self.robot_radius)
        if self.robot_radius > 0:  # the outside is a wall too: keep > radius from the bounds
            hx, hy = self.cell_size[0] / 2.0, self.cell_size[1] / 2.0
            r = self.robot_radius + _EPS
            self._wall_free &= (self._cx - hx > xmin + r) & (self._cx + hx < xmax - r)
            self._wall_free &= (self._cy - hy > ymin + r) & (self._cy + hy < ymax - r)
        self._cache_key: tuple[Region, ...] | None = None
        self._cache_mask: NDArray[np.bool_] | None = None
        self._obstacle_key: bytes | None = None
        self._obstacle_value = (self._wall_rects, np.zeros(0))

    # ------------------------------------------------------------------ cells
    def _clear_cells(self, rects: NDArray[np.float64], clearance: float) -> NDArray[np.bool_]:
        """Mask of cells whose closed square is farther than ``clearance`` from all rects."""
        free = np.ones((self.nx, self.ny), dtype=bool)
        hx, hy = self.cell_size[0] / 2.0, self.cell_size[1] / 2.0
        for x0, y0, x1, y1 in rects:
            dx = np.maximum(np.maximum(x0 - (self._cx + hx), (self._cx - hx) - x1), 0.0)
            dy = np.maximum(np.maximum(y0 - (self._cy + hy), (self._cy - hy) - y1), 0.0)
            free &= np.hypot(dx, dy) > clearance + _EPS
        return free

    def cell_center(self, i: int, j: int) -> Point:
        """Centre of cell ``(i, j)`` (``i`` along x, ``j`` along y)."""
        return (float(self._cx[i, j]), float(self._cy[i, j]))

    def cell_of(self, x: float, y: float) -> tuple[int, int]:
        """The cell containing ``(x, y)`` (clamped to the grid)."""
        xmin, ymin = self.bounds[0], self.bounds[1]
        i = int(math.floor((x - xmin) / self.cell_size[0]))
        j = int(math.floor((y - ymin) / self.cell_size[1]))
        return (min(max(i, 0), self.nx - 1), min(max(j, 0), self.ny - 1))

    def free_mask(self, avoid: Iterable[Region] = ()) -> NDArray[np.bool_]:
        """Boolean ``(nx, ny)`` mask of free cells given the avoid regions (a copy)."""
        return self._free_mask(tuple(avoid)).copy()

    def _free_mask(self, avoid: tuple[Region, ...]) -> NDArray[np.bool_]:
        if avoid != self._cache_key or self._cache_mask is None:
            mask = self._wall_free
            if avoid:
                mask = mask & self._clear_cells(regions_array(avoid), self.avoid_margin)
            self._cache_key, self._cache_mask = avoid, mask
        return self._cache_mask

    # ------------------------------------------------------------ continuous
    def point_is_free(self, point: Sequence[float], avoid: Iterable[Region] = ()) -> bool:
        """True when a robot centred at ``point`` keeps the required clearances."""
        x, y = _as_point(point, "point")
        return self._segment_free((x, y), (x, y), regions_array(avoid))

    def segment_is_free(
        self, p: Sequence[float], q: Sequence[float], avoid: Iterable[Region] = ()
    ) -> bool:
        """True when the straight motion ``p`` -> ``q`` keeps the required clearances."""
        return self._segment_free(_as_point(p, "p"), _as_point(q, "q"), regions_array(avoid))

    def path_is_free(
        self, path: Sequence[Sequence[float]], avoid: Iterable[Region] = ()
    ) -> bool:
        """True when every segment of ``path`` is free (see :meth:`segment_is_free`)."""
        rects = regions_array(avoid)
        points = [_as_point(p, "path point") for p in path]
        if len(points) == 1:
            return self._segment_free(points[0], points[0], rects)
        pairs = zip(points, points[1:], strict=False)
        return all(self._segment_free(a, b, rects) for a, b in pairs)

    def _segment_free(self, p: Point, q: Point, avoid_rects: NDArray[np.float64]) -> bool:
        xmin, ymin, xmax, ymax = self.bounds
        r = self.robot_radius
        for x, y in (p, q):  # the shrunk bounds are convex: the end points decide
            if r > 0 and not (xmin + r < x < xmax - r and ymin + r < y < ymax - r):
                return False
            if not (xmin - _EPS <= x <= xmax + _EPS and ymin - _EPS <= y <= ymax + _EPS):
                return False
        rects, clearance = self._obstacles(avoid_rects)
        if not len(rects):
            return True
        # cheap rejection: rectangles farther than their clearance from the segment's box
        lo_x, hi_x = min(p[0], q[0]), max(p[0], q[0])
        lo_y, hi_y = min(p[1], q[1]), max(p[1], q[1])
        near = ((rects[:, 0] - clearance <= hi_x) & (rects[:, 2] + clearance >= lo_x)
                & (rects[:, 1] - clearance <= hi_y) & (rects[:, 3] + clearance >= lo_y))
        if not near.any():
            return True
        dist = segment_rect_distance(p, q, rects[near])
        return bool(np.all(dist > clearance[near]))

    def _obstacles(
        self, avoid_rects: NDArray[np.float64]
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Walls and avoid regions stacked, with the clearance each must keep (+ eps)."""
        key = avoid_rects.tobytes()
        if key != self._obstacle_key:
            rects = np.concatenate([self._wall_rects, avoid_rects])
            clearance = np.concatenate([
                np.full(len(self._wall_rects), self.robot_radius + _EPS),
                np.full(len(avoid_rects), self.avoid_margin + _EPS),
            ])
            self._obstacle_key, self._obstacle_value = key, (rects, clearance)
        return self._obstacle_value

    # ------------------------------------------------------------------ plan
    def plan(
        self,
        start: Sequence[float],
        goal: Sequence[float],
        avoid: Iterable[Region] = (),
    ) -> list[Point] | None:
        """A collision-free polyline from ``start`` to ``goal``, or ``None``.

        :param start: the robot's position ``(x, y)``.
        :param goal: the target position ``(x, y)``.
        :param avoid: regions the path must not touch (kept ``> avoid_margin`` away).
        :returns: ``[start, ..., goal]`` (exact end points), or ``None`` when the start or
            goal is not free or no connection exists.
        """
        s = _as_point(start, "start")
        g = _as_point(goal, "goal")
        avoid_t = tuple(avoid)
        avoid_rects = regions_array(avoid_t)
        if not (self._segment_free(s, s, avoid_rects) and self._segment_free(g, g, avoid_rects)):
            return None
        if self._segment_free(s, g, avoid_rects):
            return [s, g]
        free = self._free_mask(avoid_t)
        cells = self._astar(s, g, free, avoid_rects)
        if cells is None:
            return None
        path = [s, *(self.cell_center(i, j) for i, j in cells), g]
        if self.smooth:
            path = self._shortcut(path, avoid_rects)
        return path

    def _connectors(
        self, point: Point, free: NDArray[np.bool_], avoid_rects: NDArray[np.float64]
    ) -> list[tuple[int, int, float]]:
        """Free cells near ``point`` reachable from it by a free straight segment."""
        ci, cj = self.cell_of(*point)
        if free[ci, cj]:  # the segment to its own cell's centre stays inside a free square
            return [(ci, cj, math.dist(point, self.cell_center(ci, cj)))]
        reach = 1 + math.ceil(
            (self.robot_radius + self.avoid_margin) / min(self.cell_size)
        )
        out = []
        for i in range(max(ci - reach, 0), min(ci + reach + 1, self.nx)):
            for j in range(max(cj - reach, 0), min(cj + reach + 1, self.ny)):
                if free[i, j]:
                    c = self.cell_center(i, j)
                    if self._segment_free(point, c, avoid_rects):
                        out.append((i, j, math.dist(point, c)))
        return out

    def _astar(
        self, s: Point, g: Point, free: NDArray[np.bool_], avoid_rects: NDArray[np.float64]
    ) -> list[tuple[int, int]] | None:
        ny = self.ny
        sx, sy = self.cell_size
        diag = math.hypot(sx, sy)
        moves = [(1, 0, sx), (-1, 0, sx), (0, 1, sy), (0, -1, sy),
                 (1, 1, diag), (1, -1, diag), (-1, 1, diag), (-1, -1, diag)]
        goal_cost = {i * ny + j: d for i, j, d in self._connectors(g, free, avoid_rects)}
        if not goal_cost:
            return None
        gx, gy = g
        xs, ys = self._xs, self._ys

        def h(i: int, j: int) -> float:
            return math.hypot(xs[i] - gx, ys[j] - gy)

        best: dict[int, float] = {}
        parent: dict[int, int] = {}
        heap: list[tuple[float, float, int]] = []
        for i, j, d in self._connectors(s, free, avoid_rects):
            k = i * ny + j
            if d < best.get(k, math.inf):
                best[k] = d
                parent[k] = -1
                heapq.heappush(heap, (d + h(i, j), d, k))
        goal_node = -2
        closed: set[int] = set()
        free_flat = free.ravel()
        nx = self.nx
        while heap:
            _, cost, k = heapq.heappop(heap)
            if k == goal_node:
                break
            if k in closed:
                continue
            closed.add(k)
            if k in goal_cost:
                total = cost + goal_cost[k]
                if total < best.get(goal_node, math.inf):
                    best[goal_node] = total
                    parent[goal_node] = k
                    heapq.heappush(heap, (total, total, goal_node))
            i, j = divmod(k, ny)
            for di, dj, step in moves:
                a, b = i + di, j + dj
                if a < 0 or b < 0 or a >= nx or b >= ny:
                    continue
                nk = a * ny + b
                if not free_flat[nk] or nk in closed:
                    continue
                new = cost + step
                if new < best.get(nk, math.inf):
                    best[nk] = new
                    parent[nk] = k
                    heapq.heappush(heap, (new + h(a, b), new, nk))
        else:
            return None
        cells = []
        k = parent[goal_node]
        while k != -1:
            cells.append(divmod(k, ny))
            k = parent[k]
        cells.reverse()
        return cells

    def _shortcut(self, path: list[Point], avoid_rects: NDArray[np.float64]) -> list[Point]:
        """Greedy forward shortcutting; every kept segment is checked exactly."""
        out = [path[0]]
        i = 0
        while i < len(path) - 1:
            j = i + 1
            while j + 1 < len(path) and self._segment_free(path[i], path[j + 1], avoid_rects):
                j += 1
            out.append(path[j])
            i = j
        return out
