"""The YAML catalogs: ``envs/`` (env ids), ``shields/`` (rule sets), ``agents/`` (agents and
prompts), and the scenes the worlds read from ``envs/``.

Modules, each with one job:

* :mod:`~safe_llm_gym.catalog.located` -- YAML loading that remembers where every value came
  from (:func:`load_located`, :class:`LocatedDict`), and :class:`CatalogError`.
* :mod:`~safe_llm_gym.catalog.paths` -- where the catalog folders are (:func:`catalog_path`)
  and the ``"module:attribute"`` references they hold (:func:`load_reference`).
* :mod:`~safe_llm_gym.catalog.envs` -- the env entries (:func:`load_env_catalog`,
  :class:`EnvEntry`); :mod:`safe_llm_gym.envs.registration` registers them with Gymnasium.
* :mod:`~safe_llm_gym.catalog.agents` -- the agent entries (:func:`load_agent_catalog`,
  :func:`agent_config`, :func:`list_agents`).
* :mod:`~safe_llm_gym.catalog.scenes` -- finding and checking a world's scene
  (:func:`read_scene_entry`, :func:`load_scene_as`, :class:`SceneError`).

The rule sets under ``shields/`` are read by :mod:`safe_llm_gym.shield.constraints` (with
this package's loader). Nothing here imports gymnasium, so the shield's YAML loading works
without it; :mod:`safe_llm_gym.ltl` imports none of this.

Example:
    >>> from safe_llm_gym.catalog import catalog_path, load_env_catalog
    >>> catalog_path("envs").name, "SafeLLM/Rescue-v0" in [e.env_id for e in load_env_catalog()]
    ('envs', True)
"""

from safe_llm_gym.catalog.agents import AgentEntry, agent_config, list_agents, load_agent_catalog
from safe_llm_gym.catalog.envs import NAMESPACE, EnvEntry, load_env_catalog
from safe_llm_gym.catalog.located import (
    CatalogError,
    LocatedDict,
    load_located,
    loads_located,
    reject_renamed,
)
from safe_llm_gym.catalog.paths import CATALOGS, catalog_path, load_reference
from safe_llm_gym.catalog.scenes import (
    NamedRegions,
    SceneError,
    SceneFields,
    load_scene_as,
    read_scene_entry,
    scene_fields,
)

__all__ = [
    "CATALOGS",
    "NAMESPACE",
    "AgentEntry",
    "CatalogError",
    "EnvEntry",
    "LocatedDict",
    "NamedRegions",
    "SceneError",
    "SceneFields",
    "agent_config",
    "catalog_path",
    "list_agents",
    "load_agent_catalog",
    "load_env_catalog",
    "load_located",
    "load_reference",
    "load_scene_as",
    "loads_located",
    "read_scene_entry",
    "reject_renamed",
    "scene_fields",
]
