"""Chapter 4, §4.4: learning the velocity kinematics online with XCSF (Fig 4.8-4.10).

* :func:`run_random_reaching` — Fig 4.8: with no bootstrap, the arm reaches random targets of
  the reachable space (precision 0.01 m, K_p = 5 s⁻¹, a new target on each success) while XCSF
  learns ν = J(q) q̇ from what the loop measures, one iteration per 10 ms step; compaction
  starts at a chosen iteration. Every ``eval_every`` iterations: MAE of the predicted
  x-velocity on held-out (q, q̇) and the micro- and macro-classifier counts.
* :func:`run_kp_versatility` — Fig 4.9: the model after compaction, frozen, drives the arm to a
  sequence of random goals with several operational gains.
* Fig 4.10 (the point-to-point task of §4.3.1 learnt from scratch) is
  :func:`redlearn.experiments.ch4.run_under` with :func:`xcsf_factory`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd
from tqdm.auto import tqdm

from redlearn.control import ControlLoop, RandomGoals, Task, TaskController
from redlearn.control.models import AnalyticDynamics
from redlearn.learners.kinematic_models import TWO_PI, XCSFTaskModel
from redlearn.metrics import max_deviation
from redlearn.robots import AnalyticArm
from redlearn.sim import PyBulletArm

DOF = 3


def make_xcsf(params: dict[str, Any], seed: int):
    """XCSF(z = q mod 2π, x = q̇, y = ν) for the 3-link arm (Eq. 3.1), q mapped to [0, 1]."""
    from redlearn.learners.xcsf import XCSF

    return XCSF(DOF, DOF, 2, seed=int(seed), z_low=np.zeros(DOF), z_high=np.full(DOF, TWO_PI),
                **params)


def xcsf_factory(params: dict[str, Any], seed: int, learn: bool = True):
    """A model factory for :mod:`redlearn.experiments.ch4`: fresh (empty) XCSF models."""

    def factory() -> dict[str, XCSFTaskModel]:
        return {
            "ee": XCSFTaskModel(make_xcsf(params, seed), "ee", learn),
            "wrist": XCSFTaskModel(make_xcsf(params, seed + 10_000), "wrist", learn),
        }

    return factory


def evaluation_set(
    analytic: AnalyticArm, n: int, seed: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Held-out q ~ U[0, 2π]³, q̇ ~ U[−1, 1]³, ν = J(q) q̇ and J(q) of the end-effector (the
    protocol of SPEC.md's Java measurements)."""
    rng = np.random.default_rng([int(seed), 2])
    Q = rng.uniform(0.0, TWO_PI, (n, DOF))
    Qd = rng.uniform(-1.0, 1.0, (n, DOF))
    J = np.array([analytic.jacobian(q, "ee") for q in Q])
    return Q, Qd, np.einsum("tij,tj->ti", J, Qd), J


def reachable_goal_sampler(analytic: AnalyticArm, rng: np.random.Generator):
    """Goals in the reachable space: the end-effector of a random configuration."""

    def sample() -> np.ndarray:
        return analytic.position(rng.uniform(0.0, TWO_PI, DOF), "ee")

    return sample


def _loop(sim, analytic, model, goals, kp, setup, exploration_std, seed) -> ControlLoop:
    task = Task("ee", model, goals, TaskController(2, kp=float(kp)))
    return ControlLoop(sim, [task], AnalyticDynamics(analytic), sv_tol=setup.sv_tol,
                       damping=setup.damping, exploration_std=exploration_std,
                       exploration_seed=seed)


def run_random_reaching(
    setup, params: dict[str, Any], xcsf_params: dict[str, Any], seed: int,
    progress: bool = False,
):
    """Fig 4.8 for one run. Returns (curve, goals table, metrics, trained XCSF)."""
    arm = setup.arm()
    analytic = AnalyticArm(arm)
    rng = np.random.default_rng([int(seed), 0])
    learner = make_xcsf(xcsf_params, seed)
    model = XCSFTaskModel(learner, "ee", learn=True)
    goals = RandomGoals(reachable_goal_sampler(analytic, rng), float(params["precision"]),
                        float(params["goal_timeout"]))
    Q, Qd, V, J = evaluation_set(analytic, int(params["n_eval"]), seed)
    n_iter, every = int(params["iterations"]), int(params["eval_every"])
    rows = []

    def evaluate(it: int) -> None:
        pred = learner.predict(Q, Qd)  # z in joint units: the model maps it (z_low, z_high)
        J_hat = learner.predict_J(Q)
        rel = np.linalg.norm(J_hat - J, axis=(1, 2)) / np.linalg.norm(J, axis=(1, 2))
        rows.append({
            "iteration": it, "mae_x": float(np.mean(np.abs(pred[:, 0] - V[:, 0]))),
            "mae_y": float(np.mean(np.abs(pred[:, 1] - V[:, 1]))),
            "jacobian_rel_err": float(np.mean(rel)),
            "n_macro": int(learner.n_macro), "n_micro": int(learner.n_micro),
            "goals_reached": sum(a.reached for a in goals.attempts),
            "goals_missed": sum(not a.reached for a in goals.attempts),
        })

    q0 = rng.uniform(0.0, TWO_PI, DOF)
    with PyBulletArm(arm, setup.dt, q0=q0) as sim:
        loop = _loop(sim, analytic, model, goals, params["kp"], setup,
                     float(params["exploration_std"]), seed)
        evaluate(0)
        for k in tqdm(range(n_iter), desc=f"ch4.4 xcsf s{seed}", disable=not progress,
                      mininterval=2.0):
            loop.step(k * setup.dt)
            if (k + 1) % every == 0:
                evaluate(k + 1)
    curve = pd.DataFrame(rows)
    attempts = pd.DataFrame([
        {"t_start": a.t_start, "t_end": a.t_end, "goal_x": a.goal[0], "goal_y": a.goal[1],
         "reached": a.reached, "error": a.error} for a in goals.attempts
    ])
    return curve, attempts, reaching_metrics(curve, attempts, xcsf_params), learner


def _at(curve: pd.DataFrame, it: int) -> pd.Series:
    """The evaluation row at iteration ``it`` (the last one at or before it)."""
    sel = curve[curve.iteration <= it]
    return sel.iloc[-1]


def reaching_metrics(
    curve: pd.DataFrame, attempts: pd.DataFrame, xcsf_params: dict[str, Any]
) -> dict[str, dict[str, Any]]:
    """Per-run metrics of Fig 4.8 for the ledger."""
    pre = "ch4.xcsf_reaching.xcsf"
    last = curve.iloc[-1]
    start = xcsf_params.get("compaction_start")
    before = _at(curve, int(start)) if start is not None else last
    n_att = len(attempts)
    reached = int(attempts.reached.sum()) if n_att else 0
    return {
        f"{pre}.mae_x_final": {"value": float(last.mae_x), "unit": "m/s"},
        f"{pre}.mae_x_before_compaction": {"value": float(before.mae_x), "unit": "m/s"},
        f"{pre}.mae_ratio_after_before_compaction": {
            "value": float(last.mae_x / before.mae_x), "unit": "1"},
        f"{pre}.jacobian_rel_err_final": {"value": float(last.jacobian_rel_err), "unit": "1"},
        f"{pre}.macro_before_compaction": {"value": float(before.n_macro), "unit": "1"},
        f"{pre}.macro_final": {"value": float(last.n_macro), "unit": "1"},
        f"{pre}.macro_ratio_after_before_compaction": {
            "value": float(last.n_macro / before.n_macro), "unit": "1"},
        f"{pre}.micro_final": {"value": float(last.n_micro), "unit": "1"},
        f"{pre}.goals_attempted": {"value": float(n_att), "unit": "1"},
        f"{pre}.goal_success_rate": {
            "value": reached / n_att if n_att else float("nan"), "unit": "1"},
    }


def run_kp_versatility(
    setup, learner, params: dict[str, Any], seed: int
) -> tuple[pd.DataFrame, pd.DataFrame, dict[str, dict[str, Any]]]:
    """Fig 4.9: the frozen model after compaction reaches the same random goals with each K_p.
    Returns the error time series, one row per goal attempt, and metrics."""
    arm = setup.arm()
    analytic = AnalyticArm(arm)
    series, tables = [], []
    for kp in params["kps"]:
        rng = np.random.default_rng([int(seed), 3])  # the same goals and start for every K_p
        q0 = rng.uniform(0.0, TWO_PI, DOF)
        goals = RandomGoals(reachable_goal_sampler(analytic, rng), float(params["precision"]),
                            float(params["goal_timeout"]))
        model = XCSFTaskModel(learner, "ee", learn=False)
        with PyBulletArm(arm, setup.dt, q0=q0) as sim:
            loop = _loop(sim, analytic, model, goals, kp, setup, 0.0, seed)
            rec = loop.run(float(params["duration"]))
        series.append(pd.DataFrame({"kp": kp, "t": rec.t, "err": rec.errors[0],
                                    "ee_x": rec.frames["ee"][:, 0],
                                    "ee_y": rec.frames["ee"][:, 1]}))
        for a in goals.attempts:
            sel = (rec.t >= a.t_start - 1e-9) & (rec.t <= a.t_end + 1e-9)
            path = rec.frames["ee"][sel]
            tables.append({"kp": kp, "t_start": a.t_start, "t_end": a.t_end,
                           "reached": a.reached, "error": a.error,
                           "max_deviation": max_deviation(path) if len(path) > 1 else 0.0})
    ts = pd.concat(series, ignore_index=True)
    att = pd.DataFrame(tables)
    pre = "ch4.xcsf_kp.xcsf"
    metrics = {
        f"{pre}.goal_success_rate": {
            "value": float(att.reached.mean()) if len(att) else float("nan"), "unit": "1"},
        f"{pre}.goals_attempted": {"value": float(len(att)), "unit": "1"},
        f"{pre}.deviation_mean": {
            "value": float(att.max_deviation.mean()) if len(att) else float("nan"),
            "unit": "m"},
    }
    for kp, g in att.groupby("kp"):
        metrics[f"{pre}.kp{kp:g}.goal_success_rate"] = {"value": float(g.reached.mean()),
                                                       "unit": "1"}
    return ts, att, metrics


# ------------------------------------------------------------------ figures
def fig_learning_curve(curves: Sequence[pd.DataFrame], compaction_start: int | None):
    """Fig 4.8: MAE of the x-velocity (plain, left) and micro-/macro-classifiers (dashed,
    right) against iterations, mean ± std over runs."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    allc = pd.concat(curves, ignore_index=True)
    g = allc.groupby("iteration")
    m, s = g.mae_x.mean(), g.mae_x.std(ddof=1).fillna(0.0)
    fig, ax = plt.subplots(figsize=(6.8, 4.0))
    ax.plot(m.index, m, "-", color="tab:blue", label="MAE of ν̂_x")
    ax.fill_between(m.index, m - s, m + s, color="tab:blue", alpha=0.2)
    ax.set_xlabel("iterations (10 ms control steps)")
    ax.set_ylabel("MAE of the x velocity (m/s)", color="tab:blue")
    ax2 = ax.twinx()
    for col, style, label in (("n_micro", "--", "micro-classifiers"),
                              ("n_macro", ":", "macro-classifiers")):
        ax2.plot(g[col].mean().index, g[col].mean(), style, color="tab:red", label=label)
    ax2.set_ylabel("classifiers", color="tab:red")
    if compaction_start is not None:
        ax.axvline(compaction_start, color="0.5", lw=0.8)
    lines = ax.get_lines()[:1] + ax2.get_lines()
    ax.legend(lines, [ln.get_label() for ln in lines], fontsize=8, loc="upper right")
    ax.grid(alpha=0.3)
    ax.set_title(f"Fig 4.8: XCSF learning online while reaching (mean ± std, {len(curves)} "
                 "runs)", fontsize=10)
    fig.tight_layout()
    return fig


def fig_kp(ts: pd.DataFrame, precision: float):
    """Fig 4.9: end-effector error to successive random goals, one line per K_p."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.0, 3.8))
    for kp, g in ts.groupby("kp"):
        ax.semilogy(g.t, g.err, lw=1.0, label=f"K_p = {kp:g} s⁻¹")
    ax.axhline(precision, color="k", ls=":", lw=0.8, label="precision 0.01 m")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("‖ξ† − ξ‖ (m)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    ax.set_title("Fig 4.9: reaching successive goals with the compacted XCSF model", fontsize=10)
    fig.tight_layout()
    return fig
