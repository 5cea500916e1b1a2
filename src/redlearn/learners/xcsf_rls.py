"""Linear recursive-least-squares predictions of XCSF classifiers (thesis Eq. 2.15 and
Appendix A, Eq. A.9; SPEC.md "Classifier prediction", "Update" 2), compiled with numba.

Each classifier predicts ŷ = β·x̃ₑ with the extended input x̃ₑ = [offset, x] when an offset is
used (``offset`` > 0, so β = [β₀ | B], Eq. 3.10) and x̃ₑ = x otherwise (the local Jacobian of
Eq. 3.2 for forward velocity kinematics). With an offset of 0 the Java XCSF keeps a column
whose input is always 0; it never receives any gain, so leaving it out gives the same numbers.

RLS step with forgetting factor λ and gain matrix P (initially δ_rls·I):

    g = P x̃ₑ / (λ + x̃ₑᵀ P x̃ₑ),   β ← β + (y − ŷ) gᵀ,   P ← (I − g x̃ₑᵀ) P / λ.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from redlearn.learners import xcsf_numba_cache  # noqa: F401  (grouped cache stamp, first)


@njit(cache=True)
def extend_input(x: np.ndarray, offset: float, xe: np.ndarray) -> None:
    """x̃ₑ = [offset, x] if offset > 0, else x."""
    if offset > 0.0:
        xe[0] = offset
        for k in range(x.shape[0]):
            xe[k + 1] = x[k]
    else:
        for k in range(x.shape[0]):
            xe[k] = x[k]


@njit(cache=True)
def linear_predict(beta: np.ndarray, i: int, xe: np.ndarray, out: np.ndarray) -> None:
    """out = β_i·x̃ₑ for row i of β (shape (cap, dy, dp))."""
    for j in range(beta.shape[1]):
        s = 0.0
        for k in range(beta.shape[2]):
            s += beta[i, j, k] * xe[k]
        out[j] = s


@njit(cache=True)
def rls_update(beta: np.ndarray, gain: np.ndarray, i: int, xe: np.ndarray, y: np.ndarray,
               lam: float, pv: np.ndarray, pw: np.ndarray) -> None:  # fmt: skip
    """One RLS step on (β_i, P_i) for the sample (x̃ₑ, y); pv, pw are scratch."""
    dp = xe.shape[0]
    denom = lam
    for r in range(dp):
        s = 0.0
        w = 0.0
        for c in range(dp):
            s += gain[i, r, c] * xe[c]
            w += xe[c] * gain[i, c, r]
        pv[r] = s
        pw[r] = w
        denom += xe[r] * s
    for r in range(dp):
        pv[r] /= denom  # the gain vector g
    for j in range(beta.shape[1]):
        e = y[j]
        for k in range(dp):
            e -= beta[i, j, k] * xe[k]
        for k in range(dp):
            beta[i, j, k] += e * pv[k]
    if lam == 1.0:
        for r in range(dp):
            g = pv[r]
            for c in range(dp):
                gain[i, r, c] -= g * pw[c]
    else:
        inv_lam = 1.0 / lam
        for r in range(dp):
            g = pv[r]
            for c in range(dp):
                gain[i, r, c] = (gain[i, r, c] - g * pw[c]) * inv_lam


@njit(cache=True)
def init_gain(gain: np.ndarray, i: int, scale: float) -> None:
    """P_i = δ_rls·I (covering and reproduction)."""
    dp = gain.shape[1]
    for r in range(dp):
        for c in range(dp):
            gain[i, r, c] = 0.0
        gain[i, r, r] = scale


@njit(cache=True)
def reset_gain(gain: np.ndarray, i: int, scale: float) -> None:
    """The Java gain reset at compaction adds the initial scale to the diagonal: P_ii += δ_rls."""
    for r in range(gain.shape[1]):
        gain[i, r, r] += scale
