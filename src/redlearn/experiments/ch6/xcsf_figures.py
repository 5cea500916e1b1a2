"""Fig 6.5-6.6 (:mod:`.xcsf`) from the learning curves and the time series: the summary over
runs and the figures. Imports no learner, simulator or control loop."""

from __future__ import annotations

import numpy as np
import pandas as pd

from redlearn.metrics import mean_std_by


def summarise_runs(curves: list[pd.DataFrame]) -> pd.DataFrame:
    """Mean and standard deviation over runs at each checkpoint."""
    cols = [c for c in curves[0].columns if c.startswith(("mae_tau", "n_macro", "n_micro"))]
    return mean_std_by(curves, "iteration", cols, "n_runs")


def fig_learning_curve(summary: pd.DataFrame, max_pop: int):
    """Fig 6.5: online MAE of τ̂1 (left) and macro/micro-classifiers (right) against the
    control steps, mean ± std over runs."""
    from redlearn.experiments.common.plotting import plt

    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    n = summary.iteration
    m, s = summary.mae_tau1_mean, summary.mae_tau1_std
    ax.plot(n, m, "-", color="tab:blue", label="MAE of τ̂1 (online)")
    ax.fill_between(n, np.maximum(m - s, 0), m + s, color="tab:blue", alpha=0.2)
    ax.set_xlabel("control steps (random reaching)")
    ax.set_ylabel("MAE of τ1 (N·m)", color="tab:blue")
    ax.set_ylim(bottom=0.0)
    ax2 = ax.twinx()
    for col, style, label in (("n_micro", "--", "micro-classifiers"),
                              ("n_macro", ":", "macro-classifiers")):
        ax2.plot(n, summary[f"{col}_mean"], style, color="tab:red", label=label)
    ax2.axhline(max_pop, color="0.5", lw=0.8, label=f"maximum ({max_pop})")
    ax2.set_ylabel("classifiers", color="tab:red")
    ax.grid(alpha=0.3, which="both")
    runs = int(summary.n_runs.min())
    ax.set_title(f"Fig 6.5: XCSF inverse dynamics during random reaching ({runs} runs)",
                 fontsize=10)
    lines = ax.get_lines()[:1] + ax2.get_lines()
    ax.legend(lines, [ln.get_label() for ln in lines], fontsize=7, loc="center right")
    fig.tight_layout()
    return fig


# ------------------------------------------------------------------ Fig 6.6
def fig_point_to_point(ts: pd.DataFrame, windows, goal, start, precision: float):
    """Fig 6.6: the end-effector path in each time window."""
    from redlearn.experiments.common.plotting import plt

    fig, axes = plt.subplots(1, len(windows), figsize=(3.0 * len(windows), 3.2), squeeze=False)
    for ax, (a, b) in zip(axes[0], windows, strict=True):
        sel = (ts.t >= a) & (ts.t < b)
        ax.plot(ts.ee_x[sel], ts.ee_y[sel], "-", lw=1)
        for p in (goal, start):
            ax.add_patch(plt.Circle(p, precision, color="r", fill=False))
        ax.plot([start[0], goal[0]], [start[1], goal[1]], ":", color="0.5", lw=0.8)
        ax.set_title(f"{a:g}-{b:g} s", fontsize=9)
        ax.set_aspect("equal")
        ax.set_xlim(-1.2, 1.2)
        ax.set_ylim(-1.2, 1.2)
        ax.grid(alpha=0.3)
    fig.suptitle("Fig 6.6: point to point with the XCSF inverse dynamics (learning on)",
                 fontsize=10)
    fig.tight_layout()
    return fig
