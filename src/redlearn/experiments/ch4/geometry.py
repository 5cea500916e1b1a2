"""Independent geometric answers used to judge the controllers (§4.3).

The over-constrained case (§4.3.3) holds the end-effector on g1 and asks the wrist to reach g2.
Any configuration that keeps task 1 puts the wrist on the circle of radius l3 around g1, and
the wrist must also lie in the annulus l1 − l2 ≤ ‖w‖ ≤ l1 + l2 the first two links reach. The
smallest task-2 error any such configuration allows is computed here by geometry alone, with
no Jacobian and no controller.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np


def wrist_optimum(
    g1: np.ndarray, g2: np.ndarray, lengths: tuple[float, float, float], n_grid: int = 200_001
) -> tuple[float, np.ndarray]:
    """Minimum ‖w − g2‖ over wrist positions w with ‖w − g1‖ = l3 and
    |l1 − l2| ≤ ‖w‖ ≤ l1 + l2. Returns (distance, w*)."""
    l1, l2, l3 = lengths
    g1, g2 = np.asarray(g1, float), np.asarray(g2, float)
    r_lo, r_hi = abs(l1 - l2), l1 + l2

    def point(a: float) -> np.ndarray:
        return g1 + l3 * np.array([np.cos(a), np.sin(a)])

    def feasible(w: np.ndarray) -> bool:
        r = np.linalg.norm(w)
        return r_lo - 1e-12 <= r <= r_hi + 1e-12

    angles = np.linspace(-np.pi, np.pi, n_grid)
    pts = g1 + l3 * np.stack([np.cos(angles), np.sin(angles)], axis=1)
    radii = np.linalg.norm(pts, axis=1)
    ok = (radii >= r_lo) & (radii <= r_hi)
    if not np.any(ok):
        raise ValueError("no wrist position keeps the end-effector on g1: g1 is unreachable")
    dist = np.where(ok, np.linalg.norm(pts - g2, axis=1), np.inf)
    k = int(np.argmin(dist))
    # refine on the neighbouring grid interval (the grid step is 2π/n_grid)
    step = angles[1] - angles[0]
    from scipy.optimize import minimize_scalar  # imported on use: scipy.optimize costs 0.4 s

    res = minimize_scalar(
        lambda a: np.linalg.norm(point(a) - g2) if feasible(point(a)) else np.inf,
        bounds=(angles[k] - step, angles[k] + step), method="bounded",
        options={"xatol": 1e-12},
    )
    best = point(res.x) if np.isfinite(res.fun) and res.fun <= dist[k] else pts[k]
    return float(np.linalg.norm(best - g2)), best


def posture_at_distance(
    position: Callable[[np.ndarray], np.ndarray],
    goal: np.ndarray,
    distance: float,
    posture: np.ndarray,
) -> np.ndarray:
    """Configuration (q1, posture[1:]) whose end-effector is ``distance`` from ``goal``, with q1
    the root closest to posture[0] (the start of §4.3.2: "the initial error ... is 0.65m")."""
    posture = np.asarray(posture, float)
    goal = np.asarray(goal, float)

    def f(q1: float) -> float:
        q = posture.copy()
        q[0] = q1
        return float(np.linalg.norm(position(q) - goal) - distance)

    from scipy.optimize import brentq  # imported on use: scipy.optimize costs 0.4 s

    grid = posture[0] + np.linspace(-np.pi, np.pi, 721)
    vals = np.array([f(a) for a in grid])
    roots = [
        brentq(f, grid[i], grid[i + 1], xtol=1e-14)
        for i in range(len(grid) - 1)
        if np.sign(vals[i]) != np.sign(vals[i + 1])
    ]
    if not roots:
        raise ValueError(
            f"no q1 puts the end-effector {distance} m from {goal.tolist()} with posture "
            f"{posture[1:].tolist()}"
        )
    q1 = min(roots, key=lambda r: abs(r - posture[0]))
    q = posture.copy()
    q[0] = q1
    return q
