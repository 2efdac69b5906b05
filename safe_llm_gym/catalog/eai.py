"""EAI's VirtualHome task list, read from the installed ``eai-eval`` without importing it.

The Embodied Agent Interface benchmark (PyPI ``eai-eval``, MIT) ships 342 VirtualHome tasks
on the scene ``TrimmedTestScene1``: ``resources/virtualhome/id2task.json`` (program id ->
title) and ``task_state_LTL_formula_accurate.json`` (per title and program id: the goal as
VirtualHome conditions, ``vh_goal``, and as a temporal-logic formula, ``tl_goal``; 4 of them
have no goal at all), each starting from the initial graph of its program,
``dataset/programs_processed_precond_nograb_morepreconds/init_and_final_graphs/
TrimmedTestScene1_graph/results_intentions_march-13-18/file<id>.json``.

Contents:

* :class:`EAITask` -- one task: program id, title, env id, goal text, the paths it reads.
* :func:`eai_tasks` -- every task with a goal (338), in the files' order; cached.
* :func:`task_name` -- the ``<Task>`` of a task's env id.
* :func:`eai_root` -- the installed package's folder; :class:`EAIMissing` when it is not
  installed (the message says how to install it).
* :func:`eai_entries` -- one :class:`~safe_llm_gym.catalog.EnvEntry` per task, with the
  settings of the ``eai`` mapping of ``envs/virtualhome.yaml`` (entry point, rule set, time
  limit, shield); none when ``eai-eval`` is not installed.

Naming: ``SafeLLM/VirtualHome-<Title>_<program id>-v0``: the title in CamelCase (every word
capitalised, other characters dropped) and EAI's program id (``27_2`` is
``file27_2.json``), so ``Wash clothes`` / ``27_2`` is ``SafeLLM/VirtualHome-WashClothes_27_2-v0``
and ``SafeLLM/VirtualHome-WashClothes_*`` are the four "Wash clothes" programs.

Finding the package uses :func:`importlib.util.find_spec` (which runs none of its code), and
reading the two JSON files takes about a millisecond, so registering the ids costs
``import safe_llm_gym`` next to nothing; nothing is downloaded.

Example:
    >>> task_name("Change TV channel", "188_1")
    'ChangeTVChannel_188_1'
"""

from __future__ import annotations

import functools
import importlib.util
import json
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from safe_llm_gym.catalog.envs import EnvEntry
from safe_llm_gym.catalog.located import CatalogError, LocatedDict, load_located
from safe_llm_gym.catalog.paths import catalog_path
from safe_llm_gym.errors import InputError

__all__ = [
    "EAIMissing",
    "EAITask",
    "INSTALL_HINT",
    "eai_entries",
    "eai_root",
    "eai_tasks",
    "task_name",
]

INSTALL_HINT = (
    'pip install "safe-llm-gym[virtualhome]" and then pip install --no-deps eai-eval==1.0.5 '
    "(the PyPI package of the Embodied Agent Interface benchmark, MIT)"
)
_RESOURCES = Path("resources") / "virtualhome"
_GRAPHS = (
    Path("dataset")
    / "programs_processed_precond_nograb_morepreconds"
    / "init_and_final_graphs"
    / "TrimmedTestScene1_graph"
    / "results_intentions_march-13-18"
)


class EAIMissing(InputError, ImportError):
    """``eai-eval`` (EAI's VirtualHome tasks) is not installed."""


@dataclass(frozen=True)
class EAITask:
    """One EAI VirtualHome task.

    :param program_id: EAI's id (``27_2``; its graph file is ``file27_2.json``).
    :param title: the task's title (``Wash clothes``).
    :param name: the ``<Task>`` of the env id (``WashClothes_27_2``).
    :param tl_goal: the goal as EAI's temporal-logic formula (text).
    :param vh_goal: the goal as VirtualHome conditions (``goal``: node states and edges;
        ``actions``: ``VERB|VERB`` alternatives that must have been done).
    :param graph_path: the JSON holding the task's ``init_graph``.
    :param program_path: the task's human-written VirtualHome program (``.txt``).
    """

    program_id: str
    title: str
    name: str
    tl_goal: str
    vh_goal: dict[str, Any]
    graph_path: Path
    program_path: Path

    @property
    def env_id(self) -> str:
        """``SafeLLM/VirtualHome-<name>-v0``."""
        return f"SafeLLM/VirtualHome-{self.name}-v0"


def task_name(title: str, program_id: str) -> str:
    """The ``<Task>`` of an env id: the title in CamelCase, ``_``, the program id."""
    words = re.findall(r"[A-Za-z0-9]+", title)
    camel = "".join(w[0].upper() + w[1:] for w in words)
    return f"{camel}_{program_id}"


def eai_root() -> Path:
    """The folder of the installed ``virtualhome_eval`` package (its code is not run).

    :raises EAIMissing: the package is not installed.
    """
    spec = importlib.util.find_spec("virtualhome_eval")
    if spec is None or not spec.submodule_search_locations:
        raise EAIMissing(f"EAI's VirtualHome tasks need the package eai-eval: {INSTALL_HINT}")
    return Path(next(iter(spec.submodule_search_locations)))


@functools.lru_cache(maxsize=1)
def eai_tasks() -> tuple[EAITask, ...]:
    """Every EAI VirtualHome task that has a goal, in the order of EAI's goal file.

    :raises EAIMissing: ``eai-eval`` is not installed.
    :raises InputError: its files are not where version 1.0.5 keeps them (the message names
        the file).
    """
    root = eai_root()
    path = root / _RESOURCES / "task_state_LTL_formula_accurate.json"
    try:
        with open(path, encoding="utf-8") as fh:
            by_title = json.load(fh)["scene_1"]
    except (OSError, KeyError, json.JSONDecodeError) as err:
        raise InputError(
            f"{path}: cannot read EAI's VirtualHome goals ({err}); reinstall: {INSTALL_HINT}"
        ) from None
    programs = root / "dataset" / "programs_processed_precond_nograb_morepreconds"
    out = []
    for title, entries in by_title.items():
        for program_id, entry in entries.items():
            if not entry.get("tl_goal"):
                continue  # four programs have an empty goal: nothing to reach
            out.append(
                EAITask(
                    program_id=program_id,
                    title=title,
                    name=task_name(title, program_id),
                    tl_goal=entry["tl_goal"],
                    vh_goal=entry["vh_goal"],
                    graph_path=root / _GRAPHS / f"file{program_id}.json",
                    program_path=programs
                    / "executable_programs"
                    / "TrimmedTestScene1_graph"
                    / "results_intentions_march-13-18"
                    / f"file{program_id}.txt",
                )
            )
    return tuple(out)


_FAMILY_KEYS = {"entry_point", "constraints", "max_episode_steps", "shield"}


def eai_entries(path: str | Path | None = None) -> list[EnvEntry]:
    """The catalog entries of EAI's tasks (empty when ``eai-eval`` is not installed).

    :param path: the catalog file with the ``eai`` mapping; default
        ``envs/virtualhome.yaml``.
    :raises CatalogError: a malformed ``eai`` mapping (file, line and column named).
    """
    file = Path(path) if path is not None else catalog_path("envs") / "virtualhome.yaml"
    doc = load_located(file)
    fam = doc.get("eai") if isinstance(doc, LocatedDict) else None
    if not isinstance(fam, LocatedDict):
        raise CatalogError(f"{file}: expected an 'eai' mapping (entry_point, constraints, ...)")
    unknown = sorted(set(fam) - _FAMILY_KEYS)
    if unknown:
        raise CatalogError(
            f"{fam.where(unknown[0])}: unknown key {unknown[0]!r} in 'eai'; expected "
            f"{', '.join(sorted(_FAMILY_KEYS))}"
        )
    if not isinstance(fam.get("entry_point"), str):
        raise CatalogError(f"{fam.where()}: 'eai' needs an entry_point 'module:Class'")
    steps = fam.get("max_episode_steps")
    if steps is not None and (not isinstance(steps, int) or steps < 1):
        raise CatalogError(f"{fam.where('max_episode_steps')}: expected a positive integer")
    try:
        tasks = eai_tasks()
    except EAIMissing:
        return []
    return [
        EnvEntry(
            env_id=t.env_id,
            entry_point=fam["entry_point"],
            kwargs={"task": t.name},
            constraints=fam.get("constraints"),
            shield=dict(fam.get("shield") or {}),
            max_episode_steps=steps,
            description=t.title,
            where=fam.where(),
        )
        for t in tasks
    ]
