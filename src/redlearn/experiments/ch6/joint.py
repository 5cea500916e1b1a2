"""Chapter 6, §6.3's future work: the kinematics and the inverse dynamics learnt at once.

The thesis learns the two models one after the other ("Learning these two models separately is
achieved in parallel within two distinct processes") and says learning them simultaneously
"should be possible ... a matter of future work". Both start here from short random
bootstraps: LWPR kinematics of the end-effector and the wrist (Table 4.1 with a chapter 4
reading, ``kin_samples`` random configurations) and the LWPR inverse dynamics (Table 6.1,
``id_samples`` random states). Then the two compatible tasks of §6.1.1 (Algorithm 5) run
under two schedules of the same total length, one seed each:

* ``simultaneous``: both learnt models drive the arm from the start and both learn at every
  step, for ``kin_time + id_time + duration`` s;
* ``sequential``: the kinematics learns first, in the loop with the analytic ID giving the
  torques (``kin_time`` s); then the inverse dynamics learns along the task while the analytic
  ID still drives it and the learnt kinematics keeps learning (``id_time`` s, Fig 6.2's
  refinement); then both learnt models drive (``duration`` s), learning on.

Scored on the last ``duration`` s of each: the end-effector error (largest and mean) and the
wrist goals reached, as in Fig 6.4.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from redlearn.control import AnalyticDynamics
from redlearn.experiments.ch6 import tasks as ch6_tasks
from redlearn.experiments.ch6.joint_figures import SCHEDULES
from redlearn.experiments.ch6.readings import PRINTED, Reading, model_size
from redlearn.experiments.ch6.states import KIN_FRAMES, joint_bootstrap
from redlearn.experiments.common.learners import make_lwpr
from redlearn.experiments.common.setup import Setup
from redlearn.learners.dynamics_models import LWPRDynamicsModel, RegressionDynamicsModel
from redlearn.learners.kinematic_models import LWPRTaskModel
from redlearn.robots.analytic import AnalyticArm

FRAMES = KIN_FRAMES


def bootstrap_models(analytic: AnalyticArm, params: dict[str, Any], kin_params: dict[str, Any],
                     id_params: dict[str, Any], boot: dict[str, Any], seed: int, data=None,
                     reading: Reading = PRINTED):
    """The short random bootstraps: LWPR kinematics of each frame and the LWPR ID (or the
    ``reading``'s learner of the ID from ``id_params``), learnt from ``data`` (stream
    ``joint``) or, without it, from :func:`bootstrap_data` (the same numbers)."""
    n_kin, n_id = int(params["kin_samples"]), int(params["id_samples"])
    if data is None:
        Q, positions, X, T = joint_bootstrap(analytic, n_kin, n_id, float(boot["qd_max"]),
                                            float(boot["qdd_max"]), seed)
    else:
        Q, positions = data.configurations("kin", n_kin, analytic.n, FRAMES)
        X, T = data.states("train", n_id, analytic.n)
    kin = {f: make_lwpr(kin_params).partial_fit(Q, positions[f]) for f in FRAMES}
    dyn = reading.make_learner(analytic.arm, id_params, seed)
    dyn.partial_fit(X, T)
    return kin, dyn


def _scores(ts, t_from: float) -> dict[str, float]:
    sel = ts.t.to_numpy() >= t_from - 1e-9
    err = ts.err1.to_numpy()[sel]
    finite = bool(np.all(np.isfinite(err))) and len(err) > 0
    goal = ts.goal2_x.to_numpy()
    switches = int(np.count_nonzero(goal[sel][1:] != goal[sel][:-1])) if sel.sum() > 1 else 0
    return {"ee_err_max": float(np.max(err)) if finite else float("nan"),
            "ee_err_mean": float(np.mean(err)) if finite else float("nan"),
            "wrist_movements": float(switches)}


def run_schedule(setup: Setup, tasks: dict[str, Any], params: dict[str, Any], kin: dict,
                 dyn, schedule: str, reading: Reading = PRINTED):
    """One schedule from the bootstrapped models (consumed: they learn), in the ``reading``'s
    simulator and loop. Returns the time series of the whole run and the scores of its last
    ``duration`` s."""
    import pandas as pd

    if schedule not in SCHEDULES:
        raise ValueError(f"schedule must be one of {SCHEDULES}, got {schedule!r}")
    analytic = AnalyticArm(setup.arm())
    q0 = ch6_tasks.start_posture(analytic, tasks["ee_goal"], float(tasks["wrist_goals"][-1]),
                                 tasks["start_guess"])
    t_kin, t_id, dur = (float(params[k]) for k in ("kin_time", "id_time", "duration"))
    kin_models = {f: LWPRTaskModel(m, f, learn=True) for f, m in kin.items()}
    wrap = LWPRDynamicsModel if reading.learner == "lwpr" else RegressionDynamicsModel
    learnt_id = wrap(dyn, learn=True)
    if schedule == "simultaneous":
        phases = [(t_kin + t_id + dur, learnt_id, ())]
    else:
        phases = [(t_kin, AnalyticDynamics(analytic), ()),
                  (t_id, AnalyticDynamics(analytic), (learnt_id,)),
                  (dur, learnt_id, ())]
    frames: list[pd.DataFrame] = []
    with reading.backend(setup.arm(), setup.dt, q0) as sim:
        t0 = 0.0
        for length, dynamics, observers in phases:
            loop, _ = ch6_tasks._loop(setup, analytic, sim, tasks, dynamics, observers=observers,
                                      kinematics=kin_models, reading=reading)
            n = int(round(length / setup.dt))
            rows = np.empty((n, 4 + analytic.n))
            stop = n
            for k in range(n):
                t = t0 + k * setup.dt
                try:
                    q, _, _, _, xi, goals, _ = loop.step(t)
                except ValueError:  # non-finite torques: the arm is lost
                    stop = k
                    break
                ee = xi[loop.frames.index("ee")]
                rows[k] = [t, float(np.linalg.norm(ee - np.asarray(tasks["ee_goal"]))),
                           float(goals[1][0]), float(xi[loop.frames.index("wrist")][0]), *q]
            cols = ["t", "err1", "goal2_x", "wrist_x"] + [f"q{i + 1}" for i in range(analytic.n)]
            frames.append(pd.DataFrame(rows[:stop], columns=cols))
            if stop < n:
                break
            t0 += n * setup.dt
    ts = pd.concat(frames, ignore_index=True)
    total = t_kin + t_id + dur
    return ts, _scores(ts, total - dur)


def run_seed(setup: Setup, tasks: dict[str, Any], params: dict[str, Any],
             kin_params: dict[str, Any], id_params: dict[str, Any], boot: dict[str, Any],
             seed: int, data=None, reading: Reading = PRINTED):
    """Both schedules from the same bootstraps (one seed; their data from ``data``, stream
    ``joint``, or drawn here, see :func:`bootstrap_models`). Returns their time series and the
    metrics ``ch6.joint.<reading>.<schedule>_<score>`` plus the ratio of the mean errors
    (simultaneous over sequential) and the models' sizes after the bootstraps. ``reading``:
    the learner of the ID (``id_params`` its parameters), the simulator and the loop."""
    import copy

    analytic = AnalyticArm(setup.arm())
    kin, dyn = bootstrap_models(analytic, params, kin_params, id_params, boot, seed,
                                data, reading)
    sizes = {"kin_ee_rfs_max": max(kin["ee"].n_rfs), "kin_wrist_rfs_max": max(kin["wrist"].n_rfs),
             **{f"id_{k}": v for k, v in model_size(dyn).items() if k != "rfs_total"}}
    series, metrics = {}, {}
    pre = f"ch6.joint.{reading.name}"
    for schedule in SCHEDULES:
        ts, s = run_schedule(setup, tasks, params, copy.deepcopy(kin), copy.deepcopy(dyn),
                             schedule, reading)
        series[schedule] = ts
        for k, v in s.items():
            metrics[f"{pre}.{schedule}_{k}"] = {"value": v,
                                                "unit": "1" if k == "wrist_movements" else "m"}
    a = metrics[f"{pre}.simultaneous_ee_err_mean"]["value"]
    b = metrics[f"{pre}.sequential_ee_err_mean"]["value"]
    ok = np.isfinite(a) and np.isfinite(b) and b > 0
    metrics[f"{pre}.err_mean_ratio"] = {"value": float(a / b) if ok else float("nan"),
                                        "unit": "1"}
    for k, v in sizes.items():
        metrics[f"{pre}.{k}"] = {"value": float(v), "unit": "1"}
    return series, metrics
