"""Learnt forward kinematics as task models for the control loop (§3.1.1, §3.1.3).

:class:`LWPRTaskModel` learns ξ = FK(q) for one controlled point with LWPR, input q mod 2π
(§3.1.3: "the remainder of the division of q by 2π"), and gives the Jacobian as the derivative
of the learnt model: [ξ̂, Ĵ] = LWPR_predict(FK_LWPR, q). With ``learn=True`` it keeps learning
from what the loop observes (the measured position of its point at each step).
"""

from __future__ import annotations

import numpy as np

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
