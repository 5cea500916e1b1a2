"""What the thesis left undone (§4.5, §7.2.1): LWPR and XCSF compared on identical data.

For one seed, the same two streams feed every learner:

* ``random`` — the LWPR-style random bootstrap: q ~ U[0, 2π]³ (with q̇ ~ U[−1, 1]³), the data
  §4.2 gives LWPR and that the thesis never gave XCSF;
* ``reaching`` — the online stream of the arm reaching random goals (recorded once, with the
  exact models, so that it does not depend on any learner).

Learners (all end-effector models):

* ``<reading>_pos`` — LWPR learns ξ = FK(q); Ĵ is the derivative of the learnt model (§3.1.1);
  one learner per reading of Table 4.1's normalisation (``lwpr_pos``: as printed,
  ``lwpr_raw_pos``: norm_in 1);
* ``xcsf_vel_<N>`` — XCSF learns ν = J(q) q̇ directly (z = q, x = q̇; Ĵ = Σ F β / Σ F, §3.1.2),
  with at most N micro-classifiers;
* ``xcsf_pos_<N>`` — XCSF learns the position (z = q, x = q, offset 1): its local slopes are Ĵ,
  the LWPR way with XCSF.

Every learner is scored in the same space: NMSE of the predicted task-space velocity Ĵ(q)·q̇
against J(q)·q̇ (§4.2.2), on held-out random (q, q̇) (the whole joint space) and on a held-out
reaching run (where a controller goes), at checkpoints along the stream, with its model size
(receptive fields per output, macro-classifiers).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd

from redlearn.control import (
    AnalyticDynamics,
    AnalyticTaskModel,
    ControlLoop,
    RandomGoals,
    Task,
    TaskController,
)
from redlearn.experiments.common.learners import make_lwpr, make_xcsf
from redlearn.experiments.common.sampling import reachable_goal_sampler
from redlearn.learners.kinematic_models import TWO_PI, wrap_joint
from redlearn.metrics import nmse
from redlearn.robots import AnalyticArm
from redlearn.sim import PyBulletArm

DOF = 3


def random_stream(analytic: AnalyticArm, n: int, rng: np.random.Generator) -> dict[str, Any]:
    """q ~ U[0, 2π]³, q̇ ~ U[−1, 1]³ and the end-effector's ξ and ν = J q̇."""
    Q = rng.uniform(0.0, TWO_PI, (n, DOF))
    Qd = rng.uniform(-1.0, 1.0, (n, DOF))
    X, J = analytic.positions_jacobians(Q, "ee")
    return {"q": Q, "qd": Qd, "xi": X, "nu": np.einsum("tij,tj->ti", J, Qd), "J": J}


def reaching_stream(
    setup, analytic: AnalyticArm, n: int, seed: int, kp: float, precision: float,
    goal_timeout: float,
) -> dict[str, Any]:
    """n steps of the arm reaching random goals with the exact models (Algorithm 3), as
    measured: q, q̇, ξ and ν of the end-effector, and J(q)."""
    rng = np.random.default_rng([int(seed), 5])
    goals = RandomGoals(reachable_goal_sampler(analytic, rng), precision, goal_timeout)
    task = Task("ee", AnalyticTaskModel(analytic, "ee"), goals, TaskController(2, kp=kp))
    with PyBulletArm(setup.arm(), setup.dt, q0=rng.uniform(0.0, TWO_PI, DOF)) as sim:
        rec = ControlLoop(sim, [task], AnalyticDynamics(analytic), sv_tol=setup.sv_tol,
                          damping=setup.damping).run(n * setup.dt)
    J = np.array([analytic.jacobian(q, "ee") for q in rec.q])
    return {"q": rec.q, "qd": rec.qd, "xi": rec.frames["ee"], "J": J,
            "nu": np.einsum("tij,tj->ti", J, rec.qd)}


class _Learner:
    """One learner behind a common feed / Jacobian / size interface."""

    def __init__(self, name: str, kind: str, model) -> None:
        self.name, self.kind, self.model = name, kind, model

    def feed(self, s: dict[str, Any], lo: int, hi: int) -> None:
        q = wrap_joint(s["q"][lo:hi])
        if self.kind == "lwpr_pos":
            self.model.partial_fit(q, s["xi"][lo:hi])
        elif self.kind == "xcsf_vel":
            self.model.partial_fit(q, s["qd"][lo:hi], s["nu"][lo:hi])
        else:  # xcsf_pos
            self.model.partial_fit(q, q, s["xi"][lo:hi])

    def jacobian(self, Q: np.ndarray) -> np.ndarray:
        q = wrap_joint(Q)
        if self.kind == "lwpr_pos":
            return np.asarray(self.model.predict_J(q)[1])
        return np.asarray(self.model.predict_J(q))

    def size(self) -> float:
        if self.kind == "lwpr_pos":
            return float(np.mean(self.model.n_rfs))
        return float(self.model.n_macro)


def make_learners(
    lwpr_readings: dict[str, dict[str, Any]], xcsf_params: dict[str, Any], sizes: Sequence[int],
    n_samples: int, seed: int,
) -> list[_Learner]:
    """The learners of the comparison: one LWPR per reading (model name -> parameters), then
    XCSF, which compacts over the last third of the stream, as in §4.4 (100,000 of 150,000)."""
    learners = [_Learner(f"{model}_pos", "lwpr_pos", make_lwpr(dict(params)))
                for model, params in lwpr_readings.items()]
    start = int(round(n_samples * 2 / 3))
    for n in sizes:
        base = {**xcsf_params, "max_pop": int(n), "compaction_start": start}
        learners.append(_Learner(f"xcsf_vel_{n}", "xcsf_vel",
                                 make_xcsf({**base, "offset": 0.0}, seed)))
        learners.append(_Learner(f"xcsf_pos_{n}", "xcsf_pos",
                                 make_xcsf({**base, "offset": 1.0}, seed)))
    return learners


def velocity_nmse(J_hat: np.ndarray, J: np.ndarray, Qd: np.ndarray) -> float:
    """NMSE of Ĵ q̇ against J q̇ over the test set (mean over the two task axes)."""
    return nmse(np.einsum("tij,tj->ti", J, Qd), np.einsum("tij,tj->ti", J_hat, Qd))


def comparison_data(setup, params: dict[str, Any], seed: int) -> dict[str, dict[str, Any]]:
    """The four streams of one seed (the file of :mod:`.ch4_data`): ``random`` and
    ``reaching`` (n_samples each) that the learners learn, ``test_random`` and
    ``test_reaching`` (n_test each) they are scored on."""
    analytic = AnalyticArm(setup.arm())
    n, n_test = int(params["n_samples"]), int(params["n_test"])
    reach_kw = {"kp": float(params["kp"]), "precision": float(params["precision"]),
                "goal_timeout": float(params["goal_timeout"])}
    return {
        "random": random_stream(analytic, n, np.random.default_rng([int(seed), 4])),
        "reaching": reaching_stream(setup, analytic, n, seed, **reach_kw),
        "test_random": random_stream(analytic, n_test, np.random.default_rng([int(seed), 6])),
        "test_reaching": reaching_stream(setup, analytic, n_test, seed + 100_000, **reach_kw),
    }


def run_comparison(
    setup, params: dict[str, Any], lwpr_readings: dict[str, dict[str, Any]],
    xcsf_params: dict[str, Any], seed: int, data: dict[str, dict[str, Any]] | None = None,
) -> tuple[pd.DataFrame, dict[str, dict[str, dict[str, Any]]]]:
    """Learning curves of every learner on both streams, and the final metrics of each reading
    (see :func:`comparison_metrics`); ``data``: the seed's :func:`comparison_data` (read from
    its file; None: made here, the same numbers)."""
    n = int(params["n_samples"])
    checkpoints = sorted({int(c) for c in params["checkpoints"] if int(c) <= n} | {n})
    if data is None:
        data = comparison_data(setup, params, seed)
    for name in ("random", "reaching", "test_random", "test_reaching"):
        size = n if name in ("random", "reaching") else int(params["n_test"])
        if name not in data or data[name]["q"].shape[0] != size:
            raise ValueError(f"comparison data: stream {name!r} must hold {size} samples")
    streams = {"random": data["random"], "reaching": data["reaching"]}
    tests = {"random": data["test_random"], "reaching": data["test_reaching"]}
    rows = []
    for data, stream in streams.items():
        for learner in make_learners(lwpr_readings, xcsf_params, params["xcsf_sizes"], n,
                                     seed):
            done = 0
            for c in checkpoints:
                learner.feed(stream, done, c)
                done = c
                row = {"seed": seed, "data": data, "learner": learner.name, "n_samples": c,
                       "model_size": learner.size()}
                for tname, test in tests.items():
                    row[f"nmse_vel_{tname}"] = velocity_nmse(
                        learner.jacobian(test["q"]), test["J"], test["qd"])
                rows.append(row)
    curves = pd.DataFrame(rows)
    return curves, comparison_metrics(curves, list(lwpr_readings), xcsf_params, params)


def comparison_metrics(
    curves: pd.DataFrame, readings: Sequence[str], xcsf_params: dict[str, Any],
    params: dict[str, Any],
) -> dict[str, dict[str, dict[str, Any]]]:
    """The final metrics, one set per LWPR reading ``m`` (the ledger's model ``m_vs_xcsf``):
    ``ch4.compare.<m>_vs_xcsf.<data>.<learner>.<score>`` for that reading's LWPR and every
    XCSF learner, and the XCSF / LWPR ratio ``...<data>.xcsf_over_lwpr_nmse_reaching``."""
    n = curves.n_samples.max()
    final = curves[curves.n_samples == n]
    thesis_size = f"xcsf_vel_{int(xcsf_params.get('max_pop', params['xcsf_sizes'][0]))}"
    out: dict[str, dict[str, dict[str, Any]]] = {}
    for model in readings:
        pre = f"ch4.compare.{model}_vs_xcsf"
        own = f"{model}_pos"
        metrics: dict[str, dict[str, Any]] = {}
        for _, r in final.iterrows():
            if r.learner != own and not r.learner.startswith("xcsf_"):
                continue
            key = f"{pre}.{r.data}.{r.learner}"
            metrics[f"{key}.nmse_vel_random"] = {"value": float(r.nmse_vel_random), "unit": "1"}
            metrics[f"{key}.nmse_vel_reaching"] = {"value": float(r.nmse_vel_reaching),
                                                   "unit": "1"}
            metrics[f"{key}.model_size"] = {"value": float(r.model_size), "unit": "1"}
        for data in final.data.unique():
            f = final[final.data == data].set_index("learner")
            if thesis_size in f.index:
                metrics[f"{pre}.{data}.xcsf_over_lwpr_nmse_reaching"] = {
                    "value": float(f.loc[thesis_size, "nmse_vel_reaching"]
                                   / f.loc[own, "nmse_vel_reaching"]), "unit": "1"}
        out[f"{model}_vs_xcsf"] = metrics
    return out
