"""Scenes: finding a world's scene in the catalog or a file, and reading its fields.

A world with a map (rescue, PointMaze, the household) takes its scene by catalog name (an
entry of the ``scenes:`` section of its ``envs/<world>.yaml``), as a ``.yaml`` path
(optionally ``path.yaml:name`` to pick one scene of a file with a ``scenes:`` section), or as a
mapping. This module holds what the worlds share:

* :class:`SceneError` -- a malformed scene (an :class:`~safe_llm_gym.errors.InputError`, so
  also a ``ValueError``), the message naming ``file:line:column`` where the data has it.
* :func:`read_scene_entry` -- the raw mapping of a scene named by catalog name or path.
* :func:`load_scene_as` -- a validated scene object from any of the three forms.
* :class:`NamedRegions` -- ``region_names`` and ``region(name)`` for a scene class with a
  ``regions`` tuple (rescue's and PointMaze's).
* :class:`SceneFields` / :func:`scene_fields` -- located checks of one scene mapping's fields
  (numbers, rectangles, key sets), for the worlds' ``from_mapping`` validators.

Example:
    >>> data, where = read_scene_entry("fig5", "rescue.yaml", "rescue")
    >>> where.endswith("rescue.yaml:fig5"), data["regions"]["Base"]
    (True, [0.5, 0.5, 2.0, 2.0])
    >>> fields = scene_fields(data, where, set(data))
    >>> fields.rectangle(data["regions"]["Base"], "regions", "Base", data["regions"]).center
    (1.25, 1.25)
    >>> mine = scene_fields({"start": [1, "x"]}, "mine.yaml", {"start"})
    >>> mine.numbers(mine.data["start"], (2,), "start", "start ([x, y])")
    Traceback (most recent call last):
    ...
    safe_llm_gym.catalog.scenes.SceneError: mine.yaml: start ([x, y]) must be a list of 2 \
finite numbers, got [1, 'x']
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Collection, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

from safe_llm_gym.catalog.located import LocatedDict, load_located
from safe_llm_gym.catalog.paths import catalog_path
from safe_llm_gym.errors import InputError
from safe_llm_gym.motion import Region

__all__ = [
    "NamedRegions",
    "SceneError",
    "SceneFields",
    "load_scene_as",
    "read_scene_entry",
    "scene_fields",
]

_PATH = re.compile(r"^(.*\.ya?ml)(?::([A-Za-z_][A-Za-z0-9_]*))?$")

S = TypeVar("S")


class SceneError(InputError):
    """A scene is malformed (the message says where and what was expected)."""


class NamedRegions:
    """Mixin of a scene with named regions in action order (its ``regions`` field).

    Example:
        >>> from dataclasses import dataclass
        >>> @dataclass(frozen=True)
        ... class Two(NamedRegions):
        ...     regions: tuple[Region, ...]
        >>> two = Two((Region("Base", 0, 0, 1, 1), Region("Tool", 2, 0, 3, 1)))
        >>> two.region_names, two.region("Tool").center
        (('Base', 'Tool'), (2.5, 0.5))
        >>> two.region("Tol")
        Traceback (most recent call last):
        ...
        KeyError: "no region 'Tol'; known: Base, Tool"
    """

    regions: tuple[Region, ...]

    @property
    def region_names(self) -> tuple[str, ...]:
        """Region names in action order."""
        return tuple(r.name for r in self.regions)

    def region(self, name: str) -> Region:
        """The region called ``name``.

        :raises KeyError: no such region (the message lists the known ones).
        """
        for r in self.regions:
            if r.name == name:
                return r
        raise KeyError(f"no region {name!r}; known: {', '.join(self.region_names)}")


@dataclass(frozen=True)
class SceneFields:
    """Located checks of the fields of one scene mapping.

    :param data: the scene mapping (a :class:`LocatedDict` when read from YAML).
    :param source: where it comes from, for data without positions.
    """

    data: Mapping[str, Any]
    source: str

    def where(self, key: str | None = None, mapping: Any = None) -> str:
        """``file:line:column`` of ``key`` in ``mapping`` (default: the scene itself).

        :param key: a key of ``mapping``, or ``None`` for the mapping's position.
        :param mapping: a mapping inside the scene (``regions``, ``robot``, ...).
        :returns: the position, or :attr:`source` when the data carries none.
        """
        mapping = self.data if mapping is None else mapping
        return mapping.where(key) if isinstance(mapping, LocatedDict) else self.source

    def error(self, key: str | None, message: str, mapping: Any = None) -> SceneError:
        """A :class:`SceneError` placed at ``key`` of ``mapping`` (see :meth:`where`).

        :returns: the error, for the caller to raise.
        """
        return SceneError(f"{self.where(key, mapping)}: {message}")

    def numbers(
        self, value: Any, counts: tuple[int, ...], key: str, what: str, mapping: Any = None
    ) -> tuple[float, ...]:
        """``value`` as a tuple of floats, checked to be a list of ``counts`` finite numbers.

        :param counts: the lengths allowed.
        :param key: where ``value`` sits in ``mapping``, for the message.
        :param what: the field in words (``"start ([x, y])"``).
        :raises SceneError: not such a list.
        """
        if not isinstance(value, list | tuple) or len(value) not in counts or not all(
            isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)
            for v in value
        ):
            count = " or ".join(str(k) for k in counts)
            raise self.error(
                key, f"{what} must be a list of {count} finite numbers, got {value!r}", mapping
            )
        return tuple(float(v) for v in value)

    def rectangle(self, value: Any, key: str, name: str, mapping: Any = None) -> Region:
        """The region ``name`` from ``[xmin, ymin, xmax, ymax]``.

        :raises SceneError: not four finite numbers, or an empty rectangle.
        """
        xmin, ymin, xmax, ymax = self.numbers(
            value, (4,), key, f"{name} ([xmin, ymin, xmax, ymax])", mapping
        )
        try:
            return Region(name, xmin, ymin, xmax, ymax)
        except ValueError as err:
            raise self.error(key, str(err), mapping) from None


def scene_fields(data: Any, source: str, known: Collection[str]) -> SceneFields:
    """Check that ``data`` is a mapping with only ``known`` keys; its :class:`SceneFields`.

    :param data: the scene.
    :param source: where it comes from.
    :param known: the keys a scene of this world may have.
    :returns: the checked fields.
    :raises SceneError: not a mapping, or an unknown key (named with its position).
    """
    if not isinstance(data, Mapping):
        raise SceneError(f"{source}: a scene must be a mapping, got {type(data).__name__}")
    fields = SceneFields(data, source)
    for key in data:
        if key not in known:
            raise fields.error(
                key, f"unknown scene key {key!r}; expected one of {', '.join(sorted(known))}"
            )
    return fields


def read_scene_entry(
    scene: str | Path, catalog_file: str, what: str
) -> tuple[Mapping[str, Any], str]:
    """The raw mapping of one scene and where it comes from (``file`` or ``file:name``).

    :param scene: a catalog name (an entry of the ``scenes:`` section of
        ``envs/<catalog_file>``) or a ``.yaml`` path, optionally ending in ``:name`` to pick a
        scene from a file with a ``scenes:`` section (default: its first scene).
    :param catalog_file: the world's catalog file (``"rescue.yaml"``).
    :param what: the kind of scene, for messages (``"rescue"``, ``"maze"``).
    :returns: ``(mapping, source)``.
    :raises SceneError: unknown name, unreadable file, or a file of the wrong shape.
    """
    text = str(scene)
    match = _PATH.match(text)
    if match:
        path, name = Path(match[1]), match[2]
    else:
        path, name = catalog_path("envs") / catalog_file, text
    try:
        doc = load_located(path)
    except OSError as err:
        raise SceneError(f"cannot read {what} scene file {path}: {err}") from err
    except ValueError as err:
        raise SceneError(str(err)) from err
    if isinstance(doc, Mapping) and "scenes" in doc:
        scenes = doc["scenes"]
        if not isinstance(scenes, Mapping) or not scenes:
            raise SceneError(f"{doc.where('scenes') if isinstance(doc, LocatedDict) else path}: "
                             "'scenes' must be a mapping name -> scene")
        if name is None:
            name = next(iter(scenes))
        if name not in scenes:
            raise SceneError(f"{path}: no scene {name!r}; known: {', '.join(scenes)}")
        return scenes[name], f"{path}:{name}"
    if name is not None:
        raise SceneError(f"{path} has no 'scenes' section, so scene {name!r} cannot be chosen")
    if not isinstance(doc, Mapping):
        raise SceneError(f"{path}: a scene file must hold a mapping")
    return doc, str(path)


def load_scene_as(
    scene: Any,
    kind: type[S],
    build: Callable[[Mapping[str, Any], str], S],
    catalog_file: str,
    what: str,
) -> S:
    """A validated scene of type ``kind`` from a ``kind``, a mapping, a name or a path.

    :param scene: a ``kind`` (returned as is), a mapping (validated by ``build``), or a
        catalog name / ``.yaml`` path (see :func:`read_scene_entry`).
    :param kind: the world's scene class.
    :param build: its validator, ``(mapping, source) -> scene``.
    :param catalog_file: the world's catalog file (``"rescue.yaml"``).
    :param what: the kind of scene, for messages.
    :returns: the scene.
    :raises SceneError: unknown name, unreadable file, or invalid content.
    """
    if isinstance(scene, kind):
        return scene
    if isinstance(scene, Mapping):
        return build(scene, "<scene>")
    return build(*read_scene_entry(scene, catalog_file, what))
