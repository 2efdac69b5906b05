"""The repository reads nothing outside itself: no tracked file names a path beside the clone.

A fresh ``git clone`` has only the repository, so a test, benchmark, doc or CI script that
reads ``<parent dir>/shared/...`` fails there (issue 13, item 1). The needle is assembled
from pieces so that this file does not contain it.
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
NEEDLE = "../" + "shared"
# The same escape written with pathlib: the parent directory joined with that name.
PATHLIB = re.compile(r"\.parent(?:s\[\d+\])?\s*/\s*[\"']" + "shared" + r"[\"']")
SKIP_DIRS = {".git", ".venv", "__pycache__", ".pytest_cache", ".mypy_cache", ".ruff_cache",
             ".hypothesis", "build", "dist", "runs", "results"}


def tracked_files() -> list[Path]:
    """The files git tracks (or, outside a git checkout, every file but caches and venvs)."""
    try:
        out = subprocess.run(
            ["git", "ls-files", "-z"], cwd=REPO, capture_output=True, check=True, timeout=60
        ).stdout
    except (OSError, subprocess.SubprocessError):
        return [
            p for p in REPO.rglob("*")
            if p.is_file() and not SKIP_DIRS & set(p.relative_to(REPO).parts)
        ]
    return [REPO / name for name in out.decode().split("\0") if name]


def test_the_file_list_is_the_repository() -> None:
    files = {p.relative_to(REPO).as_posix() for p in tracked_files()}
    assert {"README.md", "pyproject.toml", "tests/test_self_contained.py",
            "tests/ltl/data/patterns.ltl", "bench/ltl.py"} <= files


def test_no_tracked_file_reads_outside_the_repository() -> None:
    offenders = []
    for path in tracked_files():
        if not path.is_file():
            continue
        text = path.read_bytes().decode("utf-8", errors="replace")
        for number, line in enumerate(text.splitlines(), start=1):
            if NEEDLE in line or PATHLIB.search(line):
                offenders.append(f"{path.relative_to(REPO)}:{number}: {line.strip()}")
    assert not offenders, (
        "files that read outside the repository (copy what they need into it):\n"
        + "\n".join(offenders)
    )
