"""Kinematic backend for velocity-controlled robots (q ← q + dt·q̇), as for iCub in chapter 5:
"q̇ obtained from Equation 3.7 or from Equation 3.8 can be used as the control input" (§3.1.3).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np


class KinematicBackend:
    """A perfectly velocity-servoed robot.

    Args:
        n: number of joints.
        frame_fk: function (q, frame) -> position of ``frame`` (the analytic forward kinematics
            that plays the role of the robot's sensors).
        frame_jacobian: optional function (q, frame) -> Jacobian of ``frame``, for the measured
            task velocities.
        dt: integration step (s).
        q0: initial configuration.
        q_low, q_high: optional joint limits; the configuration is clipped to them (a real
            robot stops at its limits).
    """

    def __init__(
        self,
        n: int,
        frame_fk: Callable[[np.ndarray, str], np.ndarray],
        dt: float = 0.01,
        q0: np.ndarray | None = None,
        q_low: np.ndarray | None = None,
        q_high: np.ndarray | None = None,
        frame_jacobian: Callable[[np.ndarray, str], np.ndarray] | None = None,
    ) -> None:
        if not dt > 0:
            raise ValueError(f"dt must be positive, got {dt}")
        self.n = int(n)
        self.dt = float(dt)
        self._fk = frame_fk
        self._jac = frame_jacobian
        self.q_low = None if q_low is None else np.asarray(q_low, dtype=float)
        self.q_high = None if q_high is None else np.asarray(q_high, dtype=float)
        self.t = 0.0
        self.reset(np.zeros(self.n) if q0 is None else q0)

    def reset(self, q: np.ndarray, qd: np.ndarray | None = None) -> None:
        q = np.asarray(q, dtype=float)
        if q.shape != (self.n,):
            raise ValueError(f"q must have shape ({self.n},)")
        self.q = q.copy()
        self.qd = np.zeros(self.n) if qd is None else np.asarray(qd, dtype=float).copy()
        self.t = 0.0

    def state(self) -> tuple[np.ndarray, np.ndarray]:
        return self.q.copy(), self.qd.copy()

    def frame_positions(self, frames: Sequence[str]) -> np.ndarray:
        return np.array([self._fk(self.q, f) for f in frames])

    def frame_velocities(self, frames: Sequence[str]) -> np.ndarray:
        """(k, m) task velocities J(q) q̇ of the named frames (needs ``frame_jacobian``)."""
        if self._jac is None:
            raise RuntimeError("this backend was built without a frame_jacobian")
        return np.array([self._jac(self.q, f) @ self.qd for f in frames])

    def step(self, qd: np.ndarray) -> None:
        """Apply joint velocities q̇ for one step."""
        qd = np.asarray(qd, dtype=float)
        if qd.shape != (self.n,) or not np.all(np.isfinite(qd)):
            raise ValueError(f"velocities must be {self.n} finite values, got {qd}")
        q = self.q + self.dt * qd
        if self.q_low is not None:
            q = np.maximum(q, self.q_low)
        if self.q_high is not None:
            q = np.minimum(q, self.q_high)
        self.qd = (q - self.q) / self.dt
        self.q = q
        self.t += self.dt

    def close(self) -> None:
        pass
