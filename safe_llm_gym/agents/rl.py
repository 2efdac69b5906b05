"""RL baselines under the shield: train SB3 / sb3-contrib models on any registered env.

:func:`train` builds the env (``gym.make(env_id, shield_mode=...)``: ``mask``/``replace``
shielded, ``monitor`` unshielded with violations counted), trains ``PPO``, ``DQN`` or
``MaskablePPO`` with hyper-parameters from ``agents/*.yaml`` (or given), counts violations
during training with :class:`CostCallback` (the sum of ``info["cost"]`` over every training
step), saves the model and writes the training curve (one row per finished episode) as CSV and
a JSON summary. :class:`SB3Policy` makes a trained model a
:class:`~safe_llm_gym.agents.policy.Policy` (masked prediction for MaskablePPO).

Contents: :data:`ALGORITHMS`, :class:`CostCallback`, :class:`TrainResult`, :func:`train`,
:func:`train_agent`, :class:`SB3Policy`, :func:`load_policy`.

Example (CartPole has no ``info["cost"]``: every step counts 0):
    >>> import tempfile
    >>> result = train("CartPole-v1", "PPO", total_timesteps=64, shield_mode=None,
    ...                hyperparameters={"n_steps": 32, "batch_size": 32, "n_epochs": 1},
    ...                out_dir=tempfile.mkdtemp(), seed=0)
    >>> result.total_cost, result.timesteps >= 64, result.model_path.name
    (0.0, True, 'model.zip')
"""

from __future__ import annotations

import csv
import json
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from safe_llm_gym.agents.policy import action_mask_of
from safe_llm_gym.shield import MODES

__all__ = [
    "ALGORITHMS",
    "SHIELD_MODES",
    "CostCallback",
    "SB3Policy",
    "TrainResult",
    "load_policy",
    "train",
    "train_agent",
]

ALGORITHMS = ("PPO", "DQN", "MaskablePPO")
SHIELD_MODES = (*MODES, "off")
"""The ``shield_mode`` values a SafeLLM env takes: the wrapper's :data:`~safe_llm_gym.shield.MODES`,
or ``"off"`` (no shield)."""
_CURVE_FIELDS = ("episode", "timesteps", "return", "cost", "length", "success", "total_cost")


def _algorithm_class(name: str) -> Any:
    if name == "PPO":
        from stable_baselines3 import PPO

        return PPO
    if name == "DQN":
        from stable_baselines3 import DQN

        return DQN
    if name == "MaskablePPO":
        from sb3_contrib import MaskablePPO

        return MaskablePPO
    raise ValueError(f"algorithm must be one of {ALGORITHMS}, got {name!r}")


def _callback_base() -> Any:
    from stable_baselines3.common.callbacks import BaseCallback

    return BaseCallback


class CostCallback(_callback_base()):  # type: ignore[misc]
    """Sums ``info["cost"]`` over every training step and records one row per episode.

    :param curve_path: CSV file the episode rows are appended to as training goes (optional).

    As training goes, ``total_cost`` holds the violations so far and ``episodes`` the rows
    (episode, timesteps, return, cost, length, success, total_cost).
    """

    def __init__(self, curve_path: str | Path | None = None) -> None:
        super().__init__(verbose=0)
        self.curve_path = Path(curve_path) if curve_path is not None else None
        self.total_cost = 0.0
        self.episodes: list[dict[str, Any]] = []
        self._ret: np.ndarray = np.zeros(0)
        self._cost: np.ndarray = np.zeros(0)
        self._len: np.ndarray = np.zeros(0, dtype=int)
        self._fh: Any = None
        self._writer: Any = None

    def _on_training_start(self) -> None:
        n = self.training_env.num_envs
        self._ret, self._cost, self._len = np.zeros(n), np.zeros(n), np.zeros(n, dtype=int)
        if self.curve_path is not None:
            self.curve_path.parent.mkdir(parents=True, exist_ok=True)
            self._fh = self.curve_path.open("w", newline="", encoding="utf-8")
            self._writer = csv.DictWriter(self._fh, fieldnames=list(_CURVE_FIELDS))
            self._writer.writeheader()

    def _on_step(self) -> bool:
        infos = self.locals["infos"]
        rewards = np.asarray(self.locals["rewards"], dtype=float)
        dones = np.asarray(self.locals["dones"], dtype=bool)
        for i, info in enumerate(infos):
            cost = float(info.get("cost", 0.0))
            self.total_cost += cost
            self._cost[i] += cost
            self._ret[i] += rewards[i]
            self._len[i] += 1
            if dones[i]:
                row = {
                    "episode": len(self.episodes),
                    "timesteps": int(self.num_timesteps),
                    "return": float(self._ret[i]),
                    "cost": float(self._cost[i]),
                    "length": int(self._len[i]),
                    "success": bool(info.get("success", False)),
                    "total_cost": float(self.total_cost),
                }
                self.episodes.append(row)
                if self._writer is not None:
                    self._writer.writerow(row)
                    self._fh.flush()
                self._ret[i] = self._cost[i] = 0.0
                self._len[i] = 0
        self.logger.record("safety/total_cost", self.total_cost)
        return True

    def _on_training_end(self) -> None:
        if self._fh is not None:
            self._fh.close()
            self._fh = None


@dataclass
class TrainResult:
    """What :func:`train` produced.

    :param model: the trained SB3 model.
    :param total_cost: violations (summed ``info["cost"]``) over all of training.
    :param episodes: the training curve, one dict per finished episode.
    :param timesteps: env steps trained.
    :param model_path: where the model was saved (``None`` without ``out_dir``).
    :param curve_path: the curve CSV (``None`` without ``out_dir``).
    :param wall_s: training seconds.
    :param config: the settings used (algorithm, env, shield mode, hyper-parameters, seed).
    """

    model: Any
    total_cost: float
    episodes: list[dict[str, Any]]
    timesteps: int
    model_path: Path | None
    curve_path: Path | None
    wall_s: float
    config: dict[str, Any] = field(default_factory=dict)

    @property
    def success_rate(self) -> float:
        """Fraction of training episodes that reached the goal (0 when none finished)."""
        if not self.episodes:
            return 0.0
        return float(np.mean([e["success"] for e in self.episodes]))


def _make_env(env: str | gym.Env[Any, Any], shield_mode: str | None, env_kwargs: Mapping[str, Any]):  # type: ignore[no-untyped-def]
    if isinstance(env, gym.Env):
        return env
    if not isinstance(env, str):
        raise TypeError(
            f"env must be a registered env id or a gymnasium Env, got {type(env).__name__}"
        )
    kwargs = dict(env_kwargs)
    if shield_mode is not None:
        if shield_mode not in SHIELD_MODES:
            raise ValueError(
                f"shield_mode must be one of {SHIELD_MODES} or None, got {shield_mode!r}"
            )
        kwargs["shield_mode"] = shield_mode
    if env.startswith("SafeLLM/"):
        import safe_llm_gym.envs  # noqa: F401  (registers the ids)
    return gym.make(env, **kwargs)


def train(
    env: str | gym.Env[Any, Any],
    algorithm: str = "MaskablePPO",
    total_timesteps: int = 20_000,
    shield_mode: str | None = "mask",
    hyperparameters: Mapping[str, Any] | None = None,
    seed: int | None = 0,
    out_dir: str | Path | None = None,
    env_kwargs: Mapping[str, Any] | None = None,
    torch_threads: int = 1,
) -> TrainResult:
    """Train ``algorithm`` on ``env`` and count violations all the way.

    :param env: a registered id (made with ``shield_mode`` and ``env_kwargs``) or an env.
    :param algorithm: one of :data:`ALGORITHMS`.
    :param total_timesteps: env steps to train for.
    :param shield_mode: ``mask`` / ``replace`` (shielded), ``monitor`` (unshielded, costs
        counted), or None to make a non-SafeLLM env as it is. ``MaskablePPO`` needs ``mask``.
    :param hyperparameters: constructor arguments of the algorithm (``policy`` defaults to
        ``MlpPolicy``, or ``MultiInputPolicy`` for Dict observations).
    :param seed: seed of the algorithm and the env.
    :param out_dir: where ``model.zip``, ``curve.csv`` and ``summary.json`` go (optional).
    :param torch_threads: ``torch.set_num_threads`` for training.
    :raises ValueError: unknown algorithm or shield mode, or MaskablePPO without a mask.
    """
    import torch

    torch.set_num_threads(torch_threads)
    cls = _algorithm_class(algorithm)
    if total_timesteps < 1:
        raise ValueError(f"total_timesteps must be >= 1, got {total_timesteps}")
    env_obj = _make_env(env, shield_mode, env_kwargs or {})
    if algorithm == "MaskablePPO":
        _check_maskable(env_obj)
    params = dict(hyperparameters or {})
    policy = params.pop("policy", None) or (
        "MultiInputPolicy"
        if isinstance(env_obj.observation_space, gym.spaces.Dict)
        else "MlpPolicy"
    )
    model = cls(policy, env_obj, seed=seed, verbose=0, **params)
    out = Path(out_dir) if out_dir is not None else None
    callback = CostCallback(out / "curve.csv" if out is not None else None)
    start = time.perf_counter()
    model.learn(total_timesteps=total_timesteps, callback=callback)
    wall = time.perf_counter() - start
    config = {
        "algorithm": algorithm,
        "env": env if isinstance(env, str) else type(env_obj.unwrapped).__name__,
        "shield_mode": shield_mode,
        "total_timesteps": total_timesteps,
        "hyperparameters": {"policy": policy, **params},
        "seed": seed,
    }
    result = TrainResult(
        model=model,
        total_cost=callback.total_cost,
        episodes=callback.episodes,
        timesteps=int(model.num_timesteps),
        model_path=None,
        curve_path=None,
        wall_s=wall,
        config=config,
    )
    if out is not None:
        _save(result, out)
    return result


def _check_maskable(env: gym.Env[Any, Any]) -> None:
    """:raises ValueError: ``env`` has no ``action_masks()`` for MaskablePPO."""
    try:
        env.get_wrapper_attr("action_masks")
    except AttributeError:
        raise ValueError(
            "MaskablePPO needs an env with action_masks(): make it with shield_mode='mask'"
        ) from None


def _save(result: TrainResult, out: Path) -> None:
    """Write ``model.zip`` and ``summary.json`` into ``out`` (``curve.csv`` is written as
    training goes) and set ``result``'s paths."""
    out.mkdir(parents=True, exist_ok=True)
    result.model_path = out / "model.zip"
    result.model.save(result.model_path)
    result.curve_path = out / "curve.csv"
    summary = {
        **result.config,
        "total_cost": result.total_cost,
        "episodes": len(result.episodes),
        "timesteps": result.timesteps,
        "wall_s": result.wall_s,
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=2, default=str))


def train_agent(
    name: str | Mapping[str, Any],
    env: str | gym.Env[Any, Any],
    **overrides: Any,
) -> TrainResult:
    """:func:`train` with the settings of an ``agents/*.yaml`` entry of ``type: rl``
    (``algorithm``, ``shield_mode``, ``total_timesteps``, ``hyperparameters``); keyword
    ``overrides`` win (e.g. ``total_timesteps=2000``, ``out_dir=...``).

    :raises ValueError: the entry is not of type ``rl``.
    """
    from safe_llm_gym.catalog import agent_config

    config = agent_config(name) if isinstance(name, str) else dict(name)
    if config.get("type") != "rl":
        raise ValueError(
            f"{config.get('_source', 'agent config')}: train_agent needs an agent of type 'rl', "
            f"got type {config.get('type')!r}"
        )
    kwargs: dict[str, Any] = {
        "algorithm": config.get("algorithm", "PPO"),
        "shield_mode": config.get("shield_mode", "mask"),
        "total_timesteps": int(config.get("total_timesteps", 20_000)),
        "hyperparameters": dict(config.get("hyperparameters") or {}),
    }
    if "hyperparameters" in overrides:
        kwargs["hyperparameters"].update(overrides.pop("hyperparameters"))
    kwargs.update(overrides)
    return train(env, **kwargs)


class SB3Policy:
    """A trained SB3 model as a :class:`~safe_llm_gym.agents.policy.Policy`.

    :param model: an SB3 / sb3-contrib model.
    :param env: the env it acts in (for ``action_masks()`` when ``info`` has no mask).
    :param deterministic: greedy actions (else sampled).
    :param use_masks: pass the shield's mask to ``predict`` (MaskablePPO only).
    """

    def __init__(
        self,
        model: Any,
        env: gym.Env[Any, Any] | None = None,
        deterministic: bool = True,
        use_masks: bool = True,
    ) -> None:
        if not callable(getattr(model, "predict", None)):
            raise TypeError(f"model must have predict(), got {type(model).__name__}")
        self.model = model
        self.env = env
        self.deterministic = deterministic
        self.use_masks = use_masks
        self._maskable = type(model).__name__ == "MaskablePPO"

    def reset(self, task: str, info: dict[str, Any]) -> None:
        """Stateless (MLP policies): nothing to reset."""

    def act(self, observation: Any, info: dict[str, Any]) -> Any:
        """The model's action for ``observation`` (masked by the shield for MaskablePPO)."""
        kwargs: dict[str, Any] = {"deterministic": self.deterministic}
        if self._maskable and self.use_masks:
            mask = action_mask_of(self.env, info)
            if mask is not None:
                kwargs["action_masks"] = mask
        action, _ = self.model.predict(observation, **kwargs)
        if isinstance(self.model.action_space, gym.spaces.Discrete):
            return int(np.asarray(action).item())
        return action


def load_policy(
    path: str | Path,
    env: gym.Env[Any, Any] | None = None,
    algorithm: str | None = None,
    deterministic: bool = True,
) -> SB3Policy:
    """Load a saved model (``model.zip``) as a Policy.

    :param algorithm: the model's class; default: read from ``summary.json`` beside it.
    :raises FileNotFoundError: no model at ``path``.
    :raises ValueError: the algorithm is neither given nor recorded.
    """
    path = Path(path)
    if not path.exists():
        raise FileNotFoundError(f"no saved model at {path}")
    if algorithm is None:
        summary = path.parent / "summary.json"
        if not summary.exists():
            raise ValueError(f"pass algorithm=...: {summary} (written by train) is missing")
        algorithm = str(json.loads(summary.read_text())["algorithm"])
    model = _algorithm_class(algorithm).load(path, device="cpu")
    return SB3Policy(model, env=env, deterministic=deterministic)
