"""Agent configurations -> policies for the evaluation runner.

An agent is named by a reference:

* ``NAME`` -- an entry of the ``agents/*.yaml`` catalog (``gemma-supervised``, ``random``);
* ``FILE.yaml:NAME`` -- entry ``NAME`` of the ``agents:`` section of a YAML file of one's own;
* ``FILE.yaml`` -- the only agent of that file;
* ``python:MODULE:FUNCTION`` -- a Policy factory of one's own (agent type ``python``).

An agent file may also have a ``prompts:`` section (as ``agents/*.yaml``); an agent whose
``prompt`` names one of its templates gets that template inlined into its config (so a run
folder's ``config.json`` holds everything the run used). ``prompt`` may also be a template
mapping itself.

:func:`resolve_agent` turns a reference into an :class:`AgentSpec` (a name plus a plain,
JSON-able config), optionally with the backend swapped (``--backend replay
--backend-option path=calls.jsonl``). :func:`make_policy` builds the Policy of a spec for one
env and one episode seed, through :func:`safe_llm_gym.agents.factory.make_agent` (the one
builder: the agent types of :data:`AGENT_TYPES` -- ``llm``, ``rl``, ``random``, ``search``,
``python`` -- and the keys each takes are listed there; an unknown key is an error). What
the runner relies on:

* the episode seed seeds ``random`` agents and ``python`` factories
  (``factory(env=env, seed=seed, **options)``), and ``llm`` agents only at temperature > 0
  (at temperature 0 identical prompts share one response-cache entry);
* a ``random`` agent uses the shield's mask only when its ``shield_mode`` is ``mask``;
* an ``rl`` agent needs ``model: PATH/model.zip`` (``--agent-option model=PATH``).

Every config may carry ``shield_mode`` (the env's shield mode the agent expects) and
``description``.

Example:
    >>> spec = resolve_agent("random")
    >>> spec.name, spec.config["type"]
    ('random', 'random')
    >>> resolve_agent("gemma-supervised", backend={"kind": "replay", "path": "x.jsonl"}
    ...               ).config["backend"]
    {'kind': 'replay', 'path': 'x.jsonl'}
"""

from __future__ import annotations

import copy
import difflib
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import gymnasium as gym
import yaml

from safe_llm_gym.agents.factory import AGENT_TYPES

__all__ = [
    "AGENT_TYPES",
    "AgentSpec",
    "backend_of",
    "make_policy",
    "parse_options",
    "resolve_agent",
]


@dataclass(frozen=True)
class AgentSpec:
    """A named agent configuration (JSON-able; stored in the run folder for ``--resume``).

    :param name: the agent's name (catalog name, or the name in its file).
    :param config: its configuration mapping (``type``, ``shield_mode``, ...).
    """

    name: str
    config: dict[str, Any]

    @property
    def type(self) -> str:
        """The agent type (one of :data:`AGENT_TYPES`)."""
        return str(self.config.get("type", ""))

    @property
    def shield_mode(self) -> str | None:
        """The shield mode the agent expects, if it names one."""
        mode = self.config.get("shield_mode")
        return None if mode is None else str(mode)

    def describe(self) -> dict[str, Any]:
        """``type``, ``mode`` and the configured ``backend`` kind, for table captions."""
        backend = self.config.get("backend") or {}
        return {
            "agent": self.name,
            "type": self.type,
            "mode": self.config.get("mode", ""),
            "backend": backend.get("kind", "") if isinstance(backend, Mapping) else "",
        }


def parse_options(items: list[str] | None, what: str = "option") -> dict[str, Any]:
    """``["k=v", ...]`` -> ``{k: yaml(v)}`` (values are read as YAML: numbers, booleans).

    Example:
        >>> parse_options(["path=calls.jsonl", "max_retries=2"])
        {'path': 'calls.jsonl', 'max_retries': 2}
    """
    out: dict[str, Any] = {}
    for item in items or []:
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise ValueError(f"{what} {item!r} must look like KEY=VALUE")
        out[key.strip()] = yaml.safe_load(value) if value.strip() else ""
    return out


def _file_agents(path: Path) -> dict[str, dict[str, Any]]:
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise FileNotFoundError(f"cannot read agent file {path}: {exc.strerror or exc}") from exc
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"{path}:{mark.line + 1}:{mark.column + 1}" if mark else str(path)
        raise ValueError(f"{where}: invalid YAML: {exc}") from exc
    agents = data.get("agents") if isinstance(data, Mapping) else None
    if not isinstance(agents, Mapping) or not agents:
        raise ValueError(f"{path}: expected a mapping with an 'agents:' section of name -> config")
    prompts = data.get("prompts") or {}
    if not isinstance(prompts, Mapping):
        raise ValueError(f"{path}: 'prompts' must be a mapping of name -> prompt template")
    out = {}
    for name, config in agents.items():
        if not isinstance(config, Mapping):
            raise ValueError(f"{path}: agents.{name} must be a mapping")
        entry = {**copy.deepcopy(dict(config)), "_source": f"{path}"}
        prompt = entry.get("prompt")
        if isinstance(prompt, str) and prompt in prompts:  # the file's own template, inlined
            entry["prompt"] = copy.deepcopy(dict(prompts[prompt]))
        out[str(name)] = entry
    return out


def resolve_agent(
    ref: str,
    backend: Mapping[str, Any] | None = None,
    options: Mapping[str, Any] | None = None,
) -> AgentSpec:
    """The :class:`AgentSpec` a reference names (see the module docstring).

    :param backend: replaces the agent's ``backend:`` block (an ``llm`` agent only); a block
        without ``kind`` is merged over the agent's own.
    :param options: merged over the agent's top-level keys (``max_retries=2``, ...).
    :raises KeyError: unknown catalog name (the message lists close and known names).
    :raises ValueError: a malformed file, or an agent of unknown type.
    """
    if not isinstance(ref, str) or not ref:
        raise TypeError(f"agent reference must be a non-empty str, got {ref!r}")
    if ref.startswith("python:"):
        factory = ref.removeprefix("python:")
        if factory.count(":") != 1:
            raise ValueError(f"agent {ref!r}: expected python:MODULE:FUNCTION")
        ref_config: dict[str, Any] = {"type": "python", "factory": factory,
                                      **copy.deepcopy(dict(options or {}))}
        return AgentSpec(factory.rsplit(":", 1)[1], ref_config)
    head, _, tail = ref.rpartition(":")
    file_ref = ref.endswith((".yaml", ".yml")) or head.endswith((".yaml", ".yml"))
    if file_ref:
        path = Path(ref if ref.endswith((".yaml", ".yml")) else head)
        agents = _file_agents(path)
        if ref.endswith((".yaml", ".yml")):
            if len(agents) != 1:
                raise ValueError(
                    f"{path} defines {len(agents)} agents ({', '.join(agents)}); name one as "
                    f"{path}:NAME"
                )
            name, config = next(iter(agents.items()))
        else:
            name = tail
            if name not in agents:
                close = difflib.get_close_matches(name, agents, n=3)
                hint = f"; did you mean {', '.join(close)}?" if close else ""
                raise KeyError(f"{path} has no agent {name!r}{hint} (it has {', '.join(agents)})")
            config = agents[name]
    else:
        from safe_llm_gym.catalog import agent_config

        name, config = ref, agent_config(ref)
    config = dict(config)
    config.update(copy.deepcopy(dict(options or {})))
    if config.get("type") not in AGENT_TYPES:
        raise ValueError(
            f"agent {name!r} ({config.get('_source', '')}): type must be one of "
            f"{', '.join(AGENT_TYPES)}, got {config.get('type')!r}"
        )
    if backend:
        if config["type"] != "llm":
            raise ValueError(f"agent {name!r} is of type {config['type']!r}: only llm agents "
                             "have a backend to replace")
        block = dict(backend)
        if "kind" not in block:
            block = {**dict(config.get("backend") or {}), **block}
        config["backend"] = block
    config.pop("_source", None)
    return AgentSpec(name, config)


def make_policy(
    spec: AgentSpec,
    env: gym.Env[Any, Any],
    seed: int,
    call_log: str | Path | None = None,
) -> Any:
    """The Policy of ``spec`` for ``env`` and the episode seed ``seed`` (a fresh one per
    episode, so that an episode does not depend on the ones before it).

    A thin wrapper of :func:`safe_llm_gym.agents.factory.make_agent` (the one builder; its
    keys and seeding rules apply: ``seed`` seeds ``random`` and ``python`` agents, and
    ``llm`` agents only at temperature > 0).

    :param call_log: JSONL file every LLM call is appended to (``llm`` agents).
    :raises ValueError: a config the type cannot use (unknown keys included).

    Example:
        >>> import safe_llm_gym.envs
        >>> env = gym.make("SafeLLM/Toy-Key-v0", shield_mode="monitor")
        >>> type(make_policy(resolve_agent("random"), env, seed=0)).__name__
        'RandomPolicy'
    """
    from safe_llm_gym.agents.factory import make_agent

    config = dict(spec.config)
    config.setdefault("_source", f"agent {spec.name!r}")
    overrides: dict[str, Any] = {} if call_log is None else {"log": call_log}
    return make_agent(config, env, episode_seed=seed, name=spec.name, **overrides)


def backend_of(policy: Any) -> tuple[str, str]:
    """``(backend, model)`` of an LLM policy (its ``client``); ``("", "")`` otherwise."""
    client = getattr(policy, "client", None)
    if client is None:
        return "", ""
    return str(getattr(client, "name", "")), str(getattr(client, "model", ""))
