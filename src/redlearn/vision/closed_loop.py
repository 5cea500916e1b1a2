"""The loop closed on vision (issue 29 §3): a backend whose operational positions are the
cameras' filtered estimates instead of the analytic model at the encoders.

:class:`VisionBackend` wraps a chapter 5 backend (:class:`~redlearn.sim.icub_backend.
ICubPyBullet`): after each control period it lets the stereo sensor capture (the markers at the
points' true positions, when a frame is due), hands the estimates whose processing has finished
to one :class:`~redlearn.vision.state_estimation.DelayedKalman` per point (applied at their
capture time), and moves each filter on by the velocity the loop would predict, ν = J q̇ at
what the encoders give (``frame_velocities``; a learnt Ĵ can be given instead). What the control
loop reads as ``frame_positions`` for the watched points is the filter's estimate; everything
else is the wrapped backend's.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from redlearn.vision.sensor import StereoSensor
from redlearn.vision.state_estimation import DelayedKalman, velocity_driven


class VisionBackend:
    """``backend`` seen through ``sensor`` for the points ``points`` (each a marker of the
    sensor and a point of the backend).

    Args:
        vel_std, meas_std: the filters' model (:func:`velocity_driven`): the predicted
            velocity's error (m/s) and the estimate's (m).
        horizon: the longest delay the filters take, in control periods.
        velocity: the velocity each filter is moved by, ``velocity(points) -> (k, 3)``; by
            default the backend's ``frame_velocities`` (the analytic J at the encoders).
    """

    def __init__(self, backend, sensor: StereoSensor, points: Sequence[str],
                 vel_std: float = 0.01, meas_std: float = 0.003, horizon: int = 20,
                 velocity: Callable[[Sequence[str]], np.ndarray] | None = None) -> None:
        self.backend, self.sensor, self.points = backend, sensor, tuple(points)
        self.dt = backend.dt
        self.t = 0.0
        self._velocity = velocity or backend.frame_velocities
        start = backend.frame_positions(self.points)  # the filters start at the model's guess
        model = velocity_driven(self.dt, vel_std, meas_std)
        self.filters = {pt: DelayedKalman(model, x, (3 * meas_std) ** 2 * np.eye(3), horizon)
                        for pt, x in zip(self.points, start, strict=True)}
        self.estimates: list = []  # every estimate delivered, for the figures
        self._observe()

    def __getattr__(self, name: str):
        return getattr(self.backend, name)

    def _observe(self) -> None:
        """Capture if a frame is due, and apply what the processing has delivered by now."""
        if self.sensor.due(self.t):
            true = self.backend.point_positions(self.points)
            self.sensor.capture(self.t, dict(zip(self.points, true, strict=True)))
        for e in self.sensor.ready(self.t):
            age = int(round((self.t - e.captured) / self.dt))
            for pt in self.points:
                self.filters[pt].update(e.positions[pt], age=age)
            self.estimates.append(e)

    def frame_positions(self, frames: Sequence[str]) -> np.ndarray:
        """The filters' estimates for the watched points, the backend's for the others."""
        out = np.asarray(self.backend.frame_positions(frames), dtype=float).copy()
        for i, f in enumerate(frames):
            if f in self.filters:
                out[i] = self.filters[f].x
        return out

    def step(self, *args, **kwargs) -> None:
        """One control period of the backend, then the filters' prediction by the velocity
        at its start, and the sensor."""
        v = np.asarray(self._velocity(self.points), dtype=float)
        self.backend.step(*args, **kwargs)
        for pt, vi in zip(self.points, v, strict=True):
            self.filters[pt].predict(vi)
        self.t += self.dt
        self._observe()
