"""§4.5's comparison over seeds (:mod:`.compare`): the summary table, who wins where, and the
figure, from the learning-curve tables. Imports no learner, simulator or control loop."""

from __future__ import annotations

import pandas as pd


def summary_table(curves: pd.DataFrame) -> pd.DataFrame:
    """Final scores, mean ± std over seeds, one row per (data, learner)."""
    n = curves.groupby("seed").n_samples.max().min()
    final = curves[curves.n_samples == n]
    cols = ["nmse_vel_random", "nmse_vel_reaching", "model_size"]
    g = final.groupby(["data", "learner"])[cols]
    out = g.mean().add_suffix("_mean").join(g.std(ddof=1).fillna(0.0).add_suffix("_std"))
    out["n_seeds"] = final.groupby(["data", "learner"]).size()
    return out.reset_index()


def verdict_lines(table: pd.DataFrame) -> list[str]:
    """Who wins where, in words, from the summary table (lower NMSE wins)."""
    lines = []
    for data, g in table.groupby("data"):
        for test in ("random", "reaching"):
            col = f"nmse_vel_{test}_mean"
            best = g.loc[g[col].idxmin()]
            worst = g.loc[g[col].idxmax()]
            lines.append(
                f"trained on the {data} stream, tested on held-out {test} data: "
                f"{best.learner} wins (velocity NMSE {best[col]:.3g}, model size "
                f"{best.model_size_mean:.0f}); {worst.learner} is last ({worst[col]:.3g})."
            )
    return lines


def fig_comparison(curves: pd.DataFrame):
    """Velocity NMSE along each stream for every learner (mean over seeds), tested on the whole
    joint space (top) and on a reaching run (bottom)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    datas = sorted(curves.data.unique())
    fig, axes = plt.subplots(2, len(datas), figsize=(5.2 * len(datas), 6.4), sharex=True,
                             squeeze=False)
    styles = {"lwpr_pos": ("tab:orange", "-"), "lwpr_raw_pos": ("tab:brown", "-")}
    for j, data in enumerate(datas):
        sub = curves[curves.data == data]
        for i, test in enumerate(("random", "reaching")):
            ax = axes[i, j]
            for learner, g in sub.groupby("learner", sort=False):
                m = g.groupby("n_samples")[f"nmse_vel_{test}"].mean()
                color, ls = styles.get(learner, (None, "-" if "vel" in learner else "--"))
                ax.loglog(m.index, m, ls, color=color, marker="o", ms=3, label=learner)
            ax.axhline(1.0, color="0.5", lw=0.7, ls=":")
            ax.set_title(f"trained on the {data} stream, tested on {test} data", fontsize=9)
            ax.set_ylabel("NMSE of Ĵ(q)·q̇")
            ax.grid(alpha=0.3, which="both")
        axes[1, j].set_xlabel("samples")
    axes[0, 0].legend(fontsize=7)
    fig.suptitle("LWPR and XCSF on identical data (velocity NMSE, mean over seeds)",
                 fontsize=10)
    fig.tight_layout()
    return fig
