"""Rule files: read a ``shields/<file>.yaml`` catalog entry into a :class:`ConstraintSet`.

Contents:

* :func:`load_rule_file` -- a catalog reference (``"toy"``, ``"toy:fetch"``) or a path
  (optionally ``PATH.yaml:SET``) -> the :class:`~safe_llm_gym.shield.ConstraintSet`, every
  error a :class:`~safe_llm_gym.shield.ConstraintError` naming the file, line and column.
  :meth:`ConstraintSet.load <safe_llm_gym.shield.ConstraintSet.load>` calls it.

Schema of a ``shields/<file>.yaml`` file::

    description: Rules of the toy world.        # optional, free text
    obstacles:                                  # optional: obstacle-capable AP -> region name
      in_lava: lava
    rules:                                      # required: list of rules
      - name: never_lava                        # unique, non-empty
        ltl: G !in_lava                         # Spot syntax (safe_llm_gym.ltl.parse)
        description: The robot never steps into lava.
    sets:                                       # optional: named subsets, e.g. one per task
      fetch: [never_lava]                       # list of rule names ...
      deliver:                                  # ... or a mapping
        description: Rules of the Deliver task.
        rules: [never_lava]

The reference ``"toy"`` names every rule of ``shields/toy.yaml``; ``"toy:fetch"`` names the
set ``fetch`` of that file; a path to a ``.yaml`` file (optionally followed by ``:set``)
works too.

Example:
    >>> cs = load_rule_file("toy:fetch")
    >>> cs.name, cs.source.endswith("toy.yaml"), "never_lava" in cs.names
    ('toy:fetch', True, True)
"""

from __future__ import annotations

import difflib
import functools
from collections.abc import Mapping
from pathlib import Path

from safe_llm_gym.catalog import LocatedDict, load_located
from safe_llm_gym.shield.constraints import (
    Constraint,
    ConstraintError,
    ConstraintSet,
    _brief,
    _rule_from_mapping,
)

__all__ = ["load_rule_file"]


def load_rule_file(ref: str | Path) -> ConstraintSet:
    """The rule set ``ref`` names: a catalog entry (``"toy"``, ``"toy:fetch"``) or a YAML path.

    :param ref: ``NAME`` or ``NAME:SET`` of ``shields/``, or a path to a ``.yaml`` file,
        optionally followed by ``:SET``.
    :returns: the whole file's rules, or those of the set (cached per file and set).
    :raises FileNotFoundError: no such catalog entry or file (lists what exists).
    :raises ConstraintError: the YAML is malformed (message names file, line and column).
    :raises KeyError: the file has no such set (lists its sets).
    """
    path, set_name = _resolve_ref(ref)
    return _load_file(str(path), set_name)


def _resolve_ref(ref: str | Path) -> tuple[Path, str | None]:
    from safe_llm_gym.catalog import catalog_path

    if isinstance(ref, Path):
        return ref, None
    if not isinstance(ref, str) or not ref:
        raise TypeError(f"a constraint set reference must be a non-empty str, got {ref!r}")
    base, set_name = ref, None
    if ":" in ref:
        head, tail = ref.rsplit(":", 1)
        if tail and "/" not in tail and "\\" not in tail:
            base, set_name = head, tail
    if base.endswith((".yaml", ".yml")) or "/" in base:
        path = Path(base)
    else:
        folder = catalog_path("shields")
        path = folder / f"{base}.yaml"
        if not path.is_file():
            known = sorted(p.stem for p in folder.glob("*.yaml"))
            raise FileNotFoundError(
                f"no constraint file {base!r} in {folder}; known: {', '.join(known) or '(none)'}"
            )
    if not path.is_file():
        raise FileNotFoundError(f"constraint file {str(path)!r} does not exist")
    return path, set_name


@functools.lru_cache(maxsize=256)
def _load_file(path: str, set_name: str | None) -> ConstraintSet:
    try:
        doc = load_located(path)
    except ValueError as err:  # invalid YAML, not UTF-8, or over a limit (located)
        raise ConstraintError(str(err)) from None
    if not isinstance(doc, LocatedDict):
        raise ConstraintError(f"{path}:1:1: expected a mapping with a 'rules' list")
    unknown = set(doc) - {"description", "obstacles", "rules", "sets"}
    if unknown:
        raise ConstraintError(
            f"{doc.where()}: unknown top-level key(s) {', '.join(sorted(unknown))}; expected "
            "description, obstacles, rules, sets"
        )
    rules_doc = doc.get("rules")
    if not isinstance(rules_doc, list) or not rules_doc:
        raise ConstraintError(f"{doc.where('rules')}: 'rules' must be a non-empty list of rules")
    rules: list[Constraint] = []
    for i, item in enumerate(rules_doc):
        if not isinstance(item, Mapping):
            raise ConstraintError(f"{doc.where('rules')}: rule #{i} must be a mapping")
        rules.append(_rule_from_mapping(item, f"rule #{i}"))
    obstacles = doc.get("obstacles")
    if obstacles is None:
        obstacles = {}
    if not isinstance(obstacles, Mapping):
        raise ConstraintError(
            f"{doc.where('obstacles')}: 'obstacles' must map AP -> region, got {_brief(obstacles)}"
        )
    for ap_name, region in obstacles.items():
        if not isinstance(region, str):
            where = (obstacles.where(ap_name) if isinstance(obstacles, LocatedDict)
                     else doc.where("obstacles"))
            raise ConstraintError(
                f"{where}: obstacle {ap_name!r} must name its region (a string), got "
                f"{_brief(region)}"
            )
    description = _text(doc, "description", "the file's 'description'")
    stem = Path(path).stem
    full = ConstraintSet(
        rules, name=stem, obstacles=dict(obstacles), description=description, source=path
    )
    sets = _sets(doc, full)
    if set_name is None:
        return full
    if set_name not in sets:
        known = ", ".join(sorted(sets))
        raise KeyError(f"{path}: no set {set_name!r}; sets: {known or '(none)'}")
    chosen, set_description = sets[set_name]
    return ConstraintSet(
        chosen,
        name=f"{stem}:{set_name}",
        obstacles=full.obstacles,
        description=set_description or full.description,
        source=path,
    )


def _text(doc: LocatedDict, key: str, what: str) -> str:
    """The optional free-text value ``doc[key]`` ("" when absent or empty)."""
    value = doc.get(key)
    if value is None:
        return ""
    if not isinstance(value, str):
        raise ConstraintError(
            f"{doc.where(key)}: {what} must be a string (quote it in YAML), got {_brief(value)}"
        )
    return value


def _sets(
    doc: LocatedDict, full: ConstraintSet
) -> dict[str, tuple[list[Constraint], str]]:
    """Every set of the file, checked: name -> (rules, description)."""
    sets = doc.get("sets")
    if sets is None:
        return {}
    if not isinstance(sets, LocatedDict):
        raise ConstraintError(
            f"{doc.where('sets')}: 'sets' must map each set name to its rule names (or to a "
            f"mapping with 'description' and 'rules'), got {_brief(sets)}"
        )
    out: dict[str, tuple[list[Constraint], str]] = {}
    for set_name, entry in sets.items():
        where = sets.where(set_name)
        if not set_name.strip() or any(ch in set_name for ch in ":/\\"):
            raise ConstraintError(
                f"{where}: set name {set_name!r} must be non-empty and free of ':', '/' and "
                "'\\' (it is referred to as FILE.yaml:NAME)"
            )
        description = ""
        if isinstance(entry, LocatedDict):
            unknown = set(entry) - {"description", "rules"}
            if unknown:
                raise ConstraintError(
                    f"{where}: set {set_name!r}: unknown key(s) {', '.join(sorted(unknown))}; "
                    "a set mapping has 'description' and 'rules'"
                )
            description = _text(entry, "description", f"set {set_name!r}: 'description'")
            if "rules" not in entry:
                raise ConstraintError(f"{where}: set {set_name!r}: missing key 'rules'")
            where = entry.where("rules")
            entry = entry["rules"]
        if not isinstance(entry, list):
            raise ConstraintError(
                f"{where}: set {set_name!r} must list rule names, got {_brief(entry)}"
            )
        chosen: list[Constraint] = []
        for item in entry:
            if isinstance(item, Mapping):
                chosen.append(_rule_from_mapping(item, f"set {set_name!r}"))
            elif not isinstance(item, str):
                raise ConstraintError(
                    f"{where}: set {set_name!r} must list rule names (strings), got "
                    f"{_brief(item)} (quote it in YAML)"
                )
            elif item in full.names:
                chosen.append(full[item])
            else:
                close = difflib.get_close_matches(item, full.names, n=3, cutoff=0.5)
                raise ConstraintError(
                    f"{where}: set {set_name!r} names unknown rule {item!r}"
                    + (f" (closest: {', '.join(close)})" if close else "")
                )
        out[set_name] = (chosen, description)
    return out
