"""Chapter 6, §6.1.1 (Fig 6.2-6.4, Algorithm 5): two compatible tasks under torque control,
the inverse dynamics learnt by LWPR.

Task 1 holds the end-effector at ξ1† = (0.00, 0.50) m (K_p1 = 40 s⁻¹); task 2 sends the wrist
alternately to x = −0.15 and +0.15 m (K_p2 = 0.5 s⁻¹), the goal switching when it is within
0.001 m; projection method (Eq. 3.7), τ = ID(q, q̇, q̈*) with q̈* = (q̇* − q̇)/dt.

The learnt inverse dynamics is first bootstrapped on random states (Fig 6.1's protocol), then
refined along this very trajectory while the analytic ID drives the arm, with init_D 5 for
the receptive fields created then (Fig 6.2: "After few forward and backward movements, it
becomes possible to control the system as accurately as with the analytical model"). After
each number of refining movements in ``refine_movements`` a copy of the model controls the
arm on its own (learning on, §6.1.1: "Learning is still active during evaluation") from the
same start, and its end-effector error is compared with the analytic ID's (Fig 6.4).
"""

from __future__ import annotations

import copy
from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd

from redlearn.control import (
    AnalyticDynamics,
    AnalyticTaskModel,
    ControlLoop,
    FixedGoal,
    GoalSequence,
    Task,
    TaskController,
)
from redlearn.control.ik import solve_ik
from redlearn.control.stability import StabilityMonitor
from redlearn.experiments.ch6.readings import PRINTED, ExcitedDynamics, Reading, model_size
from redlearn.experiments.ch6.states import tasks_bootstrap
from redlearn.experiments.common.setup import Setup
from redlearn.learners.dynamics_models import LWPRDynamicsModel, RegressionDynamicsModel
from redlearn.robots.analytic import AnalyticArm
from redlearn.sim.pybullet_backend import PyBulletArm

FRAMES = ("wrist", "ee")


def start_posture(analytic: AnalyticArm, ee_goal: Sequence[float], wrist_x: float,
                  guess: Sequence[float]) -> np.ndarray:
    """The configuration with the end-effector at ``ee_goal`` and the wrist at x =
    ``wrist_x`` (three equations, three joints), by RMRC steps from ``guess``."""
    def stacked(q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        xe, Je = analytic.position_jacobian(q, "ee")
        xw, Jw = analytic.position_jacobian(q, "wrist")
        return np.concatenate([xe, xw[:1]]), np.vstack([Je, Jw[:1]])

    return solve_ik(stacked, np.array([*ee_goal, wrist_x], dtype=float), np.asarray(guess))


def _tasks(analytic: AnalyticArm, params: dict[str, Any], kinematics: dict | None = None
           ) -> tuple[list[Task], GoalSequence]:
    """Task 1 (end-effector, fixed) and task 2 (wrist x, alternating goals), with the
    analytic kinematics or the task models in ``kinematics`` (frame -> model)."""
    kin = kinematics or {f: AnalyticTaskModel(analytic, f) for f in ("ee", "wrist")}
    wrist_goals = GoalSequence([[float(x)] for x in params["wrist_goals"]],
                               float(params["precision"]))
    t1 = Task("ee", kin["ee"], FixedGoal(params["ee_goal"]),
              TaskController(2, kp=float(params["kp1"])))
    t2 = Task("wrist", kin["wrist"], wrist_goals,
              TaskController(1, kp=float(params["kp2"])), components=(0,))
    return [t1, t2], wrist_goals


def _loop(setup: Setup, analytic: AnalyticArm, sim: PyBulletArm, params: dict[str, Any],
          dynamics, observers=(), kinematics: dict | None = None,
          reading: Reading = PRINTED, monitor=None) -> tuple[ControlLoop, GoalSequence]:
    tasks, goals = _tasks(analytic, params, kinematics)
    loop = ControlLoop(sim, tasks, dynamics, method="projection", record_frames=FRAMES,
                       sv_tol=setup.sv_tol, damping=setup.damping, observers=observers,
                       monitor=monitor, **reading.loop_kwargs(params.get("velocity_gain")))
    return loop, goals


def stability_monitor(setup: Setup, analytic: AnalyticArm, params: dict[str, Any],
                      reading: Reading, every: int) -> StabilityMonitor:
    """The stability monitor of a run of this stage and reading (its K_v and law)."""
    gain = reading.loop_kwargs(params.get("velocity_gain"))["velocity_gain"]
    return StabilityMonitor(analytic, setup.dt, gain, reading.law, every,
                            implicit_coriolis=reading.integration == "arboris")


def run_test(setup: Setup, analytic: AnalyticArm, q0: np.ndarray, params: dict[str, Any],
             dynamics, kinematics: dict | None = None, reading: Reading = PRINTED,
             monitor: StabilityMonitor | None = None) -> tuple[pd.DataFrame, dict[str, float]]:
    """The two tasks for ``params["duration"]`` s from q0 with ``dynamics`` giving the
    torques (and ``kinematics`` the task models, analytic if None), in the reading's simulator
    and loop; its time series and scores (end-effector error after ``settle_time``, wrist
    goals reached). ``monitor`` records the velocity loop's stability margin along it."""
    with reading.backend(setup.arm(), setup.dt, q0) as sim:
        loop, goals = _loop(setup, analytic, sim, params, dynamics, kinematics=kinematics,
                            reading=reading, monitor=monitor)
        rec = loop.run(float(params["duration"]), stop_on_divergence=True)
    settle = rec.t >= float(params["settle_time"])
    err1 = rec.errors[0]
    ts = pd.DataFrame({
        "t": rec.t, **{f"q{i + 1}": rec.q[:, i] for i in range(rec.q.shape[1])},
        **{f"tau{i + 1}": rec.tau[:, i] for i in range(rec.q.shape[1])},
        **{f"{f}_{a}": rec.frames[f][:, k] for f in FRAMES for k, a in enumerate("xy")},
        "goal2_x": rec.goals[1][:, 0], "err1": err1, "err2": rec.errors[1],
    })
    finite = bool(np.all(np.isfinite(err1)))
    scores = {
        "ee_err_max": float(np.max(err1[settle])) if finite else float("nan"),
        "ee_err_mean": float(np.mean(err1[settle])) if finite else float("nan"),
        "wrist_movements": float(len(goals.switches)),
        "diverged_at": float(rec.diverged_at),
    }
    return ts, scores


def refine_and_test(
    setup: Setup, params: dict[str, Any], boot: dict[str, Any], seed: int,
    progress: bool = False, refined: list | None = None, data=None,
    reading: Reading = PRINTED, learner_params: dict[str, Any] | None = None,
    stability: list | None = None, stability_every: int = 5,
) -> tuple[pd.DataFrame, dict[str, pd.DataFrame], dict[str, dict[str, dict[str, Any]]]]:
    """Fig 6.2-6.4 with analytic kinematics, one seed: the analytic-ID run, then the learnt ID
    bootstrapped on ``boot["n_samples"]`` random states, refined along the task for each count
    of ``params["refine_movements"]`` and tested after it. Returns the table (one row per
    count), the time series (``analytic`` and the reading's name, the most refined model) and
    the metrics of each model. If ``refined`` is a list, the most refined model (as it was
    before its test) is appended to it: the learnt-kinematics condition starts from it. The
    bootstrap states come from ``data`` (stream ``tasks``) or, without it, from
    :func:`bootstrap_states` (the same numbers).

    ``reading`` (:mod:`redlearn.experiments.ch6.readings`) gives the learner (from
    ``learner_params``, Table 6.1's ``boot["params"]`` if None), the simulator and the loop of
    every run, and how the refinement runs (excitation, w_gen, a fresh model, its lengths,
    init_D). If ``stability`` is a list, the stability monitor's frame of each test run
    (:class:`~redlearn.control.stability.StabilityMonitor`, one command in
    ``stability_every``) is appended to it, with its refinement count in ``refine_movements``.
    """
    analytic = AnalyticArm(setup.arm())
    q0 = start_posture(analytic, params["ee_goal"], float(params["wrist_goals"][-1]),
                       params["start_guess"])
    ts_analytic, s_analytic = run_test(setup, analytic, q0, params, AnalyticDynamics(analytic),
                                       reading=reading)
    dof = analytic.n
    refine = dict(reading.refine)
    learner = reading.make_learner(setup.arm(), boot["params"] if learner_params is None
                                   else learner_params, seed)
    if not refine.get("fresh", False):
        if data is None:
            X, T = tasks_bootstrap(analytic, int(boot["n_samples"]), float(boot["qd_max"]),
                                    float(boot["qdd_max"]), seed)
        else:
            X, T = data.states("train", int(boot["n_samples"]), dof)
        learner.partial_fit(X, T)
    is_lwpr = reading.learner == "lwpr"
    boot_rfs = model_size(learner).get("rfs_total", -1.0)  # -1: not a receptive-field model
    if is_lwpr:
        learner.set_init_D(float(refine.get("init_D", params["refine_init_D"])))
        w_gen_test = float(learner.params["w_gen"])
        if refine.get("w_gen") is not None:
            learner.set_w_gen(float(refine["w_gen"]))
    counts = sorted(int(m) for m in refine.get("movements", params["refine_movements"]))
    wrap = LWPRDynamicsModel if is_lwpr else RegressionDynamicsModel
    excitation = float(refine.get("excitation", 0.0))
    driver = (ExcitedDynamics(analytic, excitation, seed) if excitation > 0
              else AnalyticDynamics(analytic))
    rows, ts_learnt = [], None
    # the refinement: the analytic ID drives the arm along the task while the model learns
    # (Eq. 6.1)
    watcher = wrap(learner, learn=True)
    with reading.backend(setup.arm(), setup.dt, q0) as sim:
        drive, goals = _loop(setup, analytic, sim, params, driver, observers=[watcher],
                             reading=reading)
        k, t, max_steps = 0, 0.0, int(round(float(params["refine_timeout"]) / setup.dt))
        for m in counts:
            while len(goals.switches) < m and k < max_steps:
                drive.step(t)
                k += 1
                t = k * setup.dt
            reached = len(goals.switches) >= m
            model = copy.deepcopy(learner)
            if is_lwpr and refine.get("w_gen") is not None:
                model.set_w_gen(w_gen_test)  # the refinement's threshold, not the test's
            if refined is not None and m == counts[-1]:
                refined.append(copy.deepcopy(model))
            # receptive fields the refinement created (all outputs), counted before the test
            new_rfs = (model_size(model)["rfs_total"] - boot_rfs) if boot_rfs >= 0 else -1.0
            monitor = (stability_monitor(setup, analytic, params, reading, stability_every)
                       if stability is not None else None)
            ts, s = run_test(setup, analytic, q0, params, wrap(model, learn=True),
                             reading=reading, monitor=monitor)
            if monitor is not None:
                frame = monitor.frame()
                frame.insert(0, "refine_movements", m)
                stability.append(frame)
            size = model_size(model)
            rows.append({"seed": seed, "refine_movements": m, "refine_reached": reached,
                         "refine_time": t, "refine_new_rfs": int(new_rfs),
                         "rfs_max": int(size["rfs_max"]) if "rfs_max" in size else -1, **s})
            ts_learnt = ts
    table = pd.DataFrame(rows)
    ratio = float(params["accuracy_ratio"])
    ok = table[table.ee_err_max <= ratio * s_analytic["ee_err_max"]]
    needed = float(ok.refine_movements.min()) if len(ok) else float("nan")
    last = table.iloc[-1]
    name = reading.name

    def unit(k: str) -> str:
        return "m" if k.startswith("ee") else "s" if k == "diverged_at" else "1"

    metrics = {
        "analytic": {f"ch6.tasks.analytic.{k}": {"value": v, "unit": unit(k)}
                     for k, v in s_analytic.items()},
        name: {
            **{f"ch6.tasks.{name}.{k}": {"value": float(last[k]), "unit": unit(k)}
               for k in s_analytic},
            f"ch6.tasks.{name}.ee_err_max_unrefined": {
                "value": float(table.iloc[0].ee_err_max), "unit": "m"},
            f"ch6.tasks.{name}.refine_movements_needed": {"value": needed, "unit": "1"},
        },
    }
    if int(last["refine_new_rfs"]) >= 0:  # LWPR: the fields the longest refinement created
        metrics[name][f"ch6.tasks.{name}.refine_new_rfs"] = {
            "value": float(last["refine_new_rfs"]), "unit": "1"}
    return table, {"analytic": ts_analytic, name: ts_learnt}, metrics


# ------------------------------------------------------------------ learnt kinematics
def run_learnt_kinematics(
    setup: Setup, params: dict[str, Any], id_model, kinematics: dict[str, Any], condition: str,
    learnt_id_metrics: dict[str, dict[str, Any]] | None = None, reading: Reading = PRINTED,
    monitor: StabilityMonitor | None = None,
) -> tuple[pd.DataFrame, dict[str, dict[str, Any]]]:
    """Fig 6.3-6.4's third condition, one seed: learnt kinematics (``kinematics``: frame ->
    LWPR forward-kinematics model, chapter 4's bootstrap) and the learnt inverse dynamics
    ``id_model`` (the seed's most refined LWPR ID), both learning during the run, from the
    same start as the other conditions. Metrics under ``ch6.tasks.<condition>.``; with the
    same seed's learnt-ID metrics, also the gap between the two learnt conditions' mean
    end-effector errors (the thesis: "no significant difference"). ``reading``: the ID's
    learner, simulator and loop (the kinematic models are any estimator with LWPR's
    ``predict_J``/``update``: LWPR, SSGPR)."""
    from redlearn.learners.kinematic_models import LWPRTaskModel

    analytic = AnalyticArm(setup.arm())
    q0 = start_posture(analytic, params["ee_goal"], float(params["wrist_goals"][-1]),
                       params["start_guess"])
    kin = {f: LWPRTaskModel(m, f, learn=True) for f, m in kinematics.items()}
    missing = {"ee", "wrist"} - set(kin)
    if missing:
        raise ValueError(f"the learnt-kinematics condition needs models of {sorted(missing)}")
    wrap = LWPRDynamicsModel if reading.learner == "lwpr" else RegressionDynamicsModel
    ts, s = run_test(setup, analytic, q0, params, wrap(id_model, learn=True),
                     kinematics=kin, reading=reading, monitor=monitor)
    pre = f"ch6.tasks.{condition}"
    metrics = {f"{pre}.{k}": {"value": v, "unit": {"wrist_movements": "1",
                                                   "diverged_at": "s"}.get(k, "m")}
               for k, v in s.items()}
    if learnt_id_metrics is not None:
        other = learnt_id_metrics.get(f"ch6.tasks.{reading.name}.ee_err_mean",
                                      {}).get("value")
        mine = s["ee_err_mean"]
        gap = abs(mine - other) if other is not None and np.isfinite(mine) else float("nan")
        metrics[f"{pre}.ee_err_mean_gap_vs_learnt_id"] = {"value": float(gap), "unit": "m"}
    return ts, metrics
