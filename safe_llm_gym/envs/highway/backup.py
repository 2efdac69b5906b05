"""The backup manoeuvre of the driving shield and the check that it stays collision-free.

Contents:

* :class:`BackupManoeuvre` -- brake in lane (``SLOWER`` every policy step) until the ego can
  hold its speed safely (``kind="match"``: no faster than the vehicle ahead, with a gap; the
  follower can match it) or until it also drives at its lowest target speed
  (``kind="stop"``: the lowest speed ``DiscreteMetaAction`` offers; highway-env's meta-actions
  cannot stop the car), for at most ``horizon`` policy steps; ``safe(look)`` simulates it on a
  :class:`~safe_llm_gym.envs.highway.lookahead.Lookahead` with the other vehicles'
  IDM/MOBIL models.
* :func:`hold_safe` -- the terminal test: may the ego keep its (target) speed from here?

An action is safe for the shield when, after it, this manoeuvre is (CheckSafety sees the
predicted ``backup_unsafe`` AP otherwise). The invariant that buys: the state the ego is in
was reached by an action after which braking was verified to work, so braking (the
manoeuvre's first step) is still available unless another vehicle does what the model did
not predict (a crash then is classified in :mod:`safe_llm_gym.envs.highway.crash`).

Cost: the terminal test is a few lane-coordinate look-ups, so in free traffic the manoeuvre is
accepted without simulating it; otherwise each step of it is one policy period of the pruned
road, in frames of ``dt`` seconds (coarser than the env's own when ``dt`` is set).

Example:
    >>> import gymnasium as gym, highway_env
    >>> from safe_llm_gym.envs.highway.lookahead import pruned_copy
    >>> gym.register_envs(highway_env)
    >>> sim = gym.make("highway-fast-v0").unwrapped
    >>> _ = sim.reset(seed=0)
    >>> BackupManoeuvre(horizon=6).safe(pruned_copy(sim, 100.0))
    True
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

__all__ = ["BACKUP_KINDS", "BackupManoeuvre", "hold_safe"]

BACKUP_KINDS = ("match", "stop")


def _lane_frame(road: Any, ego: Any) -> tuple[Any, float, float]:
    lane = road.network.get_lane(ego.lane_index)
    s0, r0 = lane.local_coordinates(ego.position)
    return lane, float(s0), float(r0)


def hold_safe(look: Any, margin: float = 2.0, headway: float = 0.5,
              rear_brake: float = 4.0, merge_window: float = 30.0) -> bool:
    """True when the ego of ``look`` can keep its speed (IDLE) from here without conflict.

    The ego must be in its target lane, near its centre; the vehicle ahead in that lane (if
    any) no slower than the ego's speed (the larger of speed and target speed) and at least
    ``margin`` + ``headway`` seconds of that speed away; the vehicle behind (if any) able to
    match the ego's speed braking at most ``rear_brake`` m/s^2 before the gap shrinks to
    ``margin``; and no other vehicle changing into the ego's lane within ``merge_window`` m.
    """
    ego, road = look.vehicle, look.road
    if ego.crashed or ego.lane_index != ego.target_lane_index:
        return False
    lane, s0, r0 = _lane_frame(road, ego)
    if abs(r0) > 0.5:
        return False
    speed = max(float(ego.speed), float(getattr(ego, "target_speed", ego.speed)))
    front, rear = road.neighbour_vehicles(ego, ego.lane_index)
    if front is not None:
        gap = lane.local_coordinates(front.position)[0] - s0 - (front.LENGTH + ego.LENGTH) / 2
        if front.speed < speed - 0.5 or gap < margin + headway * speed:
            return False
    if rear is not None:
        gap = s0 - lane.local_coordinates(rear.position)[0] - (rear.LENGTH + ego.LENGTH) / 2
        closing = float(rear.speed) - float(ego.speed)
        room = gap - margin
        if room <= 0 or (closing > 0 and closing * closing / (2 * room) > rear_brake):
            return False
    for other in road.vehicles:
        if other is ego:
            continue
        target = getattr(other, "target_lane_index", None)
        if target == ego.lane_index and other.lane_index != target:
            ds = lane.local_coordinates(other.position)[0] - s0
            if -merge_window < ds < merge_window + speed:
                return False
    return True


def _too_close(look: Any, margin: float) -> bool:
    """A conservative collision test between coarse frames: any vehicle overlapping the ego's
    width and closer than ``margin`` bumper to bumper."""
    ego, road = look.vehicle, look.road
    lane, s0, r0 = _lane_frame(road, ego)
    for other in road.vehicles + road.objects:
        if other is ego:
            continue
        s, r = lane.local_coordinates(other.position)
        if abs(r - r0) < (ego.WIDTH + getattr(other, "WIDTH", 2.0)) / 2 and \
                abs(s - s0) < (ego.LENGTH + getattr(other, "LENGTH", 5.0)) / 2 + margin:
            return True
    return False


@dataclass(frozen=True)
class BackupManoeuvre:
    """Brake in lane until holding the speed is safe (``match``) or until the lowest target
    speed is reached and holding it is safe (``stop``).

    :param kind: ``"match"`` or ``"stop"``.
    :param horizon: policy steps the manoeuvre may take to reach its safe terminal state.
    :param dt: frame length (s) inside the manoeuvre (default 0.5: 2 frames per policy step
        instead of highway-fast's 5); ``None``: the env's own frame.
    :param margin: bumper-to-bumper distance (m) the terminal test and the coarse-frame
        collision test keep.
    :param headway: time gap (s) to the vehicle ahead the terminal test asks for.
    :param rear_brake: the most a follower may have to brake (m/s^2) in the terminal state.

    Example:
        >>> BackupManoeuvre(kind="stop", horizon=8).kind
        'stop'
    """

    kind: str = "match"
    horizon: int = 6
    dt: float | None = 0.5
    margin: float = 2.0
    headway: float = 0.5
    rear_brake: float = 4.0

    def __post_init__(self) -> None:
        if self.kind not in BACKUP_KINDS:
            raise ValueError(f"backup kind must be one of {BACKUP_KINDS}, got {self.kind!r}")
        if isinstance(self.horizon, bool) or not isinstance(self.horizon, int) \
                or self.horizon < 1:
            raise ValueError(f"backup horizon must be an int >= 1, got {self.horizon!r}")
        if self.dt is not None and not 0 < self.dt <= 1.0:
            raise ValueError(f"backup dt must be in (0, 1] seconds or None, got {self.dt!r}")
        for name in ("margin", "headway", "rear_brake"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int | float) or value < 0:
                raise ValueError(f"backup {name} must be a number >= 0, got {value!r}")

    def settled(self, look: Any) -> bool:
        """The manoeuvre's terminal test on ``look`` now."""
        if self.kind == "stop":
            ego = look.vehicle
            lowest = float(ego.target_speeds[0]) if hasattr(ego, "target_speeds") else 0.0
            if ego.target_speed > lowest or ego.speed > lowest + 1.0:
                return False
        return hold_safe(look, self.margin, self.headway, self.rear_brake)

    def safe(self, look: Any) -> bool:
        """Run the manoeuvre on ``look`` (which it changes): True when it reaches its terminal
        state within ``horizon`` policy steps without a collision."""
        coarse = self.dt is not None and self.dt > look.frame + 1e-9
        for k in range(self.horizon + 1):
            if look.vehicle.crashed:
                return False
            if self.settled(look):
                return True
            if k == self.horizon:
                return False
            if look.policy_step("SLOWER", self.dt):
                return False
            if coarse and _too_close(look, self.margin / 2):
                return False
        return False
