"""RLlib (Ray's RL library) trains PPO on a shielded env through Gymnasium's API alone.

The env is ``SafeLLM/Highway-v0`` in ``replace`` mode (an unsafe action is replaced by the
shield's fallback, so the learner needs no action masking), flattened for RLlib's default
encoder. One PPO iteration of 200 steps on a local Ray instance (2 CPUs, loopback), then the
per-episode shield counts a callback logged from ``info["shield"]``.
"""

from __future__ import annotations

import math
from typing import Any

import gymnasium as gym
import pytest

pytestmark = [pytest.mark.slow, pytest.mark.highway]

ray = pytest.importorskip("ray", reason="the [ray] extra is not installed")
pytest.importorskip("ray.rllib", reason="RLlib's requirements (the [ray] extra) are missing")

from ray.rllib.algorithms.ppo import PPOConfig  # noqa: E402
from ray.rllib.callbacks.callbacks import RLlibCallback  # noqa: E402
from ray.tune.registry import register_env  # noqa: E402


def shielded_highway(config: Any) -> gym.Env[Any, Any]:
    import safe_llm_gym.envs  # noqa: F401 -- registers SafeLLM/* where RLlib samples

    return gym.wrappers.FlattenObservation(
        gym.make("SafeLLM/Highway-v0", shield_mode="replace"))


class ShieldCounts(RLlibCallback):  # type: ignore[misc]
    def on_episode_end(self, *, episode: Any, metrics_logger: Any, **kwargs: Any) -> None:
        infos = episode.get_infos()[1:]  # the reset's info has no step of the shield
        shield = [info.get("shield") for info in infos]
        metrics_logger.log_value("steps_with_shield_info",
                                 sum(s is not None for s in shield) / max(1, len(infos)))
        metrics_logger.log_value("shield_replaced", sum(bool(s and s["replaced"])
                                                        for s in shield))


def test_rllib_ppo_trains_on_a_shielded_env() -> None:
    from safe_llm_gym.eval.executors import ray_init_local

    ray_init_local(num_cpus=2)
    try:
        register_env("shielded-highway-test", shielded_highway)
        algo = (PPOConfig().environment("shielded-highway-test").callbacks(ShieldCounts)
                .env_runners(num_env_runners=0)
                .training(train_batch_size_per_learner=200, minibatch_size=50, num_epochs=2)
                .debugging(seed=0).build_algo())
        try:
            result = algo.train()
        finally:
            algo.stop()
    finally:
        ray.shutdown()
    metrics = result["env_runners"]
    assert metrics["num_env_steps_sampled_lifetime"] == 200
    assert metrics["steps_with_shield_info"] == 1.0  # every step RLlib took went through it
    # the untrained policy proposes unsafe actions, and the shield replaces them
    assert metrics["shield_replaced"] > 0
    learner = result["learners"]["default_policy"]
    assert learner["num_module_steps_trained"] > 0  # PPO updated the policy on those steps
    assert math.isfinite(learner["total_loss"])
