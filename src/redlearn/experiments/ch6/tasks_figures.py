"""Fig 6.2-6.4 (:mod:`.tasks`) from the runs' tables and time series. Imports no learner,
simulator or control loop (Fig 6.3 draws the arm with an :class:`AnalyticArm` built by the
caller)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

if TYPE_CHECKING:  # annotations only: AnalyticArm loads Pinocchio
    from redlearn.robots.analytic import AnalyticArm


def fig_errors(series: dict[str, pd.DataFrame], bound: float = 0.015):
    """Fig 6.4: the end-effector error over time for each condition, the thesis's 0.015 m."""
    from redlearn.experiments.common.plotting import plt

    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    labels = {"analytic": "analytic kinematics + analytic ID",
              "lwpr": "analytic kinematics + LWPR ID (refined)"}
    for name, ts in series.items():
        ax.plot(ts.t, ts.err1, label=labels.get(name, name), lw=1)
    ax.axhline(bound, color="0.4", ls=":", lw=1, label=f"thesis: < {bound} m")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("end-effector error ‖ξ1 − ξ1†‖ (m)")
    ax.set_yscale("log")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    ax.set_title("Fig 6.4: two compatible tasks under torque control", fontsize=10)
    fig.tight_layout()
    return fig


def fig_refinement(table: pd.DataFrame, analytic_err: float):
    """Fig 6.2's claim: the end-effector error of the learnt ID after each number of refining
    movements, against the analytic ID's."""
    from redlearn.experiments.common.plotting import plt

    fig, ax = plt.subplots(figsize=(5.6, 3.6))
    for seed, g in table.groupby("seed"):
        ax.plot(g.refine_movements, g.ee_err_max, "-o", ms=3, alpha=0.7, label=f"seed {seed}")
    ax.axhline(analytic_err, color="k", ls="--", lw=1, label="analytic ID")
    ax.set_xlabel("refining movements with the analytic ID (init_D 5)")
    ax.set_ylabel("largest end-effector error (m)")
    ax.set_yscale("log")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    ax.set_title("Fig 6.2: refining the LWPR inverse dynamics along the task", fontsize=10)
    fig.tight_layout()
    return fig


CONDITION_LABELS = {
    "analytic": "analytic kinematics + analytic ID",
    "lwpr": "analytic kinematics + LWPR ID",
}


def condition_label(name: str) -> str:
    """Legend text of a Fig 6.3-6.4 condition (``kin_<reading>``: learnt kinematics)."""
    if name.startswith("kin_"):
        return f"LWPR kinematics ({name[4:]}) + LWPR ID"
    return CONDITION_LABELS.get(name, name)


def fig_stroboscope(series: dict[str, pd.DataFrame], analytic: AnalyticArm, every: float,
                    t_max: float, ee_goal: Sequence[float]):
    """Fig 6.3: the arm drawn every ``every`` s over the first ``t_max`` s of each condition
    (one panel each), darker later; the end-effector goal and the wrist's two goal lines."""
    from redlearn.experiments.common.plotting import plt

    names = list(series)
    fig, axes = plt.subplots(1, len(names), figsize=(3.2 * len(names), 3.4), squeeze=False,
                             sharex=True, sharey=True)
    reach = float(sum(analytic.arm.lengths))
    for ax, name in zip(axes[0], names, strict=True):
        ts = series[name]
        dt = float(ts.t.iloc[1] - ts.t.iloc[0]) if len(ts) > 1 else 1.0
        step = max(1, int(round(every / dt)))
        rows = ts[(ts.t <= t_max + 1e-9)].iloc[::step]
        qcols = [c for c in ts.columns if c.startswith("q") and c[1:].isdigit()]
        n = max(1, len(rows) - 1)
        for i, (_, row) in enumerate(rows.iterrows()):
            q = row[qcols].to_numpy(dtype=float)
            if not np.all(np.isfinite(q)):
                break
            pts = analytic.chain_points(q)
            ax.plot(pts[:, 0], pts[:, 1], "-", color=plt.cm.Blues(0.25 + 0.75 * i / n), lw=0.8)
        ax.plot(*ee_goal, "r+", ms=8)
        ax.set_title(condition_label(name), fontsize=8)
        ax.set_aspect("equal")
        ax.set_xlim(-reach, reach)
        ax.set_ylim(-reach, reach)
        ax.grid(alpha=0.3)
        ax.set_xlabel("x (m)")
    axes[0][0].set_ylabel("y (m)")
    fig.suptitle(f"Fig 6.3: the arm every {every:g} s over the first {t_max:g} s", fontsize=10)
    fig.tight_layout()
    return fig


def median_band(ax, runs: Sequence[pd.DataFrame], label: str, column: str = "err1") -> None:
    """One curve over seeds: the median of ``column`` over the runs (cut to the shortest) and
    the band between the smallest and largest run."""
    runs = [r for r in runs if len(r)]
    if not runs:
        return
    n = min(len(r) for r in runs)
    E = np.array([r[column].to_numpy()[:n] for r in runs])
    t = runs[0].t.to_numpy()[:n]
    line, = ax.plot(t, np.median(E, axis=0), lw=1, label=f"{label} ({len(runs)} seeds)")
    ax.fill_between(t, E.min(axis=0), E.max(axis=0), color=line.get_color(), alpha=0.2, lw=0)


def fig_errors_over_seeds(series: dict[str, Sequence[pd.DataFrame]], bound: float = 0.015):
    """Fig 6.4 over seeds: each condition's end-effector error over time, median line and the
    band between the smallest and largest seed."""
    from redlearn.experiments.common.plotting import plt

    fig, ax = plt.subplots(figsize=(6.8, 3.8))
    for name, runs in series.items():
        median_band(ax, runs, condition_label(name))
    ax.axhline(bound, color="0.4", ls=":", lw=1, label=f"thesis: < {bound} m")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("end-effector error ‖ξ1 − ξ1†‖ (m)")
    ax.set_yscale("log")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    ax.set_title("Fig 6.4: two compatible tasks under torque control, three conditions",
                 fontsize=10)
    fig.tight_layout()
    return fig
