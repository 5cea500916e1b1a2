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

from redlearn import numba_cache  # noqa: F401  (grouped cache stamp, first)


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


@njit(cache=True, inline="always")
def rls_update3(beta: np.ndarray, gain: np.ndarray, i: int, xe: np.ndarray, y: np.ndarray,
                 lam: float, pv: np.ndarray, pw: np.ndarray) -> None:  # fmt: skip
    """:func:`rls_update` for dp = 3 only (the thesis' kinematics: x = q̇ of 3 joints, no
    offset), its loops written out: the same operations in the same order, so the same numbers
    bit for bit, about a third faster. Inlined into the caller, which picks it for dp = 3 (a
    call with array arguments costs tens of ns; within rls_update the branch made both slower)."""
    x0, x1, x2 = xe[0], xe[1], xe[2]
    g = gain[i]
    denom = lam
    s = 0.0
    w = 0.0
    s += g[0, 0] * x0
    w += x0 * g[0, 0]
    s += g[0, 1] * x1
    w += x1 * g[1, 0]
    s += g[0, 2] * x2
    w += x2 * g[2, 0]
    g0, w0 = s, w
    denom += x0 * s
    s = 0.0
    w = 0.0
    s += g[1, 0] * x0
    w += x0 * g[0, 1]
    s += g[1, 1] * x1
    w += x1 * g[1, 1]
    s += g[1, 2] * x2
    w += x2 * g[2, 1]
    g1, w1 = s, w
    denom += x1 * s
    s = 0.0
    w = 0.0
    s += g[2, 0] * x0
    w += x0 * g[0, 2]
    s += g[2, 1] * x1
    w += x1 * g[1, 2]
    s += g[2, 2] * x2
    w += x2 * g[2, 2]
    g2, w2 = s, w
    denom += x2 * s
    g0 /= denom
    g1 /= denom
    g2 /= denom
    b = beta[i]
    for j in range(b.shape[0]):
        e = y[j]
        e -= b[j, 0] * x0
        e -= b[j, 1] * x1
        e -= b[j, 2] * x2
        b[j, 0] += e * g0
        b[j, 1] += e * g1
        b[j, 2] += e * g2
    if lam == 1.0:
        g[0, 0] -= g0 * w0
        g[0, 1] -= g0 * w1
        g[0, 2] -= g0 * w2
        g[1, 0] -= g1 * w0
        g[1, 1] -= g1 * w1
        g[1, 2] -= g1 * w2
        g[2, 0] -= g2 * w0
        g[2, 1] -= g2 * w1
        g[2, 2] -= g2 * w2
    else:
        inv_lam = 1.0 / lam
        g[0, 0] = (g[0, 0] - g0 * w0) * inv_lam
        g[0, 1] = (g[0, 1] - g0 * w1) * inv_lam
        g[0, 2] = (g[0, 2] - g0 * w2) * inv_lam
        g[1, 0] = (g[1, 0] - g1 * w0) * inv_lam
        g[1, 1] = (g[1, 1] - g1 * w1) * inv_lam
        g[1, 2] = (g[1, 2] - g1 * w2) * inv_lam
        g[2, 0] = (g[2, 0] - g2 * w0) * inv_lam
        g[2, 1] = (g[2, 1] - g2 * w1) * inv_lam
        g[2, 2] = (g[2, 2] - g2 * w2) * inv_lam
    pv[0], pv[1], pv[2] = g0, g1, g2  # the scratch holds what the loops leave in it
    pw[0], pw[1], pw[2] = w0, w1, w2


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
