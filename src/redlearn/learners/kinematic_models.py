"""Learnt forward kinematics as task models for the control loop (§3.1.1-3.1.3).

* :class:`LWPRTaskModel` learns ξ = FK(q) for one controlled point with LWPR, input q mod 2π
  (§3.1.3: "the remainder of the division of q by 2π"), and gives the Jacobian as the
  derivative of the learnt model: [ξ̂, Ĵ] = LWPR_predict(FK_LWPR, q).
* :class:`XCSFTaskModel` learns the forward velocity kinematics ν = J(q) q̇ with XCSF, condition
  z = q mod 2π, prediction input x = q̇, output ν (Eq. 3.1); its classifiers' linear models are
  local Jacobians, and Ĵ(q) = Σ F_k β_k / Σ F_k (Eq. 3.2-3.5). It predicts no position.

With ``learn=True`` both keep learning from what the loop observes (the measured position, or
the measured velocity, of their point at each step).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # annotations only: the control loop's models load Pinocchio
    from redlearn.control.models import StepSample

TWO_PI = 2.0 * np.pi


def wrap_joint(q: np.ndarray) -> np.ndarray:
    """q mod 2π, in [0, 2π) (§3.1.1: q_limit = [0, 2π])."""
    return np.mod(q, TWO_PI)


class LWPRTaskModel:
    """A task model backed by an LWPR forward-kinematics model of one frame."""

    def __init__(self, learner, frame: str, learn: bool = True) -> None:
        self.learner = learner
        self.frame = frame
        self.learns = bool(learn)

    def predict(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        y, J = self.learner.predict_J(wrap_joint(np.asarray(q, dtype=float)))
        return np.asarray(y, dtype=float), np.ascontiguousarray(J, dtype=float)

    def observe(self, sample: StepSample) -> None:
        if self.learns:
            self.learner.update(wrap_joint(sample.q), sample.xi[self.frame])


class XCSFTaskModel:
    """A task model backed by an XCSF forward-velocity-kinematics model of one frame."""

    wants_task_velocity = True

    def __init__(self, learner, frame: str, learn: bool = True,
                 limits: tuple[np.ndarray, np.ndarray] | None = None) -> None:
        self.learner = learner
        self.frame = frame
        self.learns = bool(learn)
        #: condition z = q mod 2π (chapter 4's revolute joints), or, given joint ``limits``
        #: (iCub), q clipped into them: the XCSF's condition range (a joint may pass its limit
        #: by a fraction of a degree in the simulator)
        if limits is None:
            self._z = wrap_joint
        else:
            lo, hi = (np.asarray(v, dtype=float) for v in limits)
            self._z = lambda q: np.clip(q, lo, hi)
        self._no_position = np.full(learner.y_dim, np.nan)

    def predict(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(NaN position — XCSF learns velocities only —, Ĵ(q))."""
        J = self.learner.predict_J(self._z(np.asarray(q, dtype=float)))
        return self._no_position, np.ascontiguousarray(J, dtype=float)

    def observe(self, sample: StepSample) -> None:
        if self.learns:
            self.learner.update(self._z(sample.q), sample.qd, sample.xi_dot[self.frame])


class ScaledLWPRTaskModel:
    """A task model backed by an LWPR forward-kinematics model whose input is q in another unit
    (chapter 5: degrees, ``scale`` = 180/π): ξ̂, Ĵ_unit = LWPR_predict(scale · q), and the
    Jacobian per radian Ĵ = scale · Ĵ_unit (Eq. 2.13 and the chain rule). No wrapping: iCub's
    joints stay within their limits."""

    def __init__(self, learner, frame: str, scale: float, learn: bool = True) -> None:
        self.learner = learner
        self.frame = frame
        self.scale = float(scale)
        self.learns = bool(learn)

    def predict(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        y, J = self.learner.predict_J(self.scale * np.asarray(q, dtype=float))
        return np.asarray(y, dtype=float), np.ascontiguousarray(self.scale * J, dtype=float)

    def observe(self, sample: StepSample) -> None:
        if self.learns:
            self.learner.update(self.scale * sample.q, sample.xi[self.frame])
