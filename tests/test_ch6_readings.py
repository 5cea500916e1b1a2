"""Chapter 6's readings (issue 26): the stability margin of the velocity loop, ARBORIS's
impedance law, what is learnt during control, the readings' plumbing."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from redlearn.control import (
    AnalyticDynamics,
    AnalyticTaskModel,
    ControlLoop,
    FixedGoal,
    Task,
    TaskController,
)
from redlearn.control.stability import StabilityMonitor, iteration_matrix, spectral_radius
from redlearn.experiments.ch6 import inverse_dynamics as ch6_id
from redlearn.experiments.ch6 import perturb as ch6_perturb
from redlearn.experiments.ch6 import readings as ch6_readings
from redlearn.experiments.ch6 import states as ch6_states
from redlearn.experiments.ch6 import tasks as ch6_tasks
from redlearn.experiments.ch6.readings import ExcitedDynamics, Reading, readings_table
from redlearn.experiments.common.setup import Setup
from redlearn.learners.dynamics_models import LWPRDynamicsModel, OnlineErrors
from redlearn.robots import AnalyticArm, thesis_arm
from redlearn.sim.arboris_backend import ArborisArm
from redlearn.sim.pybullet_backend import PyBulletArm

SETUP = Setup((0.5, 0.4, 0.2), (1.0, 0.8, 0.2), 9.81, 0.01, 1e-6, 0.0)
TABLE_6_1 = {"norm_in": [2 * np.pi, 10.0, 200.0], "init_D": 0.1, "update_D": True,
             "init_alpha": 1.0e4, "w_gen": 0.5, "penalty": 1.0e-6}
TASKS = {"ee_goal": [0.0, 0.5], "wrist_goals": [-0.15, 0.15], "precision": 0.001,
         "kp1": 40.0, "kp2": 0.5, "start_guess": [0.0, 0.6, 0.6], "duration": 3.0,
         "settle_time": 1.0, "refine_init_D": 5.0, "refine_movements": [0, 1],
         "refine_timeout": 30.0, "accuracy_ratio": 1.5, "velocity_gain": None}


@pytest.fixture(scope="module")
def analytic() -> AnalyticArm:
    return AnalyticArm(thesis_arm())


class ScaledInertia:
    """The exact ID with its inertia scaled: τ = A (k q̈) + b + g, Â = k A."""

    learns = False

    def __init__(self, analytic: AnalyticArm, k: float) -> None:
        self.analytic, self.k = analytic, k

    def torques(self, q, qd, qdd):
        return self.analytic.inverse_dynamics(q, qd, self.k * np.asarray(qdd))

    def inertia(self, q, qd, qdd):
        return self.k * self.analytic.mass_matrix(q)

    def observe(self, sample) -> None:
        pass


# ------------------------------------------------------------------ the stability margin
def test_iteration_matrix_of_both_laws(analytic):
    """Explicit: I − K_v dt A⁻¹Â, so ρ = |1 − k| for Â = k A; impedance: (A + K_v dt Â)⁻¹A,
    ρ = 1/(1 + k), below 1 for any k > 0."""
    A = analytic.mass_matrix(np.array([0.3, 0.9, -0.4]))
    for k in (0.5, 1.0, 2.5, 4.0):
        assert spectral_radius(iteration_matrix(A, k * A, 1.0, "explicit")) == pytest.approx(
            abs(1 - k), abs=1e-12)
        assert spectral_radius(iteration_matrix(A, k * A, 1.0, "impedance")) == pytest.approx(
            1 / (1 + k), rel=1e-12)
    assert spectral_radius(np.array([[np.nan]])) == math.inf
    with pytest.raises(ValueError, match="law"):
        iteration_matrix(A, A, 1.0, "implicit")


def test_monitor_records_the_margin_along_a_run(analytic):
    """Along the Fig 6.4 task with the inertia scaled by 2.5, the monitor's ρ is 1.5 (the
    deadbeat loop diverges) and the eigenvalues of A⁻¹Â are 2.5; with the exact ID ρ = 0."""
    q0 = ch6_tasks.start_posture(analytic, [0.0, 0.5], 0.15, [0.0, 0.6, 0.6])
    for k, rho in ((1.0, 0.0), (2.5, 1.5)):
        mon = StabilityMonitor(analytic, 0.01, None, "explicit", every=3)
        ch6_tasks.run_test(SETUP, analytic, q0, {**TASKS, "duration": 0.3, "settle_time": 0.0},
                           ScaledInertia(analytic, k), monitor=mon)
        f = mon.frame()
        assert len(f) == 10 and f.t.iloc[1] == pytest.approx(0.03)
        np.testing.assert_allclose(f.rho, rho, atol=1e-9)
        np.testing.assert_allclose(f[["eig1_re", "eig2_re", "eig3_re"]], k, rtol=1e-9)
        np.testing.assert_allclose(f.A11, f.Ahat11 / k, rtol=1e-12)
    with pytest.raises(ValueError, match="every"):
        StabilityMonitor(analytic, 0.01, every=0)


@pytest.mark.parametrize("law", ["explicit", "impedance"])
def test_monitor_is_exact_for_one_arboris_step(analytic, law):
    """One ArborisArm step under Algorithm 5's law with Â = k A (exact bias): the velocity
    error e = q̇* − q̇ becomes M e with M the monitor's iteration matrix of A + dt N(q, q̇)
    (ARBORIS integrates N q̇ implicitly, Eq. 4.1); the mass matrix alone misses it."""
    dt, k = 0.01, 1.7
    kv = 1.0 / dt
    rng = np.random.default_rng(5)
    q, qd, qd_star = rng.uniform(-1, 1, 3), rng.uniform(-3, 3, 3), rng.uniform(-3, 3, 3)
    A = analytic.mass_matrix(q)
    A_hat = k * A
    tau = analytic.inverse_dynamics(q, qd, k * kv * (qd_star - qd))
    Z = None
    if law == "impedance":  # τ = τ₀ + Z q̇(t+dt), τ₀ = ÎD + K_v Â q̇, Z = −K_v Â
        tau, Z = tau + kv * A_hat @ qd, -kv * A_hat
    sim = ArborisArm(thesis_arm(), dt, q, qd)
    sim.step(tau, impedance=Z)
    e, e_next = qd_star - qd, qd_star - sim.state()[1]
    A_step = A + dt * analytic.coriolis_matrix(q, qd)
    np.testing.assert_allclose(e_next, iteration_matrix(A_step, A_hat, kv * dt, law) @ e,
                               rtol=1e-9, atol=1e-12)
    assert np.abs(e_next - iteration_matrix(A, A_hat, kv * dt, law) @ e).max() > 1e-4
    # the monitor reads the same matrix when told the integration is implicit in N
    mon = StabilityMonitor(analytic, dt, None, law, every=1, implicit_coriolis=True)
    mon.record(0.0, q, qd, np.zeros(3), ScaledInertia(analytic, k))
    f = mon.frame()
    assert f.rho.iloc[0] == pytest.approx(
        spectral_radius(iteration_matrix(A_step, A_hat, kv * dt, law)), rel=1e-12)
    assert f.kv_dt.iloc[0] == pytest.approx(1.0)


def test_monitor_without_a_finite_inertia_reads_no_margin(analytic):
    class NoInertia(ScaledInertia):
        def inertia(self, q, qd, qdd):
            return np.full((3, 3), np.nan)

    mon = StabilityMonitor(analytic, 0.01, every=1)
    mon.record(0.0, np.zeros(3), np.zeros(3), np.zeros(3), NoInertia(analytic, 1.0))
    assert np.isinf(mon.frame().rho.iloc[0]) and np.isinf(mon.frame().rho_explicit.iloc[0])


def test_lwpr_inertia_is_the_q_dd_slope_of_its_prediction(analytic):
    model = ch6_id.make_lwpr(ch6_id.id_params(TABLE_6_1, 3), n_in=9, n_out=3)
    X, T = ch6_states.id_dataset(
        analytic, *ch6_states.random_states(np.random.default_rng(3), 800, 3, 10.0, 200.0))
    model.partial_fit(X, T)
    dyn = LWPRDynamicsModel(model)
    q, qd, qdd = np.array([1.0, 2.0, 3.0]), np.array([0.2, -0.1, 0.4]), np.array([5.0, 1.0, -2.0])
    h = 1e-4
    num = np.array([(dyn.torques(q, qd, qdd + h * e) - dyn.torques(q, qd, qdd - h * e)) / (2 * h)
                    for e in np.eye(3)]).T
    np.testing.assert_allclose(dyn.inertia(q, qd, qdd), num, rtol=1e-5, atol=1e-8)
    np.testing.assert_array_equal(AnalyticDynamics(analytic).inertia(q, qd, qdd),
                                  analytic.mass_matrix(q))


# ------------------------------------------------------------------ ARBORIS's impedance
def _hold(analytic, backend, dynamics, impedance, seconds=3.0, gain=None):
    """The end effector held at the start posture's position for ``seconds``; its largest
    error."""
    q0 = ch6_tasks.start_posture(analytic, [0.0, 0.5], 0.15, [0.0, 0.6, 0.6])
    with backend(thesis_arm(), 0.01, q0=q0) as sim:
        task = Task("ee", AnalyticTaskModel(analytic, "ee"), FixedGoal([0.0, 0.5]),
                    TaskController(2, kp=5.0))
        loop = ControlLoop(sim, [task], dynamics, impedance=impedance, velocity_gain=gain)
        rec = loop.run(seconds, stop_on_divergence=True)
    err = rec.errors[0]
    return float(np.max(err)) if np.all(np.isfinite(err)) else math.inf


def test_impedance_law_holds_an_inertia_the_deadbeat_law_cannot(analytic):
    """With Â = 3 A the explicit deadbeat law loses the arm (|1 − 3| > 1), ARBORIS's
    impedance law Z = −Â/dt keeps it ((1 + 3)⁻¹ < 1); the exact model works with both."""
    wrong = ScaledInertia(analytic, 3.0)
    assert _hold(analytic, ArborisArm, wrong, impedance=False) > 0.1
    assert _hold(analytic, ArborisArm, wrong, impedance=True) < 1e-3
    assert _hold(analytic, ArborisArm, AnalyticDynamics(analytic), impedance=True) < 1e-6
    assert _hold(analytic, PyBulletArm, AnalyticDynamics(analytic), impedance=False) < 1e-6
    with pytest.raises(ValueError, match="inertia"):
        ControlLoop(ArborisArm(thesis_arm(), 0.01), [Task(
            "ee", AnalyticTaskModel(analytic, "ee"), FixedGoal([0.0, 0.5]),
            TaskController(2, kp=5.0))], dynamics=object(), impedance=True)


class Recorder:
    learns = True

    def __init__(self) -> None:
        self.samples = []

    def observe(self, sample) -> None:
        self.samples.append(sample)


@pytest.mark.parametrize("backend,impedance", [(PyBulletArm, False), (ArborisArm, True)])
def test_learn_target_gives_the_desired_or_the_measured_acceleration(analytic, backend,
                                                                     impedance):
    """``measured``: (q̇(t+dt) − q̇(t))/dt; ``desired``: the q̈* the law asked for, which an
    exact model produces (to rounding), and the applied torque is learnt either way."""
    q0 = ch6_tasks.start_posture(analytic, [0.0, 0.5], 0.15, [0.0, 0.6, 0.6])
    out = {}
    for target in ("measured", "desired"):
        rec = Recorder()
        with backend(thesis_arm(), 0.01, q0=q0) as sim:
            task = Task("ee", AnalyticTaskModel(analytic, "ee"), FixedGoal([0.02, 0.5]),
                        TaskController(2, kp=5.0))
            loop = ControlLoop(sim, [task], AnalyticDynamics(analytic), observers=[rec],
                               impedance=impedance, learn_target=target)
            for k in range(20):
                loop.step(k * 0.01)
        out[target] = rec.samples
    # PyBullet integrates the exact model's torques to the acceleration asked for; ARBORIS's
    # implicit Coriolis term N q̇(t+dt) makes them differ at O(dt)
    tol = 1e-6 if backend is PyBulletArm else 0.05
    for a, b in zip(out["measured"], out["desired"], strict=True):
        np.testing.assert_allclose(a.qdd, b.qdd, rtol=tol, atol=tol)
        np.testing.assert_array_equal(a.tau, b.tau)
    assert any(not np.array_equal(a.qdd, b.qdd)
               for a, b in zip(out["measured"], out["desired"], strict=True))
    # the torque learnt is the one applied: the model's own torque at the desired q̈ (with
    # ARBORIS's impedance, Γ0 + Z q̇(t+dt) = ID(q, q̇, K_v (q̇* − q̇(t+dt))))
    s = out["desired"][5]
    np.testing.assert_allclose(analytic.inverse_dynamics(s.q, s.qd, s.qdd), s.tau, atol=1e-6)
    with pytest.raises(ValueError, match="learn_target"):
        ControlLoop(PyBulletArm(thesis_arm(), 0.01), [Task(
            "ee", AnalyticTaskModel(analytic, "ee"), FixedGoal([0.0, 0.5]),
            TaskController(2, kp=5.0))], AnalyticDynamics(analytic), learn_target="planned")


# ------------------------------------------------------------------ the readings
def test_reading_validation_and_stages():
    printed = ch6_readings.PRINTED
    assert printed.stages == ("tasks",) and printed.law == "explicit"
    imp = Reading.from_config("x", {"label": "l", "integration": "arboris", "impedance": True})
    assert imp.stages == ("tasks", "perturbation") and imp.law == "impedance"
    assert Reading.from_config("x", {"label": "l", "refine": {"excitation": 5.0}}).stages == (
        "tasks",)
    assert Reading.from_config("x", {"label": "l", "learner": "ssgpr"}).stages == (
        "id", "tasks", "perturbation", "online", "joint")
    assert imp.loop_kwargs(7.0) == {"velocity_gain": 7.0, "impedance": True,
                                    "learn_target": "measured"}
    for bad, match in (({"learner": "gpr"}, "learner"), ({"impedance": True}, "arboris"),
                       ({"refine": {"length": 3}}, "refine"),
                       ({"learner": "ssgpr", "refine": {"w_gen": 0.9}}, "LWPR settings"),
                       ({"velocity_gain": -1.0}, "velocity_gain")):
        with pytest.raises(ValueError, match=match):
            Reading.from_config("bad", {"label": "l", **bad})


def test_set_w_gen_equals_the_constructor_value(analytic):
    """A model switched to w_gen 0.9 learns a stream as one built with it (bit for bit), and
    creates more fields than with 0.5."""
    X, T = ch6_states.id_dataset(
        analytic, *ch6_states.random_states(np.random.default_rng(5), 600, 3, 10.0, 200.0))
    a = ch6_id.make_lwpr(ch6_id.id_params(TABLE_6_1, 3), n_in=9, n_out=3)
    a.set_w_gen(0.9)
    b = ch6_id.make_lwpr(ch6_id.id_params({**TABLE_6_1, "w_gen": 0.9}, 3), n_in=9, n_out=3)
    c = ch6_id.make_lwpr(ch6_id.id_params(TABLE_6_1, 3), n_in=9, n_out=3)
    for m in (a, b, c):
        m.partial_fit(X, T)
    np.testing.assert_array_equal(a.predict(X[:50]), b.predict(X[:50]))
    assert a.n_rfs == b.n_rfs and min(a.n_rfs) > max(c.n_rfs)
    assert a.params["w_gen"] == 0.9
    with pytest.raises(ValueError, match="w_gen"):
        a.set_w_gen(1.5)


def test_excited_dynamics_adds_a_seeded_acceleration(analytic):
    q, qd, qdd = np.array([0.1, 0.2, 0.3]), np.zeros(3), np.ones(3)
    a, b = ExcitedDynamics(analytic, 20.0, 3), ExcitedDynamics(analytic, 20.0, 3)
    ta = [a.torques(q, qd, qdd) for _ in range(200)]
    tb = [b.torques(q, qd, qdd) for _ in range(200)]
    np.testing.assert_array_equal(ta, tb)
    eps = np.array([np.linalg.solve(analytic.mass_matrix(q),
                                    t - analytic.inverse_dynamics(q, qd, qdd)) for t in ta])
    assert abs(eps.mean()) < 3.0 and eps.std() == pytest.approx(20.0, rel=0.15)
    np.testing.assert_array_equal(ExcitedDynamics(analytic, 0.0, 3).torques(q, qd, qdd),
                                  analytic.inverse_dynamics(q, qd, qdd))


def test_refinement_readings_change_what_the_model_learns():
    """A fresh model learns along the path only; w_gen 0.9 adds fields during the refinement
    and the test runs with Table 6.1's again; the reading's name carries its metrics."""
    boot = {"params": TABLE_6_1, "n_samples": 300, "qd_max": 10.0, "qdd_max": 200.0}
    fresh = Reading.from_config("lwpr_fresh_path", {"label": "l", "refine": {"fresh": True}})
    dense = Reading.from_config("lwpr_dense", {"label": "l", "refine": {"w_gen": 0.9}})
    refined = []
    base_refined, fresh_refined = [], []
    ch6_tasks.refine_and_test(SETUP, TASKS, boot, seed=0, refined=base_refined)
    _, series, m = ch6_tasks.refine_and_test(SETUP, TASKS, boot, seed=0, reading=fresh,
                                             refined=fresh_refined)
    ch6_tasks.refine_and_test(SETUP, TASKS, boot, seed=0, reading=dense, refined=refined)
    assert set(series) == {"analytic", "lwpr_fresh_path"}
    assert all(k.startswith("ch6.tasks.lwpr_fresh_path.") for k in m["lwpr_fresh_path"])
    # the models after the refinement, before their tests
    base_n, fresh_n, dense_n = (max(r[0].n_rfs) for r in (base_refined, fresh_refined,
                                                           refined))
    assert 0 < fresh_n < base_n < dense_n
    assert fresh_refined[0].n_data < base_refined[0].n_data - 299  # no random bootstrap
    assert refined[0].params["w_gen"] == TABLE_6_1["w_gen"]


def test_readings_table_summarises_the_seeds():
    runs = [{"metrics": {"ch6.tasks.a.ee_err_max": {"value": v},
                         "ch6.perturb.a.on_dev_fifth": {"value": d},
                         "ch6.perturb.a.after_recovery_time": {"value": r}}}
            for v, d, r in ((0.001, 0.005, 12.0), (0.003, 0.02, None))]
    t = readings_table(runs, ["a", "b"], {"a": "A"}, {"a": ["tasks", "perturbation"],
                                                      "b": ["tasks"]}, 0.01)
    row = t.set_index("model").loc["a"]
    assert row.fig6_4_ee_err_max == "0.002 ± 0.001" and row.fig6_4_seeds_under_bound == "2/2"
    assert row.fig6_7_seeds_adapted == "1/2" and row.fig6_8_seeds_recovered == "1/2"
    assert row.fig6_8_recovery_time == "12 (1/2)"
    b = t.set_index("model").loc["b"]
    assert b.fig6_1_nmae_tau1 == "= lwpr" and b.fig6_7_dev_fifth == "= lwpr"
    assert b.fig6_4_ee_err_max == ""


def test_online_errors_are_the_prediction_before_each_update(analytic):
    model = ch6_id.make_lwpr(ch6_id.id_params(TABLE_6_1, 3), n_in=9, n_out=3)
    dyn = OnlineErrors(model)
    from redlearn.control.models import StepSample

    q, qd, qdd = np.array([1.0, 0.5, 0.2]), np.zeros(3), np.ones(3)
    tau = analytic.inverse_dynamics(q, qd, qdd)
    before = model.predict(np.concatenate([q, qd, qdd])).copy()
    dyn.observe(StepSample(0.0, q, qd, qdd, tau, {}))
    errs = dyn.take_errors()
    np.testing.assert_array_equal(errs[0], np.abs(before - tau))
    assert model.n_data == 1 and dyn.take_errors().shape == (0, 3)


def test_perturbation_reading_plumbing():
    """A reading's learner under the force: its name carries the metrics; its stage settings
    (SSGPR's forgetting) are used."""
    pert = {"bootstrap_samples": 400, "lwpr": {"w_prune": 0.9}, "goals_x": [-0.4, 0.4],
            "height": 0.5, "ik_guess": [-0.3, 0.8], "precision": 0.05, "kp": 2.0,
            "force": 30.0, "force_direction": "down", "force_application": "joint_torque",
            "adapt_duration": 1.0, "switch_timeout": 1.0, "after_duration": 1.0,
            "reaches_shown": 5, "straight_tol": 0.01, "lost_deviation": 0.6,
            "velocity_gain": None, "semiparametric": {"residual_params": {"forgetting": 0.9}}}
    boot = {"params": TABLE_6_1, "qd_max": 10.0, "qdd_max": 200.0}
    r = Reading.from_config("semi", {"label": "l", "learner": "semiparametric"})
    stab = {}
    series, reaches, m = ch6_perturb.run_learner(
        SETUP, pert, boot, {}, "semi", 0, reading=r,
        learner_params={"residual_inputs": "q", "residual_params": {"n_features": 20}},
        stability=stab, stability_every=10)
    assert "ch6.perturb.semi.on_dev_first" in m and m["ch6.perturb.semi.size_final_features"][
        "value"] == 20
    assert set(stab) == {"on", "off"} and len(stab["off"]) == 10
    assert isinstance(stab["on"], pd.DataFrame) and (stab["off"].rho < 1e-6).all()
