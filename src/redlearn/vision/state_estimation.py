"""The state estimator of Fig 7.1 (issue 29 §2): a Kalman filter over the fingertip's position
measured by the cameras, late (image processing delays each estimate) and sometimes missing
(the marker occluded or out of view).

The model is linear, x_{k+1} = F x_k + G u_k + w (w ~ N(0, Q)), z = H x + v (v ~ N(0, R)), one
step per control period:

* :func:`constant_velocity`: x = (position, velocity), no input;
* :func:`velocity_driven`: x = position, u the velocity the loop predicts, ν̂ = Ĵ(q) q̇ (the
  learnt Jacobian and the measured joint velocities: the "multi-sensors state estimation").

A measurement captured ``age`` steps ago is applied at its capture time: the filter keeps the
last ``horizon`` steps' estimates and inputs, corrects the estimate of the capture step and
replays the prediction from there to now with the stored inputs (the exact Kalman answer for
measurements that arrive in the order they were captured). A step without a measurement is a
prediction only.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class LinearModel:
    """x' = F x + G u + w, z = H x + v; Q, R the covariances of w and v."""

    F: np.ndarray
    G: np.ndarray
    H: np.ndarray
    Q: np.ndarray
    R: np.ndarray


def constant_velocity(dt: float, accel_std: float, meas_std: float, dim: int = 3
                      ) -> LinearModel:
    """Position and velocity of a point moving at constant velocity, perturbed by a white
    acceleration of std ``accel_std`` (m/s²); the position measured with std ``meas_std`` (m)."""
    I, Z = np.eye(dim), np.zeros((dim, dim))
    F = np.block([[I, dt * I], [Z, I]])
    Gw = np.vstack([0.5 * dt * dt * I, dt * I])
    return LinearModel(F=F, G=np.zeros((2 * dim, 0)), H=np.hstack([I, Z]),
                       Q=accel_std ** 2 * Gw @ Gw.T, R=meas_std ** 2 * I)


def velocity_driven(dt: float, vel_std: float, meas_std: float, dim: int = 3) -> LinearModel:
    """A position moved by a predicted velocity u (x' = x + dt u), the prediction's error of std
    ``vel_std`` (m/s); the position measured with std ``meas_std`` (m)."""
    I = np.eye(dim)
    return LinearModel(F=I, G=dt * I, H=I, Q=(vel_std * dt) ** 2 * I, R=meas_std ** 2 * I)


class DelayedKalman:
    """A Kalman filter whose measurements arrive up to ``horizon`` steps after their capture.

    Args:
        model: the linear model.
        x0, P0: the initial estimate and its covariance.
        horizon: how many past steps are kept (the longest delay, in control steps).
    """

    def __init__(self, model: LinearModel, x0: np.ndarray, P0: np.ndarray,
                 horizon: int = 10) -> None:
        if horizon < 0:
            raise ValueError(f"horizon must be >= 0, got {horizon}")
        self.model = model
        self.x = np.array(x0, dtype=float)
        self.P = np.array(P0, dtype=float)
        n = self.x.shape[0]
        if model.F.shape != (n, n) or self.P.shape != (n, n):
            raise ValueError(f"the model's F {model.F.shape} and P0 {self.P.shape} must be "
                             f"{n}×{n} for a state of {n}")
        # history[-1] is the current step's estimate; history[i] the estimate and the input
        # that moved it on to history[i + 1]
        self._history: deque[tuple[np.ndarray, np.ndarray, np.ndarray | None]] = deque(
            [(self.x.copy(), self.P.copy(), None)], maxlen=horizon + 1)

    def _predict(self, x: np.ndarray, P: np.ndarray, u: np.ndarray | None
                 ) -> tuple[np.ndarray, np.ndarray]:
        m = self.model
        x = m.F @ x + (m.G @ u if u is not None and m.G.shape[1] else 0.0)
        return x, m.F @ P @ m.F.T + m.Q

    def predict(self, u: np.ndarray | None = None) -> np.ndarray:
        """One control step with input ``u`` (None for a model without input); the new
        estimate."""
        u = None if u is None else np.asarray(u, dtype=float)
        x0, P0, _ = self._history[-1]
        self._history[-1] = (x0, P0, u)
        self.x, self.P = self._predict(self.x, self.P, u)
        self._history.append((self.x.copy(), self.P.copy(), None))
        return self.x

    def update(self, z: np.ndarray, age: int = 0) -> np.ndarray:
        """Apply a measurement captured ``age`` steps ago (0: now); a NaN measurement (a miss)
        changes nothing. Returns the current estimate."""
        z = np.asarray(z, dtype=float)
        if not np.all(np.isfinite(z)):
            return self.x
        if not 0 <= age < len(self._history):
            raise ValueError(f"a measurement {age} steps old is beyond the filter's horizon "
                             f"({len(self._history) - 1} steps)")
        m = self.model
        k = len(self._history) - 1 - age
        x, P, u = self._history[k]
        S = m.H @ P @ m.H.T + m.R
        K = np.linalg.solve(S.T, (P @ m.H.T).T).T
        x = x + K @ (z - m.H @ x)
        P = (np.eye(P.shape[0]) - K @ m.H) @ P
        self._history[k] = (x, P, u)
        for i in range(k, len(self._history) - 1):  # replay the predictions to now
            x, P = self._predict(x, P, u)
            u = self._history[i + 1][2]
            self._history[i + 1] = (x, P, u)
        self.x, self.P = x.copy(), P.copy()
        return self.x
