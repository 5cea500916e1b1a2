"""Fig 5.2 (:mod:`.tasks`) from the runs' time series: the figure, the arm in 3-D, the
robot-against-simulator scores, and the goal and task-1 transient they share with the runs.
Imports no simulator or control loop (the arm figure takes an :class:`ICubArm` built by the
caller)."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

if TYPE_CHECKING:  # annotations only: ICubArm loads Pinocchio
    from redlearn.robots.icub import ICubArm


def read_runs(keys, paths) -> dict[tuple[str, str], list[pd.DataFrame]]:
    """The time series of a stage's runs, by (backend, model), in seed order: ``keys`` are
    their (backend, model, seed), ``paths`` their parquet files."""
    runs: dict[tuple[str, str], list[pd.DataFrame]] = {}
    for (backend, model, _seed), path in zip(keys, paths, strict=True):
        runs.setdefault((backend, model), []).append(pd.read_parquet(path))
    return runs


GOAL_FRAMES = ("start_fingertip", "root_link")


def goal_position(arm: ICubArm, q0: np.ndarray, params: dict[str, Any]) -> np.ndarray:
    """ξ† in root_link: the thesis's (0.00, -0.05, 0.03) m in the frame ``goal_frame``:
    ``root_link`` (the printed "absolute coordinates" read in iCub's waist frame: out of the
    fingertip's reach within the joint limits, 7 cm at best) or ``start_fingertip``
    (root_link's axes, origin at the fingertip at the start posture: a goal the arm can
    reach, 5.8 cm away)."""
    frame = params["goal_frame"]
    if frame not in GOAL_FRAMES:
        raise ValueError(f"goal_frame must be one of {GOAL_FRAMES}, got {frame!r}")
    goal = np.asarray(params["goal"], dtype=float)
    return goal + (arm.position(q0, "fingertip") if frame == "start_fingertip" else 0.0)


def transient(err: np.ndarray, tol: float) -> float:
    """Largest rise of task 1's error after it first comes within ``tol`` of its goal (0 if it
    never does, or never rises)."""
    inside = np.nonzero(err <= tol)[0]
    if inside.size == 0:
        return float("nan")
    k = inside[0]
    return float(max(0.0, np.max(err[k:]) - err[k]))


def coupling_metrics(sim: pd.DataFrame, rob: pd.DataFrame, conv_tol: float, model: str
                     ) -> dict[str, dict[str, Any]]:
    """Robot against simulator, one seed and task model (§5.3: "the much smaller perturbations
    induced by the second task on the first task in the case of the real robot"): task 1's
    transient on the robot over the simulator's (NaN when the simulator shows none)."""
    ts, tr = transient(sim.err1.to_numpy(), conv_tol), transient(rob.err1.to_numpy(), conv_tol)
    ratio = tr / ts if ts > 0 else float("nan")
    return {f"ch5.tasks_compare.{model}.transient_robot_over_sim": {"value": ratio, "unit": "1"}}


def figure(runs: dict[tuple[str, str], list[pd.DataFrame]]):
    """Fig 5.2: both tasks' errors over time, simulator (a) and robot (b), one line per model,
    median over seeds with the min-max band."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    backends = sorted({b for b, _ in runs}, key=lambda b: ("simulator", "robot").index(b))
    fig, axes = plt.subplots(1, len(backends), figsize=(5.5 * len(backends), 3.8), sharey=True,
                             squeeze=False)
    styles = {"analytic": ":", "lwpr": "-", "lwpr_fixed_D": "--", "xcsf": "-."}
    for ax, backend in zip(axes[0], backends, strict=True):
        for (b, model), series in sorted(runs.items()):
            if b != backend:
                continue
            t = series[0].t.to_numpy()
            for col, colour, label in (("err1", "C0", "ε1"), ("err2", "C3", "ε2")):
                E = np.array([s[col].to_numpy() for s in series])
                ax.plot(t, np.median(E, axis=0), styles.get(model, "--"), color=colour,
                        label=f"{label}{backend[0].upper()} ({model})")
                if len(series) > 1:
                    ax.fill_between(t, E.min(0), E.max(0), color=colour, alpha=0.15)
        ax.set(xlabel="t (s)", title=f"({'ab'[backends.index(backend)]}) {backend}")
        ax.legend(fontsize=7)
    axes[0][0].set_ylabel("operational error (m)")
    fig.tight_layout()
    return fig


def arm_figure(arm: ICubArm, runs: dict[tuple[str, str], list[pd.DataFrame]], goal: np.ndarray):
    """The arm in 3-D (root_link) at the start and at the end of Fig 5.2's run, one panel per
    backend (the first seed of each model: the fingertip's path, the arm drawn for the exact
    model), the common goal marked."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    backends = sorted({b for b, _ in runs}, key=lambda b: ("simulator", "robot").index(b))
    fig = plt.figure(figsize=(5.5 * len(backends), 5.0))
    colours = {"analytic": "0.2", "lwpr": "C0", "lwpr_fixed_D": "C2", "xcsf": "C1"}
    for j, backend in enumerate(backends):
        ax = fig.add_subplot(1, len(backends), j + 1, projection="3d")
        for (b, model), series in sorted(runs.items()):
            if b != backend:
                continue
            ts = series[0]
            ax.plot(ts.fingertip_x, ts.fingertip_y, ts.fingertip_z, color=colours.get(model, "C3"),
                    lw=1.0, label=f"fingertip, {model}")
            if model == "analytic":
                Q = ts[[f"q{i + 1}" for i in range(arm.n)]].to_numpy()
                for q, style, when in ((Q[0], ":", "start"), (Q[-1], "-", "end")):
                    P = arm.chain_points(q)
                    ax.plot(P[:, 0], P[:, 1], P[:, 2], style, marker="o", color="0.5", lw=2.0,
                            label=f"arm at the {when} (exact model)")
        ax.scatter(*goal, marker="*", s=120, color="C3", label="ξ1† = ξ2†")
        ax.set(xlabel="x (m)", ylabel="y (m)", zlabel="z (m)", title=backend)
        ax.legend(fontsize=6, loc="upper left")
    fig.tight_layout()
    return fig
