"""Collect the per-run metrics files of all chapters into one table and one summary.

A per-run file (one per chapter, case, model and seed) is written by the chapter's rules::

    {"chapter": 4, "case": "under", "model": "analytic", "seed": 0,
     "metrics": {"ch4.under.analytic.reach_err_max": {"value": 0.0099, "unit": "m"}, ...}}

Metric ids start with ``ch<chapter>.<case>.<model>.``. A ``value`` of ``null`` (or NaN) means
the run could not measure it; it is kept as NaN, never dropped or replaced.

:func:`aggregate` gives ``{id: {mean, std, n, unit}}`` (``std`` with ddof=1 when n > 1, else
0.0) and the long table of every run value (columns :data:`RUN_COLUMNS`).
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from redlearn.atomic import write_text, write_together

__all__ = [
    "RUN_COLUMNS",
    "MetricsFormatError",
    "load_run",
    "runs_table",
    "summarise",
    "aggregate",
    "write_summary",
    "read_summary",
    "write_aggregate",
    "read_runs",
]

RUN_COLUMNS = ["metric_id", "chapter", "case", "model", "seed", "value", "unit"]


class MetricsFormatError(ValueError):
    """A per-run metrics file does not follow the documented format."""


def _as_float(value: Any, where: str) -> float:
    if value is None:
        return math.nan
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise MetricsFormatError(f"{where}: value must be a number or null, got {value!r}")
    return float(value)


def load_run(path: str | Path) -> list[dict[str, Any]]:
    """Rows (one per metric) of a per-run metrics file, checked against the format."""
    path = Path(path)
    with open(path, encoding="utf-8") as fh:
        data = json.load(fh)
    if not isinstance(data, dict):
        raise MetricsFormatError(f"{path}: top level must be an object")
    for key, kind in (("chapter", int), ("case", str), ("model", str), ("seed", int)):
        if not isinstance(data.get(key), kind) or isinstance(data.get(key), bool):
            raise MetricsFormatError(f"{path}: '{key}' must be a {kind.__name__}")
    metrics = data.get("metrics")
    if not isinstance(metrics, dict) or not metrics:
        raise MetricsFormatError(f"{path}: 'metrics' must be a non-empty object")
    prefix = f"ch{data['chapter']}.{data['case']}.{data['model']}."
    rows = []
    for metric_id, entry in metrics.items():
        where = f"{path}: metric '{metric_id}'"
        if not metric_id.startswith(prefix):
            raise MetricsFormatError(f"{where}: id must start with '{prefix}'")
        if not isinstance(entry, dict) or "value" not in entry or "unit" not in entry:
            raise MetricsFormatError(f"{where}: expected {{'value': ..., 'unit': ...}}")
        if not isinstance(entry["unit"], str):
            raise MetricsFormatError(f"{where}: unit must be a string")
        rows.append(
            {
                "metric_id": metric_id,
                "chapter": data["chapter"],
                "case": data["case"],
                "model": data["model"],
                "seed": data["seed"],
                "value": _as_float(entry["value"], where),
                "unit": entry["unit"],
            }
        )
    return rows


def runs_table(paths: Iterable[str | Path]) -> pd.DataFrame:
    """Long table of every run value; a metric given twice for the same seed is an error."""
    rows = [row for path in paths for row in load_run(path)]
    table = pd.DataFrame(rows, columns=RUN_COLUMNS)
    dup = table.duplicated(subset=["metric_id", "seed"], keep=False)
    if dup.any():
        pairs = sorted({(r.metric_id, r.seed) for r in table[dup].itertuples()})
        raise MetricsFormatError(f"metric given more than once for a seed: {pairs}")
    return table.sort_values(["chapter", "case", "model", "metric_id", "seed"], ignore_index=True)


def summarise(values: Iterable[float]) -> tuple[float, float, int]:
    """Mean, sample standard deviation (ddof=1, 0.0 for a single run) and count."""
    arr = np.asarray(list(values), dtype=float)
    n = int(arr.size)
    if n == 0:
        return math.nan, math.nan, 0
    mean = float(np.mean(arr))
    std = float(np.std(arr, ddof=1)) if n > 1 else 0.0
    return mean, std, n


def aggregate(table: pd.DataFrame) -> dict[str, dict[str, Any]]:
    """``{metric_id: {mean, std, n, unit}}``; runs disagreeing on the unit are an error."""
    summary: dict[str, dict[str, Any]] = {}
    for metric_id, group in table.groupby("metric_id", sort=True):
        units = sorted(set(group["unit"]))
        if len(units) != 1:
            raise MetricsFormatError(f"metric '{metric_id}' has several units: {units}")
        mean, std, n = summarise(group["value"])
        summary[str(metric_id)] = {"mean": mean, "std": std, "n": n, "unit": units[0]}
    return summary


def _json_safe(x: Any) -> Any:
    if isinstance(x, float) and not math.isfinite(x):
        return None if math.isnan(x) else str(x)
    return x


def write_summary(summary: dict[str, dict[str, Any]], path: str | Path) -> None:
    """Write the summary as standard JSON (NaN as null)."""
    write_text(path, _summary_text(summary))


def _summary_text(summary: dict[str, dict[str, Any]]) -> str:
    safe = {k: {f: _json_safe(v) for f, v in entry.items()} for k, entry in summary.items()}
    return json.dumps(safe, indent=2, sort_keys=True) + "\n"


def read_summary(path: str | Path) -> dict[str, dict[str, Any]]:
    """Read a summary written by :func:`write_summary` (null back to NaN)."""
    with open(path, encoding="utf-8") as fh:
        data = json.load(fh)
    for entry in data.values():
        for field in ("mean", "std"):
            if entry.get(field) is None:
                entry[field] = math.nan
            elif isinstance(entry[field], str):
                entry[field] = float(entry[field])
    return data


def read_runs(path: str | Path) -> pd.DataFrame:
    """Read ``metrics_runs.csv`` back with its column types (empty value cells are NaN)."""
    dtypes = {"metric_id": str, "chapter": int, "case": str, "model": str, "seed": int,
              "value": float, "unit": str}
    table = pd.read_csv(path, dtype=dtypes, keep_default_na=False, na_values={"value": [""]})
    missing = [c for c in RUN_COLUMNS if c not in table.columns]
    if missing:
        raise MetricsFormatError(f"{path}: missing columns {missing}")
    return table


def write_aggregate(
    run_files: Iterable[str | Path], summary_path: str | Path, runs_csv: str | Path
) -> dict[str, dict[str, Any]]:
    """Read the per-run files, write ``metrics.json`` and ``metrics_runs.csv``; return summary."""
    if isinstance(run_files, str | Path):
        run_files = [run_files]
    table = runs_table(run_files)
    summary = aggregate(table)
    write_together({summary_path: _summary_text(summary).encode(),
                    runs_csv: table.to_csv(index=False, float_format="%.17g").encode()})
    return summary
