"""Why LWPR's update is not run across receptive fields (issue 27 §1): a probe.

The means and the incremental PLS of one RF update (SPEC §Update 1.a-1.b, thesis Eq. 2.7;
the chapter 5 shape: n_in 4, R 2-4 projections), on 488 of 1,017 records (the share of the Fig 5.2
models' fields an update touches), written three ways and compiled with the SLP vectoriser:

* ``scalar``: one RF after the other, as ``redlearn.learners.lwpr.kernels`` does;
* ``lane(L)``: L RFs at a time, their records gathered into a structure of arrays on the stack
  (RFs along the fast axis), each step a loop over the L lanes (vectorised), the rows past an
  RF's R kept by selects, the records scattered back;
* ``gather/scatter(L)``: the data movement of ``lane(L)`` alone.

All three give the same numbers bit for bit (checked here). The data movement alone costs
about as much as the scalar update: the records of the fields to update are scattered through
memory, so vectorising across fields first has to transpose them.

    .venv/bin/python bench/probe_lwpr_lanes.py
"""

from __future__ import annotations

import time

import numpy as np
from numba import carray, njit

from redlearn.learners.lwpr.kernels import slp_vectorizer
from redlearn.learners.stack_arrays import stack_f64

# a record: mean_x beta0 sum_w lam U P SXresYres SSXres SSs2 SSYres beta n_reg
n = 4
MX, B0 = 0, n
SW = n + 1
LAM = SW + n
U = LAM + n
P = U + n * n
SXY = P + n * n
SSX = SXY + n * n
SS2 = SSX + n * n
SSY = SS2 + n
BETA = SSY + n
NREG = BETA + n
SIZE = NREG + 1


def scalar(F, act, W, xn, y, out):
    xres = carray(stack_f64(16), (4, 4))
    xmz = carray(stack_f64(4), (4,))
    sold = carray(stack_f64(4), (4,))
    ecv = carray(stack_f64(4), (4,))
    yt = carray(stack_f64(4), (4,))
    for ia in range(act.shape[0]):
        k = act[ia]
        w = W[ia]
        swl = F[k, SW] * F[k, LAM]
        swl_w = swl + w
        for i in range(n):
            mx = (swl * F[k, MX + i] + w * xn[i]) / swl_w
            F[k, MX + i] = mx
            xmz[i] = xn[i] - mx
        beta0 = (swl * F[k, B0] + w * y) / swl_w
        F[k, B0] = beta0
        ymz = y - beta0
        R = int(F[k, NREG])
        for i in range(n):
            xres[0, i] = xmz[i]
        for j in range(n):
            if j >= R:
                break
            sj = 0.0
            for i in range(n):
                sj += F[k, U + j * n + i] * xres[j, i]
            sold[j] = sj
            if j + 1 < R:
                for i in range(n):
                    xres[j + 1, i] = xres[j, i] - F[k, P + j * n + i] * sj
        yres = 0.0
        for j in range(n):
            if j >= R:
                break
            yres += F[k, BETA + j] * sold[j]
            ecv[j] = ymz - yres
        for j in range(n):
            if j >= R:
                break
            F[k, SW + j] = F[k, SW + j] * F[k, LAM + j] + w
        yt[0] = ymz
        for j in range(1, n):
            if j >= R:
                break
            yt[j] = ecv[j - 1]
        for j in range(n):
            if j >= R:
                break
            lam = F[k, LAM + j]
            lam_slow = 0.9 + 0.1 * lam
            tj = yt[j]
            sj = sold[j]
            nrm = 0.0
            for i in range(n):
                v = lam_slow * F[k, SXY + j * n + i] + w * tj * xres[j, i]
                F[k, SXY + j * n + i] = v
                nrm += v * v
            if nrm > 1e-24:
                inv = 1.0 / np.sqrt(nrm)
                for i in range(n):
                    F[k, U + j * n + i] = F[k, SXY + j * n + i] * inv
            ss2 = lam * F[k, SS2 + j] + w * sj * sj
            F[k, SS2 + j] = ss2
            F[k, SSY + j] = lam * F[k, SSY + j] + w * tj * sj
            for i in range(n):
                v = lam * F[k, SSX + j * n + i] + w * sj * xres[j, i]
                F[k, SSX + j * n + i] = v
                F[k, P + j * n + i] = v / ss2
            F[k, BETA + j] = F[k, SSY + j] / ss2
        out[ia] = ymz


def make_lane(L, compute=True):
    """The update across L fields; with ``compute`` False, its gather and scatter alone."""
    A1, A2, A3, A4 = SIZE * L, n * n * L, n * L, 8 * L
    def lane(F, act, W, xn, y, out):
        na = act.shape[0]
        S = carray(stack_f64(A1), (SIZE, L))   # the gathered records, RFs along lanes
        xres = carray(stack_f64(A2), (n * n, L))
        sold = carray(stack_f64(A3), (n, L))
        ecv = carray(stack_f64(A3), (n, L))
        yt = carray(stack_f64(A3), (n, L))
        xmz = carray(stack_f64(A3), (n, L))
        tmp = carray(stack_f64(A4), (8, L))
        for g0 in range(0, na, L):
            m = min(L, na - g0)
            # gather (lanes past m repeat the last RF; their results are not stored)
            for l in range(L):
                k = act[g0 + min(l, m - 1)]
                for f in range(SIZE):
                    S[f, l] = F[k, f]
                tmp[0, l] = W[g0 + min(l, m - 1)]
            if compute:
                for l in range(L):
                    w = tmp[0, l]
                    swl = S[SW, l] * S[LAM, l]
                    tmp[1, l] = swl
                    tmp[2, l] = swl + w
                for i in range(n):
                    for l in range(L):
                        mx = (tmp[1, l] * S[MX + i, l] + tmp[0, l] * xn[i]) / tmp[2, l]
                        S[MX + i, l] = mx
                        xmz[i, l] = xn[i] - mx
                        xres[i, l] = xn[i] - mx
                for l in range(L):
                    beta0 = (tmp[1, l] * S[B0, l] + tmp[0, l] * y) / tmp[2, l]
                    S[B0, l] = beta0
                    tmp[3, l] = y - beta0
                for j in range(n):
                    for l in range(L):
                        sj = 0.0
                        for i in range(n):
                            sj += S[U + j * n + i, l] * xres[j * n + i, l]
                        sold[j, l] = sj
                    if j + 1 < n:
                        for i in range(n):
                            for l in range(L):
                                xres[(j + 1) * n + i, l] = (xres[j * n + i, l]
                                                     - S[P + j * n + i, l] * sold[j, l])
                for l in range(L):
                    yres = 0.0
                    ymz = tmp[3, l]
                    for j in range(n):
                        yres += S[BETA + j, l] * sold[j, l]
                        ecv[j, l] = ymz - yres
                    yt[0, l] = ymz
                    for j in range(1, n):
                        yt[j, l] = ecv[j - 1, l]
                for j in range(n):
                    for l in range(L):
                        act_j = j < S[NREG, l]
                        w = tmp[0, l]
                        lam = S[LAM + j, l]
                        sw = S[SW + j, l] * lam + w
                        S[SW + j, l] = sw if act_j else S[SW + j, l]
                        lam_slow = 0.9 + 0.1 * lam
                        tj = yt[j, l]
                        sj = sold[j, l]
                        nrm = 0.0
                        for i in range(n):
                            v = lam_slow * S[SXY + j * n + i, l] + w * tj * xres[j * n + i, l]
                            nrm += v * v
                            S[SXY + j * n + i, l] = v if act_j else S[SXY + j * n + i, l]
                        inv = 1.0 / np.sqrt(nrm)
                        upd = act_j and nrm > 1e-24
                        for i in range(n):
                            u = S[SXY + j * n + i, l] * inv
                            S[U + j * n + i, l] = u if upd else S[U + j * n + i, l]
                        ss2 = lam * S[SS2 + j, l] + w * sj * sj
                        S[SS2 + j, l] = ss2 if act_j else S[SS2 + j, l]
                        ssy = lam * S[SSY + j, l] + w * tj * sj
                        S[SSY + j, l] = ssy if act_j else S[SSY + j, l]
                        for i in range(n):
                            v = lam * S[SSX + j * n + i, l] + w * sj * xres[j * n + i, l]
                            p = v / ss2
                            S[SSX + j * n + i, l] = v if act_j else S[SSX + j * n + i, l]
                            S[P + j * n + i, l] = p if act_j else S[P + j * n + i, l]
                        b = ssy / ss2
                        S[BETA + j, l] = b if act_j else S[BETA + j, l]
            else:  # the records moved in and out with one value touched
                for l in range(L):
                    S[0, l] += 1e-300
            for l in range(m):
                k = act[g0 + l]
                for f in range(SIZE):
                    F[k, f] = S[f, l]
                out[g0 + l] = tmp[3, l]
    return lane


SIGNATURE = "void(f8[:, ::1], i8[::1], f8[::1], f8[::1], f8, f8[::1])"


def compiled(fn):
    """``fn`` compiled now (for :data:`SIGNATURE`), with the SLP vectoriser, as the LWPR update
    kernels of 4 inputs are."""
    with slp_vectorizer():
        return njit(SIGNATURE, error_model="numpy")(fn)


def timed(fn, F0, act, W, xn, y, reps: int = 200) -> tuple[float, np.ndarray, np.ndarray]:
    """Best ns per RF over 7 runs of ``reps`` calls; and the records and outputs of one call."""
    F, out = F0.copy(), np.zeros(act.shape[0])
    fn(F, act, W, xn, y, out)
    first = (F.copy(), out.copy())
    best = np.inf
    for _ in range(7):
        t = time.perf_counter()
        for _ in range(reps):
            fn(F, act, W, xn, y, out)
        best = min(best, time.perf_counter() - t)
    return best / reps / act.shape[0] * 1e9, *first


def main() -> None:
    rng = np.random.default_rng(0)
    nrf, nact = 1017, 488
    F0 = rng.random((nrf, SIZE)) + 0.5
    F0[:, NREG] = rng.integers(2, 5, nrf)
    F0[:, LAM] = 0.999
    for j in range(n):  # unit projection directions
        u = F0[:, U + j * n:U + j * n + n]
        u /= np.linalg.norm(u, axis=1, keepdims=True)
    act = np.sort(rng.choice(nrf, nact, replace=False)).astype(np.int64)
    W = rng.random(nact)
    xn = rng.random(n)
    ns, Fs, outs = timed(compiled(scalar), F0, act, W, xn, 0.3)
    print(f"means + PLS of an RF update, {nact} of {nrf} records of {SIZE} values, n_in {n}:")
    print(f"  scalar, one RF after the other:     {ns:6.1f} ns per RF")
    for L in (4, 8):
        ns_l, Fl, outl = timed(compiled(make_lane(L)), F0, act, W, xn, 0.3)
        ns_g, _, _ = timed(compiled(make_lane(L, compute=False)), F0, act, W, xn, 0.3)
        same = np.array_equal(Fs.view(np.uint64), Fl.view(np.uint64)) and np.array_equal(
            outs.view(np.uint64), outl.view(np.uint64))
        print(f"  across {L} fields (gathered):       {ns_l:6.1f} ns per RF, of which the "
              f"gather/scatter alone {ns_g:5.1f} ({'same bits' if same else 'DIFFERENT bits'})")


if __name__ == "__main__":
    main()
