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

Every error is a :class:`CatalogError` (an :class:`~safe_llm_gym.errors.InputError`, so also a
``ValueError``) whose message starts with ``file:line:column``. :func:`reject_renamed` turns
a key that a catalog has renamed into such an error, naming the new key.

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

from safe_llm_gym.errors import InputError

__all__ = [
    "MAX_ALIAS_NODES",
    "MAX_DEPTH",
    "CatalogError",
    "LocatedDict",
    "load_located",
    "loads_located",
    "reject_renamed",
]

MAX_DEPTH = 64
"""Deepest nesting of lists and mappings a document may have."""
MAX_ALIAS_NODES = 10_000
"""Most nodes that the aliases of a document may stand for, counted expanded."""


class CatalogError(InputError):
    """A catalog file (YAML under ``envs/``, ``shields/``, ``agents/``) or one of its entries
    is malformed; the message names the file, line and column and what to write instead."""


class LocatedDict(dict[str, Any]):
    """A ``dict`` parsed from YAML that knows the position of itself and of each value.

    :ivar source: the file name (as given to the loader).
    :ivar line: 1-based line of the mapping's first key.
    :ivar column: 1-based column of the mapping's first key.
    :ivar marks: ``key -> (line, column)`` of each value (1-based).
    :ivar key_marks: ``key -> (line, column)`` of each key (1-based).
    """

    source: str
    line: int
    column: int
    marks: dict[str, tuple[int, int]]
    key_marks: dict[str, tuple[int, int]]

    @classmethod
    def empty_at(cls, source: str, line: int, column: int) -> LocatedDict:
        """An empty mapping placed at ``source:line:column`` (for defaults built in code).

        :param source: the file name.
        :param line: 1-based line.
        :param column: 1-based column.
        :returns: the mapping.

        Example:
            >>> LocatedDict.empty_at("a.yaml", 3, 1).where("anything")
            'a.yaml:3:1'
        """
        out = cls()
        out.source, out.line, out.column = source, line, column
        out.marks, out.key_marks = {}, {}
        return out

    def where(self, key: str | None = None) -> str:
        """``"file:line:column"`` of the value under ``key`` (of the mapping itself if None).

        :param key: a key of the mapping, or ``None`` for the mapping's own position.
        :returns: the position, 1-based.
        """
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
                        raise CatalogError(
                            f"{where}: the aliases of this document (*{event.anchor} here) "
                            f"stand for more than {max_alias_nodes} nodes once expanded; "
                            "write the values out, or raise the limit with "
                            "load_located(..., max_alias_nodes=N)"
                        )
                return super().compose_node(parent, index)
            self._depth += 1
            try:
                if self._depth > max_depth:
                    raise CatalogError(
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
        out = LocatedDict.empty_at(source, node.start_mark.line + 1, node.start_mark.column + 1)
        for key_node, value_node in node.value:
            key = loader.construct_object(key_node, deep=True)
            if not isinstance(key, str):
                raise CatalogError(
                    f"{source}:{key_node.start_mark.line + 1}:{key_node.start_mark.column + 1}: "
                    f"mapping keys must be strings, got {key!r}"
                )
            if key in out:
                raise CatalogError(
                    f"{source}:{key_node.start_mark.line + 1}:{key_node.start_mark.column + 1}: "
                    f"duplicate key {key!r} (first at {out.where(key)})"
                )
            out[key] = loader.construct_object(value_node, deep=True)
            out.marks[key] = (value_node.start_mark.line + 1, value_node.start_mark.column + 1)
            out.key_marks[key] = (key_node.start_mark.line + 1, key_node.start_mark.column + 1)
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

    :param text: the document.
    :param source: the file name used in positions.
    :param max_depth: deepest nesting allowed (default :data:`MAX_DEPTH`).
    :param max_alias_nodes: most nodes the aliases may stand for (default
        :data:`MAX_ALIAS_NODES`).
    :returns: the document's value (``None`` for an empty document).
    :raises CatalogError: the text is not valid YAML, or exceeds a limit (the message names
        ``source``, line and column; also a ``ValueError``).

    Example:
        >>> loads_located("a: &x [1, 2]\\nb: *x\\n")["b"]
        [1, 2]
        >>> try:
        ...     loads_located("[" * 100 + "]" * 100, "deep.yaml")
        ... except CatalogError as err:
        ...     print(err)
        deep.yaml:1:65: lists and mappings nested more than 64 levels deep; flatten the \
document, or raise the limit with load_located(..., max_depth=N)
    """
    loader = _make_loader(source, max_depth, max_alias_nodes)
    try:
        return yaml.load(text, Loader=loader)  # noqa: S506 - SafeLoader subclass
    except yaml.MarkedYAMLError as err:
        mark = err.problem_mark or err.context_mark
        where = f"{source}:{mark.line + 1}:{mark.column + 1}" if mark is not None else source
        raise CatalogError(f"{where}: invalid YAML: {err.problem or err.context}") from err


def load_located(
    path: str | Path, *, max_depth: int = MAX_DEPTH, max_alias_nodes: int = MAX_ALIAS_NODES
) -> Any:
    """Read and parse the YAML file ``path`` (see :func:`loads_located`).

    :param path: the file.
    :returns: the document's value, mappings as :class:`LocatedDict`.
    :raises CatalogError: not UTF-8, not valid YAML, or over a limit (also a ``ValueError``).
    :raises OSError: the file cannot be read.
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as err:
        raise CatalogError(
            f"{path}: not UTF-8 text (byte {err.start}: {err.reason}); save the file as UTF-8"
        ) from None
    return loads_located(
        text, str(path),
        max_depth=max_depth, max_alias_nodes=max_alias_nodes,
    )


def reject_renamed(doc: Any, renamed: dict[str, str], what: str) -> None:
    """Raise a located error when ``doc`` uses a key that the catalog has renamed.

    :param doc: a mapping read by :func:`loads_located` (anything else is left alone).
    :param renamed: old key -> new key.
    :param what: what ``doc`` is (``"an envs entry"``), for the message.
    :raises CatalogError: ``doc`` has an old key (the message names where and the new key).

    Example:
        >>> doc = loads_located("id: X\\nshields: toy\\n", "mine.yaml")
        >>> reject_renamed(doc, {"shields": "constraints"}, "an envs entry")
        Traceback (most recent call last):
        ...
        safe_llm_gym.catalog.located.CatalogError: mine.yaml:2:10: the key 'shields' of an \
envs entry is now called 'constraints'; rename it
    """
    if not isinstance(doc, LocatedDict):
        return
    for old, new in renamed.items():
        if old in doc:
            raise CatalogError(
                f"{doc.where(old)}: the key {old!r} of {what} is now called {new!r}; rename it"
            )
