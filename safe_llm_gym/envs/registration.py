"""Gymnasium registration of the ``envs/*.yaml`` catalog: ``SafeLLM/<World>-<Task>-v<N>``.

Contents:

* :func:`register_all` -- register every entry of every ``envs/*.yaml`` (idempotent).
* :func:`make_env` -- the registered entry point: builds the world, applies the time limit,
  then wraps it in a :class:`~safe_llm_gym.shield.ShieldWrapper` (unless ``shield_mode="off"``).
* :data:`SHIELD_KWARGS` -- the ``gym.make`` keywords that configure the shield.

The catalog files and their two forms are described in :mod:`safe_llm_gym.catalog.envs`
(:func:`~safe_llm_gym.catalog.load_env_catalog` reads them into
:class:`~safe_llm_gym.catalog.EnvEntry` records). ``import safe_llm_gym`` registers them as
soon as gymnasium is imported (see :mod:`safe_llm_gym`); so does ``import safe_llm_gym.envs``.

``gym.make`` keywords override the YAML: ``shield_mode=`` (``mask``, ``replace``,
``feedback``, ``monitor`` or ``off`` for the bare world), ``constraints=`` (a ConstraintSet,
a list of ``(name, ltl, description)``, or a ``shields/`` reference such as ``"toy:fetch"``),
the other :data:`SHIELD_KWARGS` (``inject_obstacles=``, ``on_deadlock=``,
``max_rejections=``, ``fallback=``, ``check_satisfiable=``, ``find_obstacle=``); every other
keyword goes to the world's constructor (``find_obstacle=`` goes to both when the world takes
it). The time limit is applied *inside* the shield (so ``feedback`` mode
rejections do not count as steps, and the shield sees the episode end and reports totals);
the spec's ``max_episode_steps`` is therefore ``None`` and ``kwargs["max_episode_steps"]``
holds the limit. In subprocess vector envs started by spawn or forkserver (SB3's
``SubprocVecEnv`` default), make the id importable: ``gym.make("safe_llm_gym.envs:SafeLLM/...")``
imports (and so registers) the catalog in the worker.

This module imports the shield only when :func:`make_env` builds an env, so registering (which
``import gymnasium`` can trigger while the shield package is still being imported) needs
gymnasium and the catalog alone.

Example:
    >>> import gymnasium as gym
    >>> "SafeLLM/Toy-Fetch-v0" in register_all()
    True
    >>> env = gym.make("SafeLLM/Toy-Fetch-v0", shield_mode="monitor")
    >>> type(env.unwrapped).__name__, env.get_wrapper_attr("mode")
    ('ToyWorld', 'monitor')
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import gymnasium as gym
from gymnasium.wrappers import TimeLimit

from safe_llm_gym.catalog import load_env_catalog, load_reference
from safe_llm_gym.errors import InputError

__all__ = ["SHIELD_KWARGS", "make_env", "register_all"]

SHIELD_KWARGS = (
    "shield_mode",
    "constraints",
    "inject_obstacles",
    "on_deadlock",
    "max_rejections",
    "fallback",
    "check_satisfiable",
    "find_obstacle",
)
_MODES = ("mask", "replace", "feedback", "monitor")


def make_env(
    *,
    entry_point: str,
    world_kwargs: Mapping[str, Any] | None = None,
    constraints: Any = None,
    shield: Mapping[str, Any] | None = None,
    max_episode_steps: int | None = None,
    shield_mode: str | None = None,
    **overrides: Any,
) -> gym.Env[Any, Any]:
    """Build one catalog env: world -> ``TimeLimit`` -> ``ShieldWrapper``.

    :param entry_point: ``"module:Class"`` of the world.
    :param world_kwargs: the YAML's world kwargs; ``overrides`` that are not shield keywords
        are merged over them.
    :param constraints: the rule set (reference, ConstraintSet or list of tuples); None = none.
    :param shield: YAML shield settings; shield keywords in ``overrides`` win.
    :param max_episode_steps: time limit applied inside the shield (None: none).
    :param shield_mode: ``mask``/``replace``/``feedback``/``monitor`` or ``off`` (no wrapper).
    :param overrides: ``gym.make`` keywords: the :data:`SHIELD_KWARGS` and world kwargs.
    :returns: the env.
    :raises InputError: an unknown ``shield_mode`` or a malformed ``entry_point`` (also a
        ``ValueError``).
    """
    settings = dict(shield or {})
    for key in SHIELD_KWARGS:
        if key in overrides and key not in ("shield_mode", "constraints"):
            settings[key] = overrides.pop(key)
    mode = shield_mode if shield_mode is not None else settings.pop("mode", "mask")
    settings.pop("mode", None)
    kwargs = {**(world_kwargs or {}), **overrides}
    factory = load_reference(entry_point, "entry_point")
    if "find_obstacle" in settings and _accepts(factory, "find_obstacle"):
        # One switch for both layers: the shield hands FindObstacle's regions over, the
        # world's motion planner honours them.
        kwargs.setdefault("find_obstacle", settings["find_obstacle"])
    elif "find_obstacle" in kwargs and "find_obstacle" not in settings:
        settings["find_obstacle"] = bool(kwargs["find_obstacle"])
    env: gym.Env[Any, Any] = factory(**kwargs)
    if max_episode_steps is not None:
        env = TimeLimit(env, max_episode_steps=max_episode_steps)
    if mode == "off":
        return env
    if mode not in _MODES:
        raise InputError(
            f"shield_mode must be one of mask, replace, feedback, monitor, off; got {mode!r}"
        )
    from safe_llm_gym.shield import ShieldWrapper

    return ShieldWrapper(env, constraints, mode=mode, **settings)


def _accepts(factory: Any, name: str) -> bool:
    """Whether calling ``factory`` accepts the keyword ``name``."""
    import inspect

    try:
        params = inspect.signature(factory).parameters
    except (TypeError, ValueError):
        return False
    return name in params or any(p.kind is p.VAR_KEYWORD for p in params.values())


def register_all(folder: str | Path | None = None, *, force: bool = False) -> list[str]:
    """Register every catalog entry with Gymnasium (lazily: the entry point is a string).

    :param folder: the catalog folder; default the installed ``envs`` catalog.
    :param force: register again ids that are already registered (else they are kept).
    :returns: the ids of the catalog, registered now or before (with the default folder,
        also EAI's VirtualHome tasks, ``SafeLLM/VirtualHome-*``, where ``eai-eval`` is
        installed: :func:`safe_llm_gym.catalog.eai.eai_entries`).
    :raises CatalogError: a malformed catalog file (also a ``ValueError``).
    """
    ids = []
    entries = load_env_catalog(folder)
    if folder is None:  # EAI's VirtualHome tasks, when eai-eval is installed
        from safe_llm_gym.catalog.eai import eai_entries

        entries += eai_entries()
    for entry in entries:
        ids.append(entry.env_id)
        if entry.env_id in gym.registry and not force:
            continue
        gym.register(
            id=entry.env_id,
            entry_point="safe_llm_gym.envs.registration:make_env",
            kwargs={
                "entry_point": entry.entry_point,
                "world_kwargs": dict(entry.kwargs),
                "constraints": entry.constraints,
                "shield": dict(entry.shield),
                "max_episode_steps": entry.max_episode_steps,
            },
        )
    return ids
