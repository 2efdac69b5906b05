"""Planar geometry for the motion layer: axis-aligned regions and exact clearance tests.

Contents:

* :class:`Region` -- a named, closed, axis-aligned rectangle (a wall, a room, an area).
* :func:`regions_array` -- pack regions into an ``(n, 4)`` array for the vectorised tests.
* :func:`point_rect_distance` -- Euclidean distance from a point to each rectangle.
* :func:`segment_rect_distance` -- Euclidean distance from a segment to each rectangle
  (0 where they intersect).

All rectangles are *closed*: a point on the boundary is inside. Clearance tests in the
planner are strict (``distance > margin``), so a path never touches a closed region.

Example:
    >>> area = Region("area1", 0.0, 0.0, 1.0, 1.0)
    >>> area.contains(1.0, 0.5), area.contains(1.01, 0.5)
    (True, False)
    >>> float(segment_rect_distance((2.0, -1.0), (2.0, 3.0), regions_array([area]))[0])
    1.0
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

__all__ = [
    "Point",
    "Region",
    "point_rect_distance",
    "regions_array",
    "segment_intersects_rect",
    "segment_rect_distance",
    "segment_rect_distance_1",
]

Point = tuple[float, float]


@dataclass(frozen=True)
class Region:
    """A named, closed, axis-aligned rectangle ``[xmin, xmax] x [ymin, ymax]``.

    :param name: the region's name (e.g. ``"Area1"``); used in labels and messages.
    :param xmin: the left edge; ``xmin < xmax``.
    :param ymin: the bottom edge; ``ymin < ymax``.
    :param xmax: the right edge.
    :param ymax: the top edge.
    :raises ValueError: a coordinate is not finite or the rectangle is empty.

    Example:
        >>> r = Region("tool", 1, 2, 3, 5)
        >>> r.center, r.width, r.height
        ((2.0, 3.5), 2.0, 3.0)
        >>> r.distance(0.0, 2.0)
        1.0
    """

    name: str
    xmin: float
    ymin: float
    xmax: float
    ymax: float

    def __post_init__(self) -> None:
        if not isinstance(self.name, str):
            raise TypeError(f"Region name must be a str, got {type(self.name).__name__}")
        for field in ("xmin", "ymin", "xmax", "ymax"):
            value = getattr(self, field)
            if isinstance(value, bool) or not isinstance(value, int | float | np.number):
                raise TypeError(
                    f"Region {self.name!r}: {field} must be a number, got {value!r}"
                )
            if not math.isfinite(float(value)):
                raise ValueError(f"Region {self.name!r}: {field} must be finite, got {value}")
            object.__setattr__(self, field, float(value))
        if not (self.xmin < self.xmax and self.ymin < self.ymax):
            raise ValueError(
                f"Region {self.name!r} is empty: expected xmin < xmax and ymin < ymax, got "
                f"x=[{self.xmin}, {self.xmax}], y=[{self.ymin}, {self.ymax}]"
            )

    @property
    def center(self) -> Point:
        """The rectangle's centre ``(x, y)``."""
        return ((self.xmin + self.xmax) / 2.0, (self.ymin + self.ymax) / 2.0)

    @property
    def width(self) -> float:
        """``xmax - xmin``."""
        return self.xmax - self.xmin

    @property
    def height(self) -> float:
        """``ymax - ymin``."""
        return self.ymax - self.ymin

    def contains(self, x: float, y: float) -> bool:
        """True when ``(x, y)`` lies in the closed rectangle."""
        return self.xmin <= x <= self.xmax and self.ymin <= y <= self.ymax

    def distance(self, x: float, y: float) -> float:
        """Euclidean distance from ``(x, y)`` to the rectangle (0 inside)."""
        dx = max(self.xmin - x, 0.0, x - self.xmax)
        dy = max(self.ymin - y, 0.0, y - self.ymax)
        return math.hypot(dx, dy)

    def inflated(self, margin: float) -> Region:
        """The bounding box of the rectangle grown by ``margin`` on every side."""
        return Region(
            self.name, self.xmin - margin, self.ymin - margin, self.xmax + margin,
            self.ymax + margin,
        )

    def as_tuple(self) -> tuple[float, float, float, float]:
        """``(xmin, ymin, xmax, ymax)``."""
        return (self.xmin, self.ymin, self.xmax, self.ymax)


def regions_array(regions: Iterable[Region]) -> NDArray[np.float64]:
    """Pack regions into a float array of shape ``(n, 4)``: ``xmin, ymin, xmax, ymax``.

    :raises TypeError: an element is not a :class:`Region`.
    """
    rows = []
    for region in regions:
        if not isinstance(region, Region):
            raise TypeError(f"expected Region objects, got {type(region).__name__}: {region!r}")
        rows.append(region.as_tuple())
    return np.asarray(rows, dtype=np.float64).reshape(len(rows), 4)


def point_rect_distance(x: float, y: float, rects: NDArray[np.float64]) -> NDArray[np.float64]:
    """Distance from the point ``(x, y)`` to each rectangle of ``rects`` (shape ``(n, 4)``)."""
    dx = np.maximum(np.maximum(rects[:, 0] - x, x - rects[:, 2]), 0.0)
    dy = np.maximum(np.maximum(rects[:, 1] - y, y - rects[:, 3]), 0.0)
    return np.hypot(dx, dy)


def segment_intersects_rect(
    p: Sequence[float], q: Sequence[float], rect: Sequence[float]
) -> bool:
    """True when the segment ``p``-``q`` touches the closed rectangle
    ``rect = (xmin, ymin, xmax, ymax)`` (pure Python slab test; fast for a few rectangles).

    >>> segment_intersects_rect((0, 0), (2, 2), (1, 1, 3, 3)), segment_intersects_rect(
    ...     (0, 0), (2, 0), (0, 1, 2, 2))
    (True, False)
    """
    t0, t1 = 0.0, 1.0
    for start, end, lo, hi in ((p[0], q[0], rect[0], rect[2]), (p[1], q[1], rect[1], rect[3])):
        delta = end - start
        if delta == 0.0:
            if start < lo or start > hi:
                return False
            continue
        ta, tb = (lo - start) / delta, (hi - start) / delta
        if ta > tb:
            ta, tb = tb, ta
        t0, t1 = max(t0, ta), min(t1, tb)
        if t0 > t1:
            return False
    return True


def segment_rect_distance_1(
    p: Sequence[float], q: Sequence[float], rect: Sequence[float]
) -> float:
    """Pure-Python :func:`segment_rect_distance` for one rectangle ``(xmin, ymin, xmax, ymax)``.

    >>> segment_rect_distance_1((2.0, -1.0), (2.0, 3.0), (0.0, 0.0, 1.0, 1.0))
    1.0
    """
    if segment_intersects_rect(p, q, rect):
        return 0.0
    x0, y0, x1, y1 = (float(v) for v in rect)
    ax, ay, bx, by = float(p[0]), float(p[1]), float(q[0]), float(q[1])

    def to_rect(x: float, y: float) -> float:
        return math.hypot(max(x0 - x, 0.0, x - x1), max(y0 - y, 0.0, y - y1))

    best = min(to_rect(ax, ay), to_rect(bx, by))
    dx, dy = bx - ax, by - ay
    length2 = dx * dx + dy * dy
    if length2 > 0.0:
        for cx, cy in ((x0, y0), (x1, y0), (x0, y1), (x1, y1)):
            t = min(max(((cx - ax) * dx + (cy - ay) * dy) / length2, 0.0), 1.0)
            best = min(best, math.hypot(cx - (ax + t * dx), cy - (ay + t * dy)))
    return best


def segment_rect_distance(
    p: Sequence[float], q: Sequence[float], rects: NDArray[np.float64]
) -> NDArray[np.float64]:
    """Exact Euclidean distance from the segment ``p``-``q`` to each rectangle.

    Returns 0 for a rectangle the segment intersects (slab test). Otherwise the distance
    between the two disjoint convex sets is attained at a vertex of one of them, so it is
    the minimum over the segment's end points against the rectangle and the rectangle's
    corners against the segment.

    :param p: the segment's first end point.
    :param q: its other end point.
    :param rects: shape ``(n, 4)`` as built by :func:`regions_array`.
    :returns: a float array of shape ``(n,)``.
    """
    n = rects.shape[0]
    if n == 0:
        return np.zeros(0)
    px, py = float(p[0]), float(p[1])
    dx, dy = float(q[0]) - px, float(q[1]) - py
    t0 = np.zeros(n)
    t1 = np.ones(n)
    hit = np.ones(n, dtype=bool)
    for start, delta, lo, hi in ((px, dx, rects[:, 0], rects[:, 2]),
                                 (py, dy, rects[:, 1], rects[:, 3])):
        if delta == 0.0:
            hit &= (lo <= start) & (start <= hi)
        else:
            with np.errstate(over="ignore", divide="ignore"):
                ta = (lo - start) / delta
                tb = (hi - start) / delta
            t0 = np.maximum(t0, np.minimum(ta, tb))
            t1 = np.minimum(t1, np.maximum(ta, tb))
    hit &= t0 <= t1
    dist = np.minimum(point_rect_distance(px, py, rects), point_rect_distance(q[0], q[1], rects))
    # the four corners of every rectangle against the segment, in one vectorised pass
    corner_x = rects[:, [0, 2, 0, 2]]
    corner_y = rects[:, [1, 1, 3, 3]]
    length2 = dx * dx + dy * dy
    if length2 > 0.0:
        t = ((corner_x - px) * dx + (corner_y - py) * dy) / length2
        np.clip(t, 0.0, 1.0, out=t)
        corner = np.hypot(corner_x - (px + t * dx), corner_y - (py + t * dy)).min(axis=1)
        dist = np.minimum(dist, corner)
    return np.where(hit, 0.0, dist)
