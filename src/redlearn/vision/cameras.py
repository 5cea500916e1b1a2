"""Pinhole cameras in PyBullet's conventions (issue 29 §1): the view and projection matrices
PyBullet renders with (``computeViewMatrix``, ``computeProjectionMatrixFOV``, OpenGL's, column
major), and from them the 3×4 matrix P that takes a point of the world to its pixel, u = P x̃
(homogeneous; u right, v down from the image's top-left corner, in the convention of
``getCameraImage``'s arrays: pixel (row r, column c) has its centre at (c + 0.5, r + 0.5)).
The CPU renderer (TinyRenderer) samples pixel (r, c) at the normalised device coordinates
x = 2c/W − 1, y = 1 − 2(r + 1)/H (measured here: the centroids of a small sphere's pixels in the
segmentation mask fall at u = c + 0.03 ± 0.10, v = r + 1.00 ± 0.09 of the plain OpenGL mapping,
80 positions), hence the half-pixel shifts in :func:`pixel_matrix`.

iCub's cameras (the defaults of :class:`Camera`): 320×240 pixels and a focal length of 215.5
pixels (fx of the example calibration of the iCub documentation's ``stereoCalib`` page, 320×240:
215.483 and 215.622 for the two eyes), i.e. a horizontal field of view of 73° and a vertical one
of 58°. PyBullet's projection is an ideal pinhole with the principal point at the centre and no
distortion (the calibration's k1, k2 are not rendered).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pybullet as p


@dataclass(frozen=True)
class Camera:
    """A pinhole camera: image size (pixels), focal length (pixels), clipping planes (m)."""

    width: int = 320
    height: int = 240
    focal: float = 215.5
    near: float = 0.01
    far: float = 5.0

    def __post_init__(self) -> None:
        if self.width < 1 or self.height < 1:
            raise ValueError(f"image size must be positive, got {self.width}×{self.height}")
        if not self.focal > 0:
            raise ValueError(f"focal must be positive, got {self.focal}")
        if not 0 < self.near < self.far:
            raise ValueError(f"need 0 < near < far, got {self.near}, {self.far}")

    @property
    def vertical_fov_deg(self) -> float:
        """The vertical field of view PyBullet's projection takes (degrees)."""
        return math.degrees(2.0 * math.atan(0.5 * self.height / self.focal))

    def projection_matrix(self) -> np.ndarray:
        """PyBullet's projection matrix (4×4, row-major here; ``getCameraImage`` takes
        ``.T.ravel()``)."""
        flat = p.computeProjectionMatrixFOV(self.vertical_fov_deg, self.width / self.height,
                                            self.near, self.far)
        return np.array(flat, dtype=float).reshape(4, 4).T


def view_matrix(eye: np.ndarray, forward: np.ndarray, up: np.ndarray) -> np.ndarray:
    """PyBullet's view matrix (4×4, row-major here) of a camera at ``eye`` looking along
    ``forward`` with ``up`` upwards in the image (world frame)."""
    eye = np.asarray(eye, dtype=float)
    flat = p.computeViewMatrix(eye.tolist(), (eye + np.asarray(forward, dtype=float)).tolist(),
                               np.asarray(up, dtype=float).tolist())
    return np.array(flat, dtype=float).reshape(4, 4).T


def pixel_matrix(camera: Camera, view: np.ndarray) -> np.ndarray:
    """The 3×4 matrix P of a camera with view matrix ``view``: P x̃ ∝ (u, v, 1), from the
    clip coordinates c = Proj View x̃ as u = (c_x / c_w + 1) W / 2 + 1/2,
    v = (1 − c_y / c_w) H / 2 − 1/2 (the renderer's sampling, module docstring)."""
    clip = camera.projection_matrix() @ view
    W, H = camera.width, camera.height
    to_pixels = np.array([[W / 2, 0.0, W / 2 + 0.5], [0.0, -H / 2, H / 2 - 0.5],
                          [0.0, 0.0, 1.0]])
    return to_pixels @ clip[[0, 1, 3]]


def project(P: np.ndarray, X: np.ndarray) -> np.ndarray:
    """Pixels (…, 2) of points X (…, 3) through P (3×4); NaN behind the camera."""
    X = np.asarray(X, dtype=float)
    h = np.concatenate([X, np.ones(X.shape[:-1] + (1,))], axis=-1) @ P.T
    with np.errstate(divide="ignore", invalid="ignore"):
        uv = h[..., :2] / h[..., 2:3]
    return np.where(h[..., 2:3] > 0, uv, np.nan)


def render(camera: Camera, view: np.ndarray, client: int) -> np.ndarray:
    """The RGB image (H, W, 3, uint8) of the camera, PyBullet's CPU renderer (TinyRenderer)."""
    _, _, rgba, _, _ = p.getCameraImage(
        camera.width, camera.height, viewMatrix=view.T.ravel().tolist(),
        projectionMatrix=camera.projection_matrix().T.ravel().tolist(),
        renderer=p.ER_TINY_RENDERER, physicsClientId=client)
    return np.asarray(rgba, dtype=np.uint8).reshape(camera.height, camera.width, 4)[..., :3]
