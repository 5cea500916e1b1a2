"""Learnt inverse dynamics as dynamics models for the control loop (§3.2, §6.1-6.2).

:class:`LWPRDynamicsModel` learns ID_LWPR = LWPR_learn([q(t), q̇(t), q̈(t+dt)], τ^con(t))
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


class LWPRDynamicsModel:
    """A dynamics model backed by an LWPR model of the inverse dynamics (inputs
    [q mod 2π, q̇, q̈], one output per joint torque)."""

    def __init__(self, learner, learn: bool = True) -> None:
        if learner.n_in % 3 or learner.n_out != learner.n_in // 3:
            raise ValueError(
                f"an inverse-dynamics LWPR has 3·n inputs (q, q̇, q̈) and n outputs, got "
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

    def observe(self, sample: StepSample) -> None:
        """Eq. 6.1: learn the torques applied at t against the acceleration they produced."""
        if self.learns and sample.tau is not None:
            self.learner.update(self._input(sample.q, sample.qd, sample.qdd), sample.tau)
