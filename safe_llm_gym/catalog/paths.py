"""Where the YAML catalogs (``envs/``, ``shields/``, ``agents/``) live, and code references.

In a checkout they are the top-level folders of the repository; in an installed wheel they
ship as package data under ``safe_llm_gym/_catalog/``. :func:`catalog_path` hides the
difference. Catalog entries name code as ``"module:attribute"`` (an env's ``entry_point``, a
python agent's ``factory``); :func:`load_reference` imports what such a reference names.

Example:
    >>> catalog_path("shields").name
    'shields'
    >>> load_reference("os.path:join", "factory").__name__
    'join'
"""

from __future__ import annotations

import importlib
from pathlib import Path
from typing import Any

from safe_llm_gym.catalog.located import CatalogError

__all__ = ["CATALOGS", "catalog_path", "load_reference"]

CATALOGS = ("envs", "shields", "agents")

_PACKAGE_DIR = Path(__file__).resolve().parents[1]
"""The ``safe_llm_gym`` package folder (this module is ``safe_llm_gym/catalog/paths.py``)."""


def catalog_path(name: str) -> Path:
    """Return the folder of the catalog ``name`` (one of :data:`CATALOGS`).

    The wheel's copy (``safe_llm_gym/_catalog/<name>``) wins when present; otherwise the
    checkout's top-level folder is used.

    :param name: ``"envs"``, ``"shields"`` or ``"agents"``.
    :returns: the folder.
    :raises CatalogError: ``name`` is not a known catalog (also a ``ValueError``).
    :raises FileNotFoundError: neither location exists (a broken install).
    """
    if name not in CATALOGS:
        raise CatalogError(f"unknown catalog {name!r}: expected one of {', '.join(CATALOGS)}")
    for candidate in (_PACKAGE_DIR / "_catalog" / name, _PACKAGE_DIR.parent / name):
        if candidate.is_dir():
            return candidate
    raise FileNotFoundError(
        f"catalog folder {name!r} not found under {_PACKAGE_DIR / '_catalog'} or "
        f"{_PACKAGE_DIR.parent}: reinstall safe-llm-gym (pip install -e . or the wheel)"
    )


def load_reference(reference: str, what: str, callable_only: bool = False) -> Any:
    """The object a ``"module:attribute.path"`` reference names.

    :param reference: ``"module:attribute"`` or ``"module:attribute.path"``.
    :param what: the catalog key the reference comes from (``entry_point``, ``factory``), for
        messages.
    :param callable_only: also require the object to be callable.
    :returns: the object.
    :raises CatalogError: the reference is not of the form ``module:attribute`` (also a
        ``ValueError``).
    :raises TypeError: ``callable_only`` and the object is not callable.
    """
    module, _, attr = reference.partition(":")
    if not module or not attr:
        raise CatalogError(f"{what} must be 'module:attribute', got {reference!r}")
    obj: Any = importlib.import_module(module)
    for part in attr.split("."):
        obj = getattr(obj, part)
    if callable_only and not callable(obj):
        raise TypeError(f"{what} {reference!r} is not callable")
    return obj
