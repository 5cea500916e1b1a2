"""SVD-based linear algebra of redundancy resolution (§1.2.2-1.2.3), compiled with numba.

* :func:`pinv` — pseudo-inverse J⁺ = V D⁺ Uᵀ from the SVD J = U D Vᵀ (Eq. 1.26-1.28), with rank
  truncation (singular values at or below ``tol`` are dropped, so rank loss at a singular
  configuration is handled) or, if ``damping`` > 0, the damped least-squares inverse
  σ/(σ² + λ²) of Chiaverini (1997).
* :func:`nullspace_projector` — P_J = [v_{r+1} … v_n][v_{r+1} … v_n]ᵀ from the right singular
  vectors (Eq. 1.30), r the numerical rank.
* :func:`prioritized` — Maciejewski & Klein's two-task solution (Eq. 1.34 / 3.7).
* :func:`prioritized_stack` — its extension to k tasks: each task is solved in the null space
  of all higher-priority tasks (projector of the stacked Jacobians, Eq. 1.30).
* :func:`extended` — the extended Jacobian (Eq. 1.35 / 3.8 / 4.2).
* :func:`local_optimization` — RMRC plus a projected gradient, Eq. 1.33.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from redlearn import numba_cache  # noqa: F401  (grouped cache stamp, first)

DEFAULT_TOL = 1.0e-6


@njit(cache=True)
def _rank(s: np.ndarray, tol: float) -> int:
    r = 0
    for i in range(s.shape[0]):
        if s[i] > tol:
            r += 1
    return r


@njit(cache=True)
def pinv(J: np.ndarray, tol: float = DEFAULT_TOL, damping: float = 0.0) -> np.ndarray:
    """Pseudo-inverse of J from its SVD (Eq. 1.28); damped least squares if damping > 0."""
    m, n = J.shape
    out = np.zeros((n, m))
    if m == 0 or n == 0:
        return out
    u, s, vt = np.linalg.svd(np.ascontiguousarray(J), full_matrices=False)
    lam2 = damping * damping
    for k in range(s.shape[0]):
        sk = s[k]
        if damping > 0.0:
            inv = sk / (sk * sk + lam2)
        elif sk > tol:
            inv = 1.0 / sk
        else:
            continue
        for i in range(n):
            vik = vt[k, i] * inv
            for j in range(m):
                out[i, j] += vik * u[j, k]
    return out


@njit(cache=True)
def nullspace_projector(J: np.ndarray, tol: float = DEFAULT_TOL) -> np.ndarray:
    """Orthogonal projector on ker(J) from the right singular vectors (Eq. 1.30)."""
    m, n = J.shape
    P = np.zeros((n, n))
    if m == 0:
        for i in range(n):
            P[i, i] = 1.0
        return P
    _, s, vt = np.linalg.svd(np.ascontiguousarray(J), full_matrices=True)
    r = _rank(s, tol)
    for k in range(r, n):
        for i in range(n):
            vi = vt[k, i]
            for j in range(n):
                P[i, j] += vi * vt[k, j]
    return P


@njit(cache=True)
def prioritized(
    J1: np.ndarray, nu1: np.ndarray, J2: np.ndarray, nu2: np.ndarray,
    tol: float = DEFAULT_TOL, damping: float = 0.0,
) -> np.ndarray:
    """q̇* = J1⁺ν1 + (J2 P_J1)⁺ (ν2 − J2 J1⁺ ν1)  (Maciejewski & Klein 1985, Eq. 1.34 / 3.7)."""
    J1p = pinv(J1, tol, damping)
    qd1 = J1p @ nu1
    P1 = nullspace_projector(J1, tol)
    J2P = np.ascontiguousarray(J2 @ P1)
    return qd1 + pinv(J2P, tol, damping) @ (nu2 - J2 @ qd1)


@njit(cache=True)
def prioritized_stack(
    J: np.ndarray, nu: np.ndarray, dims: np.ndarray,
    tol: float = DEFAULT_TOL, damping: float = 0.0,
) -> np.ndarray:
    """k-task prioritised solution. ``J`` stacks the tasks' Jacobians row-wise in priority
    order, ``nu`` their desired velocities, ``dims`` their dimensions. Task i is solved in the
    least-squares sense inside the null space of tasks 1..i-1 (extension of Eq. 1.34):
    q̇_i = q̇_{i-1} + (J_i P_{i-1})⁺ (ν_i − J_i q̇_{i-1}), P_{i-1} the projector (Eq. 1.30) of the
    stacked Jacobian of tasks 1..i-1."""
    n = J.shape[1]
    qd = np.zeros(n)
    P = np.eye(n)
    start = 0
    for t in range(dims.shape[0]):
        stop = start + dims[t]
        Ji = np.ascontiguousarray(J[start:stop])
        JiP = np.ascontiguousarray(Ji @ P)
        qd = qd + pinv(JiP, tol, damping) @ (nu[start:stop] - Ji @ qd)
        if t + 1 < dims.shape[0]:
            P = nullspace_projector(np.ascontiguousarray(J[:stop]), tol)
        start = stop
    return qd


@njit(cache=True)
def extended(
    J1: np.ndarray, nu1: np.ndarray, J2: np.ndarray, nu2: np.ndarray,
    tol: float = DEFAULT_TOL, damping: float = 0.0,
) -> np.ndarray:
    """q̇* = [J1; J2]⁻¹ [ν1; ν2]  (extended Jacobian, Baillieul 1985, Eq. 1.35 / 3.8 / 4.2).
    The inverse is taken from the SVD, so it is the exact inverse of a square regular J_ext and
    a rank-truncated pseudo-inverse otherwise."""
    m1 = J1.shape[0]
    m2 = J2.shape[0]
    n = J1.shape[1]
    Je = np.empty((m1 + m2, n))
    Je[:m1] = J1
    Je[m1:] = J2
    nu = np.empty(m1 + m2)
    nu[:m1] = nu1
    nu[m1:] = nu2
    return pinv(Je, tol, damping) @ nu


@njit(cache=True)
def local_optimization(
    J: np.ndarray, nu: np.ndarray, grad: np.ndarray, alpha: float,
    tol: float = DEFAULT_TOL, damping: float = 0.0,
) -> np.ndarray:
    """q̇ = J⁺ν + α P_J ∇Q(q)  (Eq. 1.33): α > 0 ascends Q, α < 0 descends it."""
    return pinv(J, tol, damping) @ nu + alpha * (nullspace_projector(J, tol) @ grad)
