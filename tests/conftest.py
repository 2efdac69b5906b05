"""What every test shares: the markers that pick a subset.

The markers (declared in ``pyproject.toml``; ``--strict-markers`` refuses any other):

* ``slow`` -- takes long: SB3 training, subprocess runs, Ray, the VirtualHome and Spot
  oracles' big runs; ``python -m pytest -m "not slow"`` is the fast subset.
* ``llm`` -- loads the embedded Gemma model (llama-cpp-python).
* ``mujoco`` -- gymnasium-robotics PointMaze on MuJoCo.
* ``highway`` -- highway-env.

A test marked ``llm``, ``mujoco`` or ``highway`` is slow too (loading the model or the
simulator alone takes seconds), and a test parametrized with the env id of such a world
(``SafeLLM/PointMaze-*``, ``SafeLLM/Highway-*``, ``SafeLLM/Merge-*``) gets that world's marker:
both are added here at collection, so a test file names only what it is about.
"""

from __future__ import annotations

import pytest

ALSO_SLOW = ("llm", "mujoco", "highway")
"""Markers that imply ``slow``."""

WORLD_MARKERS = {"SafeLLM/PointMaze": "mujoco", "SafeLLM/Highway": "highway",
                 "SafeLLM/Merge": "highway"}
"""Env id prefix -> the marker of the simulator behind it."""


def _world_markers(item: pytest.Item) -> set[str]:
    """The simulator markers of the env ids among ``item``'s parameters."""
    params = getattr(getattr(item, "callspec", None), "params", {})
    return {marker for value in params.values() if isinstance(value, str)
            for prefix, marker in WORLD_MARKERS.items() if value.startswith(prefix)}


@pytest.hookimpl(tryfirst=True)
def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Add the world markers of env-id parameters, then ``slow`` to every llm, mujoco and
    highway test."""
    for item in items:
        for marker in sorted(_world_markers(item) - {m.name for m in item.iter_markers()}):
            item.add_marker(marker)
        if (any(item.get_closest_marker(m) for m in ALSO_SLOW)
                and item.get_closest_marker("slow") is None):
            item.add_marker(pytest.mark.slow)
