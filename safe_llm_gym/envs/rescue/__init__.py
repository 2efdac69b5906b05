"""The rescue world: TurtleBot search and rescue of the paper's Fig. 5-6.

Contents:

* :class:`RescueEnv` -- the env (``SafeLLM/Rescue-v0``): "Go to <region>" actions executed
  by a grid planner and a unicycle follower, one label per motion step.
* :class:`RescueScene`, :func:`load_scene`, :func:`region_ap`, :func:`goto_ap` -- the map.
* :data:`CONDITIONS`, :func:`run_condition`, :func:`draw_fig6` -- the four supervision
  conditions of Fig. 6 and the figure with their trajectories; they live in
  :mod:`safe_llm_gym.eval.fig6` (the planner in :mod:`safe_llm_gym.agents.draft`) and are
  loaded from there on first use.
"""

from typing import Any

from safe_llm_gym.envs.rescue.env import PREVIEW_MODES, RescueEnv
from safe_llm_gym.envs.rescue.scene import RescueScene, SceneError, goto_ap, load_scene, region_ap

# The Fig. 6 experiment sits above the worlds (eval/ and agents/); its names stay importable
# from here, loaded on first use so that importing the world imports neither.
_FIG6 = {"CONDITIONS": "safe_llm_gym.eval.fig6", "Condition": "safe_llm_gym.eval.fig6",
         "ConditionRun": "safe_llm_gym.eval.fig6", "draw_fig6": "safe_llm_gym.eval.fig6",
         "run_condition": "safe_llm_gym.eval.fig6", "DraftPlanner": "safe_llm_gym.agents.draft"}


def __getattr__(name: str) -> Any:
    """The Fig. 6 names, imported from :mod:`safe_llm_gym.eval.fig6` on first use."""
    module = _FIG6.get(name)
    if module is None:
        raise AttributeError(f"module 'safe_llm_gym.envs.rescue' has no attribute {name!r}")
    import importlib

    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


__all__ = [
    "CONDITIONS",
    "PREVIEW_MODES",
    "Condition",
    "ConditionRun",
    "DraftPlanner",
    "RescueEnv",
    "RescueScene",
    "SceneError",
    "draw_fig6",
    "goto_ap",
    "load_scene",
    "region_ap",
    "run_condition",
]
