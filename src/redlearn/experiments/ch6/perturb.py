"""Chapter 6, §6.2 (Fig 6.7-6.8, Algorithm 6): adapting to an unknown force, and after-effects.

The 2-DOF arm (the first two links of the chapter 4 arm) has one task: its end-effector
reaches alternately x = −0.40 and x = +0.40 m at a fixed height, the goal switching when it is
within 0.05 m, K_p = 2 s⁻¹, q̇* = Ĵ⁺ν*, q̈* = (q̇* − q̇)/dt and τ^con = ÎD(q, q̇, q̈*)
(Algorithm 6). A constant 30 N vertical force acts at the tip, as the thesis applies it in
ARBORIS: τ^perturb = Jᵀf at the joints (:mod:`redlearn.sim.perturbation`).
The inverse dynamics is bootstrapped without the force on i.i.d. random states (Fig 6.1's
protocol; LWPR with Table 6.1's parameters and w_prune 0.9, §6.2.1), then controls the arm
under the force:

* ``on``: learning on (Eq. 6.1 with the force in the measured acceleration, Eq. 6.4); after
  ``adapt_duration`` s, at the next goal switch, the force is removed and the same model keeps
  controlling and learning for ``after_duration`` s (the after-effects of §6.2.2, Fig 6.8);
* ``off``: the same bootstrapped model, learning off, under the force for ``adapt_duration`` s.

Each reach (from one goal switch to the next) is scored by its vertical deviation
max |y − h| (Fig 6.7 plots y along the path). A phase has *adapted* (or *recovered*) at the
start of the first reach after which every completed reach of the phase stays within
``straight_tol``; its time is counted from the force's onset (or removal).

XCSF runs the same protocol from the same random states (§6.2.2: "XCSF requires more time to
perform an adaptation"; the thesis shows no XCSF result). The analytic ID, which does not know
the force, gives the deviation the force causes to an unadapted exact model, and the check
that PyBullet's own external force moves the arm as τ^perturb = Jᵀf does.
"""

from __future__ import annotations

import copy
import math
from typing import Any

import numpy as np
import pandas as pd

from redlearn.control import (
    AnalyticDynamics,
    AnalyticTaskModel,
    ControlLoop,
    GoalSequence,
    Task,
    TaskController,
)
from redlearn.control.ik import solve_ik
from redlearn.control.loop import ExternalForce
from redlearn.control.stability import StabilityMonitor
from redlearn.experiments.ch6 import inverse_dynamics as ch6_id
from redlearn.experiments.ch6.perturb_figures import _forward
from redlearn.experiments.ch6.readings import PRINTED, Reading, merge_params
from redlearn.experiments.ch6.readings import model_size as reading_model_size
from redlearn.experiments.ch6.states import perturb_bootstrap
from redlearn.experiments.common.setup import Setup
from redlearn.learners.dynamics_models import (
    LWPRDynamicsModel,
    RegressionDynamicsModel,
    XCSFDynamicsModel,
)
from redlearn.learners.kinematic_models import wrap_joint
from redlearn.robots.analytic import AnalyticArm
from redlearn.robots.planar_arm import PlanarArm
from redlearn.sim.perturbation import JointTorquePerturbation

#: lwpr: Table 6.1 and w_prune 0.9 bootstrapped in Fig 6.1's ranges (as printed); lwpr_task:
#: the same learner bootstrapped on the task's region (``task_reading``); xcsf: §6.1.2's XCSF
LEARNERS = ("lwpr", "lwpr_task", "xcsf")
#: columns of the per-reach table
REACH_COLUMNS = ["run", "phase", "reach", "t_start", "t_end", "duration", "target", "complete",
                 "v_dev", "lost"]


def two_link_arm(setup: Setup) -> PlanarArm:
    """§6.2: "a two degrees of freedom robot composed of the first two segments" of the
    chapter 4 arm."""
    return setup.arm().two_link()


def goals(params: dict[str, Any]) -> list[list[float]]:
    """The two goals (x, h), taken in turn; the arm starts at the first."""
    h = float(params["height"])
    return [[float(x), h] for x in params["goals_x"]]


def start_posture(analytic: AnalyticArm, params: dict[str, Any]) -> np.ndarray:
    """The configuration with the end-effector at the first goal, by RMRC steps from the
    configured guess (the elbow side of the 2-DOF arm is chosen by the guess)."""
    return solve_ik(lambda q: analytic.position_jacobian(q, "ee"),
                    np.asarray(goals(params)[0], dtype=float),
                    np.asarray(params["ik_guess"], dtype=float))


def force_vector(params: dict[str, Any]) -> np.ndarray:
    """The world force (fx, fy) at the tip: ``force`` N along y, ``force_direction``."""
    magnitude = float(params["force"])
    if not (np.isfinite(magnitude) and magnitude > 0):
        raise ValueError(f"ch6.perturbation.force must be a positive magnitude in N, "
                         f"got {params['force']}")
    sense = {"down": -1.0, "up": 1.0}.get(params.get("force_direction", "down"))
    if sense is None:
        raise ValueError(f"ch6.perturbation.force_direction must be 'down' or 'up', "
                         f"got {params.get('force_direction')!r}")
    return np.array([0.0, sense * magnitude])


# ---------------------------------------------------------------------------- models

def task_joint_box(analytic: AnalyticArm, params: dict[str, Any], margin: float,
                   points: int) -> tuple[np.ndarray, np.ndarray]:
    """The joint box of the task: the configurations putting the end-effector at ``points``
    points of the segment between the goals (RMRC steps, each from the previous one, the
    first from the start posture), widened by ``margin`` rad on each side."""
    g = np.asarray(goals(params), dtype=float)
    q = start_posture(analytic, params)
    qs = []
    for x in np.linspace(g[0, 0], g[1, 0], int(points)):
        q = solve_ik(lambda v: analytic.position_jacobian(v, "ee"), np.array([x, g[0, 1]]), q)
        qs.append(q.copy())
    qs = np.array(qs)
    return qs.min(axis=0) - float(margin), qs.max(axis=0) + float(margin)


def task_region_states(analytic: AnalyticArm, params: dict[str, Any], reading: dict[str, Any],
                       n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """The bootstrap of the ``lwpr_task`` reading: q uniform in :func:`task_joint_box`, q̇ and
    q̈ uniform in the reading's narrower ranges (a robot's bootstrap where the task will take
    it), labelled by the analytic ID; inputs [q mod 2π, q̇, q̈] as the control loop gives."""
    lo, hi = task_joint_box(analytic, params, float(reading["q_margin"]),
                            int(reading["ik_points"]))
    rng = np.random.default_rng([int(seed), 67])
    dof = analytic.n
    Q = rng.uniform(lo, hi, (int(n), dof))
    Qd = rng.uniform(-float(reading["qd_max"]), float(reading["qd_max"]), (int(n), dof))
    Qdd = rng.uniform(-float(reading["qdd_max"]), float(reading["qdd_max"]), (int(n), dof))
    T = analytic.inverse_dynamics_batch(Q, Qd, Qdd)
    return np.hstack([wrap_joint(Q), Qd, Qdd]), T


def make_model(learner: str, analytic: AnalyticArm, params: dict[str, Any],
               boot: dict[str, Any], xcsf_params: dict[str, Any], seed: int, data=None,
               reading: Reading | None = None, learner_params: dict[str, Any] | None = None):
    """The bootstrapped inverse dynamics of ``learner`` (learning on), from the states of
    ``data`` (stream ``perturb``, or ``perturb_task`` for ``lwpr_task``) or, without it, drawn
    here by :func:`bootstrap_states` / :func:`task_region_states` (the same numbers).

    With a ``reading`` (:mod:`redlearn.experiments.ch6.readings`; ``learner`` is then its
    name) the reading's learner is bootstrapped on the ``perturb`` stream: LWPR from Table 6.1
    with this stage's ``lwpr`` settings (w_prune 0.9), another learner from
    ``learner_params`` with this stage's settings of it (``params[<learner>]``, e.g. SSGPR's
    forgetting), the reading's ``id_params`` over both."""
    if reading is not None:
        return _make_reading_model(reading, analytic, params, boot, learner_params, seed, data)
    if learner not in LEARNERS:
        raise ValueError(f"unknown chapter 6 learner {learner!r}; expected one of {LEARNERS}")
    dof = analytic.n
    n = params["bootstrap_samples"]
    task = learner == "lwpr_task"
    if data is not None:
        stream = "perturb_task" if task else "perturb"
        if data.stream != stream:
            raise ValueError(f"{data.source}: {learner} learns the {stream!r} stream, the file "
                             f"holds {data.stream!r}")
        X, T = data.states("train", int(n), dof)
    elif task:
        X, T = task_region_states(analytic, params, params["task_reading"], n, seed)
    else:
        X, T = perturb_bootstrap(analytic, boot, n, seed)
    if learner == "xcsf":
        from redlearn.experiments.ch6.xcsf import make_xcsf_id

        qd_max = float(boot["qd_max"])
        model = make_xcsf_id(xcsf_params, dof, qd_max, seed)
        Z = np.hstack([wrap_joint(X[:, :dof]), X[:, dof:2 * dof]])
        model.partial_fit(Z, np.ascontiguousarray(X[:, 2 * dof:]), T)
        return XCSFDynamicsModel(model, qd_max, learn=True, collect_errors=False)
    lp = {**boot["params"], **params["lwpr"]}
    model = ch6_id.make_lwpr(ch6_id.id_params(lp, dof), n_in=3 * dof, n_out=dof)
    model.partial_fit(X, T)
    init_D = params["task_reading"].get("init_D") if task else None
    if init_D is not None:  # the fields created during control
        model.set_init_D(float(init_D))
    return LWPRDynamicsModel(model, learn=True)


def _make_reading_model(reading: Reading, analytic: AnalyticArm, params: dict[str, Any],
                        boot: dict[str, Any], learner_params: dict[str, Any] | None, seed: int,
                        data=None):
    dof = analytic.n
    n = params["bootstrap_samples"]
    if data is not None:
        if data.stream != "perturb":
            raise ValueError(f"{data.source}: the reading {reading.name} learns the 'perturb' "
                             f"stream, the file holds {data.stream!r}")
        X, T = data.states("train", int(n), dof)
    else:
        X, T = perturb_bootstrap(analytic, boot, n, seed)
    if reading.learner == "lwpr":
        base = {**boot["params"], **params["lwpr"]}
    else:
        base = merge_params(learner_params or {}, params.get(reading.learner) or {})
    model = reading.make_learner(analytic.arm, base, seed)
    model.partial_fit(X, T)
    wrap = LWPRDynamicsModel if reading.learner == "lwpr" else RegressionDynamicsModel
    return wrap(model, learn=True)


def model_size(dynamics) -> dict[str, float]:
    """Receptive fields (LWPR, per output and total), classifiers (XCSF), features (SSGPR)."""
    learner = getattr(dynamics, "learner", None)
    return {} if learner is None else reading_model_size(learner)


# ---------------------------------------------------------------------------- a run
def run_reaching(
    setup: Setup, params: dict[str, Any], dynamics, force_on: float, force_off: float | None,
    duration: float, application: str | None = None, after: float = math.inf,
    reading: Reading = PRINTED, monitor: StabilityMonitor | None = None,
) -> tuple[pd.DataFrame, GoalSequence, float]:
    """The reaching task of Algorithm 6 for at most ``duration`` s with ``dynamics`` giving
    the torques. The force acts from ``force_on`` s; from ``force_off`` s it is removed at the
    next goal switch (None: never), and the run ends ``after`` s later. ``application`` is
    "joint_torque" (τ^perturb = Jᵀf, as the thesis) or "pybullet" (a world force on the tip
    link). Returns the time series (t, q, q̇, τ^con, ee x-y, the goal's index, whether the
    force acted), the goal sequence and the instant of the goal switch after which the force
    was removed (the steps after it are free; NaN if it never was). A run whose torques or
    state stop being finite ends there. ``reading`` gives the simulator and the loop's law;
    ``monitor`` records the velocity loop's stability margin along the run."""
    application = application or params["force_application"]
    arm = two_link_arm(setup)
    analytic = AnalyticArm(arm)
    q0 = start_posture(analytic, params)
    force = force_vector(params)
    n_steps = int(round(duration / setup.dt))
    n = analytic.n
    rec = {k: np.full((n_steps, n), np.nan) for k in ("q", "qd", "tau")}
    ee = np.full((n_steps, 2), np.nan)
    goal_idx = np.full(n_steps, -1, dtype=np.int64)
    forced = np.zeros(n_steps, dtype=bool)
    removed_at = math.nan
    with reading.backend(arm, setup.dt, q0) as sim:
        gs = GoalSequence(goals(params), float(params["precision"]))
        task = Task("ee", AnalyticTaskModel(analytic, "ee"), gs,
                    TaskController(2, kp=float(params["kp"])))
        if application == "pybullet" and reading.integration != "pybullet":
            raise ValueError("force_application 'pybullet' needs the PyBullet integration")
        if application == "joint_torque":
            backend = JointTorquePerturbation(sim, analytic, None)
            external = None
        elif application == "pybullet":
            backend = sim
            external = ExternalForce(force=force, link=-1, t_on=np.inf)
        else:
            raise ValueError(f"force_application must be 'joint_torque' or 'pybullet', "
                             f"got {application!r}")
        loop = ControlLoop(backend, [task], dynamics, sv_tol=setup.sv_tol, damping=setup.damping,
                           external_force=external, monitor=monitor,
                           **reading.loop_kwargs(params.get("velocity_gain")))
        on = False
        k_end = n_steps
        for k in range(n_steps):
            t = k * setup.dt
            if t >= removed_at + after - 1e-9:
                k_end = k
                break
            want = t >= force_on - 1e-9 and math.isnan(removed_at)
            if on and force_off is not None and t >= force_off - 1e-9 and gs.switches \
                    and gs.switches[-1].t >= force_off - 1e-9:
                want = False
                removed_at = gs.switches[-1].t
            if want != on:
                on = want
                if external is None:
                    backend.force = force if on else None
                else:
                    external.t_on, external.t_off = (0.0, np.inf) if on else (np.inf, np.inf)
            try:
                q, qd, tau, _, xi, _, _ = loop.step(t)
            except ValueError:  # non-finite torques: the arm is lost
                k_end = k
                break
            if not (np.all(np.isfinite(q)) and np.all(np.isfinite(qd))):
                k_end = k
                break
            rec["q"][k], rec["qd"][k], rec["tau"][k] = q, qd, tau
            ee[k] = xi[0]
            goal_idx[k] = gs.index
            forced[k] = on
    ts = pd.DataFrame({
        "t": np.arange(n_steps) * setup.dt,
        **{f"{v}{i + 1}": rec[v][:, i] for v in ("q", "qd", "tau") for i in range(n)},
        "ee_x": ee[:, 0], "ee_y": ee[:, 1], "goal": goal_idx, "force_on": forced,
    }).iloc[:k_end]
    return ts, gs, removed_at


def reach_table(ts: pd.DataFrame, gs: GoalSequence, height: float, lost_dev: float,
                removed_at: float, run: str) -> pd.DataFrame:
    """One row per reach: from a goal switch (or the start) to the next, the last one
    incomplete. ``target`` is the index of the goal aimed at, ``v_dev`` the largest vertical
    deviation |y − h| on the way, ``lost`` whether it exceeded ``lost_dev``; ``phase`` is
    "force" or "after" (reaches starting at or after the removal of the force)."""
    if ts.empty:
        return pd.DataFrame(columns=REACH_COLUMNS)
    t = ts.t.to_numpy()
    y = ts.ee_y.to_numpy()
    valid = np.isfinite(y)
    t_last = float(t[valid][-1]) if valid.any() else float(t[0])
    bounds = [(float(t[0]), None)]
    for s in gs.switches:
        bounds.append((float(s.t), int(s.index)))
    rows = []
    n_goals = len(gs.goals)
    for i, (t0, _) in enumerate(bounds):
        if i + 1 < len(bounds):
            t1, reached = bounds[i + 1]
            target, complete = reached, True
        else:
            t1, complete = t_last, False
            target = int(ts.goal.to_numpy()[valid][-1]) if valid.any() else 0
        if t1 - t0 <= 0:  # the switch at the start (the arm starts on its first goal)
            continue
        sel = (t >= t0 - 1e-9) & (t <= t1 + 1e-9) & valid
        dev = float(np.max(np.abs(y[sel] - height))) if sel.any() else math.nan
        phase = "after" if not math.isnan(removed_at) and t0 >= removed_at - 1e-9 else "force"
        rows.append({"run": run, "phase": phase, "t_start": t0, "t_end": t1,
                     "duration": t1 - t0, "target": target % n_goals, "complete": complete,
                     "v_dev": dev, "lost": bool(dev > lost_dev) if not math.isnan(dev) else True})
    table = pd.DataFrame(rows, columns=[c for c in REACH_COLUMNS if c != "reach"])
    table.insert(2, "reach", np.arange(len(table)))
    return table


def settle_time(reaches: pd.DataFrame, t_ref: float, tol: float) -> float:
    """Seconds from ``t_ref`` to the start of the first reach after which every completed
    reach stays within ``tol`` of vertical deviation (NaN if the last completed one does not,
    or none completed)."""
    done = reaches[reaches.complete]
    if done.empty or not done.v_dev.iloc[-1] <= tol:
        return math.nan
    bad = np.flatnonzero(~(done.v_dev.to_numpy() <= tol))
    first_good = 0 if len(bad) == 0 else int(bad[-1]) + 1
    return float(done.t_start.iloc[first_good]) - float(t_ref)


def phase_metrics(reaches: pd.DataFrame, t_ref: float, tol: float, n_show: int
                  ) -> dict[str, float]:
    """Deviation of the first and the ``n_show``-th forward reach (complete or not; NaN when
    there are fewer), the last one's, the mean over the last ``n_show`` completed reaches
    (either way), the completed reaches, their mean duration, the share
    lost and the settle time."""
    fwd = _forward(reaches)
    done = reaches[reaches.complete]
    return {
        "dev_first": float(fwd.v_dev.iloc[0]) if len(fwd) else math.nan,
        "dev_fifth": float(fwd.v_dev.iloc[n_show - 1]) if len(fwd) >= n_show else math.nan,
        "dev_last": float(fwd.v_dev.iloc[-1]) if len(fwd) else math.nan,
        "dev_tail": float(done.v_dev.iloc[-n_show:].mean()) if len(done) else math.nan,
        "reaches": float(len(done)),
        "reach_time": float(done.duration.mean()) if len(done) else math.nan,
        "lost": float(bool(reaches.lost.any())),
        "settle_time": settle_time(reaches, t_ref, tol),
    }


def run_learner(
    setup: Setup, params: dict[str, Any], boot: dict[str, Any], xcsf_params: dict[str, Any],
    learner: str, seed: int, data=None, reading: Reading | None = None,
    learner_params: dict[str, Any] | None = None, stability: dict | None = None,
    stability_every: int = 5,
) -> tuple[dict[str, pd.DataFrame], pd.DataFrame, dict[str, dict[str, Any]]]:
    """Fig 6.7-6.8 for one learner and seed: the ``on`` run (force, then its removal) and the
    ``off`` run, from the bootstrap of :func:`make_model` (``data``: its states). Returns the
    time series, the reach table of both runs and the metrics. With a ``reading``, its learner,
    simulator and loop (``learner`` is its name). If ``stability`` is a dict, the stability
    monitor's frame of each run is put in it under ``on`` and ``off``."""
    analytic = AnalyticArm(two_link_arm(setup))
    base = make_model(learner, analytic, params, boot, xcsf_params, seed, data, reading,
                      learner_params)
    run_reading = PRINTED if reading is None else reading
    size_boot = model_size(base)
    off = copy.deepcopy(base)
    off.learns = False
    t_a, t_b = float(params["adapt_duration"]), float(params["after_duration"])

    def monitor():
        if stability is None:
            return None
        gain = run_reading.loop_kwargs(params.get("velocity_gain"))["velocity_gain"]
        return StabilityMonitor(analytic, setup.dt, gain, run_reading.law, stability_every,
                                implicit_coriolis=run_reading.integration == "arboris")

    mon_on, mon_off = monitor(), monitor()
    ts_on, gs_on, removed = run_reaching(setup, params, base, 0.0, t_a,
                                         t_a + float(params["switch_timeout"]) + t_b, after=t_b,
                                         reading=run_reading, monitor=mon_on)
    ts_off, gs_off, _ = run_reaching(setup, params, off, 0.0, None, t_a, reading=run_reading,
                                     monitor=mon_off)
    if stability is not None:
        stability["on"], stability["off"] = mon_on.frame(), mon_off.frame()
    h, lost, tol = float(params["height"]), float(params["lost_deviation"]), float(
        params["straight_tol"])
    r_on = reach_table(ts_on, gs_on, h, lost, removed, "on")
    r_off = reach_table(ts_off, gs_off, h, lost, math.nan, "off")
    n_show = int(params["reaches_shown"])
    m_force = phase_metrics(r_on[r_on.phase == "force"], 0.0, tol, n_show)
    m_off = phase_metrics(r_off, 0.0, tol, n_show)
    after = r_on[r_on.phase == "after"]
    m_after = (phase_metrics(after, removed, tol, n_show) if not math.isnan(removed)
               else {k: math.nan for k in m_force})
    pre = f"ch6.perturb.{learner}"
    unit = {"dev_first": "m", "dev_fifth": "m", "dev_last": "m", "dev_tail": "m", "reaches": "1",
            "reach_time": "s", "lost": "1", "settle_time": "s"}
    settle_name = {"on": "adapt_time", "off": "settle_time", "after": "recovery_time"}
    metrics: dict[str, dict[str, Any]] = {}
    for name, m in (("on", m_force), ("off", m_off), ("after", m_after)):
        for k, v in m.items():
            key = settle_name[name] if k == "settle_time" else k
            metrics[f"{pre}.{name}_{key}"] = {"value": v, "unit": unit[k]}
    metrics[f"{pre}.force_removed_at"] = {"value": removed, "unit": "s"}
    for k, v in size_boot.items():
        metrics[f"{pre}.size_bootstrap_{k}"] = {"value": v, "unit": "1"}
    for k, v in model_size(base).items():
        metrics[f"{pre}.size_final_{k}"] = {"value": v, "unit": "1"}
    return {"on": ts_on, "off": ts_off}, pd.concat([r_on, r_off], ignore_index=True), metrics


def run_analytic(setup: Setup, params: dict[str, Any]
                 ) -> tuple[dict[str, pd.DataFrame], pd.DataFrame, dict[str, dict[str, Any]]]:
    """The analytic ID (which does not know the force): without the force (the baseline of the
    task), under the force applied as τ^perturb = Jᵀf and under PyBullet's external force
    (their largest end-effector distance checks that both apply the same force)."""
    analytic = AnalyticArm(two_link_arm(setup))
    t_a = float(params["adapt_duration"])
    h, lost, tol = float(params["height"]), float(params["lost_deviation"]), float(
        params["straight_tol"])
    n_show = int(params["reaches_shown"])
    series, tables, metrics = {}, [], {}
    pre = "ch6.perturb.analytic"
    runs = (("free", math.inf, "joint_torque"), ("force", 0.0, "joint_torque"),
            ("force_pybullet", 0.0, "pybullet"))
    for name, t_on, how in runs:
        ts, gs, _ = run_reaching(setup, params, AnalyticDynamics(analytic), t_on, None, t_a,
                                 application=how)
        series[name] = ts
        r = reach_table(ts, gs, h, lost, math.nan, name)
        tables.append(r)
        m = phase_metrics(r, 0.0, tol, n_show)
        if name != "force_pybullet":
            metrics[f"{pre}.{name}_dev_max"] = {"value": float(r.v_dev.max()), "unit": "m"}
            metrics[f"{pre}.{name}_reach_time"] = {"value": m["reach_time"], "unit": "s"}
            metrics[f"{pre}.{name}_reaches"] = {"value": m["reaches"], "unit": "1"}
    a = series["force"][["ee_x", "ee_y"]].to_numpy()
    b = series["force_pybullet"][["ee_x", "ee_y"]].to_numpy()
    metrics[f"{pre}.force_check_max_diff"] = {
        "value": float(np.max(np.linalg.norm(a - b, axis=1))), "unit": "m"}
    return series, pd.concat(tables, ignore_index=True), metrics
