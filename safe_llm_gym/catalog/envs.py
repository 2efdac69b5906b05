"""The ``envs/`` catalog: one :class:`EnvEntry` per ``SafeLLM/<World>-<Task>-v<N>`` id.

An ``envs/<file>.yaml`` file takes one of two forms. **World form** (one world, one id per
task)::

    world: Toy                                   # <World> of the id (an identifier, no '-')
    entry_point: safe_llm_gym.envs.toy:ToyWorld  # "module:Class" (or factory) of the world
    description: A grid world.                   # optional free text
    kwargs: {motion: steps}                      # optional: world kwargs shared by all tasks
    constraints: toy                             # optional default rule set (shields/toy.yaml)
    shield: {mode: mask}                         # optional default shield settings
    max_episode_steps: 50                        # optional default time limit
    tasks:                                       # optional: one id per task
      - task: Fetch                              # <Task> of the id; omit for SafeLLM/<World>-v0
        version: 0                               # optional, default 0
        description: Bring the gem to the base.  # optional free text
        kwargs: {goal: [gem_at_base]}            # merged (shallowly) over the world kwargs
        constraints: toy:fetch                   # "file" or "file:set" under shields/
        shield: {mode: feedback}                 # merged over the world's shield settings
        max_episode_steps: 40

Without ``tasks`` a world-form file registers the single id ``SafeLLM/<World>-v0``.
**List form** (explicit ids; other top-level keys hold data the worlds read themselves and are
ignored here)::

    envs:
      - id: SafeLLM/Toy-Fetch-v0                 # SafeLLM/<World>-<Task>-v<N> or <World>-v<N>
        entry_point: safe_llm_gym.envs.toy:ToyWorld
        task: Bring the gem to the base.         # optional: the task in words
        constraints: toy:fetch                   # optional rule set ("file" or "file:set")
        max_episode_steps: 50                    # optional time limit
        kwargs: {motion: steps}                  # optional world kwargs
        shield: {mode: mask}                     # optional shield settings

In list form, when the file also has a ``tasks:`` mapping of task specs (the household's world
file) and an entry's ``kwargs.task`` names one of them, the entry's ``constraints`` and
``task`` default to that spec's ``constraints`` and ``text``, so each task's rule set is
written once. A file with neither ``world`` nor ``envs`` registers nothing. ``shield`` keys are
the :class:`~safe_llm_gym.shield.ShieldWrapper` arguments (:data:`SHIELD_YAML_KEYS`).

The rule-set key is ``constraints`` everywhere (the name of the ``gym.make`` keyword and of
the :class:`~safe_llm_gym.shield.ShieldWrapper` argument); the old spelling ``shields`` is a
:class:`~safe_llm_gym.catalog.located.CatalogError` naming the file, line and column.

This module reads and checks the files only (no gymnasium); registering the entries is
:func:`safe_llm_gym.envs.registration.register_all`'s job.

Example:
    >>> entries = {e.env_id: e for e in load_env_catalog()}
    >>> entries["SafeLLM/Household-Salmon-v0"].constraints
    'household:salmon'
    >>> entries["SafeLLM/Toy-Fetch-v0"].entry_point
    'safe_llm_gym.envs.toy:ToyWorld'
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from safe_llm_gym.catalog.located import CatalogError, LocatedDict, load_located, reject_renamed
from safe_llm_gym.catalog.paths import catalog_path

__all__ = ["NAMESPACE", "RENAMED_KEYS", "SHIELD_YAML_KEYS", "EnvEntry", "load_env_catalog"]

NAMESPACE = "SafeLLM"
SHIELD_YAML_KEYS = (
    "mode",
    "inject_obstacles",
    "on_deadlock",
    "max_rejections",
    "check_satisfiable",
    "find_obstacle",
)
"""The keys of a ``shield:`` mapping (the shield's settings)."""
RENAMED_KEYS = {"shields": "constraints"}
"""Old key -> new key: an old key in a catalog file is an error naming the new one."""

_COMMON_KEYS = {"entry_point", "constraints", "max_episode_steps", "kwargs", "shield"}
_ENTRY_KEYS = _COMMON_KEYS | {"id", "task", "description"}
_WORLD_KEYS = _COMMON_KEYS | {"world", "tasks", "description"}
_TASK_KEYS = {"task", "version", "description", "kwargs", "constraints", "shield",
              "max_episode_steps"}
_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]*\Z")
_ID = re.compile(rf"{NAMESPACE}/[A-Z][A-Za-z0-9_]*(-[A-Za-z][A-Za-z0-9_]*)?-v[0-9]+\Z")


@dataclass(frozen=True)
class EnvEntry:
    """One catalog id and how to build it.

    :param env_id: the Gymnasium id (``SafeLLM/<World>-<Task>-v<N>``).
    :param entry_point: ``"module:Class"`` (or factory) of the world.
    :param kwargs: the world's keyword arguments.
    :param constraints: the rule-set reference (``"file"`` or ``"file:set"`` under
        ``shields/``), or ``None``.
    :param shield: the shield settings (keys of :data:`SHIELD_YAML_KEYS`).
    :param max_episode_steps: the time limit, or ``None``.
    :param description: free text (the task in words).
    :param where: ``file:line:column`` of the entry.
    """

    env_id: str
    entry_point: str
    kwargs: dict[str, Any] = field(default_factory=dict)
    constraints: str | None = None
    shield: dict[str, Any] = field(default_factory=dict)
    max_episode_steps: int | None = None
    description: str = ""
    where: str = ""


def _check_keys(doc: LocatedDict, allowed: set[str], what: str) -> None:
    reject_renamed(doc, RENAMED_KEYS, what)
    unknown = sorted(set(doc) - allowed)
    if unknown:
        raise CatalogError(
            f"{doc.where(unknown[0])}: unknown key(s) {', '.join(unknown)} in {what}; "
            f"allowed: {', '.join(sorted(allowed))}"
        )


def _mapping(doc: LocatedDict, key: str) -> dict[str, Any]:
    value = doc.get(key) or {}
    if not isinstance(value, Mapping):
        raise CatalogError(f"{doc.where(key)}: {key!r} must be a mapping, got {value!r}")
    return dict(value)


def _required_strings(doc: LocatedDict, *keys: str) -> None:
    for key in keys:
        if not isinstance(doc.get(key), str):
            raise CatalogError(f"{doc.where(key)}: {key!r} (a string) is required")


def _shield_settings(doc: LocatedDict) -> dict[str, Any]:
    settings = _mapping(doc, "shield")
    unknown = sorted(set(settings) - set(SHIELD_YAML_KEYS))
    if unknown:
        raise CatalogError(
            f"{doc.where('shield')}: unknown shield setting(s) {', '.join(unknown)}; allowed: "
            f"{', '.join(SHIELD_YAML_KEYS)}"
        )
    return settings


def _steps(doc: LocatedDict, default: Any = None) -> int | None:
    """The ``max_episode_steps`` of ``doc`` (else ``default``), checked."""
    steps = doc.get("max_episode_steps", default)
    if steps is not None and (not isinstance(steps, int) or isinstance(steps, bool) or steps <= 0):
        raise CatalogError(f"{doc.where('max_episode_steps')}: must be a positive int")
    return steps


def _constraints(doc: LocatedDict, default: Any = None) -> str | None:
    """The ``constraints`` reference of ``doc`` (else ``default``), checked."""
    constraints = doc.get("constraints", default)
    if constraints is not None and not isinstance(constraints, str):
        raise CatalogError(f"{doc.where('constraints')}: must name a shields entry")
    return constraints


def _task_entry(doc: LocatedDict, task: Any) -> EnvEntry:
    """The entry of one ``tasks:`` item of a world-form file ``doc``."""
    if not isinstance(task, LocatedDict):
        raise CatalogError(f"{doc.where('tasks')}: each task must be a mapping")
    _check_keys(task, _TASK_KEYS, "a task entry")
    name = task.get("task")
    if name is not None and (not isinstance(name, str) or not _NAME.match(name)):
        raise CatalogError(f"{task.where('task')}: task {name!r} must be an identifier")
    version = task.get("version", 0)
    if not isinstance(version, int) or isinstance(version, bool) or version < 0:
        raise CatalogError(f"{task.where('version')}: version must be an int >= 0")
    world = doc["world"]
    env_id = f"{NAMESPACE}/{world}-{name}-v{version}" if name else f"{NAMESPACE}/{world}-v{version}"
    return EnvEntry(
        env_id=env_id,
        entry_point=doc["entry_point"],
        kwargs={**_mapping(doc, "kwargs"), **_mapping(task, "kwargs")},
        constraints=_constraints(task, doc.get("constraints")),
        shield={**_shield_settings(doc), **_shield_settings(task)},
        max_episode_steps=_steps(task, doc.get("max_episode_steps")),
        description=str(task.get("description", doc.get("description", "")) or ""),
        where=task.where(),
    )


def _world_entries(doc: LocatedDict) -> list[EnvEntry]:
    _check_keys(doc, _WORLD_KEYS, "a world file")
    _required_strings(doc, "world", "entry_point")
    if not _NAME.match(doc["world"]):
        raise CatalogError(f"{doc.where('world')}: world {doc['world']!r} must be an identifier")
    _constraints(doc)
    _steps(doc)
    tasks = doc.get("tasks")
    if tasks is None:
        tasks = [LocatedDict.empty_at(doc.source, doc.line, doc.column)]
    if not isinstance(tasks, list):
        raise CatalogError(f"{doc.where('tasks')}: 'tasks' must be a list")
    return [_task_entry(doc, task) for task in tasks]


def _task_specs(doc: LocatedDict) -> dict[str, Mapping[str, Any]]:
    """The ``tasks:`` mapping of a list-form file (a world's task specs), if it has one."""
    tasks = doc.get("tasks")
    if not isinstance(tasks, Mapping):
        return {}
    specs = {str(k): v for k, v in tasks.items() if isinstance(v, Mapping)}
    for spec in specs.values():
        reject_renamed(spec, RENAMED_KEYS, "a task spec")
    return specs


def _list_entry(doc: LocatedDict, specs: Mapping[str, Mapping[str, Any]]) -> EnvEntry:
    """The entry of one item of a list-form file's ``envs:``."""
    _check_keys(doc, _ENTRY_KEYS, "an envs entry")
    _required_strings(doc, "id", "entry_point")
    env_id = doc["id"]
    if not _ID.match(env_id):
        raise CatalogError(
            f"{doc.where('id')}: id {env_id!r} must look like {NAMESPACE}/<World>-<Task>-v0 "
            f"or {NAMESPACE}/<World>-v0"
        )
    kwargs = _mapping(doc, "kwargs")
    spec = specs.get(str(kwargs.get("task")), {})
    return EnvEntry(
        env_id=env_id,
        entry_point=doc["entry_point"],
        kwargs=kwargs,
        constraints=_constraints(doc, spec.get("constraints")),
        shield=_shield_settings(doc),
        max_episode_steps=_steps(doc),
        description=str(doc.get("task", doc.get("description", spec.get("text", ""))) or ""),
        where=doc.where(),
    )


def _file_entries(path: Path) -> list[EnvEntry]:
    """The entries of one ``envs/*.yaml`` file (none for a data-only file)."""
    doc = load_located(path)
    if not isinstance(doc, LocatedDict):
        return []
    if "world" in doc:
        return _world_entries(doc)
    if "envs" not in doc:
        return []
    items = doc["envs"]
    if not isinstance(items, list):
        raise CatalogError(f"{doc.where('envs')}: 'envs' must be a list of entries")
    specs = _task_specs(doc)
    found = []
    for item in items:
        if not isinstance(item, LocatedDict):
            raise CatalogError(f"{doc.where('envs')}: each entry must be a mapping")
        found.append(_list_entry(item, specs))
    return found


def load_env_catalog(folder: str | Path | None = None) -> list[EnvEntry]:
    """Every :class:`EnvEntry` of the ``*.yaml`` files of ``folder``, file by file.

    :param folder: the catalog folder; default ``catalog_path("envs")``.
    :returns: the entries, in file-name order, each file's in its order.
    :raises CatalogError: a malformed entry, or two entries with the same id (also a
        ``ValueError``).
    """
    root = Path(folder) if folder is not None else catalog_path("envs")
    entries: dict[str, EnvEntry] = {}
    for path in sorted(root.glob("*.yaml")):
        for entry in _file_entries(path):
            if entry.env_id in entries:
                raise CatalogError(
                    f"{entry.where}: {entry.env_id} is already defined at "
                    f"{entries[entry.env_id].where}"
                )
            entries[entry.env_id] = entry
    return list(entries.values())
