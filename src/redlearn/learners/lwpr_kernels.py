"""Compiled (numba) kernels of LWPR: the incremental update and the predictions.

Each function names the SPEC.md section it implements ("SPEC §Update 1.b" = step 1.b of the
section "Update" of ``shared/reference/lwpr/SPEC.md``) and the thesis equation (Salaün 2010,
§2.1.4). State layout (records ``G`` and ``F`` of each RF): :mod:`redlearn.learners.lwpr_layout`.

Everything is in normalised units (``xn = x / norm_in``, ``yn = y / norm_out``) except the
inputs and outputs of the entry points :func:`update_stream` and :func:`predict_batch`.
There is no Python-level loop over receptive fields: RF loops are compiled, and a whole stream
(or a whole prediction batch) is one call. The helpers are inlined into the entry points
(``inline="always"``), so they index the records without call overhead.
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

# rows of the vector workspace ``ws`` (shape (N_WS, n_in))
_DX = 0  # xn - c
_XMZ = 1  # xn - mean_x
_S_OLD = 2  # projections with the old U, P
_S = 3  # projections with the new U, P (RF->s of the reference)
_E_CV = 4  # leave-one-out residuals per PLS step
_YT = 5  # regression targets per PLS step
_PS = 6  # s_i / SSs2_i
_PSE = 7  # e * Ps_i
_OK = 8  # derivative-ok flags
_Z = 9  # running input residual
N_WS = 10
# matrices of ``wm`` (shape (N_WM, n_in, n_in))
_XRES = 0  # row j: input residual z_j with the old projections
_DWDM = 1
_DJDM = 2
_DDJDMDM = 3
N_WM = 4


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
def _init_rf(G, F, d: int, k: int, tmpl: int, o, n: int, xn, y: float, par, init) -> None:
    """New RF at c = xn, from the template RF ``tmpl`` or the initial values (SPEC §Update 2)."""
    G[d, k, :] = 0.0
    F[d, k, :] = 0.0
    n2 = n * n
    if tmpl >= 0:
        for i in range(n2):
            G[d, k, o.g_D + i] = G[d, tmpl, o.g_D + i]
            F[d, k, o.M + i] = F[d, tmpl, o.M + i]
            F[d, k, o.alpha + i] = F[d, tmpl, o.alpha + i]
        G[d, k, o.g_beta0] = G[d, tmpl, o.g_beta0]
        R = int(F[d, tmpl, o.n_reg])
    else:
        for i in range(n2):
            G[d, k, o.g_D + i] = init[0, i]
            F[d, k, o.M + i] = init[1, i]
            F[d, k, o.alpha + i] = init[2, i]
        G[d, k, o.g_beta0] = y
        R = 2 if n > 1 else 1
    F[d, k, o.n_reg] = R
    for i in range(n):
        G[d, k, o.g_c + i] = xn[i]
    for j in range(R):
        F[d, k, o.U + j * n + j] = 1.0
        F[d, k, o.P + j * n + j] = 1.0
        F[d, k, o.SSs2 + j] = par[P_INIT_S2]
        F[d, k, o.sum_w + j] = 1e-10
        F[d, k, o.n_data + j] = 1e-10
        F[d, k, o.lam + j] = par[P_INIT_LAMBDA]
    for i in range(n2):
        F[d, k, o.b + i] = np.log(F[d, k, o.alpha + i] + 1e-10)


@njit(cache=True, inline="always")
def _update_sub(G, F, d: int, cnt, par, init, o, n: int, xn, y: float, ws, wm) -> float:
    """One sample into one output's sub-model (SPEC §Update 1-2; thesis §2.1.4).

    Returns the normalised prediction the reference returns: the post-update predictions of
    the trustworthy updated RFs, weighted by their activations (thesis Eq. 2.8).
    """
    kernel = int(par[P_KERNEL])
    diag_d = par[P_DIAG_D] != 0.0
    update_d = par[P_UPDATE_D] != 0.0
    q_skip = par[P_Q_SKIP]
    tau = par[P_TAU_LAMBDA]
    lam_f = par[P_FINAL_LAMBDA] * (1.0 - tau)
    nrf = cnt[d, C_N_RFS]
    w_max = 0.0
    w_sec = 0.0
    i_max = -1
    i_sec = -1
    yp_sum = 0.0
    sw = 0.0
    for k in range(nrf):
        # q = (xn - c)^T D (xn - c), written out: a helper taking arrays would cost NRT
        # reference counting in this loop over all RFs
        q = 0.0
        if diag_d:
            for i in range(n):
                u = xn[i] - G[d, k, o.g_c + i]
                q += u * (G[d, k, o.g_D + i * (n + 1)] * u)
        else:
            for i in range(n):
                a = 0.0
                for j in range(n):
                    a += G[d, k, o.g_D + i * n + j] * (xn[j] - G[d, k, o.g_c + j])
                q += (xn[i] - G[d, k, o.g_c + i]) * a
        # q_skip is chosen so that a skipped RF could neither be updated nor change any
        # add/prune decision (its w is below half of every threshold): an exact shortcut.
        if q > q_skip:
            continue
        w, dwdq, ddwdqdq = _weight(q, kernel)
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
            # ---- SPEC §Update 1.a-b: means and incremental PLS (thesis Eq. 2.7) ----
            two_n = 2.0 * n
            # 1.a running weighted means (lwpr_aux_update_means); swl uses the old sum_w[0].
            swl = F[d, k, o.sum_w] * F[d, k, o.lam]
            swl_w = swl + w
            for i in range(n):
                G[d, k, o.g_mean_x + i] = (swl * G[d, k, o.g_mean_x + i] + w * xn[i]) / swl_w
            for i in range(n):
                u = xn[i] - G[d, k, o.g_mean_x + i]
                ws[_XMZ, i] = u
                F[d, k, o.var_x + i] = (swl * F[d, k, o.var_x + i] + w * u * u) / swl_w
            G[d, k, o.g_beta0] = (swl * G[d, k, o.g_beta0] + w * y) / swl_w
            ymz = y - G[d, k, o.g_beta0]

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
                ws[_S, j] = sj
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
                yp += F[d, k, o.beta + j] * ws[_S, j]
            e = ymz - yp
            if F[d, k, o.n_data] * (1.0 - F[d, k, o.lam]) > 0.1:
                F[d, k, o.sum_e2] = F[d, k, o.lam + R - 1] * F[d, k, o.sum_e2] + w * e * e
                for j in range(R):
                    ecv = ws[_E_CV, j]
                    sec = F[d, k, o.sum_e_cv2 + j]
                    F[d, k, o.sum_e_cv2 + j] = F[d, k, o.lam + j] * sec + w * ecv * ecv
            if F[d, k, o.n_data] > two_n:
                G[d, k, o.g_trust] = 1.0
            yk = yp + G[d, k, o.g_beta0]
            # ---- 1.c: the prediction returned by update ----
            if G[d, k, o.g_trust] != 0.0:
                yp_sum += w * yk
                sw += w
            # ---- 1.d: distance metric (thesis Eq. 2.9-2.10; SPEC §Distance metric) ----
            if update_d:
                e_cv = e_cv_r
                R = int(F[d, k, o.n_reg])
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
                            h += ws[_S, i] * ws[_S, i] / F[d, k, o.SSs2 + i]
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
                            ws[_PS, i] = ws[_S, i] / F[d, k, o.SSs2 + i]
                            ws[_PSE, i] = e * ws[_PS, i]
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
                            sum_spse += ws[_S, jj] * ws[_PSE, jj]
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
                            wm[_DWDM, m, m] = dw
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
                                wm[_DWDM, nn, m] = dw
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
                    # D = M^T M (M upper triangular)
                    if diag_only and par[P_DIAG_D] != 0.0:
                        for i in range(n):
                            v = F[d, k, oM + i * (n + 1)]
                            G[d, k, oD + i * (n + 1)] = 0.0 + v * v
                    else:
                        for i in range(n):
                            for j in range(i, n):
                                v = 0.0
                                for kk in range(i + 1):
                                    v += F[d, k, oM + kk * n + i] * F[d, k, oM + kk * n + j]
                                G[d, k, oD + i * n + j] = v
                                G[d, k, oD + j * n + i] = v

                    ih = 1.0 / (1.0 - h)
                    for i in range(R):
                        if ws[_OK, i] != 0.0:
                            lam = F[d, k, o.lam + i]
                            si = ws[_S, i]
                            F[d, k, o.H + i] = lam * F[d, k, o.H + i] + w * ih * si * e_cv * tm
                            F[d, k, o.r + i] = (lam * F[d, k, o.r + i]
                                                + w * w * e_cv2 * ih * si * si * tm)
            # ---- 1.e: add a PLS projection when it reduces the cross-validated error ----
            R = int(F[d, k, o.n_reg])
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
                    F[d, k, o.n_reg] = R + 1.0
            # ---- 1.f: sample counts and forgetting factors ----
            R = int(F[d, k, o.n_reg])
            for j in range(R):
                lam = F[d, k, o.lam + j]
                F[d, k, o.n_data + j] = F[d, k, o.n_data + j] * lam + 1.0
                F[d, k, o.lam + j] = tau * lam + lam_f
            # ---- cached slope of the local model (SPEC §Jacobian) ----
            R = int(F[d, k, o.n_reg])
            if F[d, k, o.n_data + R - 1] <= 2.0 * n:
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

    w_gen = par[P_W_GEN]
    if w_max <= w_gen:
        tmpl = -1
        if w_max > 0.1 * w_gen and G[d, i_max, o.g_trust] != 0.0:
            tmpl = i_max
        _init_rf(G, F, d, nrf, tmpl, o, n, xn, y, par, init)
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
        cnt[d, C_N_RFS] = last
        cnt[d, C_N_PRUNED] += 1
    if sw > 0.0:
        return yp_sum / sw
    return 0.0


@njit(cache=True)
def update_stream(G, F, cnt, par, init, stats, X, Y, Yp, start: int) -> int:
    """Feed samples ``X[start:], Y[start:]`` (raw units) in order; return where it stopped.

    Stops early (returning the index of the first sample not yet learnt) when an output's RF
    arrays are full, so that the caller can double the capacity and call again. ``Yp``
    receives the raw-unit prediction returned by each update (SPEC §Update 1.c).
    """
    n_out = G.shape[0]
    cap = G.shape[1]
    T = X.shape[0]
    n = X.shape[1]
    o = layout_nb(n)
    ws = np.zeros((N_WS, n))
    wm = np.zeros((N_WM, n, n))
    xn = np.empty(n)
    for t in range(start, T):
        for d in range(n_out):
            if cnt[d, C_N_RFS] >= cap:
                return t
        # lwpr_aux_update_model_stats: running mean/variance of the raw inputs
        nd = stats[0]
        for i in range(n):
            stats[1 + i] = (stats[1 + i] * nd + X[t, i]) / (nd + 1.0)
        for i in range(n):
            a = X[t, i] - stats[1 + i]
            stats[1 + n + i] = (stats[1 + n + i] * nd + a * a) / (nd + 1.0)
        for i in range(n):
            xn[i] = X[t, i] / par[P_NORM_IN + i]
        for d in range(n_out):
            no = par[P_NORM_IN + n + d]
            yd = _update_sub(G, F, d, cnt, par, init, o, n, xn, Y[t, d] / no, ws, wm)
            Yp[t, d] = no * yd
        stats[0] = nd + 1.0
    return T


@njit(cache=True)
def all_finite(A) -> bool:
    """True if no NaN/inf in ``A`` (validation without a temporary array)."""
    for v in A.ravel():
        if not np.isfinite(v):
            return False
    return True


@njit(cache=True)
def predict_batch(G, F, cnt, par, X, cutoff: float, q_cut: float, mode: int):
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
    o = layout_nb(n)
    kernel = int(par[P_KERNEL])
    diag_d = par[P_DIAG_D] != 0.0
    ok = all_finite(X)
    if not ok:
        T = 0
    Y = np.zeros((T, n_out))
    J = np.zeros((T if mode == 1 else 0, n_out, n))
    C = np.zeros((T if mode == 2 else 0, n_out))
    xn = np.empty(n)
    z = np.empty(n)
    sdw = np.empty(n)
    sj = np.empty(n)
    qs = np.empty(G.shape[1])
    two_n = 2.0 * n
    for t in range(T):
        for i in range(n):
            xn[i] = X[t, i] / par[P_NORM_IN + i]
        for d in range(n_out):
            nrf = cnt[d, C_N_RFS]
            q_min = np.inf
            for k in range(nrf):
                q = 0.0  # (xn - c)^T D (xn - c), written out as in _update_sub
                if diag_d:
                    for i in range(n):
                        u = xn[i] - G[d, k, o.g_c + i]
                        q += u * (G[d, k, o.g_D + i * (n + 1)] * u)
                else:
                    for i in range(n):
                        a = 0.0
                        for j in range(n):
                            a += G[d, k, o.g_D + i * n + j] * (xn[j] - G[d, k, o.g_c + j])
                        q += (xn[i] - G[d, k, o.g_c + i]) * a
                qs[k] = q
                if q < q_min and G[d, k, o.g_trust] != 0.0:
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
            for k in range(nrf):
                q = qs[k]
                if q > q_lim:
                    continue
                if G[d, k, o.g_trust] == 0.0:
                    continue
                w, dwdq, _ = _weight(q, kernel)
                if not w > cutoff:
                    continue
                yk = G[d, k, o.g_beta0]
                for i in range(n):
                    yk += G[d, k, o.g_slope + i] * (xn[i] - G[d, k, o.g_mean_x + i])
                if mode == 1:
                    # dw/dx = 2 dw/dq D (xn - c)
                    for i in range(n):
                        if diag_d:
                            a = G[d, k, o.g_D + i * (n + 1)] * (xn[i] - G[d, k, o.g_c + i])
                        else:
                            a = 0.0
                            for j in range(n):
                                a += G[d, k, o.g_D + i * n + j] * (xn[j] - G[d, k, o.g_c + j])
                        gw = 2.0 * dwdq * a
                        sdw[i] += gw
                        sj[i] += yk * gw + w * G[d, k, o.g_slope + i]
                elif mode == 2:
                    R = int(F[d, k, o.n_reg])
                    if F[d, k, o.n_data + R - 1] <= two_n:
                        R -= 1
                    for i in range(n):
                        z[i] = xn[i] - G[d, k, o.g_mean_x + i]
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
                Y[t, d] = yv * no
                if mode == 1:
                    for i in range(n):
                        J[t, d, i] = (sj[i] - yv * sdw[i]) / sw * no / par[P_NORM_IN + i]
                elif mode == 2:
                    C[t, d] = np.sqrt(abs(sconf + swyy - swy * yv)) / sw * no
            elif mode == 2:
                C[t, d] = 1e20 * no
    return ok, Y, J, C
