"""What the chapter 7 loops drive (issue 28 §2): the joints, kinematic or simulated.

* :class:`KinematicPlant`: the joints follow the commanded velocity, q ← clip(q + dt q̇*, the
  joint limits); what the loop measures is the truth. The scaling grid's loop: it tests the
  models and the projection, not a dynamics.
* :class:`PyBulletPlant`: the body in PyBullet under gravity, on the upper body's two backends
  (:class:`~redlearn.sim.icub_body_backend.ICubBodyPyBullet`): ``simulator`` (stiff position
  motors on the true joints) and ``robot`` (chapter 5's encoders and latency, torque-limited
  velocity motors, no model). The loop measures the joints the backend gives it (on ``robot``
  the encoders) and computes the tasks' values from the analytic model at them (Pinocchio
  playing KDL's part, §5.2); :meth:`PyBulletPlant.true` gives the true joints. A command is
  clipped so that one control period does not ask a joint past its limit (the kinematic
  plant's clip, moved to the command); the URDF's limits are PyBullet's joint stops.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Protocol

import numpy as np

from redlearn.robots.icub_body import ICubBody
from redlearn.sim.icub_backend import Board


class Plant(Protocol):
    """The joints a loop drives: ``measured()`` what the loop sees, ``true()`` the truth (for
    the scores), ``step(q̇*)`` one control period."""

    def measured(self) -> np.ndarray: ...

    def true(self) -> np.ndarray: ...

    def step(self, qd: np.ndarray) -> None: ...


class KinematicPlant:
    """Joints that follow the command exactly, within their limits."""

    def __init__(self, body: ICubBody, q0: np.ndarray, dt: float) -> None:
        self.lower, self.upper, self.dt = body.lower, body.upper, float(dt)
        self.q = np.array(q0, dtype=float)

    def measured(self) -> np.ndarray:
        return self.q

    def true(self) -> np.ndarray:
        return self.q

    def step(self, qd: np.ndarray) -> None:
        self.q = np.clip(self.q + self.dt * qd, self.lower, self.upper)


class PyBulletPlant:
    """The body on a PyBullet backend, started at rest at ``q0`` and held still for ``settle``
    s (on ``robot`` it sags into its controllers, as chapter 5's arm before an experiment)."""

    def __init__(self, body: ICubBody, backend: str, params: Mapping[str, Any], dt: float,
                 q0: np.ndarray, settle: float = 0.0, board: Board | None = None,
                 tip_radius: float = 0.005) -> None:
        from redlearn.sim.icub_body_backend import ICubBodyPyBullet

        self.lower, self.upper, self.dt = body.lower, body.upper, float(dt)
        self.sim = ICubBodyPyBullet(body, backend, params, dt, np.asarray(q0, dtype=float),
                                    board=board, tip_radius=tip_radius)
        self.sim.settle(settle)
        self.sim.torque_saturated = 0  # counted from the start of the experiment
        self.steps = 0

    def measured(self) -> np.ndarray:
        return self.sim.state()[0]

    def true(self) -> np.ndarray:
        return self.sim.true_state()[0]

    def step(self, qd: np.ndarray) -> None:
        q = self.measured()
        self.sim.step(np.clip(qd, (self.lower - q) / self.dt, (self.upper - q) / self.dt))
        self.steps += 1

    @property
    def saturated_fraction(self) -> float:
        """The fraction of physics substeps since the start (after the settling) in which a
        motor's torque hit its limit (``torque_limit``, on both backends)."""
        substeps = self.steps * self.sim.substeps
        return self.sim.torque_saturated / substeps if substeps else 0.0

    def contact_force(self) -> float:
        return self.sim.contact_force()

    def close(self) -> None:
        self.sim.close()

    def __enter__(self) -> PyBulletPlant:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
