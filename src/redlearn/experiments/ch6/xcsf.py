"""Chapter 6, §6.1.2 (Fig 6.5): XCSF learns the inverse dynamics of the chapter 4 arm while it
reaches random goals.

The arm is driven as in §4.4 (random reachable goals for the end-effector, K_p = 5 s⁻¹,
precision 0.01 m, analytic kinematics and analytic inverse dynamics) and XCSF learns
ID_XCSF = XCSF_learn([q(t), q̇(t)], [q̈(t+dt)], [τ^con(t)]) (Eq. 6.2) from every step, one
population for the three torques, with the thesis's settings (at most 1,000
micro-classifiers, minimum condition size 0.25, no compaction, closest-classifier matching
on; the other parameters the Java defaults). Every ``eval_every`` steps: the mean absolute
error of the predictions made before each update since the last checkpoint (the error
"computed while performing random reaching"), per joint, and the macro- and
micro-classifiers.
"""

from __future__ import annotations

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
from redlearn.experiments.common.sampling import reachable_goal_sampler
from redlearn.experiments.common.setup import Setup
from redlearn.learners.dynamics_models import XCSFDynamicsModel
from redlearn.metrics import segment_reaches
from redlearn.robots.analytic import AnalyticArm

TWO_PI = 2.0 * np.pi


def make_xcsf_id(params: dict[str, Any], dof: int, qd_max: float, seed: int):
    """XCSF(z = (q mod 2π, q̇), x = q̈, y = τ) with z mapped from [0, 2π]ⁿ × [−qd_max, qd_max]ⁿ
    to [0, 1] (§6.1.2: the state "normalized by its maximum values chosen identically to the
    input normalization of LWPR")."""
    from redlearn.learners.xcsf import XCSF

    low = np.concatenate([np.zeros(dof), np.full(dof, -float(qd_max))])
    high = np.concatenate([np.full(dof, TWO_PI), np.full(dof, float(qd_max))])
    return XCSF(2 * dof, dof, dof, seed=int(seed), z_low=low, z_high=high, **params)


def run_learning_curve(
    setup: Setup, params: dict[str, Any], xcsf_params: dict[str, Any], seed: int,
    progress: bool = False, model=None, reading=None,
) -> tuple[pd.DataFrame, XCSFDynamicsModel]:
    """Fig 6.5 for one run: online MAE of each torque and the classifier counts every
    ``eval_every`` control steps over ``iterations`` steps of random reaching. ``model``: the
    learning dynamics model to watch instead of XCSF (anything with ``observe``,
    ``take_errors``, ``skipped`` and ``learner``: :class:`OnlineErrors`); its size columns are
    those of :func:`redlearn.experiments.ch6.readings.model_size`; ``reading`` its simulator.
    """
    from tqdm import tqdm

    from redlearn.experiments.ch6.readings import PRINTED, model_size

    reading = PRINTED if reading is None else reading

    arm = setup.arm()
    analytic = AnalyticArm(arm)
    dof = analytic.n
    rng = np.random.default_rng([int(seed), 65])
    goals = RandomGoals(reachable_goal_sampler(analytic, rng), float(params["precision"]),
                        float(params["goal_timeout"]))
    if model is None:
        model = XCSFDynamicsModel(make_xcsf_id(xcsf_params, dof, float(params["qd_max"]),
                                               seed), float(params["qd_max"]))
    n_iter, every = int(params["iterations"]), int(params["eval_every"])
    if n_iter < 1 or every < 1:
        raise ValueError("iterations and eval_every must be positive")
    q0 = rng.uniform(0.0, TWO_PI, dof)
    rows = []
    with reading.backend(arm, setup.dt, q0) as sim:
        task = Task("ee", AnalyticTaskModel(analytic, "ee"), goals,
                    TaskController(2, kp=float(params["kp"])))
        loop = ControlLoop(sim, [task], AnalyticDynamics(analytic), sv_tol=setup.sv_tol,
                           damping=setup.damping, observers=[model])
        for k in tqdm(range(n_iter), desc=f"ch6 xcsf id s{seed}", disable=not progress,
                      mininterval=2.0):
            loop.step(k * setup.dt)
            if (k + 1) % every == 0 or k + 1 == n_iter:
                err = model.take_errors()
                mae = err.mean(axis=0) if len(err) else np.full(dof, np.nan)
                rows.append({
                    "seed": seed, "iteration": k + 1,
                    **{f"mae_tau{j + 1}": float(mae[j]) for j in range(dof)},
                    **{(f"n_{k}" if k in ("macro", "micro") else k): int(v)
                       for k, v in model_size(model.learner).items()},
                    "skipped": int(model.skipped),
                    "goals_reached": sum(a.reached for a in goals.attempts),
                })
    return pd.DataFrame(rows), model


def run_metrics(curve: pd.DataFrame, max_pop: int, window: int) -> dict[str, dict[str, Any]]:
    """Per-run metrics of Fig 6.5: micro-classifiers at the end as a share of the maximum,
    growth of the macro-classifiers over the last ``window`` steps, the online MAE of τ1 over
    that window and the ratio of the other joints' MAE to it."""
    it = curve.iteration.to_numpy()
    end = int(it[-1])
    if window <= 0 or window >= end:
        raise ValueError(f"the stability window must lie in (0, {end}), got {window}")
    start = curve[it <= end - window]
    if start.empty:
        raise ValueError(f"no checkpoint at or before {end - window} steps")
    last = curve[it > end - window]
    fin = curve.iloc[-1]
    pre = "ch6.xcsf_id.xcsf"
    mae = {j: float(last[f"mae_tau{j}"].mean()) for j in (1, 2, 3) if f"mae_tau{j}" in curve}
    return {
        f"{pre}.micro_share_final": {"value": float(fin.n_micro) / float(max_pop), "unit": "1"},
        f"{pre}.macro_final": {"value": float(fin.n_macro), "unit": "1"},
        f"{pre}.macro_growth_last_window": {
            "value": float(fin.n_macro) / float(start.iloc[-1].n_macro) - 1.0, "unit": "1"},
        f"{pre}.mae_tau1_final": {"value": mae[1], "unit": "N m"},
        **{f"{pre}.mae_tau{j}_final": {"value": v, "unit": "N m"} for j, v in mae.items()
           if j != 1},
        f"{pre}.skipped_share": {"value": float(fin.skipped) / float(end), "unit": "1"},
    }


# ------------------------------------------------------------------ Fig 6.6
def run_point_to_point(
    setup: Setup, params: dict[str, Any], learner, qd_max: float, dynamics=None,
    name: str = "xcsf", reading=None, monitor=None,
) -> tuple[pd.DataFrame, dict[str, dict[str, Any]]]:
    """Fig 6.6 for one run: the §4.3.1 point-to-point task with analytic kinematics and the
    torques of the XCSF inverse dynamics (Eq. 6.3), learning on (Eq. 6.2), for
    ``params["duration"]`` s. A run whose torques stop being finite ends there (recorded in
    ``diverged_at``). ``dynamics``: another learnt inverse dynamics in its place (metrics
    under ``ch6.xcsf_p2p.<name>``), ``reading`` its simulator and loop
    (:mod:`redlearn.experiments.ch6.readings`), ``monitor`` a stability monitor."""
    from redlearn.control import GoalSequence
    from redlearn.control.ik import solve_ik
    from redlearn.experiments.ch6.readings import PRINTED

    arm = setup.arm()
    analytic = AnalyticArm(arm)
    start = np.asarray(params["start"], float)
    q0 = solve_ik(AnalyticTaskModel(analytic, "ee").predict, start,
                  np.asarray(params["ik_guess"], float))
    goals = GoalSequence([params["goal"], start], float(params["precision"]), cyclic=True)
    reading = PRINTED if reading is None else reading
    if dynamics is None:
        model = XCSFDynamicsModel(learner, qd_max, learn=bool(params["learn"]))
    else:
        model = dynamics
        model.learns = bool(params["learn"])
    n = int(round(float(params["duration"]) / setup.dt))
    t = np.arange(n) * setup.dt
    path = np.full((n, 2), np.nan)
    ref = np.full((n, 2), np.nan)
    qd_abs = np.full(n, np.nan)
    diverged_at = float("nan")
    with reading.backend(arm, setup.dt, q0) as sim:
        task = Task("ee", AnalyticTaskModel(analytic, "ee"), goals,
                    TaskController(2, kp=float(params["kp"])))
        loop = ControlLoop(sim, [task], model, sv_tol=setup.sv_tol,
                           damping=setup.damping, monitor=monitor,
                           **reading.loop_kwargs(params.get("velocity_gain")))
        for k in range(n):
            try:
                _, qd, _, _, xi, refs, _ = loop.step(t[k])
            except ValueError:  # non-finite torques from the learnt model
                diverged_at = float(t[k])
                break
            path[k] = xi[0]
            ref[k] = refs[0]
            qd_abs[k] = np.max(np.abs(qd))
    err = np.linalg.norm(ref - path, axis=1)
    ts = pd.DataFrame({"t": t, "ee_x": path[:, 0], "ee_y": path[:, 1], "err": err,
                       "qd_abs_max": qd_abs})
    ok = np.isfinite(err)
    reaches = (segment_reaches(t[ok], path[ok], [s.t for s in goals.switches],
                               [s.error for s in goals.switches]) if ok.any()
               else pd.DataFrame(columns=["straightness", "max_deviation"]))  # diverged at once
    nr = len(reaches)
    pre = f"ch6.xcsf_p2p.{name}"
    metrics = {
        f"{pre}.n_reaches": {"value": float(nr), "unit": "1"},
        f"{pre}.straightness_final": {
            "value": float(reaches.straightness.iloc[-1]) if nr else float("nan"), "unit": "1"},
        f"{pre}.deviation_final": {
            "value": float(reaches.max_deviation.iloc[-1]) if nr else float("nan"), "unit": "m"},
        f"{pre}.qd_abs_max": {
            "value": float(np.max(qd_abs[ok])) if ok.any() else float("nan"), "unit": "rad/s"},
        f"{pre}.diverged_at": {"value": diverged_at, "unit": "s"},
    }
    return ts, metrics
