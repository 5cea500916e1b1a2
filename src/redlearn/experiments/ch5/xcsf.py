"""Not in the thesis (§7.2.1 asks for the comparison on more experiments): XCSF learning
iCub's fingertip and elbow velocity kinematics, condition z = q (within the joint limits, mapped
to [0, 1]), prediction input x = q̇, output ν (Eq. 3.1-3.5), bootstrapped on the same number of
i.i.d. random configurations as §5.2's LWPR models (q uniform within the limits, q̇ ~ U[−1, 1]
rad/s, ν = J(q) q̇ from the analytic model), then run in Fig 5.2, the numpad and the circle on
the simulator backend beside LWPR, learning on.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np
import pandas as pd

from redlearn.experiments.ch5.data import POINTS, ICubData, make_icub_data
from redlearn.robots.icub import ICubArm


def make_xcsf(arm: ICubArm, params: dict[str, Any], seed: int, point: str):
    from redlearn.learners.xcsf import XCSF

    return XCSF(arm.n, arm.n, 3, seed=int(seed) * 10 + POINTS.index(point),
                z_low=arm.spec.lower, z_high=arm.spec.upper, **params)


def bootstrap(arm: ICubArm, params: dict[str, Any], point: str, n_samples: int,
              checkpoints: list[int], n_test: int, seed: int, data: ICubData | None = None
              ) -> tuple[pd.DataFrame, Any, float]:
    """The XCSF model of one point learnt from ``n_samples`` i.i.d. random (q, q̇, ν): its
    velocity NMSE (on §5.2's held-out set) and classifiers at each checkpoint, the model, and
    the learning time (s; kept out of the curve, which is deterministic)."""
    if data is None:
        data = make_icub_data(arm, seed, {point: int(n_samples)}, int(n_test))
    Q, Qd, V = data.velocities(point, int(n_samples))
    Qt, Qdt, _, Vt = data.test(point, int(n_test))
    m = make_xcsf(arm, params, seed, point)
    marks = sorted({int(c) for c in checkpoints if 0 < int(c) < n_samples} | {int(n_samples)})
    rows, done, spent = [], 0, 0.0
    for c in marks:
        t0 = time.perf_counter()
        m.partial_fit(Q[done:c], Qd[done:c], V[done:c])
        spent += time.perf_counter() - t0
        done = c
        V_hat = m.predict(Qt, Qdt)
        nmse = float(np.mean(np.mean((Vt - V_hat) ** 2, axis=0) / np.var(Vt, axis=0)))
        rows.append({"samples": c, "n_macro": float(m.n_macro), "n_micro": float(m.n_micro),
                     "vel_nmse": nmse})
    return pd.DataFrame(rows), m, spent


def bootstrap_metrics(curve: pd.DataFrame, point: str) -> dict[str, dict[str, Any]]:
    end = curve.iloc[-1]
    pre = f"ch5.init_{point}.xcsf"
    return {f"{pre}.vel_nmse": {"value": float(end.vel_nmse), "unit": "1"},
            f"{pre}.n_macro": {"value": float(end.n_macro), "unit": "classifiers"},
            f"{pre}.samples": {"value": float(end.samples), "unit": "samples"}}


def timing_metrics(point: str, seconds: float) -> dict[str, dict[str, Any]]:
    """The bootstrap's wall-clock learning time, kept out of the ledger's metrics (a timing
    differs run to run; the metrics of a seed are the same bytes every time)."""
    return {f"ch5.init_{point}.xcsf.train_s": {"value": float(seconds), "unit": "s"}}
