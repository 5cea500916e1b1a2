"""Velocity kinematics composed from sub-chain models (issue 28 §3; the future work of §7.2.2:
"learning local models of sub-parts of systems and ... how these smaller models are coupled").

A point at the end of a chain mounted on a moving base (a hand on an arm on the torso) is at

    p(q_b, q_c) = p_B(q_b) + R_B(q_b) a(q_c),

``p_B, R_B`` the base frame's pose (a function of the base's joints q_b only: the torso's for a
shoulder) and ``a`` the point in the base frame (a function of the chain's joints q_c only: the
arm's). Differentiating (the chain rule, with Ṙ_B a = ω_B × R_B a):

    ṗ = (J_v,B − [R_B a]× J_ω,B) q̇_b + R_B J_a q̇_c,

``J_v,B, J_ω,B`` the base frame's linear and angular Jacobians (6 × n_b together, world axes)
and ``J_a = ∂a/∂q_c`` (3 × n_c, base axes). Each factor can be learnt from its own
measurements: the base's model needs the base frame's *pose* measured (position and
orientation; on a real robot, e.g. a marker on the chest seen by a camera, or the torso's
encoders through the torso's own model), the chain's model the point's position in that frame.
"""

from __future__ import annotations

import numpy as np


def skew(v: np.ndarray) -> np.ndarray:
    """[v]×, the matrix of v × ·."""
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def compose_position_jacobian(rotation: np.ndarray, base_jacobian: np.ndarray,
                              local_position: np.ndarray, local_jacobian: np.ndarray
                              ) -> tuple[np.ndarray, np.ndarray]:
    """The point's Jacobian blocks (with respect to the base's joints, 3 × n_b, and the
    chain's, 3 × n_c) from the base frame's orientation ``R_B`` (3×3) and 6 × n_b Jacobian
    (linear rows first, world axes), and the point's position ``a`` and 3 × n_c Jacobian in the
    base frame."""
    R = np.asarray(rotation, dtype=float)
    Jb = np.asarray(base_jacobian, dtype=float)
    if R.shape != (3, 3) or Jb.ndim != 2 or Jb.shape[0] != 6:
        raise ValueError(f"rotation must be 3×3 and base_jacobian 6×n, got {R.shape} and "
                         f"{Jb.shape}")
    a = R @ np.asarray(local_position, dtype=float)
    J_base = Jb[:3] - skew(a) @ Jb[3:]
    J_chain = R @ np.asarray(local_jacobian, dtype=float)
    return J_base, J_chain
