"""§5.3.1-5.3.2: the numpad (Fig 5.3-5.4) and the circle (Fig 5.5-5.7) on a board in front of iCub,
on the simulator and the robot.

The board is a real contact surface in PyBullet (:class:`~redlearn.sim.icub_backend.Board`): its
face is the plane x = ``plane_x`` − r of root_link, r the fingertip sphere's radius, so the
controlled point (the sphere's centre) touches it at x = ``plane_x``. Board axes, as the thesis
draws them: x₀ along the board (root_link's y, to the robot's right), z₀ up, and the depth y₀ =
x − ``plane_x`` (positive off the board, toward the robot).

* Numpad: keys 1-9 laid out as on a keypad seen by the robot (7 8 9 on top, 1 2 3 at the
  bottom), ``spacing`` apart, the 5 at ``centre_yz``; a key is pressed when the fingertip, as
  the loop sees it (on the robot: the analytic model at the encoders, KDL's part), is within
  ``press_tol`` = (0.01, 0.001, 0.01) m of its centre along (x₀, y₀, z₀) (§5.3.1); then the next
  key of ``sequence`` (1-5-9-3) is the goal. ν* = K_p (ξ† − ξ), one task.
* Circle: ξ†(t) moves on a circle of ``radius`` about ``centre_yz`` in the board plane at
  ``omega`` rad/s (2.0, §5.3.2), depth 0 (touching), ν* = K_p (ξ† − ξ) with K_p = 3.0 s⁻¹.

Scores: keys pressed and when, and each movement's largest deviation, in the board plane, from
the straight line from where the previous key was pressed to the next key (the thesis: straight
in simulation, "far from the straight lines" on the robot); the circle's roundness (spread of
the drawn radius about its mean), its in-plane tracking error and its depth error, after
``score_after`` s.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from redlearn.control import ControlLoop, Task, TaskController
from redlearn.control.task_controllers import circle_reference
from redlearn.experiments.common.board import (
    CIRCLE_UNITS,
    KeySequence,
    circle_scores,
    key_positions,
    make_board,
    segment_deviation,
)
from redlearn.robots.icub import ICubArm
from redlearn.sim.icub_backend import ICubPyBullet


def _run(arm: ICubArm, backend: str, backend_params: dict, dt: float, params: dict[str, Any],
         model, goal, kp: float, duration: float) -> pd.DataFrame:
    q0 = np.deg2rad(np.asarray(params["initial_posture_deg"], dtype=float))
    board = make_board(params["board"], arm.spec.tip_radius)
    task = Task("fingertip", model, goal, TaskController(3, kp=kp), components=(0, 1, 2))
    with ICubPyBullet(arm, backend, backend_params, dt, q0, board=board) as sim:
        sim.settle(float(params["settle"]))
        loop = ControlLoop(sim, [task], None, record_frames=("fingertip",))
        n = int(round(duration / dt))
        rows = []
        for k in range(n):
            t = k * dt
            q, qd, _, qd_des, xi_meas, goals, _ = loop.step(t)
            true = sim.point_positions(["fingertip"])[0]
            rows.append((t, *q, *qd_des, *xi_meas[0], *true, *goals[0], sim.contact_force()))
    cols = (["t"] + [f"q{i + 1}" for i in range(4)] + [f"qd_cmd{i + 1}" for i in range(4)]
            + ["x", "y", "z", "true_x", "true_y", "true_z", "goal_x", "goal_y", "goal_z",
               "contact_force"])
    return pd.DataFrame(rows, columns=cols)


def _kp(params: dict[str, Any], backend: str) -> float:
    return float(params["kp"] if backend == "simulator" else params["robot_kp"])


def run_numpad(arm: ICubArm, backend: str, backend_params: dict, dt: float,
               params: dict[str, Any], model) -> tuple[pd.DataFrame, list[tuple[float, int]]]:
    """One numpad run: the time series (what the loop saw: x, y, z; the simulator's true
    fingertip; the goal; the contact force) and the keys pressed (t, key)."""
    keys = key_positions(params["board"])
    seq = KeySequence(keys, list(params["sequence"]), params["press_tol"], params["board"])
    ts = _run(arm, backend, backend_params, dt, params, model, seq, _kp(params, backend),
              float(params["duration"]))
    return ts, seq.pressed


def numpad_metrics(ts: pd.DataFrame, pressed: list[tuple[float, int]], params: dict[str, Any],
                   case: str, model: str) -> dict[str, dict[str, Any]]:
    pre = f"ch5.{case}.{model}"
    dev = segment_deviation(ts, pressed, params["board"])
    n_seq = len(params["sequence"])
    done = len(pressed) == n_seq
    return {
        f"{pre}.keys_pressed": {"value": float(len(pressed)), "unit": "keys"},
        f"{pre}.sequence_time": {"value": pressed[-1][0] if done else float("nan"), "unit": "s"},
        f"{pre}.segment_deviation_max": {"value": max(dev) if dev else float("nan"),
                                         "unit": "m"},
        f"{pre}.segment_deviation_mean": {"value": float(np.mean(dev)) if dev else float("nan"),
                                          "unit": "m"},
        f"{pre}.contact_force_max": {"value": float(ts.contact_force.max()), "unit": "N"},
    }


def run_circle(arm: ICubArm, backend: str, backend_params: dict, dt: float,
               params: dict[str, Any], model) -> pd.DataFrame:
    """One circle run: the time series (as :func:`run_numpad`)."""
    b = params["board"]
    centre = np.array([float(b["plane_x"]), *(float(v) for v in b["centre_yz"])])
    ref = circle_reference(centre, float(params["radius"]),
                           2.0 * np.pi / float(params["omega"]), plane=(1, 2))
    return _run(arm, backend, backend_params, dt, params, model, ref, _kp(params, backend),
                float(params["duration"]))


def circle_metrics(ts: pd.DataFrame, params: dict[str, Any], case: str, model: str
                   ) -> dict[str, dict[str, Any]]:
    """:func:`circle_scores` as per-run metrics ``ch5.<case>.<model>.<score>``."""
    return {f"ch5.{case}.{model}.{k}": {"value": v, "unit": CIRCLE_UNITS[k]}
            for k, v in circle_scores(ts, params).items()}


# ----------------------------------------------------------------------------- stiffness sweep
def scaled_robot(params: dict[str, Any], gain_scale: float, torque_scale: float) -> dict:
    """The robot backend's section with its velocity PID's gains (K_v, K_i) multiplied by
    ``gain_scale`` and its torque limits by ``torque_scale`` (the rest unchanged)."""
    out = dict(params)
    out["kv"] = [float(v) * gain_scale for v in params["kv"]]
    out["ki"] = [float(v) * gain_scale for v in params["ki"]]
    out["torque_limit"] = [float(v) * torque_scale for v in params["torque_limit"]]
    return out


# ----------------------------------------------------------------------------- §5.3.1 refinement
def refine_on_robot(arm: ICubArm, robot: dict, dt: float, numpad: dict[str, Any],
                    circle: dict[str, Any], learners: dict, reading: str, trials: int,
                    test: tuple) -> dict[str, Any]:
    """§5.3.1: "learning with joint positions coming from the real robot have not increased
    the precision". The circle on the robot with the simulator-learnt models (learning on, a
    copy), then ``trials`` numpad runs on the robot refining the models (joint positions from
    the encoders, positions from the analytic model: KDL's part), then the circle again with
    the refined models. Returns both circles' scores and the models' velocity NMSE (held-out
    ``test`` of :func:`redlearn.experiments.ch5.data.test_set` for the fingertip) before and
    after the refinement."""
    import copy

    from redlearn.experiments.ch5 import init as ch5_init
    from redlearn.experiments.ch5 import tasks as ch5_tasks

    def circle_with(models: dict) -> dict[str, float]:
        m = ch5_tasks.task_models(arm, "lwpr", copy.deepcopy(models), reading)[0]
        return circle_scores(run_circle(arm, "robot", robot, dt, circle, m), circle)

    before = circle_with(learners)
    nmse_before = ch5_init.accuracy(learners["fingertip"], reading, test)[1]
    refined = copy.deepcopy(learners)
    for _ in range(int(trials)):
        m = ch5_tasks.task_models(arm, "lwpr", refined, reading)[0]  # learns in place
        run_numpad(arm, "robot", robot, dt, numpad, m)
    after = circle_with(refined)
    nmse_after = ch5_init.accuracy(refined["fingertip"], reading, test)[1]
    return {"before": before, "after": after, "vel_nmse_before": nmse_before,
            "vel_nmse_after": nmse_after, "refined": refined}


def refine_metrics(result: dict[str, Any], model: str) -> dict[str, dict[str, Any]]:
    pre = f"ch5.refine.{model}"
    b, a = result["before"], result["after"]
    out = {}
    for col in ("roundness", "plane_err_rms", "depth_err_max"):
        out[f"{pre}.{col}_before"] = {"value": float(b[col]), "unit": "1" if col == "roundness"
                                      else "m"}
        out[f"{pre}.{col}_after"] = {"value": float(a[col]), "unit": "1" if col == "roundness"
                                     else "m"}
        out[f"{pre}.{col}_after_over_before"] = {
            "value": float(a[col] / b[col]) if b[col] > 0 else float("nan"), "unit": "1"}
    out[f"{pre}.vel_nmse_before"] = {"value": float(result["vel_nmse_before"]), "unit": "1"}
    out[f"{pre}.vel_nmse_after"] = {"value": float(result["vel_nmse_after"]), "unit": "1"}
    return out
