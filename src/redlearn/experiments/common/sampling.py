"""Seeded random configurations and goals of the planar arm (§3.1.1, §4.2, §4.4)."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # annotations only: AnalyticArm loads Pinocchio
    from redlearn.robots import AnalyticArm

TWO_PI = 2.0 * np.pi


def train_rng(seed: int) -> np.random.Generator:
    """The generator of seed k's random bootstrap."""
    return np.random.default_rng([int(seed), 0])


def test_rng(seed: int) -> np.random.Generator:
    """The generator of seed k's held-out test set."""
    return np.random.default_rng([int(seed), 1])


def random_configurations(rng: np.random.Generator, n: int, dof: int = 3) -> np.ndarray:
    """q ~ U[0, 2π]^dof (§3.1.1: "chosen randomly between joint limits ... [0, 2π]")."""
    return rng.uniform(0.0, TWO_PI, size=(n, dof))


def reachable_goal_sampler(analytic: AnalyticArm, rng: np.random.Generator, dof: int = 3):
    """Goals in the reachable space: the end-effector of a random configuration of ``dof``
    joints (the 3-link arm's by default)."""

    def sample() -> np.ndarray:
        return analytic.position(rng.uniform(0.0, TWO_PI, dof), "ee")

    return sample
