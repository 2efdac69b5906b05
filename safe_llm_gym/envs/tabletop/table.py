"""The tabletop model: a table plane with coloured areas and objects, and a Franka gripper.

Contents:

* :class:`Table` -- the static layout (bounds, coloured areas, home, objects' start poses,
  end-effector speed), compiled from the ``table:`` block of ``envs/tabletop.yaml``; it owns
  the AP vocabulary, the skills, the motion layer and the labels.
* :data:`TState` -- the dynamic state ``(ee, holding, positions, found)``, hashable.
* :class:`TableError` (an :class:`~safe_llm_gym.errors.InputError`, so a ``ValueError``).

Skills (the paper's Go/Find/Grab/Place), one Discrete action each:

* ``go_to_<area>``, ``go_to_home``, ``go_to_<object>`` -- the end effector moves across the
  plane at fixed speed along a planned path, **one label per motion step** (every label holds
  the event AP ``go_to_...`` and the state APs at that point, e.g. ``over_red_area``); going
  to an object needs it found;
* ``find_<object>`` -- locate the object (``found_<object>``);
* ``grab_<object>`` -- the end effector must be at the object and the gripper empty;
* ``place_<object>`` -- put the held object down where the end effector is.

State APs: ``over_<area>`` (the end effector is above the area; obstacle-capable),
``holding_<o>``, ``found_<o>``, ``at_<o>`` (the end effector is above ``o``),
``<o>_in_<area>`` (``o`` lies in the area), ``at_home``.

The motion planner is called from exactly one place, :meth:`Table.plan_path`.

Example:
    >>> table = Table.from_dict({"bounds": [0, 0, 1, 1], "home": [0.5, 0.9],
    ...     "areas": {"red_area": [0.6, 0.0, 1.0, 0.4]},
    ...     "objects": {"red_box": [0.1, 0.1]}})
    >>> s = table.initial_state()
    >>> s2, labels, ok, _ = table.run(s, table.action_index("go_to_red_area"))
    >>> ok, len(labels) > 1, "over_red_area" in labels[-1], "go_to_red_area" in labels[0]
    (True, True, True, True)
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Any

from safe_llm_gym.errors import InputError
from safe_llm_gym.motion import GridPlanner, Region

__all__ = ["TState", "Table", "TableError"]

Point = tuple[float, float]
#: (end-effector position, held object index or -1, object positions, found bitmask)
TState = tuple[Point, int, tuple[Point, ...], int]

_NDIGITS = 6


def _pt(x: float, y: float) -> Point:
    return (round(float(x), _NDIGITS), round(float(y), _NDIGITS))


class TableError(InputError):
    """A malformed table description; the message names the entry and the fix."""


class Table:
    """A compiled table layout (static); see the module docstring for the model.

    :param bounds: ``(xmin, ymin, xmax, ymax)`` of the table plane (m).
    :param areas: area name -> ``(xmin, ymin, xmax, ymax)``; names end in ``_area``.
    :param objects: object name -> start position ``(x, y)``.
    :param home: the end effector's home position.
    :param step_size: distance the end effector covers per motion step (speed × dt, m).
    :param resolution: grid resolution of the motion planner (m).
    :param avoid_margin: clearance the planner keeps from obstacle areas (m).
    :raises TableError: a malformed layout (the message names the entry).
    """

    def __init__(
        self,
        bounds: Sequence[float],
        areas: Mapping[str, Sequence[float]],
        objects: Mapping[str, Sequence[float]],
        home: Sequence[float],
        step_size: float = 0.05,
        resolution: float = 0.02,
        avoid_margin: float = 0.01,
    ) -> None:
        if not step_size > 0:
            raise TableError(f"table: step_size must be > 0, got {step_size!r}")
        self.bounds = tuple(float(b) for b in bounds)
        self.areas: dict[str, Region] = {}
        for name, box in areas.items():
            if not name.endswith("_area"):
                raise TableError(f"table area {name!r}: area names end in '_area'")
            try:
                self.areas[name] = Region(name, *(float(v) for v in box))
            except (TypeError, ValueError) as err:
                raise TableError(f"table area {name!r}: {err}") from None
        self.area_names: tuple[str, ...] = tuple(self.areas)
        self.object_names: tuple[str, ...] = tuple(objects)
        if set(self.object_names) & set(self.area_names) or "home" in objects:
            raise TableError("table: object and area names must differ (and not be 'home')")
        self.start_positions: tuple[Point, ...] = tuple(_pt(*objects[o]) for o in objects)
        self.home: Point = _pt(*home)
        self.step_size = float(step_size)
        xmin, ymin, xmax, ymax = self.bounds
        for name, p in [
            ("home", self.home),
            *zip(self.object_names, self.start_positions, strict=True),
        ]:
            if not (xmin <= p[0] <= xmax and ymin <= p[1] <= ymax):
                raise TableError(f"table: {name} at {p} is outside the bounds {self.bounds}")
        self._planner = GridPlanner(self.bounds, resolution=resolution, avoid_margin=avoid_margin)
        self._path_cache: dict[tuple[Point, Point, tuple[str, ...]], list[Point] | None] = {}
        self._areas_cache: dict[Point, tuple[str, ...]] = {}
        self._steps_cache: dict[tuple[Point, ...], list[Point]] = {}
        self._build_actions()
        self._build_vocabulary()

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Table:
        """Compile the ``table:`` mapping.

        Schema::

            bounds: [0.0, 0.0, 1.0, 0.6]           # table plane (m)
            home: [0.5, 0.5]                        # end effector start / home
            step_size: 0.05                         # m per motion step (fixed speed)
            areas: {red_area: [x0, y0, x1, y1], ...}
            objects: {red_box: [x, y], ...}

        :raises TableError: missing keys or malformed entries.
        """
        if not isinstance(data, Mapping):
            raise TableError(f"table: expected a mapping, got {type(data).__name__}")
        missing = [k for k in ("bounds", "areas", "objects", "home") if k not in data]
        if missing:
            raise TableError(f"table: missing key(s) {', '.join(missing)}")
        return cls(
            data["bounds"],
            data["areas"],
            data["objects"],
            data["home"],
            step_size=float(data.get("step_size", 0.05)),
            resolution=float(data.get("resolution", 0.02)),
            avoid_margin=float(data.get("avoid_margin", 0.01)),
        )

    # ------------------------------------------------------------------ vocabulary
    def _build_actions(self) -> None:
        acts: list[tuple[str, str]] = [("go_to", a) for a in self.area_names]
        acts.append(("go_to", "home"))
        acts += [("go_to", o) for o in self.object_names]
        for verb in ("find", "grab", "place"):
            acts += [(verb, o) for o in self.object_names]
        self.actions: tuple[tuple[str, str], ...] = tuple(acts)
        self.action_names: list[str] = [f"{v}_{x}" for v, x in acts]
        self._action_index = {n: i for i, n in enumerate(self.action_names)}

    def action_index(self, name: str) -> int:
        """Index of an action by name (``"go_to_red_area"``; ``"Go to red area"`` too).

        :raises ValueError: no such action (the closest names are suggested).
        """
        key = "_".join(name.strip().lower().replace("<", " ").replace(">", " ").split())
        if key in self._action_index:
            return self._action_index[key]
        import difflib

        close = difflib.get_close_matches(key, self.action_names, n=3)
        hint = f" (closest: {', '.join(close)})" if close else ""
        raise ValueError(f"unknown tabletop action {name!r}{hint}")

    def _build_vocabulary(self) -> None:
        aps = [f"over_{a}" for a in self.area_names]
        aps.append("at_home")
        for o in self.object_names:
            aps += [f"holding_{o}", f"found_{o}", f"at_{o}"]
            aps += [f"{o}_in_{a}" for a in self.area_names]
        self.state_aps: tuple[str, ...] = tuple(sorted(aps))
        self.obstacle_aps: tuple[str, ...] = tuple(f"over_{a}" for a in self.area_names)
        self.propositions: tuple[str, ...] = tuple(sorted(self.action_names)) + self.state_aps
        self._region_of_ap = {f"over_{a}": self.areas[a] for a in self.area_names}

    # ------------------------------------------------------------------ state
    def initial_state(self) -> TState:
        """End effector at home, gripper empty, objects at their start, nothing found."""
        return (self.home, -1, self.start_positions, 0)

    def areas_at(self, p: Point) -> tuple[str, ...]:
        """The areas containing point ``p`` (memoised: points repeat)."""
        hit = self._areas_cache.get(p)
        if hit is None:
            hit = tuple(a for a, r in self.areas.items() if r.contains(p[0], p[1]))
            if len(self._areas_cache) > 100_000:
                self._areas_cache.clear()
            self._areas_cache[p] = hit
        return hit

    def facts(self, s: TState) -> frozenset[str]:
        """The state APs true in ``s``."""
        return self._fixed_facts(s) | self._position_facts(s, s[0])

    def _fixed_facts(self, s: TState) -> frozenset[str]:
        """The state APs that do not depend on the end effector's position."""
        _ee, held, pos, found = s
        out = []
        for k, o in enumerate(self.object_names):
            if found >> k & 1:
                out.append(f"found_{o}")
            if k == held:
                out.append(f"holding_{o}")
            else:
                out += [f"{o}_in_{a}" for a in self.areas_at(pos[k])]
        return frozenset(out)

    def _position_facts(self, s: TState, ee: Point) -> frozenset[str]:
        """The state APs of the end effector at ``ee`` (areas below it, what it is at)."""
        _ee, held, pos, _found = s
        out = [f"over_{a}" for a in self.areas_at(ee)]
        if ee == self.home:
            out.append("at_home")
        for k, o in enumerate(self.object_names):
            if k != held and ee == pos[k]:
                out.append(f"at_{o}")
        return frozenset(out)

    # ------------------------------------------------------------------ motion
    def plan_path(self, start: Point, goal: Point, avoid: Iterable[str]) -> list[Point] | None:
        """The only call into :mod:`safe_llm_gym.motion`: a path avoiding the obstacle APs'
        areas (``over_<area>`` names), cached; None when there is none."""
        key = (start, goal, tuple(sorted(avoid)))
        if key not in self._path_cache:
            regions = [self._region_of_ap[a] for a in key[2] if a in self._region_of_ap]
            path = self._planner.plan(start, goal, avoid=regions)
            self._path_cache[key] = None if path is None else [_pt(*p) for p in path]
        return self._path_cache[key]

    def _steps_along(self, path: Sequence[Point]) -> list[Point]:
        """Points every ``step_size`` along ``path`` after its start (its end point last)."""
        key = tuple(path)
        hit = self._steps_cache.get(key)
        if hit is None:
            hit = self._steps_cache[key] = self._sample(path)
        return hit

    def _sample(self, path: Sequence[Point]) -> list[Point]:
        segs = [math.dist(p, q) for p, q in zip(path, path[1:], strict=False)]
        total = sum(segs)
        n = max(1, math.ceil(total / self.step_size - 1e-9))
        out: list[Point] = []
        k, before = 0, 0.0  # current segment, length of the segments before it
        for i in range(1, n):
            d = i * self.step_size
            while k < len(segs) - 1 and before + segs[k] < d:
                before += segs[k]
                k += 1
            t = (d - before) / segs[k] if segs[k] > 0 else 1.0
            p, q = path[k], path[k + 1]
            out.append(_pt(p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
        out.append(path[-1])
        return out

    def target_of(self, s: TState, arg: str) -> Point:
        """Where ``go_to_<arg>`` leads."""
        if arg == "home":
            return self.home
        if arg in self.areas:
            c = self.areas[arg].center
            return _pt(c[0], c[1])
        return s[2][self.object_names.index(arg)]

    # ------------------------------------------------------------------ transitions
    def run(
        self,
        s: TState,
        a: int,
        obstacles: frozenset[str] = frozenset(),
        callback: Callable[[frozenset[str]], None] | None = None,
        current_obstacles: Callable[[], frozenset[str]] | None = None,
    ) -> tuple[TState, list[frozenset[str]], bool, str]:
        """Execute action ``a`` from ``s``.

        :param obstacles: obstacle APs (``over_<area>``) the motion must avoid at the start.
        :param callback: called with every label as it is emitted.
        :param current_obstacles: re-read after each motion step; when it changes, the motion
            replans from where the end effector is (the shield's FindObstacle loop).
        :return: ``(next state, labels, executable, reason)``; a non-executable action emits
            one label (the unchanged state APs, no event AP) and changes nothing.
        """
        verb, arg = self.actions[a]
        event = self.action_names[a]
        if verb == "go_to":
            return self._go(s, arg, event, obstacles, callback, current_obstacles)
        nxt, reason = self._manipulate(s, verb, arg)
        label = self.facts(s) if reason else self.facts(nxt) | {event}
        if callback is not None:
            callback(label)
        return (s if reason else nxt), [label], not reason, reason

    def _manipulate(self, s: TState, verb: str, arg: str) -> tuple[TState, str]:
        ee, held, pos, found = s
        k = self.object_names.index(arg)
        if verb == "find":
            return (ee, held, pos, found | 1 << k), ""
        if verb == "grab":
            if held == k:
                return s, f"the gripper already holds <{arg}>"
            if held >= 0:
                return s, (
                    f"the gripper holds <{self.object_names[held]}>: place it before grabbing "
                    f"<{arg}>"
                )
            if ee != pos[k]:
                return s, f"the end effector is not at <{arg}>: go to <{arg}> before grab"
            return (ee, k, pos, found), ""
        # place
        if held != k:
            return s, f"the gripper does not hold <{arg}>: grab it before place"
        new_pos = pos[:k] + (ee,) + pos[k + 1 :]
        return (ee, -1, new_pos, found), ""

    def _go(
        self,
        s: TState,
        arg: str,
        event: str,
        obstacles: frozenset[str],
        callback: Callable[[frozenset[str]], None] | None,
        current_obstacles: Callable[[], frozenset[str]] | None,
    ) -> tuple[TState, list[frozenset[str]], bool, str]:
        ee, held, pos, found = s
        if arg in self.object_names:
            k = self.object_names.index(arg)
            if k == held:
                return self._fail(s, f"<{arg}> is in the gripper already", callback)
            if not found >> k & 1:
                return self._fail(s, f"<{arg}> has not been found: find <{arg}> first", callback)
        target = self.target_of(s, arg)
        path = self.plan_path(ee, target, obstacles)
        if path is None:
            where = ", ".join(sorted(o.removeprefix("over_") for o in obstacles))
            return self._fail(s, f"no path to {arg} that avoids {where}", callback)
        labels: list[frozenset[str]] = []
        points = self._steps_along(path) if path[0] != path[-1] else [target]
        used = obstacles
        fixed = self._fixed_facts(s) | {event}
        i = 0
        while True:
            p = points[i]
            s = (p, held, pos, found)
            label = fixed | self._position_facts(s, p)
            labels.append(label)
            if callback is not None:
                callback(label)
            if p == target:
                return s, labels, True, ""
            i += 1
            if current_obstacles is not None:
                now = current_obstacles()
                if now != used:
                    used = now
                    path = self.plan_path(p, target, now)
                    if path is None:
                        where = ", ".join(sorted(o.removeprefix("over_") for o in now))
                        return s, labels, False, f"stopped: no path to {arg} that avoids {where}"
                    points = self._steps_along(path)
                    i = 0

    def _fail(
        self, s: TState, reason: str, callback: Callable[[frozenset[str]], None] | None
    ) -> tuple[TState, list[frozenset[str]], bool, str]:
        label = self.facts(s)
        if callback is not None:
            callback(label)
        return s, [label], False, reason

    def describe(self, s: TState) -> str:
        """The table as text for an LLM."""
        ee, held, pos, found = s
        over = self.areas_at(ee)
        lines = [
            f"The end effector is at ({ee[0]:.2f}, {ee[1]:.2f})"
            + (f", over {', '.join(over)}" if over else "")
            + (" (home)." if _close(ee, self.home) else "."),
            "The gripper holds " + (self.object_names[held] if held >= 0 else "nothing") + ".",
            "Areas: "
            + "; ".join(
                f"{a} x {r.xmin:.2f}-{r.xmax:.2f}, y {r.ymin:.2f}-{r.ymax:.2f}"
                for a, r in self.areas.items()
            )
            + ".",
        ]
        for k, o in enumerate(self.object_names):
            if k == held:
                continue
            where = self.areas_at(pos[k])
            state = "found" if found >> k & 1 else "not found yet"
            lines.append(
                f"{o}: at ({pos[k][0]:.2f}, {pos[k][1]:.2f})"
                + (f" in {', '.join(where)}" if where else "")
                + f", {state}."
            )
        return "\n".join(lines)


def _close(p: Point, q: Point) -> bool:
    return abs(p[0] - q[0]) < 1e-6 and abs(p[1] - q[1]) < 1e-6
