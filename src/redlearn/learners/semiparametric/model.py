"""A semiparametric inverse dynamics: the rigid-body model with unknown inertial parameters,
learnt by recursive least squares, plus a nonparametric model of what it leaves (Camoriano,
Traversaro, Rosasco, Metta & Nori 2016, "Incremental semiparametric inverse dynamics learning",
ICRA; not a learner of the thesis).

Parametric part. The inverse dynamics of a rigid-body chain is linear in its inertial
parameters, τ = Y(q, q̇, q̈) π (Atkeson, An & Hollerbach 1986), with 10 parameters per body
(mass, first moment m·c, the six entries of the inertia at the joint). The regressor Y comes
from Pinocchio's ``computeJointTorqueRegressor`` on the robot's kinematic model (its joints
and link lengths, which the model is given; its masses and inertias it is not given and never
reads). π̂ is the regularised least-squares solution over the stream,

    (λ_π I + Σ β^{T-t} Y_tᵀY_t) π̂ = Σ β^{T-t} Y_tᵀ τ_t,     π̂ = 0 before any sample,

kept as the p × p matrix and the vector (p = 10 per body, so this costs p² per sample; with
β < 1 the prior is refreshed, λ_π(1 − β) I per sample, so that it stays λ_π I). Parameters
the data cannot tell apart (a planar arm never excites most of the inertia entries, nor the
mass of its first link) stay at the prior's 0 and do not change a prediction. The torques are
Y(x) π̂; their derivative in q̈ (the estimated mass matrix, what the control loop's stability
depends on) is exact, Y(q, q̇, e_j) π̂ − Y(q, q̇, 0) π̂ per column, and those in q and q̇ are
central differences of Y π̂ (step ``1e-6``). (Pinocchio's RNEA on inertias set to π̂ would give
the same torques, but a parameter vector is not always a physical inertia: a zero mass with a
non-zero first moment has no centre of mass.)

Nonparametric part. :class:`~redlearn.learners.ssgpr.SSGPR` learns the residual τ − Y π̂
(with π̂ after that sample's update), from all the inputs or from q alone (``residual_inputs``),
starting after ``residual_start`` samples, so that it never learns the parametric part's
first, large errors. Its hyperparameters are given (a GP prior of ``residual_std`` N·m; no
warm-up fit): in simulation the rigid-body model is exact and a bootstrap leaves a residual of
zero, on which no length scale could be fitted; what the residual is for is what the rigid
body model does not contain, e.g. the unknown force of §6.2 (τ^perturb = Jᵀf), which its
forgetting factor lets it follow.

The estimator API is LWPR's: inputs x = [q, q̇, q̈] (3n), outputs τ (n); ``update``,
``partial_fit``, ``predict``, ``predict_J`` (the Jacobian of the sum: RNEA's derivatives and
SSGPR's analytic one), ``save``/``load`` (:mod:`redlearn.learners.semiparametric.io`).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike, NDArray

from redlearn.learners.semiparametric.kernels import rls_stream
from redlearn.robots.planar_arm import PlanarArm

__all__ = ["SemiparametricID", "RESIDUAL_INPUTS"]

Array = NDArray[np.float64]
RESIDUAL_INPUTS = ("all", "q", "none")
PARAMS_PER_BODY = 10
_FD_STEP = 1e-6  # rad, rad/s: the central differences of Y π̂ in q and q̇


def _real(v: Any, name: str) -> float:
    if isinstance(v, bool) or not isinstance(v, int | float | np.integer | np.floating):
        raise ValueError(f"{name} must be a real number, got {v!r}")
    if not math.isfinite(float(v)):
        raise ValueError(f"{name} must be finite, got {v!r}")
    return float(v)


def _fraction(v: Any, name: str) -> float:
    f = _real(v, name)
    if not 0.0 < f <= 1.0:
        raise ValueError(f"{name} must be in (0, 1], got {v!r}")
    return f


class SemiparametricID:
    """Rigid-body model with RLS on its inertial parameters plus an SSGPR residual (module
    docstring).

    Args:
        arm: the robot's kinematic description (its joints and link lengths; the masses it
            holds are not read).
        prior_std: the prior standard deviation of each inertial parameter, relative to the
            torques' unit noise (λ_π = 1/prior_std²).
        forgetting: β of the parametric part, in (0, 1].
        residual_inputs: "all" (q, q̇, q̈), "q" (q alone, as sin/cos) or "none" (no residual).
        residual_start: samples learnt by the parametric part before the residual learns.
        residual_std: the residual's prior amplitude (N·m), its output scale.
        residual_params: other SSGPR parameters of the residual (n_features, length_scale,
            forgetting, ...), over this model's defaults for them.
        seed: the residual's random features.
    """

    def __init__(
        self,
        arm: PlanarArm,
        *,
        prior_std: float = 100.0,
        forgetting: float = 1.0,
        residual_inputs: str = "all",
        residual_start: int = 500,
        residual_std: float = 1.0,
        residual_params: dict[str, Any] | None = None,
        seed: int = 0,
    ) -> None:
        if not isinstance(arm, PlanarArm):
            raise ValueError(f"arm must be a PlanarArm, got {type(arm).__name__}")
        prior = _real(prior_std, "prior_std")
        if prior <= 0:
            raise ValueError(f"prior_std must be > 0, got {prior_std!r}")
        beta = _fraction(forgetting, "forgetting")
        if residual_inputs not in RESIDUAL_INPUTS:
            raise ValueError(f"residual_inputs must be one of {RESIDUAL_INPUTS}, got "
                             f"{residual_inputs!r}")
        if isinstance(residual_start, bool) or not isinstance(residual_start, int | np.integer) \
                or residual_start < 0:
            raise ValueError(f"residual_start must be a non-negative integer, got "
                             f"{residual_start!r}")
        r_std = _real(residual_std, "residual_std")
        if r_std <= 0:
            raise ValueError(f"residual_std must be > 0, got {residual_std!r}")
        if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
            raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
        self.arm = arm
        model = pin.buildModelFromXML(arm.to_urdf())
        model.gravity.linear = np.array([0.0, -arm.gravity, 0.0])  # as AnalyticArm
        self._pin = model
        self._data = model.createData()
        n = model.nv
        self._n = n
        self._p = PARAMS_PER_BODY * (model.njoints - 1)
        self._lam = 1.0 / prior ** 2
        self._beta = beta
        self._A = self._lam * np.eye(self._p)
        self._b = np.zeros(self._p)
        self._theta = np.zeros(self._p)
        self._n_data = 0
        self._params: dict[str, Any] = {
            "prior_std": prior, "forgetting": beta, "residual_inputs": residual_inputs,
            "residual_start": int(residual_start), "residual_std": r_std,
            "residual_params": dict(residual_params or {}), "seed": int(seed),
        }
        self._residual = None
        if residual_inputs != "none":
            self._residual = self._make_residual(n, residual_inputs, r_std,
                                                 dict(residual_params or {}), int(seed))

    # ------------------------------------------------------------------ construction
    @staticmethod
    def _make_residual(n: int, inputs: str, r_std: float, extra: dict[str, Any], seed: int):
        """The residual's SSGPR: given scales (no warm-up fit) on the ranges of the random
        bootstrap (q ∈ [0, 2π] as sin/cos, q̇ ∈ ±10, q̈ ∈ ±200: the standardised inputs)."""
        from redlearn.learners.ssgpr import SSGPR

        n_in = 3 * n if inputs == "all" else n
        base: dict[str, Any] = {
            "n_features": 200, "length_scale": 1.0, "signal_std": 1.0, "noise_std": 0.1,
            "forgetting": 1.0, "encoding": "sincos", "angle_dims": list(range(n)),
            "warmup": 0, "output_mean": [0.0] * n, "output_std": [r_std] * n,
        }
        if inputs == "all":
            base["input_mean"] = [0.0] * n_in
            base["input_std"] = [1.0] * n + [10.0 / math.sqrt(3.0)] * n \
                + [200.0 / math.sqrt(3.0)] * n
        else:
            base["input_mean"] = [0.0] * n_in
            base["input_std"] = [1.0] * n_in
        return SSGPR(n_in, n, seed=seed, **{**base, **extra})

    # ------------------------------------------------------------------ properties
    @property
    def n_in(self) -> int:
        return 3 * self._n

    @property
    def n_out(self) -> int:
        return self._n

    @property
    def n_data(self) -> int:
        return self._n_data

    @property
    def n_params(self) -> int:
        """Inertial parameters of the parametric part (10 per body)."""
        return self._p

    @property
    def n_features(self) -> int:
        """Random features of the residual (0 without one)."""
        return 0 if self._residual is None else self._residual.n_features

    @property
    def theta(self) -> Array:
        """π̂, the estimated inertial parameters (Pinocchio's dynamic-parameter order per
        body: m, m·c, I at the joint's frame)."""
        return self._theta.copy()

    @property
    def residual(self):
        """The SSGPR of the residual (None without one)."""
        return self._residual

    @property
    def params(self) -> dict[str, Any]:
        return {"arm": {"lengths": list(self.arm.lengths), "gravity": float(self.arm.gravity)},
                **{k: (dict(v) if isinstance(v, dict) else v) for k, v in self._params.items()}}

    # ------------------------------------------------------------------ inputs
    def _split(self, X: Array) -> tuple[Array, Array, Array]:
        n = self._n
        return X[:, :n], X[:, n:2 * n], X[:, 2 * n:]

    def _res_input(self, X: Array) -> Array:
        return X if self._params["residual_inputs"] == "all" else X[:, :self._n]

    def _check_X(self, X: ArrayLike) -> tuple[bool, Array]:
        X = np.asarray(X, dtype=np.float64)
        single = X.ndim == 1
        if single:
            X = X.reshape(1, -1)
        if X.ndim != 2 or X.shape[1] != self.n_in:
            raise ValueError(f"X must have shape ({self.n_in},) or (t, {self.n_in}), got "
                             f"{X.shape}")
        if not np.all(np.isfinite(X)):
            raise ValueError("inputs must be finite (no NaN or inf)")
        return single, np.ascontiguousarray(X)

    def _check_xy(self, X: ArrayLike, Y: ArrayLike, single: bool) -> tuple[Array, Array]:
        X = np.asarray(X, dtype=np.float64)
        Y = np.asarray(Y, dtype=np.float64)
        if single:
            if X.shape != (self.n_in,) or Y.shape != (self._n,):
                raise ValueError(f"x and y must have shapes ({self.n_in},) and ({self._n},), "
                                 f"got {X.shape} and {Y.shape}")
            X, Y = X.reshape(1, -1), Y.reshape(1, -1)
        elif X.ndim != 2 or X.shape[1] != self.n_in or Y.shape != (X.shape[0], self._n):
            raise ValueError(f"X, Y must have shapes (t, {self.n_in}) and (t, {self._n}), got "
                             f"{X.shape} and {Y.shape}")
        if not (np.all(np.isfinite(X)) and np.all(np.isfinite(Y))):
            raise ValueError("inputs and outputs must be finite (no NaN or inf)")
        return np.ascontiguousarray(X), np.ascontiguousarray(Y)

    def regressors(self, X: ArrayLike) -> Array:
        """Y(q, q̇, q̈) of every row of X, (t, n, p) (Pinocchio's joint torque regressor)."""
        _, X = self._check_X(X)
        Q, Qd, Qdd = self._split(X)
        out = np.empty((X.shape[0], self._n, self._p))
        model, data = self._pin, self._data
        for i in range(X.shape[0]):
            out[i] = pin.computeJointTorqueRegressor(model, data, Q[i], Qd[i], Qdd[i])
        return out

    # ------------------------------------------------------------------ learning
    def _learn(self, X: Array, Y: Array, Ys: Array | None = None) -> Array:
        """Learn the rows of X, Y in order; ``Ys``: their regressors if already computed."""
        if Ys is None:
            Ys = self.regressors(X)
        start = self._params["residual_start"]
        before = self._n_data
        # the parametric part (compiled, sample by sample), then its residuals at each π̂_t
        thetas = np.empty((X.shape[0], self._p))
        A, b = self._A.copy(), self._b.copy()
        if not rls_stream(A, b, Ys, Y, self._beta, self._lam, thetas):
            raise ValueError("the parametric least squares lost positive definiteness")
        self._A, self._b = A, b
        self._theta = thetas[-1].copy()
        res = Y - np.einsum("tnp,tp->tn", Ys, thetas)
        self._n_data += X.shape[0]
        if self._residual is not None:
            k0 = max(0, start - before)  # the first sample the residual learns
            if k0 < X.shape[0]:
                self._residual.partial_fit(self._res_input(X[k0:]), res[k0:])
        return res

    def update(self, x: ArrayLike, y: ArrayLike) -> Array:
        """Learn one sample; returns the prediction before the update, (n,) (as SSGPR's)."""
        X, Y = self._check_xy(x, y, single=True)
        Ys = self.regressors(X)  # one regressor for the prediction and the update
        before = Ys[0] @ self._theta
        if self._residual is not None and self._residual_active:
            before = before + self._residual.predict(self._res_input(X))[0]
        self._learn(X, Y, Ys)
        return before

    def partial_fit(self, X: ArrayLike, Y: ArrayLike) -> SemiparametricID:
        """Learn the rows of X (t, 3n), Y (t, n) in order."""
        X, Y = self._check_xy(X, Y, single=False)
        if X.shape[0]:
            self._learn(X, Y)
        return self

    # ------------------------------------------------------------------ prediction
    def predict_parametric(self, X: ArrayLike) -> Array:
        """Y π̂ alone, the rigid-body model of the estimated parameters."""
        single, X = self._check_X(X)
        out = self._parametric(X)
        return out[0] if single else out

    def _parametric(self, X: Array) -> Array:
        Q, Qd, Qdd = self._split(X)
        out = np.empty((X.shape[0], self._n))
        model, data, th = self._pin, self._data, self._theta
        for i in range(X.shape[0]):
            out[i] = pin.computeJointTorqueRegressor(model, data, Q[i], Qd[i], Qdd[i]) @ th
        return out

    def predict(self, X: ArrayLike) -> Array:
        """τ̂ = Y π̂ + residual: (n,) for one sample, (t, n) for a batch."""
        single, X = self._check_X(X)
        out = self._parametric(X)
        if self._residual is not None and self._residual_active:
            out = out + self._residual.predict(self._res_input(X))
        return out[0] if single else out

    @property
    def _residual_active(self) -> bool:
        return self._n_data > self._params["residual_start"]

    def predict_J(self, X: ArrayLike) -> tuple[Array, Array]:
        """Prediction and Jacobian dτ̂/dx (n, 3n): of Y π̂ (exact in q̈: the estimated mass
        matrix; central differences in q and q̇, see the module docstring) plus the
        residual's analytic Jacobian."""
        single, X = self._check_X(X)
        n = self._n
        t = X.shape[0]
        Yh = self._parametric(X)
        J = np.empty((t, n, 3 * n))
        h = _FD_STEP
        for j in range(2 * n):  # q, q̇: central differences
            dX = np.zeros(3 * n)
            dX[j] = h
            J[:, :, j] = (self._parametric(X + dX) - self._parametric(X - dX)) / (2.0 * h)
        Xa = X.copy()
        Xa[:, 2 * n:] = 0.0
        base = self._parametric(Xa)
        for j in range(n):  # q̈: τ is linear in it, the columns of the mass matrix
            Xa[:, 2 * n:] = 0.0
            Xa[:, 2 * n + j] = 1.0
            J[:, :, 2 * n + j] = self._parametric(Xa) - base
        if self._residual is not None and self._residual_active:
            r, Jr = self._residual.predict_J(self._res_input(X))
            Yh += r
            if self._params["residual_inputs"] == "all":
                J += Jr
            else:
                J[:, :, :n] += Jr
        return (Yh[0], J[0]) if single else (Yh, J)

    # ------------------------------------------------------------------ persistence
    def save(self, path: str | Path) -> None:
        """Save to ``path`` (``.npz``, no pickle; :mod:`redlearn.learners.semiparametric.io`)."""
        from redlearn.learners.semiparametric import io

        io.save(self, path)

    @classmethod
    def load(cls, path: str | Path) -> SemiparametricID:
        """Load a model written by :meth:`save`; a bad or foreign file raises ValueError."""
        from redlearn.learners.semiparametric import io

        return io.load(cls, path)

    def __repr__(self) -> str:
        return (f"SemiparametricID(n={self._n}, params={self._p}, residual="
                f"{self._params['residual_inputs']}, n_data={self._n_data})")
