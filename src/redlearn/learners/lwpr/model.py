"""Locally Weighted Projection Regression (LWPR), thesis §2.1.4, as used in §3.1.1 and §4.2.

A re-implementation, from ``tests/reference/lwpr/SPEC.md``, of the incremental algorithm of
the Edinburgh LWPR library (C core 1.2.6; Vijayakumar, D'Souza & Schaal 2005; Klanke,
Vijayakumar & Schaal 2008), the library the thesis used:

* receptive fields (RFs) ``w = exp(-q/2)``, ``q = (x - c)^T D (x - c)`` (thesis Eq. 2.6; or
  the bisquare kernel), each with a local linear model fitted by incremental PLS (Eq. 2.7);
  projections are added when they reduce the leave-one-out error;
* prediction = activation-weighted mean of the trustworthy local models (Eq. 2.8, 2.11) and its
  analytical Jacobian (Eq. 2.12-2.13);
* distance metric ``D = M^T M`` learnt by gradient descent on the leave-one-out cost with a
  penalty (Eq. 2.9-2.10), with the reference's signed element-wise α-halving and optional
  incremental delta-bar-delta meta learning; full or diagonal metric;
* a new RF at ``x`` when no RF is activated above ``w_gen`` (from a trustworthy neighbour as
  template), pruning when two RFs overlap above ``w_prune``;
* forgetting factors ``λ ← τλ + (1-τ)λ_final``; an RF is trustworthy after ``2·n_in`` samples;
* one independent set of RFs per output dimension (thesis §3.1.1: "one LWPR model for each
  dimension of ξ"): ``LWPR(n, 2)`` equals two ``LWPR(n, 1)``.

Deviations from the reference, none visible at the reference vectors' precision: for
``n_in = 1`` the reference reads ``e_cv[-1]`` out of bounds in its first updates; the residual
before any projection is used instead. Local predictions always use the slope cached after
learning (recomputed at the end of each ``update``/``partial_fit`` call for the RFs it changed;
the reference caches it after ``predict_J`` only), which differs only by rounding; RFs whose
activation is below e^-50 of the largest are left out of predictions (rounding level).

The numerical work is in :mod:`redlearn.learners.lwpr.kernels` (numba), the state layout in
:mod:`redlearn.learners.lwpr.layout`, the file format in :mod:`redlearn.learners.lwpr.io`.
``update``, ``predict`` and ``predict_J`` have a fast path for one C-contiguous float64 sample
of the exact shape (the call of a control loop's step): minimal checks and one compiled call,
with the same kernels, hence the same numbers, as the general path.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from redlearn.learners.lwpr import io as lwpr_io
from redlearn.learners.lwpr.kernels import (
    W_UPDATE_MIN,
    kernel_options,
    predict_batch,
    predict_one,
    predict_work_size,
    update_stream_kernel,
    update_work_sizes,
)
from redlearn.learners.lwpr.layout import (
    C_N_PRUNED,
    C_N_RFS,
    KERNEL_BISQUARE,
    KERNEL_GAUSSIAN,
    N_SCALAR_PARAMS,
    P_ADD_THRESHOLD,
    P_DIAG_D,
    P_DIAG_ONLY,
    P_FINAL_LAMBDA,
    P_INIT_LAMBDA,
    P_INIT_S2,
    P_KERNEL,
    P_META,
    P_META_RATE,
    P_PENALTY,
    P_Q_SKIP,
    P_TAU_LAMBDA,
    P_UPDATE_D,
    P_W_GEN,
    P_W_PRUNE,
    S_PAD,
    layout,
    scan_table,
)
from redlearn.learners.shapes import checked_xy

__all__ = ["LWPR", "DEFAULT_CUTOFF"]

Array = NDArray[np.float64]

DEFAULT_CUTOFF = 0.0
"""``predict*`` use the trustworthy RFs with activation above this. 0 reproduces the reference
(its Python binding's ``predict``/``predict_J`` use every RF with w > 0, which SPEC.md leaves
unsaid; 0.001 would deviate by ~1e-3 of the output scale)."""

_KERNELS = {"gaussian": KERNEL_GAUSSIAN, "bisquare": KERNEL_BISQUARE}
_F64 = np.dtype(np.float64)  # the fast paths test ``x.dtype is _F64`` (other float64 dtypes,
# e.g. byte-swapped ones, take the general path)
_empty = np.empty
_INITIAL_CAPACITY = 16


def _q_threshold(w_min: float, kernel: int) -> float:
    """A distance q beyond which the activation is surely below ``w_min``."""
    if not w_min > 0.0:
        return math.inf
    if kernel == KERNEL_GAUSSIAN:
        return -2.0 * math.log(w_min)
    return 4.0 * (1.0 - math.sqrt(min(w_min, 1.0)))


def _per_dim(value: ArrayLike, n: int, name: str) -> Array:
    a = np.asarray(value, dtype=np.float64)
    if a.ndim == 0:
        a = np.full(n, float(a))
    if a.shape != (n,):
        raise ValueError(f"{name} must be a scalar or a vector of length {n}, got shape {a.shape}")
    if not np.all(np.isfinite(a)) or np.any(a <= 0.0):
        raise ValueError(f"{name} must be finite and > 0, got {a}")
    return a


def _matrix(value: ArrayLike, n: int, name: str, scalar_fill: str) -> Array:
    """Scalar s -> s·I (``scalar_fill='eye'``) or s·ones; vector -> diagonal; matrix as is."""
    a = np.asarray(value, dtype=np.float64)
    if a.ndim == 0:
        a = float(a) * (np.eye(n) if scalar_fill == "eye" else np.ones((n, n)))
    elif a.ndim == 1:
        if a.shape != (n,):
            raise ValueError(f"{name} as a vector must have length {n}, got {a.shape}")
        a = np.diag(a)
    if a.shape != (n, n):
        raise ValueError(f"{name} must be a scalar, a length-{n} vector or {n}x{n}, got {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite")
    return np.ascontiguousarray(a)


def _init_metric(init_D: ArrayLike, n: int) -> tuple[Array, Array]:
    """init_D as a symmetric positive-definite n×n D and its factor M (D = MᵀM, M upper
    triangular, SPEC §Parameters)."""
    D0 = _matrix(init_D, n, "init_D", "eye")
    if not np.allclose(D0, D0.T, rtol=1e-12, atol=0.0):
        raise ValueError("init_D must be symmetric")
    try:
        L = np.linalg.cholesky(D0)
    except np.linalg.LinAlgError:
        raise ValueError("init_D must be positive definite") from None
    return D0, np.ascontiguousarray(np.triu(L.T))


class LWPR:
    """Incremental LWPR regressor with ``n_out`` independent single-output sub-models.

    Parameters (defaults = the reference library's, SPEC §Parameters): ``norm_in``/``norm_out``
    (scalar or per dimension) normalise inputs and outputs; ``init_D`` (scalar s -> s·I,
    vector -> diagonal, or a symmetric positive-definite matrix) and ``init_alpha`` (scalar s
    -> s·ones, vector -> diagonal, or matrix) initialise new RFs' metric and its learning rates;
    ``w_gen`` is the activation under which a new RF is created, ``w_prune`` the one above
    which one of two overlapping RFs is removed; ``penalty`` is γ of thesis Eq. 2.10;
    ``diag_only`` restricts learning to the diagonal of M; ``update_D`` switches metric
    learning; ``meta``/``meta_rate`` switch the IDBD learning-rate adaptation;
    ``init_lambda``/``final_lambda``/``tau_lambda`` give the forgetting-factor schedule;
    ``init_S2`` initialises the PLS statistics; ``add_threshold`` is the ratio of
    cross-validated errors under which a PLS projection is added; ``kernel`` is ``"gaussian"``
    or ``"bisquare"``.
    """

    def __init__(
        self,
        n_in: int,
        n_out: int = 1,
        *,
        norm_in: ArrayLike = 1.0,
        norm_out: ArrayLike = 1.0,
        init_D: ArrayLike = 25.0,
        init_alpha: ArrayLike = 50.0,
        w_gen: float = 0.1,
        w_prune: float = 1.0,
        penalty: float = 1e-6,
        diag_only: bool = True,
        update_D: bool = True,
        meta: bool = False,
        meta_rate: float = 250.0,
        init_lambda: float = 0.999,
        final_lambda: float = 0.99999,
        tau_lambda: float = 0.9999,
        init_S2: float = 1e-10,
        add_threshold: float = 0.5,
        kernel: str = "gaussian",
    ) -> None:
        if isinstance(n_in, bool) or not isinstance(n_in, int | np.integer) or n_in < 1:
            raise ValueError(f"n_in must be a positive integer, got {n_in!r}")
        if isinstance(n_out, bool) or not isinstance(n_out, int | np.integer) or n_out < 1:
            raise ValueError(f"n_out must be a positive integer, got {n_out!r}")
        n_in, n_out = int(n_in), int(n_out)
        if kernel not in _KERNELS:
            raise ValueError(f"kernel must be one of {sorted(_KERNELS)}, got {kernel!r}")
        scalars = {
            "w_gen": w_gen, "w_prune": w_prune, "penalty": penalty, "meta_rate": meta_rate,
            "init_lambda": init_lambda, "final_lambda": final_lambda, "tau_lambda": tau_lambda,
            "init_S2": init_S2, "add_threshold": add_threshold,
        }
        for key, v in scalars.items():
            if isinstance(v, bool) or not isinstance(v, int | float | np.integer | np.floating):
                raise ValueError(f"{key} must be a real number, got {v!r}")
            if not math.isfinite(float(v)):
                raise ValueError(f"{key} must be finite, got {v!r}")
        for key in ("init_lambda", "final_lambda", "tau_lambda"):
            if not 0.0 < float(scalars[key]) <= 1.0:
                raise ValueError(f"{key} must be in (0, 1], got {scalars[key]!r}")
        if float(init_S2) <= 0.0:
            raise ValueError(f"init_S2 must be > 0, got {init_S2!r}")
        if float(penalty) < 0.0:
            raise ValueError(f"penalty must be >= 0, got {penalty!r}")
        ni = _per_dim(norm_in, n_in, "norm_in")
        no = _per_dim(norm_out, n_out, "norm_out")
        D0, M0 = _init_metric(init_D, n_in)
        A0 = _matrix(init_alpha, n_in, "init_alpha", "ones")
        if np.any(A0 < 0.0):
            raise ValueError("init_alpha must be >= 0")

        self._n_in = n_in
        self._n_out = n_out
        self._params: dict[str, Any] = {
            "norm_in": ni.tolist(), "norm_out": no.tolist(), "init_D": D0.tolist(),
            "init_alpha": A0.tolist(), **{k: float(v) for k, v in scalars.items()},
            "diag_only": bool(diag_only), "update_D": bool(update_D), "meta": bool(meta),
            "kernel": kernel,
        }
        kcode = _KERNELS[kernel]
        # scalars, norm_in, norm_out, then init_D, init_M, init_alpha (row-major) for new RFs
        par = np.zeros(N_SCALAR_PARAMS + n_in + n_out + 3 * n_in * n_in)
        par[P_W_GEN] = w_gen
        par[P_W_PRUNE] = w_prune
        par[P_PENALTY] = penalty
        par[P_DIAG_ONLY] = float(bool(diag_only))
        par[P_UPDATE_D] = float(bool(update_D))
        par[P_META] = float(bool(meta))
        par[P_META_RATE] = meta_rate
        par[P_INIT_LAMBDA] = init_lambda
        par[P_FINAL_LAMBDA] = final_lambda
        par[P_TAU_LAMBDA] = tau_lambda
        par[P_INIT_S2] = init_S2
        par[P_ADD_THRESHOLD] = add_threshold
        par[P_KERNEL] = kcode
        # D stays diagonal iff only its diagonal is learnt and it starts diagonal
        par[P_DIAG_D] = float(bool(diag_only) and np.count_nonzero(D0 - np.diag(np.diag(D0))) == 0)
        # An RF whose activation is below every threshold that an activation is compared with
        # during an update can be skipped without changing anything (see the update kernel);
        # the relative margin of 1e-9 on q puts the activation ~1e-9 below the smallest
        # threshold, far beyond any rounding of q or of exp.
        thresholds = [W_UPDATE_MIN, 0.1 * float(w_gen), float(w_gen), float(w_prune)]
        par[P_Q_SKIP] = _q_threshold(min(thresholds), kcode) * (1.0 + 1e-9)
        par[N_SCALAR_PARAMS:N_SCALAR_PARAMS + n_in] = ni
        par[N_SCALAR_PARAMS + n_in:N_SCALAR_PARAMS + n_in + n_out] = no
        par[N_SCALAR_PARAMS + n_in + n_out:] = np.concatenate([D0.ravel(), M0.ravel(), A0.ravel()])
        self._par = par
        self._kernel_key = (n_in, *kernel_options(par))  # which compiled update kernel
        self._layout = layout(n_in)
        self._G = np.zeros((n_out, _INITIAL_CAPACITY, self._layout.g_size))
        self._F = np.zeros((n_out, _INITIAL_CAPACITY, self._layout.size))
        self._S = np.zeros((n_out, self._layout.s_size, _INITIAL_CAPACITY + S_PAD))  # scan table
        self._cnt = np.zeros((n_out, 2), dtype=np.int64)
        self._stats = np.zeros(1 + 2 * n_in)  # n_data, mean_x, var_x (raw units)
        # single-sample fast paths (update, predict, predict_J): accepted input and output shapes
        self._x_shape = (n_in,)
        self._y_shape = (n_out,)
        self._J_shape = (n_out, n_in)
        self._yp_shape = (1, n_out)
        self._J_dummy = np.empty(self._J_shape)  # J argument of predict_one when unused
        self._alloc_work(_INITIAL_CAPACITY)

    # -- properties -----------------------------------------------------------------------
    @property
    def n_in(self) -> int:
        return self._n_in

    @property
    def n_out(self) -> int:
        return self._n_out

    @property
    def n_rfs(self) -> tuple[int, ...]:
        """Number of receptive fields of each output's sub-model."""
        return tuple(int(v) for v in self._cnt[:, C_N_RFS])

    @property
    def n_pruned(self) -> tuple[int, ...]:
        """Number of receptive fields pruned so far, per output."""
        return tuple(int(v) for v in self._cnt[:, C_N_PRUNED])

    @property
    def n_data(self) -> int:
        """Number of training samples seen."""
        return int(self._stats[0])

    @property
    def params(self) -> dict[str, Any]:
        """Constructor parameters (JSON-compatible copy)."""
        return {"n_in": self._n_in, "n_out": self._n_out, **_deep_copy(self._params)}

    def set_init_D(self, init_D: ArrayLike) -> None:
        """The metric D of the receptive fields created from now on (the reference library's
        setter of init_D); the existing fields keep theirs. §6.1.1 refines the inverse
        dynamics along the trajectory with init_D 5 after a random bootstrap with 0.1. A model
        whose metrics are all diagonal (diag_only and a diagonal init_D) only takes a diagonal
        one, since its kernels assume it."""
        n = self._n_in
        D0, M0 = _init_metric(init_D, n)
        if self._par[P_DIAG_D] != 0.0 and np.count_nonzero(D0 - np.diag(np.diag(D0))):
            raise ValueError("this model's metrics are diagonal: init_D must be diagonal too")
        start = N_SCALAR_PARAMS + n + self._n_out
        self._par[start:start + 2 * n * n] = np.concatenate([D0.ravel(), M0.ravel()])
        self._params["init_D"] = D0.tolist()

    def set_w_gen(self, w_gen: float) -> None:
        """The activation under which a sample creates a new receptive field, from now on
        (``w_gen``; the reference library reads it at every update): a higher value adds
        fields wherever the nearest one's weight is below it (chapter 6's reading of the
        refinement along the task, issue 26). The skip threshold of the update kernel follows
        (see the constructor)."""
        if isinstance(w_gen, bool) or not isinstance(w_gen, int | float | np.integer
                                                     | np.floating):
            raise ValueError(f"w_gen must be a real number, got {w_gen!r}")
        w = float(w_gen)
        if not (math.isfinite(w) and 0.0 < w < 1.0):
            raise ValueError(f"w_gen must be in (0, 1), got {w_gen!r}")
        par = self._par
        par[P_W_GEN] = w
        thresholds = [W_UPDATE_MIN, 0.1 * w, w, float(par[P_W_PRUNE])]
        par[P_Q_SKIP] = _q_threshold(min(thresholds), int(par[P_KERNEL])) * (1.0 + 1e-9)
        self._params["w_gen"] = w

    def receptive_fields(self, dim: int = 0) -> dict[str, Array]:
        """Copies of the main RF quantities of output ``dim``: centres (raw input units),
        D (normalised units), mean_x (raw), n_reg, trustworthy, beta0 (raw output units)."""
        if not 0 <= dim < self._n_out:
            raise ValueError(f"dim must be in [0, {self._n_out}), got {dim}")
        o, n, k = self._layout, self._n_in, self._cnt[dim, C_N_RFS]
        g = self._G[dim, :k]
        ni = self._par[N_SCALAR_PARAMS:N_SCALAR_PARAMS + n]
        return {
            "centre": g[:, o.g_c:o.g_c + n] * ni,
            "D": g[:, o.g_D:o.g_D + n * n].reshape(k, n, n).copy(),
            "mean_x": g[:, o.g_mean_x:o.g_mean_x + n] * ni,
            "n_reg": self._F[dim, :k, o.n_reg].astype(np.int64),
            "trustworthy": g[:, o.g_trust] != 0.0,
            "beta0": g[:, o.g_beta0] * self._par[N_SCALAR_PARAMS + n + dim],
        }

    # -- learning ---------------------------------------------------------------------------
    def _check_xy(self, X: ArrayLike, Y: ArrayLike, single: bool) -> tuple[Array, Array]:
        """Shapes checked, as C-contiguous float64 2-D arrays; finiteness is checked by the
        kernel (which learns nothing from a stream holding a NaN or inf)."""
        return checked_xy(X, Y, self._n_in, self._n_out, single)

    def _grow(self) -> None:
        n_out, cap, size = self._F.shape
        F = np.zeros((n_out, 2 * cap, size))
        F[:, :cap] = self._F
        G = np.zeros((n_out, 2 * cap, self._G.shape[2]))
        G[:, :cap] = self._G
        S = np.zeros((n_out, self._S.shape[1], 2 * cap + S_PAD))
        S[:, :, :cap] = self._S[:, :, :cap]
        self._F, self._G, self._S = F, G, S
        self._alloc_work(2 * cap)

    def _alloc_work(self, cap: int) -> None:
        """Scratch of the kernels for capacity ``cap``: ``predict_one``'s, and the update
        kernel's float and int work arrays (the int one all zero, as the kernel needs)."""
        self._work = np.empty(predict_work_size(self._n_in, cap))
        nf, ni = update_work_sizes(self._n_in, self._n_out, cap)
        self._uw_f = np.empty(nf)
        self._uw_i = np.zeros(ni, dtype=np.int64)

    def _set_state(self, G: Array, F: Array, counts: Array, pruned: Array, stats: Array) -> None:
        """Install RF records (e.g. loaded from a file) and rebuild the derived scan table."""
        self._G, self._F = G, F
        self._cnt[:, C_N_RFS] = counts
        self._cnt[:, C_N_PRUNED] = pruned
        self._stats[:] = stats
        self._S = scan_table(G, counts, self._n_in)
        self._alloc_work(G.shape[1])

    def _learn(self, X: Array, Y: Array, Yp: Array) -> Array:
        """Learn the rows of the 2-D arrays ``X``, ``Y``; ``Yp`` receives what each update
        returns. Raises ValueError (model unchanged) if ``X`` or ``Y`` is not finite."""
        update_stream = update_stream_kernel(*self._kernel_key)
        start = 0
        while True:
            start = update_stream(self._G, self._F, self._S, self._cnt, self._par, self._stats,
                                  X, Y, Yp, start, self._uw_f, self._uw_i)
            if start >= X.shape[0]:
                return Yp
            if start == -2:
                raise RuntimeError("internal error: LWPR inputs or parameters do not match "
                                   "the compiled update kernel")
            if start < 0:
                raise ValueError("inputs and outputs must be finite (no NaN or inf)")
            self._grow()

    def update(self, x: ArrayLike, y: ArrayLike) -> Array:
        """Learn one sample; return the prediction the reference's ``update`` returns, shape
        (n_out,): the post-update weighted prediction of the trustworthy updated RFs."""
        # Fast path (a control loop calls this once per step): float64 arrays of the exact
        # shapes skip the conversions of _check_xy; the kernel checks finiteness.
        if (type(x) is np.ndarray and type(y) is np.ndarray and x.shape == self._x_shape
                and y.shape == self._y_shape and x.dtype is _F64 and y.dtype is _F64
                and x.flags.c_contiguous and y.flags.c_contiguous):
            X, Y = x[None], y[None]
        else:
            X, Y = self._check_xy(x, y, single=True)
        return self._learn(X, Y, np.empty(self._yp_shape))[0]

    def partial_fit(self, X: ArrayLike, Y: ArrayLike) -> LWPR:
        """Learn the samples ``X`` (t, n_in), ``Y`` (t, n_out) in order (one compiled loop)."""
        X, Y = self._check_xy(X, Y, single=False)
        if X.shape[0]:
            self._learn(X, Y, np.empty_like(Y))
        return self

    # -- prediction -------------------------------------------------------------------------
    def _predict(self, X: ArrayLike, cutoff: float, mode: int) -> tuple[bool, Array, Array, Array]:
        X = np.asarray(X, dtype=np.float64)
        single = X.ndim == 1
        if single:
            if X.shape != (self._n_in,):
                raise ValueError(f"x must have shape ({self._n_in},), got {X.shape}")
            X = X.reshape(1, -1)
        elif X.ndim != 2 or X.shape[1] != self._n_in:
            raise ValueError(f"X must have shape ({self._n_in},) or (t, {self._n_in}), "
                             f"got {X.shape}")
        if not X.flags.c_contiguous:
            X = np.ascontiguousarray(X)
        if cutoff == DEFAULT_CUTOFF:
            q_cut = math.inf  # cutoff 0: every RF with w > 0 (see kernels.Q_NEGLIGIBLE)
        else:
            if not (math.isfinite(cutoff) and cutoff >= 0.0):
                raise ValueError(f"cutoff must be finite and >= 0, got {cutoff!r}")
            q_cut = _q_threshold(0.5 * cutoff, int(self._par[P_KERNEL]))
        ok, Yh, J, C = predict_batch(self._F, self._S, self._cnt, self._par, X, cutoff, q_cut,
                                     mode)
        if not ok:
            raise ValueError("inputs must be finite (no NaN or inf)")
        return single, Yh, J, C

    def _fast_single(self, X: Any, cutoff: float) -> bool:
        """Whether ``X`` can take the single-sample fast path: one C-contiguous float64 sample
        of the right shape and the default cutoff."""
        return (type(X) is np.ndarray and X.shape == self._x_shape and X.dtype is _F64
                and cutoff == DEFAULT_CUTOFF and X.flags.c_contiguous)

    def predict(self, X: ArrayLike, *, cutoff: float = DEFAULT_CUTOFF) -> Array:
        """Prediction (thesis Eq. 2.8): (n_out,) for one sample, (t, n_out) for a batch."""
        if self._fast_single(X, cutoff):  # same kernel as the batch, one compiled call
            y = _empty(self._y_shape)
            if predict_one(self._S, self._cnt, self._par, X, 0, y, self._J_dummy, self._work):
                return y
        single, Yh, _, _ = self._predict(X, cutoff, 0)
        return Yh[0] if single else Yh

    def predict_J(self, X: ArrayLike, *, cutoff: float = DEFAULT_CUTOFF) -> tuple[Array, Array]:
        """Prediction and Jacobian dy/dx in raw units (thesis Eq. 2.13).

        One sample: ``(y (n_out,), J (n_out, n_in))``; a batch: ``((t, n_out), (t, n_out, n_in))``.
        """
        # Fast path (the control loop calls this once per step): the checks of _fast_single,
        # fresh outputs, one compiled call (which also checks finiteness); same kernel as the
        # batch path. A non-finite sample falls through to the general path, which raises.
        if (type(X) is np.ndarray and X.shape == self._x_shape and X.dtype is _F64
                and cutoff == DEFAULT_CUTOFF and X.flags.c_contiguous):
            y = _empty(self._y_shape)
            J = _empty(self._J_shape)
            if predict_one(self._S, self._cnt, self._par, X, 1, y, J, self._work):
                return y, J
        single, Yh, J, _ = self._predict(X, cutoff, 1)
        return (Yh[0], J[0]) if single else (Yh, J)

    def predict_conf(self, X: ArrayLike, *, cutoff: float = DEFAULT_CUTOFF) -> tuple[Array, Array]:
        """Prediction and its confidence bound as the reference computes it (SPEC §Prediction);
        the confidence is 1e20·norm_out where no RF is active."""
        single, Yh, _, C = self._predict(X, cutoff, 2)
        return (Yh[0], C[0]) if single else (Yh, C)

    def predict_J_conf(self, X: ArrayLike, *, cutoff: float = DEFAULT_CUTOFF
                       ) -> tuple[Array, Array, Array]:
        """:meth:`predict_J` and :meth:`predict_conf` in one pass over the receptive fields:
        ``(y, J, conf)``, each the numbers its own method gives, bit for bit."""
        single, Yh, J, C = self._predict(X, cutoff, 3)
        return (Yh[0], J[0], C[0]) if single else (Yh, J, C)

    # -- persistence ------------------------------------------------------------------------
    def save(self, path: str | Path) -> None:
        """Save to ``path`` (``.npz``, no pickle; see :mod:`redlearn.learners.lwpr.io`)."""
        lwpr_io.save(self, path)

    @classmethod
    def load(cls, path: str | Path) -> LWPR:
        """Load a model written by :meth:`save`; a bad or foreign file raises ValueError."""
        return lwpr_io.load(cls, path)

    def __repr__(self) -> str:
        return f"LWPR(n_in={self._n_in}, n_out={self._n_out}, n_rfs={self.n_rfs})"


def _deep_copy(d: dict[str, Any]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, v in d.items():
        if isinstance(v, list):
            v = [list(r) if isinstance(r, Sequence) else r for r in v]
        out[k] = v
    return out
