"""safe-llm-gym: Gymnasium environments and wrappers with an LTL safety shield.

Sub-packages, in dependency order:

* :mod:`safe_llm_gym.ltl` -- the formal core: LTL formulas, Büchi automata, LTL3 monitors.
* :mod:`safe_llm_gym.catalog` -- the YAML catalogs (env, agent and scene entries) and the
  YAML loader that remembers source locations.
* :mod:`safe_llm_gym.shield` -- constraints, the supervisor (CheckSafety, FindObstacle), wrappers.
* :mod:`safe_llm_gym.envs` -- environments and their ``gym.make`` registration.
* :mod:`safe_llm_gym.motion` -- motion planners that honour obstacle regions.
* :mod:`safe_llm_gym.agents` -- policies: LLM planners, RL adapters, the search planner.
* :mod:`safe_llm_gym.eval` -- episode runner, metrics, tables and plots.

``import safe_llm_gym`` registers the catalog's env ids (``SafeLLM/...``) with Gymnasium
without importing it: at once when gymnasium is already imported, else right after the first
``import gymnasium`` (a one-shot import hook). So ``gym.make("SafeLLM/Toy-Fetch-v0")`` works
after ``import safe_llm_gym`` in either order, and ``import safe_llm_gym.ltl`` (which runs this
file first) still imports no gymnasium. The registry entries are lazy: a world's module is
imported only when ``gym.make`` builds it.

Example:
    >>> import gymnasium as gym
    >>> gym.spec("SafeLLM/Toy-Fetch-v0").entry_point
    'safe_llm_gym.envs.registration:make_env'
"""

from __future__ import annotations

import sys
import warnings
from collections.abc import Sequence
from importlib.abc import MetaPathFinder
from importlib.machinery import ModuleSpec
from types import ModuleType
from typing import Any

__version__ = "0.1.0"
__all__ = ["__version__"]


def _register_envs() -> None:
    """Import :mod:`safe_llm_gym.envs` (which registers the catalog), unless it is imported
    or being imported already (then it registers, or has registered, by itself)."""
    if "safe_llm_gym.envs" in sys.modules:
        return
    try:
        import safe_llm_gym.envs  # noqa: F401
    except Exception as err:  # a broken catalog must not break ``import gymnasium``
        warnings.warn(
            f"safe-llm-gym could not register its envs ({type(err).__name__}: {err}); "
            "import safe_llm_gym.envs to see the full error",
            RuntimeWarning,
            stacklevel=2,
        )


class _AfterGymnasium(MetaPathFinder):
    """Import hook: runs :func:`_register_envs` right after gymnasium's ``__init__`` has run,
    then leaves ``sys.meta_path`` (a ``find_spec`` that is not followed by an import, such as
    a library checking whether gymnasium is installed, leaves it in place)."""

    def find_spec(
        self, fullname: str, path: Sequence[str] | None, target: ModuleType | None = None
    ) -> ModuleSpec | None:
        if fullname != "gymnasium":
            return None
        spec = None
        for finder in sys.meta_path:
            if finder is not self and hasattr(finder, "find_spec"):
                spec = finder.find_spec(fullname, path, target)
                if spec is not None:
                    break
        loader: Any = spec.loader if spec is not None else None
        if loader is None or not hasattr(loader, "exec_module"):
            return spec
        run = loader.exec_module

        def exec_module(module: ModuleType) -> None:
            run(module)
            if self in sys.meta_path:
                sys.meta_path.remove(self)
            _register_envs()

        loader.exec_module = exec_module
        return spec


if "gymnasium" in sys.modules:
    _register_envs()
elif not any(isinstance(f, _AfterGymnasium) for f in sys.meta_path):
    sys.meta_path.insert(0, _AfterGymnasium())
