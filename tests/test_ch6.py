"""Chapter 6, §6.1.1 (Fig 6.1): the LWPR inverse-dynamics bootstrap."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from redlearn.experiments.ch6 import inverse_dynamics as ch6_id
from redlearn.experiments.ch6 import states as ch6_states
from redlearn.robots import AnalyticArm, thesis_arm

TABLE_6_1 = {"norm_in": [2 * np.pi, 10.0, 200.0], "init_D": 0.1, "update_D": True,
             "init_alpha": 1.0e4, "w_gen": 0.5, "penalty": 1.0e-6}


@pytest.fixture(scope="module")
def analytic() -> AnalyticArm:
    return AnalyticArm(thesis_arm())


def test_batch_inverse_dynamics_equal_the_single_calls(analytic):
    rng = np.random.default_rng(0)
    Q, Qd, Qdd = ch6_states.random_states(rng, 300, 3, 10.0, 200.0)
    tau = analytic.inverse_dynamics_batch(Q, Qd, Qdd)
    for i in (0, 1, 150, 299):
        np.testing.assert_array_equal(tau[i], analytic.inverse_dynamics(Q[i], Qd[i], Qdd[i]))
    # and the kinematic cache is not left stale by RNEA
    np.testing.assert_array_equal(analytic.position(Q[5], "ee"),
                                  analytic.positions_jacobians(Q[5:6], "ee")[0][0])
    with pytest.raises(ValueError, match="shape"):
        analytic.inverse_dynamics_batch(Q, Qd[:10], Qdd)


def test_random_states_lie_in_the_thesis_ranges():
    Q, Qd, Qdd = ch6_states.random_states(np.random.default_rng(1), 5000, 3, 10.0, 200.0)
    assert Q.min() >= 0 and Q.max() < 2 * np.pi
    assert np.abs(Qd).max() <= 10.0 and np.abs(Qdd).max() <= 200.0
    # the ranges are used, not a corner of them
    assert Qd.min() < -9.0 and Qd.max() > 9.0 and Qdd.min() < -180 and Qdd.max() > 180


def test_norm_in_is_spread_per_joint_kind():
    np.testing.assert_array_equal(ch6_id.id_norm_in([6.0, 10.0, 200.0], 2),
                                  [6.0, 6.0, 10.0, 10.0, 200.0, 200.0])
    with pytest.raises(ValueError, match="joint kind"):
        ch6_id.id_norm_in([6.0, 10.0], 3)
    with pytest.raises(ValueError, match="positive"):
        ch6_id.id_norm_in([6.0, -10.0, 200.0], 3)


def test_nmae_is_the_thesis_formula():
    tau = np.array([[1.0, 0.0], [-2.0, 0.0], [3.0, 0.0]])
    tau_hat = np.array([[1.5, 0.0], [-2.0, 0.0], [4.0, 0.0]])
    # τ1: mean |error| 0.5, largest predicted |τ̂| 4; τ2 predicted 0 everywhere: undefined
    err = ch6_id.nmae(tau_hat, tau)
    assert err[0] == pytest.approx(0.5 / 4.0)
    assert np.isnan(err[1])


def test_the_bootstrap_learns_the_inverse_dynamics(analytic):
    """On held-out random states the learnt τ1 beats the best constant guess by far, and
    with w_prune at its default no receptive field is ever removed."""
    curve = ch6_id.bootstrap_curve(analytic, TABLE_6_1, 3000, 500, 400, 10.0, 200.0, seed=3)
    assert list(curve.n_samples) == [500, 1000, 1500, 2000, 2500, 3000]
    for j in (1, 2, 3):
        assert np.all(np.diff(curve[f"rfs_out{j}"]) >= 0)
    X, T = ch6_states.id_dataset(
        analytic, *ch6_states.random_states( np.random.default_rng([3, 61]), 400, 3, 10.0, 200.0))
    model = ch6_id.make_lwpr(ch6_id.id_params(TABLE_6_1, 3), n_in=9, n_out=3)
    Xtr, Ttr = ch6_states.id_dataset(
        analytic, *ch6_states.random_states( np.random.default_rng([3, 60]), 3000, 3, 10.0, 200.0))
    model.partial_fit(Xtr, Ttr)
    mae = np.mean(np.abs(model.predict(X) - T), axis=0)
    mae_const = np.mean(np.abs(T - np.median(Ttr, axis=0)), axis=0)
    assert mae[0] < 0.7 * mae_const[0]  # τ1; τ2 and τ3 are barely learnt at 3,000 samples
    # the curve's last NMAE is this model's (the same stream, the same held-out states)
    assert curve.nmae_tau1.iloc[-1] == pytest.approx(ch6_id.nmae(model.predict(X), T)[0])


def test_trial_metrics_windows():
    n = np.arange(100, 3001, 100)
    curve = pd.DataFrame({
        "n_samples": n,
        "nmae_tau1": np.where(n > 2000, 0.2, np.where(n > 1000, 0.25, 0.5)),
        "rfs_max": n // 10,
    })
    m = ch6_id.trial_metrics(curve, 1000)
    pre = "ch6.id_bootstrap.lwpr"
    assert m[f"{pre}.nmae_tau1_final"]["value"] == pytest.approx(0.2)
    assert m[f"{pre}.nmae_tau1_change_last_window"]["value"] == pytest.approx(0.2)
    assert m[f"{pre}.rfs_per_output_final"]["value"] == 300
    assert m[f"{pre}.rfs_growth_last_window"]["value"] == pytest.approx(300 / 200 - 1)
    with pytest.raises(ValueError, match="window"):
        ch6_id.trial_metrics(curve, 2000)


# ------------------------------------------------------------------ Fig 6.2-6.4
from redlearn.control.models import StepSample  # noqa: E402
from redlearn.experiments.ch6 import tasks as ch6_tasks  # noqa: E402
from redlearn.experiments.common.setup import Setup  # noqa: E402
from redlearn.learners.dynamics_models import LWPRDynamicsModel  # noqa: E402

TASKS = {"ee_goal": [0.0, 0.5], "wrist_goals": [-0.15, 0.15], "precision": 0.001,
         "kp1": 40.0, "kp2": 0.5, "start_guess": [0.0, 0.6, 0.6], "duration": 8.0,
         "settle_time": 1.0}
SETUP = Setup((0.5, 0.4, 0.2), (1.0, 0.8, 0.2), 9.81, 0.01, 1e-6, 0.0)


class ScaledInertia:
    """The exact ID with its inertia scaled: τ = A(q) (k q̈) + b(q, q̇) + g(q)."""

    learns = False

    def __init__(self, analytic: AnalyticArm, k: float) -> None:
        self.analytic, self.k = analytic, k

    def torques(self, q, qd, qdd):
        return self.analytic.inverse_dynamics(q, qd, self.k * np.asarray(qdd))

    def observe(self, sample) -> None:
        pass


def test_start_posture_meets_both_tasks(analytic):
    q0 = ch6_tasks.start_posture(analytic, [0.0, 0.5], 0.15, [0.0, 0.6, 0.6])
    np.testing.assert_allclose(analytic.position(q0, "ee"), [0.0, 0.5], atol=1e-10)
    assert analytic.position(q0, "wrist")[0] == pytest.approx(0.15, abs=1e-10)


def test_algorithm_5_loop_tolerates_inertia_errors_below_twice(analytic):
    """q̈* = (q̇* − q̇)/dt makes the joint-velocity loop deadbeat: the two tasks are held with
    the exact ID and with half its inertia, and lost with 2.2 times it, unless K_v is lowered
    (the loop's error factor is I − K_v dt A⁻¹Â)."""
    q0 = ch6_tasks.start_posture(analytic, [0.0, 0.5], 0.15, [0.0, 0.6, 0.6])
    from redlearn.control import AnalyticDynamics

    _, exact = ch6_tasks.run_test(SETUP, analytic, q0, TASKS, AnalyticDynamics(analytic))
    _, half = ch6_tasks.run_test(SETUP, analytic, q0, TASKS, ScaledInertia(analytic, 0.5))
    _, over = ch6_tasks.run_test(SETUP, analytic, q0, TASKS, ScaledInertia(analytic, 2.2))
    _, slow = ch6_tasks.run_test(SETUP, analytic, q0, {**TASKS, "velocity_gain": 5.0},
                                 ScaledInertia(analytic, 2.2))
    assert exact["ee_err_max"] < 1e-3 and half["ee_err_max"] < 1e-3
    assert over["ee_err_max"] > 0.1
    assert slow["ee_err_max"] < 5e-3


def test_lwpr_dynamics_model_is_eq_6_1(analytic):
    """Torques are the LWPR prediction at [q mod 2π, q̇, q̈]; observe learns the applied τ
    against the acceleration the step produced."""
    model = ch6_id.make_lwpr(ch6_id.id_params(TABLE_6_1, 3), n_in=9, n_out=3)
    X, T = ch6_states.id_dataset(
        analytic, *ch6_states.random_states(np.random.default_rng(7), 500, 3, 10.0, 200.0))
    model.partial_fit(X, T)
    dyn = LWPRDynamicsModel(model)
    q, qd, qdd = np.array([7.0, -1.0, 0.5]), np.array([0.1, 0.2, -0.3]), np.array([1.0, 2.0, 3.0])
    x = np.concatenate([np.mod(q, 2 * np.pi), qd, qdd])
    np.testing.assert_array_equal(dyn.torques(q, qd, qdd), model.predict(x))
    tau = analytic.inverse_dynamics(q, qd, qdd)
    before = np.abs(dyn.torques(q, qd, qdd) - tau).sum()
    for _ in range(30):
        dyn.observe(StepSample(0.0, q, qd, qdd, tau, {}))
    assert np.abs(dyn.torques(q, qd, qdd) - tau).sum() < 0.5 * before
    frozen = LWPRDynamicsModel(model, learn=False)
    n = model.n_data
    frozen.observe(StepSample(0.0, q, qd, qdd, tau, {}))
    assert model.n_data == n
    with pytest.raises(ValueError, match="3·n inputs"):
        LWPRDynamicsModel(ch6_id.make_lwpr({}, n_in=3, n_out=2))


def test_refine_and_test_plumbing():
    """One tiny seed: the analytic baseline holds, the learnt ID is tested after each count of
    refining movements (the refinement reaching them), and each model's metrics carry its id."""
    params = {**TASKS, "duration": 3.0, "refine_init_D": 5.0, "refine_movements": [0, 1],
              "refine_timeout": 30.0, "accuracy_ratio": 1.5, "velocity_gain": None}
    boot = {"params": TABLE_6_1, "n_samples": 300, "qd_max": 10.0, "qdd_max": 200.0}
    table, series, metrics = ch6_tasks.refine_and_test(SETUP, params, boot, seed=0)
    assert list(table.refine_movements) == [0, 1] and table.refine_reached.all()
    assert table.refine_time.iloc[1] > 5.0  # one wrist movement at K_p2 = 0.5 takes seconds
    assert set(series) == {"analytic", "lwpr"} and len(series["lwpr"]) == 300
    assert metrics["analytic"]["ch6.tasks.analytic.ee_err_max"]["value"] < 1e-3
    assert all(k.startswith("ch6.tasks.lwpr.") for k in metrics["lwpr"])
    assert "ch6.tasks.lwpr.refine_movements_needed" in metrics["lwpr"]
    # the fields the refinement created are counted before each test (none before refining;
    # a model only grows while it refines), and the longest refinement's count is a metric
    assert table.refine_new_rfs.iloc[0] == 0 and table.refine_new_rfs.iloc[1] >= 0
    assert (metrics["lwpr"]["ch6.tasks.lwpr.refine_new_rfs"]["value"]
            == table.refine_new_rfs.iloc[-1])


# ------------------------------------------------------------------ Fig 6.5
def test_xcsf_dynamics_model_learns_eq_6_2(analytic):
    """XCSF's condition is (q mod 2π, q̇), its input q̈, its output τ; the online error is the
    prediction before each update; a state faster than qd_max is counted, not learnt."""
    from redlearn.experiments.ch6 import xcsf as ch6_xcsf
    from redlearn.learners.dynamics_models import XCSFDynamicsModel

    params = {"max_pop": 200, "min_stretch": 0.25, "compaction_type": 0, "closest_match": True}
    model = XCSFDynamicsModel(ch6_xcsf.make_xcsf_id(params, 3, 10.0, seed=1), 10.0)
    rng = np.random.default_rng(2)
    q = rng.uniform(0.0, 2 * np.pi, 3)
    qd = np.array([0.5, -0.2, 0.1])
    for _ in range(300):  # one state, accelerations varying: τ is linear in q̈ there
        qdd = rng.uniform(-50.0, 50.0, 3)
        model.observe(StepSample(0.0, q + 2 * np.pi, qd, qdd,
                                 analytic.inverse_dynamics(q, qd, qdd), {}))
    err = model.take_errors()
    assert err.shape == (300, 3) and model.take_errors().shape == (0, 3)
    assert err[-50:, 0].mean() < 0.2 * err[:50, 0].mean()
    qdd = np.array([10.0, -5.0, 3.0])
    np.testing.assert_allclose(model.torques(q, qd, qdd), analytic.inverse_dynamics(q, qd, qdd),
                               rtol=0.05, atol=0.05)
    model.observe(StepSample(0.0, q, np.array([11.0, 0.0, 0.0]), qdd, np.zeros(3), {}))
    assert model.skipped == 1 and model.take_errors().shape == (0, 3)


def test_fig_6_5_run_fills_the_population():
    from redlearn.experiments.ch6 import xcsf as ch6_xcsf

    params = {"iterations": 1500, "eval_every": 500, "kp": 5.0, "precision": 0.01,
              "goal_timeout": 10.0, "qd_max": 10.0}
    xp = {"max_pop": 40, "min_stretch": 0.25, "compaction_type": 0, "closest_match": True}
    curve, _ = ch6_xcsf.run_learning_curve(SETUP, params, xp, seed=0)
    assert list(curve.iteration) == [500, 1000, 1500]
    assert np.all(np.diff(curve.n_micro) >= 0) and curve.n_micro.iloc[-1] == 40  # fills up
    m = ch6_xcsf.run_metrics(curve, 40, 500)
    assert m["ch6.xcsf_id.xcsf.micro_share_final"]["value"] == 1.0


# ------------------------------------------------------------------ Fig 6.6
class OracleXCSF:
    """Stands in for an XCSF inverse dynamics: the exact ID at (z = (q, q̇), x = q̈)."""

    z_dim, x_dim, y_dim = 6, 3, 3

    def __init__(self, analytic: AnalyticArm, nan: bool = False) -> None:
        self.analytic, self.nan = analytic, nan

    def predict(self, z, x):
        if self.nan:
            return np.full(3, np.nan)
        return self.analytic.inverse_dynamics(z[:3], z[3:], x)

    def update(self, z, x, y):
        return self.predict(z, x)


def test_fig_6_6_run_with_an_exact_model_goes_straight(analytic):
    from redlearn.experiments.ch6 import xcsf as ch6_xcsf

    p = {"start": [0.1, 1.0], "goal": [0.2, 0.5], "precision": 0.01, "kp": 5.0,
         "duration": 4.0, "ik_guess": [0.0, 0.6, 0.6], "learn": True, "velocity_gain": None}
    ts, m = ch6_xcsf.run_point_to_point(SETUP, p, OracleXCSF(analytic), 10.0)
    pre = "ch6.xcsf_p2p.xcsf"
    assert m[f"{pre}.n_reaches"]["value"] >= 1
    assert m[f"{pre}.straightness_final"]["value"] <= 1.05
    assert np.isnan(m[f"{pre}.diverged_at"]["value"]) and len(ts) == 400
    ts, m = ch6_xcsf.run_point_to_point(SETUP, p, OracleXCSF(analytic, nan=True), 10.0)
    assert m[f"{pre}.diverged_at"]["value"] == 0.0 and m[f"{pre}.n_reaches"]["value"] == 0
    assert np.isnan(m[f"{pre}.straightness_final"]["value"])


# ------------------------------------------------------------------ Fig 6.7-6.8
from redlearn.experiments.ch6 import perturb as ch6_perturb  # noqa: E402
from redlearn.sim.perturbation import JointTorquePerturbation  # noqa: E402
from redlearn.sim.pybullet_backend import PyBulletArm  # noqa: E402

PERTURB = {"bootstrap_samples": 2000, "lwpr": {"w_prune": 0.9}, "goals_x": [-0.4, 0.4],
           "height": 0.5, "ik_guess": [-0.3, 0.8], "precision": 0.05, "kp": 2.0,
           "force": 30.0, "force_direction": "down", "force_application": "joint_torque",
           "adapt_duration": 3.0, "switch_timeout": 3.0, "after_duration": 3.0,
           "reaches_shown": 5, "straight_tol": 0.01, "lost_deviation": 0.6,
           "velocity_gain": None,
           "task_reading": {"q_margin": 0.5, "ik_points": 9, "qd_max": 2.0, "qdd_max": 20.0,
                            "init_D": 5.0}}
BOOT = {"params": {"norm_in": [6.283185307179586, 10.0, 200.0], "init_D": 0.1,
                   "update_D": True, "init_alpha": 10000.0, "w_gen": 0.5, "penalty": 1e-6},
        "qd_max": 10.0, "qdd_max": 200.0}


@pytest.fixture(scope="module")
def analytic2() -> AnalyticArm:
    return AnalyticArm(thesis_arm(2))


def test_the_perturbation_adds_jt_f_to_the_applied_torques(analytic2):
    """Algorithm 6's integration: one step under τ gives the acceleration of τ + Jᵀf."""
    q0, tau = np.array([0.3, 1.1]), np.array([1.5, -0.7])
    f = np.array([0.0, -30.0])
    with PyBulletArm(thesis_arm(2), 0.01, q0=q0) as sim:
        b = JointTorquePerturbation(sim, analytic2, f)
        b.step(tau)
        _, qd = sim.state()
    tau_ext = analytic2.jacobian(q0, "ee").T @ f
    expected = analytic2.forward_dynamics(q0, np.zeros(2), tau + tau_ext) * 0.01
    np.testing.assert_allclose(qd, expected, rtol=1e-9, atol=1e-12)
    assert np.linalg.norm(tau_ext) > 1.0  # the force matters at this posture
    b.force = None
    np.testing.assert_array_equal(b.perturbation(q0), np.zeros(2))
    with pytest.raises(ValueError, match="two finite values"):
        b.force = [0.0, np.nan]


def test_analytic_runs_check_both_force_applications(analytic2):
    """τ^perturb = Jᵀf and PyBullet's external force move the arm the same way, and the
    unperturbed analytic ID reaches the goals straight while the force deviates it."""
    p = {**PERTURB, "adapt_duration": 4.0}
    _, reaches, m = ch6_perturb.run_analytic(SETUP, p)
    pre = "ch6.perturb.analytic"
    assert m[f"{pre}.force_check_max_diff"]["value"] < 1e-9
    assert m[f"{pre}.free_reaches"]["value"] >= 2
    assert m[f"{pre}.free_dev_max"]["value"] < 0.01
    assert m[f"{pre}.force_dev_max"]["value"] > 0.1  # the exact ID does not know the force
    assert set(reaches.run) == {"free", "force", "force_pybullet"}


def test_reach_settle_time():
    r = pd.DataFrame({"t_start": [0.0, 1.0, 2.0, 3.0, 4.0], "complete": [True] * 4 + [False],
                      "v_dev": [0.2, 0.005, 0.05, 0.004, 0.3]})
    assert ch6_perturb.settle_time(r, 0.5, 0.01) == pytest.approx(2.5)  # reach 3 onwards
    r.loc[3, "v_dev"] = 0.02
    assert np.isnan(ch6_perturb.settle_time(r, 0.0, 0.01))  # the last completed one is bent
    r.loc[:3, "v_dev"] = 0.001
    assert ch6_perturb.settle_time(r, 0.0, 0.01) == 0.0


@pytest.mark.parametrize("learner", ["lwpr", "lwpr_task", "xcsf"])
def test_perturbation_run_plumbing(learner):
    series, reaches, m = ch6_perturb.run_learner(SETUP, PERTURB, BOOT, {
        "max_pop": 200, "min_stretch": 0.25, "compaction_type": 0, "closest_match": True},
        learner, 0)
    pre = f"ch6.perturb.{learner}"
    assert {"on", "off"} <= set(series) and set(reaches.run) <= {"on", "off"}
    assert len(series["off"]) <= 300 and series["off"].force_on.all()
    on = series["on"]
    removed = m[f"{pre}.force_removed_at"]["value"]
    if np.isfinite(removed):  # the force is removed at a goal switch, then 3 s more
        # the step that reaches the goal still has it; the next ones do not
        assert not on[on.t > removed + 1e-9].force_on.any()
        assert on[on.t <= removed + 1e-9].force_on.all()
        assert on.t.iloc[-1] < removed + 3.0
    for k in ("on_dev_first", "off_dev_last", "after_recovery_time", "on_adapt_time"):
        assert f"{pre}.{k}" in m
    size = "rfs_max" if learner.startswith("lwpr") else "macro"
    assert m[f"{pre}.size_bootstrap_{size}"]["value"] > 0


def test_learning_off_leaves_the_model_unchanged(analytic2):
    dyn = ch6_perturb.make_model("lwpr", analytic2, PERTURB, BOOT, {}, 0)
    dyn.learns = False
    x = np.array([0.0, 1.57, 0.1, -0.1, 1.0, -1.0])
    before = (list(dyn.learner.n_rfs), np.array(dyn.learner.predict(x)))
    ts, _, _ = ch6_perturb.run_reaching(SETUP, PERTURB, dyn, 0.0, None, 1.0)
    assert len(ts) == 100 and list(dyn.learner.n_rfs) == before[0]
    np.testing.assert_array_equal(dyn.learner.predict(x), before[1])
    dyn.learns = True  # learning on: the same run changes the model
    ch6_perturb.run_reaching(SETUP, PERTURB, dyn, 0.0, None, 1.0)
    assert not np.array_equal(dyn.learner.predict(x), before[1])
    with pytest.raises(ValueError, match="unknown chapter 6 learner"):
        ch6_perturb.make_model("gp", analytic2, PERTURB, BOOT, {}, 0)


def test_task_region_bootstrap_covers_the_segment(analytic2):
    """lwpr_task's states lie in the joint box of the segment between the goals, which holds
    the configurations of every point of it; velocities and accelerations in the narrow
    ranges; the labels are the exact ID of the unwrapped q; new fields get init_D 5."""
    reading = PERTURB["task_reading"]
    lo, hi = ch6_perturb.task_joint_box(analytic2, PERTURB, 0.0, 9)
    for x in (-0.4, -0.1, 0.25, 0.4):  # every point of the segment has a posture in the box
        q = ch6_perturb.solve_ik(lambda v: analytic2.position_jacobian(v, "ee"),
                                 np.array([x, 0.5]), 0.5 * (lo + hi))
        np.testing.assert_allclose(analytic2.position(q, "ee"), [x, 0.5], atol=1e-9)
        assert np.all(q >= lo - 0.05) and np.all(q <= hi + 0.05)
    X, T = ch6_perturb.task_region_states(analytic2, PERTURB, reading, 500, 0)
    assert np.all((X[:, :2] >= 0) & (X[:, :2] < 2 * np.pi))
    assert np.max(np.abs(X[:, 2:4])) <= 2.0 and np.max(np.abs(X[:, 4:])) <= 20.0
    np.testing.assert_allclose(T, analytic2.inverse_dynamics_batch(X[:, :2], X[:, 2:4],
                                                                   X[:, 4:]), atol=1e-9)
    dyn = ch6_perturb.make_model("lwpr_task", analytic2, {**PERTURB, "bootstrap_samples": 500},
                                 BOOT, {}, 0)
    assert dyn.learner.params["init_D"] == (5.0 * np.eye(6)).tolist()


def test_size_table_and_ratio():
    from redlearn.experiments.ch6 import sizes as ch6_sizes

    summary = {"ch6.id_bootstrap.lwpr.rfs_per_output_final": {"mean": 300.0, "std": 4.0, "n": 10},
               "ch6.xcsf_id.xcsf.macro_final": {"mean": 900.0, "std": 7.0, "n": 5},
               "ch6.perturb.xcsf.on_dev_fifth": {"mean": float("nan"), "std": 0.0, "n": 5}}
    m = ch6_sizes.size_metrics(summary, n_outputs=3)
    assert m["ch6.sizes.lwpr.rfs_total"]["value"] == 900.0
    assert m["ch6.sizes.lwpr.over_xcsf_classifiers"]["value"] == pytest.approx(1.0)
    assert np.isnan(ch6_sizes.size_metrics({}, 3)["ch6.sizes.lwpr.over_xcsf_classifiers"]["value"])
    table = ch6_sizes.size_table(summary)
    assert table.iloc[0]["size"].startswith("300 ± 4") and table.iloc[0]["thesis_size"] == "2300"
    assert "not measurable" in table.iloc[4]["accuracy"]  # NaN stays visible, never dropped
    assert "not run" in table.iloc[2]["size"]
    md = ch6_sizes.size_markdown(table)
    assert md.count("\n|") == len(table) + 2  # header, separator, one line per row
