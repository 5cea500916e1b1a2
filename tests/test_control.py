"""Pseudo-inverses, projectors, redundancy resolution, controllers and the control loop."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import null_space

from redlearn.control import (
    AnalyticDynamics,
    AnalyticTaskModel,
    ControlLoop,
    FixedGoal,
    GoalSequence,
    Task,
    TaskController,
    circle_reference,
    extended,
    local_optimization,
    nullspace_projector,
    pinv,
    prioritized,
    prioritized_stack,
)
from redlearn.control.ik import solve_ik
from redlearn.control.task_controllers import Reference, as_gain
from redlearn.robots import AnalyticArm, thesis_arm
from redlearn.sim import KinematicBackend, PyBulletArm

RNG = np.random.default_rng(11)


@pytest.fixture(scope="module")
def analytic() -> AnalyticArm:
    return AnalyticArm(thesis_arm())


def constrained_lsq(J1, nu1, J2, nu2):
    """Independent reference for Eq. 3.7: minimum-norm q̇ minimising ‖J2 q̇ − ν2‖ among the
    minimisers of ‖J1 q̇ − ν1‖, by an explicit null-space basis and lstsq."""
    q1 = np.linalg.lstsq(J1, nu1, rcond=None)[0]
    N = null_space(J1)
    if N.shape[1] == 0:
        return q1
    z = np.linalg.lstsq(J2 @ N, nu2 - J2 @ q1, rcond=None)[0]
    return q1 + N @ z


# ----------------------------------------------------------------------------- linear algebra
def test_pinv_matches_numpy_on_full_rank():
    for shape in [(2, 3), (3, 3), (1, 3), (3, 2)]:
        J = RNG.normal(size=shape)
        np.testing.assert_allclose(pinv(J), np.linalg.pinv(J), atol=1e-12)


def test_projector_properties(analytic):
    for _ in range(10):
        J = analytic.jacobian(RNG.uniform(-np.pi, np.pi, 3), "ee")
        P = nullspace_projector(J)
        np.testing.assert_allclose(J @ P, 0, atol=1e-12)  # J P = 0
        np.testing.assert_allclose(P @ P, P, atol=1e-12)  # P² = P
        np.testing.assert_allclose(P, P.T, atol=1e-12)  # P = Pᵀ
        assert np.trace(P) == pytest.approx(1.0)  # rank n − m
        # Eq. 1.31 gives the same projector away from singularities
        np.testing.assert_allclose(P, np.eye(3) - pinv(J) @ J, atol=1e-10)


def test_rank_loss_at_singular_configuration(analytic):
    """The straight arm (q = 0) is singular for the end-effector: rank 1."""
    J = analytic.jacobian(np.zeros(3), "ee")
    assert np.linalg.matrix_rank(J) == 1
    Jp = pinv(J)
    assert np.all(np.isfinite(Jp))
    np.testing.assert_allclose(J @ Jp @ J, J, atol=1e-12)  # Moore-Penrose conditions
    np.testing.assert_allclose(Jp @ J @ Jp, Jp, atol=1e-12)
    P = nullspace_projector(J)
    assert np.trace(P) == pytest.approx(2.0)  # the null space grew to dimension 2
    np.testing.assert_allclose(J @ P, 0, atol=1e-12)
    # nearly singular: truncation drops the tiny singular value instead of amplifying it
    J_near = J + np.array([[0, 0, 0], [0, 0, 1e-9]])
    assert np.abs(pinv(J_near, 1e-6)).max() < 10
    assert np.abs(pinv(J_near, 1e-12)).max() > 1e6


def test_damped_least_squares():
    J = RNG.normal(size=(2, 3))
    np.testing.assert_allclose(pinv(J, 1e-6, 1e-9), pinv(J), atol=1e-8)
    lam = 0.1
    expected = J.T @ np.linalg.inv(J @ J.T + lam**2 * np.eye(2))
    np.testing.assert_allclose(pinv(J, 1e-6, lam), expected, atol=1e-12)
    singular = np.array([[1.0, 0, 0], [1.0, 0, 0]])
    assert np.abs(pinv(singular, 1e-6, lam)).max() <= 1 / (2 * lam) + 1e-12


def test_prioritized_compatible_achieves_both(analytic):
    for _ in range(10):
        q = RNG.uniform(-np.pi, np.pi, 3)
        J1, J2 = analytic.jacobian(q, "ee"), analytic.jacobian(q, "wrist")[:1]
        nu1, nu2 = RNG.normal(size=2), RNG.normal(size=1)
        qd = prioritized(J1, nu1, J2, nu2)
        np.testing.assert_allclose(J1 @ qd, nu1, atol=1e-10)
        np.testing.assert_allclose(J2 @ qd, nu2, atol=1e-10)


def test_prioritized_incompatible_matches_constrained_lsq(analytic):
    for _ in range(10):
        q = RNG.uniform(-np.pi, np.pi, 3)
        J1, J2 = analytic.jacobian(q, "ee"), analytic.jacobian(q, "wrist")
        nu1, nu2 = RNG.normal(size=2), RNG.normal(size=2)
        qd = prioritized(J1, nu1, J2, nu2)
        np.testing.assert_allclose(J1 @ qd, nu1, atol=1e-10)  # task 1 exactly
        np.testing.assert_allclose(qd, constrained_lsq(J1, nu1, J2, nu2), atol=1e-9)
        # any other solution keeping task 1 does no better on task 2
        N = null_space(J1)
        for _ in range(5):
            other = qd + N @ RNG.normal(size=N.shape[1])
            assert np.linalg.norm(J2 @ other - nu2) >= np.linalg.norm(J2 @ qd - nu2) - 1e-12


def test_prioritized_stack_hierarchy():
    n = 6
    Js = [RNG.normal(size=(2, n)), RNG.normal(size=(2, n)), RNG.normal(size=(3, n))]
    nus = [RNG.normal(size=2), RNG.normal(size=2), RNG.normal(size=3)]
    J, nu = np.vstack(Js), np.concatenate(nus)
    qd = prioritized_stack(J, nu, np.array([2, 2, 3]))
    np.testing.assert_allclose(Js[0] @ qd, nus[0], atol=1e-10)
    np.testing.assert_allclose(Js[1] @ qd, nus[1], atol=1e-10)  # 4 ≤ 6: still compatible
    ref = constrained_lsq(np.vstack(Js[:2]), np.concatenate(nus[:2]), Js[2], nus[2])
    np.testing.assert_allclose(qd, ref, atol=1e-9)
    # with two tasks it is Eq. 3.7
    two = prioritized_stack(np.vstack(Js[:2]), np.concatenate(nus[:2]), np.array([2, 2]))
    np.testing.assert_allclose(two, prioritized(Js[0], nus[0], Js[1], nus[1]), atol=1e-10)


def test_extended_equals_projection_in_square_compatible_case(analytic):
    for _ in range(10):
        q = RNG.uniform(-np.pi, np.pi, 3)
        J1, J2 = analytic.jacobian(q, "ee"), analytic.jacobian(q, "wrist")[:1]
        if abs(np.linalg.det(np.vstack([J1, J2]))) < 1e-3:
            continue
        nu1, nu2 = RNG.normal(size=2), RNG.normal(size=1)
        np.testing.assert_allclose(extended(J1, nu1, J2, nu2), prioritized(J1, nu1, J2, nu2),
                                   atol=1e-9)
        np.testing.assert_allclose(extended(J1, nu1, J2, nu2),
                                   np.linalg.solve(np.vstack([J1, J2]), np.r_[nu1, nu2]),
                                   atol=1e-9)


def test_local_optimization_keeps_the_task_and_descends(analytic):
    q = np.array([0.3, 0.8, -0.5])
    J = analytic.jacobian(q, "ee")
    nu = np.array([0.1, -0.05])
    grad = 2 * q  # Q(q) = ‖q‖²
    qd = local_optimization(J, nu, grad, -0.5)
    np.testing.assert_allclose(J @ qd, nu, atol=1e-12)
    qd0 = pinv(J) @ nu
    assert grad @ qd < grad @ qd0  # α < 0 lowers Q compared with plain RMRC


# ----------------------------------------------------------------------------- controllers
def test_controllers():
    ref = Reference(np.array([1.0, 2.0]), np.array([0.5, 0.0]), np.zeros(2))
    xi = np.array([0.0, 1.0])
    p = TaskController(2, kp=5.0)
    np.testing.assert_allclose(p.command(ref, xi), [5.0, 5.0])  # Eq. 1.18 / 3.6
    pd = TaskController(2, kp=5.0, kd=[1.0, 2.0])
    np.testing.assert_allclose(pd.command(ref, xi, np.zeros(2)), [5.5, 5.0])  # Eq. 1.19
    pid = TaskController(2, kp=0.0, ki=2.0)
    pid.command(ref, xi, dt=0.1)
    np.testing.assert_allclose(pid.command(ref, xi, dt=0.1), [0.4, 0.4])  # Eq. 1.20
    ff = TaskController(2, kp=1.0, feedforward=True)
    np.testing.assert_allclose(ff.command(ref, xi), [1.5, 1.0])  # Eq. 1.21
    with pytest.raises(ValueError):
        as_gain([[1.0, 2.0], [0.0, 1.0]], 2, "kp")  # not symmetric
    with pytest.raises(ValueError):
        as_gain(-1.0, 2, "kp")
    with pytest.raises(ValueError):
        pd.command(ref, xi)  # PD needs ν


def test_goal_sequence_switches_at_precision():
    seq = GoalSequence([[0.0], [1.0]], precision=0.01)
    assert seq.reference(np.array([0.5]), 0.0).position[0] == 0.0
    assert seq.reference(np.array([0.005]), 0.1).position[0] == 1.0
    assert seq.reference(np.array([0.995]), 0.2).position[0] == 0.0  # cyclic
    assert [s.index for s in seq.switches] == [0, 1]
    with pytest.raises(ValueError):
        GoalSequence([[0.0]], precision=0.0)


def test_circle_reference_derivatives():
    ref = circle_reference([0.1, 0.2, 0.3], 0.05, 4.0, plane=(1, 2))
    h = 1e-6
    r0 = ref.reference(None, 1.0)
    fd = (ref.reference(None, 1.0 + h).position - ref.reference(None, 1.0 - h).position) / (2 * h)
    np.testing.assert_allclose(r0.velocity, fd, atol=1e-8)
    assert np.linalg.norm(r0.position[1:] - [0.2, 0.3]) == pytest.approx(0.05)


# ----------------------------------------------------------------------------- the loop
def test_exact_dynamics_make_the_arm_follow_the_desired_velocity(analytic):
    """With exact ID, q̈* = (q̇* − q̇)/dt gives q̇(t + dt) = q̇* (Algorithm 3)."""
    arm = analytic.arm
    with PyBulletArm(arm, q0=np.array([0.2, 0.5, 0.5])) as sim:
        task = Task("ee", AnalyticTaskModel(analytic, "ee"), FixedGoal([0.2, 0.5]),
                    TaskController(2, kp=5.0))
        loop = ControlLoop(sim, [task], AnalyticDynamics(analytic))
        for k in range(20):
            _, _, _, qd_des, *_ = loop.step(k * sim.dt)
            np.testing.assert_allclose(sim.state()[1], qd_des, atol=1e-9)


def test_hierarchy_respected_in_the_loop(analytic):
    """Over-constrained: task 1 converges as if alone; task 2 cannot disturb it."""
    arm = analytic.arm
    q0 = np.array([0.0, 0.6, 0.6])
    errs = {}
    for second in (False, True):
        with PyBulletArm(arm, q0=q0) as sim:
            tasks = [Task("ee", AnalyticTaskModel(analytic, "ee"), FixedGoal([0.2, 0.5]),
                          TaskController(2, kp=5.0))]
            if second:
                tasks.append(Task("wrist", AnalyticTaskModel(analytic, "wrist"),
                                  FixedGoal([0.45, 0.25]), TaskController(2, kp=5.0)))
            rec = ControlLoop(sim, tasks, AnalyticDynamics(analytic)).run(2.0)
        errs[second] = rec.errors[0]
    # in continuous time task 1's error decays as e^{-Kp t} whatever task 2 does; the 10 ms
    # discretisation leaves a second-order coupling only (under 1 % of the error here)
    np.testing.assert_allclose(errs[True], errs[False], rtol=0.01, atol=1e-4)
    assert errs[True][-1] < 1e-3


def test_velocity_backend_loop(analytic):
    be = KinematicBackend(3, analytic.position, q0=np.array([0.2, 0.5, 0.5]))
    task = Task("ee", AnalyticTaskModel(analytic, "ee"), FixedGoal([0.2, 0.6]),
                TaskController(2, kp=5.0))
    rec = ControlLoop(be, [task], dynamics=None).run(2.0)
    assert rec.errors[0][-1] < 1e-3 and np.all(np.isnan(rec.tau))


def test_models_observe_each_step(analytic):
    class Spy(AnalyticTaskModel):
        learns = True
        wants_task_velocity = True

        def __init__(self, *a):
            super().__init__(*a)
            self.samples = []

        def observe(self, sample):
            self.samples.append(sample)

    spy = Spy(analytic, "ee")
    with PyBulletArm(analytic.arm, q0=np.array([0.2, 0.5, 0.5])) as sim:
        loop = ControlLoop(sim, [Task("ee", spy, FixedGoal([0.2, 0.6]), TaskController(2))],
                           AnalyticDynamics(analytic))
        loop.run(0.1)
    assert len(spy.samples) == 10
    s = spy.samples[3]
    np.testing.assert_allclose(s.xi["ee"], analytic.position(s.q, "ee"), atol=1e-12)
    np.testing.assert_allclose(analytic.inverse_dynamics(s.q, s.qd, s.qdd), s.tau, atol=1e-8)
    np.testing.assert_allclose(s.xi_dot["ee"], analytic.jacobian(s.q, "ee") @ s.qd, atol=1e-12)


def test_exploration_noise_is_seeded_and_moves_an_untrained_arm(analytic):
    class Blind(AnalyticTaskModel):
        def predict(self, q):  # an untrained model: no Jacobian at all
            return np.zeros(2), np.zeros((2, 3))

    def run(std, seed):
        with PyBulletArm(analytic.arm, q0=np.array([0.2, 0.5, 0.5])) as sim:
            task = Task("ee", Blind(analytic, "ee"), FixedGoal([0.2, 0.6]), TaskController(2))
            return ControlLoop(sim, [task], AnalyticDynamics(analytic), exploration_std=std,
                               exploration_seed=seed).run(0.5).q

    assert np.ptp(run(0.0, 0), axis=0).max() == 0.0  # Ĵ = 0: the arm never moves
    moved = run(0.1, 3)
    assert np.ptp(moved, axis=0).min() > 0
    np.testing.assert_array_equal(moved, run(0.1, 3))
    assert not np.array_equal(moved, run(0.1, 4))


def test_exploration_noise_drawn_in_blocks_is_the_sequence_of_single_draws(analytic):
    """The loop draws its exploration noise a block at a time; the vectors are those that one
    generator call per step would give, across block boundaries."""
    from redlearn.control.loop import _NOISE_BLOCK

    with PyBulletArm(analytic.arm, q0=np.array([0.2, 0.5, 0.5])) as sim:
        task = Task("ee", AnalyticTaskModel(analytic, "ee"), FixedGoal([0.2, 0.6]),
                    TaskController(2))
        loop = ControlLoop(sim, [task], AnalyticDynamics(analytic), exploration_std=0.07,
                           exploration_seed=11)
        drawn = np.array([loop._exploration(3) for _ in range(2 * _NOISE_BLOCK + 5)])
    rng = np.random.default_rng(11)
    single = np.array([rng.normal(0.0, 0.07, 3) for _ in range(2 * _NOISE_BLOCK + 5)])
    np.testing.assert_array_equal(drawn, single)


def test_goal_distance_is_numpys_norm():
    """The goal sources' distance (a dispatch-free sqrt(d·d)) is np.linalg.norm's number."""
    from redlearn.control.task_controllers import _norm

    rng = np.random.default_rng(5)
    for scale in (1e-9, 1e-3, 1.0, 1e3):
        for d in rng.normal(0.0, scale, (20_000, 2)):
            assert _norm(d) == float(np.linalg.norm(d))


def test_model_feedback_settles_where_the_model_believes(analytic):
    """§3.4: a model whose position is off by δ (its Jacobian exact) brings the measured point
    onto the goal with measured feedback, and leaves it δ away with the model's own ξ̂."""
    delta = np.array([0.03, -0.02])

    class Offset(AnalyticTaskModel):
        def predict(self, q):
            xi, J = super().predict(q)
            return xi + delta, J

    goal = np.array([0.2, 0.6])
    final = {}
    for feedback in ("measured", "model"):
        be = KinematicBackend(3, analytic.position, q0=np.array([0.2, 0.5, 0.5]))
        task = Task("ee", Offset(analytic, "ee"), FixedGoal(goal), TaskController(2, kp=5.0))
        rec = ControlLoop(be, [task], dynamics=None, feedback=feedback).run(4.0)
        final[feedback] = rec.frames["ee"][-1]
        # recorded errors are measured ones whichever position the controller saw
        np.testing.assert_allclose(rec.errors[0], np.linalg.norm(rec.frames["ee"] - goal, axis=1))
    assert np.linalg.norm(final["measured"] - goal) < 1e-4
    np.testing.assert_allclose(final["model"], goal - delta, atol=1e-4)
    with pytest.raises(ValueError, match="feedback"):
        ControlLoop(be, [task], dynamics=None, feedback="perceived")


def test_ik_places_the_point(analytic):
    q = solve_ik(AnalyticTaskModel(analytic, "ee").predict, np.array([0.1, 1.0]),
                 np.array([0.0, 0.6, 0.6]))
    np.testing.assert_allclose(analytic.position(q, "ee"), [0.1, 1.0], atol=1e-12)
    with pytest.raises(RuntimeError):
        solve_ik(AnalyticTaskModel(analytic, "ee").predict, np.array([2.0, 0.0]), np.ones(3))


def test_loop_rejects_bad_settings(analytic):
    with PyBulletArm(analytic.arm) as sim:
        task = Task("ee", AnalyticTaskModel(analytic, "ee"), FixedGoal([0.2, 0.5]),
                    TaskController(2))
        with pytest.raises(ValueError):
            ControlLoop(sim, [task], method="pseudo")
        with pytest.raises(ValueError):
            ControlLoop(sim, [])


def test_the_loops_shortcuts_give_the_same_numbers(analytic):
    """The loop's shortcuts change no bit: the analytic model's Jacobian-only path against its
    ``predict`` (a subclass replacing ``predict`` alone disables the shortcut; model feedback
    does not use it), a diagonal K_p applied elementwise against K_p @ e, and the recorded
    errors against their definition ‖ξ† − ξ‖ of the measured positions."""
    from redlearn.control.loop import _jacobian_only

    class ViaPredict(AnalyticTaskModel):
        """The model as it was: the arm's frame-name methods, one kinematics pass each."""

        def predict(self, q):
            return self.arm.position(q, self.frame), self.arm.jacobian(q, self.frame)

    def run(model_cls, feedback="measured"):
        with PyBulletArm(analytic.arm, q0=np.array([-0.3, 0.6, 0.6])) as sim:
            t1 = Task("ee", model_cls(analytic, "ee"), FixedGoal([0.2, 0.5]), TaskController(2))
            t2 = Task("wrist", model_cls(analytic, "wrist"), FixedGoal([0.45, 0.25]),
                      TaskController(2, kp=[3.0, 4.0]))
            loop = ControlLoop(sim, [t1, t2], AnalyticDynamics(analytic), feedback=feedback)
            return loop, loop.run(1.0)

    fast_loop, fast = run(AnalyticTaskModel)
    slow_loop, slow = run(ViaPredict)
    assert all(f is not None for f in fast_loop._jacobian_only)
    assert all(f is None for f in slow_loop._jacobian_only)
    assert all(f is None for f in run(AnalyticTaskModel, "model")[0]._jacobian_only)
    for name in ("q", "qd", "tau", "qd_des"):
        np.testing.assert_array_equal(getattr(fast, name), getattr(slow, name))
    for e_fast, e_slow, g, frame in zip(fast.errors, slow.errors, fast.goals, ("ee", "wrist"),
                                        strict=True):
        np.testing.assert_array_equal(e_fast, e_slow)
        np.testing.assert_array_equal(e_fast, np.linalg.norm(g - fast.frames[frame], axis=1))
    q = fast.q[-1]
    for frame in ("ee", "wrist"):
        model = AnalyticTaskModel(analytic, frame)
        np.testing.assert_array_equal(model.predict_jacobian(q), analytic.jacobian(q, frame))
        for a, b in zip(model.predict(q), ViaPredict(analytic, frame).predict(q), strict=True):
            np.testing.assert_array_equal(a, b)

    class OwnKinematics(AnalyticArm):  # an arm that computes its kinematics its own way
        def jacobian(self, q, frame="ee"):
            return 2.0 * super().jacobian(q, frame)

    assert _jacobian_only(AnalyticTaskModel(OwnKinematics(analytic.arm), "ee")) is None

    # components that are not a slice, and a one-component task: the recorded errors are
    # still those of the measured components
    with PyBulletArm(analytic.arm, q0=np.array([-0.3, 0.6, 0.6])) as sim:
        t1 = Task("ee", AnalyticTaskModel(analytic, "ee"), FixedGoal([0.5, 0.2]),
                  TaskController(2), components=(1, 0))
        t2 = Task("wrist", AnalyticTaskModel(analytic, "wrist"), FixedGoal([0.3]),
                  TaskController(1), components=(1,))
        rec = ControlLoop(sim, [t1, t2], AnalyticDynamics(analytic)).run(0.5)
    np.testing.assert_array_equal(
        rec.errors[0], np.linalg.norm(rec.goals[0] - rec.frames["ee"][:, [1, 0]], axis=1))
    np.testing.assert_array_equal(
        rec.errors[1], np.linalg.norm(rec.goals[1] - rec.frames["wrist"][:, [1]], axis=1))
    ctrl = TaskController(2, kp=[3.0, 4.0])
    assert ctrl._kp_diag is not None
    assert TaskController(2, kp=[[3.0, 1.0], [1.0, 4.0]])._kp_diag is None
    ref = FixedGoal([0.3, -0.2]).reference(np.zeros(2), 0.0)
    for xi in np.random.default_rng(0).normal(size=(200, 2)):
        np.testing.assert_array_equal(ctrl.command(ref, xi), ctrl._kp @ (ref.position - xi))


def test_analytic_task_model_on_icub_has_no_jacobian_only_path():
    """iCub's arm gives the position and the Jacobian together: the model keeps to
    ``predict`` (chapter 5's analytic runs) and the loop does not take the shortcut."""
    from redlearn.control.loop import _jacobian_only
    from redlearn.robots.icub import ICubArm

    arm = ICubArm()
    model = AnalyticTaskModel(arm, "fingertip")
    assert _jacobian_only(model) is None
    q = arm.random_configurations(np.random.default_rng(0), 1)[0]
    for a, b in zip(model.predict(q), arm.position_jacobian(q, "fingertip"), strict=True):
        np.testing.assert_array_equal(a, b)
