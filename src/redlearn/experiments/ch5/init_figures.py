"""§5.2's figure (:mod:`.init`) from the sweep and bootstrap tables. Imports no robot model or
learner."""

from __future__ import annotations

import numpy as np
import pandas as pd


def figure(sweeps: pd.DataFrame, curves: pd.DataFrame, thesis_init_D: float):
    """Left: velocity NMSE against init_D (update_D off), per point and reading, median over
    seeds with the min-max band; right: the bootstraps' velocity NMSE (solid) and receptive
    fields (dashed) against samples, per variant (marker) and point (colour)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4))
    styles = {"degrees": "-", "radians": ":"}
    colours = {"fingertip": "C0", "elbow": "C1"}
    for (point, reading), g in sweeps.groupby(["point", "reading"]):
        s = g.groupby("init_D").vel_nmse
        x = np.array(sorted(g.init_D.unique()))
        ax1.plot(x, s.median().loc[x], styles[reading], color=colours[point], marker="o",
                 label=f"{point}, q in {reading}")
        ax1.fill_between(x, s.min().loc[x], s.max().loc[x], color=colours[point], alpha=0.15)
    ax1.axvline(thesis_init_D, color="grey", lw=0.8, ls="--", label="thesis (150)")
    ax1.set(xscale="log", yscale="log", xlabel="init_D", ylabel="velocity NMSE",
            title="§5.2: init_D with update_D off")
    ax1.legend(fontsize=7)
    ax3 = ax2.twinx()
    markers = ["o", "s", "^", "v", "D"]
    for (model, point), g in curves.groupby(["model", "point"]):
        s = g.groupby("samples")
        x = np.array(sorted(g.samples.unique()))
        mk = markers[sorted(set(curves.model)).index(model) % len(markers)]
        ax2.plot(x, s.vel_nmse.median().loc[x], color=colours[point], marker=mk,
                 label=f"{model}, {point}")
        ax2.fill_between(x, s.vel_nmse.min().loc[x], s.vel_nmse.max().loc[x],
                         color=colours[point], alpha=0.15)
        ax3.plot(x, s.n_rfs.median().loc[x], "--", color=colours[point], marker=mk,
                 markersize=3, alpha=0.6)
    ax2.set(yscale="log", xlabel="training samples", ylabel="velocity NMSE (solid)",
            title=f"bootstraps (init_D {thesis_init_D:g})")
    ax3.set_ylabel("receptive fields per output (dashed)")
    ax2.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    return fig
