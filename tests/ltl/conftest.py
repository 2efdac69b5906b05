"""Shared fixtures of the LTL tests: the benchmark formula files and a hypothesis profile."""

from __future__ import annotations

from pathlib import Path

import pytest

DATA = Path(__file__).resolve().parent / "data"  # provenance: data/README.md
PATTERNS_FILE = DATA / "patterns.ltl"
SPIN_FILE = DATA / "patterns-spin-syntax.ltl"


def read_lines(path: Path) -> list[str]:
    """The non-empty lines of a formula file."""
    return [line.strip() for line in path.read_text(encoding="utf-8").splitlines() if line.strip()]


@pytest.fixture(scope="session")
def pattern_texts() -> list[str]:
    """The 188 formulas of ``tests/ltl/data/patterns.ltl`` in Spot syntax."""
    return read_lines(PATTERNS_FILE)


@pytest.fixture(scope="session")
def spin_texts() -> list[str]:
    """The same formulas in SPIN syntax (``patterns-spin-syntax.ltl``)."""
    return read_lines(SPIN_FILE)
