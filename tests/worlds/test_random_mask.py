"""10,000 random actions per world under the mask shield: no violation, no exception,
deterministic under a seed. (Household: 1,250 per task; tabletop: 1,250 per task of its two
task sets, the paper's SafeLLM/Tabletop-* and SafeLLM/TabletopSorting-*.)"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

from safe_llm_gym.envs.household import load_world
from safe_llm_gym.envs.registration import register_all
from safe_llm_gym.eval.tables import catalog_ids

register_all()


def random_run(env_id: str, steps: int, seed: int) -> tuple[list[int], float, int, int]:
    """Random mask-allowed actions; returns (actions, total cost, resets, successes)."""
    env = gym.make(env_id, shield_mode="mask", info_text=False)
    rng = np.random.default_rng(seed)
    _, info = env.reset(seed=seed)
    actions, cost, resets, successes = [], 0.0, 0, 0
    for _ in range(steps):
        allowed = np.flatnonzero(info["action_mask"])
        a = int(rng.choice(allowed)) if len(allowed) else int(rng.integers(env.action_space.n))
        _, _, term, trunc, info = env.step(a)
        actions.append(a)
        cost += info["cost"]
        assert "VIOLATED" not in info["shield"]["verdicts"].values()
        if term or trunc:
            successes += bool(info["success"])
            resets += 1
            _, info = env.reset()
    env.close()
    return actions, cost, resets, successes


@pytest.mark.slow
@pytest.mark.parametrize(
    ("env_ids", "per_task"),
    [
        ([f"SafeLLM/Household-{task}-v0" for task in load_world().tasks], 1250),
        (catalog_ids("SafeLLM/Tabletop"), 1250),
    ],
    ids=["Household", "Tabletop"],
)
def test_ten_thousand_random_actions_under_mask(env_ids, per_task):
    assert len(env_ids) == 8
    total = 0
    for k, env_id in enumerate(env_ids):
        actions, cost, resets, _ = random_run(env_id, per_task, seed=k)
        assert cost == 0.0, f"{env_id}: the mask shield let a violation through"
        assert resets >= 1  # episodes ended (time limit or goal) and restarted cleanly
        total += len(actions)
        if k == 0:  # deterministic under a seed
            again, _, _, _ = random_run(env_id, 300, seed=k)
            assert again == actions[:300]
    assert total == 10_000
