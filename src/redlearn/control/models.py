"""The two model interfaces the control loop uses, and their analytic implementations.

* A *task model* gives the task position and Jacobian of one controlled point,
  [ξ̂, Ĵ] = predict(q) (§3.1.1, the forward kinematics and its derivative).
* A *dynamics model* gives the torques τ = ID(q, q̇, q̈) (Eq. 1.17, Algorithms 3-5).

Both can learn from what the loop observes: after every step they receive a
:class:`StepSample` (q, q̇, q̈, τ, ξ). Learnt models (LWPR, XCSF) implement the same methods, so
they plug into the loop without touching it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

from redlearn.robots.analytic import AnalyticArm


@dataclass(frozen=True)
class StepSample:
    """What the loop observed over one step: the state at t, the acceleration that the step
    produced, the torques applied (None for a velocity-controlled robot), the measured task
    positions at t and, when a model asks for them (``wants_task_velocity``), the measured task
    velocities ν = J(q) q̇ at t."""

    t: float
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    tau: np.ndarray | None
    xi: dict[str, np.ndarray]
    xi_dot: dict[str, np.ndarray] | None = None


@runtime_checkable
class TaskModel(Protocol):
    """Forward kinematics of one point: position (m,) and Jacobian (m, n) at q."""

    frame: str

    def predict(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]: ...

    def observe(self, sample: StepSample) -> None: ...

    # optional: ``predict_jacobian(q)``, the Jacobian alone (the same numbers as
    # ``predict(q)[1]``) when the model gives it for less; the loop then uses it whenever
    # it does not need the model's position


@runtime_checkable
class DynamicsModel(Protocol):
    """Inverse dynamics τ = ID(q, q̇, q̈)."""

    def torques(self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> np.ndarray: ...

    def observe(self, sample: StepSample) -> None: ...

    # optional: ``inertia(q, qd, qdd)``, Â = ∂τ/∂q̈ (n, n), for the implicit (impedance)
    # control law and the stability monitor (redlearn.control.stability)


class AnalyticTaskModel:
    """Exact forward kinematics and Jacobian of a frame, from Pinocchio."""

    learns = False

    def __init__(self, arm: AnalyticArm, frame: str) -> None:
        self._fid = arm._frame_id(frame)  # fails early on an unknown frame
        self.arm = arm
        self.frame = frame
        # an AnalyticArm has paths by frame id, and the Jacobian alone; another arm (iCub's),
        # or a subclass (which may compute its kinematics its own way), gives both through
        # its position_jacobian, and the loop calls predict
        self._by_id = type(arm) is AnalyticArm
        if not self._by_id:
            self.predict_jacobian = None

    def predict(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        if self._by_id:
            return self.arm.position_jacobian_id(q, self._fid)
        return self.arm.position_jacobian(q, self.frame)

    def predict_jacobian(self, q: np.ndarray) -> np.ndarray:
        """The Jacobian alone, the same numbers as ``predict(q)[1]`` (the loop asks for it
        when it does not use the model's position: measured feedback)."""
        return self.arm.jacobian_id(q, self._fid)

    def observe(self, sample: StepSample) -> None:
        """The analytic model does not learn."""


class AnalyticDynamics:
    """Exact inverse dynamics (RNEA), the model chapter 4 assumes known."""

    learns = False

    def __init__(self, arm: AnalyticArm) -> None:
        self.arm = arm

    def torques(self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> np.ndarray:
        return self.arm.inverse_dynamics(q, qd, qdd)

    def inertia(self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> np.ndarray:
        """∂τ/∂q̈ = A(q), the mass matrix (Eq. 1.15)."""
        return self.arm.mass_matrix(q)

    def observe(self, sample: StepSample) -> None:
        """The analytic model does not learn."""
