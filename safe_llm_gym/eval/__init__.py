"""Evaluation: episode runner, metrics, tables, plots and the paper's experiments.

Contents:

* :mod:`~safe_llm_gym.eval.metrics` -- per-episode metrics (docs/design.md §6) from a step trace;
  mean ± std over seeds.
* :mod:`~safe_llm_gym.eval.agents` -- agent references (``agents/*.yaml`` names or files) ->
  policies.
* :mod:`~safe_llm_gym.eval.runner` -- :func:`run_eval`: agents × envs × seeds × episodes,
  per-step JSONL traces, results written as each episode ends, ``resume``.
* :mod:`~safe_llm_gym.eval.executors` -- where the episodes run: in process (default), local
  processes (``--workers N``) or Ray actors (``--executor ray``).
* :mod:`~safe_llm_gym.eval.report` -- Markdown / CSV / JSON tables and captions.
* :mod:`~safe_llm_gym.eval.plots` -- bar charts (matplotlib, Agg backend).
* :mod:`~safe_llm_gym.eval.tables` -- the paper's Table I and Table II layouts.
* :mod:`~safe_llm_gym.eval.lint` -- diagnostics of a rule file against an env.
* :mod:`~safe_llm_gym.eval.fig6` -- the rescue world's four supervision conditions of Fig. 6
  and the figure.
* :mod:`~safe_llm_gym.eval.errors` -- :class:`RunFolderError`, :class:`WorkerLost`,
  :class:`ExecutorUnavailable`.

The commands that run them (``eval``, ``table1``, ``table2``, ``fig6``, ``lint``) are in
:mod:`safe_llm_gym.cli`.
"""

from __future__ import annotations

import importlib
from typing import Any

_EXPORTS = {
    "AgentSpec": "agents",
    "make_policy": "agents",
    "resolve_agent": "agents",
    "METRICS": "metrics",
    "aggregate": "metrics",
    "episode_metrics": "metrics",
    "EvalResult": "runner",
    "EvalSpec": "runner",
    "Job": "runner",
    "load_result": "runner",
    "run_episode": "runner",
    "run_eval": "runner",
}


def __getattr__(name: str) -> Any:
    """Load the public names on first use, so that the ``safe-llm-gym`` command line
    (:mod:`safe_llm_gym.cli`) imports without gymnasium and numpy."""
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'safe_llm_gym.eval' has no attribute {name!r}")
    value = getattr(importlib.import_module(f"safe_llm_gym.eval.{module}"), name)
    globals()[name] = value
    return value


__all__ = [
    "METRICS",
    "AgentSpec",
    "EvalResult",
    "EvalSpec",
    "Job",
    "aggregate",
    "episode_metrics",
    "load_result",
    "make_policy",
    "resolve_agent",
    "run_episode",
    "run_eval",
]
