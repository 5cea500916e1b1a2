"""Chapter 6's mechanism as figures (not in the thesis; issue 26): why a learnt inverse dynamics
keeps or loses the arm.

Every task run (Fig 6.2-6.4, the most refined model's test) and perturbation run (Fig 6.7-6.8)
records, along the run, the spectral radius ρ of the matrix that multiplies the joint-velocity
error per step (:mod:`redlearn.control.stability`: I − K_v dt A⁻¹Â in PyBullet's explicit
integration, (A + K_v dt Â)⁻¹A with ARBORIS's impedance) and the eigenvalues of A⁻¹Â, where
Â = ∂τ̂/∂q̈ is the inertia the learnt model implies and A the true one. ρ > 1 means the velocity
loop amplifies its error at every step: the arm is lost within a few steps unless the model
learns its way back. The figures draw ρ over time for each model and seed with the boundary at
1 and the instant the arm was lost (a task's end-effector error above ``ch6.tasks.lost_error``,
a perturbation run's end effector beyond ``lost_deviation`` of the goals' height), and the
eigenvalues of A⁻¹Â against the band of the
deadbeat law's stability, 0 < λ < 2 (1 is the exact model).
"""

from __future__ import annotations

import math
import textwrap
from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd

#: the default of ``ch6.tasks.lost_error``: a task run has lost the arm once its end-effector
#: error passes this (m), ten times the thesis's 0.015 m bound of Fig 6.4
TASK_LOST_ERROR = 0.15
#: ρ is drawn from here (an exact model's is ~1e-12, rounding)
RHO_FLOOR = 1e-6


def task_lost_time(series: pd.DataFrame, threshold: float = TASK_LOST_ERROR) -> float:
    """The first t at which the end-effector error of a task run exceeds ``threshold`` or
    stops being finite (NaN if never)."""
    err = series.err1.to_numpy()
    bad = ~(err <= threshold)
    return float(series.t.to_numpy()[np.argmax(bad)]) if bad.any() else math.nan


def perturb_lost_time(series: pd.DataFrame, height: float, lost_deviation: float) -> float:
    """The first t at which the end effector of a perturbation run is further than
    ``lost_deviation`` from the goals' height, or the run stopped (NaN if never)."""
    dev = np.abs(series.ee_y.to_numpy() - float(height))
    bad = ~(dev <= float(lost_deviation))
    return float(series.t.to_numpy()[np.argmax(bad)]) if bad.any() else math.nan


def summary_row(frame: pd.DataFrame, lost_at: float) -> dict[str, float]:
    """ρ's median and largest value, the share of the run with ρ ≥ 1 (before the arm is lost,
    if it is), the smallest and largest real eigenvalue of A⁻¹Â, and when the arm was lost."""
    t = frame.t.to_numpy()
    before = t < lost_at if np.isfinite(lost_at) else np.ones(len(t), dtype=bool)
    rho = frame.rho.to_numpy()[before]
    eig = frame[[c for c in frame.columns if c.endswith("_re")]].to_numpy()[before]
    known = ~np.isnan(rho)  # inf: a model without a finite inertia, no margin at all
    return {
        "rho_median": float(np.median(rho[known])) if known.any() else math.nan,
        "rho_max": float(np.max(rho[known])) if known.any() else math.nan,
        "share_rho_ge_1": float(np.mean(rho[known] >= 1.0)) if known.any() else math.nan,
        "eig_min": float(np.nanmin(eig)) if eig.size and np.isfinite(eig).any() else math.nan,
        "eig_max": float(np.nanmax(eig)) if eig.size and np.isfinite(eig).any() else math.nan,
        "lost_at": lost_at,
    }


def _grid(plt, n: int, cols: int = 4):
    """A figure of n panels, at most ``cols`` a row, sharing the y axis."""
    cols = min(cols, max(1, n))
    rows = int(math.ceil(n / cols))
    return plt.subplots(rows, cols, figsize=(3.3 * cols, 2.7 * rows), squeeze=False,
                        sharey=True)


def _title(name: str, labels: Mapping[str, str], width: int = 44) -> str:
    """A panel's title: the model and its label, wrapped to the panel's width."""
    return textwrap.fill(f"{name}: {labels.get(name, name)}", width)


def _panel(ax, frames: Sequence[pd.DataFrame], lost: Sequence[float], title: str) -> None:
    from redlearn.experiments.common.plotting import plt

    cmap = plt.get_cmap("tab10")
    for i, (f, t_lost) in enumerate(zip(frames, lost, strict=True)):
        if f.empty:
            continue
        c = cmap(i % 10)
        rho = np.clip(f.rho.to_numpy(), RHO_FLOOR, 1e4)
        ax.plot(f.t, rho, lw=0.7, color=c, alpha=0.8, label=f"seed {i}")
        if np.isfinite(t_lost):
            k = int(np.argmin(np.abs(f.t.to_numpy() - t_lost)))
            ax.plot([t_lost], [rho[k]], "x", color=c, ms=7, mew=1.5)
    ax.axhline(1.0, color="k", lw=0.9, ls="--")
    ax.set_yscale("log")
    ax.set_ylim(RHO_FLOOR / 2, 1e4)
    ax.set_title(title, fontsize=8)
    ax.grid(alpha=0.3, which="both")


def fig_radius(groups: Mapping[str, tuple[Sequence[pd.DataFrame], Sequence[float]]],
               labels: Mapping[str, str], title: str):
    """One panel per model: ρ over time for each seed, the boundary ρ = 1 (dashed), × where
    the arm was lost."""
    from redlearn.experiments.common.plotting import plt

    names = list(groups)
    fig, axes = _grid(plt, len(names))
    for ax, name in zip(axes.ravel(), names, strict=False):
        frames, lost = groups[name]
        _panel(ax, frames, lost, _title(name, labels))
    for ax in axes.ravel()[len(names):]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("t (s)")
    for ax in axes[:, 0]:
        ax.set_ylabel(f"ρ per step (floor {RHO_FLOOR:g})")
    axes[0][0].legend(fontsize=6)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return fig


def fig_eigenvalues(groups: Mapping[str, pd.DataFrame], labels: Mapping[str, str],
                    title: str):
    """One panel per model: the real parts of the eigenvalues of A⁻¹Â over time (one seed),
    the explicit law's stable band 0 < λ < 2/(K_v dt) shaded (2 for the deadbeat law), the
    exact model's λ = 1 dotted."""
    from redlearn.experiments.common.plotting import plt

    names = list(groups)
    fig, axes = _grid(plt, len(names))
    for ax, name in zip(axes.ravel(), names, strict=False):
        f = groups[name]
        # the explicit law's stable band, 0 < λ < 2/(K_v dt) (2 at K_v = 1/dt)
        kv_dt = float(f.kv_dt.iloc[0]) if "kv_dt" in f and len(f) else 1.0
        ax.axhspan(0.0, 2.0 / kv_dt, color="tab:green", alpha=0.12, lw=0)
        ax.axhline(1.0, color="k", lw=0.7, ls=":")
        for j, c in enumerate(sorted(c for c in f.columns if c.endswith("_re"))):
            ax.plot(f.t, f[c], lw=0.8, label=f"λ{j + 1}")
        ax.set_yscale("symlog", linthresh=0.1)
        ax.set_title(_title(name, labels), fontsize=8)
        ax.grid(alpha=0.3, which="both")
    for ax in axes.ravel()[len(names):]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("t (s)")
    for ax in axes[:, 0]:
        ax.set_ylabel("Re eig(A⁻¹Â)")
    axes[0][0].legend(fontsize=6)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return fig
