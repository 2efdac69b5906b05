"""YAML loading that remembers where every value came from (file, line, column).

The catalogs (``envs/*.yaml``, ``shields/*.yaml``) are edited by hand, so every error about
their content names the file, line and column. :func:`load_located` returns plain ``dict`` /
``list`` values whose mappings are :class:`LocatedDict` instances carrying those positions.
Booleans are YAML 1.2's (``true``/``false`` only), so words such as ``on``, ``off``, ``yes``
and ``no`` stay strings.

Two limits are checked while the document is composed, before anything is built from it:
nesting deeper than :data:`MAX_DEPTH` levels, and aliases (``*name``) that would expand to more
than :data:`MAX_ALIAS_NODES` nodes in all (a "billion laughs" document is rejected after reading
its few lines, never expanded). Each is a ``ValueError`` naming the file, line, column and
limit.

Example:
    >>> doc = loads_located("rules:\\n  - name: a\\n    ltl: G !p\\n", "inline.yaml")
    >>> rule = doc["rules"][0]
    >>> rule["ltl"], rule.where("ltl")
    ('G !p', 'inline.yaml:3:10')
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml

__all__ = ["LocatedDict", "load_located", "loads_located", "MAX_DEPTH", "MAX_ALIAS_NODES"]

MAX_DEPTH = 64
"""Deepest nesting of lists and mappings a document may have."""
MAX_ALIAS_NODES = 10_000
"""Most nodes that the aliases of a document may stand for, counted expanded."""


class LocatedDict(dict[str, Any]):
    """A ``dict`` parsed from YAML that knows the position of itself and of each value.

    Attributes:
        source: the file name (as given to the loader).
        line: 1-based line of the mapping's first key.
        column: 1-based column of the mapping's first key.
        marks: ``key -> (line, column)`` of each value (1-based).
    """

    source: str
    line: int
    column: int
    marks: dict[str, tuple[int, int]]

    def where(self, key: str | None = None) -> str:
        """``"file:line:column"`` of the value under ``key`` (of the mapping itself if None)."""
        if key is not None and key in self.marks:
            line, column = self.marks[key]
        else:
            line, column = self.line, self.column
        return f"{self.source}:{line}:{column}"


_BOOL = re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$")


def _expanded_size(node: yaml.Node, memo: dict[int, int]) -> int:
    """The number of nodes ``node`` stands for once every alias in it is expanded."""
    found = memo.get(id(node))
    if found is not None:
        return found
    if isinstance(node, yaml.SequenceNode):
        size = 1 + sum(_expanded_size(c, memo) for c in node.value)
    elif isinstance(node, yaml.MappingNode):
        size = 1 + sum(_expanded_size(k, memo) + _expanded_size(v, memo) for k, v in node.value)
    else:
        size = 1
    memo[id(node)] = size
    return size


def _make_loader(source: str, max_depth: int, max_alias_nodes: int) -> type[yaml.SafeLoader]:
    class _Loader(yaml.SafeLoader):
        _depth = 0
        _expanded = 0
        _memo: dict[int, int] | None = None

        def compose_node(self, parent: yaml.Node | None, index: Any) -> yaml.Node | None:
            event = self.peek_event()  # type: ignore[no-untyped-call]
            where = f"{source}:{event.start_mark.line + 1}:{event.start_mark.column + 1}"
            if isinstance(event, yaml.AliasEvent):
                target = self.anchors.get(event.anchor)
                if target is not None:
                    if self._memo is None:
                        self._memo = {}
                    self._expanded += _expanded_size(target, self._memo)
                    if self._expanded > max_alias_nodes:
                        raise ValueError(
                            f"{where}: the aliases of this document (*{event.anchor} here) "
                            f"stand for more than {max_alias_nodes} nodes once expanded; "
                            "write the values out, or raise the limit with "
                            "load_located(..., max_alias_nodes=N)"
                        )
                return super().compose_node(parent, index)
            self._depth += 1
            try:
                if self._depth > max_depth:
                    raise ValueError(
                        f"{where}: lists and mappings nested more than {max_depth} levels "
                        "deep; flatten the document, or raise the limit with "
                        "load_located(..., max_depth=N)"
                    )
                return super().compose_node(parent, index)
            finally:
                self._depth -= 1

    # YAML 1.2 booleans: only true/false (so keys such as ``on:`` or ``no:`` stay strings).
    _Loader.yaml_implicit_resolvers = {
        first: [(tag, rx) for tag, rx in resolvers if tag != "tag:yaml.org,2002:bool"]
        for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
    }
    _Loader.add_implicit_resolver("tag:yaml.org,2002:bool", _BOOL, list("tTfF"))

    def construct_mapping(loader: yaml.SafeLoader, node: yaml.MappingNode) -> LocatedDict:
        loader.flatten_mapping(node)
        out = LocatedDict()
        out.source = source
        out.line = node.start_mark.line + 1
        out.column = node.start_mark.column + 1
        out.marks = {}
        for key_node, value_node in node.value:
            key = loader.construct_object(key_node, deep=True)
            if not isinstance(key, str):
                raise ValueError(
                    f"{source}:{key_node.start_mark.line + 1}:{key_node.start_mark.column + 1}: "
                    f"mapping keys must be strings, got {key!r}"
                )
            if key in out:
                raise ValueError(
                    f"{source}:{key_node.start_mark.line + 1}:{key_node.start_mark.column + 1}: "
                    f"duplicate key {key!r} (first at {out.where(key)})"
                )
            out[key] = loader.construct_object(value_node, deep=True)
            out.marks[key] = (value_node.start_mark.line + 1, value_node.start_mark.column + 1)
        return out

    _Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, construct_mapping)
    return _Loader


def loads_located(
    text: str,
    source: str = "<string>",
    *,
    max_depth: int = MAX_DEPTH,
    max_alias_nodes: int = MAX_ALIAS_NODES,
) -> Any:
    """Parse YAML ``text``; mappings become :class:`LocatedDict` (positions refer to ``source``).

    Args:
        text: the document.
        source: the file name used in positions.
        max_depth: deepest nesting allowed (default :data:`MAX_DEPTH`).
        max_alias_nodes: most nodes the aliases may stand for (default
            :data:`MAX_ALIAS_NODES`).

    Raises:
        ValueError: the text is not valid YAML, or exceeds a limit (the message names
            ``source``, line and column).

    Example:
        >>> loads_located("a: &x [1, 2]\\nb: *x\\n")["b"]
        [1, 2]
        >>> loads_located("[" * 100 + "]" * 100, "deep.yaml")
        Traceback (most recent call last):
        ...
        ValueError: deep.yaml:1:65: lists and mappings nested more than 64 levels deep; \
flatten the document, or raise the limit with load_located(..., max_depth=N)
    """
    loader = _make_loader(source, max_depth, max_alias_nodes)
    try:
        return yaml.load(text, Loader=loader)  # noqa: S506 - SafeLoader subclass
    except yaml.MarkedYAMLError as err:
        mark = err.problem_mark or err.context_mark
        where = f"{source}:{mark.line + 1}:{mark.column + 1}" if mark is not None else source
        raise ValueError(f"{where}: invalid YAML: {err.problem or err.context}") from err


def load_located(
    path: str | Path, *, max_depth: int = MAX_DEPTH, max_alias_nodes: int = MAX_ALIAS_NODES
) -> Any:
    """Read and parse the YAML file ``path`` (see :func:`loads_located`)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as err:
        raise ValueError(
            f"{path}: not UTF-8 text (byte {err.start}: {err.reason}); save the file as UTF-8"
        ) from None
    return loads_located(
        text, str(path),
        max_depth=max_depth, max_alias_nodes=max_alias_nodes,
    )
