"""Policies: the LLM planner (with the paper's correction loop), RL baselines, search, random.

Every agent implements :class:`Policy` (``reset(task, info)``, ``act(observation, info)``), so
any of them runs on any registered env. Agents are configured in ``agents/*.yaml``;
:func:`make_agent` builds one by name.

Contents:

* :class:`Policy`, :data:`STOP`, :class:`RandomPolicy`, :func:`rollout`,
  :class:`EpisodeResult` (:mod:`safe_llm_gym.agents.policy`);
* :func:`make_agent`, :func:`shield_mode_of` (:mod:`safe_llm_gym.agents.factory`);
  :func:`list_agents`, :func:`agent_config` (:mod:`safe_llm_gym.catalog.agents`);
* :mod:`safe_llm_gym.agents.llm` -- the LLM planner, prompts, parsing, backends
  (``openai``, ``llama_cpp``, ``replay``), call log and cache;
* :mod:`safe_llm_gym.agents.rl` -- SB3 training under the shield and the model adapter
  (imported on use: it needs stable-baselines3);
* :mod:`safe_llm_gym.agents.search` -- the safe search planner (its search over the world x
  the rule monitors: :mod:`safe_llm_gym.agents.product_search`).

Example:
    >>> "gemma-supervised" in list_agents()
    True
"""

from safe_llm_gym.agents.factory import make_agent, shield_mode_of
from safe_llm_gym.agents.policy import STOP, EpisodeResult, Policy, RandomPolicy, rollout
from safe_llm_gym.catalog import agent_config, list_agents

__all__ = [
    "STOP",
    "EpisodeResult",
    "Policy",
    "RandomPolicy",
    "agent_config",
    "list_agents",
    "make_agent",
    "rollout",
    "shield_mode_of",
]
