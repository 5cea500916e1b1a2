"""An unknown force acting on the robot as joint torques, τ^perturb = Jᵀf (§6.2.1).

The thesis simulates its 30 N force in ARBORIS as "a disturbance torque τ^perturb = Jᵀf
applied at the joint level", and Algorithm 6 integrates τ^con + τ^perturb. This wrapper puts
that force in the world: the controller only ever sees the state and the torques it commanded
(τ^con, which is what the learnt inverse dynamics learns from, Eq. 6.4), while the simulator
integrates τ^con + J(q)ᵀf. The force can be switched on and off between steps (``force``
is None when off): the after-effect experiment removes it from an adapted model (§6.2.2).

The other way to apply it, a world force on the tip link through PyBullet's
``applyExternalForce``, is :class:`redlearn.control.loop.ExternalForce`; chapter 6 checks
that the two give the same motion.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from redlearn.robots.analytic import AnalyticArm


class JointTorquePerturbation:
    """A torque-controlled backend whose applied torques gain J_frame(q)ᵀ f (Algorithm 6).

    Args:
        backend: the simulator (``state``, ``frame_positions``, ``step``, ``dt``, ``n``).
        analytic: the robot's analytic model, for the Jacobian of the point the force acts on.
        force: world force (fx, fy) in N, or None for no force.
        frame: the frame the force acts at (the distal point, ``ee``).
    """

    def __init__(self, backend, analytic: AnalyticArm, force: Sequence[float] | None,
                 frame: str = "ee") -> None:
        self.backend = backend
        self.analytic = analytic
        self.frame = frame
        self.dt = backend.dt
        self.n = backend.n
        analytic.jacobian(np.zeros(analytic.n), frame)  # an unknown frame fails here
        self.force = force

    @property
    def force(self) -> np.ndarray | None:
        return self._force

    @force.setter
    def force(self, value: Sequence[float] | None) -> None:
        if value is None:
            self._force = None
            return
        f = np.asarray(value, dtype=float)
        if f.shape != (2,) or not np.all(np.isfinite(f)):
            raise ValueError(f"the force must be two finite values (fx, fy) in N, got {value}")
        self._force = f

    def state(self) -> tuple[np.ndarray, np.ndarray]:
        return self.backend.state()

    def frame_positions(self, frames: Sequence[str]) -> np.ndarray:
        return self.backend.frame_positions(frames)

    def perturbation(self, q: np.ndarray) -> np.ndarray:
        """τ^perturb = J(q)ᵀ f at the configuration q (zeros when the force is off)."""
        if self._force is None:
            return np.zeros(self.n)
        return self.analytic.jacobian(q, self.frame).T @ self._force

    def step(self, tau: np.ndarray, **kw) -> None:
        """Integrate one step under τ^con + τ^perturb (Algorithm 6, "integration"); other
        keywords (an ARBORIS backend's ``impedance``) go to the backend."""
        if self._force is None:
            self.backend.step(tau, **kw)
            return
        q, _ = self.backend.state()
        self.backend.step(np.asarray(tau, dtype=float) + self.perturbation(q), **kw)
