"""The loop closed on vision (issue 29 §3, §5.4): chapter 5's numpad and circle on the
``robot`` backend, the fingertip's task error taken from the cameras' filtered estimate instead
of the analytic model at the encoders.

A run is (experiment, body, sensing, model, seed):

* sensing ``encoders``: chapter 5's robot loop (the fingertip the analytic model puts at the
  encoders; KDL's part, §5.2);
* sensing ``vision``: :class:`~redlearn.vision.closed_loop.VisionBackend`, one velocity-driven
  Kalman filter per watched point moved on by ν̂ = Ĵ(q) q̇ of the task model itself at the
  encoders (the learnt Jacobian, Fig 7.1's "multi-sensors state estimation"; no analytic model
  in the loop), corrected by each delayed estimate at its capture time;
* model ``lwpr``: the seed's §5.2 LWPR model (learnt in simulation from the analytic model);
  ``lwpr_vision``: that model refined on the babbling's filtered vision estimates
  (:mod:`.vision_learn`); both keep learning from what the loop sees (learning on).

Scores: chapter 5's, for what the loop saw and for the true fingertip (the circle's roundness,
in-plane error and depth; the numpad's keys, deviation, and the true fingertip's distance to
each key's centre when the loop pressed it).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from redlearn.experiments.ch5.vision_runs import BASELINE, COMPARED, compared_runs
from redlearn.experiments.common.board import KeySequence, key_positions, make_board, to_board

SENSINGS = ("encoders", "vision")
TRUE_CIRCLE_SCORES = ("radius_mean", "roundness", "plane_err_rms", "depth_err_max")
"""The circle's scores also given for the true fingertip (its depth rms is chapter 5's own
``true_depth_rms``)."""


def _start(board_params, exp_params):
    from redlearn.control.task_controllers import circle_reference

    if "sequence" in exp_params:
        keys = key_positions(board_params)
        return KeySequence(keys, list(exp_params["sequence"]), exp_params["press_tol"],
                           board_params)
    centre = np.array([float(board_params["plane_x"]),
                       *(float(v) for v in board_params["centre_yz"])])
    return circle_reference(centre, float(exp_params["radius"]),
                            2.0 * np.pi / float(exp_params["omega"]), plane=(1, 2))


def run(model_arm, real_arm, robot: dict, dt: float, exp_params: dict[str, Any],
        board_params: dict[str, Any], vision: dict[str, Any], sensing: str, task_model,
        seed: int, snapshot_at: float | None = None, progress: bool = False
        ) -> dict[str, Any]:
    """One run: the time series (t, q, what the loop saw x, y, z at t, the true fingertip after
    the step (``true_*``, chapter 5's convention) and at t (``now_*``, when the loop read its
    estimate), the goal, the contact force, the last raw estimate delivered by t + dt), the keys
    pressed, the estimate's counts, and (``snapshot_at`` s into the run, vision only) both
    eyes' images with the detections and the reprojected estimates. ``progress``: a bar over
    the control steps."""
    from tqdm import tqdm

    from redlearn.control import ControlLoop, Task, TaskController
    from redlearn.experiments.ch5.vision import make_sensor
    from redlearn.sim.icub_backend import ICubPyBullet
    from redlearn.vision.cameras import project
    from redlearn.vision.closed_loop import VisionBackend

    if sensing not in SENSINGS:
        raise ValueError(f"sensing must be one of {SENSINGS}, got {sensing!r}")
    q0 = np.deg2rad(np.asarray(exp_params["initial_posture_deg"], dtype=float))
    board = make_board(board_params, model_arm.spec.tip_radius)
    goal = _start(board_params, exp_params)
    filt = vision["filter"]
    task = Task("fingertip", task_model, goal,
                TaskController(3, kp=float(exp_params["robot_kp"])), components=(0, 1, 2))
    rows, snapshot = [], None
    with ICubPyBullet(model_arm, "robot", robot, dt, q0, board=board, body_arm=real_arm) as sim:
        sim.settle(float(exp_params["settle"]))
        backend = sim
        if sensing == "vision":
            sensor = make_sensor(sim.cid, vision, seed, "loop")

            def predicted(points):  # ν̂ = Ĵ(q) q̇ of the task model at the encoders
                q, qd = sim.state()
                return (task_model.predict(q)[1] @ qd)[None, :]

            backend = VisionBackend(sim, sensor, ["fingertip"], vel_std=float(filt["vel_std"]),
                                    meas_std=float(filt["meas_std"]),
                                    horizon=int(np.ceil(vision["sensor"]["delay"] / dt)) + 5,
                                    velocity=predicted)
        loop = ControlLoop(backend, [task], None, record_frames=("fingertip",))
        n = int(round(float(exp_params["duration"]) / dt))
        raw = np.full(3, np.nan)
        true = sim.point_positions(["fingertip"])[0]
        for k in tqdm(range(n), desc=f"ch5 vision, {sensing}", disable=not progress,
                      mininterval=1.0):
            t = k * dt
            now = true  # the fingertip when the loop reads its estimate: the last step's end
            q, _, _, _, xi_meas, goals, _ = loop.step(t)
            true = sim.point_positions(["fingertip"])[0]
            if sensing == "vision" and backend.estimates:
                raw = backend.estimates[-1].positions["fingertip"]
                if snapshot is None and snapshot_at is not None and t >= snapshot_at:
                    # a look without noise: the run's own draws are not touched
                    pixels, images = sensor.look({"fingertip": true}, keep=True, noisy=False)
                    est = backend.frame_positions(["fingertip"])[0]
                    snapshot = {"t": t + dt, "images": images, "pixels": pixels,
                                "estimate": {s: project(sensor.P[s], est) for s in sensor.P},
                                "truth": {s: project(sensor.P[s], true) for s in sensor.P}}
            rows.append((t, *q, *xi_meas[0], *true, *goals[0], sim.contact_force(), *raw,
                         *now))
        counts = {}
        if sensing == "vision":
            est = [e.positions["fingertip"] for e in backend.estimates]
            counts = {"frames": float(len(est)),
                      "missed": float(sum(not np.all(np.isfinite(e)) for e in est))}
    cols = (["t"] + [f"q{i + 1}" for i in range(4)]
            + ["x", "y", "z", "true_x", "true_y", "true_z", "goal_x", "goal_y", "goal_z",
               "contact_force", "raw_x", "raw_y", "raw_z", "now_x", "now_y", "now_z"])
    pressed = list(goal.pressed) if isinstance(goal, KeySequence) else []
    return {"ts": pd.DataFrame(rows, columns=cols), "pressed": pressed, "counts": counts,
            "snapshot": snapshot}


def _as_true(ts: pd.DataFrame) -> pd.DataFrame:
    """The run with the true fingertip at t (``now_*``) in place of what the loop saw."""
    out = ts.copy()
    out[["x", "y", "z"]] = ts[["now_x", "now_y", "now_z"]].to_numpy()
    return out


def estimate_errors(ts: pd.DataFrame, after: float) -> dict[str, float]:
    """Mean distance to the true fingertip, after ``after`` s, of what the loop saw (at t,
    against the truth at t) and of the last raw estimate delivered (by t + dt, against the truth
    then); NaN rows (misses, or none delivered yet) left out."""
    keep = ts.t.to_numpy() >= after
    now = ts[["now_x", "now_y", "now_z"]].to_numpy()[keep]
    after_step = ts[["true_x", "true_y", "true_z"]].to_numpy()[keep]
    seen = np.linalg.norm(ts[["x", "y", "z"]].to_numpy()[keep] - now, axis=1)
    raw = np.linalg.norm(ts[["raw_x", "raw_y", "raw_z"]].to_numpy()[keep] - after_step, axis=1)
    return {"seen_err_mean": float(np.mean(seen)),
            "raw_err_mean": float(np.nanmean(raw)) if np.isfinite(raw).any() else float("nan")}


def true_keys(ts: pd.DataFrame, exp_params: dict[str, Any], board_params: dict[str, Any]
              ) -> int:
    """The keys of the sequence the true fingertip pressed, in order, by the numpad's own rule
    (within ``press_tol`` of the key's centre along the board's axes), whatever the loop saw."""
    seq = KeySequence(key_positions(board_params), list(exp_params["sequence"]),
                      exp_params["press_tol"], board_params)
    for t, x in zip(ts.t.to_numpy(), ts[["now_x", "now_y", "now_z"]].to_numpy(), strict=True):
        seq.reference(x, float(t))
    return len(seq.pressed)


def metrics(exp: str, result: dict[str, Any], exp_params: dict[str, Any],
            board_params: dict[str, Any], body: str, config: str
            ) -> dict[str, dict[str, Any]]:
    """Per-run metrics ``ch5.vision.<exp>.<config>@<body>.<score>`` (config
    ``<sensing>-<model>``; the ledger's model is ``<config>@<body>``): chapter 5's scores for
    what the loop saw and, prefixed ``true_``, for the true fingertip (at the time the loop read
    its estimate; the numpad's keys the true fingertip pressed); the estimate's error against
    the truth."""
    from redlearn.experiments.common.board import (
        CIRCLE_UNITS,
        circle_scores,
        segment_deviation,
    )

    ts = result["ts"]
    pre = f"ch5.vision.{exp}.{config}@{body}"
    params = {**exp_params, "board": board_params}
    out: dict[str, dict[str, Any]] = {}
    if exp == "circle":
        for k, v in circle_scores(ts, params).items():
            out[f"{pre}.{k}"] = {"value": v, "unit": CIRCLE_UNITS[k]}
        for k, v in circle_scores(_as_true(ts), params).items():
            if k in TRUE_CIRCLE_SCORES:
                out[f"{pre}.true_{k}"] = {"value": v, "unit": CIRCLE_UNITS[k]}
        after = float(exp_params["score_after"])
    else:
        pressed = result["pressed"]
        n_seq = len(exp_params["sequence"])
        out[f"{pre}.keys_pressed"] = {"value": float(len(pressed)), "unit": "keys"}
        out[f"{pre}.sequence_time"] = {
            "value": pressed[-1][0] if len(pressed) == n_seq else float("nan"), "unit": "s"}
        for tag, frame in (("", ts), ("true_", _as_true(ts))):
            dev = segment_deviation(frame, pressed, board_params)
            out[f"{pre}.{tag}segment_deviation_max"] = {
                "value": max(dev) if dev else float("nan"), "unit": "m"}
        keys = key_positions(board_params)
        t = ts.t.to_numpy()
        T = ts[["now_x", "now_y", "now_z"]].to_numpy()
        miss = [np.linalg.norm((to_board(T[np.searchsorted(t, tp)], board_params)
                                - to_board(keys[k], board_params))[[0, 2]])
                for tp, k in pressed]
        out[f"{pre}.true_press_error_mean"] = {
            "value": float(np.mean(miss)) if miss else float("nan"), "unit": "m"}
        out[f"{pre}.true_keys_pressed"] = {"value": float(true_keys(ts, exp_params,
                                                                    board_params)),
                                           "unit": "keys"}
        out[f"{pre}.contact_force_max"] = {"value": float(ts.contact_force.max()), "unit": "N"}
        after = 0.0
    errors = estimate_errors(ts, after)
    for k, v in errors.items():
        out[f"{pre}.{k}"] = {"value": v, "unit": "m"}
    out[f"{pre}.seen_over_raw"] = {
        "value": errors["seen_err_mean"] / errors["raw_err_mean"]
        if np.isfinite(errors["raw_err_mean"]) else float("nan"), "unit": "1"}
    return out


def compare_metrics(runs: dict[tuple[str, str, str], str]
                    ) -> dict[str, dict[str, dict[str, Any]]]:
    """One seed's runs (``(exp, body, config) -> metrics.json``): for each vision run whose
    baseline (:data:`BASELINE`) ran, each score of :data:`COMPARED` as vision over encoders
    (or minus, for the keys and the depth), ``ch5.vision.compare.<config>@<body>.<exp>_<score>_
    vision_{over,minus}_encoders``; one dict per ``<config>@<body>`` (a metrics file each)."""
    import json

    values = {}
    for run, path in runs.items():
        with open(path) as fh:
            values[run] = {k.rsplit(".", 1)[1]: v["value"]
                           for k, v in json.load(fh)["metrics"].items()}
    out: dict[str, dict[str, dict[str, Any]]] = {
        f"{c}@{b}": {} for c, b in compared_runs(list(values))}
    for (exp, body, config), vals in values.items():
        sensing, model = config.split("-", 1)
        base = values.get((exp, body, BASELINE[model]))
        if sensing != "vision" or base is None:
            continue
        for score, how in COMPARED[exp].items():
            v, b = vals.get(score), base.get(score)
            nan = v is None or b is None
            if how == "ratio":
                value = float("nan") if nan or not b else float(v) / float(b)
                key, unit = f"{exp}_{score}_vision_over_encoders", "1"
            else:
                value = float("nan") if nan else float(v) - float(b)
                key = f"{exp}_{score}_vision_minus_encoders"
                unit = "keys" if score.endswith("keys_pressed") else "m"
            out[f"{config}@{body}"][f"ch5.vision.compare.{config}@{body}.{key}"] = {
                "value": value, "unit": unit}
    return out


def task_model(model_arm, model: str, path: str | None, scale: float):
    """The fingertip's task model of a run: analytic, or the LWPR model at ``path`` (learning
    on, q in the reading's unit)."""
    if model == "analytic":
        from redlearn.control.models import AnalyticTaskModel

        return AnalyticTaskModel(model_arm, "fingertip")
    from redlearn.learners.kinematic_models import ScaledLWPRTaskModel
    from redlearn.learners.lwpr import LWPR

    if path is None:
        raise ValueError(f"model {model!r} needs its saved LWPR model")
    return ScaledLWPRTaskModel(LWPR.load(path), "fingertip", scale)
