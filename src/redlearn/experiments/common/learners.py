"""LWPR and XCSF models built from a parameter mapping of the config (every chapter)."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from redlearn.experiments.common.sampling import TWO_PI

if TYPE_CHECKING:  # annotations only: AnalyticArm loads Pinocchio
    from redlearn.robots import AnalyticArm

XCSF_DOF = 3
"""XCSF's models are those of the 3-link arm (§4.4): z = q mod 2π, x = q̇, three joints."""

#: LWPR keyword arguments the pipeline may set (the rest keep the library defaults).
LWPR_KEYS = (
    "norm_in", "norm_out", "init_D", "init_alpha", "w_gen", "w_prune", "penalty", "diag_only",
    "update_D", "meta", "meta_rate", "init_lambda", "final_lambda", "tau_lambda", "init_S2",
    "add_threshold", "kernel",
)


def make_lwpr(params: dict[str, Any], n_in: int = 3, n_out: int = 2):
    """An LWPR model from a parameter mapping (unknown keys are an error)."""
    from redlearn.learners.lwpr import LWPR

    unknown = set(params) - set(LWPR_KEYS)
    if unknown:
        raise ValueError(f"unknown LWPR parameters: {sorted(unknown)}")
    return LWPR(n_in, n_out, **params)


def make_xcsf(params: dict[str, Any], seed: int):
    """XCSF(z = q mod 2π, x = q̇, y = ν) for the 3-link arm (Eq. 3.1), q mapped to [0, 1]."""
    from redlearn.learners.xcsf import XCSF

    return XCSF(XCSF_DOF, XCSF_DOF, 2, seed=int(seed), z_low=np.zeros(XCSF_DOF),
                z_high=np.full(XCSF_DOF, TWO_PI), **params)


def kinematics_dataset(
    analytic: AnalyticArm, frame: str, Q: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Positions (n, 2) and Jacobians (n, 2, dof) of ``frame`` at each configuration."""
    return analytic.positions_jacobians(Q, frame)
