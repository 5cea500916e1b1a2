"""The planar arm: one description, two models (PyBullet, Pinocchio) that must agree."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from redlearn.robots import AnalyticArm, PlanarArm, thesis_arm
from redlearn.robots.planar_arm import box_inertia
from redlearn.sim import KinematicBackend, PyBulletArm

FRAMES = ("elbow", "wrist", "ee")


@pytest.fixture(scope="module")
def arm() -> PlanarArm:
    return thesis_arm()


@pytest.fixture(scope="module")
def analytic(arm) -> AnalyticArm:
    return AnalyticArm(arm)


def test_thesis_geometry_at_zero(analytic):
    q = np.zeros(3)
    np.testing.assert_allclose(analytic.position(q, "elbow"), [0.0, 0.50], atol=1e-15)
    np.testing.assert_allclose(analytic.position(q, "wrist"), [0.0, 0.90], atol=1e-15)
    np.testing.assert_allclose(analytic.position(q, "ee"), [0.0, 1.10], atol=1e-15)
    # a positive rotation about z moves the upward arm towards -x
    assert analytic.position(np.array([0.1, 0, 0]), "ee")[0] < 0


def test_closed_form_kinematics(analytic):
    rng = np.random.default_rng(3)
    l1, l2, l3 = 0.5, 0.4, 0.2
    for _ in range(20):
        q = rng.uniform(-np.pi, np.pi, 3)
        a1, a2, a3 = q[0], q[0] + q[1], q.sum()
        x = -(l1 * np.sin(a1) + l2 * np.sin(a2) + l3 * np.sin(a3))
        y = l1 * np.cos(a1) + l2 * np.cos(a2) + l3 * np.cos(a3)
        np.testing.assert_allclose(analytic.position(q, "ee"), [x, y], atol=1e-14)


def test_link_inertias_are_the_thesis_boxes(arm, analytic):
    for i, (length, mass) in enumerate(zip(arm.lengths, arm.masses, strict=True)):
        inertia = analytic.model.inertias[i + 1]
        assert inertia.mass == pytest.approx(mass)
        np.testing.assert_allclose(inertia.lever, [0.0, length / 2, 0.0], atol=1e-15)
        np.testing.assert_allclose(np.diag(inertia.inertia), box_inertia(mass, length))
    np.testing.assert_allclose(analytic.model.gravity.linear, [0.0, -9.81, 0.0])


def test_jacobian_matches_finite_differences(analytic):
    rng = np.random.default_rng(4)
    h = 1e-6
    for frame in FRAMES:
        q = rng.uniform(-np.pi, np.pi, 3)
        J = analytic.jacobian(q, frame)
        fd = np.column_stack([
            (analytic.position(q + h * e, frame) - analytic.position(q - h * e, frame)) / (2 * h)
            for e in np.eye(3)
        ])
        np.testing.assert_allclose(J, fd, atol=1e-8)


def test_batch_kinematics_equal_the_single_calls(analytic):
    """positions_jacobians gives position_jacobian's numbers row by row, bit for bit, and
    leaves the kinematic cache consistent with its last row."""
    Q = np.random.default_rng(2).uniform(-7.0, 7.0, (500, 3))
    for frame in ("ee", "wrist"):
        xs, js = analytic.positions_jacobians(Q, frame)
        for i in (0, 17, 499):
            x, J = analytic.position_jacobian(Q[i], frame)
            np.testing.assert_array_equal(xs[i], x)
            np.testing.assert_array_equal(js[i], J)
    analytic.positions_jacobians(Q[:5], "ee")
    np.testing.assert_array_equal(analytic.position(Q[4], "wrist"),
                                  analytic.positions_jacobians(Q[4:5], "wrist")[0][0])
    np.testing.assert_array_equal(analytic.position(Q[0], "ee"),
                                  analytic.positions_jacobians(Q[:1], "ee")[0][0])
    with pytest.raises(ValueError, match="shape"):
        analytic.positions_jacobians(Q[:, :2])


def test_mass_matrix_and_dynamics_consistent(analytic):
    rng = np.random.default_rng(5)
    q, qd, qdd = rng.normal(size=(3, 3))
    A = analytic.mass_matrix(q)
    np.testing.assert_allclose(A, A.T)
    assert np.linalg.eigvalsh(A).min() > 0
    tau = analytic.inverse_dynamics(q, qd, qdd)
    np.testing.assert_allclose(analytic.forward_dynamics(q, qd, tau), qdd, atol=1e-10)
    b = analytic.inverse_dynamics(q, qd, np.zeros(3))
    np.testing.assert_allclose(tau, A @ qdd + b, atol=1e-12)  # Eq. 1.16


def test_pybullet_frames_match_pinocchio(arm, analytic):
    rng = np.random.default_rng(6)
    with PyBulletArm(arm) as sim:
        for _ in range(20):
            q = rng.uniform(-2 * np.pi, 2 * np.pi, 3)
            sim.reset(q)
            pos = sim.frame_positions(FRAMES)
            ref = np.array([analytic.position(q, f) for f in FRAMES])
            np.testing.assert_allclose(pos, ref, atol=1e-9, rtol=0)


def test_pybullet_frame_velocities_are_jacobian_times_qdot(arm, analytic):
    rng = np.random.default_rng(12)
    with PyBulletArm(arm) as sim:
        for _ in range(10):
            q, qd = rng.uniform(-3, 3, 3), rng.uniform(-2, 2, 3)
            sim.reset(q, qd)
            ref = np.array([analytic.jacobian(q, f) @ qd for f in FRAMES])
            np.testing.assert_allclose(sim.frame_velocities(FRAMES), ref, atol=1e-9, rtol=0)
    be = KinematicBackend(3, analytic.position, q0=np.zeros(3), frame_jacobian=analytic.jacobian)
    be.step(np.array([0.1, 0.2, 0.3]))
    np.testing.assert_allclose(be.frame_velocities(["ee"])[0],
                               analytic.jacobian(be.state()[0], "ee") @ [0.1, 0.2, 0.3])


def test_pybullet_accelerations_match_pinocchio(arm, analytic):
    rng = np.random.default_rng(7)
    with PyBulletArm(arm) as sim:
        for _ in range(20):
            q, qd = rng.uniform(-3, 3, 3), rng.uniform(-3, 3, 3)
            tau = rng.uniform(-10, 10, 3)
            sim.reset(q, qd)
            sim.step(tau)
            q1, qd1 = sim.state()
            np.testing.assert_allclose((qd1 - qd) / sim.dt, analytic.forward_dynamics(q, qd, tau),
                                       atol=1e-9, rtol=0)
            np.testing.assert_allclose(q1, q + sim.dt * qd1, atol=1e-12)  # semi-implicit Euler


def test_external_force_matches_jacobian_transpose(arm, analytic):
    """A world force at a point of a link acts as τ_ext = Jᵀ f (Eq. 1.41)."""
    rng = np.random.default_rng(8)
    force = np.array([0.0, -30.0])  # chapter 6's 30 N
    with PyBulletArm(arm) as sim:
        for link in range(3):
            q, qd = rng.uniform(-3, 3, 3), rng.uniform(-1, 1, 3)
            point = np.array([0.0, rng.uniform(0, arm.lengths[link]), 0.0])
            sim.reset(q, qd)
            sim.step(np.zeros(3), force=force, force_link=link, force_point=point)
            _, qd1 = sim.state()
            tau_ext = analytic.external_torque(q, np.array([*force, 0.0]), link, point)
            expected = analytic.forward_dynamics(q, qd, np.zeros(3), tau_ext)
            np.testing.assert_allclose((qd1 - qd) / sim.dt, expected, atol=1e-9, rtol=0)


@pytest.mark.parametrize("n_dof", [3, 2])
def test_computed_torque_tracking_10s_agrees(n_dof):
    """10 s of computed-torque tracking: PyBullet and Pinocchio (same semi-implicit Euler,
    same torques from each one's own state) stay within 1e-9 rad."""
    arm = thesis_arm(n_dof)
    analytic = AnalyticArm(arm)
    n, dt = arm.n_dof, 0.01
    t = np.arange(1000) * dt
    w = np.linspace(0.5, 1.3, n)
    q_ref = 0.8 * np.sin(np.outer(t, w))
    qd_ref = 0.8 * w * np.cos(np.outer(t, w))
    qdd_ref = -0.8 * w**2 * np.sin(np.outer(t, w))
    kp, kd = 100.0, 20.0
    q_p, qd_p = np.zeros(n), np.zeros(n)
    with PyBulletArm(arm, dt) as sim:
        for k in range(len(t)):
            q_b, qd_b = sim.state()
            acc = qdd_ref[k] + kp * (q_ref[k] - q_b) + kd * (qd_ref[k] - qd_b)
            sim.step(analytic.inverse_dynamics(q_b, qd_b, acc))
            acc_p = qdd_ref[k] + kp * (q_ref[k] - q_p) + kd * (qd_ref[k] - qd_p)
            q_p, qd_p = analytic.step_semi_implicit(
                q_p, qd_p, analytic.inverse_dynamics(q_p, qd_p, acc_p), dt)
        q_b, _ = sim.state()
    np.testing.assert_allclose(q_b, q_p, atol=1e-9, rtol=0)
    assert np.abs(q_b - q_ref[-1]).max() < 0.05  # and it tracks


def test_pybullet_is_deterministic(arm):
    def run() -> np.ndarray:
        rng = np.random.default_rng(9)
        with PyBulletArm(arm, q0=np.array([0.1, 0.2, 0.3])) as sim:
            out = []
            for _ in range(200):
                sim.step(rng.uniform(-2, 2, 3), force=np.array([1.0, -3.0]))
                out.append(np.concatenate(sim.state()))
        return np.array(out)

    a, b = run(), run()
    assert np.array_equal(a, b)


def test_pybullet_state_reads_are_fresh_and_equal_uncached_queries(arm):
    """``state`` answers from the last read until the simulation changes (a step, a reset),
    with arrays of its own; ``frame_positions_velocities`` equals the two separate queries."""
    import pybullet as p

    rng = np.random.default_rng(4)
    with PyBulletArm(arm, q0=np.array([0.3, -0.2, 0.5])) as sim:
        for k in range(60):
            if k % 20 == 0:
                sim.reset(rng.uniform(-3, 3, 3), rng.uniform(-2, 2, 3))
            q, qd = sim.state()
            q[:] = np.nan  # the caller's copy: the next answer is unaffected
            raw = p.getJointStates(sim.body, sim.joints, physicsClientId=sim.cid)
            q2, qd2 = sim.state()
            assert np.array_equal(q2, [s[0] for s in raw])
            assert np.array_equal(qd2, [s[1] for s in raw]) and np.array_equal(qd2, qd)
            x, v = sim.frame_positions_velocities(FRAMES)
            assert np.array_equal(x, sim.frame_positions(FRAMES))
            assert np.array_equal(v, sim.frame_velocities(FRAMES))
            sim.step(rng.uniform(-2, 2, 3))
            assert not np.array_equal(sim.state()[1], qd2)  # a step is seen at once


def test_two_link_variant():
    arm2 = thesis_arm(2)
    assert arm2.lengths == (0.5, 0.4) and arm2.frame_names == ("elbow", "ee")
    an = AnalyticArm(arm2)
    np.testing.assert_allclose(an.position(np.zeros(2), "ee"), [0.0, 0.9], atol=1e-15)
    assert thesis_arm().two_link().lengths == (0.5, 0.4)


def test_bad_descriptions_and_inputs(analytic):
    with pytest.raises(ValueError):
        PlanarArm((0.5, -0.1), (1.0, 1.0))
    with pytest.raises(ValueError):
        PlanarArm((0.5,), (1.0, 2.0))
    with pytest.raises(ValueError):
        analytic.position(np.zeros(2), "ee")
    with pytest.raises(KeyError):
        analytic.position(np.zeros(3), "shoulder")


def test_urdf_is_valid_for_pinocchio(arm):
    model = pin.buildModelFromXML(arm.to_urdf())
    assert model.nq == 3 and model.nv == 3
    assert all(model.existFrame(f) for f in FRAMES)


def test_kinematic_backend_integrates_velocities(analytic):
    be = KinematicBackend(3, analytic.position, dt=0.01, q0=np.zeros(3))
    be.step(np.array([1.0, -2.0, 0.5]))
    q, qd = be.state()
    np.testing.assert_allclose(q, [0.01, -0.02, 0.005])
    np.testing.assert_allclose(qd, [1.0, -2.0, 0.5])
    np.testing.assert_allclose(be.frame_positions(["ee"])[0], analytic.position(q, "ee"))
    limited = KinematicBackend(1, lambda q, f: q, dt=0.1, q0=np.zeros(1), q_high=np.array([0.05]))
    limited.step(np.array([1.0]))
    assert limited.state()[0][0] == pytest.approx(0.05)
    with pytest.raises(ValueError):
        be.step(np.array([np.nan, 0, 0]))
