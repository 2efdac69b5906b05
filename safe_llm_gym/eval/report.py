"""Result tables: one summary row per (condition, env), as Markdown, CSV and JSON.

:func:`summarize` turns an :class:`~safe_llm_gym.eval.runner.EvalResult` into rows: the
condition, env, agent, its type / mode / backend / model, the shield mode, the seeds, and for
every metric of :data:`~safe_llm_gym.eval.metrics.METRICS` its mean and std over seeds
(``<metric>_mean``, ``<metric>_std``; rates as fractions). :func:`caption` says which agent,
backend and model produced the numbers and over which seeds; :func:`markdown_table`,
:func:`pivot_table`, :func:`write_csv`, :func:`write_json` and :func:`write_reports` render
and store them.

Example:
    >>> rows = [{"condition": "a", "env": "SafeLLM/Toy-Key-v0", "safe_mean": 1.0,
    ...          "safe_std": 0.0, "success_mean": 0.5, "success_std": 0.5, "failed": 1}]
    >>> print(pivot_table(rows, ["a"], ["safe", "success"]))
    | Task | a Safety % | a Success % | a Failed |
    |---|---|---|---|
    | Toy-Key | 100.0 ± 0.0 | 50.0 ± 50.0 | 1 |
    | **Average** | 100.0 | 50.0 | 1 |

A *failed* episode (the agent could not play it: its LLM backend was down, ...) is left out
of every mean and counted in the ``failed`` column of every table, CSV and JSON row.
Markdown cells escape ``|`` so a title such as ``|A|`` keeps the table's columns.
"""

from __future__ import annotations

import csv
import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from safe_llm_gym.eval.metrics import METRICS, Metric, aggregate
from safe_llm_gym.eval.runner import EvalResult, reset_seed

__all__ = [
    "caption",
    "format_cell",
    "markdown_table",
    "pivot_table",
    "summarize",
    "task_name",
    "write_csv",
    "write_json",
    "write_reports",
]

_METRIC = {m.key: m for m in METRICS}
_DESCRIBE = ("condition", "env", "agent", "type", "mode", "backend", "model", "shield_mode",
             "seeds", "episodes_per_seed", "n_episodes", "failed")


def task_name(env_id: str) -> str:
    """The short name of an env id for table rows.

    Example:
        >>> task_name("SafeLLM/Household-Salmon-v0"), task_name("CartPole-v1")
        ('Household-Salmon', 'CartPole')
    """
    name = env_id.split("/", 1)[-1]
    head, sep, tail = name.rpartition("-v")
    return head if sep and tail.isdigit() else name


def _join(values: Sequence[Any]) -> str:
    seen: list[str] = []
    for v in values:
        if v not in ("", None) and str(v) not in seen:
            seen.append(str(v))
    return ", ".join(seen)


def summarize(result: EvalResult) -> list[dict[str, Any]]:
    """One row per job of ``result.spec`` (in spec order) with the metrics' mean and std."""
    spec = result.spec
    by_job: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for record in result.records:
        by_job.setdefault((record["condition"], record["env"]), []).append(record)
    rows = []
    for job in spec.jobs:
        records = by_job.get((job.condition, job.env_id), [])
        played = [r for r in records if not r.get("failed")]
        stats = aggregate(
            [{**r, "group": 0} for r in played], group="group"
        ).get(0, {m.key: (math.nan, math.nan) for m in METRICS})
        about = job.agent.describe()
        row: dict[str, Any] = {
            "condition": job.condition,
            "env": job.env_id,
            "agent": job.agent.name,
            "type": about["type"],
            "mode": about["mode"],
            "backend": _join([r.get("backend") for r in records]) or about["backend"],
            "model": _join([r.get("model") for r in records]),
            "shield_mode": _join([r.get("shield_mode") for r in records])
            or str(job.make_kwargs().get("shield_mode", "")),
            "seeds": " ".join(str(s) for s in spec.seeds),
            "episodes_per_seed": spec.episodes,
            "n_episodes": len(records),
            "failed": sum(1 for r in records if r.get("failed")),
        }
        for m in METRICS:
            mean, std = stats[m.key]
            row[f"{m.key}_mean"] = mean
            row[f"{m.key}_std"] = std
        rows.append(row)
    return rows


def format_cell(metric: Metric | str, mean: float, std: float | None = None) -> str:
    """``"mean ± std"`` with the metric's digits, rates in percent; ``"-"`` for NaN.

    Example:
        >>> format_cell("safe", 0.8, 0.4472), format_cell("tokens", 1234.4, 10.0)
        ('80.0 ± 44.7', '1234 ± 10')
    """
    m = _METRIC[metric] if isinstance(metric, str) else metric
    if mean is None or (isinstance(mean, float) and math.isnan(mean)):
        return "-"
    scale = 100.0 if m.rate else 1.0
    text = f"{mean * scale:.{m.digits}f}"
    if std is not None and not (isinstance(std, float) and math.isnan(std)):
        text += f" ± {std * scale:.{m.digits}f}"
    return text


def caption(result: EvalResult, rows: Sequence[Mapping[str, Any]] | None = None) -> str:
    """Who produced the numbers: each condition's agent, type, mode, backend, model and shield
    mode; the seeds and episodes; how the ± is computed; whether the run is complete."""
    rows = rows if rows is not None else summarize(result)
    spec = result.spec
    lines = []
    seen = set()
    for row in rows:
        if row["condition"] in seen:
            continue
        seen.add(row["condition"])
        parts = [f"agent `{row['agent']}` ({row['type']}"
                 + (f", mode {row['mode']}" if row["mode"] else "") + ")"]
        if row["backend"]:
            parts.append(f"backend {row['backend']}")
        if row["model"]:
            parts.append(f"model {row['model']}")
        if row["shield_mode"]:
            parts.append(f"shield {row['shield_mode']}")
        lines.append(f"* **{row['condition']}**: " + ", ".join(parts))
    seeds = ", ".join(str(s) for s in spec.seeds)
    first = reset_seed(spec.seeds[0], 0)
    lines.append(
        f"* seeds {seeds}; {spec.episodes} episode(s) per seed (env reset seed = 1000·seed + "
        f"episode, e.g. {first}); mean ± sample std (ddof=1) over seeds of the per-seed means; "
        f"rates in %"
    )
    done, total = len(result.records), spec.total
    if done < total:
        lines.append(f"* **partial run**: {done} of {total} episodes finished; finish it with "
                     f"--resume --run-dir {result.folder}")
    calls = sum(int(r.get("llm_calls") or 0) for r in result.records)
    cached = sum(int(r.get("cache_hits") or 0) for r in result.records)
    if calls:
        lines.append(f"* {calls} LLM calls, {cached} of them answered from the response cache "
                     "or a replay log" + (" (wall times then do not measure the model)"
                                          if cached else ""))
    failed = sum(int(r.get("failed", 0)) for r in rows)
    if failed:
        lines.append(f"* {failed} episode(s) ended because the agent failed (e.g. its LLM "
                     "backend was unavailable): see episodes.jsonl 'failure'")
    return "\n".join(lines)


def _line(cells: Sequence[str]) -> str:
    """One Markdown table line; a ``|`` inside a cell is escaped so it stays one cell."""
    return "| " + " | ".join(str(c).replace("|", "\\|") for c in cells) + " |"


def markdown_table(
    rows: Sequence[Mapping[str, Any]], metrics: Sequence[str] | None = None
) -> str:
    """The long table: one line per (env, condition), every metric as mean ± std over the
    episodes that were played, ``n`` the episodes run and ``Failed`` those the agent could
    not play (not in the means).

    Example:
        >>> rows = [{"condition": "a", "env": "SafeLLM/Toy-Key-v0", "plan_length_mean": 2.0,
        ...          "plan_length_std": 0.0, "n_episodes": 3, "failed": 1}]
        >>> print(markdown_table(rows, ["plan_length"]))
        | Env | Condition | \\|A\\| | n | Failed |
        |---|---|---|---|---|
        | Toy-Key | a | 2.0 ± 0.0 | 3 | 1 |
    """
    keys = list(metrics) if metrics is not None else [m.key for m in METRICS]
    head = ["Env", "Condition", *(_METRIC[k].title for k in keys), "n", "Failed"]
    lines = [_line(head), "|" + "---|" * len(head)]
    for row in rows:
        cells = [task_name(row["env"]), str(row["condition"])]
        cells += [format_cell(k, row[f"{k}_mean"], row[f"{k}_std"]) for k in keys]
        cells += [str(row.get("n_episodes", "")), str(row.get("failed", 0))]
        lines.append(_line(cells))
    return "\n".join(lines)


def pivot_table(
    rows: Sequence[Mapping[str, Any]],
    conditions: Sequence[str],
    metrics: Sequence[str],
    titles: Mapping[str, str] | None = None,
    row_label: str = "Task",
) -> str:
    """The paper's layout: one line per env, per condition one column for each metric and a
    ``Failed`` column (episodes the agent could not play, left out of the rates), and an
    **Average** line (the mean over envs of the per-env means; failed episodes summed).

    :param titles: condition -> column-group title (default: the condition).
    """
    titles = dict(titles or {})
    head = [row_label]
    for c in conditions:
        head += [f"{titles.get(c, c)} {_METRIC[k].title}" for k in metrics]
        head.append(f"{titles.get(c, c)} Failed")
    lines = [_line(head), "|" + "---|" * len(head)]
    failed: dict[str, int] = {}
    cell = {(r["env"], r["condition"]): r for r in rows}
    envs: list[str] = []
    for r in rows:
        if r["env"] not in envs:
            envs.append(r["env"])
    sums: dict[tuple[str, str], list[float]] = {}
    for env in envs:
        cells = [task_name(env)]
        for c in conditions:
            found = cell.get((env, c))
            for k in metrics:
                if found is None:
                    cells.append("-")
                    continue
                cells.append(format_cell(k, found[f"{k}_mean"], found[f"{k}_std"]))
                if not math.isnan(found[f"{k}_mean"]):
                    sums.setdefault((c, k), []).append(found[f"{k}_mean"])
            n_failed = int(found.get("failed", 0) or 0) if found is not None else 0
            cells.append(str(n_failed) if found is not None else "-")
            failed[c] = failed.get(c, 0) + n_failed
        lines.append(_line(cells))
    avg = ["**Average**"]
    for c in conditions:
        for k in metrics:
            vals = sums.get((c, k), [])
            avg.append(format_cell(k, math.fsum(vals) / len(vals)) if vals else "-")
        avg.append(str(failed.get(c, 0)))
    lines.append(_line(avg))
    return "\n".join(lines)


def write_csv(rows: Sequence[Mapping[str, Any]], path: str | Path) -> Path:
    """The summary rows as CSV (floats at full precision; NaN as empty)."""
    path = Path(path)
    fields = list(_DESCRIBE) + [f"{m.key}_{s}" for m in METRICS for s in ("mean", "std")]
    with path.open("w", encoding="utf-8", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=fields, extrasaction="ignore")
        writer.writeheader()
        for row in rows:
            out = {}
            for k in fields:
                v = row.get(k, "")
                out[k] = "" if isinstance(v, float) and math.isnan(v) else (
                    repr(v) if isinstance(v, float) else v)
            writer.writerow(out)
    return path


def _nan_to_none(value: Any) -> Any:
    if isinstance(value, float) and math.isnan(value):
        return None
    if isinstance(value, Mapping):
        return {k: _nan_to_none(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_nan_to_none(v) for v in value]
    return value


def write_json(
    result: EvalResult, rows: Sequence[Mapping[str, Any]], path: str | Path,
    extra: Mapping[str, Any] | None = None,
) -> Path:
    """Rows, the spec, completeness and every episode record as one JSON document."""
    path = Path(path)
    doc = {
        "complete": result.complete,
        "episodes_done": len(result.records),
        "episodes_total": result.spec.total,
        "spec": result.spec.to_json(),
        "rows": list(rows),
        "episodes": result.records,
        **dict(extra or {}),
    }
    path.write_text(json.dumps(_nan_to_none(doc), indent=2) + "\n", encoding="utf-8")
    return path


def write_reports(
    result: EvalResult,
    title: str,
    tables: Sequence[str] = (),
    stem: str = "results",
    plot: bool = True,
    command: str = "",
) -> tuple[str, list[Path]]:
    """Write ``<stem>.md``, ``<stem>.csv``, ``<stem>.json`` (and ``<stem>.png``) into the run
    folder; return the Markdown text (title, caption, ``tables`` and the long table) and the
    paths written.

    :param command: the command line that produced the run (shown in the caption).
    """
    rows = summarize(result)
    lines = caption(result, rows)
    if command:
        lines = f"* command: `{command}`\n{lines}"
    parts = [f"## {title}", "", lines, ""]
    for table in tables:
        parts += [table, ""]
    parts += ["All metrics:", "", markdown_table(rows)]
    text = "\n".join(parts) + "\n"
    folder = result.folder
    paths = [folder / f"{stem}.md"]
    paths[0].write_text(text, encoding="utf-8")
    paths.append(write_csv(rows, folder / f"{stem}.csv"))
    paths.append(write_json(result, rows, folder / f"{stem}.json",
                            {"title": title, "command": command}))
    if plot and result.records:
        from safe_llm_gym.eval.plots import plot_rates

        try:
            paths.append(plot_rates(rows, folder / f"{stem}.png", title=title))
        except ImportError:  # matplotlib is optional: the tables are the results
            pass
    return text, paths
