"""Compiled (numba) kernels of LWPR: the incremental update and the predictions.

Each function names the SPEC.md section it implements ("SPEC §Update 1.b" = step 1.b of the
section "Update" of ``tests/reference/lwpr/SPEC.md``) and the thesis equation (Salaün 2010,
§2.1.4). State layout (records ``G`` and ``F`` of each RF, scan table ``S``):
:mod:`redlearn.learners.lwpr.layout`.

Everything is in normalised units (``xn = x / norm_in``, ``yn = y / norm_out``) except the
inputs and outputs of the entry points. There is no Python-level loop over receptive fields:
RF loops are compiled, and a whole stream (or a whole prediction batch) is one call.

How the time is spent, and why the code looks the way it does (every choice below leaves every
number unchanged, bit for bit; ``bench/bench_lwpr.py`` measures the speed):

* Every update and prediction starts with the distances ``q`` of *all* RFs (~470 on the
  thesis task). They come from the scan table ``S`` (one row per value, RFs along the row):
  small contiguous rows, RF index innermost, vectorised in the prediction kernels. Each ``q`` is
  accumulated in the order of the scalar loop ``q = 0; for i: q += ...``, four coordinates per
  pass over the RFs (a diagonal D): 9 inputs (chapter 6's inverse dynamics) take three passes
  instead of nine, and the smallest q of a prediction is kept in four running minima.
* An update changes only the RFs with w > 0.001 (~80 on the thesis task): the distances are
  computed first, then the RFs that can matter (``q <= q_skip``, w above the smallest
  threshold) are listed without branches, and only those get an activation. The activations
  (one call to exp each) are computed before the RF updates, which then contain no call.
* The update kernel is compiled once per input dimension n_in and combination of structural
  options (kernel, diagonal metric, update_D, meta), all compile-time constants
  (:func:`update_stream_kernel`): record offsets become immediate operands, the loops over inputs
  unroll and untaken options leave no code (~35 % faster than reading them from the arrays).
* The RF update (~0.13 µs per RF on the thesis task) is written out inside the RF loop of the
  update kernel: a helper taking arrays, even inlined, costs numba reference counting (atomic
  operations) per call, i.e. per updated RF. Its record indices are unsigned (:data:`_ix`).
  Its scratch vectors are on the stack (:mod:`redlearn.learners.stack_arrays`; up to
  :data:`STACK_SCRATCH_MAX_N` inputs, then on the heap) and indexed by
  constants only (loops to n with a break, not to a variable bound), so they live in registers.
  The most used fields come first in the F record (one-byte offsets in the instructions).
  An RF update divides 15 + 9R times or so (means, PLS loadings and coefficients, the
  leave-one-out gradient; R the number of projections, 2 for most of chapter 5's fields), ~1 ns
  each for a scalar division on this machine, and the divisions stay divisions (``a / b``, not
  ``a * (1 / b)``), as in the reference.
* The update kernels of 4 inputs or more are compiled with numba's SLP vectoriser (off by
  default in numba; :func:`slp_vectorizer`, :data:`SLP_MIN_INPUTS`): an RF update of the
  chapter 5 models spends ~20 of its ~57 ns dividing, and packing the independent divisions
  (the n means, the n loadings of a PLS direction, the n input variances) into vector
  divisions makes it ~8 % faster. Divisions that depend on each other, or sit in the loops
  over the R projections (which stop at R), stay scalar.
* The update walks the list of active RFs, jumping between records that the hardware
  prefetcher cannot guess: the records of the RF :data:`PREFETCH_AHEAD` places down the list
  are requested at the start of each update (:mod:`redlearn.learners.prefetch`; ~2 % on a
  quiet machine, ~5 % with two such jobs sharing the caches).
* What only predictions read — the scan-table copies of slope, mean_x, beta0 and the
  trustworthy flag, and the cached slope of the local model — is refreshed once per stream for
  the RFs an update touched (:func:`_refresh_scan`), not after each of their updates.
* Predictions: the distances of all RFs, then the list of the contributing ones. With most RFs
  contributing (the printed reading of Table 4.1, ~470 RFs), the local predictions of all RFs
  are computed like the distances and the Jacobian sums run over all RFs, the others adding
  exact zeros, so that the loop over RFs holds no small inner loop. With few contributing
  (the raw reading: ~750 of ~7,300), the sums gather the entries of the listed RFs only: the
  scan table is then read once instead of ~5 times, which bounds the speed at that size (2x).
  Same numbers either way (see ``_predict_rows``).
* No ``fastmath``: the kernels reproduce the reference's rounding, and the add/prune decisions
  depend on it. The update kernel uses numba's ``error_model="numpy"``: a division by zero
  gives inf or NaN, as in the reference's C, instead of raising mid-update; it also drops a
  zero test per division (~30 per RF update, ~4 % of the time).
"""

from __future__ import annotations

import contextlib
import functools

import numba
import numpy as np
from numba import carray, njit, types
from numba.core.compiler_lock import global_compiler_lock

from redlearn import numba_cache  # noqa: F401  (grouped cache stamp, first)
from redlearn.learners.lwpr.layout import (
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
    S_PAD,
    layout_nb,
)
from redlearn.learners.prefetch import prefetch
from redlearn.learners.stack_arrays import stack_f64

PREFETCH_AHEAD = 2
"""The update of an RF prefetches the records of the RF this many places down the list."""

W_UPDATE_MIN = 0.001
"""An RF takes part in an update only if its activation exceeds this (SPEC §Update 1)."""

_ix = np.uint64
"""``F[d, k, _ix(o.U + j * n + i)]``: the record index as an unsigned integer. numba tests every
signed index for a negative (wrap-around) value; in the RF update, where every index is an
offset plus loop counters and never negative, skipping that test saves ~8 % of the time."""

Q_NEGLIGIBLE = 100.0
"""In a prediction, RFs with ``q > q_min + Q_NEGLIGIBLE`` (activation below e^-50 ≈ 2e-22 of
the most active trustworthy RF) are skipped: their share of the weighted sums is far below
double-precision rounding, so the result is the reference's (all RFs with w > 0) to ~1e-16."""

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
STACK_SCRATCH_MAX_N = 16
"""Up to this many inputs, the scratch of an RF update ((3 n² + 11 n) float64, 7.5 KiB at 16)
is on the kernel's stack; beyond, in the caller's work array (a thread with a small stack
could not hold it: 290 KiB at n = 110)."""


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
    """``qs[k] = (xn - c_k)^T D_k (xn - c_k)`` for the first ``nrf`` RFs of output ``d``; a
    non-diagonal D also leaves ``tmp[n + i, k] = (D_k (xn - c_k))_i`` (the Jacobian of a
    prediction reads it); ``tmp`` is (2 n, capacity).

    RF index innermost (vectorised where the loop vectorizer is on); per RF the sums run over the
    coordinates in the same order as the scalar ``q = 0; for i: a_i = Σ_j D_ij u_j; q += u_i a_i``,
    so the numbers are those of the scalar loop. A diagonal D takes the coordinates four at a
    time (:func:`_diag_terms`): one pass over ``qs`` per four coordinates instead of one per
    coordinate, the terms still added one by one in coordinate order.
    """
    if diag_d:
        i = 0
        while i < n:
            b = min(4, n - i)
            _diag_terms(S, d, nrf, o, n, xn, qs, i, b)
            i += b
    else:
        for k in range(nrf):
            qs[k] = 0.0
        for j in range(n):
            xj = xn[j]
            c = S[d, o.s_c + j]
            uj = tmp[j]
            for k in range(nrf):
                uj[k] = xj - c[k]
        for i in range(n):
            a = tmp[n + i]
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
def _diag_terms(S, d: int, nrf: int, o, n: int, xn, qs, i: int, b: int) -> None:
    """Add the terms ``u_j (D_jj u_j)``, u = xn - c_k, of the ``b`` (1-4) coordinates
    j = i, ..., i + b - 1 to ``qs[k]`` in that order (a diagonal D; ``i`` = 0 starts the sums
    at +0, as ``q = 0; q += ...`` does)."""
    # rows past the block (b < 4) are read as those of coordinate i and left unused
    i1 = i + 1 if b > 1 else i
    i2 = i + 2 if b > 2 else i
    i3 = i + 3 if b > 3 else i
    x0, x1, x2, x3 = xn[i], xn[i1], xn[i2], xn[i3]
    c0, c1, c2, c3 = S[d, o.s_c + i], S[d, o.s_c + i1], S[d, o.s_c + i2], S[d, o.s_c + i3]
    e0 = S[d, o.s_D + i * (n + 1)]
    e1 = S[d, o.s_D + i1 * (n + 1)]
    e2 = S[d, o.s_D + i2 * (n + 1)]
    e3 = S[d, o.s_D + i3 * (n + 1)]
    start = i == 0
    if b == 4:
        for k in range(nrf):
            u0 = x0 - c0[k]
            u1 = x1 - c1[k]
            u2 = x2 - c2[k]
            u3 = x3 - c3[k]
            q = 0.0 if start else qs[k]
            qs[k] = (((q + u0 * (e0[k] * u0)) + u1 * (e1[k] * u1)) + u2 * (e2[k] * u2)
                     + u3 * (e3[k] * u3))
    elif b == 3:
        for k in range(nrf):
            u0 = x0 - c0[k]
            u1 = x1 - c1[k]
            u2 = x2 - c2[k]
            q = 0.0 if start else qs[k]
            qs[k] = ((q + u0 * (e0[k] * u0)) + u1 * (e1[k] * u1)) + u2 * (e2[k] * u2)
    elif b == 2:
        for k in range(nrf):
            u0 = x0 - c0[k]
            u1 = x1 - c1[k]
            q = 0.0 if start else qs[k]
            qs[k] = (q + u0 * (e0[k] * u0)) + u1 * (e1[k] * u1)
    else:
        for k in range(nrf):
            u0 = x0 - c0[k]
            q = 0.0 if start else qs[k]
            qs[k] = q + u0 * (e0[k] * u0)


@njit(cache=True, inline="always")
def _new_rf(G, F, S, d: int, k: int, tmpl: int, o, n: int, xn, y: float, par) -> None:
    """New RF ``k`` of output ``d`` at c = xn (SPEC §Update 2), copying D, M, alpha, beta0 and
    n_reg from the template RF ``tmpl``, or (``tmpl`` = -1) from the initial values init_D,
    init_M, init_alpha stored at the end of ``par``."""
    n2 = n * n
    for i in range(o.g_size):
        G[d, k, i] = 0.0
    for i in range(o.size):
        F[d, k, i] = 0.0
    if tmpl >= 0:
        for i in range(n2):
            G[d, k, o.g_D + i] = G[d, tmpl, o.g_D + i]
            F[d, k, o.M + i] = F[d, tmpl, o.M + i]
            F[d, k, o.alpha + i] = F[d, tmpl, o.alpha + i]
        G[d, k, o.g_beta0] = G[d, tmpl, o.g_beta0]
        R = int(F[d, tmpl, o.n_reg])
    else:
        ib = par.shape[0] - 3 * n2
        for i in range(n2):
            G[d, k, o.g_D + i] = par[ib + i]
            F[d, k, o.M + i] = par[ib + n2 + i]
            F[d, k, o.alpha + i] = par[ib + 2 * n2 + i]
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
    # scan table: the same values
    for i in range(n):
        S[d, o.s_c + i, k] = xn[i]
        S[d, o.s_mean_x + i, k] = 0.0
        S[d, o.s_slope + i, k] = 0.0
    for i in range(n2):
        S[d, o.s_D + i, k] = G[d, k, o.g_D + i]
    S[d, o.s_trust, k] = 0.0
    S[d, o.s_beta0, k] = G[d, k, o.g_beta0]


@njit(cache=True, inline="always")
def _refresh_scan(G, F, S, stale, stale_rf, ns: int, o, n: int) -> None:
    """Bring the prediction entries of the RFs flagged in ``stale`` up to date: the cached
    slope (SPEC §Jacobian), i.e. the local linear model ``slope = Σ_{j<R'} β_j ∇s_j`` of the
    PLS projections, R' = n_reg, minus 1 if n_data[R-1] <= 2·n_in, and the scan-table copies of
    slope, mean_x, beta0 and the trustworthy flag. ``stale_rf[:ns]`` lists (as
    ``d * capacity + k``) every flagged RF, maybe with repeats and RFs no longer flagged. These
    depend only on the RF's current record and only predictions read them, so refreshing them
    once after a stream, rather than after each update of the RF, gives the same numbers."""
    cap = G.shape[1]
    for e in range(ns):
        d = stale_rf[e] // cap
        k = stale_rf[e] % cap
        if not stale[d, k]:
            continue
        stale[d, k] = 0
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
        for i in range(n):
            S[d, o.s_slope + i, k] = G[d, k, o.g_slope + i]
            S[d, o.s_mean_x + i, k] = G[d, k, o.g_mean_x + i]
        S[d, o.s_beta0, k] = G[d, k, o.g_beta0]
        S[d, o.s_trust, k] = G[d, k, o.g_trust]


SLP_MIN_INPUTS = 4
"""Update kernels for this many inputs or more are compiled with the SLP vectoriser: measured
(20,000-sample random streams, 2 outputs, alternating runs) +4-9 % at n_in 4, +5 % at 6, +11 %
at 9; at 2 and 3 no gain (−3 % to +3 %, the thesis stream −3 %), so those keep numba's default."""


_f8_1, _f8_2, _f8_3 = types.float64[::1], types.float64[:, ::1], types.float64[:, :, ::1]
_f8_2_in = types.Array(types.float64, 2, "C", readonly=True)
UPDATE_SIGNATURE = (_f8_3, _f8_3, _f8_3, types.int64[:, ::1], _f8_1, _f8_1, _f8_2_in, _f8_2_in,
                    _f8_2, types.int64, _f8_1, types.int64[::1])
"""The argument types of an update kernel (C-contiguous arrays; the samples ``X``, ``Y`` read
only, so that writable and read-only ones both convert to it): the one overload compiled, when
the kernel is made (:func:`update_stream_kernel`); other types are an error, not a second
compilation without the options of the first."""


@contextlib.contextmanager
def slp_vectorizer():
    """numba's SLP vectoriser on for the compilations inside the block (it is off by default,
    ``NUMBA_SLP_VECTORIZE``): it packs the independent operations of straight-line code into
    vector instructions, e.g. the n divisions of an RF's means, ``(swl·m_i + w·x_i) / (swl + w)``,
    into one ``vdivpd`` (a scalar division takes ~1 ns here, the vector one ~0.15 ns per value).
    Vector instructions round each value as the scalar ones do, so the numbers are the same bit
    for bit (``tools/lwpr_bits.py``)."""
    with global_compiler_lock:  # no other thread compiles meanwhile (the lock is re-entrant)
        old = numba.config.SLP_VECTORIZE
        numba.config.SLP_VECTORIZE = 1
        try:
            yield
        finally:
            numba.config.SLP_VECTORIZE = old


@functools.cache
def update_stream_kernel(n_in: int, kernel: int = KERNEL_GAUSSIAN, diag_d: bool = True,
                         update_d: bool = True, diag_only: bool = True, meta: bool = False):
    """The compiled update kernel for models with ``n_in`` inputs and the given structural
    options (the ``P_KERNEL``, ``P_DIAG_D``, ``P_UPDATE_D``, ``P_DIAG_ONLY``, ``P_META`` entries
    of ``par``, which must match; :func:`kernel_options` reads them). One kernel per
    combination, cached on disk by numba like the other kernels:

    ``update_stream(G, F, S, cnt, par, stats, X, Y, Yp, start, fw, iw) -> int`` feeds the samples
    ``X[start:], Y[start:]`` (raw units, ``X`` with ``n_in`` columns) in order and returns where
    it stopped. It stops early (returning the index of the first sample not yet learnt) when an
    output's RF arrays are full, so that the caller can double the capacity and call again.
    ``Yp`` receives the raw-unit prediction returned by each update (SPEC §Update 1.c). It
    returns -1, having learnt nothing, if ``X[start:]`` or ``Y[start:]`` holds a NaN or inf, and
    -2 if ``X`` or the options in ``par`` are not those of the kernel or the work arrays
    ``fw``, ``iw`` (:func:`update_work_sizes`; the model keeps them, so that an update
    allocates nothing) are too short.

    ``n_in`` and the options are compile-time constants of the kernel: the record offsets fold
    into the instructions, the loops over inputs unroll and the code of the options not taken
    is left out, which makes an update ~35 % faster than a kernel reading them from its
    arguments (same numbers, bit for bit).
    """
    n = int(n_in)
    if n < 1:
        raise ValueError(f"n_in must be >= 1, got {n_in}")
    kernel, diag_d, update_d = int(kernel), bool(diag_d), bool(update_d)
    diag_only, meta = bool(diag_only), bool(meta)

    # the scratch of one RF update is on the stack up to STACK_SCRATCH_MAX_N inputs (a few KiB),
    # on the heap (the caller's work array) beyond, where it would strain small thread stacks
    on_stack = n <= STACK_SCRATCH_MAX_N
    WS_LEN = N_WS * n if on_stack else 1
    WM_LEN = N_WM * n * n if on_stack else 1
    XN_LEN = n if on_stack else 1

    def update_stream(G, F, S, cnt, par, stats, X, Y, Yp, start: int, fw, iw) -> int:
        n_out = G.shape[0]
        cap = G.shape[1]
        T = X.shape[0]
        if (X.shape[1] != n or fw.shape[0] < _update_work_f(n, cap)
                or iw.shape[0] < _update_work_i(n_out, cap)
                or int(par[P_KERNEL]) != kernel or (par[P_DIAG_D] != 0.0) != diag_d
                or (par[P_UPDATE_D] != 0.0) != update_d
                or (par[P_DIAG_ONLY] != 0.0) != diag_only or (par[P_META] != 0.0) != meta):
            return -2  # X, par or the work arrays do not match this kernel
        for t in range(start, T):
            for i in range(n):
                if not np.isfinite(X[t, i]):
                    return -1
            for d in range(n_out):
                if not np.isfinite(Y[t, d]):
                    return -1
        o = layout_nb(n)
        penalty = par[P_PENALTY] / n
        q_skip = par[P_Q_SKIP]
        w_gen = par[P_W_GEN]
        tau = par[P_TAU_LAMBDA]
        lam_f = par[P_FINAL_LAMBDA] * (1.0 - tau)
        two_n = 2.0 * n
        f_read = o.size if meta else o.b  # the part of an F record an update reads
        # scratch of the size of the RF arrays: views of the caller's work arrays (see
        # update_work_sizes)
        qs = fw[0:cap]  # distances of all RFs
        tmp = fw[cap:(2 * n + 1) * cap].reshape(2 * n, cap)  # scratch of _distances
        wu = fw[(2 * n + 1) * cap:(2 * n + 4) * cap].reshape(3, cap)  # w, dw/dq, d2w/dq2
        act = iw[0:cap]  # candidate RFs (q <= q_skip), then the RFs to update
        # scratch of one RF update, on the stack: with constant indices only (n is a constant
        # and the loops over inputs and projections have constant bounds), the compiler keeps
        # it in registers
        if on_stack:
            ws = carray(stack_f64(WS_LEN), (N_WS, n))
            wm = carray(stack_f64(WM_LEN), (N_WM, n, n))
            xn = carray(stack_f64(XN_LEN), (n,))  # normalised input
        else:
            wb = (2 * n + 4) * cap
            ws = fw[wb:wb + N_WS * n].reshape(N_WS, n)
            wb += N_WS * n
            wm = fw[wb:wb + N_WM * n * n].reshape(N_WM, n, n)
            wb += N_WM * n * n
            xn = fw[wb:wb + n]
        # RFs whose prediction entries are out of date, flagged (1) and listed (_refresh_scan
        # clears every flag it lists, so the flags are all 0 between calls)
        stale = iw[cap:(n_out + 1) * cap].reshape(n_out, cap)
        stale_rf = iw[(n_out + 1) * cap:(n_out + 1) * cap + 2 * n_out * (cap + 1)]
        ns = 0
        for t in range(start, T):
            for d in range(n_out):
                if cnt[d, C_N_RFS] >= cap:
                    _refresh_scan(G, F, S, stale, stale_rf, ns, o, n)
                    return t
            if ns > stale_rf.shape[0] - n_out * (cap + 1):  # room to list a sample's RFs
                _refresh_scan(G, F, S, stale, stale_rf, ns, o, n)
                ns = 0
            # SPEC §Update 0 (lwpr_aux_update_model_stats): running mean/variance of the raw inputs
            nd = stats[0]
            for i in range(n):
                stats[1 + i] = (stats[1 + i] * nd + X[t, i]) / (nd + 1.0)
            for i in range(n):
                a = X[t, i] - stats[1 + i]
                stats[1 + n + i] = (stats[1 + n + i] * nd + a * a) / (nd + 1.0)
            stats[0] = nd + 1.0
            for i in range(n):
                xn[i] = X[t, i] / par[P_NORM_IN + i]
            for d in range(n_out):
                no = par[P_NORM_IN + n + d]
                y = Y[t, d] / no
                nrf = cnt[d, C_N_RFS]
                # SPEC §Update 1: activations of all RFs, then the update of those with w > 0.001.
                # Computing every q first is exact: an RF's update changes only that RF.
                _distances(S, d, nrf, o, n, diag_d, xn, qs, tmp)
                # RFs with q > q_skip (w below every threshold that an activation is compared
                # with during an update) can neither be updated nor change an add/prune
                # decision. They are filtered out without branches ("not >" keeps a NaN, as a
                # scalar "if q > q_skip: continue" would).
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
                # activations of the candidates, in order, and the list (in place, in act) of
                # those with w > 0.001, to update ("not >" drops a NaN, as a scalar
                # "if not w > 0.001: continue" would). Taken out of the update loop, the calls
                # to exp no longer force the values live across the loop onto the stack.
                nu = 0
                for ia in range(nc):
                    k = act[ia]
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
                    act[nu] = k
                    wu[0, nu] = w
                    wu[1, nu] = dwdq
                    wu[2, nu] = ddwdqdq
                    nu += w > W_UPDATE_MIN
                for iu in range(nu):
                    k = act[iu]
                    # the records of an RF further down the list, on their way to the cache
                    # while this one is updated (the list jumps between records; without it,
                    # each update begins waiting for its record)
                    if iu + PREFETCH_AHEAD < nu:
                        kp = act[iu + PREFETCH_AHEAD]
                        for c in range(0, o.g_size + 7, 8):
                            prefetch(G, d, kp, min(c, o.g_size - 1))
                        for c in range(0, f_read + 7, 8):
                            prefetch(F, d, kp, min(c, f_read - 1))
                    w = wu[0, iu]
                    dwdq = wu[1, iu]
                    ddwdqdq = wu[2, iu]
                    # ---- the update of RF k, SPEC §Update 1.a-1.f ----
                    # Written out here rather than in a helper: a helper taking arrays, even
                    # inlined, costs numba reference counting (atomic operations) per call, i.e.
                    # per updated RF.
                    # ---- SPEC §Update 1.a-b: means and incremental PLS (thesis Eq. 2.7) ----
                    # 1.a running weighted means (lwpr_aux_update_means); swl uses the old sum_w[0].
                    swl = F[d, k, _ix(o.sum_w)] * F[d, k, _ix(o.lam)]
                    swl_w = swl + w
                    for i in range(n):
                        mx = (swl * G[d, k, _ix(o.g_mean_x + i)] + w * xn[i]) / swl_w
                        G[d, k, _ix(o.g_mean_x + i)] = mx
                        u = xn[i] - mx
                        ws[_XMZ, i] = u
                    beta0 = (swl * G[d, k, _ix(o.g_beta0)] + w * y) / swl_w
                    G[d, k, _ix(o.g_beta0)] = beta0
                    ymz = y - beta0

                    R = int(F[d, k, _ix(o.n_reg)])
                    # old projections: z_0 = x, s_j = u_j^T z_j, z_{j+1} = z_j - p_j s_j.
                    # Loops over the R projections run to the constant n and break at R: they
                    # unroll, and the scratch indices stay constants (registers, not memory).
                    for i in range(n):
                        wm[_XRES, 0, i] = ws[_XMZ, i]
                    for j in range(n):
                        if j >= R:
                            break
                        sj = 0.0
                        for i in range(n):
                            sj += F[d, k, _ix(o.U + j * n + i)] * wm[_XRES, j, i]
                        ws[_S_OLD, j] = sj
                        if j + 1 < R:
                            for i in range(n):
                                wm[_XRES, j + 1, i] = wm[_XRES, j, i] - F[d, k, _ix(o.P + j * n + i)] * sj
                    # leave-one-out residuals with the old β
                    yres = 0.0
                    for j in range(n):
                        if j >= R:
                            break
                        yres += F[d, k, _ix(o.beta + j)] * ws[_S_OLD, j]
                        ws[_E_CV, j] = ymz - yres
                    for j in range(n):
                        if j >= R:
                            break
                        F[d, k, _ix(o.sum_w + j)] = F[d, k, _ix(o.sum_w + j)] * F[d, k, _ix(o.lam + j)] + w
                    ws[_YT, 0] = ymz
                    for j in range(1, n):
                        if j >= R:
                            break
                        ws[_YT, j] = ws[_E_CV, j - 1]

                    for j in range(n):
                        if j >= R:
                            break
                        lam = F[d, k, _ix(o.lam + j)]
                        lam_slow = 0.9 + 0.1 * lam
                        tj = ws[_YT, j]
                        sj = ws[_S_OLD, j]
                        base = o.SXresYres + j * n
                        nrm = 0.0
                        for i in range(n):
                            v = lam_slow * F[d, k, _ix(base + i)] + w * tj * wm[_XRES, j, i]
                            F[d, k, _ix(base + i)] = v
                            nrm += v * v
                        if nrm > 1e-24:
                            inv = 1.0 / np.sqrt(nrm)
                            for i in range(n):
                                F[d, k, _ix(o.U + j * n + i)] = F[d, k, _ix(base + i)] * inv
                        ss2 = lam * F[d, k, _ix(o.SSs2 + j)] + w * sj * sj
                        F[d, k, _ix(o.SSs2 + j)] = ss2
                        F[d, k, _ix(o.SSYres + j)] = lam * F[d, k, _ix(o.SSYres + j)] + w * tj * sj
                        base = o.SSXres + j * n
                        for i in range(n):
                            v = lam * F[d, k, _ix(base + i)] + w * sj * wm[_XRES, j, i]
                            F[d, k, _ix(base + i)] = v
                            F[d, k, _ix(o.P + j * n + i)] = v / ss2
                        F[d, k, _ix(o.beta + j)] = F[d, k, _ix(o.SSYres + j)] / ss2

                    # 1.a (end): the running input variance, informational (nothing reads it),
                    # computed here rather than with the means so that its divisions do not
                    # delay the ones the PLS update waits for
                    for i in range(n):
                        u = ws[_XMZ, i]
                        F[d, k, _ix(o.var_x + i)] = (swl * F[d, k, _ix(o.var_x + i)] + w * u * u) / swl_w

                    ssp = F[d, k, _ix(o.lam + R - 1)] * F[d, k, _ix(o.SSp)]
                    for j in range(n):
                        if j >= R:
                            break
                        wsj = w * ws[_S_OLD, j]
                        ssp += wsj * wsj / F[d, k, _ix(o.SSs2 + j)]
                    F[d, k, _ix(o.SSp)] = ssp

                    # new projections with the new U, P (RF->s of the reference)
                    for i in range(n):
                        ws[_Z, i] = ws[_XMZ, i]
                    for j in range(n):
                        if j >= R:
                            break
                        sj = 0.0
                        for i in range(n):
                            sj += F[d, k, _ix(o.U + j * n + i)] * ws[_Z, i]
                        ws[_S_NEW, j] = sj
                        for i in range(n):
                            ws[_Z, i] -= F[d, k, _ix(o.P + j * n + i)] * sj

                    r_eff = R if F[d, k, _ix(o.n_data + R - 1)] > two_n else R - 1
                    # e_cv of the last projection used, e_cv[r_eff - 1] (scratch indices are
                    # kept constant, so that the scratch stays in registers). r_eff == 0 (R == 1,
                    # only when n_in == 1) reads e_cv[-1] out of bounds in the reference; the
                    # natural value, the residual before any projection, is used here.
                    e_cv = ymz
                    for j in range(n):
                        if j == r_eff - 1:
                            e_cv = ws[_E_CV, j]
                    yp = 0.0
                    for j in range(n):
                        if j >= r_eff:
                            break
                        yp += F[d, k, _ix(o.beta + j)] * ws[_S_NEW, j]
                    e = ymz - yp
                    if F[d, k, _ix(o.n_data)] * (1.0 - F[d, k, _ix(o.lam)]) > 0.1:
                        F[d, k, _ix(o.sum_e2)] = F[d, k, _ix(o.lam + R - 1)] * F[d, k, _ix(o.sum_e2)] + w * e * e
                        for j in range(n):
                            if j >= R:
                                break
                            ecv = ws[_E_CV, j]
                            F[d, k, _ix(o.sum_e_cv2 + j)] = (F[d, k, _ix(o.lam + j)] * F[d, k, _ix(o.sum_e_cv2 + j)]
                                                        + w * ecv * ecv)
                    if F[d, k, _ix(o.n_data)] > two_n:
                        G[d, k, _ix(o.g_trust)] = 1.0
                    # ---- 1.c: the prediction returned by update ----
                    if G[d, k, _ix(o.g_trust)] != 0.0:
                        yp_sum += w * (yp + beta0)
                        sw += w

                    # ---- 1.d: distance metric (thesis Eq. 2.9-2.10; SPEC §Distance metric) ----
                    if update_d:
                        lam0 = F[d, k, _ix(o.lam)]
                        for i in range(n):
                            if i >= R:
                                break
                            ws[_OK, i] = 1.0 if F[d, k, _ix(o.n_data + i)] * (1.0 - lam0) > 0.1 else 0.0
                        if ws[_OK, 0] != 0.0:
                            h = 0.0
                            for i in range(n):
                                if i >= R:
                                    break
                                if ws[_OK, i] != 0.0:
                                    h += ws[_S_NEW, i] * ws[_S_NEW, i] / F[d, k, _ix(o.SSs2 + i)]
                            h *= w
                            W = F[d, k, _ix(o.sum_w)]
                            # cross-validated error of the last projection used (r_eff, but
                            # the first one when r_eff is 0)
                            E = F[d, k, _ix(o.sum_e_cv2 + max(r_eff, 1) - 1)]
                            tm = F[d, k, _ix(o.sum_e2)] / (E + 1e-10)  # transient multiplier
                            tm = tm * tm
                            tm = tm * tm
                            if tm > 1.0:
                                tm = 1.0
                            for i in range(n):
                                if i >= R:
                                    break
                                if ws[_OK, i] != 0.0:
                                    ps = ws[_S_NEW, i] / F[d, k, _ix(o.SSs2 + i)]
                                    ws[_PS, i] = ps
                                    ws[_PSE, i] = e * ps
                                else:
                                    ws[_PS, i] = 0.0
                                    ws[_PSE, i] = 0.0
                            e_cv2 = e_cv * e_cv
                            dJ1dw = -E / W + e_cv2
                            for i in range(n):
                                if i >= R:
                                    break
                                ps = ws[_PS, i]
                                dJ1dw -= (2.0 * ws[_PSE, i] * F[d, k, _ix(o.H + i)]
                                          + 2.0 * ps * ps * F[d, k, _ix(o.r + i)])
                            dJ1dw /= W
                            wW = w / W

                            ddJ1dwdw = 0.0
                            if meta:
                                sum_spse = 0.0
                                for jj in range(n):
                                    if jj >= R:
                                        break
                                    sum_spse += ws[_S_NEW, jj] * ws[_PSE, jj]
                                aux = 0.0
                                for i in range(n):
                                    if i >= R:
                                        break
                                    aux += (ws[_PSE, i] / W + ws[_PS, i] * sum_spse) * F[d, k, _ix(o.H + i)]
                                ddJ1dwdw = (2.0 * (e * e * h / w - e_cv2 / W) + E / (W * W)
                                            + 4.0 * aux) / W

                            for i in range(n):
                                ws[_DX, i] = xn[i] - G[d, k, _ix(o.g_c + i)]
                            oM = o.M
                            oD = o.g_D
                            if diag_only:
                                for m in range(n):
                                    ii = m * (n + 1)
                                    dxm = ws[_DX, m]
                                    Mnn = F[d, k, _ix(oM + ii)]
                                    dq = 2.0 * Mnn * dxm * dxm
                                    dw = dq * dwdq
                                    dJ2 = 4.0 * penalty * Mnn * G[d, k, _ix(oD + ii)]
                                    wm[_DJDM, m, m] = wW * dJ2 + dJ1dw * dw
                                    if meta:
                                        ddw = ddwdqdq * dq * dq + 2.0 * dwdq * dxm * dxm
                                        ddJ2 = 2.0 * penalty * (2.0 * G[d, k, _ix(oD + ii)]
                                                                + 4.0 * Mnn * Mnn)
                                        wm[_DDJDMDM, m, m] = (wW * ddJ2 + dJ1dw * ddw
                                                              + ddJ1dwdw * dw * dw)
                            else:
                                for nn in range(n):
                                    mdx = 0.0
                                    for i in range(nn, n):
                                        mdx += F[d, k, _ix(oM + nn * n + i)] * ws[_DX, i]
                                    for m in range(nn, n):
                                        dxm = ws[_DX, m]
                                        dq = 2.0 * dxm * mdx
                                        dw = dq * dwdq
                                        sdm = 0.0
                                        for i in range(nn, n):
                                            sdm += G[d, k, _ix(oD + i * n + m)] * F[d, k, _ix(oM + nn * n + i)]
                                        wm[_DJDM, nn, m] = wW * 4.0 * penalty * sdm + dJ1dw * dw
                                        if meta:
                                            ddw = ddwdqdq * dq * dq + 2.0 * dwdq * dxm * dxm
                                            sm2 = 0.0
                                            for i in range(nn, n):
                                                mi = F[d, k, _ix(oM + nn * n + i)]
                                                sm2 += mi * mi * (2.0 if i == m else 1.0)
                                            ddJ2 = 4.0 * penalty * (G[d, k, _ix(oD + m * n + m)] + sm2)
                                            wm[_DDJDMDM, nn, m] = (wW * ddJ2 + dJ1dw * ddw
                                                                        + ddJ1dwdw * dw * dw)

                            if meta:
                                for nn in range(n):
                                    m1 = nn + 1 if diag_only else n
                                    for m in range(nn, m1):
                                        el = nn * n + m
                                        djdm = wm[_DJDM, nn, m]
                                        aux = par[P_META_RATE] * tm * djdm * F[d, k, _ix(o.h + el)]
                                        if aux > 0.1:
                                            aux = 0.1
                                        elif aux < -0.1:
                                            aux = -0.1
                                        b = F[d, k, _ix(o.b + el)] - aux
                                        if b > 10.0:
                                            b = 10.0
                                        elif b < -10.0:
                                            b = -10.0
                                        F[d, k, _ix(o.b + el)] = b
                                        al = np.exp(b)
                                        F[d, k, _ix(o.alpha + el)] = al
                                        f = 1.0 - al * tm * wm[_DDJDMDM, nn, m]
                                        if f < 0.0:
                                            f = 0.0
                                        F[d, k, _ix(o.h + el)] = F[d, k, _ix(o.h + el)] * f - al * tm * djdm

                            # signed element-wise step limit: a step shrinking M by more than
                            # 10 % of max|M| is not taken and halves that element's α
                            maxM = 0.0
                            for nn in range(n):
                                for m in range(nn, n):
                                    v = abs(F[d, k, _ix(oM + nn * n + m)])
                                    if v > maxM:
                                        maxM = v
                            lim = 0.1 * maxM
                            for nn in range(n):
                                m1 = nn + 1 if diag_only else n
                                for m in range(nn, m1):
                                    el = nn * n + m
                                    dM = F[d, k, _ix(o.alpha + el)] * tm * wm[_DJDM, nn, m]
                                    if dM > lim:
                                        F[d, k, _ix(o.alpha + el)] *= 0.5
                                    else:
                                        F[d, k, _ix(oM + el)] -= dM
                            # D = M^T M (M upper triangular), also into the scan table
                            if diag_only and diag_d:
                                for i in range(n):
                                    v = F[d, k, _ix(oM + i * (n + 1))]
                                    v = 0.0 + v * v
                                    G[d, k, _ix(oD + i * (n + 1))] = v
                                    S[d, o.s_D + i * (n + 1), k] = v
                            else:
                                for i in range(n):
                                    for j in range(i, n):
                                        v = 0.0
                                        for kk in range(i + 1):
                                            v += F[d, k, _ix(oM + kk * n + i)] * F[d, k, _ix(oM + kk * n + j)]
                                        G[d, k, _ix(oD + i * n + j)] = v
                                        G[d, k, _ix(oD + j * n + i)] = v
                                        S[d, o.s_D + i * n + j, k] = v
                                        S[d, o.s_D + j * n + i, k] = v

                            ih = 1.0 / (1.0 - h)
                            for i in range(n):
                                if i >= R:
                                    break
                                if ws[_OK, i] != 0.0:
                                    lam = F[d, k, _ix(o.lam + i)]
                                    si = ws[_S_NEW, i]
                                    F[d, k, _ix(o.H + i)] = lam * F[d, k, _ix(o.H + i)] + w * ih * si * e_cv * tm
                                    F[d, k, _ix(o.r + i)] = (lam * F[d, k, _ix(o.r + i)]
                                                        + w * w * e_cv2 * ih * si * si * tm)
                    # ---- 1.e: add a PLS projection when it reduces the cross-validated error ----
                    if 2 <= R < n:
                        mse_r = F[d, k, _ix(o.sum_e_cv2 + R - 1)] / F[d, k, _ix(o.sum_w + R - 1)] + 1e-10
                        mse_r1 = F[d, k, _ix(o.sum_e_cv2 + R - 2)] / F[d, k, _ix(o.sum_w + R - 2)] + 1e-10
                        nd = F[d, k, _ix(o.n_data + R - 1)]
                        if (mse_r < par[P_ADD_THRESHOLD] * mse_r1 and nd > 0.99 * F[d, k, _ix(o.n_data)]
                                and nd * (1.0 - F[d, k, _ix(o.lam + R - 1)]) > 0.5):
                            for i in range(n):
                                F[d, k, _ix(o.U + R * n + i)] = 0.0
                                F[d, k, _ix(o.P + R * n + i)] = 0.0
                                F[d, k, _ix(o.SXresYres + R * n + i)] = 0.0
                                F[d, k, _ix(o.SSXres + R * n + i)] = 0.0
                            F[d, k, _ix(o.U + R * n + R)] = 1.0
                            F[d, k, _ix(o.P + R * n + R)] = 1.0
                            F[d, k, _ix(o.SSs2 + R)] = par[P_INIT_S2]
                            F[d, k, _ix(o.sum_w + R)] = 1e-10
                            F[d, k, _ix(o.lam + R)] = par[P_INIT_LAMBDA]
                            F[d, k, _ix(o.n_data + R)] = 0.0
                            F[d, k, _ix(o.beta + R)] = 0.0
                            F[d, k, _ix(o.SSYres + R)] = 0.0
                            F[d, k, _ix(o.sum_e_cv2 + R)] = 0.0
                            F[d, k, _ix(o.H + R)] = 0.0
                            F[d, k, _ix(o.r + R)] = 0.0
                            F[d, k, _ix(o.SSp)] = 0.0
                            R += 1
                            F[d, k, _ix(o.n_reg)] = R
                    # ---- 1.f: sample counts and forgetting factors ----
                    for j in range(n):
                        if j >= R:
                            break
                        lam = F[d, k, _ix(o.lam + j)]
                        F[d, k, _ix(o.n_data + j)] = F[d, k, _ix(o.n_data + j)] * lam + 1.0
                        F[d, k, _ix(o.lam + j)] = tau * lam + lam_f
                    # ---- the prediction entries of the scan table are now stale (_refresh_scan) ----
                    if not stale[d, k]:
                        stale[d, k] = 1
                        stale_rf[ns] = d * cap + k
                        ns += 1

                # SPEC §Update 2: add an RF where none is active enough, else prune an overlap
                if w_max <= w_gen:
                    tmpl = -1
                    if w_max > 0.1 * w_gen and G[d, i_max, o.g_trust] != 0.0:
                        tmpl = i_max
                    _new_rf(G, F, S, d, nrf, tmpl, o, n, xn, y, par)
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
                        if stale[d, last] and not stale[d, k_del]:
                            stale_rf[ns] = d * cap + k_del
                            ns += 1
                        stale[d, k_del] = stale[d, last]
                    stale[d, last] = 0
                    cnt[d, C_N_RFS] = last
                    cnt[d, C_N_PRUNED] += 1
                Yp[t, d] = no * (yp_sum / sw if sw > 0.0 else 0.0)
        _refresh_scan(G, F, S, stale, stale_rf, ns, o, n)
        return T

    # One on-disk cache file per n_in: numba names the file after the qualified name, and
    # its index file is written without a lock. Were all n_in in one index, two processes
    # compiling different n_in at once could leave an entry pointing at the other's kernel.
    name = (f"update_stream_n{n}_k{kernel}_d{int(diag_d)}_u{int(update_d)}"
            f"_o{int(diag_only)}_m{int(meta)}")
    update_stream.__qualname__ = name
    update_stream.__name__ = name
    compiled = njit(cache=True, error_model="numpy")(update_stream)
    with slp_vectorizer() if n >= SLP_MIN_INPUTS else contextlib.nullcontext():
        compiled.compile(UPDATE_SIGNATURE)  # or loaded from the cache
    compiled.disable_compile()
    return compiled



@njit(cache=True)
def all_finite(A) -> bool:
    """True if no NaN/inf in ``A`` (validation without a temporary array)."""
    for v in A.ravel():
        if not np.isfinite(v):
            return False
    return True


def update_work_sizes(n: int, n_out: int, cap: int) -> tuple[int, int]:
    """Lengths of the float64 and int64 work arrays ``fw``, ``iw`` of an update kernel for
    ``n`` inputs, ``n_out`` outputs and capacity ``cap``. The stale flags in ``iw`` (entries
    ``cap`` to ``(n_out + 1) cap``) must start at zero, and the kernel leaves them so."""
    return _update_work_f(n, cap), _update_work_i(n_out, cap)


@njit(cache=True, inline="always")
def _update_work_f(n: int, cap: int) -> int:
    # qs, the scratch of _distances and the activations (cap each per row), then the scratch
    # of one RF update (used when it is not on the stack)
    return (2 * n + 4) * cap + N_WS * n + N_WM * n * n + n


@njit(cache=True, inline="always")
def _update_work_i(n_out: int, cap: int) -> int:
    return (n_out + 1) * cap + 2 * n_out * (cap + 1)


def kernel_options(par: np.ndarray) -> tuple[int, bool, bool, bool, bool]:
    """The structural options of ``par`` in the order of :func:`update_stream_kernel`."""
    return (int(par[P_KERNEL]), bool(par[P_DIAG_D] != 0.0), bool(par[P_UPDATE_D] != 0.0),
            bool(par[P_DIAG_ONLY] != 0.0), bool(par[P_META] != 0.0))


def predict_work_size(n: int, cap: int) -> int:
    """Length of the scratch vector ``work`` of :func:`predict_one` (capacity ``cap``)."""
    return (2 * n + 5) * cap + 2 * n


_predict_work_size_nb = njit(cache=True, inline="always")(predict_work_size)


@njit(cache=True, inline="always")
def _trusted_min(qs, trust, nrf: int) -> float:
    """The smallest ``qs[k]`` of the trustworthy RFs (``trust[k]`` != 0) among the first
    ``nrf``, inf if none; NaNs never win (``v < m`` is false for them). Four running minima (RFs
    k mod 4) instead of one: the comparisons no longer wait for each other. A minimum is
    exact and does not depend on the order, and q is never -0 (a sum that starts at +0 is
    never -0), so this is the number of the sequential scan."""
    m0 = np.inf
    m1 = np.inf
    m2 = np.inf
    m3 = np.inf
    k = 0
    while k + 4 <= nrf:
        v0 = qs[k] if trust[k] != 0.0 else np.inf
        v1 = qs[k + 1] if trust[k + 1] != 0.0 else np.inf
        v2 = qs[k + 2] if trust[k + 2] != 0.0 else np.inf
        v3 = qs[k + 3] if trust[k + 3] != 0.0 else np.inf
        m0 = v0 if v0 < m0 else m0
        m1 = v1 if v1 < m1 else m1
        m2 = v2 if v2 < m2 else m2
        m3 = v3 if v3 < m3 else m3
        k += 4
    while k < nrf:
        v0 = qs[k] if trust[k] != 0.0 else np.inf
        m0 = v0 if v0 < m0 else m0
        k += 1
    m0 = m1 if m1 < m0 else m0
    m0 = m2 if m2 < m0 else m0
    return m3 if m3 < m0 else m0


SPARSE_SHARE = 0.25
"""A prediction whose contributing RFs are at most this share of all RFs gathers their entries
one RF at a time; above it, it runs over the rows of the scan table (vectorised) with zeros for
the others. Both give the same numbers, bit for bit (see ``_predict_rows``); only the speed
differs."""


@njit(cache=True, inline="always")
def _predict_rows(F, S, cnt, par, X, cutoff: float, q_cut: float, mode: int, Y, J, C,
                  work) -> None:
    """Predictions of the raw-unit rows of ``X`` into ``Y`` (t, n_out) and, by ``mode``, ``J``
    (t, n_out, n_in), ``C`` (t, n_out) or both (see :func:`predict_batch`); ``work`` is
    scratch of length :func:`predict_work_size`.

    Per output: the distances of all RFs (a vectorised loop over the scan table), then the list
    of the contributing RFs in order with their activations, then the local predictions and the
    sums (prediction, Jacobian, confidence) in that order. A non-contributing RF would add
    exact zeros to every sum, which leave a sum that starts at +0 unchanged, so the sums may run
    over the list (the entries of each RF gathered: few contributors among thousands of RFs, as
    in the raw reading of Table 4.1, where reading the whole scan table five times would bound
    the speed) or over all RFs, the others adding zeros (rows of the scan table, vectorised:
    most RFs contributing, as in the printed reading); :data:`SPARSE_SHARE` chooses. The
    numbers are the same, bit for bit.
    """
    n_out = S.shape[0]
    cap = S.shape[2] - S_PAD
    n = X.shape[1]
    o = layout_nb(n)
    kernel = int(par[P_KERNEL])
    diag_d = par[P_DIAG_D] != 0.0
    two_n = 2.0 * n
    qs = work[0:cap]
    # ŷ_k = β0 + slope·(xn - mean_x), w_k, dw_k/dq: of the contributing RFs in order (sparse),
    # or of all RFs, 0 for the non-contributing ones (dense)
    yl = work[cap:2 * cap]
    wk = work[2 * cap:3 * cap]
    dk = work[3 * cap:4 * cap]
    ik = work[4 * cap:5 * cap]  # indices of the contributing RFs (exact in float64)
    # tmp: scratch of _distances; tmp[n + i, k] = (D_k (xn - c_k))_i for a non-diagonal D
    tmp = work[5 * cap:(2 * n + 5) * cap].reshape(2 * n, cap)
    xn = work[(2 * n + 5) * cap:(2 * n + 5) * cap + n]
    z = work[(2 * n + 5) * cap + n:(2 * n + 5) * cap + 2 * n]
    for t in range(X.shape[0]):
        for i in range(n):
            xn[i] = X[t, i] / par[P_NORM_IN + i]
        for d in range(n_out):
            nrf = cnt[d, C_N_RFS]
            _distances(S, d, nrf, o, n, diag_d, xn, qs, tmp)
            trust = S[d, o.s_trust]
            q_min = _trusted_min(qs, trust, nrf)
            q_lim = q_cut
            if kernel == KERNEL_GAUSSIAN and q_min + Q_NEGLIGIBLE < q_lim:
                q_lim = q_min + Q_NEGLIGIBLE
            # the contributing RFs (trustworthy, q <= q_lim, w > cutoff), in order
            nc = 0
            for k in range(nrf):
                q = qs[k]
                if trust[k] == 0.0 or q > q_lim:
                    continue
                w, dwdq, _ = _weight(q, kernel)
                if not w > cutoff:
                    continue
                ik[nc] = k
                wk[nc] = w
                dk[nc] = dwdq
                nc += 1
            sparse = nc <= SPARSE_SHARE * nrf
            if not sparse:
                # w, dw/dq spread over all RFs, 0 for the others (in place, from the last
                # contributor: the c-th one's index is >= c), and the local predictions of all
                # RFs
                for k in range(nc, nrf):
                    wk[k] = 0.0
                    dk[k] = 0.0
                for c in range(nc - 1, -1, -1):
                    k = int(ik[c])
                    w = wk[c]
                    dwdq = dk[c]
                    wk[c] = 0.0
                    dk[c] = 0.0
                    wk[k] = w
                    dk[k] = dwdq
                b0 = S[d, o.s_beta0]
                for k in range(nrf):
                    yl[k] = b0[k]
                for i in range(n):
                    xi = xn[i]
                    sl = S[d, o.s_slope + i]
                    mx = S[d, o.s_mean_x + i]
                    for k in range(nrf):
                        yl[k] += sl[k] * (xi - mx[k])
            # the sums of the prediction (thesis Eq. 2.8), in the order of the RFs; ŷ_k summed
            # in the order of the scalar "y = β0; for i: y += slope_i (xn_i - m_i)"
            sw = 0.0
            swy = 0.0
            if sparse:
                for c in range(nc):
                    k = int(ik[c])
                    y = S[d, o.s_beta0, k]
                    for i in range(n):
                        y += S[d, o.s_slope + i, k] * (xn[i] - S[d, o.s_mean_x + i, k])
                    yl[c] = y
                    w = wk[c]
                    sw += w
                    swy += w * y
            else:
                for k in range(nrf):
                    w = wk[k]
                    sw += w
                    swy += w * yl[k]
            no = par[P_NORM_IN + n + d]
            yv = swy / sw if sw > 0.0 else 0.0
            Y[t, d] = yv * no
            if mode == 1 or mode == 3:
                # Jacobian (thesis Eq. 2.13, SPEC §Jacobian), dw_k/dx = 2 dw/dq D_k (xn - c_k):
                # per input, the sums over the contributing RFs in order ((D_k (xn - c_k))_i
                # summed as _distances sums it)
                for i in range(n):
                    sdw = 0.0
                    sj = 0.0
                    sl = S[d, o.s_slope + i]
                    dii = S[d, o.s_D + i * (n + 1)]
                    ci = S[d, o.s_c + i]
                    a = tmp[n + i]  # non-diagonal D: from _distances
                    xi = xn[i]
                    if sparse:
                        for c in range(nc):
                            k = int(ik[c])
                            ak = dii[k] * (xi - ci[k]) if diag_d else a[k]
                            gw = 2.0 * dk[c] * ak
                            sdw += gw
                            sj += yl[c] * gw + wk[c] * sl[k]
                    else:
                        # over all RFs, the others adding exact zeros (w = dw/dq = 0) -- as long
                        # as their terms are finite; a non-finite sum is therefore recomputed
                        # over the contributing RFs only
                        for k in range(nrf):
                            ak = dii[k] * (xi - ci[k]) if diag_d else a[k]
                            gw = 2.0 * dk[k] * ak
                            sdw += gw
                            sj += yl[k] * gw + wk[k] * sl[k]
                        if not (np.isfinite(sdw) and np.isfinite(sj)):
                            sdw = 0.0
                            sj = 0.0
                            for k in range(nrf):
                                if wk[k] == 0.0:  # not contributing (w > cutoff >= 0 if it is)
                                    continue
                                ak = dii[k] * (xi - ci[k]) if diag_d else a[k]
                                gw = 2.0 * dk[k] * ak
                                sdw += gw
                                sj += yl[k] * gw + wk[k] * sl[k]
                    J[t, d, i] = (sj - yv * sdw) / sw * no / par[P_NORM_IN + i] if sw > 0.0 else 0.0
            if mode == 2 or mode == 3:
                # confidence bound (SPEC §Prediction); it reads what the Jacobian's sums read
                # and writes only z, so mode 3 gives both, each the number its own mode gives
                swyy = 0.0
                sconf = 0.0
                for c in range(nc):
                    k = int(ik[c])
                    e = c if sparse else k
                    w = wk[e]
                    R = int(F[d, k, o.n_reg])
                    if F[d, k, o.n_data + R - 1] <= two_n:
                        R -= 1
                    for i in range(n):
                        z[i] = xn[i] - S[d, o.s_mean_x + i, k]
                    hs = 0.0
                    for j in range(R):
                        v = 0.0
                        for i in range(n):
                            v += F[d, k, o.U + j * n + i] * z[i]
                        hs += v * v / F[d, k, o.SSs2 + j]
                        for i in range(n):
                            z[i] -= F[d, k, o.P + j * n + i] * v
                    r1 = max(R, 1) - 1
                    sigma2 = (F[d, k, o.sum_e_cv2 + r1]
                              / (F[d, k, o.sum_w + r1] - F[d, k, o.SSp]) * (1.0 + w * hs))
                    sconf += w * sigma2
                    swyy += w * yl[e] * yl[e]
                if sw > 0.0:
                    C[t, d] = np.sqrt(abs(sconf + swyy - swy * yv)) / sw * no
                else:
                    C[t, d] = 1e20 * no


@njit(cache=True)
def predict_batch(F, S, cnt, par, X, cutoff: float, q_cut: float, mode: int):
    """Predictions of a batch ``X`` (t, n_in), raw units (SPEC §Prediction, §Jacobian).

    ``mode`` 0: prediction only (thesis Eq. 2.8); 1: also the Jacobian (Eq. 2.13); 2: also
    the confidence; 3: both (one pass over the RFs, the numbers of modes 1 and 2).
    Trustworthy RFs with ``w > cutoff`` contribute; ``q_cut`` is a distance beyond which
    ``w <= cutoff`` for sure; see also :data:`Q_NEGLIGIBLE`. Local models use the
    cached slope: ŷ_k = β0 + slope·(xn - mean_x). Returns ``(ok, Y, J, conf)``; unused outputs
    have a zero-length leading dimension; ``ok`` is False (and nothing computed) if ``X`` holds
    a NaN or inf (checked here to save a second dispatch per call).
    """
    n_out = S.shape[0]
    T = X.shape[0]
    n = X.shape[1]
    ok = all_finite(X)
    if not ok:
        T = 0
    Y = np.zeros((T, n_out))
    J = np.zeros((T if mode == 1 or mode == 3 else 0, n_out, n))
    C = np.zeros((T if mode == 2 or mode == 3 else 0, n_out))
    work = np.empty(_predict_work_size_nb(n, S.shape[2] - S_PAD))
    _predict_rows(F, S, cnt, par, X[:T], cutoff, q_cut, mode, Y, J, C, work)
    return ok, Y, J, C


@njit(cache=True)
def predict_one(S, cnt, par, x, mode: int, y, J, work) -> bool:
    """The single-sample path of ``predict`` (``mode`` 0) and ``predict_J`` (``mode`` 1) with
    the default cutoff (0): ``y`` (n_out,) and, for ``mode`` 1, ``J`` (n_out, n_in) are filled
    in place; ``work`` is scratch of length :func:`predict_work_size`. Returns False (and
    computes nothing) if ``x`` holds a NaN or inf. (No ``F``: only the confidence reads it;
    ``S`` fills its place in the call below.)"""
    for i in range(x.shape[0]):
        if not np.isfinite(x[i]):
            return False
    n_out = S.shape[0]
    n = x.shape[0]
    _predict_rows(S, S, cnt, par, x.reshape(1, n), 0.0, np.inf, mode, y.reshape(1, n_out),
                  J.reshape(1, n_out, n), y.reshape(1, n_out), work)
    return True
