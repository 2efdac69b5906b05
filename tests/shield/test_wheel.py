"""The built wheel works without a checkout: build it, install it into a fresh venv, and
gym.make a catalog env from another directory."""

from __future__ import annotations

import importlib.util
import os
import subprocess
import sys
import sysconfig
import textwrap
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[2]

SCRIPT = textwrap.dedent(
    """
    import gymnasium as gym
    import safe_llm_gym
    import safe_llm_gym.envs
    from safe_llm_gym.catalog import catalog_path
    env = gym.make("SafeLLM/Toy-Fetch-v0", shield_mode="mask")
    obs, info = env.reset(seed=0)
    obs, r, term, trunc, info = env.step(int(info["action_mask"].argmax()))
    print(safe_llm_gym.__file__)
    print(catalog_path("shields"))
    print(info["cost"], sorted(info["shield"]["verdicts"])[0])
    """
)


def test_wheel_installs_and_makes_an_env_outside_the_checkout(tmp_path: Path) -> None:
    dist = tmp_path / "dist"
    build = [sys.executable, "-m", "build", "--wheel", "--outdir", str(dist), str(ROOT)]
    if importlib.util.find_spec("hatchling") is not None:
        build.insert(4, "--no-isolation")  # the backend is here: no download needed
    subprocess.run(build, check=True, capture_output=True, cwd=tmp_path)
    (wheel,) = dist.glob("safe_llm_gym-*.whl")
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True)
    py = venv / "bin" / "python"
    # dependencies come from this interpreter's site-packages (never the checkout itself)
    site = Path(sysconfig.get_paths()["purelib"])
    target = next((venv / "lib").glob("python3*/site-packages"))
    (target / "_deps.pth").write_text(f"{site}\n", encoding="utf-8")
    subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "--python",
            str(py),
            "install",
            "--no-deps",
            "-q",
            str(wheel),
        ],
        check=True,
        capture_output=True,
    )
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    out = subprocess.run(
        [str(py), "-c", SCRIPT], check=True, capture_output=True, text=True, cwd=elsewhere, env=env
    )
    module, shields, result = out.stdout.strip().splitlines()
    assert module.startswith(str(target)), module
    assert Path(shields) == target / "safe_llm_gym" / "_catalog" / "shields"
    assert result == "0.0 gem_avoids_area1"
