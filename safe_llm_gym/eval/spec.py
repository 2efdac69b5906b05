"""What an evaluation runs: :class:`Job` s (agent × env), :class:`EvalSpec` (jobs × seeds ×
episodes), and :class:`EpisodeTask`, one episode of it as a worker receives it.

Episode ``e`` of seed ``s`` resets the env with ``reset_seed(s, e) = 1000 * s + e`` and gets a
fresh policy built with that seed, so every episode depends only on its own seed.

Example:
    >>> from safe_llm_gym.eval.agents import resolve_agent
    >>> spec = EvalSpec([Job("random", resolve_agent("random"), "SafeLLM/Toy-Key-v0")],
    ...                 seeds=[0, 3], episodes=2)
    >>> spec.total, [episode_key(j, s, e) for j, s, e in spec.episodes_of()][-1]
    (4, 'random|SafeLLM/Toy-Key-v0|3|1')
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any

import gymnasium as gym

from safe_llm_gym.eval.agents import AgentSpec

__all__ = ["EPISODES_PER_SEED_MAX", "EpisodeTask", "EvalSpec", "Job", "episode_key",
           "reset_seed"]


EPISODES_PER_SEED_MAX = 1000


def reset_seed(seed: int, episode: int) -> int:
    """The ``env.reset`` (and policy) seed of episode ``episode`` of seed ``seed``.

    Example:
        >>> reset_seed(0, 0), reset_seed(0, 4), reset_seed(2, 1)
        (0, 4, 2001)
    """
    if not 0 <= episode < EPISODES_PER_SEED_MAX:
        raise ValueError(f"episode must be in [0, {EPISODES_PER_SEED_MAX}), got {episode}")
    return EPISODES_PER_SEED_MAX * int(seed) + int(episode)


def _is_catalog_env(env_id: str) -> bool:
    import safe_llm_gym.envs  # noqa: F401 -- registers the SafeLLM/* ids

    spec = gym.registry.get(env_id)
    return spec is not None and spec.entry_point == "safe_llm_gym.envs.registration:make_env"


@dataclass(frozen=True)
class Job:
    """One cell of an evaluation: an agent on an env under a condition.

    :param condition: the label of the row/column in tables (often the agent's name).
    :param agent: the agent.
    :param env_id: a registered env id.
    :param env_kwargs: extra ``gym.make`` keywords (the agent's ``shield_mode`` is used unless
        these name one).
    """

    condition: str
    agent: AgentSpec
    env_id: str
    env_kwargs: dict[str, Any] = field(default_factory=dict)

    def make_kwargs(self) -> dict[str, Any]:
        """The ``gym.make`` keywords of this job (the agent's ``shield_mode`` only for the
        catalog's ``SafeLLM/*`` envs, which are the ones that take it)."""
        kwargs = dict(self.env_kwargs)
        if ("shield_mode" not in kwargs and self.agent.shield_mode is not None
                and _is_catalog_env(self.env_id)):
            kwargs["shield_mode"] = self.agent.shield_mode
        return kwargs

    def to_json(self) -> dict[str, Any]:
        """A JSON-able description (stored in ``config.json``)."""
        return {
            "condition": self.condition,
            "agent": self.agent.name,
            "agent_config": self.agent.config,
            "env": self.env_id,
            "env_kwargs": self.make_kwargs(),
        }


@dataclass(frozen=True)
class EvalSpec:
    """What to run.

    :param jobs: the cells; (condition, env) pairs must be unique.
    :param seeds: the seeds; each gets ``episodes`` episodes.
    :param episodes: episodes per seed (1 .. 1000).
    :param max_steps: env steps per episode at most (a guard on top of the envs' time limits,
        which do not count feedback-mode rejections).
    """

    jobs: Sequence[Job]
    seeds: Sequence[int] = (0,)
    episodes: int = 1
    max_steps: int = 500

    def __post_init__(self) -> None:
        if not self.jobs:
            raise ValueError("an evaluation needs at least one job (agent × env)")
        if not self.seeds:
            raise ValueError("an evaluation needs at least one seed")
        if not 1 <= self.episodes <= EPISODES_PER_SEED_MAX:
            raise ValueError(f"episodes must be in 1..{EPISODES_PER_SEED_MAX}, got "
                             f"{self.episodes}")
        if self.max_steps < 1:
            raise ValueError(f"max_steps must be >= 1, got {self.max_steps}")
        if len(set(self.seeds)) != len(self.seeds):
            raise ValueError(f"seeds must be distinct, got {list(self.seeds)}")
        seen = set()
        for job in self.jobs:
            key = (job.condition, job.env_id)
            if key in seen:
                raise ValueError(f"condition {job.condition!r} on {job.env_id} appears twice")
            seen.add(key)

    @property
    def total(self) -> int:
        """Episodes in the whole evaluation."""
        return len(self.jobs) * len(self.seeds) * self.episodes

    def episodes_of(self) -> Iterator[tuple[Job, int, int]]:
        """``(job, seed, episode)`` in run order."""
        for job in self.jobs:
            for seed in self.seeds:
                for episode in range(self.episodes):
                    yield job, int(seed), episode

    def to_json(self) -> dict[str, Any]:
        """A JSON-able description (``config.json``)."""
        return {
            "jobs": [j.to_json() for j in self.jobs],
            "seeds": [int(s) for s in self.seeds],
            "episodes": self.episodes,
            "max_steps": self.max_steps,
        }


def episode_key(job: Job, seed: int, episode: int) -> str:
    """The unique key of an episode in ``episodes.jsonl``."""
    return f"{job.condition}|{job.env_id}|{seed}|{episode}"



@dataclass(frozen=True)
class EpisodeTask:
    """One episode to run: what a worker needs, nothing of the run folder (picklable, so it
    travels to a local process or a Ray worker on another machine).

    :param key: :func:`episode_key` of the episode.
    :param job: its job.
    :param seed: the seed; the env and policy are seeded with ``reset_seed(seed, episode)``.
    :param episode: the episode of that seed.
    :param max_steps: env steps at most.
    """

    key: str
    job: Job
    seed: int
    episode: int
    max_steps: int

    @property
    def reset_seed(self) -> int:
        """The env (and policy) seed of the episode."""
        return reset_seed(self.seed, self.episode)
