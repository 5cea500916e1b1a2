"""Hyperparameters of SSGPR by maximising the exact GP marginal likelihood on a block of data.

The kernel is the ARD Gaussian (squared-exponential) kernel on the encoded inputs u,

    k(u, u') = σ_f² exp(-½ Σ_c (u_c - u'_c)² / ℓ_{i(c)}²) + σ_n² δ(u, u'),

that the random features approximate (Gijsberts & Metta 2013, the kernel of their SSGPR;
Rasmussen & Williams 2006, "R&W", Eq. 5.1). Column c of u belongs to raw input i(c): an
angle's sin and cos share one length scale, so that the kernel of an angle depends on its
angular distance only (2 - 2 cos Δ = (Δ sin)² + (Δ cos)²). One set (ℓ, σ_f, σ_n) serves all
outputs, which are standardised first: the objective is the sum over the outputs of the
negative log marginal likelihoods (R&W Eq. 5.8), all with the same K,

    L = ½ Σ_o y_oᵀ K⁻¹ y_o + (n_out/2) log|K| + (n n_out/2) log 2π,

and its gradient (R&W Eq. 5.9) ∂L/∂θ = -½ tr((Σ_o α_oα_oᵀ - n_out K⁻¹) ∂K/∂θ), α_o = K⁻¹y_o,
minimised by L-BFGS-B over the logarithms of the free parameters. A parameter given explicitly
stays fixed. The noise is kept at least ``noise_floor`` times σ_f: on noise-free data the
likelihood drives σ_n to zero, while the random-feature model needs a ridge λ = σ_n² (relative
to the feature scale σ_f²) that keeps its normal equations well conditioned. When σ_f and σ_n
are both free they are optimised as log σ_f and log(σ_n/σ_f), a box constraint.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
import scipy.optimize as sopt
from scipy.linalg import lapack

__all__ = ["HyperFit", "fit_hyperparameters"]

LOG_ELL_BOUNDS = (math.log(1e-2), math.log(1e4))
LOG_SF_BOUNDS = (math.log(1e-2), math.log(1e3))
MAX_NOISE_RATIO = 10.0


@dataclass(frozen=True)
class HyperFit:
    """Result of :func:`fit_hyperparameters`."""

    length_scale: np.ndarray  # (n_in,)
    signal_std: float
    noise_std: float
    nlml: float  # negative log marginal likelihood per sample and output at the optimum
    n_iter: int
    converged: bool


def _nlml(U: np.ndarray, groups: np.ndarray, n_in: int, Y: np.ndarray, log_ell: np.ndarray,
          log_sf: float, log_sn: float) -> tuple[float, np.ndarray, float, float]:
    """L / (n n_out) and its gradient w.r.t. log ℓ (n_in,), log σ_f (σ_n fixed) and log σ_n."""
    n, n_out = Y.shape
    V = U / np.exp(log_ell)[groups]
    sq = np.einsum("ij,ij->i", V, V)
    D2 = np.maximum(sq[:, None] + sq[None, :] - 2.0 * (V @ V.T), 0.0)
    Kf = np.exp(2.0 * log_sf) * np.exp(-0.5 * D2)
    sn2 = math.exp(2.0 * log_sn)
    K = Kf.copy()
    K.flat[:: n + 1] += sn2
    L, info = lapack.dpotrf(K, lower=1, clean=1, overwrite_a=1)
    if info != 0:
        return math.inf, np.zeros(n_in), 0.0, 0.0
    A = sla.cho_solve((L, True), Y, check_finite=False)
    logdet = 2.0 * float(np.sum(np.log(np.diag(L))))
    scale = 1.0 / (n * n_out)
    f = 0.5 * float(np.sum(Y * A)) + 0.5 * n_out * logdet + 0.5 * n * n_out * math.log(2 * math.pi)
    Kinv, info = lapack.dpotri(L, lower=1)
    if info != 0:
        return math.inf, np.zeros(n_in), 0.0, 0.0
    Kinv = np.tril(Kinv) + np.tril(Kinv, -1).T
    Q = A @ A.T - n_out * Kinv  # dL/dK = -Q/2
    M = Q * Kf
    # ∂K/∂log ℓ_c = Kf ⊙ (v_c - v_c')², and Σ_ab M_ab (v_a - v_b)² = 2 (Σ_a r_a v_a² - vᵀMv)
    r = M.sum(axis=1)
    g_cols = r @ (V * V) - np.einsum("ac,ac->c", V, M @ V)  # ½ Σ M ⊙ ∂K/∂log ℓ_c
    g_ell = -np.bincount(groups, weights=g_cols, minlength=n_in)
    g_sf = -float(M.sum())  # ∂K/∂log σ_f = 2 Kf
    g_sn = -sn2 * float(np.trace(Q))  # ∂K/∂log σ_n = 2 σ_n² I
    return f * scale, g_ell * scale, g_sf * scale, g_sn * scale


def fit_hyperparameters(
    U: np.ndarray,
    groups: np.ndarray,
    n_in: int,
    Y: np.ndarray,
    *,
    length_scale: np.ndarray | None,
    signal_std: float | None,
    noise_std: float | None,
    noise_floor: float,
    maxiter: int,
) -> HyperFit:
    """Fit the parameters given as None (see the module docstring) to encoded inputs ``U``
    (n, n_u) whose column c belongs to raw input ``groups[c]``, and standardised outputs ``Y``
    (n, n_out). Starts from ℓ = √n_in, σ_f = 1, σ_n = 0.1 σ_f (at least the floor)."""
    U = np.ascontiguousarray(U, dtype=np.float64)
    Y = np.ascontiguousarray(Y, dtype=np.float64)
    groups = np.asarray(groups, dtype=np.int64)
    free_ell = length_scale is None
    free_sf = signal_std is None
    free_sn = noise_std is None
    log_ell0 = (np.full(n_in, 0.5 * math.log(n_in)) if free_ell
                else np.log(np.asarray(length_scale, dtype=np.float64)))
    log_sf0 = 0.0 if free_sf else math.log(float(signal_std))  # type: ignore[arg-type]
    lfloor = math.log(noise_floor)
    if free_sn:
        log_r0 = max(math.log(0.1), lfloor)
    else:
        log_sn_fixed = math.log(float(noise_std))  # type: ignore[arg-type]

    x0: list[float] = []
    bounds: list[tuple[float, float]] = []
    if free_ell:
        x0 += list(log_ell0)
        bounds += [LOG_ELL_BOUNDS] * n_in
    if free_sf:
        lo, hi = LOG_SF_BOUNDS
        if not free_sn:  # σ_f ≤ σ_n / floor
            hi = min(hi, log_sn_fixed - lfloor)
            lo = min(lo, hi)
        x0.append(min(max(log_sf0, lo), hi))
        bounds.append((lo, hi))
    if free_sn:
        if free_sf:
            x0.append(log_r0)  # log(σ_n/σ_f)
            bounds.append((lfloor, math.log(MAX_NOISE_RATIO)))
        else:  # log σ_n, σ_n ≥ floor σ_f
            x0.append(log_sf0 + log_r0)
            bounds.append((log_sf0 + lfloor, log_sf0 + math.log(MAX_NOISE_RATIO)))

    def unpack(t: np.ndarray) -> tuple[np.ndarray, float, float]:
        i = 0
        if free_ell:
            le = t[:n_in]
            i = n_in
        else:
            le = log_ell0
        if free_sf:
            lsf = float(t[i])
            i += 1
        else:
            lsf = log_sf0
        if free_sn:
            lsn = float(t[i]) + (lsf if free_sf else 0.0)
        else:
            lsn = log_sn_fixed
        return le, lsf, lsn

    def objective(t: np.ndarray) -> tuple[float, np.ndarray]:
        le, lsf, lsn = unpack(t)
        f, g_ell, g_sf, g_sn = _nlml(U, groups, n_in, Y, le, lsf, lsn)
        if not math.isfinite(f):
            return 1e30, np.zeros_like(t)
        g: list[float] = list(g_ell) if free_ell else []
        if free_sf:
            # with σ_n = r σ_f both free, moving log σ_f moves log σ_n too
            g.append(g_sf + (g_sn if free_sn else 0.0))
        if free_sn:
            g.append(g_sn)
        return f, np.asarray(g)

    if x0:
        res = sopt.minimize(objective, np.asarray(x0), jac=True, method="L-BFGS-B",
                            bounds=bounds, options={"maxiter": int(maxiter)})
        le, lsf, lsn = unpack(res.x)
        nlml, n_iter, ok = float(res.fun), int(res.nit), bool(res.success)
    else:
        le, lsf, lsn = unpack(np.zeros(0))
        nlml, n_iter, ok = objective(np.zeros(0))[0], 0, True
    return HyperFit(np.exp(le), math.exp(lsf), math.exp(lsn), nlml, n_iter, ok)
