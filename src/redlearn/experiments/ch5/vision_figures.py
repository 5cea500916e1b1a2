"""The vision stage's figures (issue 29): camera frames with the detections, the estimate's error
against depth, learning from vision, and the circle closed on vision beside chapter 5's.

The functions use matplotlib's current backend (the workflow's job selects Agg; a notebook keeps
its inline one)."""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from redlearn.experiments.common.board import to_board

STREAM_STYLE = {"vision": "-", "raw": ":", "encoders": "--"}
CONFIG_COLOR = {"encoders-analytic": "0.5", "vision-analytic": "k", "encoders-lwpr": "C0",
                "vision-lwpr": "C1", "encoders-lwpr_vision": "C4", "vision-lwpr_vision": "C3"}


def _plt():
    import matplotlib.pyplot as plt

    return plt


def shown_runs(runs: list, configs: tuple[str, ...] = ("vision-lwpr", "vision-analytic",
                                                       "vision-lwpr_vision")) -> dict:
    """The run each experiment's camera frame is taken from: the body with the hand off if it
    ran (else the first), the first seed, the first vision config of ``configs`` that ran."""
    out = {}
    for exp in dict.fromkeys(r[0] for r in runs):
        mine = [r for r in runs if r[0] == exp]
        bodies = [r[1] for r in mine]
        body = "hand_off" if "hand_off" in bodies else bodies[0]
        seed = min(r[3] for r in mine)
        for c in configs:
            if (exp, body, c, seed) in [tuple(r) for r in mine]:
                out[exp] = (exp, body, c, seed)
                break
    return out


def frames_figure(frames: dict[str, tuple[dict, dict]]):
    """``frames``: experiment → (header, arrays) of a run's ``frame.npz``; one row per
    experiment, one column per eye."""
    plt = _plt()
    fig, axes = plt.subplots(len(frames), 2, figsize=(8.0, 3.2 * len(frames)), squeeze=False)
    for row, (label, (header, a)) in zip(axes, frames.items(), strict=True):
        for ax, side in zip(row, ("left", "right"), strict=True):
            ax.set_xticks([])
            ax.set_yticks([])
            if not header.get("has_frame"):
                ax.set_title(f"{label}: no camera frame")
                continue
            ax.imshow(a[f"image_{side}"])
            for key, marker, color, name in (("truth", "x", "yellow", "true fingertip"),
                                             ("detected", "+", "cyan", "detected"),
                                             ("estimate", "o", "magenta", "filtered estimate")):
                uv = a[f"{key}_{side}"]
                if np.all(np.isfinite(uv)):
                    ax.plot(uv[0], uv[1], marker, mfc="none", color=color, ms=9, mew=1.5,
                            label=name)
            ax.set_title(f"{label}, {side} eye, t = {header['t']:.2f} s", fontsize=9)
    axes[0, 0].legend(loc="lower left", fontsize=7, framealpha=0.8)
    fig.tight_layout()
    return fig


def depth_figure(acc: pd.DataFrame):
    """Median (and inter-quartile band) of the estimate's error against depth, per pixel
    noise."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(5.5, 4.0))
    for noise, g in acc.groupby("pixel_noise"):
        q = g.groupby("depth").error.quantile([0.25, 0.5, 0.75]).unstack() * 1e3
        ax.plot(q.index, q[0.5], "o-", label=f"{noise:g} px")
        ax.fill_between(q.index, q[0.25], q[0.75], alpha=0.2)
    miss = acc.error.isna().mean()
    ax.set_yscale("log")
    ax.set_xlabel("depth from the eyes (m)")
    ax.set_ylabel("triangulation error (mm)")
    ax.set_title(f"stereo estimate against the truth (misses: {miss:.0%})", fontsize=10)
    ax.legend(title="pixel noise", fontsize=8)
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    return fig


def learning_figure(curves: dict[tuple[str, int], pd.DataFrame]):
    """Per body (columns): LWPR's position RMSE (top) and every learner's velocity NMSE
    (bottom) after each pass, per learner and stream, median over the seeds."""
    plt = _plt()
    bodies = list(dict.fromkeys(b for b, _ in curves))
    fig, axes = plt.subplots(2, len(bodies), figsize=(5.0 * len(bodies), 7.0), squeeze=False)
    all_rows = pd.concat([c.assign(body=b, seed=s) for (b, s), c in curves.items()])
    colors = {"lwpr": "C0", "lwpr_refined": "C2", "xcsf": "C3"}
    for col, body in enumerate(bodies):
        rows = all_rows[all_rows.body == body]
        for (learner, stream), g in rows.groupby(["learner", "stream"]):
            # per pass (the seeds' frames, hence samples per pass, differ): the median over
            # the seeds, at their mean number of samples
            med = g.groupby("pass")[["samples", "pos_rmse_m", "vel_nmse"]].agg(
                {"samples": "mean", "pos_rmse_m": "median", "vel_nmse": "median"})
            kw = {"ls": STREAM_STYLE[stream], "color": colors.get(learner, "k"),
                  "label": f"{learner}, {stream}"}
            if learner != "xcsf":
                axes[0, col].plot(med.samples, med.pos_rmse_m * 1e3, **kw)
            axes[1, col].plot(med.samples, med.vel_nmse, **kw)
        axes[0, col].set_title(f"body: {body}", fontsize=10)
        axes[0, col].set_ylabel("position RMSE against the truth (mm)")
        axes[1, col].set_ylabel("velocity NMSE against the truth")
        axes[1, col].set_yscale("log")
        for ax in axes[:, col]:
            ax.set_xlabel("samples learnt")
            ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7)
    axes[1, 0].legend(fontsize=7)
    fig.tight_layout()
    return fig


def circle_figure(runs: dict[tuple, pd.DataFrame], ch5: tuple[int, pd.DataFrame] | None,
                  params: dict[str, Any]):
    """Per body (columns): the true fingertip's circle in the board plane (top) and its depth
    (bottom) for each config of the first seed; ``ch5`` (seed, time series), chapter 5's robot
    circle with its lwpr model, drawn beside the ``exact`` body's (the body it ran)."""
    plt = _plt()
    b = params["board"]
    bodies = list(dict.fromkeys(r[1] for r in runs))
    fig, axes = plt.subplots(2, len(bodies), figsize=(5.0 * len(bodies), 8.0), squeeze=False)
    after = float(params["score_after"])
    for col, body in enumerate(bodies):
        ax, axd = axes[0, col], axes[1, col]
        seed = min(r[3] for r in runs if r[1] == body)
        shown = [(r, ts) for r, ts in runs.items() if r[1] == body and r[3] == seed]
        if ch5 is not None and body == "exact":
            shown.append((("circle", body, f"chapter 5 robot, lwpr, seed {ch5[0]}", ch5[0]),
                          ch5[1]))
        for (_, _, config, _), ts in shown:
            T = to_board(ts[["true_x", "true_y", "true_z"]].to_numpy(), b)
            keep = ts.t.to_numpy() >= after
            color = CONFIG_COLOR.get(config, "0.7")
            ls = ":" if config.startswith("chapter") else "-"
            ax.plot(T[keep, 0], T[keep, 2], ls, color=color, lw=1.0, label=config)
            axd.plot(ts.t[keep], 1e3 * T[keep, 1], ls, color=color, lw=1.0, label=config)
        th = np.linspace(0, 2 * np.pi, 200)
        c = [float(v) for v in b["centre_yz"]]
        r = float(params["radius"])
        ax.plot(c[0] + r * np.cos(th), c[1] + r * np.sin(th), "k--", lw=0.8, label="reference")
        ax.set_aspect("equal")
        ax.set_title(f"body: {body}, seed {seed}: the true fingertip", fontsize=10)
        ax.set_xlabel("x₀ (m)")
        ax.set_ylabel("z₀ (m)")
        axd.set_xlabel("t (s)")
        axd.set_ylabel("true depth y₀ (mm; 0 = touching)")
        for a in (ax, axd):
            a.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    return fig
