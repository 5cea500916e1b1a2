"""Finding a coloured marker in an image (issue 29 §2): colour segmentation and the centroid.

A pixel belongs to the marker when its chromaticity (r, g, b) / (r + g + b), which shading does
not change, is within ``tolerance`` of the marker colour's, and it is not too dark to have one
(r + g + b ≥ ``min_brightness``); the marker's image position is the mean of its pixels'
centres (pixel (row r, column c) has its centre at (c + 0.5, r + 0.5), the convention of
:mod:`redlearn.vision.cameras`); it is missed (NaN) when fewer than ``min_pixels`` pixels match
(occluded, out of view, too far).

The test runs in one compiled pass over the pixels (:func:`_marker_pixels`). It gives the bits
of the whole-image array expressions it replaced (kept in the tests as the reference): each
pixel sums its three channels in the same order, divides, subtracts and compares as those
expressions did, and the centroid's sums are of pixel indices, integers, exact in any order.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from redlearn import numba_cache  # noqa: F401  (grouped cache stamp, first)


@njit(cache=True, error_model="numpy")  # 0/0 is NaN, as in numpy, not an exception
def _marker_pixels(rgb: np.ndarray, chroma: np.ndarray, tolerance: float,
                   min_brightness: float) -> tuple[int, int, int]:
    """(count, Σ row, Σ column) of the pixels of ``rgb`` (H, W, 3) whose chromaticity is
    within ``tolerance`` of ``chroma`` in every channel and whose r + g + b ≥
    ``min_brightness``. A black pixel's chromaticity is 0/0 = NaN: never within."""
    count = 0
    sum_rows = 0
    sum_cols = 0
    for r in range(rgb.shape[0]):
        for c in range(rgb.shape[1]):
            red = np.float64(rgb[r, c, 0])
            green = np.float64(rgb[r, c, 1])
            blue = np.float64(rgb[r, c, 2])
            total = red + green + blue
            if not total >= min_brightness:
                continue
            if not (abs(red / total - chroma[0]) <= tolerance
                    and abs(green / total - chroma[1]) <= tolerance
                    and abs(blue / total - chroma[2]) <= tolerance):
                continue
            count += 1
            sum_rows += r
            sum_cols += c
    return count, sum_rows, sum_cols


def detect(rgb: np.ndarray, color: tuple[int, int, int], tolerance: float = 0.1,
           min_brightness: int = 60, min_pixels: int = 3) -> np.ndarray:
    """The centroid (u, v) in pixels of the marker of ``color`` in ``rgb`` (H, W, 3), or NaNs."""
    rgb = np.asarray(rgb)
    if rgb.ndim != 3 or rgb.shape[2] != 3:
        raise ValueError(f"rgb must be (H, W, 3), got {rgb.shape}")
    if rgb.dtype == np.float16 or not rgb.dtype.isnative:
        rgb = rgb.astype(np.float64)  # types the kernel does not compile for; exact
    target = np.asarray(color, dtype=np.float64)
    if not target.sum() > 0:
        raise ValueError(f"the marker's colour must not be black, got {color}")
    count, sum_rows, sum_cols = _marker_pixels(rgb, target / target.sum(), float(tolerance),
                                               float(min_brightness))
    if count < max(min_pixels, 1):
        return np.full(2, np.nan)
    return np.array([sum_cols / count + 0.5, sum_rows / count + 0.5])
