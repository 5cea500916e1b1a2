"""Chapter 6's figures across readings and learners (issue 26): Fig 6.1 with every learner beside
LWPR, Fig 6.2 and 6.4 with every reading, Fig 6.5-6.6 with every learner beside XCSF."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd

from redlearn.experiments.ch6.tasks_figures import median_band
from redlearn.metrics import mean_std_by


def id_summary(curves: Sequence[pd.DataFrame]) -> pd.DataFrame:
    """Mean and std over trials of a learner's Fig 6.1 curves (NMAE, NMSE per torque)."""
    cols = [c for c in curves[0].columns if c.startswith(("nmae_tau", "nmse_tau"))]
    return mean_std_by(list(curves), "n_samples", cols, "n_trials")


def fig_learners_id(summaries: Mapping[str, pd.DataFrame], labels: Mapping[str, str]):
    """Fig 6.1 for every learner: the NMAE of τ̂1 (the thesis's formula) and the NMSE of each
    torque against the random samples, mean ± std over trials."""
    from redlearn.experiments.common.plotting import plt

    fig, axes = plt.subplots(1, 4, figsize=(14.0, 3.6))
    cols = [("nmae_tau1", "NMAE of τ1 (Fig 6.1's formula)")] + [
        (f"nmse_tau{j}", f"NMSE of τ{j}") for j in (1, 2, 3)]
    for ax, (col, title) in zip(axes, cols, strict=True):
        for name, s in summaries.items():
            if f"{col}_mean" not in s:
                continue
            m, sd = s[f"{col}_mean"].to_numpy(), s[f"{col}_std"].to_numpy()
            line, = ax.plot(s.n_samples, m, lw=1.1, label=labels.get(name, name))
            ax.fill_between(s.n_samples, np.maximum(m - sd, 1e-9), m + sd,
                            color=line.get_color(), alpha=0.15, lw=0)
        ax.set_yscale("log")
        ax.set_xlabel("random samples")
        ax.set_title(title, fontsize=9)
        ax.grid(alpha=0.3, which="both")
    axes[0].axhline(0.4, color="0.4", ls=":", lw=1, label="thesis: ≈ 0.4")
    axes[0].legend(fontsize=6)
    fig.suptitle("Fig 6.1 with every learner: the inverse dynamics from i.i.d. random states",
                 fontsize=10)
    fig.tight_layout()
    return fig


def fig_readings_refinement(tables: Mapping[str, pd.DataFrame], analytic_err: float,
                            labels: Mapping[str, str], bound: float = 0.015):
    """Fig 6.2 for every reading: the largest end-effector error of the test after each count
    of refining movements (median over seeds, band from the smallest to the largest)."""
    from redlearn.experiments.common.plotting import plt

    fig, ax = plt.subplots(figsize=(7.6, 4.2))
    for name, t in tables.items():
        g = t.groupby("refine_movements").ee_err_max
        med, lo, hi = g.median(), g.min(), g.max()
        line, = ax.plot(med.index, med.to_numpy(), "-o", ms=3, lw=1,
                        label=f"{name}: {labels.get(name, name)}")
        ax.fill_between(med.index, lo.to_numpy(), hi.to_numpy(), color=line.get_color(),
                        alpha=0.12, lw=0)
    ax.axhline(analytic_err, color="k", ls="--", lw=1, label="analytic ID")
    ax.axhline(bound, color="0.4", ls=":", lw=1, label=f"thesis: < {bound} m")
    ax.set_xscale("symlog", linthresh=1.0)
    ax.set_yscale("log")
    ax.set_xlabel("refining movements with the analytic ID")
    ax.set_ylabel("largest end-effector error of the test (m)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=6, loc="center left", bbox_to_anchor=(1.0, 0.5))
    ax.set_title("Fig 6.2 with every reading and learner", fontsize=10)
    fig.tight_layout()
    return fig


def fig_readings_errors(series: Mapping[str, Sequence[pd.DataFrame]], labels: Mapping[str, str],
                        bound: float = 0.015):
    """Fig 6.4 for every reading: the end-effector error over time of the most refined model's
    test (median over seeds, band from the smallest to the largest)."""
    from redlearn.experiments.common.plotting import plt

    fig, ax = plt.subplots(figsize=(7.6, 4.2))
    for name, runs in series.items():
        median_band(ax, runs, f"{name}: {labels.get(name, name)}")
    ax.axhline(bound, color="0.4", ls=":", lw=1, label=f"thesis: < {bound} m")
    ax.set_yscale("log")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("end-effector error ‖ξ1 − ξ1†‖ (m)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=6, loc="center left", bbox_to_anchor=(1.0, 0.5))
    ax.set_title("Fig 6.4 with every reading and learner (analytic kinematics)", fontsize=10)
    fig.tight_layout()
    return fig


def fig_online(curves: Mapping[str, Sequence[pd.DataFrame]],
               p2p: Mapping[str, Sequence[pd.DataFrame]], labels: Mapping[str, str],
               windows: Sequence[Sequence[float]], start: Sequence[float], goal: Sequence[float]):
    """Fig 6.5-6.6 for every learner beside XCSF: the online MAE of τ̂1 during random reaching
    (mean over seeds), and the first seed's point-to-point path in the last window of Fig 6.6."""
    from redlearn.experiments.common.plotting import plt

    fig, axes = plt.subplots(1, 2, figsize=(11.0, 4.0))
    ax = axes[0]
    for name, runs in curves.items():
        if not runs:
            continue
        s = mean_std_by(list(runs), "iteration", ["mae_tau1"], "n_runs")
        ax.plot(s.iteration, s.mae_tau1_mean, lw=1.1, label=labels.get(name, name))
    ax.set_yscale("log")
    ax.set_xlabel("control steps (random reaching, analytic models driving)")
    ax.set_ylabel("online MAE of τ1 (N·m)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    ax.set_title("Fig 6.5: learnt while reaching", fontsize=9)
    ax = axes[1]
    a, b = windows[-1]
    for name, runs in p2p.items():
        if not runs:
            continue
        ts = runs[0]
        sel = (ts.t >= a) & (ts.t < b)
        ax.plot(ts.ee_x[sel], ts.ee_y[sel], lw=1, label=labels.get(name, name))
    ax.plot([start[0], goal[0]], [start[1], goal[1]], ":", color="0.4", lw=1)
    ax.set_aspect("equal")
    ax.set_xlim(-1.2, 1.2)
    ax.set_ylim(-1.2, 1.2)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title(f"Fig 6.6: the path over {a:g}-{b:g} s (first seed)", fontsize=9)
    fig.tight_layout()
    return fig
