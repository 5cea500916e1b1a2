"""Chapter 4 with SSGPR forward-kinematics models (not in the thesis): §4.3's cases run with
models learnt by incremental sparse spectrum GP regression (Gijsberts & Metta 2013,
:class:`redlearn.learners.ssgpr.SSGPR`) exactly where the LWPR readings run.

The protocol is LWPR's (§3.1.1, §4.2-4.3): one model per controlled point (end effector,
wrist) learns ξ = FK(q) from seed k's random bootstrap (the file of :mod:`.ch4_data`, q ~
U[0, 2π]³), ``ch4.lwpr.bootstrap_under`` samples before §4.3.1 and ``bootstrap_combined``
before §4.3.2-4.3.3, and keeps learning from the measured positions during control; the
Jacobian the controllers use is the model's analytic derivative, [ξ̂, Ĵ] =
``predict_J(q)`` (what :class:`~redlearn.learners.kinematic_models.LWPRTaskModel` asks of any
learner with LWPR's API; q mod 2π changes nothing under the default sin/cos encoding).

* :func:`make_ssgpr` — an SSGPR model of one point from the ``ch4.ssgpr.params`` mapping; its
  random frequencies are drawn from the run's seed.
* :func:`bootstrap_models` — the models of one point after each bootstrap length, from one
  stream (as :func:`redlearn.experiments.ch4.lwpr.bootstrap_models`).
* :func:`ssgpr_factory` — the model factory of :func:`redlearn.experiments.ch4.cases.run_case`.
* :func:`jacobian_error` — ‖Ĵ − J‖_F / ‖J‖_F against the exact Jacobians, the accuracy that the
  choice of ``n_features`` rests on (``bench/bench_ch4_ssgpr.py``).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from redlearn.experiments.ch4.data import RandomData, make_random_data
from redlearn.robots import AnalyticArm

#: SSGPR keyword arguments the pipeline may set (``seed`` is the run's, the rest keep the
#: learner's defaults); the schema's ``ssgpr_params`` lists the same
SSGPR_KEYS = (
    "n_features", "length_scale", "signal_std", "noise_std", "forgetting", "encoding",
    "angle_dims", "warmup", "fit_samples", "fit_maxiter", "noise_floor",
)


def make_ssgpr(params: dict[str, Any], seed: int, n_in: int = 3, n_out: int = 2):
    """An SSGPR model of one point, q (n_in) -> ξ (n_out), from a parameter mapping (unknown
    keys are an error); ``seed`` draws its random frequencies."""
    from redlearn.learners.ssgpr import SSGPR

    unknown = set(params) - set(SSGPR_KEYS)
    if unknown:
        raise ValueError(f"unknown SSGPR parameters: {sorted(unknown)}")
    return SSGPR(n_in, n_out, seed=int(seed), **params)


def bootstrap_models(
    analytic: AnalyticArm, frame: str, params: dict[str, Any], budgets: Sequence[int], seed: int,
    data: RandomData | None = None,
):
    """SSGPR models of ``frame`` after each of ``budgets`` random samples of seed k's stream,
    from one stream: the model after n samples does not depend on the longer lengths (the
    warm-up takes the first ``warmup`` samples whatever the length). Yields (n, model) in
    increasing n. A length within the warm-up is an error: the model would still predict the
    mean position and a zero Jacobian. ``data``: the seed's file of :mod:`.ch4_data` (None:
    made here, the same numbers)."""
    budgets = sorted({int(b) for b in budgets})
    if data is None:
        data = make_random_data(analytic, seed, budgets[-1], 0, (frame,))
    Q, X = data.train(frame, budgets[-1])
    model = make_ssgpr(params, seed)
    done = 0
    for n in budgets:
        model.partial_fit(Q[done:n], X[done:n])
        done = n
        if model.warming_up:
            raise ValueError(f"{n} bootstrap samples end within the SSGPR warm-up of "
                             f"{model.params['warmup']}: lower ch4.ssgpr.params.warmup")
        yield n, model


def ssgpr_factory(paths: dict[str, str], learn: bool = True):
    """A model factory for :mod:`redlearn.experiments.ch4.cases`: each call loads fresh copies of
    the bootstrapped SSGPR models (frame -> saved file), so every run starts from the same
    models; :class:`LWPRTaskModel` serves any learner with LWPR's ``predict_J``/``update``."""
    from redlearn.learners.kinematic_models import LWPRTaskModel
    from redlearn.learners.ssgpr import SSGPR

    def factory() -> dict[str, LWPRTaskModel]:
        return {frame: LWPRTaskModel(SSGPR.load(path), frame, learn)
                for frame, path in paths.items()}

    return factory


def jacobian_error(J_hat: np.ndarray, J: np.ndarray) -> np.ndarray:
    """‖Ĵ − J‖_F / ‖J‖_F per configuration, (t,) for Jacobians (t, m, n)."""
    J_hat, J = np.asarray(J_hat, dtype=float), np.asarray(J, dtype=float)
    return np.linalg.norm(J_hat - J, axis=(-2, -1)) / np.linalg.norm(J, axis=(-2, -1))
