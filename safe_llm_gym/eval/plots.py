"""Bar charts of the result rows (matplotlib's Agg canvas: no display, no pyplot state).

Contents: :func:`plot_rates` -- safety, success and Exec rates per env and condition, with the
std over seeds as error bars (clipped to [0, 100] %), into a PNG.

Example:
    >>> import tempfile, pathlib
    >>> rows = [{"condition": "a", "env": "SafeLLM/Toy-Key-v0", "safe_mean": 1.0,
    ...          "safe_std": 0.0, "success_mean": 0.5, "success_std": 0.1,
    ...          "exec_mean": 0.9, "exec_std": 0.0}]
    >>> out = plot_rates(rows, pathlib.Path(tempfile.mkdtemp()) / "r.png")
    >>> out.read_bytes()[:4] == b"\\x89PNG"
    True
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

__all__ = ["plot_rates"]

_TITLES = {"safe": "Safety rate", "success": "Success rate", "exec": "Executability"}


def plot_rates(
    rows: Sequence[Mapping[str, Any]],
    path: str | Path,
    metrics: Sequence[str] = ("safe", "success", "exec"),
    title: str = "",
) -> Path:
    """One panel per metric; in each, grouped bars: envs on the x axis, one bar per condition.

    :param rows: summary rows (:func:`safe_llm_gym.eval.report.summarize`).
    :param path: the PNG to write (its folder must exist).
    :return: ``path``.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from safe_llm_gym.eval.report import task_name

    envs: list[str] = []
    conditions: list[str] = []
    for r in rows:
        if r["env"] not in envs:
            envs.append(r["env"])
        if r["condition"] not in conditions:
            conditions.append(r["condition"])
    cell = {(r["env"], r["condition"]): r for r in rows}
    width = 0.8 / max(len(conditions), 1)
    # one panel per metric, stacked: the width grows with the envs only (capped), so a
    # table of eight tasks is about 1000 x 900 pixels with readable text
    fig_w = min(14.0, max(6.0, 2.0 + 0.9 * len(envs) * max(1, len(conditions)) ** 0.5))
    fig = Figure(figsize=(fig_w, 0.8 + 2.5 * len(metrics)), dpi=100)
    FigureCanvasAgg(fig)
    axes = fig.subplots(len(metrics), 1, squeeze=False, sharex=True)[:, 0]
    for ax, key in zip(axes, metrics, strict=True):
        for j, cond in enumerate(conditions):
            xs, ys, lo, hi = [], [], [], []
            for i, env in enumerate(envs):
                found = cell.get((env, cond))
                mean = float(found.get(f"{key}_mean", math.nan)) if found else math.nan
                std = float(found.get(f"{key}_std", math.nan)) if found else math.nan
                if math.isnan(mean):
                    continue
                xs.append(i - 0.4 + width * (j + 0.5))
                spread = 0.0 if math.isnan(std) else 100 * std
                ys.append(100 * mean)
                lo.append(min(spread, 100 * mean))  # a rate's bar stays inside [0, 100]
                hi.append(min(spread, 100 - 100 * mean))
            ax.bar(xs, ys, width=width * 0.95, yerr=[lo, hi], capsize=2, label=cond)
        ax.set_title(_TITLES.get(key, key), fontsize=12)
        ax.set_xticks(range(len(envs)))
        ax.set_xticklabels([task_name(e).split("-", 1)[-1] for e in envs], rotation=30,
                           ha="right", fontsize=10)
        ax.set_ylim(0, 105)
        ax.set_ylabel("%", fontsize=10)
        ax.tick_params(axis="y", labelsize=9)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="upper right", ncol=max(1, min(len(labels), 4)),
               fontsize=10, frameon=False)
    if title:
        fig.suptitle(title, fontsize=12, x=0.01, ha="left")
    fig.tight_layout(rect=(0.0, 0.0, 1.0, 0.95))
    out = Path(path)
    fig.savefig(out)
    return out
