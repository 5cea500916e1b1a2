"""The ARBORIS-style backend (thesis Eq. 4.1, arboris-python doc/simulation.rst): its velocity
update, its agreement with PyBullet (exact where the two schemes coincide, O(dt) where ARBORIS
treats N q̇ implicitly), its controller impedances and its inputs."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from redlearn.control import (
    AnalyticDynamics,
    AnalyticTaskModel,
    ControlLoop,
    FixedGoal,
    Task,
    TaskController,
)
from redlearn.robots.analytic import AnalyticArm
from redlearn.robots.planar_arm import PlanarArm
from redlearn.sim.arboris_backend import ArborisArm, arboris_velocity
from redlearn.sim.perturbation import JointTorquePerturbation
from redlearn.sim.pybullet_backend import PyBulletArm

ARM = PlanarArm((0.5, 0.4, 0.2), (1.0, 0.8, 0.2), 9.81)
DT = 0.01
HANGING = np.array([np.pi - 0.4, 0.3, -0.3])  # a swing of 0.6 J about the hanging posture


@pytest.fixture(scope="module")
def analytic() -> AnalyticArm:
    return AnalyticArm(ARM)


def _dynamics(analytic: AnalyticArm, q, qd):
    """M(q), N(q, q̇) (Pinocchio's Coriolis matrix) and g(q), from a data of their own."""
    m = analytic.model
    d = m.createData()
    return (pin.crba(m, d, q).copy(), pin.computeCoriolisMatrix(m, d, q, qd).copy(),
            pin.computeGeneralizedGravity(m, d, q).copy())


def _variant_step(analytic, kind, q, qd, tau, dt):
    """One step of a deliberately altered ARBORIS scheme, from :func:`arboris_velocity`:
    ``no_n`` leaves N out, ``gravity_sign`` flips gravity, ``explicit_n`` moves N q̇(t) to the
    right-hand side (PyBullet's explicit Coriolis term)."""
    M, N, g = _dynamics(analytic, q, qd)
    zero = np.zeros_like(M)
    if kind == "no_n":
        v = arboris_velocity(M, zero, None, None, qd, tau - g, dt)
    elif kind == "gravity_sign":
        v = arboris_velocity(M, N, None, None, qd, tau + g, dt)
    elif kind == "explicit_n":
        v = arboris_velocity(M, zero, None, None, qd, tau - g - N @ qd, dt)
    else:
        raise ValueError(kind)
    return q + dt * v, v


def _run(analytic, kind, q0, controller, duration, dt=DT):
    """(steps+1, n) joint positions of ``duration`` s under τ = controller(q, q̇) in the
    backend ``kind`` ("arboris", "pybullet") or an altered scheme (:func:`_variant_step`),
    with the total energy at each step."""
    n_steps = int(round(duration / dt))
    q0 = np.asarray(q0, dtype=float)
    Q = np.empty((n_steps + 1, len(q0)))
    E = np.empty(n_steps + 1)
    m, d = analytic.model, analytic.model.createData()

    def energy(q, qd):
        return pin.computeKineticEnergy(m, d, q, qd) + pin.computePotentialEnergy(m, d, q)

    if kind in ("arboris", "pybullet"):
        backend = ArborisArm if kind == "arboris" else PyBulletArm
        with backend(ARM, dt, q0=q0) as sim:
            for k in range(n_steps + 1):
                q, qd = sim.state()
                Q[k], E[k] = q, energy(q, qd)
                if k < n_steps:
                    sim.step(controller(q, qd))
    else:
        q, qd = q0.copy(), np.zeros_like(q0)
        for k in range(n_steps + 1):
            Q[k], E[k] = q, energy(q, qd)
            if k < n_steps:
                q, qd = _variant_step(analytic, kind, q, qd, controller(q, qd), dt)
    return Q, E


# ---------------------------------------------------------------------------- the velocity update
def test_velocity_update_solves_arborises_equation() -> None:
    """(M/dt + N + B − Z) q̇(t+dt) = (M/dt) q̇(t) + Γ_0 to round-off, for random SPD M and any
    N, B, Z; None is a zero matrix; only M's upper triangle is read."""
    rng = np.random.default_rng(0)
    for n in (1, 2, 3, 5, 7):
        for _ in range(20):
            R = rng.normal(size=(n, n))
            M = R @ R.T + 0.1 * np.eye(n)
            N, B, Z = (rng.normal(size=(n, n)) for _ in range(3))
            qd, gforce = rng.normal(size=n), rng.normal(size=n) * 10
            dt = rng.uniform(1e-3, 0.05)
            v = arboris_velocity(M, N, B, Z, qd, gforce, dt)
            A = M / dt + N + B - Z
            rhs = M @ qd / dt + gforce
            scale = np.abs(A).max() * np.abs(v).max() + np.abs(rhs).max()
            assert np.abs(A @ v - rhs).max() <= 1e-13 * scale
            np.testing.assert_allclose(v, np.linalg.solve(A, rhs), rtol=1e-9, atol=1e-12)
            garbage = np.triu(M) + np.tril(rng.normal(size=(n, n)), -1)
            assert np.array_equal(arboris_velocity(garbage, N, B, Z, qd, gforce, dt), v)
        zero = np.zeros((n, n))
        assert np.array_equal(arboris_velocity(M, N, None, None, qd, gforce, dt),
                              arboris_velocity(M, N, zero, zero, qd, gforce, dt))
    with pytest.raises(np.linalg.LinAlgError):  # Z cancelling the whole impedance
        arboris_velocity(M, N, B, M / dt + N + B, qd, gforce, dt)
    with pytest.raises(ValueError):
        arboris_velocity(M, N, B, Z[:2], qd, gforce, dt)
    with pytest.raises(ValueError):
        arboris_velocity(M, N, B, Z, qd, np.full(n, np.nan), dt)


def test_coriolis_matrix_gives_the_coriolis_torques(analytic) -> None:
    """Pinocchio's N(q, q̇): N q̇ = rnea(q, q̇, 0) − g(q), linear in q̇, and Ṁ − 2N
    skew-symmetric (Ṁ by central differences along q̇)."""
    rng = np.random.default_rng(1)
    m, d = analytic.model, analytic.model.createData()
    for _ in range(50):
        q, qd = rng.uniform(-3, 3, 3), rng.uniform(-5, 5, 3)
        M, N, g = _dynamics(analytic, q, qd)
        c = pin.rnea(m, d, q, qd, np.zeros(3)) - g
        assert np.abs(c).max() > 1e-3  # not trivially zero
        np.testing.assert_allclose(N @ qd, c, atol=1e-10, rtol=0)
        np.testing.assert_allclose(_dynamics(analytic, q, 2 * qd)[1], 2 * N, atol=1e-10)
        h = 1e-6
        Mdot = (pin.crba(m, d, q + h * qd) - pin.crba(m, d, q - h * qd)) / (2 * h)
        S = Mdot - 2 * N
        np.testing.assert_allclose(S, -S.T, atol=1e-6)


def _skew(w: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def test_coriolis_matrix_is_arborises_nonlinear_effects_matrix(analytic) -> None:
    """ARBORIS's own N (arboris-python ``World.update_dynamic``): N = Σ_b J_bᵀ (M_b J̇_b + N_b
    J_b) over the bodies, with body twists ordered (ω, v), J_b the body Jacobian, M_b the
    body's 6×6 inertia at its frame, N_b = [[ω×, (r×ω)×], [0, ω×]] M_b (r the centre of mass,
    (r×ω)× = r×ω× − ω×r×). On this arm it is Pinocchio's Coriolis matrix to round-off, so the
    implicit N q̇(t+dt) is ARBORIS's, not only a matrix with the same N q̇."""
    rng = np.random.default_rng(11)
    m, d = analytic.model, analytic.model.createData()
    swap = np.zeros((6, 6))  # Pinocchio's (v, ω) <-> ARBORIS's (ω, v)
    swap[:3, 3:] = swap[3:, :3] = np.eye(3)
    for _ in range(20):
        q, qd = rng.uniform(-3, 3, 3), rng.uniform(-5, 5, 3)
        pin.computeJointJacobians(m, d, q)
        pin.computeJointJacobiansTimeVariation(m, d, q, qd)
        N = np.zeros((3, 3))
        for j in range(1, m.njoints):
            J = swap @ pin.getJointJacobian(m, d, j, pin.LOCAL)
            dJ = swap @ pin.getJointJacobianTimeVariation(m, d, j, pin.LOCAL)
            Mb = swap @ m.inertias[j].matrix() @ swap
            wx, rx = _skew((J @ qd)[:3]), Mb[:3, 3:] / Mb[3, 3]
            X = np.zeros((6, 6))
            X[:3, :3] = X[3:, 3:] = wx
            X[:3, 3:] = rx @ wx - wx @ rx
            N += J.T @ (Mb @ dJ + X @ Mb @ J)
        _, C, _ = _dynamics(analytic, q, qd)
        assert np.abs(C).max() > 1e-2
        np.testing.assert_allclose(N, C, atol=1e-13, rtol=0)


# ---------------------------------------------------------------------------- against PyBullet
def test_first_step_from_rest_matches_pybullet(analytic) -> None:
    """From rest N = 0, so the first step is q̇(dt) = dt M⁻¹(τ − g): gravity alone with τ = 0,
    and the same numbers as PyBullet's first step."""
    rng = np.random.default_rng(2)
    with ArborisArm(ARM) as arb, PyBulletArm(ARM) as pb:
        for i in range(10):
            q0 = rng.uniform(-3, 3, 3)
            tau = np.zeros(3) if i < 5 else rng.uniform(-5, 5, 3)
            M, _, g = _dynamics(analytic, q0, np.zeros(3))
            expected = DT * np.linalg.solve(M, tau - g)
            for sim in (arb, pb):
                sim.reset(q0)
                sim.step(tau)
            (qa, va), (qb, vb) = arb.state(), pb.state()
            np.testing.assert_allclose(va, expected, atol=1e-12, rtol=1e-12)
            np.testing.assert_allclose(qa, q0 + DT * expected, atol=1e-14, rtol=0)
            np.testing.assert_allclose(vb, va, atol=1e-10, rtol=0)
            np.testing.assert_allclose(qb, qa, atol=1e-12, rtol=0)
            assert arb.t == pytest.approx(DT)


def test_pybullet_is_arboris_with_an_explicit_coriolis_term(analytic) -> None:
    """PyBullet's step equals ARBORIS's with N q̇(t) moved to the right-hand side: over 1 s of
    a free swing the two stay within 1e-11 rad, so the whole ARBORIS-PyBullet difference below
    is the implicit N."""
    zero = lambda q, qd: np.zeros(3)  # noqa: E731
    Qp, _ = _run(analytic, "pybullet", HANGING, zero, 1.0)
    Qe, _ = _run(analytic, "explicit_n", HANGING, zero, 1.0)
    assert np.abs(Qe - Qp).max() < 1e-11


def test_computed_torque_pd_agrees_with_pybullet_at_order_dt(analytic) -> None:
    """τ = RNEA(q, q̇, q̈*), q̈* = K_p (q_goal − q) − K_d q̇ for 3 s in both backends. PyBullet
    realises q̈* exactly; ARBORIS's implicit N q̇ gives (M + dt N)(q̇⁺ − q̇) = dt M q̈*, an
    O(dt²) change a step. Measured largest difference of q: 4.1e-3 rad at dt = 0.01 s and
    2.1e-3 at dt = 0.005 s (O(dt)); with N left out it is 0.29 rad, with gravity's sign
    flipped 0.90 rad. Both reach the goal (1.1e-5 rad left at 3 s)."""
    q0, goal = np.array([0.3, -0.2, 0.5]), np.array([1.2, -0.8, 1.0])
    kp, kd = 25.0, 10.0

    def pd(q, qd):
        return analytic.inverse_dynamics(q, qd, kp * (goal - q) - kd * qd)

    diff = {}
    for dt in (DT / 2, DT):
        Qp, _ = _run(analytic, "pybullet", q0, pd, 3.0, dt)
        Qa, _ = _run(analytic, "arboris", q0, pd, 3.0, dt)
        diff[dt] = np.abs(Qa - Qp).max()
        assert np.abs(Qa[-1] - goal).max() < 1e-4
        assert np.abs(Qp[-1] - goal).max() < 1e-4
    assert 1e-3 < diff[DT] < 1e-2
    assert 1.6 < diff[DT] / diff[DT / 2] < 2.5  # first order in dt
    for kind in ("no_n", "gravity_sign"):
        Qv, _ = _run(analytic, kind, q0, pd, 3.0)
        assert np.abs(Qv - Qp).max() > 10 * 1e-2, kind


def test_free_swing_agrees_with_pybullet_at_order_dt(analytic) -> None:
    """1 s of free swing (τ = 0) from 0.4 rad off the hanging posture. Measured: the backends
    differ by at most 0.053 rad at dt = 0.01 s (0.024 at dt = 0.005 s: O(dt)); N left out
    gives 2.6 rad, gravity flipped 10 rad. Neither scheme conserves energy: the swing has 0.61
    J; PyBullet's drifts by up to 0.024 J, ARBORIS's by 0.013 J (both halve with dt)."""
    zero = lambda q, qd: np.zeros(3)  # noqa: E731
    diff, drift = {}, {}
    for dt in (DT / 2, DT):
        Qp, Ep = _run(analytic, "pybullet", HANGING, zero, 1.0, dt)
        Qa, Ea = _run(analytic, "arboris", HANGING, zero, 1.0, dt)
        diff[dt] = np.abs(Qa - Qp).max()
        drift[dt] = (np.abs(Ep - Ep[0]).max(), np.abs(Ea - Ea[0]).max())
    assert 0.02 < diff[DT] < 0.1
    assert 1.6 < diff[DT] / diff[DT / 2] < 2.8
    swing = Ep[0] - (-ARM.gravity * (1.0 * 0.25 + 0.8 * 0.7 + 0.2 * 1.0))  # above hanging
    assert swing == pytest.approx(0.608, abs=1e-3)
    assert drift[DT][0] < 0.05 and drift[DT][1] < 0.03
    assert drift[DT][1] < drift[DT][0]
    for k in range(2):
        assert 1.6 < drift[DT][k] / drift[DT / 2][k] < 2.5
    for kind in ("no_n", "gravity_sign"):
        Qv, _ = _run(analytic, kind, HANGING, zero, 1.0)
        assert np.abs(Qv - Qp).max() > 10 * 0.1, kind


# ---------------------------------------------------------------------------- impedances
def test_impedance_acts_as_the_torque_at_the_next_velocity(analytic) -> None:
    """step(Γ_0, Z) gives the closed form (M/dt + N − Z)⁻¹((M/dt) q̇ + Γ_0 − g), and the same
    step as the plain torque Γ_0 + Z q̇(t+dt) (known after the fact)."""
    rng = np.random.default_rng(3)
    with ArborisArm(ARM) as sim:
        for _ in range(20):
            q, qd = rng.uniform(-3, 3, 3), rng.uniform(-3, 3, 3)
            tau = rng.uniform(-5, 5, 3)
            R = rng.normal(size=(3, 3))
            Z = -(R @ R.T) * rng.uniform(0.1, 10) + 0.1 * rng.normal(size=(3, 3))
            M, N, g = _dynamics(analytic, q, qd)
            expected = np.linalg.solve(M / DT + N - Z, M @ qd / DT + tau - g)
            sim.reset(q, qd)
            sim.step(tau, impedance=Z)
            q1, v1 = sim.state()
            np.testing.assert_allclose(v1, expected, rtol=1e-10, atol=1e-10)
            np.testing.assert_allclose(q1, q + DT * v1, atol=1e-13, rtol=0)
            sim.reset(q, qd)
            sim.step(tau + Z @ v1)
            np.testing.assert_allclose(sim.state()[1], v1, rtol=1e-9, atol=1e-9)


def test_damping_impedance_stops_a_swinging_arm(analytic) -> None:
    """Z = −K_d I (K_d = 1 N·m·s/rad): released horizontal, the arm comes to rest hanging
    (20 s: 1.5e-3 rad/s and 1.2 mm left, measured); without it the arm still swings."""
    q0 = np.array([np.pi / 2, 0.3, -0.3])
    with ArborisArm(ARM, q0=q0) as damped, ArborisArm(ARM, q0=q0) as free:
        Z = -1.0 * np.eye(3)
        for _ in range(2000):
            damped.step(np.zeros(3), impedance=Z)
            free.step(np.zeros(3))
        assert np.abs(damped.state()[1]).max() < 5e-3
        assert damped.frame_positions(["ee"])[0] == pytest.approx([0.0, -ARM.reach], abs=5e-3)
        assert np.abs(free.state()[1]).max() > 0.5


def test_pd_impedance_is_stable_where_the_explicit_pd_is_not(analytic) -> None:
    """ARBORIS's PD controller (Γ_0 = K_p (q_goal − q) + g(q), Z = −(K_p dt + K_d)) holds a
    posture with K_p = 10⁴ N·m/rad at dt = 0.01 s; the same PD as a plain torque
    (K_p (q_goal − q) − K_d q̇ + g) diverges (ω dt ≫ 2 on the light last link)."""
    goal = np.array([0.8, -0.6, 0.4])
    kp, kd = 1.0e4, 10.0
    with ArborisArm(ARM, q0=np.zeros(3)) as imp, ArborisArm(ARM, q0=np.zeros(3)) as expl:
        m, d = analytic.model, analytic.model.createData()
        Z = -(kp * DT + kd) * np.eye(3)
        for _ in range(200):
            q, _ = imp.state()
            imp.step(kp * (goal - q) + pin.computeGeneralizedGravity(m, d, q), impedance=Z)
        assert np.abs(imp.state()[0] - goal).max() < 1e-6
        for _ in range(10):
            q, qd = expl.state()
            expl.step(kp * (goal - q) - kd * qd + pin.computeGeneralizedGravity(m, d, q))
        assert np.abs(expl.state()[0] - goal).max() > 10.0


def test_deadbeat_velocity_law_with_a_scaled_inertia(analytic) -> None:
    """q̈* = (q̇* − q̇)/dt through an inverse dynamics with Â = s M, b̂ = rnea(q, q̇, 0), s = 3.
    Explicit (τ = Â(q̇* − q̇)/dt + b̂): e = q̇* − q̇ is multiplied by (I − s (M + dt N)⁻¹ M) a
    step, ≈ 1 − s = −2 (PyBullet: −2 exactly), so it diverges. Impedance (Γ_0 = Â q̇*/dt + b̂,
    Z = −Â/dt): by ((1 + s) M + dt N)⁻¹ (M + dt N) ≈ 1/(1 + s), so it converges."""
    s = 3.0
    q0 = np.array([0.6, -0.4, 0.3])
    qd_star = np.array([0.02, -0.03, 0.01])
    m, d = analytic.model, analytic.model.createData()

    def model(q, qd):
        return s * pin.crba(m, d, q), pin.rnea(m, d, q, qd, np.zeros(3))

    # explicit, on both backends
    for backend in (ArborisArm, PyBulletArm):
        with backend(ARM, q0=q0) as sim:
            errs = [qd_star.copy()]
            for _ in range(8):
                q, qd = sim.state()
                A_hat, b_hat = model(q, qd)
                M, N, _ = _dynamics(analytic, q, qd)
                sim.step(A_hat @ (qd_star - qd) / DT + b_hat)
                e = qd_star - sim.state()[1]
                if backend is ArborisArm:  # the exact rate, N implicit
                    rate = np.eye(3) - s * np.linalg.solve(M + DT * N, M)
                    np.testing.assert_allclose(e, rate @ errs[-1], atol=1e-12, rtol=1e-10)
                errs.append(e)
            ratios = [errs[k + 1] / errs[k] for k in range(3)]  # while |q̇| < 0.25 rad/s
            tol = 0.01 if backend is ArborisArm else 1e-6
            np.testing.assert_allclose(ratios, 1 - s, atol=tol * abs(1 - s))
            assert np.abs(errs[-1]).max() > 100 * np.abs(errs[0]).max()
    # impedance form, ARBORIS only
    with ArborisArm(ARM, q0=q0) as sim:
        errs = [qd_star.copy()]
        for _ in range(30):
            q, qd = sim.state()
            A_hat, b_hat = model(q, qd)
            M, N, _ = _dynamics(analytic, q, qd)
            sim.step(A_hat @ qd_star / DT + b_hat, impedance=-A_hat / DT)
            e = qd_star - sim.state()[1]
            rate = np.linalg.solve((1 + s) * M + DT * N, M + DT * N)
            np.testing.assert_allclose(e, rate @ errs[-1], atol=1e-14, rtol=1e-9)
            errs.append(e)
        ratios = [errs[k + 1] / errs[k] for k in range(4)]
        np.testing.assert_allclose(ratios, 1 / (1 + s), atol=0.02 / (1 + s))
        assert np.abs(errs[-1]).max() < 1e-15 + 1e-12 * np.abs(errs[0]).max()


# ---------------------------------------------------------------------------- interface
def test_frames_state_and_lifetime(analytic) -> None:
    """Frame positions and velocities are Pinocchio's x-y and J q̇; ``state`` gives fresh
    arrays; ``point_world`` is the analytic point; reset zeroes t."""
    rng = np.random.default_rng(5)
    frames = list(ARM.frame_names)
    with ArborisArm(ARM, q0=np.array([0.1, 0.2, 0.3])) as sim:
        for _ in range(5):
            sim.step(rng.uniform(-2, 2, 3))
            q, qd = sim.state()
            pos, vel = sim.frame_positions_velocities(frames)
            np.testing.assert_allclose(sim.frame_positions(frames), pos, atol=0)
            np.testing.assert_allclose(sim.frame_velocities(frames), vel, atol=0)
            for i, f in enumerate(frames):
                np.testing.assert_allclose(pos[i], analytic.position(q, f), atol=1e-14)
                np.testing.assert_allclose(vel[i], analytic.jacobian(q, f) @ qd, atol=1e-12)
            p = np.array([0.0, 0.1, 0.0])
            np.testing.assert_allclose(sim.point_world(1, p), analytic.point_position(q, 1, p))
        q, qd = sim.state()
        q[:] = 99.0
        qd[:] = 99.0
        assert not np.any(sim.state()[0] == 99.0) and not np.any(sim.state()[1] == 99.0)
        assert sim.t == pytest.approx(5 * DT)
        sim.reset(np.array([0.5, 0.0, 0.0]), np.array([1.0, 0.0, 0.0]))
        assert sim.t == 0.0
        assert np.array_equal(sim.state()[1], [1.0, 0.0, 0.0])
        np.testing.assert_allclose(sim.frame_positions(["elbow"])[0],
                                   analytic.position(np.array([0.5, 0.0, 0.0]), "elbow"))
        with pytest.raises(KeyError):
            sim.frame_positions(["nowhere"])
    sim.close()  # closing again is harmless


def test_bad_inputs_raise_and_leave_the_state(analytic) -> None:
    with pytest.raises(ValueError):
        ArborisArm(ARM, dt=0.0)
    with pytest.raises(ValueError):
        ArborisArm(ARM, q0=np.zeros(2))
    with ArborisArm(ARM, q0=np.array([0.3, 0.2, 0.1]), qd0=np.array([0.1, 0.0, -0.1])) as sim:
        before = sim.state()
        bad = [
            dict(tau=np.zeros(2)),
            dict(tau=np.array([0.0, np.nan, 0.0])),
            dict(tau=np.array([0.0, np.inf, 0.0])),
            dict(tau=np.zeros(3), impedance=np.eye(2)),
            dict(tau=np.zeros(3), impedance=np.diag([-1.0, np.nan, -1.0])),
            dict(tau=np.zeros(3), impedance=np.diag([-1.0, -np.inf, -1.0])),
            dict(tau=np.zeros(3), force=np.array([0.0, np.nan])),
            dict(tau=np.zeros(3), force=np.zeros(4)),
            dict(tau=np.zeros(3), force=np.zeros(2), force_point=np.zeros(2)),
        ]
        for kwargs in bad:
            with pytest.raises(ValueError):
                sim.step(**kwargs)
        for q, qd in ((np.zeros(2), None), (np.array([0.0, np.nan, 0.0]), None),
                      (np.zeros(3), np.zeros(4))):
            with pytest.raises(ValueError):
                sim.reset(q, qd)
        q, qd = sim.state()
        M, N, _ = _dynamics(analytic, q, qd)
        with pytest.raises(np.linalg.LinAlgError):
            sim.step(np.zeros(3), impedance=M / DT + N)
        for a, b in zip(before, sim.state(), strict=True):
            assert np.array_equal(a, b)
        assert sim.t == 0.0


def test_world_force_and_joint_torque_perturbation(analytic) -> None:
    """A 30 N force at the end-effector acts as J_pᵀ f (Eq. 1.41), like PyBullet's external
    force on its first step; :class:`JointTorquePerturbation` around the backend gives the
    same motion as ``step(..., force=...)`` and a different one from no force."""
    rng = np.random.default_rng(6)
    force = np.array([0.0, -30.0])
    q0 = np.array([0.4, -0.3, 0.6])
    with ArborisArm(ARM) as arb, PyBulletArm(ARM) as pb:
        for link in range(3):
            q = rng.uniform(-3, 3, 3)
            point = np.array([0.0, rng.uniform(0, ARM.lengths[link]), 0.0])
            for sim in (arb, pb):
                sim.reset(q)
                sim.step(np.zeros(3), force=force, force_link=link, force_point=point)
            np.testing.assert_allclose(arb.state()[1], pb.state()[1], atol=1e-9, rtol=0)
    with ArborisArm(ARM) as a, ArborisArm(ARM) as b:  # one step: the same torques
        wrapped = JointTorquePerturbation(b, analytic, force)
        for _ in range(10):
            q, qd, tau = rng.uniform(-3, 3, 3), rng.uniform(-3, 3, 3), rng.uniform(-3, 3, 3)
            a.reset(q, qd)
            b.reset(q, qd)
            a.step(tau, force=force)
            wrapped.step(tau)
            np.testing.assert_allclose(b.state()[1], a.state()[1], atol=1e-12, rtol=1e-12)
    taus = rng.uniform(-3, 3, (100, 3))
    with ArborisArm(ARM, q0=q0) as a, ArborisArm(ARM, q0=q0) as b, \
            ArborisArm(ARM, q0=q0) as c:
        wrapped = JointTorquePerturbation(b, analytic, force)
        for tau in taus:
            a.step(tau, force=force)
            wrapped.step(tau)
            c.step(tau)
        # 1 s: round-off (two ways to the same Jacobian) grows to ~1e-8
        np.testing.assert_allclose(wrapped.state()[0], a.state()[0], atol=1e-6, rtol=0)
        np.testing.assert_allclose(wrapped.frame_positions(["ee"]), a.frame_positions(["ee"]),
                                   atol=1e-6)
        assert np.abs(c.state()[0] - a.state()[0]).max() > 0.1


def test_control_loop_runs_on_the_backend(analytic) -> None:
    """Algorithm 3 with the exact ID (end-effector to a goal, 2 s) on ARBORIS and on
    PyBullet: both reach it; their end-effectors differ by at most 3.9 mm (measured, at t =
    0.06 s, when q̇* jumps to 15 rad/s; 0.87 mm at dt = 0.005 s)."""
    records = []
    for backend in (ArborisArm, PyBulletArm):
        with backend(ARM, q0=np.array([0.3, 0.4, 0.5])) as sim:
            task = Task("ee", AnalyticTaskModel(analytic, "ee"), FixedGoal([0.4, 0.6]),
                        TaskController(2, kp=5.0))
            loop = ControlLoop(sim, [task], AnalyticDynamics(analytic), record_frames=["wrist"])
            records.append(loop.run(2.0))
    for rec in records:
        assert rec.errors[0][-1] < 1e-3
    diff = np.abs(records[0].frames["ee"] - records[1].frames["ee"]).max()
    assert diff < 1e-2
