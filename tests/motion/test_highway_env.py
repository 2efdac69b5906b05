"""Highway driving: Gymnasium API, labels, preview fidelity, and the shield against crashes
of random driving (the DQN training run is in test_highway_dqn.py)."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import safe_llm_gym.envs  # noqa: F401  (registers SafeLLM/Highway-v0)
from safe_llm_gym.envs.highway import STATE_APS, HighwayEnv, HighwayLabeller

pytestmark = pytest.mark.highway

LIGHT = {"vehicles_count": 8, "duration": 15}


def test_check_env_render_and_vocabulary():
    env = HighwayEnv(config=LIGHT, render_mode="rgb_array")
    check_env(env, skip_render_check=True)
    env.reset(seed=0)
    frame = env.render()
    assert frame.ndim == 3 and frame.shape[2] == 3 and frame.dtype == np.uint8
    assert env.propositions == ("lane_left", "idle", "lane_right", "faster", "slower",
                                *STATE_APS, "backup_unsafe")
    assert env.obstacle_propositions == ()
    assert env.action_label(3) == frozenset({"faster"})
    with pytest.raises(ValueError, match="action must be"):
        env.step(9)
    with pytest.raises(ValueError, match="backup horizon"):
        HighwayEnv(backup={"horizon": 0})
    with pytest.raises(ValueError, match="backup kind"):
        HighwayEnv(backup={"kind": "swerve"})
    with pytest.raises(ValueError, match="backup must be"):
        HighwayEnv(backup="brake")


def test_exact_preview_equals_step_label_and_commits_nothing():
    env = HighwayEnv(config=LIGHT, backup=None, preview_radius=None)
    rng = np.random.default_rng(1)
    env.reset(seed=3)
    for i in range(40):
        action = int(rng.integers(5))
        position = env.inner.vehicle.position.copy()
        predicted = env.preview(action)
        assert np.array_equal(position, env.inner.vehicle.position)
        _, _, terminated, truncated, info = env.step(action)
        assert predicted == info["labels"]
        if terminated or truncated:
            env.reset(seed=100 + i)


def test_pruned_lookahead_preview_agrees_with_simulation():
    env = HighwayEnv(config=LIGHT)  # radius 80 m, backup manoeuvre
    exact = HighwayEnv(config=LIGHT, backup=None, preview_radius=None)
    rng = np.random.default_rng(2)
    env.reset(seed=5)
    agree = total = 0
    for i in range(40):
        action = int(rng.integers(5))
        exact.inner = env.inner  # same road: compare pruned vs full copy
        assert len(env.preview(action)) == 1
        agree += env.preview(action)[0] - {"backup_unsafe"} == exact.preview(action)[0]
        total += 1
        _, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            env.reset(seed=200 + i)
    assert agree / total >= 0.9


def test_labeller_geometry():
    env = HighwayEnv(config={"vehicles_count": 3, "duration": 5, "lanes_count": 3,
                             "initial_lane_id": 1})
    env.reset(seed=0)
    ego = env.inner.vehicle
    others = [v for v in env.inner.road.vehicles if v is not ego]
    env.inner.road.vehicles = [ego] + others[:2]
    a, b = others[:2]
    a.position = ego.position + np.array([2.0, -4.0])  # left lane, alongside
    a.lane_index = env.inner.road.network.get_closest_lane_index(a.position)
    b.position = ego.position + np.array([7.0, 0.0])  # same lane, 2 m gap at 25 m/s
    b.lane_index = ego.lane_index
    label = HighwayLabeller()(env.inner, ego.lane_index)
    assert {"vehicle_beside_left", "close_front"} <= label
    assert "vehicle_beside_right" not in label and "lane_change" not in label
    assert "lane_change" in HighwayLabeller()(env.inner, ("0", "1", 0))
    assert "speeding" in HighwayLabeller(speed_limit=ego.speed - 1)(env.inner)
    with pytest.raises(ValueError, match="headway"):
        HighwayLabeller(headway=0)


def _random_crashes(mode: str, episodes: int = 5) -> tuple[int, float]:
    env = gym.make("SafeLLM/Highway-v0", shield_mode=mode, config=LIGHT)
    rng = np.random.default_rng(0)
    crashes, cost = 0, 0.0
    for seed in range(episodes):
        _, info = env.reset(seed=seed)
        done = False
        while not done:
            _, _, terminated, truncated, info = env.step(int(rng.integers(5)))
            cost += info["cost"]
            crashes += "collision" in info["label"]
            done = terminated or truncated
    return crashes, cost


def test_shield_cuts_crashes_of_random_driving():
    bare_crashes, bare_cost = _random_crashes("monitor")
    shielded_crashes, shielded_cost = _random_crashes("replace")
    assert bare_crashes >= 3
    assert shielded_crashes < bare_crashes and shielded_cost < bare_cost


def test_merge_env_is_registered_and_labelled():
    env = gym.make("SafeLLM/Merge-v0", shield_mode="mask")
    _, info = env.reset(seed=0)
    assert env.unwrapped.base_env == "merge-v1"
    _, _, _, _, info = env.step(int(np.flatnonzero(info["action_mask"])[0]))
    assert len(info["labels"]) == 1 and info["label"] & set(env.unwrapped.event_aps)


def test_brake_first_fallback():
    from safe_llm_gym.envs.highway import BrakeFirstFallback

    fallback = BrakeFirstFallback()
    assert fallback(3, np.array([True, True, True, False, True]), None) == 4
    assert fallback(3, np.array([True, False, False, False, False]), None) == 0
    assert fallback(3, np.zeros(5, dtype=bool), None) is None
    with pytest.raises(TypeError, match="Discrete"):
        fallback(np.zeros(2), None, None)
    with pytest.raises(ValueError, match="repeat"):
        BrakeFirstFallback((1, 1))
    env = gym.make("SafeLLM/Highway-v0", shield_mode="replace", fallback=fallback, config=LIGHT)
    _, info = env.reset(seed=0)
    for _ in range(5):
        _, _, terminated, truncated, info = env.step(3)
        if info["shield"]["replaced"]:
            assert info["shield"]["executed_action"] in (4, 1, 2, 0)
        if terminated or truncated:
            break
