"""Triangulation of a point seen by two (or more) cameras (issue 29 §2): the linear (DLT)
estimate from the cameras' pixel matrices (:func:`redlearn.vision.cameras.pixel_matrix`).

Each view gives two linear equations in the homogeneous point x̃, (u p₃ − p₁) x̃ = 0 and
(v p₃ − p₂) x̃ = 0 (pᵢ the rows of P); x̃ is the right singular vector of the smallest singular
value of the stacked equations (each row scaled to unit norm, which makes the answer independent
of the matrices' scales). Exact, up to rounding, for noise-free pixels.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np


def triangulate(Ps: Sequence[np.ndarray], uvs: Sequence[np.ndarray]) -> np.ndarray:
    """The point (3,) whose projections through ``Ps`` (3×4 each) are ``uvs`` (2 each), in
    the least-squares sense of the DLT; NaN if fewer than two views are finite."""
    rows = []
    for P, uv in zip(Ps, uvs, strict=True):
        uv = np.asarray(uv, dtype=float)
        if not np.all(np.isfinite(uv)):
            continue  # a miss: the marker was not found in that image
        rows += [uv[0] * P[2] - P[0], uv[1] * P[2] - P[1]]
    if len(rows) < 4:
        return np.full(3, np.nan)
    A = np.array(rows)
    A /= np.linalg.norm(A, axis=1, keepdims=True)
    x = np.linalg.svd(A)[2][-1]
    return x[:3] / x[3]
