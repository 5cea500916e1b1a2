"""Finding a coloured marker in an image (issue 29 §2): colour segmentation and the centroid.

A pixel belongs to the marker when its chromaticity (r, g, b) / (r + g + b), which shading does
not change, is within ``tolerance`` of the marker colour's, and it is not too dark to have one
(r + g + b ≥ ``min_brightness``); the marker's image position is the mean of its pixels'
centres (pixel (row r, column c) has its centre at (c + 0.5, r + 0.5), the convention of
:mod:`redlearn.vision.cameras`); it is missed (NaN) when fewer than ``min_pixels`` pixels match
(occluded, out of view, too far).
"""

from __future__ import annotations

import numpy as np


def detect(rgb: np.ndarray, color: tuple[int, int, int], tolerance: float = 0.1,
           min_brightness: int = 60, min_pixels: int = 3) -> np.ndarray:
    """The centroid (u, v) in pixels of the marker of ``color`` in ``rgb`` (H, W, 3), or NaNs."""
    rgb = np.asarray(rgb)
    if rgb.ndim != 3 or rgb.shape[2] != 3:
        raise ValueError(f"rgb must be (H, W, 3), got {rgb.shape}")
    total = rgb.astype(np.float64).sum(axis=2)
    target = np.asarray(color, dtype=np.float64)
    if not target.sum() > 0:
        raise ValueError(f"the marker's colour must not be black, got {color}")
    with np.errstate(invalid="ignore", divide="ignore"):
        chroma = rgb / total[..., None]
    close = np.abs(chroma - target / target.sum()).max(axis=2) <= tolerance
    rows, cols = np.nonzero(close & (total >= min_brightness))
    if rows.size < min_pixels:
        return np.full(2, np.nan)
    return np.array([cols.mean() + 0.5, rows.mean() + 0.5])
