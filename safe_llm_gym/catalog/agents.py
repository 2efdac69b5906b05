"""The ``agents/`` catalog: named agent configurations and prompt templates.

Every ``agents/*.yaml`` file is a mapping with up to two sections::

    prompts:            # prompt templates, by name (see safe_llm_gym.agents.llm.prompts)
      household: {...}
    agents:             # agent configurations, by name
      gemma-supervised: {type: llm, mode: supervised, backend: {kind: llama_cpp}, ...}
      ppo-mask:         {type: rl, algorithm: MaskablePPO, ...}

Names are unique across all files. The files are read by
:func:`~safe_llm_gym.catalog.located.load_located` (YAML 1.2 booleans, duplicate keys
rejected); entries are handed out as plain ``dict``/``list`` values. Errors are
:class:`~safe_llm_gym.catalog.located.CatalogError` (a ``ValueError``) naming the file, the line
and what to fix.

Contents: :class:`AgentEntry`, :func:`load_agent_catalog`, :func:`agent_config`,
:func:`list_agents`.

Example:
    >>> "gemma-supervised" in list_agents()
    True
    >>> agent_config("gemma-supervised")["type"]
    'llm'
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from safe_llm_gym.catalog.located import CatalogError, LocatedDict, load_located
from safe_llm_gym.catalog.paths import catalog_path

__all__ = ["SECTIONS", "AgentEntry", "agent_config", "list_agents", "load_agent_catalog"]

SECTIONS = ("prompts", "agents")


@dataclass(frozen=True)
class AgentEntry:
    """One named entry of the agents catalog (an agent configuration or a prompt template).

    :param name: the entry's name.
    :param data: its YAML mapping (a private copy is handed out by :func:`agent_config`).
    :param file: the YAML file it comes from.
    :param line: its 1-based line in that file.
    """

    name: str
    data: dict[str, Any]
    file: Path
    line: int

    @property
    def where(self) -> str:
        """``file:line`` for error messages."""
        return f"{self.file}:{self.line}"


def _plain(value: Any) -> Any:
    """``value`` with every :class:`LocatedDict` turned into a plain ``dict`` (deeply)."""
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_plain(v) for v in value]
    return value


def _load_file(path: Path) -> dict[str, dict[str, AgentEntry]]:
    doc = load_located(path)
    out: dict[str, dict[str, AgentEntry]] = {s: {} for s in SECTIONS}
    if doc is None:
        return out
    if not isinstance(doc, LocatedDict):
        raise CatalogError(f"{path}:1:1: expected a mapping with sections {SECTIONS}")
    for section, entries in doc.items():
        if section not in SECTIONS:
            raise CatalogError(
                f"{doc.where(section)}: unknown top-level section {section!r}; expected one of "
                f"{SECTIONS}"
            )
        if not isinstance(entries, LocatedDict):
            raise CatalogError(
                f"{doc.where(section)}: section {section!r} must be a mapping of name -> entry"
            )
        for name, value in entries.items():
            line = entries.key_marks[name][0]
            if not isinstance(value, dict):
                raise CatalogError(
                    f"{path}:{line}: {section}.{name} must be a mapping, got {type(value).__name__}"
                )
            out[section][name] = AgentEntry(name, _plain(value), path, line)
    return out


@lru_cache(maxsize=8)
def _load_folder(folder: str) -> dict[str, dict[str, AgentEntry]]:
    merged: dict[str, dict[str, AgentEntry]] = {s: {} for s in SECTIONS}
    for path in sorted(Path(folder).glob("*.yaml")):
        for section, entries in _load_file(path).items():
            for name, entry in entries.items():
                if name in merged[section]:
                    other = merged[section][name]
                    raise CatalogError(
                        f"{entry.where}: {section} entry {name!r} is also defined at "
                        f"{other.where}; names must be unique across agents/*.yaml"
                    )
                merged[section][name] = entry
    return merged


def load_agent_catalog(folder: str | Path | None = None) -> dict[str, dict[str, AgentEntry]]:
    """All entries of the agents catalog, by section (``"prompts"``, ``"agents"``).

    :param folder: the catalog folder; default ``catalog_path("agents")``.
    :returns: section -> name -> :class:`AgentEntry` (cached per folder: do not modify).
    :raises CatalogError: a malformed file or a name defined twice.
    """
    root = Path(folder) if folder is not None else catalog_path("agents")
    return _load_folder(str(root.resolve()))


def list_agents(folder: str | Path | None = None) -> list[str]:
    """Names of the agent configurations, sorted.

    :param folder: the catalog folder; default ``catalog_path("agents")``.
    :returns: the names.
    """
    return sorted(load_agent_catalog(folder)["agents"])


def agent_config(name: str, folder: str | Path | None = None) -> dict[str, Any]:
    """A private copy of agent ``name``'s configuration, with ``_source`` = ``file:line``.

    :param name: the agent's name (an entry of an ``agents:`` section).
    :param folder: the catalog folder; default ``catalog_path("agents")``.
    :returns: the configuration.
    :raises KeyError: no such agent (the message lists the known ones).
    """
    entries = load_agent_catalog(folder)["agents"]
    if name not in entries:
        import difflib

        close = difflib.get_close_matches(name, entries, n=3)
        hint = f"; did you mean {', '.join(close)}?" if close else ""
        raise KeyError(f"unknown agent {name!r}{hint} (known: {', '.join(sorted(entries))})")
    entry = entries[name]
    data = copy.deepcopy(entry.data)
    data["_source"] = entry.where
    return data
