"""Inverse kinematics used to set up initial configurations (not part of the control loops).

Iterates the RMRC update q ← q + J⁺(q)(ξ† − ξ(q)) (Eq. 1.29) from a guess, so that among the
infinity of solutions of a redundant arm it picks the one reached from that guess by
minimum-norm steps: a deterministic, reproducible choice.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from redlearn.control.linalg import pinv


def solve_ik(
    predict: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]],
    target: np.ndarray,
    guess: np.ndarray,
    tol: float = 1e-12,
    max_iter: int = 200,
    max_step: float = 0.2,
) -> np.ndarray:
    """Configuration whose point (given by ``predict(q) -> (ξ, J)``) is at ``target``.

    Raises:
        RuntimeError: if the target is not reached to ``tol`` (unreachable or singular).
    """
    q = np.asarray(guess, dtype=float).copy()
    target = np.asarray(target, dtype=float)
    for _ in range(max_iter):
        xi, J = predict(q)
        err = target - xi
        if np.linalg.norm(err) <= tol:
            return q
        dq = pinv(np.ascontiguousarray(J), 1e-9, 0.0) @ err
        norm = np.linalg.norm(dq)
        if norm > max_step:
            dq *= max_step / norm
        q = q + dq
    xi, _ = predict(q)
    raise RuntimeError(
        f"IK did not reach {target.tolist()} from {np.asarray(guess).tolist()}: "
        f"residual {np.linalg.norm(target - xi):.3g}"
    )
