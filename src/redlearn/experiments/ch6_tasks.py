"""Chapter 6, §6.1.1 (Fig 6.2-6.4, Algorithm 5): two compatible tasks under torque control,
the inverse dynamics learnt by LWPR.

Task 1 holds the end-effector at ξ1† = (0.00, 0.50) m (K_p1 = 40 s⁻¹); task 2 sends the wrist
alternately to x = −0.15 and +0.15 m (K_p2 = 0.5 s⁻¹), the goal switching when it is within
0.001 m; projection method (Eq. 3.7), τ = ID(q, q̇, q̈*) with q̈* = (q̇* − q̇)/dt.

The learnt inverse dynamics is first bootstrapped on random states (Fig 6.1's protocol), then
refined along this very trajectory while the analytic ID drives the arm, with init_D 5 for
the receptive fields created then (Fig 6.2: "After few forward and backward movements, it
becomes possible to control the system as accurately as with the analytical model"). After
each number of refining movements in ``refine_movements`` a copy of the model controls the
arm on its own (learning on, §6.1.1: "Learning is still active during evaluation") from the
same start, and its end-effector error is compared with the analytic ID's (Fig 6.4).
"""

from __future__ import annotations

import copy
from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd

from redlearn.control import (
    AnalyticDynamics,
    AnalyticTaskModel,
    ControlLoop,
    FixedGoal,
    GoalSequence,
    Task,
    TaskController,
)
from redlearn.control.ik import solve_ik
from redlearn.experiments import ch6_id
from redlearn.experiments.ch4 import Setup
from redlearn.learners.dynamics_models import LWPRDynamicsModel
from redlearn.robots.analytic import AnalyticArm
from redlearn.sim.pybullet_backend import PyBulletArm

FRAMES = ("wrist", "ee")


def start_posture(analytic: AnalyticArm, ee_goal: Sequence[float], wrist_x: float,
                  guess: Sequence[float]) -> np.ndarray:
    """The configuration with the end-effector at ``ee_goal`` and the wrist at x =
    ``wrist_x`` (three equations, three joints), by RMRC steps from ``guess``."""
    def stacked(q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        xe, Je = analytic.position_jacobian(q, "ee")
        xw, Jw = analytic.position_jacobian(q, "wrist")
        return np.concatenate([xe, xw[:1]]), np.vstack([Je, Jw[:1]])

    return solve_ik(stacked, np.array([*ee_goal, wrist_x], dtype=float), np.asarray(guess))


def _tasks(analytic: AnalyticArm, params: dict[str, Any]) -> tuple[list[Task], GoalSequence]:
    """Task 1 (end-effector, fixed) and task 2 (wrist x, alternating goals), analytic
    kinematics (the learnt kinematics condition is the next stage of issue 11)."""
    wrist_goals = GoalSequence([[float(x)] for x in params["wrist_goals"]],
                               float(params["precision"]))
    t1 = Task("ee", AnalyticTaskModel(analytic, "ee"), FixedGoal(params["ee_goal"]),
              TaskController(2, kp=float(params["kp1"])))
    t2 = Task("wrist", AnalyticTaskModel(analytic, "wrist"), wrist_goals,
              TaskController(1, kp=float(params["kp2"])), components=(0,))
    return [t1, t2], wrist_goals


def _loop(setup: Setup, analytic: AnalyticArm, sim: PyBulletArm, params: dict[str, Any],
          dynamics, observers=()) -> tuple[ControlLoop, GoalSequence]:
    tasks, goals = _tasks(analytic, params)
    gain = params.get("velocity_gain")
    loop = ControlLoop(sim, tasks, dynamics, method="projection", record_frames=FRAMES,
                       sv_tol=setup.sv_tol, damping=setup.damping,
                       velocity_gain=None if gain is None else float(gain),
                       observers=observers)
    return loop, goals


def run_test(setup: Setup, analytic: AnalyticArm, q0: np.ndarray, params: dict[str, Any],
             dynamics) -> tuple[pd.DataFrame, dict[str, float]]:
    """The two tasks for ``params["duration"]`` s from q0 with ``dynamics`` giving the
    torques; its time series and scores (end-effector error after ``settle_time``, wrist
    goals reached)."""
    with PyBulletArm(setup.arm(), setup.dt, q0=q0) as sim:
        loop, goals = _loop(setup, analytic, sim, params, dynamics)
        rec = loop.run(float(params["duration"]))
    settle = rec.t >= float(params["settle_time"])
    err1 = rec.errors[0]
    ts = pd.DataFrame({
        "t": rec.t, **{f"q{i + 1}": rec.q[:, i] for i in range(rec.q.shape[1])},
        **{f"tau{i + 1}": rec.tau[:, i] for i in range(rec.q.shape[1])},
        **{f"{f}_{a}": rec.frames[f][:, k] for f in FRAMES for k, a in enumerate("xy")},
        "goal2_x": rec.goals[1][:, 0], "err1": err1, "err2": rec.errors[1],
    })
    finite = bool(np.all(np.isfinite(err1)))
    scores = {
        "ee_err_max": float(np.max(err1[settle])) if finite else float("nan"),
        "ee_err_mean": float(np.mean(err1[settle])) if finite else float("nan"),
        "wrist_movements": float(len(goals.switches)),
    }
    return ts, scores


def refine_and_test(
    setup: Setup, params: dict[str, Any], boot: dict[str, Any], seed: int,
    progress: bool = False,
) -> tuple[pd.DataFrame, dict[str, pd.DataFrame], dict[str, dict[str, dict[str, Any]]]]:
    """Fig 6.2-6.4 with analytic kinematics, one seed: the analytic-ID run, then the LWPR ID
    bootstrapped on ``boot["n_samples"]`` random states, refined along the task for each count
    of ``params["refine_movements"]`` and tested after it. Returns the table (one row per
    count), the time series (``analytic`` and ``lwpr``, the most refined model) and the
    metrics of each model."""
    analytic = AnalyticArm(setup.arm())
    q0 = start_posture(analytic, params["ee_goal"], float(params["wrist_goals"][-1]),
                       params["start_guess"])
    ts_analytic, s_analytic = run_test(setup, analytic, q0, params, AnalyticDynamics(analytic))
    dof = analytic.n
    X, T = ch6_id.id_dataset(analytic, *ch6_id.random_states(
        np.random.default_rng([int(seed), 62]), int(boot["n_samples"]), dof,
        float(boot["qd_max"]), float(boot["qdd_max"])))
    learner = ch6_id.make_lwpr(ch6_id.id_params(boot["params"], dof), n_in=3 * dof, n_out=dof)
    learner.partial_fit(X, T)
    learner.set_init_D(float(params["refine_init_D"]))
    counts = sorted(int(m) for m in params["refine_movements"])
    rows, ts_learnt = [], None
    # the refinement: the analytic ID drives the arm along the task while LWPR learns (Eq. 6.1)
    watcher = LWPRDynamicsModel(learner, learn=True)
    with PyBulletArm(setup.arm(), setup.dt, q0=q0) as sim:
        drive, goals = _loop(setup, analytic, sim, params, AnalyticDynamics(analytic),
                             observers=[watcher])
        k, t, max_steps = 0, 0.0, int(round(float(params["refine_timeout"]) / setup.dt))
        for m in counts:
            while len(goals.switches) < m and k < max_steps:
                drive.step(t)
                k += 1
                t = k * setup.dt
            reached = len(goals.switches) >= m
            model = copy.deepcopy(learner)
            ts, s = run_test(setup, analytic, q0, params, LWPRDynamicsModel(model, learn=True))
            rows.append({"seed": seed, "refine_movements": m, "refine_reached": reached,
                         "refine_time": t, "rfs_max": int(max(model.n_rfs)), **s})
            ts_learnt = ts
    table = pd.DataFrame(rows)
    ratio = float(params["accuracy_ratio"])
    ok = table[table.ee_err_max <= ratio * s_analytic["ee_err_max"]]
    needed = float(ok.refine_movements.min()) if len(ok) else float("nan")
    last = table.iloc[-1]

    def unit(k: str) -> str:
        return "m" if k.startswith("ee") else "1"

    metrics = {
        "analytic": {f"ch6.tasks.analytic.{k}": {"value": v, "unit": unit(k)}
                     for k, v in s_analytic.items()},
        "lwpr": {
            **{f"ch6.tasks.lwpr.{k}": {"value": float(last[k]), "unit": unit(k)}
               for k in s_analytic},
            "ch6.tasks.lwpr.ee_err_max_unrefined": {
                "value": float(table.iloc[0].ee_err_max), "unit": "m"},
            "ch6.tasks.lwpr.refine_movements_needed": {"value": needed, "unit": "1"},
        },
    }
    return table, {"analytic": ts_analytic, "lwpr": ts_learnt}, metrics


def fig_errors(series: dict[str, pd.DataFrame], bound: float = 0.015):
    """Fig 6.4: the end-effector error over time for each condition, the thesis's 0.015 m."""
    from redlearn.experiments.ch4_figures import plt

    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    labels = {"analytic": "analytic kinematics + analytic ID",
              "lwpr": "analytic kinematics + LWPR ID (refined)"}
    for name, ts in series.items():
        ax.plot(ts.t, ts.err1, label=labels.get(name, name), lw=1)
    ax.axhline(bound, color="0.4", ls=":", lw=1, label=f"thesis: < {bound} m")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("end-effector error ‖ξ1 − ξ1†‖ (m)")
    ax.set_yscale("log")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    ax.set_title("Fig 6.4: two compatible tasks under torque control", fontsize=10)
    fig.tight_layout()
    return fig


def fig_refinement(table: pd.DataFrame, analytic_err: float):
    """Fig 6.2's claim: the end-effector error of the learnt ID after each number of refining
    movements, against the analytic ID's."""
    from redlearn.experiments.ch4_figures import plt

    fig, ax = plt.subplots(figsize=(5.6, 3.6))
    for seed, g in table.groupby("seed"):
        ax.plot(g.refine_movements, g.ee_err_max, "-o", ms=3, alpha=0.7, label=f"seed {seed}")
    ax.axhline(analytic_err, color="k", ls="--", lw=1, label="analytic ID")
    ax.set_xlabel("refining movements with the analytic ID (init_D 5)")
    ax.set_ylabel("largest end-effector error (m)")
    ax.set_yscale("log")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    ax.set_title("Fig 6.2: refining the LWPR inverse dynamics along the task", fontsize=10)
    fig.tight_layout()
    return fig
