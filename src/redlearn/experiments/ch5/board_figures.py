"""The numpad and the circle (:mod:`.board`) drawn from the runs' time series (Fig 5.4,
Fig 5.6-5.7), the board's geometry they share with the runs, and the stiffness sweep's table,
metrics and figure (§5.4). Imports no robot model, simulator or control loop."""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from redlearn.experiments.common.board import key_positions, to_board


def _series(runs: dict, backend: str, model: str, board: dict) -> list[np.ndarray]:
    return [to_board(ts[["x", "y", "z"]].to_numpy(), board) for ts in runs.get((backend, model),
                                                                                 [])]


def numpad_figure(runs: dict, params: dict[str, Any]):
    """Fig 5.4: the fingertip in the board plane, simulator and robot, each model's first seed,
    the keys drawn with their press tolerance."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    b = params["board"]
    keys = key_positions(b)
    fig, ax = plt.subplots(figsize=(5.5, 5.0))
    tol = params["press_tol"]
    for k, pos in keys.items():
        x0, _, z0 = to_board(pos, b)
        ax.add_patch(plt.Rectangle((x0 - tol[0], z0 - tol[2]), 2 * tol[0], 2 * tol[2],
                                   fill=False, color="0.6"))
        ax.text(x0, z0, str(k), ha="center", va="center", color="0.4")
    styles = {"simulator": "-", "robot": "--"}
    colours = {"analytic": "0.3", "lwpr": "C0", "lwpr_fixed_D": "C2"}
    for backend, model in sorted(runs):
        P = _series(runs, backend, model, b)[0]
        ax.plot(P[:, 0], P[:, 2], styles[backend], color=colours.get(model, "C1"), lw=1.2,
                label=f"{backend}, {model}")
    ax.set(xlabel="x₀ (m, along the board)", ylabel="z₀ (m)", aspect="equal",
           title="Fig 5.4: numpad 1-5-9-3")
    ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


def circle_figures(runs: dict, params: dict[str, Any]):
    """Fig 5.6 (the board plane, simulator against robot) and Fig 5.7 (the depth over x₀,
    simulator and robot), each model's first seed."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    b = params["board"]
    colours = {"analytic": "0.3", "lwpr": "C0", "lwpr_fixed_D": "C2"}
    styles = {"simulator": "-", "robot": "--"}
    fig6, ax = plt.subplots(figsize=(5.2, 5.0))
    fig7, axes = plt.subplots(1, 2, figsize=(10, 3.5), squeeze=False)
    t_score = float(params["score_after"])
    for (backend, model), series in sorted(runs.items()):
        ts = series[0]
        keep = ts.t.to_numpy() >= t_score
        P = to_board(ts[["x", "y", "z"]].to_numpy()[keep], b)
        ax.plot(P[:, 0], P[:, 2], styles[backend], color=colours.get(model, "C1"), lw=1.0,
                label=f"{backend}, {model}")
        a = axes[0][0 if backend == "simulator" else 1]
        a.plot(P[:, 0], 1000 * P[:, 1], color=colours.get(model, "C1"), lw=0.8, label=model)
    ax.set(xlabel="x₀ (m)", ylabel="z₀ (m)", aspect="equal",
           title="Fig 5.6: the circle in the board plane")
    ax.legend(fontsize=7)
    for a, name in zip(axes[0], ("(a) simulator", "(b) robot"), strict=True):
        a.axhline(0.0, color="0.6", lw=0.8)
        a.set(xlabel="x₀ (m)", ylabel="depth y₀ (mm)", title=f"Fig 5.7 {name}")
        a.legend(fontsize=7)
    fig6.tight_layout()
    fig7.tight_layout()
    return fig6, fig7


# ----------------------------------------------------------------------------- stiffness sweep
def stiffness_table(rows: list[dict[str, Any]]) -> pd.DataFrame:
    """One row per (gain scale, torque scale): the circle's scores."""
    return pd.DataFrame(rows).sort_values(["torque_scale", "gain_scale"]).reset_index(drop=True)


def stiffness_metrics(table: pd.DataFrame, model: str) -> dict[str, dict[str, Any]]:
    """The stiffest setting against the default (scales 1, 1): roundness, in-plane error and
    largest depth, as ratios (< 1: stiffer joints draw better, §5.4)."""
    default = table[(table.gain_scale == 1.0) & (table.torque_scale == 1.0)]
    stiff = table[(table.gain_scale == table.gain_scale.max())
                  & (table.torque_scale == table.torque_scale.max())]
    pre = f"ch5.stiffness.{model}"
    out = {}
    for col in ("roundness", "plane_err_rms", "depth_err_max"):
        ok = len(default) == 1 and len(stiff) == 1 and float(default[col].iloc[0]) > 0
        out[f"{pre}.{col}_stiffest_over_default"] = {
            "value": float(stiff[col].iloc[0] / default[col].iloc[0]) if ok else float("nan"),
            "unit": "1"}
    return out


def stiffness_figure(table: pd.DataFrame, simulator: dict[str, float] | None = None):
    """The circle's roundness, in-plane error and largest depth against the velocity PID's gain
    scale, one line per torque-limit scale; the simulator backend's values dotted."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cols = (("roundness", "roundness (std r / mean r)", 1.0),
            ("plane_err_rms", "in-plane error rms (cm)", 100.0),
            ("depth_err_max", "largest depth (mm)", 1000.0))
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.6))
    for ax, (col, label, k) in zip(axes, cols, strict=True):
        for ts, g in table.groupby("torque_scale"):
            ax.plot(g.gain_scale, k * g[col], marker="o", label=f"torque limits × {ts:g}")
        if simulator is not None and col in simulator:
            ax.axhline(k * simulator[col], color="0.4", ls=":", label="simulator backend")
        ax.set(xscale="log", xlabel="velocity-PID gains × (K_v, K_i)", ylabel=label)
        scales = sorted(table.gain_scale.unique())
        ax.set_xticks(scales, [f"{v:g}" for v in scales])
        ax.minorticks_off()
        ax.legend(fontsize=7)
    fig.suptitle("How stiff must the joints be? The circle on the robot backend (§5.4)")
    fig.tight_layout()
    return fig
