"""Metrics of the thesis (§3.3) and of the task-combination experiments (§4.3)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd


# ---------------------------------------------------------------- prediction quality (§3.3)
def mse(y: np.ndarray, y_hat: np.ndarray) -> float:
    """Mean square error, (1/n_p) Σ (y_i − ŷ_i)²."""
    y, y_hat = np.asarray(y, float), np.asarray(y_hat, float)
    return float(np.mean((y - y_hat) ** 2))


def rmse(y: np.ndarray, y_hat: np.ndarray) -> float:
    """Root mean square error."""
    return float(np.sqrt(mse(y, y_hat)))


def mae(y: np.ndarray, y_hat: np.ndarray) -> float:
    """Mean absolute error, (1/n_p) Σ ‖y_i − ŷ_i‖ (rows are samples)."""
    d = np.asarray(y, float) - np.asarray(y_hat, float)
    return float(np.mean(np.abs(d) if d.ndim == 1 else np.linalg.norm(d, axis=1)))


def nmse(y: np.ndarray, y_hat: np.ndarray) -> float:
    """Normalised MSE, MSE / σ²(y), averaged over output dimensions (§3.3)."""
    y, y_hat = np.atleast_2d(np.asarray(y, float).T).T, np.atleast_2d(np.asarray(y_hat, float).T).T
    var = np.var(y, axis=0)
    if np.any(var <= 0):
        raise ValueError("NMSE is undefined for an output with zero variance")
    return float(np.mean(np.mean((y - y_hat) ** 2, axis=0) / var))


def nmae(y: np.ndarray, y_hat: np.ndarray) -> float:
    """Normalised MAE, Σ‖ŷ_i − y_i‖ / (n_p (max y − min y)) for a one-dimensional output (§3.3)."""
    y, y_hat = np.asarray(y, float).ravel(), np.asarray(y_hat, float).ravel()
    span = float(np.max(y) - np.min(y))
    if span <= 0:
        raise ValueError("NMAE is undefined for a constant output")
    return float(np.mean(np.abs(y_hat - y)) / span)


# ---------------------------------------------------------------- trajectories (§4.3)
def path_length(points: np.ndarray) -> float:
    """Length of a polyline given as (k, d) points."""
    points = np.asarray(points, float)
    if len(points) < 2:
        return 0.0
    return float(np.sum(np.linalg.norm(np.diff(points, axis=0), axis=1)))


def straightness(points: np.ndarray) -> float:
    """Path length over the straight-line distance between its ends (1 = a straight line)."""
    points = np.asarray(points, float)
    d = float(np.linalg.norm(points[-1] - points[0])) if len(points) else 0.0
    return path_length(points) / d if d > 0 else float("nan")


def max_deviation(points: np.ndarray) -> float:
    """Largest distance of a path's points from the straight segment joining its ends (m)."""
    points = np.asarray(points, float)
    a, b = points[0], points[-1]
    ab = b - a
    L2 = float(ab @ ab)
    if L2 == 0:
        return float(np.max(np.linalg.norm(points - a, axis=1)))
    s = np.clip((points - a) @ ab / L2, 0.0, 1.0)
    return float(np.max(np.linalg.norm(points - (a + s[:, None] * ab), axis=1)))


def segment_reaches(
    t: np.ndarray, path: np.ndarray, switch_times: Sequence[float],
    switch_errors: Sequence[float],
) -> pd.DataFrame:
    """One row per completed reach of a point-to-point task (§4.3.1): a reach runs from the
    previous goal switch (or t[0]) to the instant the goal is declared reached."""
    t = np.asarray(t, float)
    rows = []
    start = float(t[0])
    for k, (t_end, err) in enumerate(zip(switch_times, switch_errors, strict=True)):
        sel = (t >= start - 1e-9) & (t <= t_end + 1e-9)
        pts = path[sel]
        rows.append(
            {
                "reach": k,
                "t_start": start,
                "t_end": float(t_end),
                "duration": float(t_end) - start,
                "err_end": float(err),
                "path_length": path_length(pts),
                "straight_distance": float(np.linalg.norm(pts[-1] - pts[0])),
                "straightness": straightness(pts),
                "max_deviation": max_deviation(pts),
            }
        )
        start = float(t_end)
    return pd.DataFrame(
        rows,
        columns=["reach", "t_start", "t_end", "duration", "err_end", "path_length",
                 "straight_distance", "straightness", "max_deviation"],
    )


def max_after(t: np.ndarray, values: np.ndarray, t_from: float) -> float:
    """max of values over t ≥ t_from (NaN if no sample)."""
    t, values = np.asarray(t, float), np.asarray(values, float)
    sel = t >= t_from - 1e-9
    return float(np.max(values[sel])) if np.any(sel) else float("nan")


def mean_std_by(
    curves: Sequence[pd.DataFrame], key: str, columns: Sequence[str], count: str,
) -> pd.DataFrame:
    """Learning curves of several runs summarised at each value of ``key`` (a checkpoint):
    ``<column>_mean`` and ``<column>_std`` (sample std, 0 for a single run) of each column,
    and ``count`` runs."""
    allc = pd.concat(curves, ignore_index=True)
    g = allc.groupby(key)[list(columns)]
    out = g.mean().add_suffix("_mean").join(g.std(ddof=1).fillna(0.0).add_suffix("_std"))
    out[count] = allc.groupby(key).size()
    return out.reset_index()
