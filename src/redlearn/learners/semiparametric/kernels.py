"""The compiled recursive least squares of the semiparametric model's parametric part.

For each sample t (regressor Y_t (n, p), torques τ_t (n,)):

    A ← β A + λ(1 − β) I + Y_tᵀ Y_t,   b ← β b + Y_tᵀ τ_t,   π̂_t = A⁻¹ b

(the regularised least-squares solution over the stream, exactly, with the prior λI kept alive
under forgetting), by a Cholesky factorisation A = L Lᵀ of the p × p matrix (p = 10 per body)
and two triangular solves, written out (p is small: LAPACK's call overhead would dominate).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from redlearn import numba_cache  # noqa: F401  (the cache stamps of the kernels)


@njit(cache=True)
def _cholesky_solve(A: np.ndarray, b: np.ndarray, L: np.ndarray, out: np.ndarray) -> bool:
    """out = A⁻¹ b for a symmetric positive definite A (its lower factor in ``L``); False if
    A is not positive definite (``out`` then undefined)."""
    p = A.shape[0]
    for j in range(p):
        s = A[j, j]
        for k in range(j):
            s -= L[j, k] * L[j, k]
        if not s > 0.0:
            return False
        d = math.sqrt(s)
        L[j, j] = d
        for i in range(j + 1, p):
            s = A[i, j]
            for k in range(j):
                s -= L[i, k] * L[j, k]
            L[i, j] = s / d
    for i in range(p):  # L z = b
        s = b[i]
        for k in range(i):
            s -= L[i, k] * out[k]
        out[i] = s / L[i, i]
    for i in range(p - 1, -1, -1):  # Lᵀ θ = z
        s = out[i]
        for k in range(i + 1, p):
            s -= L[k, i] * out[k]
        out[i] = s / L[i, i]
    return True


@njit(cache=True)
def rls_stream(A: np.ndarray, b: np.ndarray, Ys: np.ndarray, T: np.ndarray, beta: float,
               lam: float, thetas: np.ndarray) -> bool:
    """Learn the rows of ``Ys`` (t, n, p), ``T`` (t, n) in order, updating ``A`` (p, p) and
    ``b`` (p,) in place; ``thetas[i]`` receives π̂ after sample i. False if A stopped being
    positive definite (it cannot with λ > 0; the caller keeps its previous state)."""
    p = A.shape[0]
    n = Ys.shape[1]
    refresh = lam * (1.0 - beta)
    L = np.zeros((p, p))
    for t in range(Ys.shape[0]):
        Y = Ys[t]
        if beta < 1.0:
            for r in range(p):
                for c in range(p):
                    A[r, c] *= beta
                A[r, r] += refresh
                b[r] *= beta
        for r in range(p):
            for c in range(p):
                s = 0.0
                for k in range(n):
                    s += Y[k, r] * Y[k, c]
                A[r, c] += s
            s = 0.0
            for k in range(n):
                s += Y[k, r] * T[t, k]
            b[r] += s
        if not _cholesky_solve(A, b, L, thetas[t]):
            return False
    return True
