"""A cheap copy of the road around the ego, simulated with highway-env's own vehicle models.

Contents:

* :class:`LookaheadRoad` -- a highway-env ``Road`` whose neighbour search is cached per
  simulation frame (same answers as ``Road.neighbour_vehicles``, computed once per lane and
  frame instead of once per call: the IDM/MOBIL decisions of every vehicle ask for it).
* :class:`Lookahead` -- the ego, the road and the frame length of a pruned copy; ``fork()``
  copies it again, ``policy_step(name, dt)`` runs one meta-action for one policy period.
* :func:`pruned_copy` -- the copy of an env's road with only the vehicles within a radius of
  the ego (the others cannot reach it within the look-ahead; pruning makes the copy and
  every frame several times cheaper than on the full road), plus per lane the nearest
  vehicle beyond the radius ahead and behind as a constant-speed ghost, so that the
  vehicles near the edge still see their leader and follower.

The vehicles keep their classes (``IDMVehicle`` with MOBIL lane changes, the ego's
``MDPVehicle``), so the copy predicts what highway-env will do; only the vehicles farther
than the radius are missing or ghosts. Nothing of the original road is changed.

Example:
    >>> import gymnasium as gym, highway_env
    >>> gym.register_envs(highway_env)
    >>> sim = gym.make("highway-fast-v0").unwrapped
    >>> _ = sim.reset(seed=0)
    >>> look = pruned_copy(sim, radius=60.0)
    >>> x = sim.vehicle.position[0]
    >>> look.policy_step("IDLE")  # True would mean the ego crashed
    False
    >>> bool(look.ego.position[0] > x and sim.vehicle.position[0] == x)
    True
"""

from __future__ import annotations

import copy
from typing import Any

import numpy as np
from highway_env.road.road import Road
from highway_env.vehicle.behavior import IDMVehicle
from highway_env.vehicle.kinematics import Vehicle
from highway_env.vehicle.objects import Landmark

__all__ = ["Lookahead", "LookaheadRoad", "pruned_copy"]


class LookaheadRoad(Road):  # type: ignore[misc]
    """``Road`` with the per-lane neighbour search cached until the vehicles next move."""

    _lanes: dict[Any, tuple[Any, list[tuple[float, Any]]]]

    def step(self, dt: float) -> None:
        """Move every vehicle by ``dt`` (highway-env's dynamics and collisions)."""
        super().step(dt)
        self._lanes = {}

    def _on_lane(self, lane_index: Any) -> tuple[Any, list[tuple[float, Any]]]:
        entry = self._lanes.get(lane_index)
        if entry is not None:
            return entry
        lane = self.network.get_lane(lane_index)
        offsets: list[tuple[Any, float]] = [(lane, 0.0)]
        if getattr(self, "neighbour_vehicles_connected_lanes", False):
            _from, _to, _id = lane_index
            for next_lanes in self.network.graph.get(_to, {}).values():
                if _id < len(next_lanes):
                    offsets.append((next_lanes[_id], lane.length))
                elif next_lanes:
                    offsets.append((next_lanes[0], lane.length))
            for to_dict in self.network.graph.values():
                if _from in to_dict:
                    prev = to_dict[_from]
                    if _id < len(prev):
                        offsets.append((prev[_id], -prev[_id].length))
                    elif prev:
                        offsets.append((prev[0], -prev[0].length))
        found: list[tuple[float, Any]] = []
        for v in self.vehicles + self.objects:
            if isinstance(v, Landmark):
                continue
            for search_lane, offset in offsets:
                s_v, lat_v = search_lane.local_coordinates(v.position)
                if search_lane.on_lane(v.position, s_v, lat_v, margin=1):
                    found.append((s_v + offset, v))
                    break
        entry = (lane, found)
        self._lanes[lane_index] = entry
        return entry

    def neighbour_vehicles(self, vehicle: Any, lane_index: Any = None) -> tuple[Any, Any]:
        """The vehicles just ahead of and behind ``vehicle`` on ``lane_index``."""
        lane_index = lane_index or vehicle.lane_index
        if not lane_index:
            return None, None
        lane, found = self._on_lane(lane_index)
        s = lane.local_coordinates(vehicle.position)[0]
        s_front = s_rear = None
        v_front = v_rear = None
        for s_v, v in found:
            if v is vehicle:
                continue
            if s <= s_v and (s_front is None or s_v <= s_front):
                s_front, v_front = s_v, v
            if s_v < s and (s_rear is None or s_v > s_rear):
                s_rear, v_rear = s_v, v
        return v_front, v_rear


class Lookahead:
    """A pruned road copy: ``road``, ``vehicle`` (the ego) and the env's frame length.

    :param road: a :class:`LookaheadRoad`.
    :param vehicle: the ego on that road.
    :param frame: the env's simulation step (s).
    :param period: the env's policy period (s).
    """

    def __init__(self, road: LookaheadRoad, vehicle: Any, frame: float, period: float) -> None:
        self.road = road
        self.vehicle = vehicle
        self.frame = frame
        self.period = period

    @property
    def ego(self) -> Any:
        """The ego vehicle (alias of ``vehicle``, which the labeller reads)."""
        return self.vehicle

    def fork(self) -> Lookahead:
        """An independent copy (the road network and lanes stay shared: they never change)."""
        return _copy_road(self.road, self.road.vehicles, self.vehicle, self.frame, self.period)

    def policy_step(self, name: str | None, dt: float | None = None,
                    stop_on_crash: bool = True) -> bool:
        """Apply meta-action ``name`` (None: keep the targets), then simulate one policy period
        in frames of ``dt`` seconds (default: the env's own frame), stopping at a crash of the
        ego unless ``stop_on_crash`` is false (highway-env finishes the period). True if the
        ego crashed."""
        dt = self.frame if dt is None else dt
        frames = max(1, int(round(self.period / dt)))
        dt = self.period / frames
        road, ego = self.road, self.vehicle
        if name is not None:
            ego.act(name)
        for _ in range(frames):
            road.act()
            road.step(dt)
            if stop_on_crash and ego.crashed:
                return True
        return bool(ego.crashed)


def _memo_for(network: Any) -> dict[int, Any]:
    memo: dict[int, Any] = {id(network): network}
    for lanes in network.graph.values():
        for group in lanes.values():
            for lane in group:
                memo[id(lane)] = lane
    return memo


_MEMOS: dict[int, tuple[Any, dict[int, Any]]] = {}


def _copy_road(road: Any, vehicles: list[Any], ego: Any, frame: float,
               period: float) -> Lookahead:
    network = road.network
    cached = _MEMOS.get(id(network))
    if cached is None or cached[0] is not network:
        if len(_MEMOS) > 64:
            _MEMOS.clear()
        cached = (network, _memo_for(network))
        _MEMOS[id(network)] = cached
    memo = dict(cached[1])
    new = LookaheadRoad.__new__(LookaheadRoad)
    new.__dict__.update(road.__dict__)
    new._lanes = {}
    memo[id(road)] = new
    new.np_random = copy.deepcopy(road.np_random)
    new.vehicles = copy.deepcopy(vehicles, memo)
    new.objects = copy.deepcopy(road.objects, memo)
    return Lookahead(new, memo[id(ego)], frame, period)


def pruned_copy(sim: Any, radius: float | None) -> Lookahead:
    """A :class:`Lookahead` of highway-env env ``sim``'s road with the vehicles within
    ``radius`` metres of the ego (``None``: all of them); ``sim`` is left untouched.

    In each lane, the nearest vehicle beyond the radius ahead of the ego and the nearest
    behind it are kept as *ghosts* that change no lanes: the one ahead drives on at constant
    speed, the one behind keeps its IDM car-following. Without them the vehicles near the
    edge of the copy would see an empty lane ahead (or behind) and their IDM/MOBIL decisions
    -- a lane change the real traffic does not make -- would differ from highway-env's.
    """
    ego = sim.vehicle
    vehicles = sim.road.vehicles
    ghosts: list[Any] = []
    if radius is not None:
        r2 = radius * radius
        pos = ego.position
        inside, edge = [], {}
        x0 = float(pos[0])
        for v in vehicles:
            if v is ego or float(np.sum((v.position - pos) ** 2)) <= r2:
                inside.append(v)
                continue
            dx = float(v.position[0]) - x0
            key = (v.lane_index, dx > 0)
            best = edge.get(key)
            if best is None or abs(dx) < abs(float(best.position[0]) - x0):
                edge[key] = v
        vehicles = inside
        ghosts = list(edge.values())
    frequency = sim.config["simulation_frequency"]
    period = 1.0 / sim.config["policy_frequency"]
    look = _copy_road(sim.road, vehicles, ego, 1.0 / frequency, period)
    x0 = float(ego.position[0])
    for v in ghosts:
        if float(v.position[0]) < x0 and isinstance(v, IDMVehicle):
            ghost = IDMVehicle.create_from(v)  # a follower still brakes for who is ahead
            ghost.road = look.road
            ghost.enable_lane_change = False
        else:
            ghost = Vehicle(look.road, v.position.copy(), v.heading, v.speed)
        ghost.check_collisions = v.check_collisions
        look.road.vehicles.append(ghost)
    return look
