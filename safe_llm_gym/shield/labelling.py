"""Labelling: give any Gymnasium env the AP labels the shield monitors.

Contents:

* :class:`LabellingWrapper` -- adds ``propositions`` and ``info["labels"]`` to an env that
  has neither, from a user function of the step's outcome. Shield it with
  :class:`~safe_llm_gym.shield.ShieldWrapper`, which then predicts labels by simulating each
  candidate action on a deep copy (no ``preview`` needed).
* :data:`Labeller` -- the labelling function's type.

Example:
    >>> import gymnasium as gym
    >>> from safe_llm_gym.shield import ShieldWrapper
    >>> def label(obs, action, reward, terminated, info):
    ...     return {"far_left"} if obs[0] < -0.3 else set()
    >>> env = LabellingWrapper(gym.make("CartPole-v1"), ["far_left"], label)
    >>> env = ShieldWrapper(env, [("stay", "G !far_left", "Keep the cart right of -0.3.")])
    >>> _ = env.reset(seed=0)
    >>> for _ in range(100):
    ...     mask = env.action_masks()
    ...     _, _, terminated, truncated, info = env.step(int(mask.argmax()))
    ...     assert "far_left" not in info["label"]
    ...     if terminated or truncated:
    ...         break
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from typing import Any

import gymnasium as gym

__all__ = ["Labeller", "LabellingWrapper"]

Labeller = Callable[[Any, Any, float, bool, dict[str, Any]], Iterable[str]]
"""``labeller(observation, action, reward, terminated, info) -> AP names true now``."""


class LabellingWrapper(gym.Wrapper[Any, Any, Any, Any], gym.utils.RecordConstructorArgs):
    """Adds ``propositions``, ``obstacle_propositions`` and ``info["labels"]`` to an env.

    :param env: any env.
    :param propositions: the AP vocabulary the labeller may report.
    :param labeller: maps a step's ``(observation, action, reward, terminated, info)`` to the
        set of AP names true after it (must be deterministic for shielding).
    :param obstacle_propositions: the APs FindObstacle may report (a subset of propositions).

    :raises ValueError: a labeller reports an AP outside ``propositions`` (at that step), or
        ``obstacle_propositions`` is not a subset of ``propositions``.
    :raises TypeError: ``labeller`` is not callable.
    """

    def __init__(
        self,
        env: gym.Env[Any, Any],
        propositions: Sequence[str],
        labeller: Labeller,
        obstacle_propositions: Sequence[str] = (),
    ) -> None:
        # Gymnasium's RecordConstructorArgs pattern (every argument by name): a deliberate
        # repeat of the other wrappers' and envs' lists
        gym.utils.RecordConstructorArgs.__init__(
            self,
            propositions=propositions,
            labeller=labeller,
            obstacle_propositions=obstacle_propositions,
        )
        gym.Wrapper.__init__(self, env)
        if not callable(labeller):
            raise TypeError(f"labeller must be callable, got {type(labeller).__name__}")
        if isinstance(propositions, str):
            raise TypeError("propositions must be a sequence of AP names, not a string")
        self.propositions: tuple[str, ...] = tuple(propositions)
        unknown = set(obstacle_propositions) - set(self.propositions)
        if unknown:
            raise ValueError(
                f"obstacle_propositions {sorted(unknown)} are not in propositions "
                f"{list(self.propositions)}"
            )
        self.obstacle_propositions: tuple[str, ...] = tuple(obstacle_propositions)
        self.labeller = labeller
        self._known = frozenset(self.propositions)

    def step(self, action: Any) -> tuple[Any, Any, bool, bool, dict[str, Any]]:
        """Step the env and add ``info["labels"]`` (one label per step)."""
        obs, reward, terminated, truncated, info = self.env.step(action)
        label = frozenset(self.labeller(obs, action, float(reward), bool(terminated), info))
        extra = label - self._known
        if extra:
            raise ValueError(
                f"the labeller reported {sorted(extra)}, which are not in propositions "
                f"{list(self.propositions)}"
            )
        info = dict(info)
        info["labels"] = [label]
        return obs, reward, terminated, truncated, info
