"""Compiled (numba) kernels of LWPR: the incremental update and the predictions.

Each function names the SPEC.md section it implements ("SPEC §Update 1.b" = step 1.b of the
section "Update" of ``shared/reference/lwpr/SPEC.md``) and the thesis equation (Salaün 2010,
§2.1.4). State layout (records ``G`` and ``F`` of each RF, scan table ``S``):
:mod:`redlearn.learners.lwpr_layout`.

Everything is in normalised units (``xn = x / norm_in``, ``yn = y / norm_out``) except the
inputs and outputs of the entry points. There is no Python-level loop over receptive fields:
RF loops are compiled, and a whole stream (or a whole prediction batch) is one call.

How the time is spent, and why the code looks the way it does:

* Every update and prediction starts with the distances ``q`` of *all* RFs. They are computed
  from the scan table ``S`` (one row per coordinate, RFs along the row), RF index innermost, so
  the loop is vectorised (SIMD over RFs) and reads a few kB; each ``q`` is still accumulated
  in the same order as a scalar loop would, so the numbers are unchanged.
* RF records are addressed as rows of 2-D views (``G2[r, o.g_c + i]``, row ``r = d * cap + k``)
  and all helpers are inlined (``inline="always"``): taking a view of a record or passing an
  array to a non-inlined helper inside an RF loop costs numba reference counting (atomic
  operations) that used to dominate the update.
* No ``fastmath``: the kernels reproduce the reference's rounding, and the add/prune decisions
  depend on it.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from redlearn.learners.lwpr_layout import (
    C_N_PRUNED,
    C_N_RFS,
    KERNEL_GAUSSIAN,
    P_ADD_THRESHOLD,
    P_DIAG_D,
    P_DIAG_ONLY,
    P_FINAL_LAMBDA,
    P_INIT_LAMBDA,
    P_INIT_S2,
    P_KERNEL,
    P_META,
    P_META_RATE,
    P_NORM_IN,
    P_PENALTY,
    P_Q_SKIP,
    P_TAU_LAMBDA,
    P_UPDATE_D,
    P_W_GEN,
    P_W_PRUNE,
    layout_nb,
)

W_UPDATE_MIN = 0.001
"""An RF takes part in an update only if its activation exceeds this (SPEC §Update 1)."""

Q_NEGLIGIBLE = 100.0
"""In a prediction, RFs with ``q > q_min + Q_NEGLIGIBLE`` (activation below e^-50 ≈ 2e-22 of
the most active trustworthy RF) are skipped: their share of the weighted sums is far below
double-precision rounding, so the result is the reference's (all RFs with w > 0) to ~1e-16."""

UPDATE_OK = 0
UPDATE_NOT_FINITE = 1
UPDATE_FULL = 2
"""Status codes of :func:`update_one`."""


# rows of the vector scratch ``ws`` (shape (N_WS, n_in)) of an RF update
_XMZ = 0  # xn - mean_x
_S_OLD = 1  # projections with the old U, P
_S_NEW = 2  # projections with the new U, P (RF->s of the reference)
_E_CV = 3  # leave-one-out residuals per PLS step
_YT = 4  # regression targets per PLS step
_PS = 5  # s_i / SSs2_i
_PSE = 6  # e * Ps_i
_OK = 7  # derivative-ok flags
_Z = 8  # running input residual
_DX = 9  # xn - c
N_WS = 10
# matrices of the matrix scratch ``wm`` (shape (N_WM, n_in, n_in))
_XRES = 0  # row j: input residual z_j with the old projections
_DJDM = 1
_DDJDMDM = 2
N_WM = 3


@njit(cache=True, inline="always")
def _weight(q: float, kernel: int) -> tuple[float, float, float]:
    """Activation w, dw/dq and d²w/dq² (thesis Eq. 2.6; SPEC §Kernel)."""
    if kernel == KERNEL_GAUSSIAN:
        w = np.exp(-0.5 * q)
        return w, -0.5 * w, 0.25 * w
    v = 1.0 - 0.25 * q
    if v < 0.0:
        return 0.0, 0.0, 0.0
    return v * v, -0.5 * v, 0.125


@njit(cache=True, inline="always")
def _distances(S, d: int, nrf: int, o, n: int, diag_d: bool, xn, qs, tmp) -> None:
    """``qs[k] = (xn - c_k)^T D_k (xn - c_k)`` for the first ``nrf`` RFs of output ``d``.

    RF index innermost (vectorised); per RF the sum runs over the coordinates in the same order
    as the scalar ``q = 0; for i: q += ...``. ``tmp`` (n + 1, capacity) is scratch for a full D.
    """
    for k in range(nrf):
        qs[k] = 0.0
    if diag_d:
        for i in range(n):
            xi = xn[i]
            c = S[d, o.s_c + i]
            dii = S[d, o.s_D + i * (n + 1)]
            for k in range(nrf):
                u = xi - c[k]
                qs[k] += u * (dii[k] * u)
    else:
        for j in range(n):
            xj = xn[j]
            c = S[d, o.s_c + j]
            uj = tmp[j]
            for k in range(nrf):
                uj[k] = xj - c[k]
        a = tmp[n]
        for i in range(n):
            for k in range(nrf):
                a[k] = 0.0
            for j in range(n):
                dij = S[d, o.s_D + i * n + j]
                uj = tmp[j]
                for k in range(nrf):
                    a[k] += dij[k] * uj[k]
            ui = tmp[i]
            for k in range(nrf):
                qs[k] += ui[k] * a[k]


@njit(cache=True, inline="always")
def _new_rf(G2, F2, S, d: int, k: int, r: int, tr: int, o, n: int, xn, y: float, par) -> None:
    """New RF ``k`` of output ``d`` (record row ``r``) at c = xn (SPEC §Update 2), copying D, M,
    alpha, beta0 and n_reg from the template RF in row ``tr``, or (``tr`` = -1) from the initial
    values init_D, init_M, init_alpha stored at the end of ``par``."""
    n2 = n * n
    for i in range(o.g_size):
        G2[r, i] = 0.0
    for i in range(o.size):
        F2[r, i] = 0.0
    if tr >= 0:
        for i in range(n2):
            G2[r, o.g_D + i] = G2[tr, o.g_D + i]
            F2[r, o.M + i] = F2[tr, o.M + i]
            F2[r, o.alpha + i] = F2[tr, o.alpha + i]
        G2[r, o.g_beta0] = G2[tr, o.g_beta0]
        R = int(F2[tr, o.n_reg])
    else:
        ib = par.shape[0] - 3 * n2
        for i in range(n2):
            G2[r, o.g_D + i] = par[ib + i]
            F2[r, o.M + i] = par[ib + n2 + i]
            F2[r, o.alpha + i] = par[ib + 2 * n2 + i]
        G2[r, o.g_beta0] = y
        R = 2 if n > 1 else 1
    F2[r, o.n_reg] = R
    for i in range(n):
        G2[r, o.g_c + i] = xn[i]
    for j in range(R):
        F2[r, o.U + j * n + j] = 1.0
        F2[r, o.P + j * n + j] = 1.0
        F2[r, o.SSs2 + j] = par[P_INIT_S2]
        F2[r, o.sum_w + j] = 1e-10
        F2[r, o.n_data + j] = 1e-10
        F2[r, o.lam + j] = par[P_INIT_LAMBDA]
    for i in range(n2):
        F2[r, o.b + i] = np.log(F2[r, o.alpha + i] + 1e-10)
    # scan table: centre, D, not trustworthy
    for i in range(n):
        S[d, o.s_c + i, k] = xn[i]
    for i in range(n2):
        S[d, o.s_D + i, k] = G2[r, o.g_D + i]
    S[d, o.s_trust, k] = 0.0


@njit(cache=True, inline="always")
def _update_rf(G, F, S, d: int, k: int, o, n: int, xn, y: float, w: float,
               dwdq: float, ddwdqdq: float, par, ws, wm) -> tuple[float, bool]:
    """Update one RF with activation ``w > W_UPDATE_MIN`` (SPEC §Update 1.a-1.f); records at
    row ``r`` of ``G2`` and ``F2``. Returns the RF's post-update prediction if it is
    trustworthy (SPEC §Update 1.c), and whether it is."""
    two_n = 2.0 * n
    tau = par[P_TAU_LAMBDA]
    lam_f = par[P_FINAL_LAMBDA] * (1.0 - tau)

    # ---- SPEC §Update 1.a-b: means and incremental PLS (thesis Eq. 2.7) ----
    # 1.a running weighted means (lwpr_aux_update_means); swl uses the old sum_w[0].
    swl = F[d, k, o.sum_w] * F[d, k, o.lam]
    swl_w = swl + w
    for i in range(n):
        mx = (swl * G[d, k, o.g_mean_x + i] + w * xn[i]) / swl_w
        G[d, k, o.g_mean_x + i] = mx
        u = xn[i] - mx
        ws[_XMZ, i] = u
        F[d, k, o.var_x + i] = (swl * F[d, k, o.var_x + i] + w * u * u) / swl_w
    beta0 = (swl * G[d, k, o.g_beta0] + w * y) / swl_w
    G[d, k, o.g_beta0] = beta0
    ymz = y - beta0

    R = int(F[d, k, o.n_reg])
    # old projections: z_0 = x, s_j = u_j^T z_j, z_{j+1} = z_j - p_j s_j
    for i in range(n):
        wm[_XRES, 0, i] = ws[_XMZ, i]
    for j in range(R):
        sj = 0.0
        for i in range(n):
            sj += F[d, k, o.U + j * n + i] * wm[_XRES, j, i]
        ws[_S_OLD, j] = sj
        if j + 1 < R:
            for i in range(n):
                wm[_XRES, j + 1, i] = wm[_XRES, j, i] - F[d, k, o.P + j * n + i] * sj
    # leave-one-out residuals with the old β
    yres = 0.0
    for j in range(R):
        yres += F[d, k, o.beta + j] * ws[_S_OLD, j]
        ws[_E_CV, j] = ymz - yres
    for j in range(R):
        F[d, k, o.sum_w + j] = F[d, k, o.sum_w + j] * F[d, k, o.lam + j] + w
    ws[_YT, 0] = ymz
    for j in range(1, R):
        ws[_YT, j] = ws[_E_CV, j - 1]

    for j in range(R):
        lam = F[d, k, o.lam + j]
        lam_slow = 0.9 + 0.1 * lam
        t = ws[_YT, j]
        sj = ws[_S_OLD, j]
        base = o.SXresYres + j * n
        nrm = 0.0
        for i in range(n):
            v = lam_slow * F[d, k, base + i] + w * t * wm[_XRES, j, i]
            F[d, k, base + i] = v
            nrm += v * v
        if nrm > 1e-24:
            inv = 1.0 / np.sqrt(nrm)
            for i in range(n):
                F[d, k, o.U + j * n + i] = F[d, k, base + i] * inv
        ss2 = lam * F[d, k, o.SSs2 + j] + w * sj * sj
        F[d, k, o.SSs2 + j] = ss2
        F[d, k, o.SSYres + j] = lam * F[d, k, o.SSYres + j] + w * t * sj
        base = o.SSXres + j * n
        for i in range(n):
            v = lam * F[d, k, base + i] + w * sj * wm[_XRES, j, i]
            F[d, k, base + i] = v
            F[d, k, o.P + j * n + i] = v / ss2
        F[d, k, o.beta + j] = F[d, k, o.SSYres + j] / ss2

    ssp = F[d, k, o.lam + R - 1] * F[d, k, o.SSp]
    for j in range(R):
        wsj = w * ws[_S_OLD, j]
        ssp += wsj * wsj / F[d, k, o.SSs2 + j]
    F[d, k, o.SSp] = ssp

    # new projections with the new U, P (RF->s of the reference)
    for i in range(n):
        ws[_Z, i] = ws[_XMZ, i]
    for j in range(R):
        sj = 0.0
        for i in range(n):
            sj += F[d, k, o.U + j * n + i] * ws[_Z, i]
        ws[_S_NEW, j] = sj
        for i in range(n):
            ws[_Z, i] -= F[d, k, o.P + j * n + i] * sj

    if F[d, k, o.n_data + R - 1] > two_n:
        r_eff = R
        e_cv_r = ws[_E_CV, R - 1]
    else:
        r_eff = R - 1
        # R == 1 (only when n_in == 1) reads e_cv[-1] out of bounds in the reference; the
        # natural value, the residual before any projection, is used here.
        e_cv_r = ws[_E_CV, R - 2] if R >= 2 else ymz
    yp = 0.0
    for j in range(r_eff):
        yp += F[d, k, o.beta + j] * ws[_S_NEW, j]
    e = ymz - yp
    if F[d, k, o.n_data] * (1.0 - F[d, k, o.lam]) > 0.1:
        F[d, k, o.sum_e2] = F[d, k, o.lam + R - 1] * F[d, k, o.sum_e2] + w * e * e
        for j in range(R):
            ecv = ws[_E_CV, j]
            F[d, k, o.sum_e_cv2 + j] = F[d, k, o.lam + j] * F[d, k, o.sum_e_cv2 + j] + w * ecv * ecv
    if F[d, k, o.n_data] > two_n:
        G[d, k, o.g_trust] = 1.0
        S[d, o.s_trust, k] = 1.0
    # ---- 1.c: the prediction returned by update ----
    trusted = G[d, k, o.g_trust] != 0.0
    yk = yp + beta0

    # ---- 1.d: distance metric (thesis Eq. 2.9-2.10; SPEC §Distance metric) ----
    if par[P_UPDATE_D] != 0.0:
        e_cv = e_cv_r
        diag_only = par[P_DIAG_ONLY] != 0.0
        meta = par[P_META] != 0.0
        penalty = par[P_PENALTY] / n
        lam0 = F[d, k, o.lam]
        for i in range(R):
            ws[_OK, i] = 1.0 if F[d, k, o.n_data + i] * (1.0 - lam0) > 0.1 else 0.0
        if ws[_OK, 0] != 0.0:
            h = 0.0
            for i in range(R):
                if ws[_OK, i] != 0.0:
                    h += ws[_S_NEW, i] * ws[_S_NEW, i] / F[d, k, o.SSs2 + i]
            h *= w
            W = F[d, k, o.sum_w]
            if R == 1 or F[d, k, o.n_data + R - 1] > 2.0 * n:
                E = F[d, k, o.sum_e_cv2 + R - 1]
            else:
                E = F[d, k, o.sum_e_cv2 + R - 2]
            tm = F[d, k, o.sum_e2] / (E + 1e-10)  # transient multiplier
            tm = tm * tm
            tm = tm * tm
            if tm > 1.0:
                tm = 1.0
            for i in range(R):
                if ws[_OK, i] != 0.0:
                    ps = ws[_S_NEW, i] / F[d, k, o.SSs2 + i]
                    ws[_PS, i] = ps
                    ws[_PSE, i] = e * ps
                else:
                    ws[_PS, i] = 0.0
                    ws[_PSE, i] = 0.0
            e_cv2 = e_cv * e_cv
            dJ1dw = -E / W + e_cv2
            for i in range(R):
                ps = ws[_PS, i]
                dJ1dw -= (2.0 * ws[_PSE, i] * F[d, k, o.H + i]
                          + 2.0 * ps * ps * F[d, k, o.r + i])
            dJ1dw /= W
            wW = w / W

            ddJ1dwdw = 0.0
            if meta:
                sum_spse = 0.0
                for jj in range(R):
                    sum_spse += ws[_S_NEW, jj] * ws[_PSE, jj]
                aux = 0.0
                for i in range(R):
                    aux += (ws[_PSE, i] / W + ws[_PS, i] * sum_spse) * F[d, k, o.H + i]
                ddJ1dwdw = (2.0 * (e * e * h / w - e_cv2 / W) + E / (W * W) + 4.0 * aux) / W

            for i in range(n):
                ws[_DX, i] = xn[i] - G[d, k, o.g_c + i]
            oM = o.M
            oD = o.g_D
            if diag_only:
                for m in range(n):
                    ii = m * (n + 1)
                    dxm = ws[_DX, m]
                    Mnn = F[d, k, oM + ii]
                    dq = 2.0 * Mnn * dxm * dxm
                    dw = dq * dwdq
                    dJ2 = 4.0 * penalty * Mnn * G[d, k, oD + ii]
                    wm[_DJDM, m, m] = wW * dJ2 + dJ1dw * dw
                    if meta:
                        ddw = ddwdqdq * dq * dq + 2.0 * dwdq * dxm * dxm
                        ddJ2 = 2.0 * penalty * (2.0 * G[d, k, oD + ii] + 4.0 * Mnn * Mnn)
                        wm[_DDJDMDM, m, m] = wW * ddJ2 + dJ1dw * ddw + ddJ1dwdw * dw * dw
            else:
                for nn in range(n):
                    mdx = 0.0
                    for i in range(nn, n):
                        mdx += F[d, k, oM + nn * n + i] * ws[_DX, i]
                    for m in range(nn, n):
                        dxm = ws[_DX, m]
                        dq = 2.0 * dxm * mdx
                        dw = dq * dwdq
                        sdm = 0.0
                        for i in range(nn, n):
                            sdm += G[d, k, oD + i * n + m] * F[d, k, oM + nn * n + i]
                        wm[_DJDM, nn, m] = wW * 4.0 * penalty * sdm + dJ1dw * dw
                        if meta:
                            ddw = ddwdqdq * dq * dq + 2.0 * dwdq * dxm * dxm
                            sm2 = 0.0
                            for i in range(nn, n):
                                mi = F[d, k, oM + nn * n + i]
                                sm2 += mi * mi * (2.0 if i == m else 1.0)
                            ddJ2 = 4.0 * penalty * (G[d, k, oD + m * n + m] + sm2)
                            wm[_DDJDMDM, nn, m] = (wW * ddJ2 + dJ1dw * ddw
                                                        + ddJ1dwdw * dw * dw)

            if meta:
                meta_rate = par[P_META_RATE]
                for nn in range(n):
                    m1 = nn + 1 if diag_only else n
                    for m in range(nn, m1):
                        el = nn * n + m
                        djdm = wm[_DJDM, nn, m]
                        aux = meta_rate * tm * djdm * F[d, k, o.h + el]
                        if aux > 0.1:
                            aux = 0.1
                        elif aux < -0.1:
                            aux = -0.1
                        b = F[d, k, o.b + el] - aux
                        if b > 10.0:
                            b = 10.0
                        elif b < -10.0:
                            b = -10.0
                        F[d, k, o.b + el] = b
                        a = np.exp(b)
                        F[d, k, o.alpha + el] = a
                        f = 1.0 - a * tm * wm[_DDJDMDM, nn, m]
                        if f < 0.0:
                            f = 0.0
                        F[d, k, o.h + el] = F[d, k, o.h + el] * f - a * tm * djdm

            # signed element-wise step limit: a step shrinking M by more than
            # 10 % of max|M| is not taken and halves that element's α
            maxM = 0.0
            for nn in range(n):
                for m in range(nn, n):
                    v = abs(F[d, k, oM + nn * n + m])
                    if v > maxM:
                        maxM = v
            lim = 0.1 * maxM
            for nn in range(n):
                m1 = nn + 1 if diag_only else n
                for m in range(nn, m1):
                    el = nn * n + m
                    dM = F[d, k, o.alpha + el] * tm * wm[_DJDM, nn, m]
                    if dM > lim:
                        F[d, k, o.alpha + el] *= 0.5
                    else:
                        F[d, k, oM + el] -= dM
            # D = M^T M (M upper triangular), also into the scan table
            if diag_only and par[P_DIAG_D] != 0.0:
                for i in range(n):
                    v = F[d, k, oM + i * (n + 1)]
                    v = 0.0 + v * v
                    G[d, k, oD + i * (n + 1)] = v
                    S[d, o.s_D + i * (n + 1), k] = v
            else:
                for i in range(n):
                    for j in range(i, n):
                        v = 0.0
                        for kk in range(i + 1):
                            v += F[d, k, oM + kk * n + i] * F[d, k, oM + kk * n + j]
                        G[d, k, oD + i * n + j] = v
                        G[d, k, oD + j * n + i] = v
                        S[d, o.s_D + i * n + j, k] = v
                        S[d, o.s_D + j * n + i, k] = v

            ih = 1.0 / (1.0 - h)
            for i in range(R):
                if ws[_OK, i] != 0.0:
                    lam = F[d, k, o.lam + i]
                    si = ws[_S_NEW, i]
                    F[d, k, o.H + i] = lam * F[d, k, o.H + i] + w * ih * si * e_cv * tm
                    F[d, k, o.r + i] = (lam * F[d, k, o.r + i]
                                        + w * w * e_cv2 * ih * si * si * tm)
    # ---- 1.e: add a PLS projection when it reduces the cross-validated error ----
    if 2 <= R < n:
        mse_r = F[d, k, o.sum_e_cv2 + R - 1] / F[d, k, o.sum_w + R - 1] + 1e-10
        mse_r1 = F[d, k, o.sum_e_cv2 + R - 2] / F[d, k, o.sum_w + R - 2] + 1e-10
        nd = F[d, k, o.n_data + R - 1]
        if (mse_r < par[P_ADD_THRESHOLD] * mse_r1 and nd > 0.99 * F[d, k, o.n_data]
                and nd * (1.0 - F[d, k, o.lam + R - 1]) > 0.5):
            for i in range(n):
                F[d, k, o.U + R * n + i] = 0.0
                F[d, k, o.P + R * n + i] = 0.0
                F[d, k, o.SXresYres + R * n + i] = 0.0
                F[d, k, o.SSXres + R * n + i] = 0.0
            F[d, k, o.U + R * n + R] = 1.0
            F[d, k, o.P + R * n + R] = 1.0
            F[d, k, o.SSs2 + R] = par[P_INIT_S2]
            F[d, k, o.sum_w + R] = 1e-10
            F[d, k, o.lam + R] = par[P_INIT_LAMBDA]
            F[d, k, o.n_data + R] = 0.0
            F[d, k, o.beta + R] = 0.0
            F[d, k, o.SSYres + R] = 0.0
            F[d, k, o.sum_e_cv2 + R] = 0.0
            F[d, k, o.H + R] = 0.0
            F[d, k, o.r + R] = 0.0
            F[d, k, o.SSp] = 0.0
            R += 1
            F[d, k, o.n_reg] = R
    # ---- 1.f: sample counts and forgetting factors ----
    for j in range(R):
        lam = F[d, k, o.lam + j]
        F[d, k, o.n_data + j] = F[d, k, o.n_data + j] * lam + 1.0
        F[d, k, o.lam + j] = tau * lam + lam_f
    # ---- cached slope of the local model (SPEC §Jacobian) ----
    if F[d, k, o.n_data + R - 1] <= two_n:
        R -= 1
    for i in range(n):
        G[d, k, o.g_slope + i] = 0.0
    for j in range(R - 1, -1, -1):
        pa = 0.0
        for i in range(n):
            pa += F[d, k, o.P + j * n + i] * G[d, k, o.g_slope + i]
        c = F[d, k, o.beta + j] - pa
        for i in range(n):
            G[d, k, o.g_slope + i] += F[d, k, o.U + j * n + i] * c
    return yk, trusted


@njit(cache=True)
def _update_sample(G, F, S, cnt, par, stats, x, y, yp, qs, act, tmp, ws, wm) -> None:
    """One raw-unit sample ``x``, ``y`` into every output's sub-model (SPEC §Update 0-2);
    ``yp`` receives the raw-unit predictions the reference's ``update`` returns (SPEC §Update
    1.c). The caller has checked that ``x``, ``y`` are finite and that every output has room
    for one more RF. ``qs``, ``act``, ``tmp``, ``ws``, ``wm`` are scratch (see the entry points)."""
    n_out = G.shape[0]
    cap = G.shape[1]
    n = x.shape[0]
    o = layout_nb(n)
    G2 = G.reshape(n_out * cap, G.shape[2])
    F2 = F.reshape(n_out * cap, F.shape[2])
    kernel = int(par[P_KERNEL])
    diag_d = par[P_DIAG_D] != 0.0
    q_skip = par[P_Q_SKIP]
    w_gen = par[P_W_GEN]
    # SPEC §Update 0 (lwpr_aux_update_model_stats): running mean/variance of the raw inputs
    nd = stats[0]
    for i in range(n):
        stats[1 + i] = (stats[1 + i] * nd + x[i]) / (nd + 1.0)
    for i in range(n):
        a = x[i] - stats[1 + i]
        stats[1 + n + i] = (stats[1 + n + i] * nd + a * a) / (nd + 1.0)
    stats[0] = nd + 1.0
    xn = np.empty(n)
    for i in range(n):
        xn[i] = x[i] / par[P_NORM_IN + i]
    for d in range(n_out):
        no = par[P_NORM_IN + n + d]
        yd = y[d] / no
        nrf = cnt[d, C_N_RFS]
        # SPEC §Update 1: activations of all RFs, then the update of those with w > 0.001.
        # Computing every q first is exact: an RF's update changes only that RF.
        _distances(S, d, nrf, o, n, diag_d, xn, qs, tmp)
        # RFs with q > q_skip (w below half of every threshold that an activation is compared
        # with during an update) can neither be updated nor change an add/prune decision;
        # they are filtered out without branches ("not >" keeps a NaN, as the scalar test did).
        nc = 0
        for k in range(nrf):
            act[nc] = k
            nc += not qs[k] > q_skip
        w_max = 0.0
        w_sec = 0.0
        i_max = -1
        i_sec = -1
        yp_sum = 0.0
        sw = 0.0
        for a in range(nc):
            k = act[a]
            w, dwdq, ddwdqdq = _weight(qs[k], kernel)
            if w > w_sec:
                if w > w_max:
                    w_sec = w_max
                    i_sec = i_max
                    w_max = w
                    i_max = k
                else:
                    w_sec = w
                    i_sec = k
            if w > W_UPDATE_MIN:
                yk, trusted = _update_rf(G, F, S, d, k, o, n, xn, yd, w, dwdq,
                                         ddwdqdq, par, ws, wm)
                if trusted:
                    yp_sum += w * yk
                    sw += w
        # SPEC §Update 2: add an RF where none is active enough, else prune an overlap
        if w_max <= w_gen:
            tr = -1
            if w_max > 0.1 * w_gen and G[d, i_max, o.g_trust] != 0.0:
                tr = d * cap + i_max
            _new_rf(G2, F2, S, d, nrf, d * cap + nrf, tr, o, n, xn, yd, par)
            cnt[d, C_N_RFS] = nrf + 1
        elif w_sec > par[P_W_PRUNE]:
            tr_max = 0.0
            tr_sec = 0.0
            for i in range(n):
                tr_max += G[d, i_max, o.g_D + i * (n + 1)]
                tr_sec += G[d, i_sec, o.g_D + i * (n + 1)]
            k_del = i_max if tr_max < tr_sec else i_sec
            last = nrf - 1
            if k_del != last:
                G[d, k_del, :] = G[d, last, :]
                F[d, k_del, :] = F[d, last, :]
                S[d, :, k_del] = S[d, :, last]
            cnt[d, C_N_RFS] = last
            cnt[d, C_N_PRUNED] += 1
        yp[d] = no * (yp_sum / sw if sw > 0.0 else 0.0)


@njit(cache=True, inline="always")
def _scratch(G, n: int):
    """Scratch arrays of an update: qs, act (capacity), tmp (n + 2, capacity), ws, wm."""
    cap = G.shape[1]
    return (np.empty(cap), np.empty(cap, dtype=np.int64), np.empty((n + 2, max(cap, n))),
            np.zeros((N_WS, n)), np.zeros((N_WM, n, n)))


@njit(cache=True)
def update_stream(G, F, S, cnt, par, stats, X, Y, Yp, start: int) -> int:
    """Feed samples ``X[start:], Y[start:]`` (raw units) in order; return where it stopped.

    Stops early (returning the index of the first sample not yet learnt) when an output's RF
    arrays are full, so that the caller can double the capacity and call again. ``Yp``
    receives the raw-unit prediction returned by each update (SPEC §Update 1.c).
    """
    cap = G.shape[1]
    T = X.shape[0]
    qs, act, tmp, ws, wm = _scratch(G, X.shape[1])
    for t in range(start, T):
        for d in range(G.shape[0]):
            if cnt[d, C_N_RFS] >= cap:
                return t
        _update_sample(G, F, S, cnt, par, stats, X[t], Y[t], Yp[t], qs, act, tmp, ws, wm)
    return T


@njit(cache=True)
def update_one(G, F, S, cnt, par, stats, x, y, yp) -> int:
    """One sample (the single-call path of ``LWPR.update``): checks that ``x``, ``y`` are
    finite and that there is room for a new RF, then learns it. Returns :data:`UPDATE_OK`, or
    :data:`UPDATE_NOT_FINITE` / :data:`UPDATE_FULL` with the model unchanged."""
    if not (all_finite(x) and all_finite(y)):
        return UPDATE_NOT_FINITE
    cap = G.shape[1]
    for d in range(G.shape[0]):
        if cnt[d, C_N_RFS] >= cap:
            return UPDATE_FULL
    qs, act, tmp, ws, wm = _scratch(G, x.shape[0])
    _update_sample(G, F, S, cnt, par, stats, x, y, yp, qs, act, tmp, ws, wm)
    return UPDATE_OK


@njit(cache=True)
def all_finite(A) -> bool:
    """True if no NaN/inf in ``A`` (validation without a temporary array)."""
    for v in A.ravel():
        if not np.isfinite(v):
            return False
    return True


@njit(cache=True)
def _predict_sample(G, F, S, cnt, par, x, cutoff: float, q_cut: float, mode: int, y, J, C,
                    xn, sdw, sj, qs, cand, tmp) -> None:
    """Prediction of one raw-unit sample ``x`` into ``y`` (n_out,) and, by ``mode``, ``J``
    (n_out, n_in) or ``C`` (n_out,) (see :func:`predict_batch`); the others are scratch."""
    n_out = G.shape[0]
    cap = G.shape[1]
    n = x.shape[0]
    o = layout_nb(n)
    G2 = G.reshape(n_out * cap, G.shape[2])
    kernel = int(par[P_KERNEL])
    diag_d = par[P_DIAG_D] != 0.0
    two_n = 2.0 * n
    for i in range(n):
        xn[i] = x[i] / par[P_NORM_IN + i]
    for d in range(n_out):
        nrf = cnt[d, C_N_RFS]
        _distances(S, d, nrf, o, n, diag_d, xn, qs, tmp)
        # trustworthy RFs with q <= q_cut, in order, and the smallest q among them
        trust = S[d, o.s_trust]
        q_min = np.inf
        nc = 0
        for k in range(nrf):
            q = qs[k]
            cand[nc] = k
            ok = trust[k] != 0.0 and not q > q_cut
            nc += ok
            if ok and q < q_min:
                q_min = q
        q_lim = q_cut
        if kernel == KERNEL_GAUSSIAN and q_min + Q_NEGLIGIBLE < q_lim:
            q_lim = q_min + Q_NEGLIGIBLE
        sw = 0.0
        swy = 0.0
        swyy = 0.0
        sconf = 0.0
        for i in range(n):
            sdw[i] = 0.0
            sj[i] = 0.0
        for a in range(nc):
            k = cand[a]
            q = qs[k]
            if q > q_lim:
                continue
            w, dwdq, _ = _weight(q, kernel)
            if not w > cutoff:
                continue
            r = d * cap + k
            yk = G2[r, o.g_beta0]
            for i in range(n):
                yk += G2[r, o.g_slope + i] * (xn[i] - G2[r, o.g_mean_x + i])
            if mode == 1:
                # dw/dx = 2 dw/dq D (xn - c)
                for i in range(n):
                    if diag_d:
                        a_i = G2[r, o.g_D + i * (n + 1)] * (xn[i] - G2[r, o.g_c + i])
                    else:
                        a_i = 0.0
                        for j in range(n):
                            a_i += G2[r, o.g_D + i * n + j] * (xn[j] - G2[r, o.g_c + j])
                    gw = 2.0 * dwdq * a_i
                    sdw[i] += gw
                    sj[i] += yk * gw + w * G2[r, o.g_slope + i]
            elif mode == 2:
                R = int(F[d, k, o.n_reg])
                if F[d, k, o.n_data + R - 1] <= two_n:
                    R -= 1
                z = tmp[0]
                for i in range(n):
                    z[i] = xn[i] - G2[r, o.g_mean_x + i]
                hs = 0.0
                for j in range(R):
                    v = 0.0
                    for i in range(n):
                        v += F[d, k, o.U + j * n + i] * z[i]
                    hs += v * v / F[d, k, o.SSs2 + j]
                    for i in range(n):
                        z[i] -= F[d, k, o.P + j * n + i] * v
                r1 = max(R, 1) - 1
                sigma2 = (F[d, k, o.sum_e_cv2 + r1] / (F[d, k, o.sum_w + r1] - F[d, k, o.SSp])
                          * (1.0 + w * hs))
                sconf += w * sigma2
                swyy += w * yk * yk
            sw += w
            swy += w * yk
        no = par[P_NORM_IN + n + d]
        if sw > 0.0:
            yv = swy / sw
            y[d] = yv * no
            if mode == 1:
                for i in range(n):
                    J[d, i] = (sj[i] - yv * sdw[i]) / sw * no / par[P_NORM_IN + i]
            elif mode == 2:
                C[d] = np.sqrt(abs(sconf + swyy - swy * yv)) / sw * no
        else:
            y[d] = 0.0
            if mode == 1:
                for i in range(n):
                    J[d, i] = 0.0
            elif mode == 2:
                C[d] = 1e20 * no


@njit(cache=True, inline="always")
def _predict_scratch(G, n: int):
    """Scratch of a prediction: xn, sdw, sj (n), qs, cand (capacity), tmp (n + 1, capacity)."""
    cap = G.shape[1]
    return (np.empty(n), np.empty(n), np.empty(n), np.empty(cap), np.empty(cap, dtype=np.int64),
            np.empty((n + 1, max(cap, n))))


@njit(cache=True)
def predict_batch(G, F, S, cnt, par, X, cutoff: float, q_cut: float, mode: int):
    """Predictions of a batch ``X`` (t, n_in), raw units (SPEC §Prediction, §Jacobian).

    ``mode`` 0: prediction only (thesis Eq. 2.8); 1: also the Jacobian (Eq. 2.13); 2: also
    the confidence. Trustworthy RFs with ``w > cutoff`` contribute; ``q_cut`` is a distance
    beyond which ``w <= cutoff`` for sure; see also :data:`Q_NEGLIGIBLE`. Local models use the
    cached slope: ŷ_k = β0 + slope·(xn - mean_x). Returns ``(ok, Y, J, conf)``; unused outputs
    have a zero-length leading dimension; ``ok`` is False (and nothing computed) if ``X`` holds
    a NaN or inf (checked here to save a second dispatch per call).
    """
    n_out = G.shape[0]
    T = X.shape[0]
    n = X.shape[1]
    ok = all_finite(X)
    if not ok:
        T = 0
    Y = np.zeros((T, n_out))
    J = np.zeros((T if mode == 1 else 0, n_out, n))
    C = np.zeros((T if mode == 2 else 0, n_out))
    J0 = np.zeros((n_out, n))
    C0 = np.zeros(n_out)
    xn, sdw, sj, qs, cand, tmp = _predict_scratch(G, n)
    for t in range(T):
        _predict_sample(G, F, S, cnt, par, X[t], cutoff, q_cut, mode, Y[t],
                        J[t] if mode == 1 else J0, C[t] if mode == 2 else C0,
                        xn, sdw, sj, qs, cand, tmp)
    return ok, Y, J, C


@njit(cache=True)
def predict_one(G, F, S, cnt, par, x, mode: int, y, J) -> bool:
    """The single-sample path of ``predict``/``predict_J`` with the default cutoff (0):
    ``y`` (n_out,) and, for ``mode`` 1, ``J`` (n_out, n_in) are filled in place. Returns False
    (and computes nothing) if ``x`` holds a NaN or inf."""
    if not all_finite(x):
        return False
    xn, sdw, sj, qs, cand, tmp = _predict_scratch(G, x.shape[0])
    _predict_sample(G, F, S, cnt, par, x, 0.0, np.inf, mode, y, J, y, xn, sdw, sj, qs, cand,
                    tmp)
    return True
