"""Chapter 4, §4.4: learning the velocity kinematics online with XCSF (Fig 4.8-4.10).

* :func:`run_random_reaching` — Fig 4.8: with no bootstrap, the arm reaches random targets of
  the reachable space (precision 0.01 m, K_p = 5 s⁻¹, a new target on each success) while XCSF
  learns ν = J(q) q̇ from what the loop measures, one iteration per 10 ms step; compaction
  starts at a chosen iteration. Every ``eval_every`` iterations: MAE of the predicted
  x-velocity on held-out (q, q̇) and the micro- and macro-classifier counts.
* :func:`run_kp_versatility` — Fig 4.9: the model after compaction, frozen, drives the arm to a
  sequence of random goals with several operational gains.
* Fig 4.10 (the point-to-point task of §4.3.1 learnt from scratch) is
  :func:`redlearn.experiments.ch4.cases.run_under` with :func:`xcsf_factory`.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd
from tqdm import tqdm

from redlearn.control import ControlLoop, RandomGoals, Task, TaskController
from redlearn.control.models import AnalyticDynamics, AnalyticTaskModel
from redlearn.control.task_controllers import GoalAttempt
from redlearn.experiments.ch4.xcsf_data import DOF, _chunks, evaluation_set, iid_stream
from redlearn.experiments.ch4.xcsf_figures import ATTEMPT_CLASSES
from redlearn.experiments.common.learners import make_xcsf
from redlearn.experiments.common.sampling import reachable_goal_sampler
from redlearn.learners.kinematic_models import TWO_PI, XCSFTaskModel, wrap_joint
from redlearn.metrics import max_deviation
from redlearn.robots import AnalyticArm
from redlearn.sim import PyBulletArm


def xcsf_factory(params: dict[str, Any], seed: int, learn: bool = True):
    """A model factory for :mod:`redlearn.experiments.ch4.cases`: fresh (empty) XCSF models."""

    def factory() -> dict[str, XCSFTaskModel]:
        return {
            "ee": XCSFTaskModel(make_xcsf(params, seed), "ee", learn),
            "wrist": XCSFTaskModel(make_xcsf(params, seed + 10_000), "wrist", learn),
        }

    return factory


def _loop(sim, analytic, model, goals, kp, setup, exploration_std, seed) -> ControlLoop:
    task = Task("ee", model, goals, TaskController(2, kp=float(kp)))
    return ControlLoop(sim, [task], AnalyticDynamics(analytic), sv_tol=setup.sv_tol,
                       damping=setup.damping, exploration_std=exploration_std,
                       exploration_seed=seed)


def run_random_reaching(
    setup, params: dict[str, Any], xcsf_params: dict[str, Any], seed: int,
    progress: bool = False, data=None,
):
    """Fig 4.8 for one run. Returns (curve, goals table, metrics, trained XCSF). The held-out
    evaluation set comes from ``data`` (the seed's file of
    :mod:`redlearn.experiments.ch4.xcsf_data`) or, without it, from :func:`evaluation_set`
    (the same numbers)."""
    arm = setup.arm()
    analytic = AnalyticArm(arm)
    rng = np.random.default_rng([int(seed), 0])
    learner = make_xcsf(xcsf_params, seed)
    model = XCSFTaskModel(learner, "ee", learn=True)
    goals = RandomGoals(reachable_goal_sampler(analytic, rng), float(params["precision"]),
                        float(params["goal_timeout"]))
    Q, Qd, V, J = (evaluation_set(analytic, int(params["n_eval"]), seed) if data is None
                   else data_evaluation_set(data, int(params["n_eval"])))
    n_iter, every = int(params["iterations"]), int(params["eval_every"])
    rows = []

    def evaluate(it: int) -> None:
        rows.append({
            **evaluation_row(learner, Q, Qd, V, J, it),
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


def evaluation_row(learner, Q, Qd, V, J, it: int) -> dict[str, Any]:
    """One point of the Fig 4.8 curve: MAE of ν̂_x and ν̂_y on the held-out set, mean relative
    error ‖Ĵ − J‖_F/‖J‖_F of the Jacobian (Eq. 3.3), macro- and micro-classifiers."""
    pred = learner.predict(Q, Qd)  # z in joint units: the model maps it (z_low, z_high)
    J_hat = learner.predict_J(Q)
    rel = np.linalg.norm(J_hat - J, axis=(1, 2)) / np.linalg.norm(J, axis=(1, 2))
    return {
        "iteration": it, "mae_x": float(np.mean(np.abs(pred[:, 0] - V[:, 0]))),
        "mae_y": float(np.mean(np.abs(pred[:, 1] - V[:, 1]))),
        "jacobian_rel_err": float(np.mean(rel)),
        "n_macro": int(learner.n_macro), "n_micro": int(learner.n_micro),
    }


def data_evaluation_set(data, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """:func:`evaluation_set` from an ``eval`` file of
    :mod:`redlearn.experiments.ch4.xcsf_data`."""
    d = data.arrays("eval", ("q", "qd", "v", "J"))
    if d["q"].shape != (int(n), DOF):
        raise ValueError(f"{data.source}: an evaluation set of {n} asked, it holds "
                         f"{d['q'].shape[0]}; rerun the rule that writes it")
    return d["q"], d["qd"], d["v"], d["J"]


def run_iid(
    setup, params: dict[str, Any], iid: dict[str, Any], xcsf_params: dict[str, Any], seed: int,
    data=None,
):
    """Fig 4.8's learner on i.i.d. random samples instead of the reaching stream: the same
    XCSF (:func:`make_xcsf`, same seed), iterations, compaction start and evaluation
    (:func:`evaluation_set`, :func:`evaluation_row` every ``eval_every``), one sample
    q ~ U[0, 2π]³, q̇ ~ U[−qdot_max, qdot_max]³, ν = J(q) q̇ (Eq. 3.1, exact) per iteration
    (the Java XCSF protocol of SPEC.md). Returns (curve, metrics, trained XCSF); the metrics
    are those of :func:`reaching_metrics` without the goal counts, ``ch4.xcsf_iid.xcsf.*``.
    The evaluation set and the samples come from ``data`` (``{"eval": ..., "iid": ...}``,
    the seed's files of :mod:`redlearn.experiments.ch4.xcsf_data`) or, without it, are drawn
    here (the same numbers)."""
    analytic = AnalyticArm(setup.arm())
    learner = make_xcsf(xcsf_params, seed)
    n_iter, every = int(params["iterations"]), int(params["eval_every"])
    if data is None:
        Q, Qd, V, J = evaluation_set(analytic, int(params["n_eval"]), seed)
        Z, X, N = iid_stream(analytic, n_iter, every, float(iid["qdot_max"]), seed)
    else:
        Q, Qd, V, J = data_evaluation_set(data["eval"], int(params["n_eval"]))
        d = data["iid"].arrays("iid", ("z", "x", "v"))
        Z, X, N = d["z"], d["x"], d["v"]
        if Z.shape != (n_iter, DOF):
            raise ValueError(f"{data['iid'].source}: an i.i.d. stream of {n_iter} samples "
                             f"asked, it holds {Z.shape[0]}; rerun the rule that writes it")
    rows = [evaluation_row(learner, Q, Qd, V, J, 0)]
    done = 0
    for n in _chunks(n_iter, every):
        learner.partial_fit(Z[done:done + n], X[done:done + n], N[done:done + n])
        done += n
        if done % every == 0 or done == n_iter:
            rows.append(evaluation_row(learner, Q, Qd, V, J, done))
    curve = pd.DataFrame(rows)
    no_goals = pd.DataFrame({"reached": pd.Series(dtype=bool)})
    metrics = {
        k.replace("ch4.xcsf_reaching.", "ch4.xcsf_iid."): v
        for k, v in reaching_metrics(curve, no_goals, xcsf_params).items()
        if not k.endswith(("goals_attempted", "goal_success_rate"))
    }
    return curve, metrics, learner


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


def exponential_time(d0: float, precision: float, kp: float) -> float:
    """Time for the closed loop ξ̇ = K_p(ξ† − ξ) of Eq. 3.6, exact (J Ĵ⁺ = I), to bring the
    error from d0 under ``precision``: ‖e(t)‖ = d0·e^(−K_p t), so t = ln(d0/precision)/K_p."""
    return max(0.0, float(np.log(d0 / precision))) / float(kp) if d0 > 0 else 0.0


def classify_attempt(
    reached: bool, exact_reached: bool, t_exp: float, timeout: float, stall_ratio: float,
    stall_factor: float,
) -> str:
    """Why a goal attempt of Fig 4.9 ended as it did (one of :data:`ATTEMPT_CLASSES`):

    * ``reached`` — the learnt model brought the error under the precision in time;
    * ``timeout_short`` — missed, and even the exponential approach of an exact controller
      (:func:`exponential_time`) needs longer than the timeout;
    * ``singular`` — missed, and the exact-Jacobian controller replayed from the same state
      misses too although t_exp fits: the geometry (a singular or boundary configuration);
    * ``slow`` — the exact controller reaches it, the learnt one was still converging: the
      error fell by more than ``stall_factor`` over the last window (``stall_ratio`` = error at
      the end over the error one window earlier < stall_factor);
    * ``stalled`` — the exact controller reaches it, the learnt loop had stopped converging
      (a spurious equilibrium or a cycle of J Ĵ⁺ K_p e): a model error.
    """
    if reached:
        return "reached"
    if t_exp > timeout:
        return "timeout_short"
    if not exact_reached:
        return "singular"
    return "slow" if stall_ratio < stall_factor else "stalled"


def loop_gain_min_eig(J: np.ndarray, J_hat: np.ndarray) -> np.ndarray:
    """Smallest eigenvalue of the symmetric part of J Ĵ⁺ for each (J, Ĵ) of a batch: with
    q̇ = Ĵ⁺ K_p e (Eq. 3.6-3.7) the error obeys ė = −K_p J Ĵ⁺ e, so d‖e‖²/dt =
    −2K_p eᵀ sym(J Ĵ⁺) e; a negative value means some error directions grow (the loop can
    stall or drift there), 1 everywhere for an exact model (J J⁺ = I)."""
    M = J @ np.linalg.pinv(J_hat)
    return np.linalg.eigvalsh(0.5 * (M + np.swapaxes(M, 1, 2)))[:, 0]


def _exact_replay(sim, analytic, setup, q, qd, goal, kp, precision, timeout) -> float:
    """Time the exact-Jacobian controller (same loop, same K_p) needs from the state (q, q̇)
    to bring the end-effector within ``precision`` of ``goal``; NaN if not within ``timeout``."""
    sim.reset(q, qd)
    goals = RandomGoals(lambda: goal, precision, timeout)
    loop = _loop(sim, analytic, AnalyticTaskModel(analytic, "ee"), goals, kp, setup, 0.0, 0)
    for k in range(int(round(timeout / setup.dt)) + 1):
        loop.step(k * setup.dt)
        if goals.attempts:
            a = goals.attempts[0]
            return float(a.t_end) if a.reached else float("nan")
    return float("nan")


def attempt_diagnostics(
    rec, attempt, kp: float, timeout: float, learner, analytic: AnalyticArm, replay_sim,
    setup, params: dict[str, Any],
) -> dict[str, Any]:
    """Per-attempt measurements of Fig 4.9 that explain a miss: the initial error d0 and the
    exponential-approach time (:func:`exponential_time`), the exact controller's time from the
    same state, the learnt Jacobian's relative error ‖Ĵ − J‖_F/‖J‖_F (Eq. 3.3) and the
    fraction of the path inside some classifier's condition (coverage), the smallest singular
    value of the exact J along the path, the end configuration and the class
    (:func:`classify_attempt`)."""
    precision = float(params["precision"])
    t = rec.t
    i0 = int(np.searchsorted(t, attempt.t_start - 1e-9))
    i1 = min(int(np.searchsorted(t, attempt.t_end - 1e-9)), len(t) - 1)
    err = rec.errors[0]
    d0 = float(err[i0])
    t_exp = exponential_time(d0, precision, kp)
    q_path = wrap_joint(rec.q[i0:i1 + 1])
    J = np.array([analytic.jacobian(q, "ee") for q in q_path])
    J_hat = learner.predict_J(q_path)
    rel = np.linalg.norm(J_hat - J, axis=(1, 2)) / np.linalg.norm(J, axis=(1, 2))
    lam = loop_gain_min_eig(J, J_hat)
    # at a switch step the recorded error is already to the next goal: this attempt's own
    # errors are err[i0:i1], then attempt.error at its end
    own = np.append(err[i0:i1], attempt.error)
    window = max(1, int(round(float(params["stall_window"]) / setup.dt)))
    stall_ratio = float(own[-1] / own[max(0, len(own) - 1 - window)])
    exact_time = _exact_replay(replay_sim, analytic, setup, rec.q[i0], rec.qd[i0],
                               np.asarray(attempt.goal, float), kp, precision, timeout)
    q_end = wrap_joint(rec.q[i1])
    return {
        "kp": kp, "timeout": timeout, "t_start": attempt.t_start, "t_end": attempt.t_end,
        "reached": attempt.reached, "error": attempt.error,
        "goal_x": float(attempt.goal[0]), "goal_y": float(attempt.goal[1]),
        "goal_radius": float(np.linalg.norm(attempt.goal)),
        "d0": d0, "duration": float(attempt.t_end - attempt.t_start), "t_exp": t_exp,
        "exact_time": exact_time, "exact_reached": bool(np.isfinite(exact_time)),
        "err_min": float(own.min()), "stall_ratio": stall_ratio,
        "jac_rel_err_mean": float(rel.mean()), "jac_rel_err_end": float(rel[-1]),
        "covered_frac": float(np.mean(learner.match_counts(q_path) > 0)),
        "loop_eig_min_end": float(lam[-1]), "loop_eig_neg_frac": float(np.mean(lam < 0.0)),
        "sv_min": float(np.linalg.svd(J, compute_uv=False)[:, -1].min()),
        "q1_end": float(q_end[0]), "q2_end": float(q_end[1]), "q3_end": float(q_end[2]),
    }


def run_kp_versatility(
    setup, learner, params: dict[str, Any], seed: int
) -> tuple[pd.DataFrame, pd.DataFrame, dict[str, dict[str, Any]]]:
    """Fig 4.9: the frozen model after compaction reaches the same random goals with each K_p.

    Two protocols (the thesis gives no timeout): ``fixed``, a goal not reached within
    ``goal_timeout`` s is replaced, whatever K_p; ``gain_scaled`` (if
    ``timeout_time_constants`` is given), the timeout is max(goal_timeout, that many time
    constants 1/K_p of the exponential approach of Eq. 3.6) and the run is lengthened in
    proportion, so that the goal still pursued at the end (listed, ``finished`` False, not
    scored) is as rare. Each attempt is diagnosed (:func:`attempt_diagnostics`).
    Returns the error time series (fixed protocol), one row per goal attempt of both
    protocols, and metrics (those of the fixed protocol unsuffixed)."""
    arm = setup.arm()
    analytic = AnalyticArm(arm)
    fixed = float(params["goal_timeout"])
    timeouts = {"fixed": lambda kp: fixed}
    if params.get("timeout_time_constants") is not None:
        n_tau = float(params["timeout_time_constants"])
        timeouts["gain_scaled"] = lambda kp: max(fixed, n_tau / kp)
    series, tables = [], []
    with PyBulletArm(arm, setup.dt) as replay_sim:
        for protocol, timeout_of in timeouts.items():
            for kp in params["kps"]:
                timeout = timeout_of(float(kp))
                if protocol != "fixed" and timeout == fixed:  # the same run: its rows
                    tables += [{**r, "protocol": protocol} for r in tables
                               if r["protocol"] == "fixed" and r["kp"] == float(kp)]
                    continue
                rng = np.random.default_rng([int(seed), 3])  # the same goals, start per K_p
                q0 = rng.uniform(0.0, TWO_PI, DOF)
                goals = RandomGoals(reachable_goal_sampler(analytic, rng),
                                    float(params["precision"]), timeout)
                model = XCSFTaskModel(learner, "ee", learn=False)
                # a longer timeout gets a proportionally longer run: as many timeouts fit
                duration = float(params["duration"]) * timeout / fixed
                with PyBulletArm(arm, setup.dt, q0=q0) as sim:
                    loop = _loop(sim, analytic, model, goals, kp, setup, 0.0, seed)
                    rec = loop.run(duration)
                if protocol == "fixed":
                    series.append(pd.DataFrame({"kp": kp, "t": rec.t, "err": rec.errors[0],
                                                "ee_x": rec.frames["ee"][:, 0],
                                                "ee_y": rec.frames["ee"][:, 1]}))
                # the goal still pursued when the run ends: listed, not scored
                last = GoalAttempt(goals.t_start, float(rec.t[-1]), goals.goal, False,
                                   float(rec.errors[0][-1]))
                for a in [*goals.attempts, last]:
                    sel = (rec.t >= a.t_start - 1e-9) & (rec.t <= a.t_end + 1e-9)
                    path = rec.frames["ee"][sel]
                    row = attempt_diagnostics(rec, a, float(kp), timeout, learner, analytic,
                                              replay_sim, setup, params)
                    row["max_deviation"] = max_deviation(path) if len(path) > 1 else 0.0
                    row["protocol"] = protocol
                    row["finished"] = a is not last
                    row["class"] = classify_attempt(
                        a.reached, row["exact_reached"], row["t_exp"], timeout,
                        row["stall_ratio"], float(params["stall_factor"])
                    ) if a is not last else "unfinished"
                    tables.append(row)
    ts = pd.concat(series, ignore_index=True)
    att = pd.DataFrame(tables)
    return ts, att, kp_metrics(att)


def kp_metrics(att: pd.DataFrame) -> dict[str, dict[str, Any]]:
    """Ledger metrics of Fig 4.9: success rate (overall, per K_p), attempts, deviation; the
    fixed protocol unsuffixed, the gain-scaled one with ``_gain_timeout``; and the count of
    each miss class per protocol."""
    pre = "ch4.xcsf_kp.xcsf"
    metrics: dict[str, dict[str, Any]] = {}
    for protocol, suffix in (("fixed", ""), ("gain_scaled", "_gain_timeout")):
        every = att[att.protocol == protocol] if len(att) else att
        if protocol != "fixed" and not len(every):
            continue
        sub = every[every.finished] if len(every) else every
        n = len(sub)
        metrics[f"{pre}.goal_success_rate{suffix}"] = {
            "value": float(sub.reached.mean()) if n else float("nan"), "unit": "1"}
        metrics[f"{pre}.goals_attempted{suffix}"] = {"value": float(n), "unit": "1"}
        metrics[f"{pre}.deviation_mean{suffix}"] = {
            "value": float(sub.max_deviation.mean()) if n else float("nan"), "unit": "m"}
        for kp, g in sub.groupby("kp"):
            metrics[f"{pre}.kp{kp:g}.goal_success_rate{suffix}"] = {
                "value": float(g.reached.mean()), "unit": "1"}
        metrics[f"{pre}.unfinished_attempts{suffix}"] = {
            "value": float(len(every) - n), "unit": "1"}
        for cls in ATTEMPT_CLASSES[1:]:
            metrics[f"{pre}.misses_{cls}{suffix}"] = {
                "value": float((sub["class"] == cls).sum()) if n else 0.0, "unit": "1"}
    return metrics
