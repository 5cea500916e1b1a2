"""The figure the thesis could not make (issue 28 §5): what each learner and exploration needs to
reach a criterion, against the number of degrees of freedom.

From the rows of ``scaling.csv`` (:mod:`redlearn.experiments.ch7.scaling`), per run the first
budget from which the criterion holds at every larger budget too (e.g. ``median_error_m <=
0.01``, the issue's; or ``reached_fraction >= 0.9``) and the learning time spent by then; the
figure plots their means over seeds against the body's joints, log scale, one line per
(learner, exploration).
"""

from __future__ import annotations

import operator
from pathlib import Path

import numpy as np
import pandas as pd

RUN_KEYS = ["dof", "learner", "exploration", "seed"]
_OPS = {"<=": operator.le, ">=": operator.ge}


def to_criterion(rows: pd.DataFrame, column: str = "median_error_m", op: str = "<=",
                 threshold: float = 0.01) -> pd.DataFrame:
    """Per run, the first budget (``samples``) from which ``column op threshold`` holds at
    every larger budget too, and its ``learn_seconds``; NaN for a run whose last budget does
    not meet it (a run that meets it once and loses it again has not met it there)."""
    if op not in _OPS:
        raise ValueError(f"op must be one of {sorted(_OPS)}, got {op!r}")
    out = []
    for key, run in rows.sort_values("samples").groupby(RUN_KEYS, sort=True):
        ok = _OPS[op](run[column], threshold).to_numpy()
        holds = np.flip(np.logical_and.accumulate(np.flip(ok)))  # ok here and at every later
        first = run.iloc[int(np.argmax(holds))] if holds.any() else None
        out.append(dict(zip(RUN_KEYS, key, strict=True),
                        samples=float(first.samples) if first is not None else np.nan,
                        learn_seconds=float(first.learn_seconds) if first is not None
                        else np.nan))
    return pd.DataFrame(out, columns=RUN_KEYS + ["samples", "learn_seconds"])


def scaling_figure(rows: pd.DataFrame, stem: str | Path, column: str = "median_error_m",
                   op: str = "<=", threshold: float = 0.01) -> list[Path]:
    """``stem.png`` and ``stem.pdf``: samples and learning time to the criterion against the
    number of joints, per learner and exploration (mean over the seeds that met it; a run
    that never met it within its budgets leaves its point out, and the legend says how many
    runs met it out of how many; the analytic baseline, which learns nothing, is not drawn)."""
    from redlearn.experiments.common.plotting import plt, save_figure

    crit = to_criterion(rows[rows.learner != "analytic"], column, op, threshold)  # 0 samples
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharex=True)
    for (learner, exploration), g in crit.groupby(["learner", "exploration"], sort=True):
        stats = g.groupby("dof").agg(samples=("samples", "mean"), seconds=("learn_seconds", "mean"),
                                     met=("samples", "count"), runs=("seed", "count"))
        label = f"{learner}, {exploration} ({int(stats.met.sum())}/{int(stats.runs.sum())} met)"
        axes[0].plot(stats.index, stats.samples, "o-", label=label)
        axes[1].plot(stats.index, stats.seconds, "o-", label=label)
    for ax, name in zip(axes, ("samples", "learning time (s)"), strict=True):
        ax.set_yscale("log")
        ax.set_xlabel("degrees of freedom")
        ax.set_ylabel(name)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle(f"What each learner needs as the robot grows (§7.2.2: beyond 10 DOF), to "
                 f"{column} {op} {threshold:g}")
    fig.tight_layout()
    return save_figure(fig, stem)


def summarise(run_csvs: list[str], criterion: dict, scaling_csv: str | Path,
              criterion_csv: str | Path, stem: str | Path) -> pd.DataFrame:
    """The ``ch7`` stage's summary: every run's rows in ``scaling.csv`` (sorted), the samples
    and learning time to ``criterion`` (``{column, op, threshold}``) per run, and the figure."""
    rows = pd.concat([pd.read_csv(p) for p in sorted(run_csvs)], ignore_index=True)
    rows = rows.sort_values(RUN_KEYS + ["samples"], kind="stable").reset_index(drop=True)
    rows.to_csv(scaling_csv, index=False)
    crit = to_criterion(rows, criterion["column"], criterion["op"], float(criterion["threshold"]))
    crit.to_csv(criterion_csv, index=False)
    scaling_figure(rows, stem, criterion["column"], criterion["op"],
                   float(criterion["threshold"]))
    return rows
