"""Fig 6.1 over trials (:mod:`.inverse_dynamics`): the summary of the bootstrap curves and the
figure, from the curve tables. Imports no learner or robot model."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

from redlearn.metrics import mean_std_by


def summarise_trials(curves: Sequence[pd.DataFrame]) -> pd.DataFrame:
    """Mean and standard deviation over trials at each checkpoint."""
    cols = [c for c in curves[0].columns
            if c.startswith(("nmae_tau", "nmse_tau", "mae_rel_tau", "rfs_"))]
    return mean_std_by(curves, "n_samples", cols, "n_trials")


#: what the thesis reports for Fig 6.1 (§6.1.1)
THESIS_NMAE = 0.4
THESIS_RFS = 2300.0


def fig_id_bootstrap(summary: pd.DataFrame):
    """Fig 6.1: NMAE of τ1 (left axis) and receptive fields per output (right axis) against the
    random samples, mean ± std over trials, with the thesis's 0.4 and 2300."""
    from redlearn.experiments.common.plotting import plt

    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    n = summary.n_samples
    m, s = summary.nmae_tau1_mean, summary.nmae_tau1_std
    ax.plot(n, m, "-", color="tab:blue", label="NMAE of τ̂1")
    ax.fill_between(n, np.maximum(m - s, 0.0), m + s, color="tab:blue", alpha=0.2)
    ax.axhline(THESIS_NMAE, color="tab:blue", ls=":", lw=1, label=f"thesis: ≈ {THESIS_NMAE}")
    ax.set_xlabel("random samples")
    ax.set_ylabel("NMAE of τ1", color="tab:blue")
    ax.set_ylim(0.0, max(1.0, float((m + s).max()) * 1.05))
    ax2 = ax.twinx()
    cols = sorted(c for c in summary.columns if c.startswith("rfs_out") and c.endswith("_mean"))
    for k, col in enumerate(cols):
        ax2.plot(n, summary[col], "--", color="tab:red", alpha=1.0 - 0.25 * k,
                 label=f"receptive fields, τ{k + 1}")
    ax2.axhline(THESIS_RFS, color="tab:red", ls=":", lw=1, label=f"thesis: ≤ {THESIS_RFS:.0f}")
    ax2.set_ylabel("receptive fields per output", color="tab:red")
    ax.grid(alpha=0.3)
    trials = int(summary.n_trials.min())
    ax.set_title(f"Fig 6.1: LWPR inverse dynamics, random bootstrap (mean ± std over {trials} "
                 "trials)", fontsize=10)
    lines = ax.get_lines()[:2] + ax2.get_lines()
    ax.legend(lines, [ln.get_label() for ln in lines], fontsize=7, loc="center right")
    fig.tight_layout()
    return fig
