"""Who caused a crash: the ego (avoidable) or another vehicle (unavoidable for the ego).

Contents:

* :class:`CrashClassifier` -- keeps a short history of the traffic around the ego (one record
  per policy step) and, when the ego crashes, classifies the crash.
* :data:`CAUSES` -- the causes it reports.

Rules (responsibility as in Shalev-Shwartz et al.'s RSS: the follower keeps its distance; a
vehicle changing lanes must leave the vehicle it cuts in front of room to brake):

* ``rear_end`` (unavoidable): the other vehicle hit the ego from behind, the ego had kept its
  lane for the last ``window`` policy steps and its last action did not speed it up
  (``IDLE`` or ``SLOWER``: braking is within the rules).
* ``cut_in`` (unavoidable): the other vehicle, ahead of the ego, changed into the ego's lane
  within the last ``window`` steps while the ego kept its lane, and when it started to
  (first record with the ego's lane as its target lane) the gap was shorter than the ego
  needs to shed the speed difference: ``dv * response_time + dv^2 / (2 * brake)``.
* everything else is avoidable: ``front`` (the ego ran into a vehicle ahead, including a
  cut-in it had room to brake for), ``lane_change`` (the ego had changed or was changing
  lanes), ``rear_end_accelerating`` (hit from behind in a step whose action was neither
  ``IDLE`` nor ``SLOWER``), ``obstacle`` (a static object), ``other`` (no partner found).

Example:
    >>> CrashClassifier(window=2).window
    2
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field
from typing import Any

__all__ = ["CAUSES", "CrashClassifier", "CrashReport"]

CAUSES = ("rear_end", "cut_in", "front", "lane_change", "rear_end_accelerating", "obstacle",
          "other")
_UNAVOIDABLE = frozenset({"rear_end", "cut_in"})


@dataclass(frozen=True)
class CrashReport:
    """One classified crash: ``avoidable`` (the ego could have avoided it), ``cause`` (one of
    :data:`CAUSES`) and, for a cut-in, the gap (m) and the gap needed when it began."""

    cause: str
    gap: float | None = None
    needed: float | None = None

    @property
    def avoidable(self) -> bool:
        """False for ``rear_end`` and ``cut_in``."""
        return self.cause not in _UNAVOIDABLE

    def to_dict(self) -> dict[str, Any]:
        """JSON-friendly form for ``info``."""
        out: dict[str, Any] = {"avoidable": self.avoidable, "cause": self.cause}
        if self.gap is not None:
            out["gap"] = round(self.gap, 2)
            out["needed"] = round(float(self.needed or 0.0), 2)
        return out


@dataclass
class _Record:
    ego_lane: Any
    ego_target: Any
    ego_s: float
    ego_speed: float
    others: dict[int, tuple[Any, Any, float, float]]  # id -> (lane, target lane, s, speed)


@dataclass
class CrashClassifier:
    """Classifies the ego's crashes from the last ``window`` policy steps of traffic.

    :param window: policy steps looked back for lane changes (the ego's and the others').
    :param brake: the ego's braking (m/s^2) assumed by the cut-in test.
    :param response_time: the ego's response lag (s) in the cut-in test (highway-env's speed
        controller time constant is 0.6 s).
    :param radius: only vehicles within this distance (m) of the ego are recorded.
    """

    window: int = 2
    brake: float = 5.0
    response_time: float = 0.6
    radius: float = 60.0
    _history: deque[_Record] = field(default_factory=deque, repr=False)

    def __post_init__(self) -> None:
        if isinstance(self.window, bool) or not isinstance(self.window, int) or self.window < 1:
            raise ValueError(f"window must be an int >= 1, got {self.window!r}")
        self._history = deque(maxlen=self.window + 1)

    def reset(self, sim: Any) -> None:
        """Forget the history and record the initial traffic of highway-env env ``sim``."""
        self._history.clear()
        self.record(sim)

    def record(self, sim: Any) -> None:
        """Record the traffic around the ego now (call before each step)."""
        ego = sim.vehicle
        lane = sim.road.network.get_lane(ego.lane_index)
        s0 = float(lane.local_coordinates(ego.position)[0])
        x0 = float(ego.position[0])
        others: dict[int, tuple[Any, Any, float, float]] = {}
        for v in sim.road.vehicles:
            if v is ego or abs(float(v.position[0]) - x0) > self.radius:
                continue
            others[id(v)] = (v.lane_index, getattr(v, "target_lane_index", v.lane_index),
                             float(lane.local_coordinates(v.position)[0]), float(v.speed))
        self._history.append(_Record(ego.lane_index, ego.target_lane_index, s0,
                                     float(ego.speed), others))

    def classify(self, sim: Any, action_name: str, crashed_before: set[int]) -> CrashReport:
        """Classify the crash of the ego of ``sim`` in the step just taken with
        ``action_name``; ``crashed_before`` holds the ids of vehicles crashed before it."""
        ego = sim.vehicle
        partner = _partner(sim, crashed_before)
        if partner is None:
            return CrashReport("other")
        from highway_env.vehicle.kinematics import Vehicle

        if not isinstance(partner, Vehicle):
            return CrashReport("obstacle")
        history = list(self._history)
        kept = all(r.ego_lane == r.ego_target == ego.lane_index for r in history) and \
            ego.lane_index == ego.target_lane_index and \
            action_name not in ("LANE_LEFT", "LANE_RIGHT")
        if not kept:
            return CrashReport("lane_change")
        pid = id(partner)
        last = history[-1] if history else None
        if last is not None and pid in last.others:  # who was behind before the step
            ds = last.others[pid][2] - last.ego_s
        else:
            lane = sim.road.network.get_lane(ego.lane_index)
            ds = lane.local_coordinates(partner.position)[0] - \
                lane.local_coordinates(ego.position)[0]
        if ds < 0:
            return CrashReport("rear_end" if action_name in ("IDLE", "SLOWER")
                               else "rear_end_accelerating")
        seen = [r for r in history if pid in r.others]
        was_elsewhere = any(r.others[pid][0] != r.ego_lane for r in seen)
        if was_elsewhere:
            start = next((r for r in seen if r.others[pid][1] == r.ego_lane
                          or r.others[pid][0] == r.ego_lane), None)
            if start is not None:
                _, _, s, speed = start.others[pid]
                gap = s - start.ego_s - (partner.LENGTH + ego.LENGTH) / 2
                dv = max(0.0, start.ego_speed - speed)
                needed = dv * self.response_time + dv * dv / (2 * self.brake)
                return CrashReport("cut_in" if gap < needed else "front", gap, needed)
        return CrashReport("front")


def _partner(sim: Any, crashed_before: set[int]) -> Any:
    """The vehicle or object the ego collided with: the nearest newly crashed (or hit) one."""
    ego = sim.vehicle
    best, best_d = None, float("inf")
    for other in sim.road.vehicles + sim.road.objects:
        if other is ego or id(other) in crashed_before:
            continue
        if not (getattr(other, "crashed", False) or getattr(other, "hit", False)):
            continue
        d = float(((other.position - ego.position) ** 2).sum())
        if d < best_d:
            best, best_d = other, d
    return best
