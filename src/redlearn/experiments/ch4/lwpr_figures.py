"""Fig 4.2 over trials (:mod:`.lwpr`): the summary of the bootstrap curves and the figures,
from the curve tables. Imports no learner or robot model."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

from redlearn.metrics import mean_std_by


def summarise_trials(curves: Sequence[pd.DataFrame]) -> pd.DataFrame:
    """Mean and standard deviation over trials at each checkpoint."""
    return mean_std_by(curves, "n_samples", ["nmse_vel", "nmse_pos", "coverage", "rfs_mean"],
                       "n_trials")


def _log_band(ax, n, m, s, color, alpha: float = 0.2) -> None:
    """mean ± std on a log axis: the band where mean − std > 0, its upper edge everywhere (a
    thin line), so that a spread larger than the mean shows as a tall edge, not as a band down
    to an arbitrary floor."""
    m, s = np.asarray(m, float), np.asarray(s, float)
    lo = np.where(m - s > 0, m - s, np.nan)
    ax.fill_between(n, lo, m + s, color=color, alpha=alpha, linewidth=0)
    ax.plot(n, m + s, color=color, alpha=min(1.0, 2.5 * alpha), linewidth=0.8)


def fig_bootstrap(summary: pd.DataFrame, label: str = ""):
    """Fig 4.2: NMSE of the task-space velocity (plain, left) and receptive fields per output
    (dashed, right) against the number of random samples, mean ± std over trials; ``label``
    names the reading of Table 4.1 in the title."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    n = summary.n_samples
    m, s = summary.nmse_vel_mean, summary.nmse_vel_std
    ax.plot(n, m, "-o", color="tab:blue", ms=3, label="NMSE of Ĵ(q)·q̇")
    _log_band(ax, n, m, s, "tab:blue")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("random samples")
    ax.set_ylabel("NMSE of the task-space velocity", color="tab:blue")
    ax2 = ax.twinx()
    r, rs = summary.rfs_mean_mean, summary.rfs_mean_std
    ax2.plot(n, r, "--s", color="tab:red", ms=3, label="receptive fields per output")
    ax2.fill_between(n, r - rs, r + rs, color="tab:red", alpha=0.15)
    ax2.set_ylabel("receptive fields per output", color="tab:red")
    ax.grid(alpha=0.3, which="both")
    trials = int(summary.n_trials.min())
    reading = f", {label} reading" if label else ""
    ax.set_title(f"Fig 4.2: LWPR random bootstrap{reading} (mean ± std over {trials} trials)",
                 fontsize=10)
    lines = ax.get_lines()[:1] + ax2.get_lines()[:1]
    ax.legend(lines, [ln.get_label() for ln in lines], fontsize=8, loc="center left")
    fig.tight_layout()
    return fig


#: the thesis's receptive fields per output at the end of the bootstraps (§4.2.2)
THESIS_RF_BAND = (2000.0, 8000.0)


def fig_bootstrap_readings(summaries: dict[str, pd.DataFrame]):
    """Fig 4.2 with one curve per reading of Table 4.1's normalisation (label -> summary):
    velocity NMSE (left) and receptive fields per output (right, with the thesis's
    2000-8000 band), mean ± std over trials."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10.0, 4.0))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for k, (label, summary) in enumerate(summaries.items()):
        c = colours[k % len(colours)]
        n = summary.n_samples
        trials = int(summary.n_trials.min())
        m, s = summary.nmse_vel_mean, summary.nmse_vel_std
        ax.plot(n, m, "-o", color=c, ms=3, label=f"{label} ({trials} trials)")
        _log_band(ax, n, m, s, c)
        r, rs = summary.rfs_mean_mean, summary.rfs_mean_std
        ax2.plot(n, r, "--s", color=c, ms=3, label=label)
        ax2.fill_between(n, np.maximum(r - rs, 0.5), r + rs, color=c, alpha=0.15)
    lo, hi = THESIS_RF_BAND
    ax2.axhspan(lo, hi, color="0.85", zorder=0, label="thesis: 2000-8000 per output")
    for a in (ax, ax2):
        a.set_xscale("log")
        a.set_yscale("log")
        a.set_xlabel("random samples")
        a.grid(alpha=0.3, which="both")
        a.legend(fontsize=8)
    ax.set_ylabel("NMSE of the task-space velocity Ĵ(q)·q̇")
    ax2.set_ylabel("receptive fields per output")
    fig.suptitle("Fig 4.2 for each reading of Table 4.1's normalisation (mean ± std; where the "
                 "std exceeds the mean, only the upper edge)", fontsize=10)
    fig.tight_layout()
    return fig
