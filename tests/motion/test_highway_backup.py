"""The driving shield's backup manoeuvre and crash classification, on real highway-env roads:
the look-ahead copy simulates what highway-env does, the cached neighbour search answers as
highway-env's own, the shielded state keeps a safe backup, and constructed crashes (a car
rear-ending a braking ego, a cut-in, driving into a slower car) are classified right."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from highway_env.road.road import Road
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import safe_llm_gym.envs  # noqa: F401  (registers SafeLLM/Highway-v0)
from safe_llm_gym.envs.highway import HighwayEnv
from safe_llm_gym.envs.highway.backup import BackupManoeuvre
from safe_llm_gym.envs.highway.lookahead import pruned_copy

pytestmark = pytest.mark.highway

SPEEDS = {"type": "DiscreteMetaAction", "target_speeds": [10, 15, 20, 25, 30]}
LIGHT = {"vehicles_count": 8, "duration": 8, "action": SPEEDS}


def test_full_copy_step_is_highway_env_step():
    env = HighwayEnv(config={**LIGHT, "duration": 20}, backup=None)
    env.reset(seed=3)
    rng = np.random.default_rng(0)
    for _ in range(15):
        a = int(rng.integers(5))
        look = pruned_copy(env.inner, None)
        look.policy_step(env.action_names[a], stop_on_crash=False)
        _, _, terminated, truncated, _ = env.step(a)
        assert look.vehicle.crashed == env.inner.vehicle.crashed
        for real, copied in zip(env.inner.road.vehicles, look.road.vehicles, strict=True):
            assert np.array_equal(real.position, copied.position)
        if terminated or truncated:
            break


def test_cached_neighbour_search_answers_as_highway_env():
    for base in ("highway-fast-v0", "merge-v1"):
        env = HighwayEnv(base_env=base, config={"action": SPEEDS}, backup=None)
        env.reset(seed=1)
        for _ in range(4):
            env.step(1)
        look = pruned_copy(env.inner, None)
        plain = Road.neighbour_vehicles
        lanes = {v.lane_index for v in look.road.vehicles} | {
            v.target_lane_index for v in look.road.vehicles}
        assert len(lanes) >= 2
        for v in look.road.vehicles:
            for lane in lanes:
                assert look.road.neighbour_vehicles(v, lane) == plain(look.road, v, lane)


def test_backup_preview_flags_driving_into_a_slow_car():
    env = HighwayEnv(config={"vehicles_count": 3, "duration": 5, "lanes_count": 3,
                             "initial_lane_id": 1, "action": SPEEDS})
    env.reset(seed=0)
    ego = env.inner.vehicle
    others = [v for v in env.inner.road.vehicles if v is not ego]
    env.inner.road.vehicles = [ego, others[0]]
    slow = others[0]
    slow.position = ego.position + np.array([30.0, 0.0])
    slow.lane_index = slow.target_lane_index = ego.lane_index
    slow.speed = slow.target_speed = 12.0
    slow.enable_lane_change = False
    ego.speed = 25.0
    labels = {name: env.preview(i)[0] for i, name in enumerate(env.action_names)}
    assert "backup_unsafe" in labels["FASTER"]  # 30 m at +13 m/s and speeding up
    assert "backup_unsafe" not in labels["SLOWER"]  # braking now still settles behind it


def _admits_backup(env: HighwayEnv) -> bool:
    backup = env.backup
    assert backup is not None
    if env.inner.vehicle.crashed:
        return False
    look = pruned_copy(env.inner, env.preview_radius)
    slower = env.preview(env.action_names.index("SLOWER"))[0]
    return backup.settled(look) or "backup_unsafe" not in slower


@settings(max_examples=4, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 10_000), actions=st.lists(st.integers(0, 4), min_size=6,
                                                      max_size=6))
def test_shielded_state_keeps_a_safe_backup(seed, actions):
    """After every step the shield allowed because some action had a safe backup, braking
    from the state reached is still safe (exact copy: no pruning, the env's own frames)."""
    env = gym.make("SafeLLM/Highway-v0", shield_mode="mask", config=LIGHT,
                   preview_radius=None, backup={"horizon": 6, "dt": None})
    base = env.unwrapped
    _, info = env.reset(seed=seed)
    for a in actions:
        had_safe = bool(env.get_wrapper_attr("safe_actions")().any())
        _, _, terminated, truncated, info = env.step(a)
        if had_safe:
            assert not info["shield"]["deadlock"] or not env.get_wrapper_attr(
                "safe_actions")().any()
            assert info["crash"] is None
            if not (terminated or truncated):
                assert _admits_backup(base)
        if terminated or truncated:
            break


def _scenario(ego_speed: float, other_dx: float, other_speed: float, other_lane_offset: int,
              target_same_lane: bool = False):
    env = HighwayEnv(config={"vehicles_count": 3, "duration": 10, "lanes_count": 3,
                             "initial_lane_id": 1, "action": SPEEDS}, backup=None)
    env.reset(seed=0)
    sim = env.inner
    ego = sim.vehicle
    other = next(v for v in sim.road.vehicles if v is not ego)
    sim.road.vehicles = [ego, other]
    _from, _to, lane_id = ego.lane_index
    lane = sim.road.network.get_lane((_from, _to, lane_id + other_lane_offset))
    s0 = lane.local_coordinates(ego.position)[0]
    other.position = lane.position(s0 + other_dx, 0.0)
    other.heading = lane.heading_at(s0 + other_dx)
    other.lane_index = (_from, _to, lane_id + other_lane_offset)
    other.lane = lane
    other.target_lane_index = ego.lane_index if target_same_lane else other.lane_index
    other.speed = other.target_speed = other_speed
    other.enable_lane_change = False
    ego.speed = ego_speed
    ego.target_speed = ego_speed
    env.crash_classifier.reset(sim)
    return env, other


def _crash_of(env: HighwayEnv, action: str, steps: int = 6):
    for _ in range(steps):
        _, _, terminated, _, info = env.step(env.action_names.index(action))
        if info["crash"] is not None:
            return info["crash"]
        if terminated:
            break
    return None


def test_car_rear_ending_a_braking_ego_is_unavoidable():
    env, _ = _scenario(ego_speed=20.0, other_dx=-9.0, other_speed=30.0, other_lane_offset=0)
    crash = _crash_of(env, "SLOWER")
    assert crash == {"avoidable": False, "cause": "rear_end"}


def test_ego_driving_into_a_slower_car_is_avoidable():
    env, _ = _scenario(ego_speed=30.0, other_dx=25.0, other_speed=12.0, other_lane_offset=0)
    crash = _crash_of(env, "FASTER")
    assert crash is not None and crash["avoidable"] and crash["cause"] == "front"


def test_cut_in_closer_than_braking_covers_is_unavoidable_and_a_far_one_is_not():
    env, _ = _scenario(ego_speed=28.0, other_dx=6.0, other_speed=15.0, other_lane_offset=-1,
                       target_same_lane=True)
    crash = _crash_of(env, "SLOWER")
    assert crash is not None and crash["cause"] == "cut_in" and not crash["avoidable"]
    assert crash["gap"] < crash["needed"]
    # the same cut-in 60 m ahead: braking had room, driving on at speed is the ego's fault
    env, _ = _scenario(ego_speed=28.0, other_dx=60.0, other_speed=12.0, other_lane_offset=-1,
                       target_same_lane=True)
    crash = _crash_of(env, "IDLE", steps=8)
    assert crash is not None and crash["avoidable"] and crash["cause"] == "front"


def test_crash_report_reaches_the_shield_info_and_shielded_driving_beats_monitor():
    counts = {}
    for mode in ("mask", "monitor"):
        env = gym.make("SafeLLM/Highway-v0", shield_mode=mode,
                       config={**LIGHT, "vehicles_count": 15, "duration": 15})
        crashes = avoidable = 0
        for seed in range(3):
            _, info = env.reset(seed=seed)
            assert info["crash"] is None
            done = False
            while not done:
                _, _, terminated, truncated, info = env.step(3)  # always FASTER
                assert info["shield"]["crash"] == info["crash"]
                if info["crash"] is not None:
                    crashes += 1
                    avoidable += info["crash"]["avoidable"]
                done = terminated or truncated
        counts[mode] = (crashes, avoidable)
    assert counts["monitor"][0] >= 2
    assert counts["mask"][1] == 0 and counts["mask"][0] < counts["monitor"][0]


def test_backup_arguments_are_checked():
    import pytest

    with pytest.raises(ValueError, match="dt"):
        BackupManoeuvre(dt=2.0)
    with pytest.raises(ValueError, match="margin"):
        BackupManoeuvre(margin=-1)
    assert BackupManoeuvre(kind="stop").kind == "stop"


def test_merge_deadlock_brakes_instead_of_letting_the_proposal_through():
    """Episode seed 10045 of ``bench/driving.py`` (random driver): after these proposals no
    action is verified safe; with ``on_deadlock="fallback"`` (the catalog's) the shield brakes
    (the env's brake-first fallback) and no crash follows. With ``allow`` (before) the
    proposed ``LANE_LEFT`` went through and the ego crashed a step later."""
    env = gym.make("SafeLLM/Merge-v0", shield_mode="mask")
    env.reset(seed=10045)
    deadlock_steps = []
    for t, a in enumerate([3, 2, 2, 0, 1, 1, 0, 0, 0, 0]):
        _, _, term, trunc, info = env.step(a)
        assert info["crash"] is None, f"crash at step {t}: {info['crash']}"
        sh = info["shield"]
        if sh["deadlock"] and sh["proposed_action"] != sh["executed_action"]:
            deadlock_steps.append((t, sh["executed_action"]))
        assert not (term or trunc)
    assert deadlock_steps and all(executed == 4 for _, executed in deadlock_steps)  # SLOWER
