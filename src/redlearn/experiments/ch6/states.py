"""Chapter 6's random states: i.i.d. (q, q̇, q̈) in §6.1.1's ranges labelled by the analytic
inverse dynamics, one generator per stream and seed. What :mod:`.data` writes to
``data/<profile>/ch6/`` and the stages read; kept apart from the control loops so that drawing
them loads neither the loop nor the simulator."""

from __future__ import annotations

from typing import Any

import numpy as np

from redlearn.experiments.common.learners import kinematics_dataset
from redlearn.experiments.common.sampling import TWO_PI, random_configurations, train_rng
from redlearn.robots.analytic import AnalyticArm

#: the frames whose positions the kinematic bootstrap of :func:`joint_bootstrap` records
KIN_FRAMES = ("ee", "wrist")


def random_states(
    rng: np.random.Generator, n: int, dof: int, qd_max: float, qdd_max: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """i.i.d. states (q, q̇, q̈) in the §6.1.1 ranges: q ~ U[0, 2π], q̇ ~ U[-qd_max, qd_max],
    q̈ ~ U[-qdd_max, qdd_max] on every joint, drawn in that order."""
    Q = rng.uniform(0.0, TWO_PI, (n, dof))
    Qd = rng.uniform(-qd_max, qd_max, (n, dof))
    Qdd = rng.uniform(-qdd_max, qdd_max, (n, dof))
    return Q, Qd, Qdd


def id_dataset(analytic: AnalyticArm, Q: np.ndarray, Qd: np.ndarray, Qdd: np.ndarray
               ) -> tuple[np.ndarray, np.ndarray]:
    """LWPR inputs [q, q̇, q̈] (t, 3·dof) and analytic torques τ = ID(q, q̇, q̈) (t, dof)."""
    return np.hstack([Q, Qd, Qdd]), analytic.inverse_dynamics_batch(Q, Qd, Qdd)


def trial_states(
    analytic: AnalyticArm, seed: int, n_samples: int, n_test: int, qd_max: float,
    qdd_max: float,
) -> tuple[tuple[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]:
    """Fig 6.1's data of one trial: the random bootstrap (inputs, torques) and the held-out
    states, each from its own generator of the seed (:mod:`.data`
    writes them to ``data/<profile>/ch6/id/``)."""
    dof = analytic.n
    train = id_dataset(analytic, *random_states(np.random.default_rng([int(seed), 60]),
                                                n_samples, dof, qd_max, qdd_max))
    test = id_dataset(analytic, *random_states(np.random.default_rng([int(seed), 61]),
                                               n_test, dof, qd_max, qdd_max))
    return train, test


def tasks_bootstrap(analytic: AnalyticArm, n: int, qd_max: float, qdd_max: float, seed: int
                    ) -> tuple[np.ndarray, np.ndarray]:
    """The LWPR ID's random bootstrap of Fig 6.2-6.4 (inputs, torques), from the seed's own
    generator (:mod:`.data` writes it to ``data/<profile>/ch6/tasks/``)."""
    return id_dataset(analytic, *random_states(
        np.random.default_rng([int(seed), 62]), int(n), analytic.n, qd_max, qdd_max))


def perturb_bootstrap(analytic: AnalyticArm, boot: dict[str, Any], n: int, seed: int
                      ) -> tuple[np.ndarray, np.ndarray]:
    """The random bootstrap without the force (§6.2, the 2-DOF arm): ``n`` i.i.d. states in
    Fig 6.1's ranges, labelled by the analytic inverse dynamics (the seed's stream, shared by
    both learners)."""
    rng = np.random.default_rng([int(seed), 67])
    return id_dataset(analytic, *random_states(
        rng, int(n), analytic.n, float(boot["qd_max"]), float(boot["qdd_max"])))


def joint_bootstrap(analytic: AnalyticArm, n_kin: int, n_id: int, qd_max: float,
                    qdd_max: float, seed: int):
    """The short random bootstraps' data: ``n_kin`` random configurations (chapter 4's
    stream of the seed) with the positions of each frame, and ``n_id`` random states with
    their torques (:mod:`.data` writes them to
    ``data/<profile>/ch6/joint/``). Returns (Q, frame -> positions, X, T)."""
    Q = random_configurations(train_rng(seed), int(n_kin))
    positions = {f: kinematics_dataset(analytic, f, Q)[0] for f in KIN_FRAMES}
    rng = np.random.default_rng([int(seed), 63])
    X, T = id_dataset(analytic, *random_states(
        rng, int(n_id), analytic.n, qd_max, qdd_max))
    return Q, positions, X, T
