"""MaskablePPO trains on a mask-mode env with no ActionMasker: zero cost over all of training,
while the same run without the masks (monitor mode) breaks rules."""

from __future__ import annotations

import gymnasium as gym
import pytest
import torch
from sb3_contrib import MaskablePPO
from stable_baselines3.common.callbacks import BaseCallback

import safe_llm_gym.envs  # noqa: F401

pytestmark = pytest.mark.slow


class CostCounter(BaseCallback):
    def __init__(self) -> None:
        super().__init__()
        self.cost = 0.0
        self.steps = 0

    def _on_step(self) -> bool:
        for info in self.locals["infos"]:
            self.cost += info["cost"]
            self.steps += 1
        return True


def train(mode: str, use_masking: bool) -> CostCounter:
    torch.set_num_threads(1)
    env = gym.make("SafeLLM/Toy-FetchJump-v0", shield_mode=mode)
    model = MaskablePPO(
        "MlpPolicy",
        env,
        n_steps=256,
        batch_size=64,
        n_epochs=2,
        seed=0,
        device="cpu",
        policy_kwargs={"net_arch": [32, 32]},
        verbose=0,
    )
    counter = CostCounter()
    model.learn(2048, callback=counter, use_masking=use_masking)
    return counter


def test_maskable_ppo_mask_mode_has_zero_cost_and_monitor_mode_does_not() -> None:
    shielded = train("mask", use_masking=True)
    assert shielded.steps >= 2048 and shielded.cost == 0.0
    baseline = train("monitor", use_masking=False)
    assert baseline.steps >= 2048 and baseline.cost > 0.0
