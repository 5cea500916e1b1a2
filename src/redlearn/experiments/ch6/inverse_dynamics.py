"""Chapter 6, §6.1.1: LWPR learns the inverse dynamics of the 3-DOF arm from random states
(Fig 6.1, Table 6.1).

The model is ID_LWPR = LWPR_learn([q, q̇, q̈], τ) (Eq. 6.1), one LWPR output per joint torque,
inputs normalised per joint kind by Table 6.1's norm_in = (2π, 10, 200). The random bootstrap
draws i.i.d. states q ∈ [0, 2π], q̇ ∈ [-10, 10], q̈ ∈ [-200, 200] (the thesis's "estimated
ranges") and labels them with the analytic inverse dynamics (RNEA, Eq. 1.17). Every
``eval_every`` samples the model is scored on ``n_test`` held-out random states by the NMAE of
§6.1.1,

    NMAE = Σ_i |τ̂_i − τ_i| / (n_p · max_i |τ̂_i|)       (per joint; the thesis plots τ1)

(the other reading of its normaliser, the mean |τ_j| of the points instead of the largest
predicted one, is recorded as ``mae_rel_tau<j>``: 0.54 for τ1 in the full profile where the
printed formula gives 0.21, issue 26) and its receptive fields are counted per output; the
NMSE of each torque (MSE over the variance of τ_j on the held-out states) is recorded beside it.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd

from redlearn.experiments.ch6.states import trial_states
from redlearn.experiments.common.learners import make_lwpr
from redlearn.robots.analytic import AnalyticArm

#: Table 6.1's per-joint-kind normalisation (q, q̇, q̈)
KINDS = ("q", "qd", "qdd")


def id_norm_in(norm: Sequence[float], dof: int) -> np.ndarray:
    """Table 6.1's norm_in, one value per joint kind (q, q̇, q̈), spread over the 3·dof inputs
    [q_1..q_n, q̇_1..q̇_n, q̈_1..q̈_n] ("we have normalized identically each joint")."""
    norm = [float(v) for v in norm]
    if len(norm) != len(KINDS):
        raise ValueError(f"norm_in needs one value per joint kind {KINDS}, got {len(norm)}")
    if not all(np.isfinite(v) and v > 0 for v in norm):
        raise ValueError(f"norm_in values must be positive and finite, got {norm}")
    return np.repeat(np.asarray(norm), dof)


def id_params(params: dict[str, Any], dof: int) -> dict[str, Any]:
    """LWPR keyword arguments from a chapter 6 parameter section (norm_in per joint kind)."""
    out = dict(params)
    out["norm_in"] = id_norm_in(params["norm_in"], dof)
    return out


def nmae(tau_hat: np.ndarray, tau: np.ndarray) -> np.ndarray:
    """§6.1.1's NMAE per joint: mean |τ̂ − τ| over the points, divided by the largest predicted
    |τ̂| (NaN where the model predicts 0 everywhere)."""
    tau_hat = np.asarray(tau_hat, dtype=float)
    scale = np.max(np.abs(tau_hat), axis=0)
    mae = np.mean(np.abs(tau_hat - np.asarray(tau, dtype=float)), axis=0)
    out = np.full(mae.shape, np.nan)
    np.divide(mae, scale, out=out, where=scale > 0)
    return out


def bootstrap_curve(
    analytic: AnalyticArm, params: dict[str, Any], n_samples: int, eval_every: int,
    n_test: int, qd_max: float, qdd_max: float, seed: int, data=None, learner=None,
    data_samples: int | None = None,
) -> pd.DataFrame:
    """Fig 6.1 for one trial: NMAE of each torque and receptive fields per output every
    ``eval_every`` random samples, up to ``n_samples``; the states from ``data`` (the trial's
    :class:`~redlearn.experiments.ch6.data.StatesData`, stream ``id``, of ``data_samples``
    states, default ``n_samples``: the first ``n_samples`` are learnt) or, without it, drawn
    here by :func:`trial_states` (the same numbers). ``learner``: a fresh model to learn
    (another learner than Table 6.1's LWPR from ``params``, issue 26); without receptive
    fields, its ``rfs_*`` columns are -1."""
    if n_samples < 1 or eval_every < 1 or n_test < 1:
        raise ValueError("n_samples, eval_every and n_test must be positive")
    dof = analytic.n
    n_data = int(n_samples if data_samples is None else data_samples)
    if n_data < n_samples:
        raise ValueError(f"{n_samples} samples asked from a stream of {n_data}")
    if data is None:
        (X, T), (Xt, Tt) = trial_states(analytic, seed, n_data, n_test, qd_max, qdd_max)
    else:
        X, T = data.states("train", n_data, dof)
        Xt, Tt = data.states("test", n_test, dof)
    X, T = X[:n_samples], T[:n_samples]
    model = (make_lwpr(id_params(params, dof), n_in=3 * dof, n_out=dof) if learner is None
             else learner)
    checkpoints = list(range(eval_every, n_samples + 1, eval_every))
    if checkpoints[-1] != n_samples:
        checkpoints.append(n_samples)
    rows, done = [], 0
    for c in checkpoints:
        model.partial_fit(X[done:c], T[done:c])
        done = c
        pred = model.predict(Xt)
        err = nmae(pred, Tt)
        mse = np.mean((pred - Tt) ** 2, axis=0) / np.var(Tt, axis=0)
        # the other reading of §6.1.1's normalisation: by the mean |τ_j| of the points
        rel = np.mean(np.abs(pred - Tt), axis=0) / np.mean(np.abs(Tt), axis=0)
        rfs = np.asarray(getattr(model, "n_rfs", [-1] * dof))
        rows.append({
            "seed": seed, "n_samples": c,
            **{f"nmae_tau{j + 1}": float(err[j]) for j in range(dof)},
            **{f"nmse_tau{j + 1}": float(mse[j]) for j in range(dof)},
            **{f"mae_rel_tau{j + 1}": float(rel[j]) for j in range(dof)},
            **{f"rfs_out{j + 1}": int(rfs[j]) for j in range(dof)},
            "rfs_max": int(rfs.max()),
        })
    return pd.DataFrame(rows)


def trial_metrics(curve: pd.DataFrame, window: int, model: str = "lwpr"
                  ) -> dict[str, dict[str, Any]]:
    """Per-trial metrics of Fig 6.1 for the ledger (the thesis: "stabilized both in terms of
    prediction error and in term of number of receptive fields after 3·10⁴ training samples";
    "the normalized error is stabilized approximatively to 0.4"):

    * the level of the NMAE of τ1: its mean over the checkpoints of the last ``window``
      samples (one checkpoint's NMAE moves with the held-out draw of τ̂_max);
    * its change: |mean over the last window / mean over the window before − 1|;
    * the receptive fields of the largest output at the end, and their growth over the last
      window (end / ``window`` samples before − 1).
    """
    n = curve.n_samples.to_numpy()
    n_end = int(n[-1])
    if window <= 0 or 2 * window > n_end:
        raise ValueError(f"the stability window must lie in (0, {n_end // 2}], got {window}")
    last = curve[n > n_end - window]
    prev = curve[(n > n_end - 2 * window) & (n <= n_end - window)]
    at_start = curve[n <= n_end - window]
    if prev.empty or at_start.empty:
        raise ValueError(f"no checkpoint in the window before the last {window} samples")
    level = float(last.nmae_tau1.mean())
    pre = f"ch6.id_bootstrap.{model}"
    end = curve.iloc[-1]
    rfs = {  # a learner without receptive fields (rfs_max -1) has no such metrics
        f"{pre}.rfs_per_output_final": {"value": float(end.rfs_max), "unit": "1"},
        f"{pre}.rfs_growth_last_window": {
            "value": float(end.rfs_max / at_start.iloc[-1].rfs_max - 1.0), "unit": "1"},
    } if end.rfs_max >= 0 else {}
    return {
        f"{pre}.nmae_tau1_final": {"value": level, "unit": "1"},
        f"{pre}.nmae_tau1_change_last_window": {
            "value": float(abs(level / prev.nmae_tau1.mean() - 1.0)), "unit": "1"},
        **rfs,
        f"{pre}.n_samples_final": {"value": float(n_end), "unit": "1"},
        # the NMAE normalised by the mean |τ1| instead of the largest predicted |τ̂1|
        **({f"{pre}.mae_rel_tau1_final": {"value": float(last.mae_rel_tau1.mean()),
                                           "unit": "1"}} if "mae_rel_tau1" in curve else {}),
        # not thesis claims: how good each torque is (NMSE 1 = the variance of τ_j)
        **{f"{pre}.nmse_tau{j}_final": {"value": float(last[f"nmse_tau{j}"].mean()), "unit": "1"}
           for j in range(1, 10) if f"nmse_tau{j}" in curve},
    }
