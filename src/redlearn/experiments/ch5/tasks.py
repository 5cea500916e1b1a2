"""§5.3, Fig 5.2: two incompatible tasks on iCub's left arm, on the simulator and the robot.

Task 1 (highest priority): the fingertip to ξ1†; task 2: the elbow to ξ2† = ξ1† = (0.00, -0.05,
0.03) m in the thesis's "absolute coordinates" (which frame: :func:`goal_position`): 6
constraints on 4 joints, incompatible since the elbow cannot be where the fingertip is. ν_i* =
K_p,ii (ξ_i† − ξ_i) (Eq. 3.6) with K_p11 = 3.0 and K_p22 = 0.2 s⁻¹ on the simulator; the robot's
gains are lowered (the thesis: "the operational controller gains have to be lowered for the real
robot"; by how much is not given: ``ch5.tasks.robot_gains``). Projection method (Eq. 3.7), q̇*
sent to the joint-level controllers of the backend; models learnt by LWPR in §5.2 (the seed's,
as a reading of the unit of q), refined online ("models refined online"), or analytic (the
baseline).

Scores of one run: each task's error at the end, its settling time (the first time after which
the error stays within max(10 % of its initial-to-final drop, 1 mm) of its final value),
and task 1's transient: the largest rise of its error after it first comes within ``conv_tol``
of its goal (the thesis: "the achievement of the second task induces a transient error in the
first task").
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from redlearn.control import ControlLoop, FixedGoal, Task, TaskController
from redlearn.control.models import AnalyticTaskModel
from redlearn.experiments.ch5.init import input_scale
from redlearn.experiments.ch5.tasks_figures import goal_position, transient
from redlearn.learners.kinematic_models import ScaledLWPRTaskModel, XCSFTaskModel
from redlearn.robots.icub import ICubArm, ICubArmSpec
from redlearn.sim.icub_backend import ICubPyBullet

POINTS = ("fingertip", "elbow")


def task_models(arm: ICubArm, model: str, learners: dict | None, reading: str) -> list:
    """The two task models: analytic, the XCSF ones (``xcsf``: condition q, learning the
    measured ν) or the LWPR ones (learning on) of each point."""
    if model == "analytic":
        return [AnalyticTaskModel(arm, p) for p in POINTS]
    if learners is None:
        raise ValueError(f"model {model!r} needs its learnt models")
    if model == "xcsf":
        limits = (arm.spec.lower, arm.spec.upper)
        return [XCSFTaskModel(learners[p], p, limits=limits) for p in POINTS]
    return [ScaledLWPRTaskModel(learners[p], p, input_scale(reading)) for p in POINTS]


def script_models(arm_params: dict, model: str, reading: str, inputs) -> tuple[ICubArm, list]:
    """What a chapter 5 job starts with: the arm of ``ch5.arm`` and the two task models of
    ``model``, the learnt ones loaded from the job's ``inputs`` (``fingertip``, ``elbow``)."""
    arm = ICubArm(ICubArmSpec.from_config(arm_params))
    learners = None
    if model != "analytic":
        learners = load_learners(model, {p: getattr(inputs, p) for p in POINTS})
    return arm, task_models(arm, model, learners, reading)


def load_learners(model: str, paths: dict[str, str]) -> dict:
    """The saved models of both points (LWPR or XCSF files)."""
    if model == "xcsf":
        from redlearn.learners.xcsf import XCSF as cls
    else:
        from redlearn.learners.lwpr import LWPR as cls
    return {p: cls.load(paths[p]) for p in POINTS}


def gains(params: dict[str, Any], backend: str) -> tuple[float, float]:
    """(K_p11, K_p22) of a backend: the thesis's on the simulator, lowered on the robot."""
    g = params["gains"] if backend == "simulator" else params["robot_gains"]
    return float(g[0]), float(g[1])


def run(arm: ICubArm, backend: str, backend_params: dict, dt: float, params: dict[str, Any],
        models: list) -> pd.DataFrame:
    """One run of Fig 5.2: the time series (t, q, both points' measured positions, errors)."""
    kp1, kp2 = gains(params, backend)
    q0 = np.deg2rad(np.asarray(params["initial_posture_deg"], dtype=float))
    goal = goal_position(arm, q0, params)  # from the nominal start (the same for both backends)
    tasks = [Task(p, m, FixedGoal(goal), TaskController(3, kp=k), components=(0, 1, 2))
             for p, m, k in zip(POINTS, models, (kp1, kp2), strict=True)]
    with ICubPyBullet(arm, backend, backend_params, dt, q0) as sim:
        sim.settle(float(params["settle"]))
        loop = ControlLoop(sim, tasks, None, method="projection", record_frames=POINTS)
        rec = loop.run(float(params["duration"]))
    out = {"t": rec.t, **{f"q{i + 1}": rec.q[:, i] for i in range(rec.q.shape[1])},
           **{f"qd_cmd{i + 1}": rec.qd_des[:, i] for i in range(rec.q.shape[1])},
           **{f"qd{i + 1}": rec.qd[:, i] for i in range(rec.q.shape[1])}}
    for p in POINTS:
        for k, a in enumerate("xyz"):
            out[f"{p}_{a}"] = rec.frames[p][:, k]
    out["err1"], out["err2"] = rec.errors[0], rec.errors[1]
    return pd.DataFrame(out)


def settling_time(t: np.ndarray, err: np.ndarray) -> float:
    """First time after which the error stays within max(10 % of its drop, 1 mm) of its final
    value (NaN for a non-finite run)."""
    if not np.all(np.isfinite(err)):
        return float("nan")
    final = err[-1]
    band = max(0.1 * abs(err[0] - final), 1e-3)
    outside = np.nonzero(np.abs(err - final) > band)[0]
    return float(t[0] if outside.size == 0 else t[min(outside[-1] + 1, len(t) - 1)])


def run_metrics(ts: pd.DataFrame, conv_tol: float, case: str, model: str
                ) -> dict[str, dict[str, Any]]:
    t = ts.t.to_numpy()
    e1, e2 = ts.err1.to_numpy(), ts.err2.to_numpy()
    pre = f"ch5.{case}.{model}"
    s1, s2 = settling_time(t, e1), settling_time(t, e2)
    return {
        f"{pre}.task1_err_final": {"value": float(e1[-1]), "unit": "m"},
        f"{pre}.task2_err_final": {"value": float(e2[-1]), "unit": "m"},
        f"{pre}.task1_settle_time": {"value": s1, "unit": "s"},
        f"{pre}.task2_settle_time": {"value": s2, "unit": "s"},
        f"{pre}.settle_time_ratio_1_over_2": {"value": s1 / s2 if s2 > 0 else float("nan"),
                                               "unit": "1"},
        f"{pre}.task1_transient": {"value": transient(e1, conv_tol), "unit": "m"},
        f"{pre}.qd_tracking_rel_rms": {"value": velocity_tracking(ts), "unit": "1"},
    }


def velocity_tracking(ts: pd.DataFrame) -> float:
    """Relative rms difference between the observed joint velocities and the commanded ones
    of the previous step (§5.3.2: "some discrepancy between the desired velocity that is
    transmitted to the actuators and the observed velocity")."""
    n = sum(1 for c in ts.columns if c.startswith("qd_cmd"))
    cmd = ts[[f"qd_cmd{i + 1}" for i in range(n)]].to_numpy()[:-1]
    obs = ts[[f"qd{i + 1}" for i in range(n)]].to_numpy()[1:]
    den = float(np.mean(cmd ** 2))
    return float(np.sqrt(np.mean((obs - cmd) ** 2) / den)) if den > 0 else float("nan")
