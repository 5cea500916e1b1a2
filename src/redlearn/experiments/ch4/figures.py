"""Figures of §4.3 drawn like the thesis's (Fig 4.3-4.7), from the time-series tables.

Every function takes ``runs``: a mapping label -> time-series table (one per model, so a
learnt-model result can be drawn beside the analytic one) and returns a matplotlib Figure.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd

from redlearn.experiments.common.plotting import plt, save_figure  # noqa: F401  (re-exported)

COLORS = {"analytic": "tab:blue", "lwpr": "tab:orange", "xcsf": "tab:green"}
TASK1, TASK2 = "tab:blue", "tab:red"


def _goal_marker(ax, xy, precision: float, label: str | None = None) -> None:
    """The thesis's goal: a red ring whose radius is the required precision."""
    ax.add_patch(plt.Circle(xy, precision, fill=False, color="red", lw=1.2, label=label))
    ax.plot(*xy, "+", color="red", ms=6)


def _arm(ax, row: pd.Series, alpha: float, color: str = "0.3", lw: float = 2.0) -> None:
    xs = [0.0, row.elbow_x, row.wrist_x, row.ee_x]
    ys = [0.0, row.elbow_y, row.wrist_y, row.ee_y]
    ax.plot(xs, ys, "-", color=color, alpha=alpha, lw=lw, solid_capstyle="round")
    ax.plot(xs[1:3], ys[1:3], "o", color=color, alpha=alpha, ms=3)
    ax.plot(xs[3], ys[3], "o", color=TASK1, alpha=alpha, ms=3)


def fig_under(
    runs: Mapping[str, pd.DataFrame], windows: Sequence[Sequence[float]],
    goals: Sequence[Sequence[float]], precision: float,
) -> plt.Figure:
    """Fig 4.3: operational trajectories of the end-effector in time windows."""
    fig, axes = plt.subplots(1, len(windows), figsize=(3.0 * len(windows), 3.6), sharey=True)
    axes = np.atleast_1d(axes)
    letters = "abcdefgh"
    for k, (ax, (t0, t1)) in enumerate(zip(axes, windows, strict=True)):
        for label, ts in runs.items():
            sel = (ts.t >= t0 - 1e-9) & (ts.t <= t1 + 1e-9)
            ax.plot(ts.ee_x[sel], ts.ee_y[sel], "-", lw=1.2,
                    color=COLORS.get(label, None), label=label)
        for g in goals:
            _goal_marker(ax, g, precision)
        ax.set_aspect("equal")
        xs = np.concatenate([ts.ee_x for ts in runs.values()] + [[g[0] for g in goals]])
        ys = np.concatenate([ts.ee_y for ts in runs.values()] + [[g[1] for g in goals]])
        ax.set_xlim(min(-0.05, xs.min() - 0.03), max(0.35, xs.max() + 0.03))
        ax.set_ylim(min(0.40, ys.min() - 0.03), max(1.10, ys.max() + 0.03))
        ax.set_title(f"({letters[k]}) {t0:g} s to {t1:g} s", fontsize=9)
        ax.set_xlabel("x (m)")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("y (m)")
    axes[0].legend(fontsize=7, loc="upper right")
    fig.suptitle("Fig 4.3: end-effector trajectories, under-constrained reaching", fontsize=10)
    fig.tight_layout()
    return fig


def fig_strobe(
    ts: pd.DataFrame, goal1: Sequence[float], precision: float, every: float = 0.25,
    t_max: float | None = None, goal2_lines: Sequence[float] = (),
    goal2_point: Sequence[float] | None = None, optimum: Sequence[float] | None = None,
    circle_radius: float | None = None, title: str = "",
) -> plt.Figure:
    """Fig 4.4 / 4.6: stroboscopic view of the arm, later configurations darker."""
    fig, ax = plt.subplots(figsize=(4.8, 4.8))
    t_max = float(ts.t.max()) if t_max is None else t_max
    step = max(1, int(round(every / float(ts.t.iloc[1] - ts.t.iloc[0]))))
    rows = ts[ts.t <= t_max + 1e-9].iloc[::step]
    n = len(rows)
    for i, (_, row) in enumerate(rows.iterrows()):
        _arm(ax, row, alpha=0.12 + 0.75 * (i + 1) / n)
    _arm(ax, ts.iloc[-1], alpha=1.0, color="k", lw=2.5)
    ax.plot(ts.wrist_x, ts.wrist_y, "-", color=TASK2, lw=0.8, alpha=0.7, label="wrist ξ2")
    ax.plot(ts.ee_x, ts.ee_y, "-", color=TASK1, lw=0.8, alpha=0.7, label="end-effector ξ1")
    _goal_marker(ax, goal1, precision, label="ξ1† (0.01 m ring)")
    for x in goal2_lines:
        ax.axvline(x, color=TASK2, ls="--", lw=1.0)
    if goal2_lines:
        ax.plot([], [], "--", color=TASK2, label="ξ2† (wrist x)")
    if goal2_point is not None:
        ax.plot(*goal2_point, "x", color=TASK2, ms=9, mew=2, label="ξ2†")
    if circle_radius is not None:
        ax.add_patch(plt.Circle(goal1, circle_radius, fill=False, ls=":", color="0.5"))
    if optimum is not None:
        ax.plot(*optimum, "s", mfc="none", color="0.2", ms=7, label="geometric optimum")
    ax.plot(0, 0, "ks", ms=6)
    xs = np.concatenate([[0.0], ts.elbow_x, ts.wrist_x, ts.ee_x])
    ys = np.concatenate([[0.0], ts.elbow_y, ts.wrist_y, ts.ee_y])
    pad = 0.08
    ax.set_xlim(xs.min() - pad, xs.max() + pad)
    ax.set_ylim(ys.min() - pad, ys.max() + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="best", framealpha=0.85)
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    return fig


def fig_full_errors(
    runs: Mapping[str, pd.DataFrame], precision: float, settle: float
) -> plt.Figure:
    """Fig 4.5: norm of the end-effector error for the projection and extended methods."""
    fig, (ax0, ax1) = plt.subplots(2, 1, figsize=(6.4, 5.0), sharex=True)
    styles = {"projection": "-", "extended": "--"}
    for label, ts in runs.items():
        for method, sub in ts.groupby("method", sort=False):
            lab = f"{label}, {method}"
            kw = {"lw": 1.2, "label": lab, "color": COLORS.get(label)}
            ax0.semilogy(sub.t, sub.err1, styles.get(method, "-"), **kw)
            after = sub[sub.t >= settle]
            ax1.plot(after.t, after.err1, styles.get(method, "-"), **kw)
    for ax in (ax0, ax1):
        ax.axhline(precision, color="k", lw=0.8, ls=":", label="precision 0.01 m")
        ax.axvline(settle, color="0.5", lw=0.8)
        ax.grid(alpha=0.3)
    ax0.set_ylabel("‖ξ1† − ξ1‖ (m), log")
    ax1.set_ylabel(f"‖ξ1† − ξ1‖ (m), t ≥ {settle:g} s")
    ax1.set_xlabel("time (s)")
    ax0.legend(fontsize=7)
    ax0.set_title("Fig 4.5: end-effector error with a compatible second task", fontsize=10)
    fig.tight_layout()
    return fig


def fig_over_errors(
    runs: Mapping[str, pd.DataFrame], optimum: float, precision: float
) -> plt.Figure:
    """Fig 4.7: errors of task 1 (plain) and task 2 (dashed), with the geometric optimum."""
    fig, (ax0, ax1) = plt.subplots(2, 1, figsize=(6.4, 5.0), sharex=True)
    for label, ts in runs.items():
        faint = len(runs) > 1 and label == "analytic"
        kw = {"lw": 0.9 if faint else 1.3, "alpha": 0.6 if faint else 1.0}
        ax0.semilogy(ts.t, ts.err1, ":" if faint else "-", color="0.4" if faint else TASK1,
                     label=f"task 1 ({label})", **kw)
        ax1.plot(ts.t, ts.err2, ":" if faint else "--", color="0.4" if faint else TASK2,
                 label=f"task 2 ({label})", **kw)
    ax0.axhline(precision, color="k", lw=0.8, ls=":", label="precision 0.01 m")
    ax1.axhline(optimum, color="0.3", lw=0.8, ls=":",
                label=f"geometric optimum {optimum:.4f} m")
    for ax in (ax0, ax1):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    ax0.set_ylabel("‖ξ1† − ξ1‖ (m), log")
    ax1.set_ylabel("‖ξ2† − ξ2‖ (m)")
    ax1.set_xlabel("time (s)")
    ax0.set_title("Fig 4.7: reaching errors in the incompatible case", fontsize=10)
    fig.tight_layout()
    return fig
