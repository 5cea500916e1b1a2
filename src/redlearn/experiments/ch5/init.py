"""§5.2: initialising the LWPR forward-kinematics models of iCub's fingertip and elbow.

Input q (4 joints), output ξ (3 coordinates, root_link), one model per point; norm_in = the
joint ranges in degrees (105.5, 160.8, 117, 111.5), w_gen 0.2, init_D tuned "from comparing the
performance over a set of bootstrap phases" with update_D off (thesis: 150), then 5·10⁴
samples for the fingertip and 3·10⁴ for the elbow.

The thesis gives the ranges in degrees but not the unit of q. Two readings
(``ch5.init.readings``): ``degrees`` (q in degrees, so q / norm_in spans [0, 1] per joint, the
chapter 4 convention) and ``radians`` (q in radians divided by ranges in degrees: the inputs
span ~0.03 of a unit). Both are run; the sweep says which one an init_D of 150 fits.

Accuracy: NMSE of the position ξ̂(q) and of the velocity ν̂ = Ĵ(q) q̇ (the Jacobian of the
learnt model, Eq. 2.13, what the controller uses, §3.1.3) on held-out random (q, q̇), mean over
the 3 coordinates (Eq. 4.1).
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np
import pandas as pd

from redlearn.experiments.ch5.data import POINTS, ICubData, make_icub_data
from redlearn.experiments.common.learners import make_lwpr
from redlearn.robots.icub import ICubArm

READINGS = ("degrees", "radians")


def input_scale(reading: str) -> float:
    """Factor from radians to the reading's unit of q."""
    if reading not in READINGS:
        raise ValueError(f"reading must be one of {READINGS}, got {reading!r}")
    return float(np.degrees(1.0)) if reading == "degrees" else 1.0


def _nmse(y: np.ndarray, y_hat: np.ndarray) -> float:
    """Mean over coordinates of MSE / variance (Eq. 4.1)."""
    return float(np.mean(np.mean((y - y_hat) ** 2, axis=0) / np.var(y, axis=0)))


def accuracy(model, reading: str, test: tuple) -> tuple[float, float]:
    """(position NMSE, velocity NMSE) of an LWPR model on a test set
    (:func:`redlearn.experiments.ch5.data.test_set`). With q in
    degrees the learnt Jacobian is per degree: ν̂ = Ĵ (q̇ · 180/π)."""
    Q, Qd, X, V = test
    s = input_scale(reading)
    Y, J = model.predict_J(Q * s)
    V_hat = np.einsum("tij,tj->ti", J, Qd * s)
    return _nmse(X, Y), _nmse(V, V_hat)


def model_params(params: dict[str, Any], **override: Any) -> dict[str, Any]:
    p = {**params, **override}
    p["norm_in"] = [float(v) for v in p["norm_in"]]
    return p


def init_D_sweep(arm: ICubArm, params: dict[str, Any], grid: list[float], readings: list[str],
                 n_samples: int, n_test: int, seed: int,
                 data: ICubData | None = None) -> pd.DataFrame:
    """§5.2's tuning of init_D with update_D off: one bootstrap of ``n_samples`` random
    configurations per (reading, init_D, point), the same samples for all; its accuracy and
    receptive fields. ``data``: the seed's file of :mod:`.ch5_data` (None: made here, the same
    numbers)."""
    if data is None:
        data = make_icub_data(arm, seed, dict.fromkeys(POINTS, int(n_samples)), int(n_test))
    rows = []
    for point in POINTS:
        Q, Y = data.positions(point, int(n_samples))
        test = data.test(point, int(n_test))
        for reading in readings:
            s = input_scale(reading)
            for d in grid:
                m = make_lwpr(model_params(params, init_D=float(d), update_D=False),
                              n_in=4, n_out=3).partial_fit(Q * s, Y)
                pos, vel = accuracy(m, reading, test)
                rows.append({"point": point, "reading": reading, "init_D": float(d),
                             "n_rfs": float(np.mean(m.n_rfs)), "pos_nmse": pos,
                             "vel_nmse": vel})
    return pd.DataFrame(rows)


def best_init_D(sweep: pd.DataFrame, reading: str, point: str = "fingertip",
                column: str = "vel_nmse") -> float:
    """The init_D of the smallest error (first of ties) in one seed's sweep."""
    sub = sweep[(sweep.reading == reading) & (sweep.point == point)]
    return float(sub.loc[sub[column].idxmin(), "init_D"])


def learn_model(arm: ICubArm, params: dict[str, Any], point: str, reading: str,
                n_samples: int, checkpoints: list[int], n_test: int, seed: int,
                timing: list | None = None, data: ICubData | None = None
                ) -> tuple[pd.DataFrame, Any]:
    """The §5.2 bootstrap of one point's model: accuracy and receptive fields at each
    checkpoint (samples), and the model; the learning time (s, the evaluations apart) is
    appended to ``timing`` if given (kept out of the curve, which is deterministic).
    ``data``: the seed's file of :mod:`.ch5_data` (None: made here, the same numbers)."""
    s = input_scale(reading)
    if data is None:
        data = make_icub_data(arm, seed, {point: int(n_samples)}, int(n_test))
    Q, Y = data.positions(point, int(n_samples))
    test = data.test(point, int(n_test))
    m = make_lwpr(model_params(params), n_in=4, n_out=3)
    marks = sorted({int(c) for c in checkpoints if 0 < int(c) < n_samples} | {int(n_samples)})
    rows, done, spent = [], 0, 0.0
    for c in marks:
        t0 = time.perf_counter()
        m.partial_fit(Q[done:c] * s, Y[done:c])
        spent += time.perf_counter() - t0
        done = c
        pos, vel = accuracy(m, reading, test)
        rows.append({"samples": c, "n_rfs": float(np.mean(m.n_rfs)), "pos_nmse": pos,
                     "vel_nmse": vel})
    if timing is not None:
        timing.append(spent)
    return pd.DataFrame(rows), m


def sweep_metrics(sweep: pd.DataFrame, thesis_init_D: float) -> dict[str, dict[str, Any]]:
    """Per-seed metrics of the sweep (case ``init_sweep``): the best init_D of each reading by
    the fingertip's velocity NMSE (and by its position NMSE), |ln(best / thesis)|, and the
    accuracy and receptive fields at the thesis's init_D where the grid has it."""
    out: dict[str, dict[str, Any]] = {}
    pre = "ch5.init_sweep.lwpr"
    for reading in sorted(set(sweep.reading)):
        best = best_init_D(sweep, reading)
        out[f"{pre}.best_init_D_{reading}"] = {"value": best, "unit": "1"}
        out[f"{pre}.best_init_D_pos_{reading}"] = {
            "value": best_init_D(sweep, reading, column="pos_nmse"), "unit": "1"}
        out[f"{pre}.log_ratio_to_thesis_{reading}"] = {
            "value": float(abs(np.log(best / thesis_init_D))), "unit": "1"}
        at = sweep[(sweep.reading == reading) & (sweep.init_D == thesis_init_D)]
        for point in POINTS:
            row = at[at.point == point]
            if len(row):
                out[f"{pre}.vel_nmse_{point}_{reading}"] = {
                    "value": float(row.vel_nmse.iloc[0]), "unit": "1"}
                out[f"{pre}.n_rfs_{point}_{reading}"] = {
                    "value": float(row.n_rfs.iloc[0]), "unit": "RFs"}
    return out


def model_metrics(curve: pd.DataFrame, point: str, model: str = "lwpr"
                  ) -> dict[str, dict[str, Any]]:
    """Per-seed metrics of one bootstrap (case ``init_<point>``, ``model`` its variant): the
    final accuracy and receptive fields, and the best velocity NMSE along the bootstrap
    over the final one (> 1: the model got worse while learning)."""
    end = curve.iloc[-1]
    pre = f"ch5.init_{point}.{model}"
    return {f"{pre}.vel_nmse": {"value": float(end.vel_nmse), "unit": "1"},
            f"{pre}.pos_nmse": {"value": float(end.pos_nmse), "unit": "1"},
            f"{pre}.n_rfs": {"value": float(end.n_rfs), "unit": "RFs"},
            f"{pre}.samples": {"value": float(end.samples), "unit": "samples"},
            f"{pre}.vel_nmse_final_over_best": {
                "value": float(end.vel_nmse / curve.vel_nmse.min()), "unit": "1"}}
