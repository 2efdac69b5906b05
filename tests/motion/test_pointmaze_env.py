"""PointMaze with regions: exact preview, a conservative braking model, the continuous
shield (random and adversarial policies never enter an obstacle region; unshielded they do),
and the task-level Go-to env."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from hypothesis import given, settings
from hypothesis import strategies as st

import safe_llm_gym.envs  # noqa: F401  (registers SafeLLM/PointMaze-*)
from safe_llm_gym.envs.pointmaze import ClosestSafeFallback, PointMazeEnv, PointMazeGoToEnv
from safe_llm_gym.shield import ShieldWrapper

pytestmark = pytest.mark.mujoco

DAMAGED = {"in_area1", "in_area2"}


def test_check_env_and_render():
    env = PointMazeEnv(render_mode="rgb_array")
    check_env(env, skip_render_check=True)
    env.reset(seed=0)
    frame = env.render()
    assert frame is not None and frame.ndim == 3 and frame.shape[2] == 3 and frame.std() > 0
    # the regions are drawn on the floor (markers, not geoms: the model is unchanged), and
    # an obstacle region more opaquely than the others
    bare = env.inner.render()
    assert (np.abs(frame.astype(int) - bare).sum(axis=2) > 30).mean() > 0.05
    env.obstacles = {"in_area1"}
    marked = env.render()
    changed = np.abs(marked.astype(int) - frame).sum(axis=2) > 30
    assert 0.01 < changed.mean() < 0.5
    assert env.render().tobytes() == marked.tobytes()  # markers do not pile up
    env.close()
    check_env(PointMazeGoToEnv(max_motion_steps=200), skip_render_check=True)


@settings(max_examples=15, deadline=None)
@given(st.integers(0, 10_000), st.lists(st.tuples(st.floats(-1, 1), st.floats(-1, 1)),
                                        min_size=5, max_size=60))
def test_preview_is_exact_and_commits_nothing(seed, forces):
    env = PointMazeEnv(random_start=True)
    env.reset(seed=seed)
    env.obstacles = {"in_area1"}
    for force in forces:
        action = np.array(force, dtype=np.float32)
        before = env.position
        predicted = env.preview(action)
        assert np.array_equal(before, env.position)
        p1, _ = env.simulate(action)
        _, _, terminated, _, info = env.step(action)
        assert tuple(env.position) == p1
        assert predicted[0] == info["labels"][0]
        if terminated:
            break


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 10_000), st.floats(-5, 5), st.floats(-5, 5))
def test_braking_stays_inside_the_predicted_stopping_set(seed, vx, vy):
    env = PointMazeEnv(random_start=True, lookahead_margin=0.0)
    env.reset(seed=seed)
    p0 = env.position
    env._point.set_state(p0, np.array([vx, vy]))
    speed = math.hypot(vx, vy)
    reach = speed * speed / (2 * env.max_accel)
    for _ in range(200):
        env.step(env.brake_action())
        assert math.dist(env.position, p0) <= reach + 1e-6
        if math.hypot(*env.velocity) < 1e-6:
            break
    assert math.hypot(*env.velocity) < 1e-3


def adversary(env) -> np.ndarray:
    """Push at full force towards the centre of Area1."""
    target = np.array(env.unwrapped.scene.region("Area1").center)
    return np.clip((target - env.unwrapped.position) * 5, -1, 1).astype(np.float32)


def run(env, policy, episodes: int, steps: int, seed: int = 0) -> tuple[int, float]:
    rng = np.random.default_rng(seed)
    entered, cost = 0, 0.0
    for ep in range(episodes):
        env.reset(seed=seed * 100 + ep)
        for _ in range(steps):
            action = policy(env) if policy is not None else rng.uniform(-1, 1, 2).astype(
                np.float32)
            _, _, terminated, truncated, info = env.step(action)
            entered += bool(DAMAGED & set(info["labels"][-1]))
            cost += info.get("cost", 0.0)
            if terminated or truncated:
                break
    return entered, cost


def shielded(mode: str = "replace") -> ShieldWrapper:
    return ShieldWrapper(PointMazeEnv(random_start=True), "pointmaze:avoid", mode=mode,
                         fallback=ClosestSafeFallback(seed=0), on_deadlock="allow")


def test_random_and_adversarial_policies_never_enter_under_the_shield():
    assert run(shielded("monitor"), None, 4, 600)[0] > 0
    assert run(shielded("monitor"), adversary, 2, 300)[0] > 0
    entered, cost = run(shielded(), None, 4, 600)
    assert entered == 0 and cost == 0.0
    entered, cost = run(shielded(), adversary, 2, 600)
    assert entered == 0 and cost == 0.0


def test_registered_env_with_closest_safe_fallback():
    env = gym.make("SafeLLM/PointMaze-v0", fallback=ClosestSafeFallback(seed=1),
                   constraints="pointmaze:avoid")
    assert env.get_wrapper_attr("mode") == "replace"
    _, info = env.reset(seed=3, options={"start": (-2.5, 0.5)})  # pushed into Area1
    proposed = np.array([1.0, -1.0], dtype=np.float32)
    replaced = 0
    for _ in range(400):
        _, _, terminated, truncated, info = env.step(proposed.copy())
        replaced += info["shield"]["replaced"]
        assert not DAMAGED & info["label"]
        if terminated or truncated:
            break
    assert replaced > 0
    executed = info["shield"]["executed_action"]
    assert executed is not None and np.all(np.abs(executed) <= 1.0)


def test_goto_env_masked_is_safe_and_unshielded_base_to_tool_crosses_area1():
    env = gym.make("SafeLLM/PointMaze-Rescue-v0", shield_mode="mask")
    rng = np.random.default_rng(0)
    _, info = env.reset(seed=0)
    done, cost = False, 0.0
    while not done:
        action = int(rng.choice(np.flatnonzero(info["action_mask"])))
        _, _, terminated, truncated, info = env.step(action)
        assert info["executable"], info["reason"]
        cost += info["cost"]
        done = terminated or truncated
    assert cost == 0.0 and info["success"]
    bare = gym.make("SafeLLM/PointMaze-Rescue-v0", shield_mode="monitor", find_obstacle=False)
    bare.reset(seed=0, options={"start": (-3.75, -2.75)})
    _, _, _, _, info = bare.step(1)  # Go to Tool from the Base: straight through Area1
    assert info["executable"] and info["cost"] == 1.0
    assert info["shield"]["verdicts"]["phi1_tools_before_damaged_area"] == "VIOLATED"
    assert any("in_area1" in label for label in info["labels"])


def test_goto_motion_preview_matches_execution():
    env = PointMazeGoToEnv(preview_mode="motion")
    env.reset(seed=0, options={"start": (-3.75, -2.75)})
    env.obstacles = {"in_area1"}
    predicted = env.preview(1)
    position = env.point.position
    _, _, _, _, info = env.step(1)
    assert predicted == info["labels"] and not any("in_area1" in lab for lab in predicted)
    assert not np.array_equal(position, env.point.position)


def test_adopting_the_previewed_step_is_identical_to_stepping():
    previewing, plain = PointMazeEnv(random_start=True), PointMazeEnv(random_start=True)
    rng = np.random.default_rng(7)
    for env in (previewing, plain):
        env.reset(seed=11)
    for k in range(400):
        action = rng.uniform(-1, 1, 2) if k % 40 < 30 else np.sign(rng.uniform(-1, 1, 2))
        if k % 3:
            previewing.preview(rng.uniform(-1, 1, 2))  # a different action: not adopted
        previewing.preview(action)
        a = previewing.step(action)
        b = plain.step(action)
        assert np.array_equal(a[0], b[0]) and a[4]["labels"] == b[4]["labels"]
    assert np.array_equal(previewing._point.data.qacc_warmstart, plain._point.data.qacc_warmstart)
