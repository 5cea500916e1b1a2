"""§6.3's figure (:mod:`.joint`) from the runs' time series, and the names of the two
schedules. Imports no learner, simulator or control loop."""

from __future__ import annotations

from redlearn.experiments.ch6.tasks_figures import median_band

SCHEDULES = ("simultaneous", "sequential")


def fig_schedules(series: dict[str, list], bound: float = 0.015):
    """The end-effector error of each schedule over time (median over seeds, band between the
    smallest and largest seed)."""
    from redlearn.experiments.common.plotting import plt

    fig, ax = plt.subplots(figsize=(6.8, 3.6))
    for name, runs in series.items():
        median_band(ax, runs, name)
    ax.axhline(bound, color="0.4", ls=":", lw=1, label=f"thesis (Fig 6.4): < {bound} m")
    ax.set_yscale("log")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("end-effector error (m)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    ax.set_title("§6.3: kinematics and dynamics learnt at once or one after the other",
                 fontsize=9)
    fig.tight_layout()
    return fig
