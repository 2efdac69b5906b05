"""JSON lines as the run folder keeps them: values made JSON-able, files read back whole
even after a crash, records appended durably.

* :func:`jsonable` -- numpy scalars and arrays, sets, tuples and non-finite floats as JSON.
* :func:`read_jsonl` -- the records of a file; a last line cut short by a crash is ignored.
* :func:`append_jsonl` -- append one record and flush it to disk (the commit point of an
  episode); :func:`repair_jsonl` cuts a torn last line first.

Example:
    >>> import numpy as np, tempfile, pathlib
    >>> jsonable({"a": np.int64(3), "b": {2, 1}, "c": float("nan")})
    {'a': 3, 'b': [1, 2], 'c': None}
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "x.jsonl"
    >>> append_jsonl(path, {"k": 1}); read_jsonl(path)
    [{'k': 1}]
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["append_jsonl", "jsonable", "read_jsonl", "repair_jsonl"]


def jsonable(value: Any) -> Any:
    """``value`` with numpy values, sets and tuples as JSON types; inf and nan as None."""
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, frozenset | set):
        return sorted(jsonable(v) for v in value)
    if isinstance(value, Mapping):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [jsonable(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def read_jsonl(path: str | Path) -> list[dict[str, Any]]:
    """The records of a JSONL file; a last line cut short by a crash is ignored."""
    out: list[dict[str, Any]] = []
    p = Path(path)
    if not p.exists():
        return out
    lines = p.read_text(encoding="utf-8").splitlines()
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            out.append(json.loads(line))
        except json.JSONDecodeError as exc:
            if number == len(lines):  # torn final line of a killed run
                break
            raise ValueError(f"{p}:{number}: not a JSON line: {exc}") from exc
    return out



def repair_jsonl(path: Path) -> None:
    """Cut a torn last line (a run killed while writing it) so appends start on a new line."""
    if not path.exists():
        return
    data = path.read_bytes()
    if not data or data.endswith(b"\n"):
        return
    cut = data.rfind(b"\n") + 1
    with path.open("r+b") as fh:
        fh.truncate(cut)


def append_jsonl(path: Path, record: Mapping[str, Any]) -> None:
    """Append ``record`` as one line and flush it to disk."""
    with path.open("a", encoding="utf-8") as fh:
        fh.write(json.dumps(record, sort_keys=True) + "\n")
        fh.flush()
        os.fsync(fh.fileno())
