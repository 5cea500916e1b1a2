"""Learnt inverse dynamics as dynamics models for the control loop (§3.2, §6.1-6.2).

:class:`RegressionDynamicsModel` (LWPR's :class:`LWPRDynamicsModel`, and any estimator with
the same ``update``/``predict``/``predict_J`` API over x = [q mod 2π, q̇, q̈]: SSGPR, the
semiparametric model) learns ID_LWPR = LWPR_learn([q(t), q̇(t), q̈(t+dt)], τ^con(t))
(Eq. 6.1): after each step the loop hands it the state at t, the torques applied at t and the
acceleration the step produced, q̈(t+dt) = (q̇(t+dt) − q̇(t))/dt, which is what a robot
measures (with an unknown force acting, that acceleration carries it, Eq. 6.4). The torques of
the next command are τ^con = LWPR_predict(ID_LWPR, [q, q̇, q̈*]) (Algorithms 5-6). Joint
positions enter as q mod 2π, as the bootstrap draws them (§6.1.1: q ∈ [0, 2π]).
"""

from __future__ import annotations

import numpy as np

from redlearn.control.models import StepSample
from redlearn.learners.kinematic_models import wrap_joint


class RegressionDynamicsModel:
    """A dynamics model backed by a regressor of the inverse dynamics (inputs
    [q mod 2π, q̇, q̈], one output per joint torque): LWPR (Eq. 6.1), SSGPR, or anything with
    ``n_in``, ``n_out``, ``update(x, y)``, ``predict(x)`` and ``predict_J(x)``."""

    def __init__(self, learner, learn: bool = True) -> None:
        if learner.n_in % 3 or learner.n_out != learner.n_in // 3:
            raise ValueError(
                f"an inverse-dynamics model has 3·n inputs (q, q̇, q̈) and n outputs, got "
                f"{learner.n_in} inputs and {learner.n_out} outputs"
            )
        self.learner = learner
        self.n = learner.n_out
        self.learns = bool(learn)
        self._x = np.empty(3 * self.n)

    def _input(self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> np.ndarray:
        x = self._x
        n = self.n
        x[:n] = wrap_joint(np.asarray(q, dtype=float))
        x[n:2 * n] = qd
        x[2 * n:] = qdd
        return x

    def torques(self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> np.ndarray:
        """τ^con = LWPR_predict(ID_LWPR, [q, q̇, q̈]) (Algorithms 5-6)."""
        return np.array(self.learner.predict(self._input(q, qd, qdd)), dtype=float)

    def inertia(self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> np.ndarray:
        """Â = ∂τ̂/∂q̈ at (q, q̇, q̈): the inertia the learnt model implies (the q̈ columns of
        the model's Jacobian, Eq. 2.13 for LWPR), which decides whether the velocity loop of
        Algorithms 5-6 is stable (|eig(I − K_v dt A⁻¹Â)| < 1). The model is not changed."""
        n = self.n
        _, J = self.learner.predict_J(self._input(q, qd, qdd))
        return np.array(J[:, 2 * n:3 * n], dtype=float)

    def observe(self, sample: StepSample) -> None:
        """Eq. 6.1: learn the torques applied at t against the acceleration they produced."""
        if self.learns and sample.tau is not None:
            self.learner.update(self._input(sample.q, sample.qd, sample.qdd), sample.tau)


class LWPRDynamicsModel(RegressionDynamicsModel):
    """A dynamics model backed by an LWPR model of the inverse dynamics (Eq. 6.1)."""


class OnlineErrors(RegressionDynamicsModel):
    """A :class:`RegressionDynamicsModel` that also keeps |τ̂ − τ| of the prediction made
    before each update (the online error of Fig 6.5, for a learner other than XCSF) until
    :meth:`take_errors` empties it; ``skipped`` is 0 (every sample is learnt)."""

    def __init__(self, learner, learn: bool = True) -> None:
        super().__init__(learner, learn)
        self.skipped = 0
        self.errors: list[np.ndarray] = []

    def observe(self, sample: StepSample) -> None:
        if self.learns and sample.tau is not None:
            x = self._input(sample.q, sample.qd, sample.qdd)
            before = np.array(self.learner.predict(x), dtype=float)
            self.learner.update(x, sample.tau)
            self.errors.append(np.abs(before - sample.tau))

    def take_errors(self) -> np.ndarray:
        """The online errors collected since the last call, (k, n)."""
        out = np.array(self.errors).reshape(-1, self.n)
        self.errors = []
        return out


class XCSFDynamicsModel:
    """A dynamics model backed by XCSF (§3.2.2, Eq. 6.2): condition z = (q mod 2π, q̇), the
    prediction input x = q̈(t+dt), output τ^con, so that with the offset on each classifier's
    linear model is τ ≈ Â(q, q̇) q̈ + b̂(q, q̇) (Eq. 3.10). The learner normalises z with its
    ``z_low``/``z_high`` (q ∈ [0, 2π], q̇ ∈ [−qd_max, qd_max], as LWPR's norm_in, §6.1.2);
    a sample whose velocity leaves that box is not learnt and is counted in ``skipped``; for a
    prediction the velocity is clipped into the box (XCSF's conditions live in [0, 1]: the
    state is taken at the nearest one the model covers). With ``collect_errors``, ``errors``
    collects |τ̂ − τ| of the prediction made before each update (the online error of Fig 6.5)
    until :meth:`take_errors` empties it."""

    def __init__(self, learner, qd_max: float, learn: bool = True,
                 collect_errors: bool = True) -> None:
        if learner.z_dim != 2 * learner.x_dim or learner.y_dim != learner.x_dim:
            raise ValueError(
                f"an inverse-dynamics XCSF has z = (q, q̇) of 2·n, x = q̈ of n and y = τ of n, "
                f"got {learner.z_dim}, {learner.x_dim}, {learner.y_dim}"
            )
        self.learner = learner
        self.n = learner.x_dim
        self.qd_max = float(qd_max)
        self.learns = bool(learn)
        self.collect_errors = bool(collect_errors)
        self.skipped = 0
        self.errors: list[np.ndarray] = []
        self._z = np.empty(2 * self.n)

    def _cond(self, q: np.ndarray, qd: np.ndarray, clip: bool = False) -> np.ndarray:
        z = self._z
        z[:self.n] = wrap_joint(np.asarray(q, dtype=float))
        if clip:
            np.clip(qd, -self.qd_max, self.qd_max, out=z[self.n:])
        else:
            z[self.n:] = qd
        return z

    def torques(self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> np.ndarray:
        """τ^con = XCSF_predict(ID_XCSF, [q, q̇], [q̈]) (Eq. 6.3), q̇ clipped into the box."""
        return np.array(self.learner.predict(self._cond(q, qd, clip=True),
                                             np.asarray(qdd, dtype=float)), dtype=float)

    def inertia(self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> np.ndarray:
        """Â(q, q̇): the q̈ slopes of the matching classifiers' linear models (Eq. 3.10, the
        ``predict_J`` of the condition, q̇ clipped into the box as for the torques)."""
        return np.array(self.learner.predict_J(self._cond(q, qd, clip=True)), dtype=float)

    def observe(self, sample: StepSample) -> None:
        """Eq. 6.2: learn τ^con(t) against q̈(t+dt) in the condition (q(t), q̇(t))."""
        if not self.learns or sample.tau is None:
            return
        if np.max(np.abs(sample.qd)) > self.qd_max:
            self.skipped += 1
            return
        before = self.learner.update(self._cond(sample.q, sample.qd),
                                     np.ascontiguousarray(sample.qdd, dtype=float),
                                     np.ascontiguousarray(sample.tau, dtype=float))
        if self.collect_errors:
            self.errors.append(np.abs(before - sample.tau))

    def take_errors(self) -> np.ndarray:
        """The online errors collected since the last call, (k, n)."""
        out = np.array(self.errors).reshape(-1, self.n)
        self.errors = []
        return out
