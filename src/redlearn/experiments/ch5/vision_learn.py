"""Learning the fingertip's kinematics from what the cameras see (issue 29 §3, §5.4: "closing
the control loop at the task level using exteroceptive sensor information ... should improve
both the quality of the learnt model").

From one babbling file (:func:`redlearn.experiments.ch5.vision.collect`), at the frames whose
estimate saw the fingertip, the same configurations q (the encoders) with three targets:

* ``vision``: the constant-velocity Kalman filter's posterior (position; velocity for XCSF);
* ``raw``: the triangulated estimate itself (no filter; XCSF: not learnt, a frame has no
  velocity);
* ``encoders``: the analytic model at the encoders (KDL's part, §5.2: what chapter 5 learns
  from), ν = J(q) q̇ for XCSF.

Learners: LWPR from scratch (§5.2's parameters), LWPR ``refined`` (chapter 5's §5.2 model of the
seed, learning on: the robot starting from the simulator-learnt model, as §5.3.1's refinement)
and XCSF from scratch (its chapter 5 parameters). Each stream is fed ``passes`` times, each pass
in a seeded random order. Accuracy against the truth of the body (its own kinematics, which the
model's differ from when the hand is off), at the encoders of the babbling's last
``test_fraction`` (other goals of the same region, held out): the position's RMSE and the
velocity NMSE of ν̂ = Ĵ q̇ (Eq. 4.1), after each pass.
"""

from __future__ import annotations

import copy
from typing import Any

import numpy as np
import pandas as pd

from redlearn.experiments.ch5.vision import filtered
from redlearn.metrics import nmse
from redlearn.robots.icub import ICubArm

STREAMS = ("vision", "raw", "encoders")
LEARNERS = ("lwpr", "lwpr_refined", "xcsf")


def split(data: dict[str, np.ndarray], test_fraction: float
          ) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    """The babbling's frames before and after ``1 − test_fraction`` of its duration: training
    frames, and held-out ones (other goals of the same region)."""
    if not 0.0 < test_fraction < 1.0:
        raise ValueError(f"test_fraction must be in (0, 1), got {test_fraction}")
    t = data["t"]
    cut = t[0] + (1.0 - test_fraction) * (t[-1] - t[0])
    keep = t < cut
    return ({k: v[keep] for k, v in data.items()}, {k: v[~keep] for k, v in data.items()})


def test_set(real_arm: ICubArm, held_out: dict[str, np.ndarray], seed: int
             ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(q, q̇, ξ, ν) at the held-out frames' encoders, the truth of ``real_arm``; q̇ ~ U[−1, 1]
    rad/s (chapter 5's test sets: the Jacobian in every direction, not only the babbling's)."""
    Q = held_out["q"]
    Qd = np.random.default_rng([int(seed), 291]).uniform(-1.0, 1.0, Q.shape)
    X, V = real_arm.positions_velocities(Q, Qd, "fingertip")
    return Q, Qd, X, V


def streams(data: dict[str, np.ndarray], model_arm: ICubArm, dt: float,
            filt: dict[str, Any]) -> dict[str, tuple[np.ndarray, ...]]:
    """Each stream's (q, q̇, ξ target, ν target or None) at the frames that saw the
    fingertip."""
    pos, vel, ok = filtered(data["t"], data["raw_fingertip"], dt, float(filt["accel_std"]),
                            float(filt["meas_std"]))
    Q, Qd = data["q"][ok], data["qd"][ok]
    X_enc, V_enc = model_arm.positions_velocities(Q, Qd, "fingertip")
    return {"vision": (Q, Qd, pos[ok], vel[ok]),
            "raw": (Q, Qd, data["raw_fingertip"][ok], None),
            "encoders": (Q, Qd, X_enc, V_enc)}


def _score(kind: str, model, scale: float, test: tuple, limits: tuple) -> dict[str, float]:
    Q, Qd, X, V = test
    if kind == "xcsf":
        V_hat = model.predict(np.clip(Q, *limits), Qd)
        return {"pos_rmse_m": float("nan"), "vel_nmse": nmse(V, V_hat)}
    Y, J = model.predict_J(Q * scale)
    V_hat = np.einsum("tij,tj->ti", J, Qd * scale)
    return {"pos_rmse_m": float(np.sqrt(np.mean(np.sum((Y - X) ** 2, axis=1)))),
            "vel_nmse": nmse(V, V_hat)}


def learn(data: dict[str, np.ndarray], model_arm: ICubArm, real_arm: ICubArm, dt: float,
          params: dict[str, Any], lwpr_params: dict[str, Any], xcsf_params: dict[str, Any],
          scale: float, ch5_model, seed: int, learners: tuple[str, ...] = LEARNERS
          ) -> tuple[pd.DataFrame, dict[str, Any]]:
    """Every learner on every stream it can learn: the accuracy after each pass (one row per
    learner, stream, pass; pass 0 = before learning, only for ``lwpr_refined``; with the
    stream's own position error against the body's truth at the training frames,
    ``target_rmse_m``) and the final models (``"<learner>_<stream>"``)."""
    from redlearn.experiments.ch5.xcsf import make_xcsf
    from redlearn.experiments.common.learners import make_lwpr

    unknown = set(learners) - set(LEARNERS)
    if unknown:
        raise ValueError(f"unknown vision learners {sorted(unknown)}; known: {LEARNERS}")
    lp = params["learn"]
    train, held_out = split(data, float(lp["test_fraction"]))
    test = test_set(real_arm, held_out, seed)
    data_streams = streams(train, model_arm, dt, params["filter"])
    truth = real_arm.positions_velocities(data_streams["vision"][0], data_streams["vision"][1],
                                          "fingertip")
    target_rmse = {k: float(np.sqrt(np.mean(np.sum((v[2] - truth[0]) ** 2, axis=1))))
                   for k, v in data_streams.items()}
    rows, models = [], {}
    lo, hi = model_arm.spec.lower, model_arm.spec.upper
    for learner in learners:
        for stream, (Q, Qd, X, V) in data_streams.items():
            kind = "xcsf" if learner == "xcsf" else "lwpr"
            if kind == "xcsf" and V is None:
                continue
            if learner == "lwpr":
                m = make_lwpr(lwpr_params, n_in=4, n_out=3)
            elif learner == "lwpr_refined":
                m = copy.deepcopy(ch5_model)
                rows.append({"learner": learner, "stream": stream, "pass": 0, "samples": 0,
                             "frames": len(Q), "target_rmse_m": target_rmse[stream],
                             **_score(kind, m, scale, test, (lo, hi))})
            else:
                m = make_xcsf(model_arm, xcsf_params, seed, "fingertip")
            order_rng = np.random.default_rng([int(seed), 292, LEARNERS.index(learner),
                                               STREAMS.index(stream)])
            for k in range(1, int(lp["passes"]) + 1):
                idx = order_rng.permutation(len(Q))
                if kind == "xcsf":  # its condition within the limits (XCSFTaskModel's)
                    m.partial_fit(np.clip(Q[idx], lo, hi), Qd[idx], V[idx])
                else:
                    m.partial_fit(np.ascontiguousarray(Q[idx] * scale),
                                  np.ascontiguousarray(X[idx]))
                rows.append({"learner": learner, "stream": stream, "pass": k,
                             "samples": k * len(Q), "frames": len(Q),
                             "target_rmse_m": target_rmse[stream],
                             **_score(kind, m, scale, test, (lo, hi))})
            models[f"{learner}_{stream}"] = m
    return pd.DataFrame(rows), models


def learn_metrics(curve: pd.DataFrame, body: str) -> dict[str, dict[str, dict[str, Any]]]:
    """Per learner (one per-run metrics file each, model ``<learner>@<body>``): the final
    pass's accuracy of each stream and the stream's own error (``target_rmse_m``: the data it
    learnt from against the truth), ``ch5.vision.learn.<learner>@<body>.<stream>_<score>``,
    the refined model's start beside it, and the error learnt from vision over the encoders'
    (``error_vision_over_encoders``: the position's RMSE for LWPR, the velocity NMSE for
    XCSF)."""
    out: dict[str, dict[str, dict[str, Any]]] = {}
    last = curve[curve["pass"] == curve["pass"].max()]
    for learner in last.learner.unique():
        pre = f"ch5.vision.learn.{learner}@{body}"
        mine: dict[str, dict[str, Any]] = {}
        for _, r in last[last.learner == learner].iterrows():
            for score, unit in (("pos_rmse_m", "m"), ("vel_nmse", "1"), ("target_rmse_m", "m")):
                if np.isfinite(r[score]):
                    mine[f"{pre}.{r.stream}_{score}"] = {"value": float(r[score]), "unit": unit}
        start = curve[(curve["pass"] == 0) & (curve.learner == learner)]
        for _, r in start.drop_duplicates("learner").iterrows():
            for score, unit in (("pos_rmse_m", "m"), ("vel_nmse", "1")):
                mine[f"{pre}.start_{score}"] = {"value": float(r[score]), "unit": unit}
        sel = last[last.learner == learner].set_index("stream")
        score = "vel_nmse" if learner == "xcsf" else "pos_rmse_m"
        if {"vision", "encoders"} <= set(sel.index):
            mine[f"{pre}.error_vision_over_encoders"] = {
                "value": float(sel.loc["vision", score] / sel.loc["encoders", score]),
                "unit": "1"}
        out[f"{learner}@{body}"] = mine
    return out
