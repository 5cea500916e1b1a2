"""Compiled (numba) kernels of I-SSGPR: features, the recursive least-squares update with rank-1
Cholesky updates, and the predictions with their Jacobians.

References: Gijsberts & Metta 2013, "Real-time model learning using Incremental Sparse
Spectrum Gaussian Process Regression", Neural Networks 41:59-69 (below "G&M"; cited by
content, their I-SSGPR algorithm: random features, the rank-1 Cholesky update of the factor of
A and the weight update); Rahimi & Recht 2007, "Random features for large-scale kernel
machines", NIPS 20 ("R&R", §3 and Algorithm 1, random Fourier features).

State (all float64, C order), m = D/2 frequencies, D features, n_u encoded inputs:

* ``omT`` (n_u, m): the frequencies Ωᵀ in the units of the encoded input u (length scales
  folded in: ω_j ~ N(0, diag(1/ℓ²)), the spectral density of the Gaussian kernel, R&R Alg. 1);
* ``code``, ``pos`` (n_in,) int64: raw input i is linear (code 0, ``u[pos] = (x - mean)/std``)
  or an angle (code 1, ``u[pos], u[pos+1] = sin x, cos x``); ``xm``, ``xs`` its mean and std;
* ``R`` (D, D): upper-triangular Cholesky factor of A = RᵀR (lower triangle zero), rows
  contiguous; ``W`` (n_out, D): the weights, one contiguous row per output (standardised
  outputs ``(y - ym)/ys``);
* ``par``: :data:`P_AMP` σ_f/√m, :data:`P_SQRT_BETA` √β, :data:`P_REFRESH` c (see
  :func:`update_stream`); ``cnt``: :data:`C_N_RLS` samples learnt, :data:`C_REFRESH_K` next
  refreshed diagonal entry.

Features (G&M's SSGPR features; R&R §3 with the paired cos/sin map): z = Ω u,
φ(u) = σ_f/√m [cos z, sin z] (cos in entries 0..m-1, sin in m..D-1), so that
φ(u)ᵀφ(u') = σ_f²/m Σ_j cos(ω_jᵀ(u - u')) → σ_f² exp(-½ |(u - u')/ℓ|²).

Speed: the O(D²) work of an update is two passes over R — the Givens sweep of the rank-1
update (along rows) with the forward substitution Rᵀt = φ of the new R riding along (an axpy
per row), then the back substitution Rg = t (a dot product per row). The inner loops run over
contiguous row views, which numba compiles to vector code (indexing ``R[k, j]`` with a loop
counter that starts past 0 does not vectorise: ~2.5x slower); the dot products (:func:`_dot`)
keep four running sums in a fixed order, which vectorises without fast-math, so the numbers
are the same bits on every CPU (reassociation by the compiler would depend on the host's vector
width). No kernel uses fast-math flags.
A stream (``partial_fit``) is one compiled call; ``update`` is the same kernel on a one-row
stream, so the two give the same numbers bit for bit.
"""

from __future__ import annotations

import math

from numba import njit

from redlearn import numba_cache  # noqa: F401  (grouped cache stamp, first)

# par entries
P_AMP = 0  # σ_f / sqrt(m): the feature amplitude
P_SQRT_BETA = 1  # sqrt of the forgetting factor β
P_REFRESH = 2  # c = D (1 - β) λ, the prior refresh added per step (0 when β = 1)
N_PAR = 3
# cnt entries
C_N_RLS = 0  # samples learnt by the RLS
C_REFRESH_K = 1  # diagonal entry refreshed at the next step (cycles 0..D-1)
N_CNT = 2
# raw input codes
LINEAR = 0
ANGLE = 1


def work_size(n_u: int, m: int, n_out: int) -> int:
    """Length of the float work array of :func:`update_stream` and :func:`predict_batch`."""
    return n_u + 8 * m + 2 * n_out


@njit(cache=True)
def _dot(a, b):  # pragma: no cover - compiled
    """Σ_i a[i] b[i] of two 1-D arrays of one length, in four running sums (i mod 4) added as
    (s0 + s1) + (s2 + s3), then the tail: a fixed order that vectorises without fast-math, so
    the result is the same bits on every CPU (reassociation by the compiler would depend on
    the host's vector width)."""
    n = a.shape[0]
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    m = n - n % 4
    for i in range(0, m, 4):
        s0 += a[i] * b[i]
        s1 += a[i + 1] * b[i + 1]
        s2 += a[i + 2] * b[i + 2]
        s3 += a[i + 3] * b[i + 3]
    s = (s0 + s1) + (s2 + s3)
    for i in range(m, n):
        s += a[i] * b[i]
    return s


@njit(cache=True, inline="always")
def _encode(x, code, pos, xm, xs, u):  # pragma: no cover - compiled
    """u = the encoded input of raw x: standardised linear inputs, (sin, cos) of angles."""
    for i in range(x.shape[0]):
        p = pos[i]
        if code[i] == ANGLE:
            u[p] = math.sin(x[i])
            u[p + 1] = math.cos(x[i])
        else:
            u[p] = (x[i] - xm[i]) / xs[i]


@njit(cache=True, inline="always")
def _features(u, omT, cz, sz):  # pragma: no cover - compiled
    """cz, sz = cos(Ωu), sin(Ωu) (the features without the amplitude); z accumulated as axpy
    over the rows of Ωᵀ (contiguous, vectorised)."""
    n_u, m = omT.shape
    cz[:] = 0.0
    for c in range(n_u):
        uc = u[c]
        row = omT[c]
        for j in range(m):
            cz[j] += uc * row[j]
    for j in range(m):
        z = cz[j]
        cz[j] = math.cos(z)
        sz[j] = math.sin(z)


# The Givens sweep of a rank-1 update RᵀR ← β RᵀR + v vᵀ (Golub & Van Loan, Matrix
# Computations, §6.5, updating a Cholesky factor; G&M's rank-1 update of the factor of A):
# rows lo..hi-1 of R, ``v`` zero before lo and overwritten. Row k: ρ = √β R_kk,
# r = √(ρ² + v_k²), cs = ρ/r, sn = v_k/r; R_kk ← r and, along the row,
# (R_kj, v_j) ← (cs √β R_kj + sn v_j, cs v_j - sn √β R_kj). Every row is final once rotated,
# so the forward substitution Rᵀt = (right-hand side) of the *new* R, column-oriented
# (t_k ← t_k / R_kk, then t_j -= t_k R_kj along the row), rides along in the same pass over
# the row (``_rot_fwd1``, ``_rot_fwd2``: one and two right-hand sides, t holding the
# right-hand side before and the solution after). The inner loops run over contiguous row
# views (no index arithmetic, vectorised).


@njit(cache=True, inline="always")
def _rot(R, v, lo, sb):  # pragma: no cover - compiled
    """The rotation sweep of rows lo..D-1 alone."""
    D = R.shape[0]
    for k in range(lo, D):
        rho = sb * R[k, k]
        vk = v[k]
        r = math.sqrt(rho * rho + vk * vk)
        cs = rho / r
        sn = vk / r
        R[k, k] = r
        row = R[k, k + 1:]
        vv = v[k + 1:]
        for j in range(row.shape[0]):
            rkj = sb * row[j]
            vj = vv[j]
            row[j] = cs * rkj + sn * vj
            vv[j] = cs * vj - sn * rkj


@njit(cache=True, inline="always")
def _rot_fwd1(R, v, lo, hi, sb, t):  # pragma: no cover - compiled
    """The rotation sweep of rows lo..hi-1 and, with each new row, the forward substitution
    of ``t``."""
    for k in range(lo, hi):
        rho = sb * R[k, k]
        vk = v[k]
        r = math.sqrt(rho * rho + vk * vk)
        cs = rho / r
        sn = vk / r
        R[k, k] = r
        tk = t[k] / r
        t[k] = tk
        row = R[k, k + 1:]
        vv = v[k + 1:]
        tt = t[k + 1:]
        if sb == 1.0:
            for j in range(row.shape[0]):
                rkj = row[j]
                vj = vv[j]
                rn = cs * rkj + sn * vj
                row[j] = rn
                vv[j] = cs * vj - sn * rkj
                tt[j] -= tk * rn
        else:
            for j in range(row.shape[0]):
                rkj = sb * row[j]
                vj = vv[j]
                rn = cs * rkj + sn * vj
                row[j] = rn
                vv[j] = cs * vj - sn * rkj
                tt[j] -= tk * rn


@njit(cache=True, inline="always")
def _rot_fwd2(R, v, lo, t, h):  # pragma: no cover - compiled
    """The rotation sweep (β = 1) of rows lo..D-1 and the forward substitution of ``t`` and
    ``h`` (``h`` zero before lo) with each new row."""
    D = R.shape[0]
    for k in range(lo, D):
        rho = R[k, k]
        vk = v[k]
        r = math.sqrt(rho * rho + vk * vk)
        cs = rho / r
        sn = vk / r
        R[k, k] = r
        tk = t[k] / r
        t[k] = tk
        hk = h[k] / r
        h[k] = hk
        row = R[k, k + 1:]
        vv = v[k + 1:]
        tt = t[k + 1:]
        hh = h[k + 1:]
        for j in range(row.shape[0]):
            rkj = row[j]
            vj = vv[j]
            rn = cs * rkj + sn * vj
            row[j] = rn
            vv[j] = cs * vj - sn * rkj
            tt[j] -= tk * rn
            hh[j] -= hk * rn


@njit(cache=True, inline="always")
def _backward(R, t):  # pragma: no cover - compiled
    """R g = t in place (back substitution): g_i = (t_i - Σ_{j>i} R_ij g_j) / R_ii, one dot
    product along each row."""
    D = R.shape[0]
    for i in range(D - 1, -1, -1):
        t[i] = (t[i] - _dot(R[i, i + 1:], t[i + 1:])) / R[i, i]


@njit(cache=True, inline="always")
def _backward2(R, t, h):  # pragma: no cover - compiled
    """:func:`_backward` of two right-hand sides in one pass over R."""
    D = R.shape[0]
    for i in range(D - 1, -1, -1):
        row = R[i, i + 1:]
        t[i] = (t[i] - _dot(row, t[i + 1:])) / R[i, i]
        h[i] = (h[i] - _dot(row, h[i + 1:])) / R[i, i]


@njit(cache=True)
def all_finite(X):  # pragma: no cover - compiled
    """True iff every entry of the 2-D array ``X`` is finite."""
    for i in range(X.shape[0]):
        for j in range(X.shape[1]):
            if not math.isfinite(X[i, j]):
                return False
    return True


@njit(cache=True)
def update_stream(R, W, omT, code, pos, xm, xs, ym, ys, par, cnt, X, Y, Yp,
                  work):  # pragma: no cover - compiled
    """Learn the rows of ``X`` (t, n_in), ``Y`` (t, n_out) in order; ``Yp[s]`` receives the
    prediction of sample s *before* it is learnt (raw output units). Returns 0, or -1 (nothing
    learnt) if ``X`` or ``Y`` holds a NaN or inf.

    Per sample (G&M's I-SSGPR step), with φ its features and e = (y - ym)/ys - Wᵀφ the
    a-priori error:

    1. A ← βA + φφᵀ: the Givens sweep of R with v = φ (√β folded into the sweep);
    2. prior refresh, when c > 0 (β < 1): A ← A + c e_k e_kᵀ, k = cnt[C_REFRESH_K], then
       k ← (k + 1) mod D: another sweep, with v = √c e_k, starting at row k;
    3. W ← W + A⁻¹ [φ eᵀ - c e_k W_kᵀ] (W_k the old row k of W as (D, n_out)): A⁻¹φ and A⁻¹e_k
       by the forward substitution with the new R (riding along the sweeps) and the back
       substitution (:func:`_backward`, :func:`_backward2`).

    Step 3 keeps A W = b exactly (up to rounding) for b ← βb + φ yᵀ: A'W = βb + φφᵀW +
    c e_k W_kᵀ, so A'(W + A'⁻¹[φeᵀ - c e_k W_kᵀ]) = βb + φyᵀ; without a refresh it is G&M's
    weight update w ← w + A⁻¹φ (y - φᵀw). The caller keeps W = A⁻¹b from the
    start (A = λI, W = 0).
    """
    if not (all_finite(X) and all_finite(Y)):
        return -1
    n_u, m = omT.shape
    D = 2 * m
    n_out = W.shape[0]
    amp = par[P_AMP]
    sb = par[P_SQRT_BETA]
    c = par[P_REFRESH]
    sqc = math.sqrt(c)
    u = work[:n_u]
    cz = work[n_u:n_u + m]
    sz = work[n_u + m:n_u + 2 * m]
    phi = work[n_u + 2 * m:n_u + 2 * m + D]  # the features, then A⁻¹φ
    v = work[n_u + 2 * m + D:n_u + 2 * m + 2 * D]  # rotated vector
    h = work[n_u + 2 * m + 2 * D:n_u + 2 * m + 3 * D]  # refresh vector, then A⁻¹e_k
    e = work[n_u + 8 * m:n_u + 8 * m + n_out]
    wk = work[n_u + 8 * m + n_out:n_u + 8 * m + 2 * n_out]
    for s in range(X.shape[0]):
        _encode(X[s], code, pos, xm, xs, u)
        _features(u, omT, cz, sz)
        for j in range(m):
            phi[j] = amp * cz[j]
            phi[m + j] = amp * sz[j]
        for o in range(n_out):  # the a-priori prediction, as predict_batch computes it
            p = amp * (_dot(W[o, :m], cz) + _dot(W[o, m:], sz))
            Yp[s, o] = ym[o] + ys[o] * p
            e[o] = (Y[s, o] - ym[o]) / ys[o] - p
        v[:] = phi
        if c > 0.0:
            k = cnt[C_REFRESH_K]
            # rows before k are final after the data update: solve along; the others after
            # the refresh update, which starts at row k (h = e_k is zero before k)
            _rot_fwd1(R, v, 0, k, sb, phi)
            _rot(R, v, k, sb)
            v[:] = 0.0
            h[:] = 0.0
            v[k] = sqc
            h[k] = 1.0
            _rot_fwd2(R, v, k, phi, h)
            _backward2(R, phi, h)
            for o in range(n_out):
                wk[o] = W[o, k]
            for o in range(n_out):
                eo = e[o]
                co = c * wk[o]
                Wo = W[o]
                for j in range(D):
                    Wo[j] += phi[j] * eo - h[j] * co
            cnt[C_REFRESH_K] = (k + 1) % D
        else:
            _rot_fwd1(R, v, 0, D, sb, phi)
            _backward(R, phi)
            for o in range(n_out):
                eo = e[o]
                Wo = W[o]
                for j in range(D):
                    Wo[j] += phi[j] * eo
        cnt[C_N_RLS] += 1
    return 0


@njit(cache=True)
def predict_batch(W, omT, code, pos, xm, xs, ym, ys, par, X, mode, Yh, J,
                  work):  # pragma: no cover - compiled
    """Predictions ``Yh`` (t, n_out) of the rows of ``X`` and, if ``mode`` is 1, their
    Jacobians ``J`` (t, n_out, n_in) w.r.t. the raw inputs. Returns False (outputs undefined)
    if ``X`` holds a NaN or inf.

    y = ym + ys ⊙ Wᵀφ(u(x)) (the predictive mean of G&M's SSGPR). Jacobian by the chain rule
    through the features and the encoding: ∂φ/∂u = σ_f/√m [-sin(z) ⊙ Ω, cos(z) ⊙ Ω], so with
    g_o = σ_f/√m (cos(z) ⊙ W_o,sin - sin(z) ⊙ W_o,cos) (m,) and H = gᵀΩ (n_out, n_u):
    ∂y_o/∂x_i = ys_o H_o,pos/xs_i for a linear input, ys_o (H_o,pos cos x_i - H_o,pos+1 sin x_i)
    for an angle (d sin x/dx = cos x, d cos x/dx = -sin x).
    """
    if not all_finite(X):
        return False
    n_u, m = omT.shape
    n_out = W.shape[0]
    n_in = X.shape[1]
    amp = par[P_AMP]
    u = work[:n_u]
    cz = work[n_u:n_u + m]
    sz = work[n_u + m:n_u + 2 * m]
    g = work[n_u + 2 * m:n_u + 3 * m]
    for s in range(X.shape[0]):
        x = X[s]
        _encode(x, code, pos, xm, xs, u)
        _features(u, omT, cz, sz)
        for o in range(n_out):
            p = amp * (_dot(W[o, :m], cz) + _dot(W[o, m:], sz))
            Yh[s, o] = ym[o] + ys[o] * p
        if mode == 1:
            for o in range(n_out):
                Wc = W[o, :m]
                Ws = W[o, m:]
                for j in range(m):
                    g[j] = amp * (cz[j] * Ws[j] - sz[j] * Wc[j])
                for i in range(n_in):
                    p = pos[i]
                    if code[i] == ANGLE:
                        hs = _dot(omT[p], g)
                        hc = _dot(omT[p + 1], g)
                        J[s, o, i] = ys[o] * (hs * math.cos(x[i]) - hc * math.sin(x[i]))
                    else:
                        J[s, o, i] = ys[o] * _dot(omT[p], g) / xs[i]
    return True


@njit(cache=True)
def features_batch(omT, code, pos, xm, xs, par, X, Phi, work):  # pragma: no cover - compiled
    """Φ (t, D): the features φ(u(x)) of the rows of ``X``, as the update computes them."""
    n_u, m = omT.shape
    amp = par[P_AMP]
    u = work[:n_u]
    cz = work[n_u:n_u + m]
    sz = work[n_u + m:n_u + 2 * m]
    for s in range(X.shape[0]):
        _encode(X[s], code, pos, xm, xs, u)
        _features(u, omT, cz, sz)
        for j in range(m):
            Phi[s, j] = amp * cz[j]
            Phi[s, m + j] = amp * sz[j]
