"""§6.2's figures (:mod:`.perturb`; Fig 6.7-6.8) from the runs' time series and reach tables,
and the LWPR / XCSF comparison of one seed from the runs' metrics. Imports no learner,
simulator or control loop."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd


def compare_metrics(lwpr: dict[str, dict[str, Any]], xcsf: dict[str, dict[str, Any]]
                    ) -> dict[str, dict[str, Any]]:
    """§6.2.2, one seed: XCSF's adaptation and recovery times over LWPR's (NaN when either
    never settles)."""
    out = {}
    for k in ("on_adapt_time", "after_recovery_time"):
        a = lwpr[f"ch6.perturb.lwpr.{k}"]["value"]
        b = xcsf[f"ch6.perturb.xcsf.{k}"]["value"]
        ok = a is not None and b is not None and not (math.isnan(a) or math.isnan(b)) and a > 0
        out[f"ch6.perturb_compare.xcsf.{k}_ratio"] = {
            "value": float(b) / float(a) if ok else math.nan, "unit": "1"}
    return out


def _forward(reaches: pd.DataFrame) -> pd.DataFrame:
    """The reaches towards the second goal (−0.40 → +0.40 m, the ones Fig 6.7 shows)."""
    return reaches[reaches.target == 1]


# ---------------------------------------------------------------------------- figures
def _binned(x: np.ndarray, y: np.ndarray, edges: np.ndarray) -> np.ndarray:
    idx = np.digitize(x, edges) - 1
    out = np.full(len(edges) - 1, np.nan)
    for b in range(len(edges) - 1):
        sel = idx == b
        if sel.any():
            out[b] = float(np.mean(y[sel]))
    return out


def reach_paths(series: Sequence[pd.DataFrame], reaches: Sequence[pd.DataFrame], phase: str,
                which: Sequence[int], height: float, goals_x: Sequence[float], bins: int = 40
                ) -> dict[int, np.ndarray]:
    """For each k in ``which`` (1-based index of the forward reaches of ``phase``), the
    vertical deviation y − h binned along x between the goals, one row per seed; a seed
    without that reach, or whose reach lost the arm, gives a row of NaN (counted by
    :func:`_path_panel` in the legend)."""
    edges = np.linspace(min(goals_x), max(goals_x), bins + 1)
    out: dict[int, list[np.ndarray]] = {k: [] for k in which}
    for ts, r in zip(series, reaches, strict=True):
        fwd = _forward(r[r.phase == phase])
        t = ts.t.to_numpy()
        for k in which:
            if len(fwd) < k or bool(fwd.iloc[k - 1].lost):
                out[k].append(np.full(bins, np.nan))
                continue
            row = fwd.iloc[k - 1]
            sel = (t >= row.t_start - 1e-9) & (t <= row.t_end + 1e-9)
            x, y = ts.ee_x.to_numpy()[sel], ts.ee_y.to_numpy()[sel] - height
            ok = np.isfinite(x) & np.isfinite(y)
            out[k].append(_binned(x[ok], y[ok], edges))
    return {k: np.array(v) for k, v in out.items()}


def _path_panel(ax, paths: dict[int, np.ndarray], goals_x: Sequence[float], title: str,
                tol: float) -> None:
    from redlearn.experiments.common.plotting import plt

    lo, hi = min(goals_x), max(goals_x)
    cmap = plt.get_cmap("viridis")
    ks = sorted(paths)
    for i, k in enumerate(ks):
        rows = paths[k]
        if not np.isfinite(rows).any():
            continue
        xs = np.linspace(lo, hi, rows.shape[1] + 1)
        xc = 0.5 * (xs[1:] + xs[:-1])
        with np.errstate(all="ignore"):
            import warnings

            with warnings.catch_warnings():
                warnings.simplefilter("ignore", RuntimeWarning)
                mean, std = np.nanmean(rows, axis=0), np.nanstd(rows, axis=0)
        c = cmap(i / max(1, len(ks) - 1))
        kept = int(np.sum(np.isfinite(rows).any(axis=1)))
        ax.plot(xc, mean, color=c, lw=1.2, label=f"reach {k} ({kept} of {len(rows)} seeds)")
        ax.fill_between(xc, mean - std, mean + std, color=c, alpha=0.2, lw=0)
    ax.axhspan(-tol, tol, color="0.85", zorder=0, label=f"±{tol} m")
    if not any(np.isfinite(paths[k]).any() for k in ks):
        ax.text(0.5, 0.5, "no such reach kept the arm", transform=ax.transAxes,
                ha="center", va="center", fontsize=9, color="0.3")
    ax.set_xlim(lo - 0.02, hi + 0.02)
    ax.set_xlabel("x (m)")
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)


def fig_perturbation(paths_on: dict[int, np.ndarray], paths_off: dict[int, np.ndarray],
                     goals_x: Sequence[float], tol: float, learner: str, force: float):
    """Fig 6.7: the vertical deviation of five successive −0.40 → +0.40 m reaches under the
    force, learning on and off (mean over the seeds where the reach kept the arm, shaded ±
    std; the legend counts them)."""
    from redlearn.experiments.common.plotting import plt

    fig, axes = plt.subplots(1, 2, figsize=(9.0, 3.6), sharey=True)
    _path_panel(axes[0], paths_on, goals_x, f"{learner.upper()} ID, learning on", tol)
    _path_panel(axes[1], paths_off, goals_x, f"{learner.upper()} ID, learning off", tol)
    axes[0].set_ylabel("vertical deviation y − h (m)")
    axes[0].legend(fontsize=7)
    fig.suptitle(f"Fig 6.7: reaching under an unknown {force:g} N vertical force "
                 f"(mean ± std over the seeds whose reach kept the arm)", fontsize=10)
    fig.tight_layout()
    return fig


def fig_after_effects(paths: dict[int, np.ndarray], reaches: Sequence[pd.DataFrame],
                      goals_x: Sequence[float], tol: float, learner: str):
    """Fig 6.8: after the force is removed, the paths of successive forward reaches (left) and
    every reach's vertical deviation over time since the removal (right, one colour per
    seed)."""
    from redlearn.experiments.common.plotting import plt

    fig, axes = plt.subplots(1, 2, figsize=(9.0, 3.6))
    _path_panel(axes[0], paths, goals_x, f"{learner.upper()} ID after the force is removed", tol)
    axes[0].set_ylabel("vertical deviation y − h (m)")
    axes[0].legend(fontsize=7)
    ax = axes[1]
    for i, r in enumerate(reaches):
        on = r[r.run == "on"]
        removed = on[on.phase == "after"].t_start.min()
        if not np.isfinite(removed):
            removed = 0.0
        ax.plot(on.t_start - removed, on.v_dev, ".-", ms=3, lw=0.6, alpha=0.8,
                label=f"seed {i}" if i < 10 else None)
    ax.axvline(0.0, color="k", lw=0.8, ls="--")
    ax.axhline(tol, color="0.4", lw=0.8, ls=":")
    ax.set_yscale("log")
    ax.set_xlabel("reach start − force removal (s)")
    ax.set_ylabel("vertical deviation of the reach (m)")
    ax.set_title("force on (t < 0), removed (t ≥ 0)", fontsize=9)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=6)
    fig.suptitle("Fig 6.8: after-effects", fontsize=10)
    fig.tight_layout()
    return fig


def fig_perturbation_runs(on: Sequence[pd.DataFrame], off: Sequence[pd.DataFrame],
                          reaches: Sequence[pd.DataFrame], params: dict[str, Any], learner: str):
    """Fig 6.7 from the runs of one learner: the first ``reaches_shown`` forward reaches under
    the force, learning on and off."""
    h, gx = float(params["height"]), params["goals_x"]
    which = range(1, int(params["reaches_shown"]) + 1)
    r_on = [r[r.run == "on"] for r in reaches]
    r_off = [r[r.run == "off"] for r in reaches]
    return fig_perturbation(reach_paths(on, r_on, "force", which, h, gx),
                            reach_paths(off, r_off, "force", which, h, gx),
                            gx, float(params["straight_tol"]), learner, float(params["force"]))


def fig_after_effects_runs(on: Sequence[pd.DataFrame], reaches: Sequence[pd.DataFrame],
                           params: dict[str, Any], learner: str):
    """Fig 6.8 from the runs of one learner: forward reaches 1, 2, 4, 8, ... after the force
    is removed, and every reach's deviation over time."""
    h, gx = float(params["height"]), params["goals_x"]
    which = [2 ** k for k in range(int(params["reaches_shown"]))]
    r_on = [r[r.run == "on"] for r in reaches]
    return fig_after_effects(reach_paths(on, r_on, "after", which, h, gx), reaches, gx,
                             float(params["straight_tol"]), learner)
