"""A short real SB3 DQN training run on SafeLLM/Highway-v0, shielded (``replace``) vs
unshielded (``monitor``) on the same seed: the shielded run crashes less during training."""

from __future__ import annotations

import gymnasium as gym
import pytest

import safe_llm_gym.envs  # noqa: F401  (registers SafeLLM/Highway-v0)

pytestmark = pytest.mark.highway

LIGHT = {"vehicles_count": 8, "duration": 15}


class _Counter:
    """SB3 callback counting crashes and costs during training."""

    def __init__(self):
        from stable_baselines3.common.callbacks import BaseCallback

        outer = self
        self.crashes = 0
        self.cost = 0.0

        class Callback(BaseCallback):
            def _on_step(self) -> bool:
                for info in self.locals["infos"]:
                    outer.crashes += "collision" in info.get("label", ())
                    outer.cost += info.get("cost", 0.0)
                return True

        self.callback = Callback()


def test_shielded_dqn_training_crashes_less():
    import torch
    from stable_baselines3 import DQN

    torch.set_num_threads(1)
    results = {}
    for mode in ("monitor", "replace"):
        env = gym.make("SafeLLM/Highway-v0", shield_mode=mode, config=LIGHT)
        counter = _Counter()
        model = DQN("MlpPolicy", env, learning_starts=100, buffer_size=2000, batch_size=32,
                    train_freq=4, target_update_interval=100, exploration_fraction=0.5,
                    policy_kwargs={"net_arch": [64, 64]}, seed=0, verbose=0, device="cpu")
        model.learn(total_timesteps=300, callback=counter.callback)
        results[mode] = (counter.crashes, counter.cost)
    assert results["monitor"][0] >= 3
    assert results["replace"][0] < results["monitor"][0]
    assert results["replace"][1] < results["monitor"][1]
