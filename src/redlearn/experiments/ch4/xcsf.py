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

from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd
from tqdm import tqdm

from redlearn.control import ControlLoop, RandomGoals, Task, TaskController
from redlearn.control.models import AnalyticDynamics, AnalyticTaskModel
from redlearn.control.task_controllers import GoalAttempt
from redlearn.experiments.ch4.xcsf_data import DOF, _chunks, evaluation_set, iid_stream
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


#: classes of a goal attempt of Fig 4.9 (:func:`classify_attempt`), in the figure's order
ATTEMPT_CLASSES = ("reached", "timeout_short", "singular", "slow", "stalled")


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


def fig_kp_misses(att: pd.DataFrame, precision: float):
    """Why goals of Fig 4.9 are missed, every seed: (a) success rate per K_p under both
    protocols; (b) time to reach against the exponential-approach time ln(d0/p)/K_p of Eq. 3.6
    (learnt model, and the exact controller replayed from the same state); (c) the classes of
    the missed goals per K_p; (d) each finished attempt's fraction of the path where
    sym(J Ĵ⁺) has a negative eigenvalue against the learnt Jacobian's relative error."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fin = att[att.finished]
    fig, ax = plt.subplots(2, 2, figsize=(10.0, 7.6))
    a = ax[0, 0]
    kps = sorted(fin.kp.unique())
    width = 0.38
    for j, (protocol, label) in enumerate((("fixed", "fixed timeout"),
                                           ("gain_scaled", "timeout max(fixed, n/K_p)"))):
        sub = fin[fin.protocol == protocol]
        if not len(sub):
            continue
        rate = sub.groupby("kp").reached.mean().reindex(kps)
        a.bar(np.arange(len(kps)) + (j - 0.5) * width, rate, width, label=label)
    a.axhline(0.95, color="k", ls=":", lw=0.8, label="criterion 0.95")
    a.set_xticks(np.arange(len(kps)), [f"{k:g}" for k in kps])
    a.set_xlabel("K_p (s⁻¹)")
    a.set_ylabel("goals reached (finished attempts)")
    a.set_ylim(0, 1.05)
    a.legend(fontsize=7, loc="lower right")
    a.set_title("(a) success rate per gain", fontsize=9)
    a = ax[0, 1]
    fx = fin[fin.protocol == "fixed"]
    lim = max(float(fx.t_exp.max()), 1e-3) * 1.2 if len(fx) else 1.0
    for kp, g in fx.groupby("kp"):
        ok = g[g.reached]
        (line,) = a.plot(ok.t_exp, ok.duration, "o", ms=3, alpha=0.7, label=f"K_p = {kp:g}")
        a.plot(g.t_exp, g.exact_time, "+", ms=5, color=line.get_color(), alpha=0.7)
        miss = g[~g.reached]
        a.plot(miss.t_exp, miss.duration, "x", ms=7, mew=2, color=line.get_color())
    line_t = np.linspace(lim / 50.0, lim, 50)
    a.plot(line_t, line_t, "k-", lw=0.8, label="t = ln(d0/p)/K_p")
    a.set_xlabel("exponential-approach time ln(d0/0.01)/K_p (s)")
    a.set_ylabel("time to reach (s); × missed at timeout")
    a.set_yscale("log")
    a.legend(fontsize=7, ncol=2)
    a.set_title("(b) learnt model (o, ×) and exact controller (+) from the same state",
                fontsize=9)
    a = ax[1, 0]
    classes = list(ATTEMPT_CLASSES[1:])
    bottom = np.zeros(len(kps))
    for c in classes:
        n = fx[fx["class"] == c].groupby("kp").size().reindex(kps, fill_value=0).to_numpy()
        a.bar(np.arange(len(kps)), n, 0.6, bottom=bottom, label=c)
        bottom += n
    unf = att[(att.protocol == "fixed") & ~att.finished]
    unf_stuck = unf[unf.loop_eig_min_end < 0].groupby("kp").size().reindex(
        kps, fill_value=0).to_numpy()
    a.plot(np.arange(len(kps)), unf_stuck, "k_", ms=14, mew=2,
           label="unfinished at the end, sym(JĴ⁺) indefinite")
    a.set_xticks(np.arange(len(kps)), [f"{k:g}" for k in kps])
    a.set_xlabel("K_p (s⁻¹)")
    a.set_ylabel("missed goals (fixed protocol, all seeds)")
    a.legend(fontsize=7)
    a.set_title("(c) classes of the misses", fontsize=9)
    a = ax[1, 1]
    for reached, style, label in ((True, "o", "reached"), (False, "x", "missed")):
        g = fx[fx.reached == reached]
        a.plot(g.jac_rel_err_mean, g.loop_eig_neg_frac, style, ms=4 if reached else 7,
               alpha=0.6 if reached else 1.0, label=label)
    a.set_xlabel("mean ‖Ĵ − J‖_F / ‖J‖_F along the attempt")
    a.set_ylabel("fraction of the attempt with λ_min(sym(JĴ⁺)) < 0")
    a.legend(fontsize=7)
    a.set_title("(d) where the learnt Ĵ makes the loop indefinite (sym(JĴ⁺) ⊁ 0)", fontsize=9)
    for a in ax.flat:
        a.grid(alpha=0.3)
    fig.suptitle(f"Fig 4.9 diagnostics: {att.seed.nunique() if 'seed' in att else 1} runs, "
                 f"precision {precision:g} m", fontsize=10)
    fig.tight_layout()
    return fig


def miss_table(att: pd.DataFrame) -> pd.DataFrame:
    """Counts per (protocol, K_p): finished attempts, reached, each miss class, unfinished
    attempts, success rate over finished attempts."""
    rows = []
    for (protocol, kp), g in att.groupby(["protocol", "kp"], sort=True):
        fin = g[g.finished]
        row = {"protocol": protocol, "kp": kp, "timeout": float(g.timeout.iloc[0]),
               "finished": len(fin), "reached": int(fin.reached.sum())}
        for c in ATTEMPT_CLASSES[1:]:
            row[c] = int((fin["class"] == c).sum())
        row["unfinished"] = int((~g.finished).sum())
        row["success_rate"] = row["reached"] / len(fin) if len(fin) else float("nan")
        rows.append(row)
    return pd.DataFrame(rows)


# ------------------------------------------------------------------ Fig 4.10 over seeds
def path_novelty(q_before: np.ndarray, q_path: np.ndarray) -> float:
    """Mean joint-space distance (rad, on the torus q mod 2π) from each configuration of a
    path to the nearest configuration visited before it: how far a reach goes from the data
    the online model has learnt from (inf if nothing was visited before)."""
    from scipy.spatial import cKDTree

    if len(q_before) == 0:
        return float("inf")
    tree = cKDTree(wrap_joint(q_before), boxsize=TWO_PI)
    # a point at exactly 2π would fall outside the periodic box
    d, _ = tree.query(np.minimum(wrap_joint(q_path), np.nextafter(TWO_PI, 0.0)))
    return float(np.mean(d))


def posture_drift(t: np.ndarray, q: np.ndarray, t_ends: np.ndarray) -> np.ndarray:
    """For each reach k of the cyclic two-goal task of §4.3.1, the joint-space distance (rad,
    angles wrapped to [−π, π)) between the configurations at which reach k and reach k − 2
    arrived at the same goal; NaN for the first two. The task fixes only the end-effector
    (2 of 3 DOF): a nonzero value is the posture moving along the self-motion manifold."""
    idx = np.minimum(np.searchsorted(t, np.asarray(t_ends, float) - 1e-9), len(t) - 1)
    arrive = q[idx]
    out = np.full(len(idx), np.nan)
    if len(idx) > 2:
        d = np.mod(arrive[2:] - arrive[:-2] + np.pi, TWO_PI) - np.pi
        out[2:] = np.linalg.norm(d, axis=1)
    return out


def under_seed_table(
    runs: dict[int, tuple[pd.DataFrame, pd.DataFrame]], precision: float,
    final_window: Sequence[float] = (36.0, 40.0),
) -> pd.DataFrame:
    """One row per seed of Fig 4.10 (``runs``: seed -> (time series, reaches table)): reaches
    completed, the first and last reach (duration, deviation from the straight segment), when
    the last reach starts, its novelty (:func:`path_novelty`), whether it is straight
    (deviation ≤ precision, the ch4.xcsf.trajectories_straight_40s criterion), and over the
    reaches ending in ``final_window`` (Fig 4.10d: 36-40 s) the median deviation and the
    fraction that are straight."""
    lo, hi = float(final_window[0]), float(final_window[1])
    rows = []
    for seed, (ts, reaches) in sorted(runs.items()):
        q = ts[["q1", "q2", "q3"]].to_numpy()
        t = ts.t.to_numpy()
        row: dict[str, Any] = {"seed": seed, "n_reaches": len(reaches)}
        if len(reaches):
            first, last = reaches.iloc[0], reaches.iloc[-1]
            before = t < last.t_start - 1e-9
            during = (t >= last.t_start - 1e-9) & (t <= last.t_end + 1e-9)
            row.update({
                "first_duration": float(first.duration),
                "first_deviation": float(first.max_deviation),
                "last_t_start": float(last.t_start), "last_duration": float(last.duration),
                "deviation_final": float(last.max_deviation),
                "deviation_median": float(reaches.max_deviation.median()),
                "reach_time_mean": float(reaches.duration.mean()),
                "novelty_last": path_novelty(q[before], q[during]),
                "straight": bool(last.max_deviation <= precision),
            })
            drift = posture_drift(t, q, reaches.t_end.to_numpy())
            in_win = (reaches.t_end >= lo - 1e-9).to_numpy() & (
                reaches.t_end <= hi + 1e-9).to_numpy()
            row["posture_drift_mean"] = float(np.nanmean(drift)) if len(drift) > 2 else np.nan
            row["posture_drift_final_window"] = (
                float(np.nanmean(drift[in_win])) if np.any(in_win & np.isfinite(drift))
                else float("nan"))
            fin = reaches[(reaches.t_end >= lo - 1e-9) & (reaches.t_end <= hi + 1e-9)]
            row["final_window_reaches"] = len(fin)
            row["final_window_deviation_median"] = (
                float(fin.max_deviation.median()) if len(fin) else float("nan"))
            row["final_window_straight_frac"] = (
                float((fin.max_deviation <= precision).mean()) if len(fin) else float("nan"))
        rows.append(row)
    return pd.DataFrame(rows)


def fig_under_seeds(
    runs: dict[int, tuple[pd.DataFrame, pd.DataFrame]], table: pd.DataFrame, points,
    precision: float,
):
    """Fig 4.10 over every seed: the last completed reach of each run (small multiples, the
    straight segment dashed, straight runs titled in green)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n = len(runs)
    cols = min(5, n)
    rows = int(np.ceil(n / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(2.3 * cols, 2.3 * rows + 0.4), squeeze=False)
    pts = np.asarray(points, float)
    info = table.set_index("seed")
    for a, (seed, (ts, reaches)) in zip(axes.flat, sorted(runs.items()), strict=False):
        a.plot(pts[:, 0], pts[:, 1], "k--", lw=0.7)
        a.plot(pts[:, 0], pts[:, 1], "ko", ms=3)
        if len(reaches):
            last = reaches.iloc[-1]
            sel = (ts.t >= last.t_start - 1e-9) & (ts.t <= last.t_end + 1e-9)
            a.plot(ts.ee_x[sel], ts.ee_y[sel], "-", color="tab:blue", lw=1.2)
            r = info.loc[seed]
            a.set_title(f"s{seed}: {100 * r.deviation_final:.1f} cm, {int(r.n_reaches)} reaches",
                        fontsize=8, color="tab:green" if r.straight else "tab:red")
        else:
            a.set_title(f"s{seed}: no reach", fontsize=8, color="tab:red")
        a.set_aspect("equal", adjustable="datalim")
        a.tick_params(labelsize=6)
        a.grid(alpha=0.3)
    for a in list(axes.flat)[n:]:
        a.axis("off")
    fig.suptitle("Fig 4.10, every seed: the last completed reach of the 40 s run (green: "
                 f"within {100 * precision:g} cm of the straight segment)", fontsize=9)
    fig.tight_layout()
    return fig


def fig_under_deviation(
    runs: dict[int, tuple[pd.DataFrame, pd.DataFrame]], table: pd.DataFrame, precision: float,
):
    """Fig 4.10 over every seed: (a) each reach's largest deviation from the straight segment
    against the time it ends, one line per seed (green: the last reach is straight); (b) the
    last reach's deviation against its novelty (:func:`path_novelty`); (c) over the reaches
    ending in the last window, the median deviation against the posture drift
    (:func:`posture_drift`)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    info = table.set_index("seed")
    fig, ax = plt.subplots(1, 3, figsize=(14.0, 3.8))
    for seed, (_, reaches) in sorted(runs.items()):
        if not len(reaches):
            continue
        ok = bool(info.loc[seed].straight)
        ax[0].semilogy(reaches.t_end, reaches.max_deviation, "-", lw=0.8, alpha=0.7,
                       color="tab:green" if ok else "tab:red")
    ax[0].axhline(precision, color="k", ls=":", lw=0.8)
    ax[0].set_xlabel("end of the reach (s)")
    ax[0].set_ylabel("largest deviation from the segment (m)")
    ax[0].set_title("(a) deviation per reach, one line per seed", fontsize=9)
    t = table.dropna(subset=["deviation_final"])
    for ok, color in ((True, "tab:green"), (False, "tab:red")):
        g = t[t.straight == ok]
        ax[1].loglog(g.novelty_last, g.deviation_final, "o", color=color,
                     label="straight" if ok else "not straight")
        for _, r in g.iterrows():
            ax[1].annotate(f"{int(r.seed)}", (r.novelty_last, r.deviation_final), fontsize=6)
    ax[1].axhline(precision, color="k", ls=":", lw=0.8)
    ax[1].set_xlabel("novelty of the last reach: mean distance to visited q (rad)")
    ax[1].set_ylabel("deviation of the last reach (m)")
    ax[1].legend(fontsize=7)
    ax[1].set_title("(b) last reach against what the model has seen", fontsize=9)
    for ok, color in ((True, "tab:green"), (False, "tab:red")):
        g = t[t.straight == ok]
        ax[2].loglog(g.posture_drift_final_window, g.final_window_deviation_median, "o",
                     color=color, label="straight" if ok else "not straight")
        for _, r in g.iterrows():
            ax[2].annotate(f"{int(r.seed)}", (r.posture_drift_final_window,
                                              r.final_window_deviation_median), fontsize=6)
    ax[2].axhline(precision, color="k", ls=":", lw=0.8)
    ax[2].set_xlabel("posture drift between arrivals at the same goal (rad)")
    ax[2].set_ylabel("median deviation of the reaches (m)")
    ax[2].legend(fontsize=7)
    ax[2].set_title("(c) last window (Fig 4.10d): self-motion against deviation", fontsize=9)
    for a in ax:
        a.grid(alpha=0.3)
    fig.tight_layout()
    return fig
