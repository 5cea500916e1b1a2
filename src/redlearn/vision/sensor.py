"""The stereo sensor (issue 29 §1-§2): coloured markers rendered by both eye cameras at the
camera rate, found in each image, triangulated, and delivered after the image processing's
delay, stamped with their capture time (what :class:`~redlearn.vision.state_estimation.
DelayedKalman` needs).

The markers are small spheres without collision (a visual-only body per marker, placed at the
tracked point's true position before each capture). Pixel noise (``pixel_noise`` px, Gaussian,
on each detected centroid) stands for what the renderer does not have: blur, sensor noise,
segmentation jitter. A marker that an eye does not see (out of view, hidden by the board) is a
miss in that image; a miss in either image is a miss of the estimate (NaN).
"""

from __future__ import annotations

from collections import deque
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
import pybullet as p

from redlearn.vision.cameras import Camera, pixel_matrix, render, view_matrix
from redlearn.vision.detection import detect
from redlearn.vision.icub_eyes import EyePose
from redlearn.vision.triangulation import triangulate


@dataclass(frozen=True)
class SensorSettings:
    """Camera rate (Hz), processing delay (s), pixel noise (px, std), marker radius (m)."""

    rate: float = 30.0
    delay: float = 0.07
    pixel_noise: float = 0.5
    marker_radius: float = 0.008

    def __post_init__(self) -> None:
        if not self.rate > 0:
            raise ValueError(f"rate must be positive, got {self.rate}")
        if not (self.delay >= 0 and self.pixel_noise >= 0 and self.marker_radius > 0):
            raise ValueError("delay and pixel_noise must be >= 0, marker_radius > 0")


@dataclass(frozen=True)
class Estimate:
    """A triangulated frame: its capture time (s), each marker's position (NaN: a miss), and
    each eye's detections (pixels)."""

    captured: float
    positions: dict[str, np.ndarray]
    pixels: dict[str, dict[str, np.ndarray]]


class StereoSensor:
    """Both eyes of ``eyes`` (fixed for the run) watching ``markers`` (name → RGB colour) in
    the PyBullet client ``client``."""

    def __init__(self, client: int, camera: Camera, eyes: Mapping[str, EyePose],
                 markers: Mapping[str, tuple[int, int, int]],
                 settings: SensorSettings = SensorSettings(),
                 rng: np.random.Generator | None = None) -> None:
        self.client, self.camera, self.settings = client, camera, settings
        self.rng = rng if rng is not None else np.random.default_rng(0)
        self.views = {side: view_matrix(e.eye, e.forward, e.up) for side, e in eyes.items()}
        self.P = {side: pixel_matrix(camera, v) for side, v in self.views.items()}
        self.colors = dict(markers)
        self._bodies = {}
        for name, rgb in self.colors.items():
            shape = p.createVisualShape(p.GEOM_SPHERE, radius=settings.marker_radius,
                                        rgbaColor=[c / 255 for c in rgb] + [1.0],
                                        physicsClientId=client)
            self._bodies[name] = p.createMultiBody(0.0, -1, shape, [0.0, 0.0, -10.0],
                                                   physicsClientId=client)
        self._next = 0.0
        self._pending: deque[tuple[float, Estimate]] = deque()
        self.frames = 0

    def due(self, t: float) -> bool:
        """Whether the cameras capture at control time ``t``: a frame is due every 1/rate s
        from t = 0 and taken at the first control step at or after it."""
        return t >= self._next - 1e-9

    def capture(self, t: float, positions: Mapping[str, np.ndarray]) -> Estimate:
        """Place the markers at their true ``positions``, render both eyes, detect,
        triangulate; the estimate is delivered by :meth:`ready` from t + delay."""
        pixels, _ = self.look(positions)
        sides = list(self.views)
        estimate = Estimate(t, {name: triangulate([self.P[s] for s in sides],
                                                  [pixels[s][name] for s in sides])
                                for name in self.colors}, pixels)
        self._pending.append((t + self.settings.delay, estimate))
        self._next += 1.0 / self.settings.rate
        return estimate

    def look(self, positions: Mapping[str, np.ndarray], keep: bool = False,
             noisy: bool = True
             ) -> tuple[dict[str, dict[str, np.ndarray]], dict[str, np.ndarray]]:
        """Place the markers at ``positions``, render both eyes and find each marker in each
        image (the centroid plus the pixel noise, ``noisy``; NaN: a miss). Returns the
        detections (eye → marker → pixel) and, with ``keep``, the images (eye → H×W×3 RGB),
        for the figures. A look without noise draws nothing from the sensor's generator."""
        for name, x in positions.items():
            p.resetBasePositionAndOrientation(self._bodies[name], np.asarray(x).tolist(),
                                              [0.0, 0.0, 0.0, 1.0], physicsClientId=self.client)
        pixels: dict[str, dict[str, np.ndarray]] = {}
        images: dict[str, np.ndarray] = {}
        for side, view in self.views.items():
            image = render(self.camera, view, self.client)
            self.frames += 1
            if keep:
                images[side] = image
            pixels[side] = {}
            for name, rgb in self.colors.items():
                uv = detect(image, rgb)
                if noisy and self.settings.pixel_noise > 0 and np.all(np.isfinite(uv)):
                    uv = uv + self.rng.normal(0.0, self.settings.pixel_noise, 2)
                pixels[side][name] = uv
        return pixels, images

    def ready(self, t: float) -> list[Estimate]:
        """The estimates whose processing has finished by ``t``, oldest first."""
        out = []
        while self._pending and self._pending[0][0] <= t + 1e-9:
            out.append(self._pending.popleft()[1])
        return out
