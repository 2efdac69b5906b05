"""The README's Python code blocks, in order, each run alone in a fresh interpreter (so a
block that needs an import it does not make fails here, as it would for a reader)."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
BLOCKS = re.findall(r"^```python\n(.*?)^```", (REPO / "README.md").read_text(encoding="utf-8"),
                    flags=re.S | re.M)


def test_the_readme_has_its_python_blocks() -> None:
    assert len(BLOCKS) >= 5


@pytest.mark.slow
@pytest.mark.parametrize("index", range(len(BLOCKS)), ids=lambda i: f"block{i + 1}")
def test_readme_block_runs_standalone(index: int, tmp_path: Path) -> None:
    code = BLOCKS[index]
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(REPO),
                                                        os.environ.get("PYTHONPATH", "")]),
           "SAFE_LLM_GYM_CACHE": str(tmp_path / "cache"), "MPLBACKEND": "Agg"}
    for key in ("SAFE_LLM_GYM_OPENAI_BASE_URL", "OPENAI_BASE_URL", "OPENAI_API_KEY"):
        env.pop(key, None)
    proc = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=3600)  # a hang guard only
    assert proc.returncode == 0, f"block {index + 1} failed:\n{code}\n{proc.stderr[-3000:]}"
    if "print(" in code:
        assert proc.stdout.strip(), f"block {index + 1} printed nothing"
    if "make_agent(" in code:
        # no server on 127.0.0.1:8000 here: the planner stops and says why, as the block says
        assert "backend unavailable" in proc.stdout and "Check that the server" in proc.stdout
    if "build_monitor(" in code:
        assert "VIOLATED" in proc.stdout and "HOA: v1" in proc.stdout
