"""Making a Policy from an ``agents/*.yaml`` entry (or a mapping of the same shape).

:func:`make_agent` is the one builder of policies from agent configs: the evaluation
runner's :func:`safe_llm_gym.eval.agents.make_policy` calls it with the episode seed.

Entry types (:data:`AGENT_TYPES`) and the keys each takes:

* ``llm`` -- :class:`~safe_llm_gym.agents.llm.planner.LLMPlanner`: ``mode``, ``prompt`` (a
  template name of ``agents/*.yaml``, or a template mapping: see
  :meth:`~safe_llm_gym.agents.llm.prompts.PromptTemplate.from_mapping`), ``backend`` (a
  mapping with a ``kind``; see :mod:`safe_llm_gym.agents.llm.factory`), ``max_retries``,
  ``max_tokens``, ``max_actions_in_prompt``, ``action_filter`` (default ``executable``),
  ``temperature``, ``seed``, ``cache`` (response cache: true, false or a file), ``log``
  (call log file), ``choose`` (choose among the listed actions instead of free text),
  ``library`` (a plan library for ProgPrompt-style example plans), ``examples_k`` and
  ``rules_text`` (supervised/constrained: the rules in words too, as ``nl`` has them),
  ``rule_examples`` (where the rule demonstrations stand among the example plans),
  ``rule_match`` (how they are matched to a rule: its words, or its words in order);
* ``rl`` -- a trained model (:func:`~safe_llm_gym.agents.rl.load_policy`): needs
  ``model_path`` (or ``model``; usually given as an override after
  :func:`~safe_llm_gym.agents.rl.train`), ``algorithm``, ``deterministic`` (default true);
  ``total_timesteps`` and ``hyperparameters`` are for training
  (:func:`~safe_llm_gym.agents.rl.train_agent`) and are not used here;
* ``random`` -- :class:`~safe_llm_gym.agents.policy.RandomPolicy` (``seed``; ``use_mask``,
  default: true only for ``shield_mode: mask``);
* ``search`` -- :class:`~safe_llm_gym.agents.search.SearchPlanner` (``rule_blind``,
  ``prune``, ``full_search``, ``max_nodes``, ``replan``, ``weight``, ``time_limit``,
  ``fallback_time_limit``);
* ``python`` -- any Policy: ``factory: "module:function"`` called as
  ``factory(env=env, seed=seed, **options)`` (``options``: a mapping; ``seed``).

Every entry may name the ``shield_mode`` it expects the env to be made with
(:func:`shield_mode_of`); ``description`` is free text. Any other key is an error that names
the entry's YAML file and line.

Seeds: with ``episode_seed=`` (the eval runner's per-episode seed) a ``random`` policy and a
``python`` factory get that seed, and an ``llm`` planner gets it only at ``temperature`` > 0
or with a plan ``library`` (at temperature 0 a seed changes nothing but the response-cache
key, so it is left out and identical prompts are answered once; with a library it draws the
example plans); a config ``seed`` is then not used. Without an episode
seed the config's ``seed`` (if any) is used as it is.

Contents: :data:`AGENT_TYPES`, :func:`make_agent`, :func:`shield_mode_of`.

Example:
    >>> import gymnasium as gym
    >>> env = gym.make("CartPole-v1")
    >>> type(make_agent("random", env)).__name__
    'RandomPolicy'
    >>> shield_mode_of("gemma-supervised")
    'feedback'
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any, NamedTuple

import gymnasium as gym

from safe_llm_gym.agents.policy import Policy, RandomPolicy
from safe_llm_gym.catalog import agent_config, load_reference

__all__ = ["AGENT_TYPES", "make_agent", "shield_mode_of"]

AGENT_TYPES = ("llm", "rl", "random", "search", "python")
_COMMON = ("type", "description", "shield_mode", "_source")
_KEYS: dict[str, tuple[str, ...]] = {
    "llm": (
        "mode",
        "prompt",
        "backend",
        "max_retries",
        "max_tokens",
        "max_actions_in_prompt",
        "action_filter",
        "temperature",
        "seed",
        "cache",
        "log",
        "choose",
        "library",
        "examples_k",
        "rules_text",
        "rule_examples",
        "rule_match",
    ),
    "rl": (
        "model_path",
        "model",
        "algorithm",
        "deterministic",
        "total_timesteps",
        "hyperparameters",
    ),
    "random": ("seed", "use_mask"),
    "search": ("rule_blind", "prune", "full_search", "max_nodes", "replan", "weight",
               "time_limit", "fallback_time_limit"),
    "python": ("factory", "options", "seed"),
}


def _config(agent: str | Mapping[str, Any], overrides: Mapping[str, Any]) -> dict[str, Any]:
    config = agent_config(agent) if isinstance(agent, str) else dict(agent)
    for key, value in overrides.items():
        if key == "backend" and isinstance(value, Mapping):
            config["backend"] = {**dict(config.get("backend") or {}), **value}
        else:
            config[key] = value
    kind = config.get("type")
    if kind not in AGENT_TYPES:
        raise ValueError(
            f"{config.get('_source', 'agent config')}: type must be one of {AGENT_TYPES}, "
            f"got {kind!r}"
        )
    return config


def shield_mode_of(agent: str | Mapping[str, Any]) -> str | None:
    """The shield mode an agent expects its env to be made with (None when it does not say)."""
    config = agent_config(agent) if isinstance(agent, str) else dict(agent)
    mode = config.get("shield_mode")
    return None if mode is None else str(mode)


def _check_keys(config: Mapping[str, Any], allowed: tuple[str, ...], source: str) -> None:
    unknown = sorted(set(config) - set(allowed) - set(_COMMON))
    if unknown:
        raise ValueError(
            f"{source}: agent of type {config['type']!r} does not take {unknown}; it takes "
            f"{sorted(allowed)}"
        )


def _seconds(value: Any) -> float | None:
    return None if value is None else float(value)


def make_agent(
    agent: str | Mapping[str, Any],
    env: gym.Env[Any, Any],
    *,
    episode_seed: int | None = None,
    name: str | None = None,
    **overrides: Any,
) -> Policy:
    """The Policy an agent entry describes, wired to ``env``.

    :param agent: an entry name of ``agents/*.yaml`` or a mapping of the same shape (see the
        module docstring for the types and their keys).
    :param env: the env the policy acts in (made with the entry's ``shield_mode``).
    :param episode_seed: the seed of the episode the policy is made for (the eval runner
        makes a fresh policy per episode): it seeds ``random`` and ``python`` agents, and
        ``llm`` agents only at temperature > 0 (see the module docstring); ``None``: the
        config's own ``seed``, if any.
    :param name: the agent's name in messages and in the name of an inline prompt template
        (default: ``agent`` when it is a catalog name).
    :param overrides: entry keys to replace (``seed=3``, ``model_path=...``,
        ``backend={"model": "gpt-4o"}`` merges into the backend block, ``log=...`` sets the
        call log file, ``cache=False`` switches the response cache off).
    :raises ValueError: unknown type or keys (the message names the YAML file and line), or a
        config its type cannot use (an llm agent without a backend ``kind``, an rl agent
        without a model).
    :raises KeyError: ``agent`` is not a catalog name.

    Example:
        >>> import gymnasium as gym
        >>> env = gym.make("CartPole-v1")
        >>> def actions(policy):
        ...     return [policy.act(None, {}) for _ in range(8)]
        >>> actions(make_agent("random", env, episode_seed=7)) == actions(
        ...     make_agent("random", env, episode_seed=7))
        True
        >>> make_agent({"type": "random", "speed": 2}, env)
        Traceback (most recent call last):
        ...
        ValueError: agent config: agent of type 'random' does not take ['speed']; it takes ['seed', 'use_mask']
    """  # noqa: E501
    config = _config(agent, overrides)
    kind = str(config["type"])
    label = name if name is not None else agent if isinstance(agent, str) else "agent"
    source = str(config.get("_source") or (f"agent {name!r}" if name else "agent config"))
    _check_keys(config, _KEYS[kind], source)
    return _BUILDERS[kind](config, env, _Where(label, source), episode_seed)


class _Where(NamedTuple):
    """How an entry is named: ``label`` in an inline prompt template's name, ``source`` (its
    YAML file and line, or ``agent 'name'``) in error messages."""

    label: str
    source: str


def _make_llm(
    config: dict[str, Any], env: gym.Env[Any, Any], where: _Where, episode_seed: int | None
) -> Policy:
    """An :class:`~safe_llm_gym.agents.llm.planner.LLMPlanner` for an ``llm`` entry."""
    from safe_llm_gym.agents.llm.factory import make_client
    from safe_llm_gym.agents.llm.planner import LLMPlanner

    source = where.source
    block = config.get("backend")
    if block is not None and not isinstance(block, Mapping):
        raise ValueError(
            f"{source}: an llm agent needs a 'backend:' mapping, got {type(block).__name__}"
        )
    backend = dict(block or {})
    if "kind" not in backend:
        raise ValueError(f"{source}: backend needs a 'kind'")
    client = make_client(backend, cache=config.get("cache"), log=config.get("log"))
    kwargs: dict[str, Any] = {
        k: config[k]
        for k in (
            "max_retries", "max_tokens", "max_actions_in_prompt", "choose", "library",
            "examples_k", "rules_text", "rule_examples", "rule_match",
        )
        if k in config
    }
    prompt = config.get("prompt", "household")
    if isinstance(prompt, Mapping):
        from safe_llm_gym.agents.llm.prompts import PromptTemplate

        prompt = PromptTemplate.from_mapping(f"{where.label}.prompt", dict(prompt), source)
    temperature = float(config.get("temperature", 0.0))
    if episode_seed is None:
        seed = config.get("seed")
    else:
        # at temperature 0 the seed changes nothing but the cache key: leave it out so
        # identical prompts are answered once -- unless it draws the example plans (a
        # library), where it only changes which examples the prompt shows
        seed = episode_seed if temperature > 0 or config.get("library") else None
    return LLMPlanner.for_env(
        env,
        client,
        mode=str(config.get("mode", "supervised")),
        action_filter=str(config.get("action_filter", "executable")),
        prompt=prompt,
        temperature=temperature,
        seed=seed,
        **kwargs,
    )


def _make_random(
    config: dict[str, Any], env: gym.Env[Any, Any], where: _Where, episode_seed: int | None
) -> Policy:
    """A :class:`~safe_llm_gym.agents.policy.RandomPolicy` for a ``random`` entry."""
    # only a mask-mode agent may pick among the safe actions: an unshielded (monitor)
    # random baseline that used env.action_masks() would in effect be shielded
    return RandomPolicy(
        env.action_space,
        seed=config.get("seed") if episode_seed is None else episode_seed,
        env=env,
        use_mask=bool(config.get("use_mask", config.get("shield_mode") == "mask")),
    )


def _make_search(
    config: dict[str, Any], env: gym.Env[Any, Any], where: _Where, episode_seed: int | None
) -> Policy:
    """A :class:`~safe_llm_gym.agents.search.SearchPlanner` for a ``search`` entry."""
    from safe_llm_gym.agents.search import SearchPlanner

    options: dict[str, Any] = {}
    if "weight" in config:
        options["weight"] = float(config["weight"])
    for key in ("time_limit", "fallback_time_limit"):
        if key in config:
            options[key] = _seconds(config[key])
    if "max_nodes" in config:
        options["max_nodes"] = int(config["max_nodes"])
    return SearchPlanner(
        env,
        rule_blind=bool(config.get("rule_blind", False)),
        prune=bool(config.get("prune", True)),
        full_search=bool(config.get("full_search", True)),
        replan=bool(config.get("replan", True)),
        **options,
    )


def _make_python(
    config: dict[str, Any], env: gym.Env[Any, Any], where: _Where, episode_seed: int | None
) -> Policy:
    """What a ``python`` entry's ``factory`` returns for ``env``."""
    factory = config.get("factory")
    if not isinstance(factory, str):
        raise ValueError(f"{where.source}: a python agent needs factory: module:function")
    extra = config.get("options") or {}
    if not isinstance(extra, Mapping):
        raise ValueError(f"{where.source}: a python agent's options must be a mapping")
    seed = config.get("seed") if episode_seed is None else episode_seed
    make = load_reference(factory, "factory", callable_only=True)
    policy: Policy = make(env=env, seed=seed, **dict(extra))
    return policy


def _make_rl(
    config: dict[str, Any], env: gym.Env[Any, Any], where: _Where, episode_seed: int | None
) -> Policy:
    """A trained model (:func:`~safe_llm_gym.agents.rl.load_policy`) for an ``rl`` entry."""
    from safe_llm_gym.agents.rl import load_policy

    path = config.get("model_path") or config.get("model")
    if not path:
        raise ValueError(
            f"{where.source}: an rl agent needs model_path=... (or 'model: PATH/model.zip' in "
            "its config; --agent-option model=PATH on the command line): a model.zip written "
            "by safe_llm_gym.agents.rl.train / `safe-llm-gym train`"
        )
    algorithm = config.get("algorithm")
    return load_policy(
        Path(str(path)),
        env=env,
        algorithm=None if algorithm is None else str(algorithm),
        deterministic=bool(config.get("deterministic", True)),
    )


_BUILDERS: dict[
    str, Callable[[dict[str, Any], gym.Env[Any, Any], _Where, int | None], Policy]
] = {
    "llm": _make_llm,
    "random": _make_random,
    "search": _make_search,
    "python": _make_python,
    "rl": _make_rl,
}
