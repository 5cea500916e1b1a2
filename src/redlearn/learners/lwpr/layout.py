"""Memory layout of the LWPR state (see :mod:`redlearn.learners.lwpr`).

Every receptive field (RF) of every output's sub-model is stored as two flat ``float64``
records, in two contiguous arrays of shape ``(n_out, capacity, size)``:

* ``G`` ("geometry"): what every RF scan reads — centre ``c``, trustworthy flag, metric ``D`` —
  and what a prediction needs from a contributing RF: ``beta0``, ``mean_x`` and the cached
  slope of the local linear model. Small records keep the scans over all RFs cache resident.
* ``F`` (learning statistics): everything else, touched only when an RF is updated (or for the
  confidence of a prediction).

The compiled kernels thus get a handful of array arguments instead of thirty (numba's
per-argument dispatch cost dominates a single ``predict_J`` call). Capacity doubles when an
output's RF count reaches it (SPEC.md: the reference has no RF limit).

A third array, the scan table ``S`` of shape ``(n_out, s_size, capacity + S_PAD)``, repeats
what the distance and the local prediction of every RF need — centre, D, trustworthy flag,
beta0, mean_x and slope — with one row per value and the RFs along each row
(``S[d, s_c + i, k]`` is ``c_i`` of RF ``k``), so that the loops over all RFs run over
contiguous rows (vectorised). It is derived data (kept equal to the ``G`` entries by the
kernels, rebuilt by :func:`scan_table` after loading).

Matrices are row-major ``n_in x n_in`` blocks. The PLS matrices ``U``, ``P``, ``SXresYres`` and
``SSXres`` hold projection direction ``j`` in row ``j`` (only the first ``n_reg`` rows are used).

The scalar parameters are packed into one vector ``par`` (indices ``P_*``) followed by
``norm_in`` (n_in values) and ``norm_out`` (n_out values).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

# -- scalar parameter vector ------------------------------------------------------------------
P_W_GEN = 0
P_W_PRUNE = 1
P_PENALTY = 2
P_DIAG_ONLY = 3
P_UPDATE_D = 4
P_META = 5
P_META_RATE = 6
P_INIT_LAMBDA = 7
P_FINAL_LAMBDA = 8
P_TAU_LAMBDA = 9
P_INIT_S2 = 10
P_ADD_THRESHOLD = 11
P_KERNEL = 12  # 0 Gaussian, 1 BiSquare
P_DIAG_D = 13  # 1 if every D stays diagonal (diag_only and diagonal init_D): cheaper distance
P_Q_SKIP = 14  # RFs with q > this cannot influence an update (see the update kernel)
P_NORM_IN = 15  # first of n_in values, then n_out values of norm_out
N_SCALAR_PARAMS = 15

KERNEL_GAUSSIAN = 0
KERNEL_BISQUARE = 1

S_PAD = 8
"""Extra columns of the scan table beyond the capacity: with a power-of-two capacity, rows an
exact multiple of 4 KiB apart would compete for the same L1 cache sets."""

# -- per-output counters (int64 array of shape (n_out, 2)) ------------------------------------
C_N_RFS = 0
C_N_PRUNED = 1


class Layout(NamedTuple):
    """Offsets of the fields in the G record (``g_*``) and the F record (the others)."""

    g_c: int  # centre (n), normalised input units
    g_trust: int  # 1.0 once the RF has seen 2·n_in samples
    g_D: int  # distance metric D = M^T M (n*n)
    g_beta0: int  # offset of the local model
    g_mean_x: int  # weighted input mean (n)
    g_slope: int  # cached slope of the local model (n), valid when trustworthy
    g_size: int
    M: int  # upper-triangular Cholesky factor of D (n*n)
    alpha: int  # learning rates of M (n*n)
    b: int  # log learning rates, meta learning (n*n)
    h: int  # IDBD memory traces, meta learning (n*n)
    var_x: int  # weighted input variance (n), informational
    U: int  # PLS projection directions, row j = u_j (n*n)
    P: int  # PLS input loadings, row j = p_j (n*n)
    SXresYres: int  # row j: sufficient statistic for u_j (n*n)
    SSXres: int  # row j: sufficient statistic for p_j (n*n)
    beta: int  # PLS regression coefficients (n)
    SSs2: int  # (n)
    SSYres: int  # (n)
    sum_w: int  # (n)
    n_data: int  # (n)
    lam: int  # forgetting factors (n)
    sum_e_cv2: int  # (n)
    H: int  # (n)
    r: int  # (n)
    sum_e2: int  # scalar
    SSp: int  # scalar
    n_reg: int  # scalar (integer value)
    size: int  # F record length
    s_c: int  # scan table rows: centre (n)
    s_D: int  # D (n*n, row-major)
    s_trust: int  # trustworthy flag
    s_beta0: int  # beta0
    s_mean_x: int  # mean_x (n)
    s_slope: int  # slope (n)
    s_size: int  # number of rows of the scan table


# (name, record, kind) of every stored field: kind "m" n×n, "v" n, "s" scalar
FIELDS: tuple[tuple[str, str, str], ...] = (
    ("c", "G", "v"), ("trustworthy", "G", "s"), ("D", "G", "m"), ("beta0", "G", "s"),
    ("mean_x", "G", "v"), ("slope", "G", "v"),
    ("M", "F", "m"), ("alpha", "F", "m"), ("b", "F", "m"), ("h", "F", "m"), ("var_x", "F", "v"),
    ("U", "F", "m"), ("P", "F", "m"), ("SXresYres", "F", "m"), ("SSXres", "F", "m"),
    ("beta", "F", "v"), ("SSs2", "F", "v"), ("SSYres", "F", "v"), ("sum_w", "F", "v"),
    ("n_data", "F", "v"), ("lam", "F", "v"), ("sum_e_cv2", "F", "v"), ("H", "F", "v"),
    ("r", "F", "v"), ("sum_e2", "F", "s"), ("SSp", "F", "s"), ("n_reg", "F", "s"),
)


def field_offset(lay: Layout, name: str) -> int:
    """Offset of a :data:`FIELDS` name in its record."""
    g = {"c": lay.g_c, "trustworthy": lay.g_trust, "D": lay.g_D, "beta0": lay.g_beta0,
         "mean_x": lay.g_mean_x, "slope": lay.g_slope}
    return g[name] if name in g else getattr(lay, name)


def _layout(n: int) -> Layout:
    n2 = n * n
    g_c = 0
    g_trust = g_c + n
    g_D = g_trust + 1
    g_beta0 = g_D + n2
    g_mean_x = g_beta0 + 1
    g_slope = g_mean_x + n
    g_size = g_slope + n
    # the fields an update reads most first: byte offsets below 128 fit in one byte of the
    # x86 instructions that address them (~2 % faster updates; the file format is by name)
    lam = 0
    n_data = lam + n
    sum_w = n_data + n
    SSs2 = sum_w + n
    sum_e_cv2 = SSs2 + n
    n_reg = sum_e_cv2 + n
    beta = n_reg + 1
    SSYres = beta + n
    H = SSYres + n
    r = H + n
    sum_e2 = r + n
    SSp = sum_e2 + 1
    var_x = SSp + 1
    U = var_x + n
    P = U + n2
    SXresYres = P + n2
    SSXres = SXresYres + n2
    M = SSXres + n2
    alpha = M + n2
    b = alpha + n2
    h = b + n2
    size = h + n2
    s_c = 0
    s_D = s_c + n
    s_trust = s_D + n2
    s_beta0 = s_trust + 1
    s_mean_x = s_beta0 + 1
    s_slope = s_mean_x + n
    s_size = s_slope + n
    return Layout(
        g_c, g_trust, g_D, g_beta0, g_mean_x, g_slope, g_size,
        M, alpha, b, h, var_x, U, P, SXresYres, SSXres, beta, SSs2, SSYres, sum_w, n_data, lam,
        sum_e_cv2, H, r, sum_e2, SSp, n_reg, size, s_c, s_D, s_trust, s_beta0, s_mean_x, s_slope,
        s_size,
    )


layout = _layout
"""Python view of the layout (same function as the compiled one)."""

layout_nb = njit(cache=False)(_layout)
"""Compiled layout, called at the top of each kernel. Not cached on disk: the update kernels
call it with ``n_in`` a literal, one specialisation per value, and numba writes the entries of
one cache index without a lock (concurrent processes could mix them up); it compiles in a
fraction of a second, and only when a kernel that calls it is compiled, not loaded."""


def scan_table(G: np.ndarray, counts: np.ndarray, n: int) -> np.ndarray:
    """The scan table ``S`` (see the module docstring) of the records ``G`` (n_out, cap, g_size)
    whose first ``counts[d]`` RFs of each output ``d`` are in use."""
    lay = _layout(n)
    n_out, cap, _ = G.shape
    S = np.zeros((n_out, lay.s_size, cap + S_PAD))
    for d in range(n_out):
        k = int(counts[d])
        g = G[d, :k]
        S[d, lay.s_c:lay.s_c + n, :k] = g[:, lay.g_c:lay.g_c + n].T
        S[d, lay.s_D:lay.s_D + n * n, :k] = g[:, lay.g_D:lay.g_D + n * n].T
        S[d, lay.s_trust, :k] = g[:, lay.g_trust]
        S[d, lay.s_beta0, :k] = g[:, lay.g_beta0]
        S[d, lay.s_mean_x:lay.s_mean_x + n, :k] = g[:, lay.g_mean_x:lay.g_mean_x + n].T
        S[d, lay.s_slope:lay.s_slope + n, :k] = g[:, lay.g_slope:lay.g_slope + n].T
    return S
