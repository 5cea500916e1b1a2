"""Incremental Sparse Spectrum Gaussian Process Regression (I-SSGPR).

Gijsberts & Metta 2013, "Real-time model learning using Incremental Sparse Spectrum Gaussian
Process Regression", Neural Networks 41:59-69 ("G&M"), after Lázaro-Gredilla et al. 2010 and
the random Fourier features of Rahimi & Recht 2007 ("R&R"). Not a learner of the thesis
(Salaün 2010); it sits beside LWPR and XCSF behind the same estimator API.

Model. The raw input x (n_in,) is encoded as u (``encoding="raw"``: every input standardised;
``"sincos"``: the inputs of ``angle_dims`` replaced by (sin x, cos x), the others standardised),
and the standardised outputs (y - μ_y)/s_y are modelled as Wᵀφ(u) with the D = ``n_features``
random Fourier features of an ARD Gaussian kernel (G&M; R&R §3, Algorithm 1):

    φ(u) = σ_f/√m [cos(Ωu), sin(Ωu)],  m = D/2 frequencies, rows of Ω ~ N(0, diag(1/ℓ²)),

so that φ(u)ᵀφ(u') ≈ σ_f² exp(-½ |(u - u')/ℓ|²). Ω = Ω₀ diag(1/ℓ) with Ω₀ ~ N(0, I) drawn at
construction from ``numpy.random.default_rng(seed)``. The weights are the posterior mean of
Bayesian linear regression on φ, i.e. the regularised least-squares solution (G&M's SSGPR)

    A W = b,  A = Σ_t β^{T-t} φ_tφ_tᵀ + (prior),  b = Σ_t β^{T-t} φ_t y_tᵀ,  λ = σ_n²,

with the prior λI at the start (the GP prior on the weights is N(0, I) with this scaling of φ).
One upper-triangular Cholesky factor R (A = RᵀR) serves all outputs. Each sample is one rank-1
update of R by Givens rotations and two triangular solves for A⁻¹φ, O(D²), after which W is
current: W ← W + A⁻¹φ (y - Wᵀφ)ᵀ (G&M's I-SSGPR). The compiled kernels and the details are in
:mod:`redlearn.learners.ssgpr.kernels`.

Forgetting. With β < 1 (``forgetting``), A ← βA + φφᵀ and b ← βb + φyᵀ, and the prior λI would
decay as β^t: in directions the data stop exciting, A goes singular and RLS "winds up" (the
first sample in such a direction then gets an unbounded gain). The prior is kept alive by a
cyclic refresh: at each step, after the data update, c e_k e_kᵀ with c = D(1-β)λ and
k = t mod D is added to A (a rank-1 update starting at row k), with the matching correction of
W (see :func:`~redlearn.learners.ssgpr.kernels.update_stream`), so that exactly

    A_T = β^T λI + Σ_t β^{T-t} (φ_tφ_tᵀ + c e_{k_t}e_{k_t}ᵀ).

Each diagonal entry gets c every D steps; in the steady state its prior part cycles around a
mean of c/(D(1-β)) = λ, between c β^{D-1}/(1-β^D) and c/(1-β^D), so A stays ≥ that times I
(whatever the data) and the weights stay bounded; the refresh costs about a third of a data
update more (the rotation starts at row k) and one more right-hand side in the solves. β = 1
needs no refresh (c = 0) and skips it.

Hyperparameters and warm-up. The first ``warmup`` samples are buffered (not learnt). When the
buffer is full (or at :meth:`finish_warmup`): the inputs' and outputs' means and standard
deviations are computed on it (those not given), then the length scales ℓ (one per raw input;
an angle's sin and cos share it), σ_f and σ_n that are not given are fitted by maximising the
exact GP marginal likelihood of at most ``fit_samples`` evenly spaced samples of the buffer
(:mod:`redlearn.learners.ssgpr.hyper`; one set for all outputs, σ_n ≥ ``noise_floor`` σ_f),
and then the whole buffer is learnt, in order, by the RLS. ``warmup=0`` starts learning at once:
ℓ, σ_f, σ_n must then be given, and the scaling defaults to mean 0, std 1 where not given.
Until the warm-up ends, predictions are the mean of the outputs buffered so far (the
``output_mean`` if given and nothing is buffered, else 0) and the Jacobian is zero: the
prior mean of the GP. ℓ is in units of the encoded input (standardised inputs, or sin/cos);
σ_f, σ_n in units of the standardised outputs. :attr:`params` holds the fitted values in place
of the None that asked for them, so ``SSGPR(**params)`` rebuilds the same model without a fit.
The call that ends the warm-up takes the time of the fit (O(n³) per L-BFGS step: ~3 s for the
default 1,000 samples of 9 inputs on one core) and of learning the buffer.

``update``, ``predict`` and ``predict_J`` have a fast path for one C-contiguous float64 sample
of the exact shape (the call of a control loop's step), with the same kernels, hence the same
numbers, as the general path.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from redlearn.learners.shapes import checked_xy
from redlearn.learners.ssgpr import io as ssgpr_io
from redlearn.learners.ssgpr.hyper import fit_hyperparameters
from redlearn.learners.ssgpr.kernels import (
    ANGLE,
    C_N_RLS,
    LINEAR,
    N_CNT,
    N_PAR,
    P_AMP,
    P_REFRESH,
    P_SQRT_BETA,
    features_batch,
    predict_batch,
    update_stream,
    work_size,
)

__all__ = ["SSGPR", "ENCODINGS"]

Array = NDArray[np.float64]

ENCODINGS = ("raw", "sincos")
_F64 = np.dtype(np.float64)
_empty = np.empty
_STD_MIN = 1e-12  # a standard deviation below this (relative to the mean) is taken as 1
MAX_FLOOR = 1.0  # noise_floor < this (σ_n/σ_f)


def _positive_int(v: Any, name: str, minimum: int = 1) -> int:
    if isinstance(v, bool) or not isinstance(v, int | np.integer) or v < minimum:
        raise ValueError(f"{name} must be an integer >= {minimum}, got {v!r}")
    return int(v)


def _positive(v: Any, name: str) -> float | None:
    if v is None:
        return None
    if isinstance(v, bool) or not isinstance(v, int | float | np.integer | np.floating):
        raise ValueError(f"{name} must be a real number or None, got {v!r}")
    if not (math.isfinite(float(v)) and float(v) > 0.0):
        raise ValueError(f"{name} must be finite and > 0, got {v!r}")
    return float(v)


def _vector(v: Any, n: int, name: str, positive: bool) -> Array | None:
    """None, or a scalar/length-n vector as a finite (and > 0 if ``positive``) array (n,)."""
    if v is None:
        return None
    try:
        a = np.asarray(v, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a scalar or a vector of length {n}, got {v!r}") from None
    if a.ndim == 0:
        a = np.full(n, float(a))
    if a.shape != (n,):
        raise ValueError(f"{name} must be a scalar or a vector of length {n}, got shape {a.shape}")
    if not np.all(np.isfinite(a)) or (positive and np.any(a <= 0.0)):
        raise ValueError(f"{name} must be finite{' and > 0' if positive else ''}, got {a}")
    return a


def _std(a: Array, axis: int = 0) -> Array:
    """Standard deviations, with 1 where a column is (numerically) constant."""
    s = a.std(axis=axis)
    m = np.abs(a.mean(axis=axis))
    return np.where(s > _STD_MIN * (1.0 + m), s, 1.0)


class SSGPR:
    """Incremental sparse spectrum GP regressor (I-SSGPR), ``n_in`` inputs, ``n_out`` outputs.

    Parameters: ``n_features`` D (even: D/2 frequencies, each a cos and a sin feature; the cost
    of an update is O(D²)); ``length_scale`` ℓ (scalar or one per raw input), ``signal_std``
    σ_f and ``noise_std`` σ_n (None: fitted at the end of the warm-up, see the module
    docstring); ``forgetting`` β ∈ (0, 1]; ``encoding`` ``"raw"`` or ``"sincos"`` with
    ``angle_dims`` (the raw inputs taken as angles, sincos only); ``warmup`` samples buffered
    before learning (0: learn at once, ℓ, σ_f, σ_n needed); ``fit_samples`` the largest block
    the marginal likelihood is computed on (O(n³) per L-BFGS step, ``fit_maxiter`` steps at
    most); ``noise_floor`` the smallest fitted σ_n/σ_f; ``input_mean``/``input_std`` (n_in)
    and ``output_mean``/``output_std`` (n_out) the standardisation (None: from the warm-up
    buffer; an angle's entries are unused); ``seed`` the frequencies' random generator seed.
    """

    def __init__(
        self,
        n_in: int,
        n_out: int = 1,
        *,
        n_features: int = 500,
        length_scale: ArrayLike | None = None,
        signal_std: float | None = None,
        noise_std: float | None = None,
        forgetting: float = 1.0,
        encoding: str = "raw",
        angle_dims: Sequence[int] | None = None,
        warmup: int = 1000,
        fit_samples: int = 1000,
        fit_maxiter: int = 200,
        noise_floor: float = 1e-3,
        input_mean: ArrayLike | None = None,
        input_std: ArrayLike | None = None,
        output_mean: ArrayLike | None = None,
        output_std: ArrayLike | None = None,
        seed: int = 0,
    ) -> None:
        n_in = _positive_int(n_in, "n_in")
        n_out = _positive_int(n_out, "n_out")
        D = _positive_int(n_features, "n_features", 2)
        if D % 2:
            raise ValueError(f"n_features must be even (a cos and a sin per frequency), got {D}")
        ell = _vector(length_scale, n_in, "length_scale", positive=True)
        sf = _positive(signal_std, "signal_std")
        sn = _positive(noise_std, "noise_std")
        if isinstance(forgetting, bool) or not isinstance(forgetting, int | float | np.integer
                                                          | np.floating):
            raise ValueError(f"forgetting must be a real number, got {forgetting!r}")
        beta = float(forgetting)
        if not 0.0 < beta <= 1.0:
            raise ValueError(f"forgetting must be in (0, 1], got {forgetting!r}")
        if encoding not in ENCODINGS:
            raise ValueError(f"encoding must be one of {ENCODINGS}, got {encoding!r}")
        if angle_dims is not None:
            try:
                angle_dims = list(angle_dims)
            except TypeError:
                raise ValueError(f"angle_dims must be a sequence of input indices, got "
                                 f"{angle_dims!r}") from None
        if encoding == "raw":
            if angle_dims:
                raise ValueError("angle_dims is only used with encoding='sincos' "
                                 f"(got {angle_dims!r} with encoding='raw')")
            angles: tuple[int, ...] = ()
        else:
            if not angle_dims:
                raise ValueError("encoding='sincos' needs angle_dims, the inputs that are angles")
            angles = tuple(sorted(_positive_int(a, "angle_dims entry", 0) for a in angle_dims))
            if len(set(angles)) != len(angles) or angles[-1] >= n_in:
                raise ValueError(f"angle_dims must be distinct indices in [0, {n_in}), "
                                 f"got {angle_dims!r}")
        warmup = _positive_int(warmup, "warmup", 0)
        fit_samples = _positive_int(fit_samples, "fit_samples", 2)
        fit_maxiter = _positive_int(fit_maxiter, "fit_maxiter", 1)
        floor = _positive(noise_floor, "noise_floor")
        if floor is None or floor >= MAX_FLOOR:
            raise ValueError(f"noise_floor must be in (0, {MAX_FLOOR}), got {noise_floor!r}")
        xm = _vector(input_mean, n_in, "input_mean", positive=False)
        xs = _vector(input_std, n_in, "input_std", positive=True)
        ym = _vector(output_mean, n_out, "output_mean", positive=False)
        ys = _vector(output_std, n_out, "output_std", positive=True)
        if warmup == 0 and (ell is None or sf is None or sn is None):
            raise ValueError("warmup=0 learns from the first sample: length_scale, signal_std "
                             "and noise_std must be given")
        if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
            raise ValueError(f"seed must be a non-negative integer, got {seed!r}")

        self._n_in, self._n_out, self._D = n_in, n_out, D
        m = D // 2
        code = np.full(n_in, LINEAR, dtype=np.int64)
        code[list(angles)] = ANGLE
        pos = np.zeros(n_in, dtype=np.int64)
        pos[1:] = np.cumsum(np.where(code == ANGLE, 2, 1))[:-1]
        n_u = int(pos[-1] + (2 if code[-1] == ANGLE else 1))
        self._code, self._pos, self._n_u = code, pos, n_u
        self._groups = np.repeat(np.arange(n_in), np.where(code == ANGLE, 2, 1))  # u col -> input
        self._params: dict[str, Any] = {
            "n_features": D, "length_scale": None if ell is None else ell.tolist(),
            "signal_std": sf, "noise_std": sn, "forgetting": beta, "encoding": encoding,
            "angle_dims": list(angles) if encoding == "sincos" else None, "warmup": warmup,
            "fit_samples": fit_samples, "fit_maxiter": fit_maxiter, "noise_floor": floor,
            "input_mean": None if xm is None else xm.tolist(),
            "input_std": None if xs is None else xs.tolist(),
            "output_mean": None if ym is None else ym.tolist(),
            "output_std": None if ys is None else ys.tolist(),
            "seed": int(seed),
        }
        self._fitted: list[str] = []  # what the warm-up estimated
        self._fit_info: dict[str, Any] = {}
        # frequencies of unit length scales, in the encoded input's units (R&R Alg. 1)
        self._omega0 = np.random.default_rng(int(seed)).standard_normal((m, n_u))
        self._omT = np.zeros((n_u, m))
        self._xm = np.zeros(n_in)
        self._xs = np.ones(n_in)
        self._ym = np.zeros(n_out)
        self._ys = np.ones(n_out)
        self._par = np.zeros(N_PAR)
        self._cnt = np.zeros(N_CNT, dtype=np.int64)
        self._R = np.zeros((D, D))
        self._W = np.zeros((n_out, D))
        self._buf_X = np.zeros((warmup, n_in))
        self._buf_Y = np.zeros((warmup, n_out))
        self._n_buf = 0
        self._ready = False  # warm-up over, the RLS learns
        self._work = np.empty(work_size(n_u, m, n_out))
        # single-sample fast paths: accepted shapes
        self._x_shape = (n_in,)
        self._y_shape = (n_out,)
        self._J_shape = (n_out, n_in)
        self._yp_shape = (1, n_out)
        self._J1_shape = (1, n_out, n_in)
        if warmup == 0:
            self._start()

    # -- properties -----------------------------------------------------------------------
    @property
    def n_in(self) -> int:
        return self._n_in

    @property
    def n_out(self) -> int:
        return self._n_out

    @property
    def n_features(self) -> int:
        """D, the number of features (D/2 frequencies)."""
        return self._D

    @property
    def n_data(self) -> int:
        """Number of training samples seen (buffered during the warm-up, then learnt)."""
        return self._n_buf + int(self._cnt[C_N_RLS])

    @property
    def warming_up(self) -> bool:
        """True until the warm-up ends (samples are buffered, predictions are the mean)."""
        return not self._ready

    @property
    def fitted(self) -> tuple[str, ...]:
        """Names of the parameters the warm-up estimated (empty before it ends)."""
        return tuple(self._fitted)

    @property
    def fit_info(self) -> dict[str, Any]:
        """Outcome of the marginal-likelihood fit: ``nlml`` (per sample and output),
        ``n_iter``, ``converged``, ``n_samples`` (empty if nothing was fitted)."""
        return dict(self._fit_info)

    @property
    def params(self) -> dict[str, Any]:
        """Constructor parameters (JSON-compatible copy), with the values fitted at the end of
        the warm-up in place of the None that asked for them."""
        out: dict[str, Any] = {"n_in": self._n_in, "n_out": self._n_out}
        for k, v in self._params.items():
            out[k] = list(v) if isinstance(v, list) else v
        return out

    @property
    def length_scale(self) -> Array | None:
        v = self._params["length_scale"]
        return None if v is None else np.array(v)

    @property
    def signal_std(self) -> float | None:
        return self._params["signal_std"]

    @property
    def noise_std(self) -> float | None:
        return self._params["noise_std"]

    @property
    def cholesky_factor(self) -> Array:
        """A copy of R (D, D), upper triangular, A = RᵀR (zeros during the warm-up)."""
        return self._R.copy()

    @property
    def weights(self) -> Array:
        """A copy of W (D, n_out), for the standardised outputs: ŷ = μ_y + s_y ⊙ Wᵀφ."""
        return self._W.T.copy()

    # -- warm-up ----------------------------------------------------------------------------
    def _start(self) -> None:
        """Install the scaling and the hyperparameters of :attr:`params` (all set by now):
        Ω, the amplitude, the forgetting and refresh constants, R = √λ I, W = 0."""
        p = self._params
        D, m = self._D, self._D // 2
        linear = self._code == LINEAR

        def given(key: str, default: float, n: int) -> Array:
            return np.full(n, default) if p[key] is None else np.asarray(p[key], dtype=np.float64)

        self._xm = np.where(linear, given("input_mean", 0.0, self._n_in), 0.0)
        self._xs = np.where(linear, given("input_std", 1.0, self._n_in), 1.0)
        self._ym = given("output_mean", 0.0, self._n_out)
        self._ys = given("output_std", 1.0, self._n_out)
        ell = np.asarray(p["length_scale"], dtype=np.float64)
        self._omT = np.ascontiguousarray((self._omega0 / ell[self._groups]).T)
        lam = float(p["noise_std"]) ** 2
        beta = float(p["forgetting"])
        self._par[P_AMP] = float(p["signal_std"]) / math.sqrt(m)
        self._par[P_SQRT_BETA] = math.sqrt(beta)
        self._par[P_REFRESH] = D * (1.0 - beta) * lam
        self._R = np.eye(D) * math.sqrt(lam)
        self._W = np.zeros((self._n_out, D))
        self._cnt[:] = 0
        self._ready = True

    def finish_warmup(self) -> None:
        """End the warm-up now: estimate the scaling and fit the hyperparameters not given on
        the samples buffered so far, then learn them (the module docstring). A fit needs at
        least 2 buffered samples (ValueError otherwise); nothing happens after the warm-up."""
        if self._ready:
            return
        p = self._params
        n = self._n_buf
        X, Y = self._buf_X[:n], self._buf_Y[:n]
        need_fit = [k for k in ("length_scale", "signal_std", "noise_std") if p[k] is None]
        if need_fit and n < 2:
            raise ValueError(f"fitting {need_fit} needs at least 2 samples, {n} buffered")
        fitted: list[str] = []
        if p["input_mean"] is None:
            p["input_mean"] = (X.mean(axis=0) if n else np.zeros(self._n_in)).tolist()
            fitted.append("input_mean")
        if p["input_std"] is None:
            p["input_std"] = (_std(X) if n else np.ones(self._n_in)).tolist()
            fitted.append("input_std")
        if p["output_mean"] is None:
            p["output_mean"] = (Y.mean(axis=0) if n else np.zeros(self._n_out)).tolist()
            fitted.append("output_mean")
        if p["output_std"] is None:
            p["output_std"] = (_std(Y) if n else np.ones(self._n_out)).tolist()
            fitted.append("output_std")
        if need_fit:
            idx = np.unique(np.round(np.linspace(0, n - 1, min(n, p["fit_samples"]))).astype(int))
            xm = np.where(self._code == LINEAR, np.asarray(p["input_mean"]), 0.0)
            xs = np.where(self._code == LINEAR, np.asarray(p["input_std"]), 1.0)
            U = self.encode(X[idx], xm, xs)
            Ys = (Y[idx] - np.asarray(p["output_mean"])) / np.asarray(p["output_std"])
            ell = p["length_scale"]
            res = fit_hyperparameters(
                U, self._groups, self._n_in, Ys,
                length_scale=None if ell is None else np.asarray(ell),
                signal_std=p["signal_std"], noise_std=p["noise_std"],
                noise_floor=p["noise_floor"], maxiter=p["fit_maxiter"])
            if p["length_scale"] is None:
                p["length_scale"] = res.length_scale.tolist()
            if p["signal_std"] is None:
                p["signal_std"] = float(res.signal_std)
            if p["noise_std"] is None:
                p["noise_std"] = float(res.noise_std)
            fitted += need_fit
            self._fit_info = {"nlml": res.nlml, "n_iter": res.n_iter,
                              "converged": res.converged, "n_samples": int(len(idx))}
        self._fitted = fitted
        self._start()
        self._n_buf = 0
        if n:
            self._learn(X, Y, np.empty((n, self._n_out)))
        self._buf_X = np.zeros((0, self._n_in))
        self._buf_Y = np.zeros((0, self._n_out))

    def encode(self, X: ArrayLike, mean: ArrayLike | None = None,
               std: ArrayLike | None = None) -> Array:
        """The encoded inputs u (t, n_u) of raw inputs ``X`` (t, n_in): standardised linear
        inputs and (sin, cos) of the angles, in order (numpy; the kernels do the same)."""
        X = np.asarray(X, dtype=np.float64)
        xm = self._xm if mean is None else np.asarray(mean)
        xs = self._xs if std is None else np.asarray(std)
        cols = []
        for i in range(self._n_in):
            if self._code[i] == ANGLE:
                cols += [np.sin(X[:, i]), np.cos(X[:, i])]
            else:
                cols.append((X[:, i] - xm[i]) / xs[i])
        return np.stack(cols, axis=1)

    def features(self, X: ArrayLike) -> Array:
        """Φ (t, D): the features of raw inputs ``X`` (t, n_in) as the updates compute them
        (after the warm-up)."""
        self._require_ready("features")
        X = self._check_X(X)[1]
        Phi = np.empty((X.shape[0], self._D))
        if not np.all(np.isfinite(X)):
            raise ValueError("inputs must be finite (no NaN or inf)")
        features_batch(self._omT, self._code, self._pos, self._xm, self._xs, self._par, X, Phi,
                       self._work)
        return Phi

    def _require_ready(self, what: str) -> None:
        if not self._ready:
            raise ValueError(f"{what} is defined after the warm-up only ({self._n_buf} of "
                             f"{self._params['warmup']} samples buffered)")

    # -- learning ---------------------------------------------------------------------------
    def _check_xy(self, X: ArrayLike, Y: ArrayLike, single: bool) -> tuple[Array, Array]:
        return checked_xy(X, Y, self._n_in, self._n_out, single)

    def _learn(self, X: Array, Y: Array, Yp: Array) -> Array:
        """RLS-learn the rows of ``X``, ``Y`` (after the warm-up); ``Yp`` receives the
        a-priori predictions. ValueError (model unchanged) if anything is not finite."""
        status = update_stream(self._R, self._W, self._omT, self._code, self._pos, self._xm,
                               self._xs, self._ym, self._ys, self._par, self._cnt, X, Y, Yp,
                               self._work)
        if status < 0:
            raise ValueError("inputs and outputs must be finite (no NaN or inf)")
        return Yp

    def _stream(self, X: Array, Y: Array, Yp: Array) -> Array:
        """Learn a checked stream: buffer what the warm-up still needs, then the RLS."""
        if self._ready:
            return self._learn(X, Y, Yp)
        if not (np.all(np.isfinite(X)) and np.all(np.isfinite(Y))):
            raise ValueError("inputs and outputs must be finite (no NaN or inf)")
        t, s = X.shape[0], 0
        while s < t and not self._ready:
            Yp[s] = self._warmup_mean()
            self._buf_X[self._n_buf] = X[s]
            self._buf_Y[self._n_buf] = Y[s]
            self._n_buf += 1
            s += 1
            if self._n_buf == self._params["warmup"]:
                self.finish_warmup()
        if s < t:
            self._learn(X[s:], Y[s:], Yp[s:])
        return Yp

    def _warmup_mean(self) -> Array:
        if self._n_buf:
            return self._buf_Y[:self._n_buf].mean(axis=0)
        ym = self._params["output_mean"]
        return np.zeros(self._n_out) if ym is None else np.asarray(ym, dtype=np.float64)

    def update(self, x: ArrayLike, y: ArrayLike) -> Array:
        """Learn one sample; return the prediction at ``x`` *before* learning it, shape
        (n_out,) (the a-priori prediction of RLS, whose error drives the update; during the
        warm-up, the mean of the outputs buffered before it)."""
        if (self._ready and type(x) is np.ndarray and type(y) is np.ndarray
                and x.shape == self._x_shape and y.shape == self._y_shape and x.dtype is _F64
                and y.dtype is _F64 and x.flags.c_contiguous and y.flags.c_contiguous):
            return self._learn(x[None], y[None], _empty(self._yp_shape))[0]
        X, Y = self._check_xy(x, y, single=True)
        return self._stream(X, Y, np.empty(self._yp_shape))[0]

    def partial_fit(self, X: ArrayLike, Y: ArrayLike) -> SSGPR:
        """Learn the samples ``X`` (t, n_in), ``Y`` (t, n_out) in order (one compiled loop
        after the warm-up): the same numbers as :meth:`update` row by row. The whole stream is
        checked first: a NaN or inf anywhere raises ValueError and nothing is learnt."""
        X, Y = self._check_xy(X, Y, single=False)
        if X.shape[0]:
            self._stream(X, Y, np.empty_like(Y))
        return self

    # -- prediction -------------------------------------------------------------------------
    def _check_X(self, X: ArrayLike) -> tuple[bool, Array]:
        X = np.asarray(X, dtype=np.float64)
        single = X.ndim == 1
        if single:
            if X.shape != (self._n_in,):
                raise ValueError(f"x must have shape ({self._n_in},), got {X.shape}")
            X = X.reshape(1, -1)
        elif X.ndim != 2 or X.shape[1] != self._n_in:
            raise ValueError(f"X must have shape ({self._n_in},) or (t, {self._n_in}), "
                             f"got {X.shape}")
        return single, np.ascontiguousarray(X)

    def _predict(self, X: ArrayLike, mode: int) -> tuple[bool, Array, Array]:
        single, X = self._check_X(X)
        t = X.shape[0]
        if not self._ready:
            if not np.all(np.isfinite(X)):
                raise ValueError("inputs must be finite (no NaN or inf)")
            Yh = np.tile(self._warmup_mean(), (t, 1))
            return single, Yh, np.zeros((t, self._n_out, self._n_in))
        Yh = np.empty((t, self._n_out))
        J = np.empty((t, self._n_out, self._n_in) if mode else (1, 1, 1))
        if not predict_batch(self._W, self._omT, self._code, self._pos, self._xm, self._xs,
                             self._ym, self._ys, self._par, X, mode, Yh, J, self._work):
            raise ValueError("inputs must be finite (no NaN or inf)")
        return single, Yh, J

    def predict(self, X: ArrayLike) -> Array:
        """Prediction (the predictive mean of G&M's SSGPR): (n_out,) for one sample, (t, n_out)
        for a batch."""
        if (self._ready and type(X) is np.ndarray and X.shape == self._x_shape
                and X.dtype is _F64 and X.flags.c_contiguous):
            Yh = _empty(self._yp_shape)
            if predict_batch(self._W, self._omT, self._code, self._pos, self._xm, self._xs,
                             self._ym, self._ys, self._par, X[None], 0, Yh, self._J_dummy,
                             self._work):
                return Yh[0]
        single, Yh, _ = self._predict(X, 0)
        return Yh[0] if single else Yh

    def predict_J(self, X: ArrayLike) -> tuple[Array, Array]:
        """Prediction and Jacobian dy/dx w.r.t. the raw inputs (chain rule through the
        features, the encoding and the scaling; see the kernel). One sample:
        ``(y (n_out,), J (n_out, n_in))``; a batch: ``((t, n_out), (t, n_out, n_in))``."""
        if (self._ready and type(X) is np.ndarray and X.shape == self._x_shape
                and X.dtype is _F64 and X.flags.c_contiguous):
            Yh = _empty(self._yp_shape)
            J = _empty(self._J1_shape)
            if predict_batch(self._W, self._omT, self._code, self._pos, self._xm, self._xs,
                             self._ym, self._ys, self._par, X[None], 1, Yh, J, self._work):
                return Yh[0], J[0]
        single, Yh, J = self._predict(X, 1)
        return (Yh[0], J[0]) if single else (Yh, J)

    _J_dummy = np.empty((1, 1, 1))  # J argument of predict_batch when unused

    # -- persistence ------------------------------------------------------------------------
    def save(self, path: str | Path) -> None:
        """Save to ``path`` (``.npz``, no pickle; see :mod:`redlearn.learners.ssgpr.io`)."""
        ssgpr_io.save(self, path)

    @classmethod
    def load(cls, path: str | Path) -> SSGPR:
        """Load a model written by :meth:`save`; a bad or foreign file raises ValueError."""
        return ssgpr_io.load(cls, path)

    def __repr__(self) -> str:
        state = "warming up" if not self._ready else f"n_data={self.n_data}"
        return (f"SSGPR(n_in={self._n_in}, n_out={self._n_out}, n_features={self._D}, "
                f"encoding={self._params['encoding']!r}, {state})")

