"""Chapter 4, §4.2: initialising forward-kinematics models with LWPR on random data.

* :func:`bootstrap_curve` — Fig 4.2: NMSE of the task-space velocity Ĵ(q)·q̇ against J(q)·q̇
  (q̇ = 1 rad/s on every joint) on held-out random configurations, and receptive fields per
  output, as the random bootstrap grows.
* :func:`tuning_stage` — §4.2.1 / Table 4.1: one step of the parameter-by-parameter tuning of
  Klanke et al. (2008), each candidate value scored by that velocity NMSE.
* :func:`bootstrap_model` — a model of one point's forward kinematics trained on n random
  samples, the starting point of the learnt-model runs of §4.3.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd

from redlearn.learners.kinematic_models import TWO_PI
from redlearn.metrics import nmse
from redlearn.robots import AnalyticArm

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


def train_rng(seed: int) -> np.random.Generator:
    return np.random.default_rng([int(seed), 0])


def test_rng(seed: int) -> np.random.Generator:
    return np.random.default_rng([int(seed), 1])


def random_configurations(rng: np.random.Generator, n: int, dof: int = 3) -> np.ndarray:
    """q ~ U[0, 2π]^dof (§3.1.1: "chosen randomly between joint limits ... [0, 2π]")."""
    return rng.uniform(0.0, TWO_PI, size=(n, dof))


def kinematics_dataset(
    analytic: AnalyticArm, frame: str, Q: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Positions (n, 2) and Jacobians (n, 2, dof) of ``frame`` at each configuration."""
    xs = np.empty((len(Q), 2))
    js = np.empty((len(Q), 2, Q.shape[1]))
    for i, q in enumerate(Q):
        xs[i], js[i] = analytic.position_jacobian(q, frame)
    return xs, js


def velocity_nmse(model, Q: np.ndarray, J: np.ndarray, qdot: float = 1.0) -> float:
    """NMSE of Ĵ(q)·q̇ against J(q)·q̇, q̇ = qdot on every joint (§4.2.2), averaged over the
    task dimensions."""
    qd = np.full(Q.shape[1], float(qdot))
    _, J_hat = model.predict_J(Q)
    return nmse(J @ qd, np.asarray(J_hat) @ qd)


def coverage(model, Q: np.ndarray) -> float:
    """Fraction of configurations where the model has an output: at least one trustworthy
    receptive field active (LWPR reports an infinite-like confidence, 1e20, where none is)."""
    _, conf = model.predict_conf(Q)
    conf = np.asarray(conf)
    return float(np.mean(np.all(conf < 1e19, axis=-1)))


def bootstrap_curve(
    analytic: AnalyticArm, frame: str, params: dict[str, Any], checkpoints: Sequence[int],
    seed: int, n_test: int, qdot: float = 1.0,
) -> pd.DataFrame:
    """Fig 4.2 for one trial: metrics after each checkpoint number of random samples."""
    checkpoints = sorted(int(c) for c in checkpoints)
    Q = random_configurations(train_rng(seed), checkpoints[-1])
    X, _ = kinematics_dataset(analytic, frame, Q)
    Qt = random_configurations(test_rng(seed), n_test)
    Xt, Jt = kinematics_dataset(analytic, frame, Qt)
    model = make_lwpr(params)
    rows, done = [], 0
    for c in checkpoints:
        model.partial_fit(Q[done:c], X[done:c])
        done = c
        rfs = np.asarray(model.n_rfs)
        rows.append({
            "seed": seed, "n_samples": c,
            "nmse_vel": velocity_nmse(model, Qt, Jt, qdot),
            "nmse_pos": nmse(Xt, model.predict(Qt)),
            "coverage": coverage(model, Qt),
            **{f"rfs_out{k + 1}": int(r) for k, r in enumerate(rfs)},
            "rfs_mean": float(rfs.mean()),
        })
    return pd.DataFrame(rows)


def tuning_stage(
    analytic: AnalyticArm, frame: str, base: dict[str, Any], name: str,
    values: Sequence[Any], n_samples: int, seeds: Sequence[int], n_test: int,
    overrides: dict[str, Any] | None = None,
) -> pd.DataFrame:
    """Score each candidate value of one parameter (the others fixed to ``base``), mean over
    seeds; ``overrides`` are forced during this stage only (update_D off while init_D is
    swept, §5.2)."""
    rows = []
    for seed in seeds:
        Q = random_configurations(train_rng(seed), n_samples)
        X, _ = kinematics_dataset(analytic, frame, Q)
        Qt = random_configurations(test_rng(seed), n_test)
        _, Jt = kinematics_dataset(analytic, frame, Qt)
        for v in values:
            params = {**base, **(overrides or {}), name: v}
            model = make_lwpr(params)
            model.partial_fit(Q, X)
            rows.append({"parameter": name, "value": v, "seed": seed,
                         "nmse_vel": velocity_nmse(model, Qt, Jt),
                         "rfs_mean": float(np.mean(model.n_rfs))})
    return pd.DataFrame(rows)


def select_value(stage: pd.DataFrame) -> Any:
    """The candidate with the lowest mean velocity NMSE (ties: the first listed)."""
    means = stage.groupby("value", sort=False)["nmse_vel"].mean()
    return means.idxmin()


def bootstrap_model(
    analytic: AnalyticArm, frame: str, params: dict[str, Any], n_samples: int, seed: int
):
    """An LWPR model of ``frame``'s forward kinematics trained on n random samples."""
    Q = random_configurations(train_rng(seed), n_samples)
    X, _ = kinematics_dataset(analytic, frame, Q)
    model = make_lwpr(params)
    model.partial_fit(Q, X)
    return model


def lwpr_factory(paths: dict[str, str], learn: bool = True):
    """A model factory for :mod:`redlearn.experiments.ch4`: each call loads fresh copies of the
    bootstrapped models (frame -> saved LWPR file), so every run starts from the same models."""
    from redlearn.learners.kinematic_models import LWPRTaskModel
    from redlearn.learners.lwpr import LWPR

    def factory() -> dict[str, LWPRTaskModel]:
        return {frame: LWPRTaskModel(LWPR.load(path), frame, learn) for frame, path in
                paths.items()}

    return factory
