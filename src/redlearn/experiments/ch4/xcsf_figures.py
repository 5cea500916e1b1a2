"""Fig 4.8-4.10 over runs (:mod:`.xcsf`): the figures and tables drawn from the learning
curves, the goal attempts and the time series. Imports no learner, simulator or control loop
(scipy.spatial only on use, by :func:`path_novelty`)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd

from redlearn.learners.kinematic_models import TWO_PI, wrap_joint

#: classes of a goal attempt of Fig 4.9 (:func:`.xcsf.classify_attempt`), in the figure's order
ATTEMPT_CLASSES = ("reached", "timeout_short", "singular", "slow", "stalled")


# ------------------------------------------------------------------ figures
def fig_learning_curve(curves: Sequence[pd.DataFrame], compaction_start: int | None):
    """Fig 4.8: MAE of the x-velocity (plain, left) and micro-/macro-classifiers (dashed,
    right) against iterations, mean ± std over runs."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    allc = pd.concat(curves, ignore_index=True)
    g = allc.groupby("iteration")
    m, s = g.mae_x.mean(), g.mae_x.std(ddof=1).fillna(0.0)
    fig, ax = plt.subplots(figsize=(6.8, 4.0))
    ax.plot(m.index, m, "-", color="tab:blue", label="MAE of ν̂_x")
    ax.fill_between(m.index, m - s, m + s, color="tab:blue", alpha=0.2)
    ax.set_xlabel("iterations (10 ms control steps)")
    ax.set_ylabel("MAE of the x velocity (m/s)", color="tab:blue")
    ax2 = ax.twinx()
    for col, style, label in (("n_micro", "--", "micro-classifiers"),
                              ("n_macro", ":", "macro-classifiers")):
        ax2.plot(g[col].mean().index, g[col].mean(), style, color="tab:red", label=label)
    ax2.set_ylabel("classifiers", color="tab:red")
    if compaction_start is not None:
        ax.axvline(compaction_start, color="0.5", lw=0.8)
    lines = ax.get_lines()[:1] + ax2.get_lines()
    ax.legend(lines, [ln.get_label() for ln in lines], fontsize=8, loc="upper right")
    ax.grid(alpha=0.3)
    ax.set_title(f"Fig 4.8: XCSF learning online while reaching (mean ± std, {len(curves)} "
                 "runs)", fontsize=10)
    fig.tight_layout()
    return fig


def fig_kp(ts: pd.DataFrame, precision: float):
    """Fig 4.9: end-effector error to successive random goals, one line per K_p."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.0, 3.8))
    for kp, g in ts.groupby("kp"):
        ax.semilogy(g.t, g.err, lw=1.0, label=f"K_p = {kp:g} s⁻¹")
    ax.axhline(precision, color="k", ls=":", lw=0.8, label="precision 0.01 m")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("‖ξ† − ξ‖ (m)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    ax.set_title("Fig 4.9: reaching successive goals with the compacted XCSF model", fontsize=10)
    fig.tight_layout()
    return fig


def fig_kp_misses(att: pd.DataFrame, precision: float):
    """Why goals of Fig 4.9 are missed, every seed: (a) success rate per K_p under both
    protocols; (b) time to reach against the exponential-approach time ln(d0/p)/K_p of Eq. 3.6
    (learnt model, and the exact controller replayed from the same state); (c) the classes of
    the missed goals per K_p; (d) each finished attempt's fraction of the path where
    sym(J Ĵ⁺) has a negative eigenvalue against the learnt Jacobian's relative error."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fin = att[att.finished]
    fig, ax = plt.subplots(2, 2, figsize=(10.0, 7.6))
    a = ax[0, 0]
    kps = sorted(fin.kp.unique())
    width = 0.38
    for j, (protocol, label) in enumerate((("fixed", "fixed timeout"),
                                           ("gain_scaled", "timeout max(fixed, n/K_p)"))):
        sub = fin[fin.protocol == protocol]
        if not len(sub):
            continue
        rate = sub.groupby("kp").reached.mean().reindex(kps)
        a.bar(np.arange(len(kps)) + (j - 0.5) * width, rate, width, label=label)
    a.axhline(0.95, color="k", ls=":", lw=0.8, label="criterion 0.95")
    a.set_xticks(np.arange(len(kps)), [f"{k:g}" for k in kps])
    a.set_xlabel("K_p (s⁻¹)")
    a.set_ylabel("goals reached (finished attempts)")
    a.set_ylim(0, 1.05)
    a.legend(fontsize=7, loc="lower right")
    a.set_title("(a) success rate per gain", fontsize=9)
    a = ax[0, 1]
    fx = fin[fin.protocol == "fixed"]
    lim = max(float(fx.t_exp.max()), 1e-3) * 1.2 if len(fx) else 1.0
    for kp, g in fx.groupby("kp"):
        ok = g[g.reached]
        (line,) = a.plot(ok.t_exp, ok.duration, "o", ms=3, alpha=0.7, label=f"K_p = {kp:g}")
        a.plot(g.t_exp, g.exact_time, "+", ms=5, color=line.get_color(), alpha=0.7)
        miss = g[~g.reached]
        a.plot(miss.t_exp, miss.duration, "x", ms=7, mew=2, color=line.get_color())
    line_t = np.linspace(lim / 50.0, lim, 50)
    a.plot(line_t, line_t, "k-", lw=0.8, label="t = ln(d0/p)/K_p")
    a.set_xlabel("exponential-approach time ln(d0/0.01)/K_p (s)")
    a.set_ylabel("time to reach (s); × missed at timeout")
    a.set_yscale("log")
    a.legend(fontsize=7, ncol=2)
    a.set_title("(b) learnt model (o, ×) and exact controller (+) from the same state",
                fontsize=9)
    a = ax[1, 0]
    classes = list(ATTEMPT_CLASSES[1:])
    bottom = np.zeros(len(kps))
    for c in classes:
        n = fx[fx["class"] == c].groupby("kp").size().reindex(kps, fill_value=0).to_numpy()
        a.bar(np.arange(len(kps)), n, 0.6, bottom=bottom, label=c)
        bottom += n
    unf = att[(att.protocol == "fixed") & ~att.finished]
    unf_stuck = unf[unf.loop_eig_min_end < 0].groupby("kp").size().reindex(
        kps, fill_value=0).to_numpy()
    a.plot(np.arange(len(kps)), unf_stuck, "k_", ms=14, mew=2,
           label="unfinished at the end, sym(JĴ⁺) indefinite")
    a.set_xticks(np.arange(len(kps)), [f"{k:g}" for k in kps])
    a.set_xlabel("K_p (s⁻¹)")
    a.set_ylabel("missed goals (fixed protocol, all seeds)")
    a.legend(fontsize=7)
    a.set_title("(c) classes of the misses", fontsize=9)
    a = ax[1, 1]
    for reached, style, label in ((True, "o", "reached"), (False, "x", "missed")):
        g = fx[fx.reached == reached]
        a.plot(g.jac_rel_err_mean, g.loop_eig_neg_frac, style, ms=4 if reached else 7,
               alpha=0.6 if reached else 1.0, label=label)
    a.set_xlabel("mean ‖Ĵ − J‖_F / ‖J‖_F along the attempt")
    a.set_ylabel("fraction of the attempt with λ_min(sym(JĴ⁺)) < 0")
    a.legend(fontsize=7)
    a.set_title("(d) where the learnt Ĵ makes the loop indefinite (sym(JĴ⁺) ⊁ 0)", fontsize=9)
    for a in ax.flat:
        a.grid(alpha=0.3)
    fig.suptitle(f"Fig 4.9 diagnostics: {att.seed.nunique() if 'seed' in att else 1} runs, "
                 f"precision {precision:g} m", fontsize=10)
    fig.tight_layout()
    return fig


def miss_table(att: pd.DataFrame) -> pd.DataFrame:
    """Counts per (protocol, K_p): finished attempts, reached, each miss class, unfinished
    attempts, success rate over finished attempts."""
    rows = []
    for (protocol, kp), g in att.groupby(["protocol", "kp"], sort=True):
        fin = g[g.finished]
        row = {"protocol": protocol, "kp": kp, "timeout": float(g.timeout.iloc[0]),
               "finished": len(fin), "reached": int(fin.reached.sum())}
        for c in ATTEMPT_CLASSES[1:]:
            row[c] = int((fin["class"] == c).sum())
        row["unfinished"] = int((~g.finished).sum())
        row["success_rate"] = row["reached"] / len(fin) if len(fin) else float("nan")
        rows.append(row)
    return pd.DataFrame(rows)


# ------------------------------------------------------------------ Fig 4.10 over seeds
def path_novelty(q_before: np.ndarray, q_path: np.ndarray) -> float:
    """Mean joint-space distance (rad, on the torus q mod 2π) from each configuration of a
    path to the nearest configuration visited before it: how far a reach goes from the data
    the online model has learnt from (inf if nothing was visited before)."""
    from scipy.spatial import cKDTree

    if len(q_before) == 0:
        return float("inf")
    tree = cKDTree(wrap_joint(q_before), boxsize=TWO_PI)
    # a point at exactly 2π would fall outside the periodic box
    d, _ = tree.query(np.minimum(wrap_joint(q_path), np.nextafter(TWO_PI, 0.0)))
    return float(np.mean(d))


def posture_drift(t: np.ndarray, q: np.ndarray, t_ends: np.ndarray) -> np.ndarray:
    """For each reach k of the cyclic two-goal task of §4.3.1, the joint-space distance (rad,
    angles wrapped to [−π, π)) between the configurations at which reach k and reach k − 2
    arrived at the same goal; NaN for the first two. The task fixes only the end-effector
    (2 of 3 DOF): a nonzero value is the posture moving along the self-motion manifold."""
    idx = np.minimum(np.searchsorted(t, np.asarray(t_ends, float) - 1e-9), len(t) - 1)
    arrive = q[idx]
    out = np.full(len(idx), np.nan)
    if len(idx) > 2:
        d = np.mod(arrive[2:] - arrive[:-2] + np.pi, TWO_PI) - np.pi
        out[2:] = np.linalg.norm(d, axis=1)
    return out


def under_seed_table(
    runs: dict[int, tuple[pd.DataFrame, pd.DataFrame]], precision: float,
    final_window: Sequence[float] = (36.0, 40.0),
) -> pd.DataFrame:
    """One row per seed of Fig 4.10 (``runs``: seed -> (time series, reaches table)): reaches
    completed, the first and last reach (duration, deviation from the straight segment), when
    the last reach starts, its novelty (:func:`path_novelty`), whether it is straight
    (deviation ≤ precision, the ch4.xcsf.trajectories_straight_40s criterion), and over the
    reaches ending in ``final_window`` (Fig 4.10d: 36-40 s) the median deviation and the
    fraction that are straight."""
    lo, hi = float(final_window[0]), float(final_window[1])
    rows = []
    for seed, (ts, reaches) in sorted(runs.items()):
        q = ts[["q1", "q2", "q3"]].to_numpy()
        t = ts.t.to_numpy()
        row: dict[str, Any] = {"seed": seed, "n_reaches": len(reaches)}
        if len(reaches):
            first, last = reaches.iloc[0], reaches.iloc[-1]
            before = t < last.t_start - 1e-9
            during = (t >= last.t_start - 1e-9) & (t <= last.t_end + 1e-9)
            row.update({
                "first_duration": float(first.duration),
                "first_deviation": float(first.max_deviation),
                "last_t_start": float(last.t_start), "last_duration": float(last.duration),
                "deviation_final": float(last.max_deviation),
                "deviation_median": float(reaches.max_deviation.median()),
                "reach_time_mean": float(reaches.duration.mean()),
                "novelty_last": path_novelty(q[before], q[during]),
                "straight": bool(last.max_deviation <= precision),
            })
            drift = posture_drift(t, q, reaches.t_end.to_numpy())
            in_win = (reaches.t_end >= lo - 1e-9).to_numpy() & (
                reaches.t_end <= hi + 1e-9).to_numpy()
            row["posture_drift_mean"] = float(np.nanmean(drift)) if len(drift) > 2 else np.nan
            row["posture_drift_final_window"] = (
                float(np.nanmean(drift[in_win])) if np.any(in_win & np.isfinite(drift))
                else float("nan"))
            fin = reaches[(reaches.t_end >= lo - 1e-9) & (reaches.t_end <= hi + 1e-9)]
            row["final_window_reaches"] = len(fin)
            row["final_window_deviation_median"] = (
                float(fin.max_deviation.median()) if len(fin) else float("nan"))
            row["final_window_straight_frac"] = (
                float((fin.max_deviation <= precision).mean()) if len(fin) else float("nan"))
        rows.append(row)
    return pd.DataFrame(rows)


def fig_under_seeds(
    runs: dict[int, tuple[pd.DataFrame, pd.DataFrame]], table: pd.DataFrame, points,
    precision: float,
):
    """Fig 4.10 over every seed: the last completed reach of each run (small multiples, the
    straight segment dashed, straight runs titled in green)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n = len(runs)
    cols = min(5, n)
    rows = int(np.ceil(n / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(2.3 * cols, 2.3 * rows + 0.4), squeeze=False)
    pts = np.asarray(points, float)
    info = table.set_index("seed")
    for a, (seed, (ts, reaches)) in zip(axes.flat, sorted(runs.items()), strict=False):
        a.plot(pts[:, 0], pts[:, 1], "k--", lw=0.7)
        a.plot(pts[:, 0], pts[:, 1], "ko", ms=3)
        if len(reaches):
            last = reaches.iloc[-1]
            sel = (ts.t >= last.t_start - 1e-9) & (ts.t <= last.t_end + 1e-9)
            a.plot(ts.ee_x[sel], ts.ee_y[sel], "-", color="tab:blue", lw=1.2)
            r = info.loc[seed]
            a.set_title(f"s{seed}: {100 * r.deviation_final:.1f} cm, {int(r.n_reaches)} reaches",
                        fontsize=8, color="tab:green" if r.straight else "tab:red")
        else:
            a.set_title(f"s{seed}: no reach", fontsize=8, color="tab:red")
        a.set_aspect("equal", adjustable="datalim")
        a.tick_params(labelsize=6)
        a.grid(alpha=0.3)
    for a in list(axes.flat)[n:]:
        a.axis("off")
    fig.suptitle("Fig 4.10, every seed: the last completed reach of the 40 s run (green: "
                 f"within {100 * precision:g} cm of the straight segment)", fontsize=9)
    fig.tight_layout()
    return fig


def fig_under_deviation(
    runs: dict[int, tuple[pd.DataFrame, pd.DataFrame]], table: pd.DataFrame, precision: float,
):
    """Fig 4.10 over every seed: (a) each reach's largest deviation from the straight segment
    against the time it ends, one line per seed (green: the last reach is straight); (b) the
    last reach's deviation against its novelty (:func:`path_novelty`); (c) over the reaches
    ending in the last window, the median deviation against the posture drift
    (:func:`posture_drift`)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    info = table.set_index("seed")
    fig, ax = plt.subplots(1, 3, figsize=(14.0, 3.8))
    for seed, (_, reaches) in sorted(runs.items()):
        if not len(reaches):
            continue
        ok = bool(info.loc[seed].straight)
        ax[0].semilogy(reaches.t_end, reaches.max_deviation, "-", lw=0.8, alpha=0.7,
                       color="tab:green" if ok else "tab:red")
    ax[0].axhline(precision, color="k", ls=":", lw=0.8)
    ax[0].set_xlabel("end of the reach (s)")
    ax[0].set_ylabel("largest deviation from the segment (m)")
    ax[0].set_title("(a) deviation per reach, one line per seed", fontsize=9)
    t = table.dropna(subset=["deviation_final"])
    for ok, color in ((True, "tab:green"), (False, "tab:red")):
        g = t[t.straight == ok]
        ax[1].loglog(g.novelty_last, g.deviation_final, "o", color=color,
                     label="straight" if ok else "not straight")
        for _, r in g.iterrows():
            ax[1].annotate(f"{int(r.seed)}", (r.novelty_last, r.deviation_final), fontsize=6)
    ax[1].axhline(precision, color="k", ls=":", lw=0.8)
    ax[1].set_xlabel("novelty of the last reach: mean distance to visited q (rad)")
    ax[1].set_ylabel("deviation of the last reach (m)")
    ax[1].legend(fontsize=7)
    ax[1].set_title("(b) last reach against what the model has seen", fontsize=9)
    for ok, color in ((True, "tab:green"), (False, "tab:red")):
        g = t[t.straight == ok]
        ax[2].loglog(g.posture_drift_final_window, g.final_window_deviation_median, "o",
                     color=color, label="straight" if ok else "not straight")
        for _, r in g.iterrows():
            ax[2].annotate(f"{int(r.seed)}", (r.posture_drift_final_window,
                                              r.final_window_deviation_median), fontsize=6)
    ax[2].axhline(precision, color="k", ls=":", lw=0.8)
    ax[2].set_xlabel("posture drift between arrivals at the same goal (rad)")
    ax[2].set_ylabel("median deviation of the reaches (m)")
    ax[2].legend(fontsize=7)
    ax[2].set_title("(c) last window (Fig 4.10d): self-motion against deviation", fontsize=9)
    for a in ax:
        a.grid(alpha=0.3)
    fig.tight_layout()
    return fig
