"""Chapter 5's robot: the reduced Pinocchio model of iCub's left arm against PyBullet (both
bodies), and what the two joint-level backends do mechanically."""

from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pinocchio as pin
import pybullet as pb
import pytest

from redlearn.config import validate_config
from redlearn.robots.icub import ICubArm, ICubArmSpec
from redlearn.sim.icub_backend import ICubPyBullet

THESIS_NORM_IN = (105.5, 160.8, 117.0, 111.5)  # §5.2, degrees
SCHEMA = Path(__file__).resolve().parents[1] / "workflow/schemas/config.schema.yaml"


@pytest.fixture(scope="module")
def ch5(cfg) -> dict:
    return validate_config(copy.deepcopy(cfg), SCHEMA)["ch5"]


@pytest.fixture(scope="module")
def arm(ch5) -> ICubArm:
    return ICubArm(ICubArmSpec.from_config(ch5["arm"]))


def passive(ch5: dict) -> dict:
    """The simulator backend with every gain at 0: the arm's own dynamics (no gravity
    compensation either: the test sets the torques itself)."""
    return {**ch5["backends"]["simulator"], "kp": [0.0] * 4, "kd": [0.0] * 4, "ki": [0.0] * 4}


def test_joint_ranges_are_the_thesis_norm_in(arm) -> None:
    np.testing.assert_allclose(arm.spec.ranges_deg, THESIS_NORM_IN)
    np.testing.assert_allclose(arm.model.upperPositionLimit - arm.model.lowerPositionLimit,
                               np.deg2rad(THESIS_NORM_IN))


def test_arm_lengths_are_the_2010_robot(arm) -> None:
    """Upper arm 0.153, forearm 0.138 m (§5.1's robot), at any posture."""
    q = np.deg2rad([-40.0, 60.0, 20.0, 70.0])
    shoulder, elbow, wrist, tip = arm.chain_points(q)
    assert abs(np.linalg.norm(elbow - shoulder) - 0.153) < 0.002
    assert abs(np.linalg.norm(wrist - elbow) - 0.138) < 0.002
    assert abs(np.linalg.norm(tip - wrist) - np.hypot(0.0625, 0.016)) < 1e-9


@pytest.mark.parametrize("body", ["reduced", "pruned"])
def test_pinocchio_and_pybullet_agree(arm, ch5, body) -> None:
    """Fingertip and elbow positions and Jacobians, and the inverse dynamics, over random q
    within the limits. PyBullet's link frames pass through single precision (~1e-8 m)."""
    rng = np.random.default_rng(5)
    Q = arm.random_configurations(rng, 25)
    assert np.all(Q >= arm.spec.lower) and np.all(Q <= arm.spec.upper)
    with ICubPyBullet(arm, "simulator", passive(ch5), ch5["dt"], Q[0], body=body) as sim:
        for q in Q:
            sim.reset(q)
            for point in ("fingertip", "elbow"):
                x, J = arm.position_jacobian(q, point)
                np.testing.assert_allclose(sim.point_positions([point])[0], x, atol=1e-6)
                np.testing.assert_allclose(sim.point_jacobian(point), J, atol=1e-6)
            qd, qdd = rng.normal(size=4), rng.normal(size=4)
            tau = pb.calculateInverseDynamics(sim.body, q.tolist(), qd.tolist(), qdd.tolist(),
                                              physicsClientId=sim.cid)
            np.testing.assert_allclose(tau, arm.inverse_dynamics(q, qd, qdd), atol=1e-9)


def test_reduced_body_falls_as_pinocchio_integrates(arm, ch5) -> None:
    """The 4-link body the experiments simulate (the locked links' inertias merged into each
    arm link), free under gravity, follows Pinocchio's forward dynamics (ABA) integrated with
    PyBullet's semi-implicit Euler step."""
    q0 = np.deg2rad([-40.0, 60.0, 20.0, 70.0])
    h = ch5["backends"]["simulator"]["sim_dt"]
    q, v = q0.copy(), np.zeros(4)
    with ICubPyBullet(arm, "simulator", passive(ch5), ch5["dt"], q0) as sim:
        for _ in range(100):
            pb.setJointMotorControlArray(sim.body, sim.joints, pb.TORQUE_CONTROL,
                                         forces=[0.0] * 4, physicsClientId=sim.cid)
            pb.stepSimulation(physicsClientId=sim.cid)
            sim._read()
            v = v + h * pin.aba(arm.model, arm.data, q, v, np.zeros(4))
            q = q + h * v
            np.testing.assert_allclose(sim.true_state()[0], q, atol=1e-10)
    assert np.abs(q - q0).max() > 0.05  # it falls


def test_simulator_backend_holds_the_arm_against_gravity(arm, ch5) -> None:
    q0 = np.deg2rad([-40.0, 60.0, 20.0, 70.0])
    with ICubPyBullet(arm, "simulator", ch5["backends"]["simulator"], ch5["dt"], q0) as sim:
        for _ in range(100):
            sim.step(np.zeros(4))
        assert np.abs(sim.true_state()[0] - q0).max() < 1e-9


def _velocity_tracking(arm, ch5, backend: str) -> tuple[float, np.ndarray]:
    """Relative rms error of the observed joint velocities against a 0.5 Hz sine command
    (after 0.5 s), and the final position error to the integrated command."""
    q0 = np.deg2rad([-40.0, 60.0, 20.0, 70.0])
    cmd_log, obs_log = [], []
    dt = ch5["dt"]
    with ICubPyBullet(arm, backend, ch5["backends"][backend], dt, q0) as sim:
        q_int = q0.copy()
        for k in range(300):
            cmd = 0.5 * np.sin(np.pi * k * dt) * np.array([1.0, -1.0, 1.0, 1.0])
            sim.step(cmd)
            q_int += cmd * dt
            cmd_log.append(cmd)
            obs_log.append(sim.true_state()[1])
        q_end = sim.true_state()[0]
    c, o = np.array(cmd_log)[50:], np.array(obs_log)[50:]
    return float(np.sqrt(((o - c) ** 2).mean() / (c ** 2).mean())), q_end - q_int


def test_robot_backend_does_not_deliver_the_commanded_velocity(arm, ch5) -> None:
    """§5.3.2: on the robot, observed joint velocities differ from the commanded ones; the
    stiff, gravity-compensated simulator tracks them. From the mechanics only (soft velocity
    PID, torque limits, delay, encoders)."""
    sim_err, sim_pos = _velocity_tracking(arm, ch5, "simulator")
    rob_err, rob_pos = _velocity_tracking(arm, ch5, "robot")
    assert sim_err < 0.02 and np.abs(sim_pos).max() < 1e-3
    assert rob_err > 5 * sim_err and rob_err > 0.1
    assert np.abs(rob_pos).max() > 0.01  # it sags under gravity: no compensation


def test_robot_backend_sees_through_its_encoders(arm, ch5) -> None:
    par = ch5["backends"]["robot"]
    res = np.deg2rad(par["encoder_resolution_deg"])
    q0 = np.deg2rad([-40.0, 60.0, 20.0, 70.0])
    with ICubPyBullet(arm, "robot", par, ch5["dt"], q0) as sim:
        for _ in range(20):
            sim.step(np.full(4, 0.3))
        q_seen, qd_seen = sim.state()
        q_true, _ = sim.true_state()
    np.testing.assert_allclose(q_seen / res, np.round(q_seen / res), atol=1e-6)
    assert np.abs(q_seen - q_true).max() < 0.05 and np.any(q_seen != q_true)
    window = par["velocity_window"] * par["sim_dt"]
    np.testing.assert_allclose(qd_seen * window / res, np.round(qd_seen * window / res),
                               atol=1e-6)


def test_spec_rejects_bad_values() -> None:
    with pytest.raises(ValueError, match="limits_deg"):
        ICubArmSpec(limits_deg=((0.0, 1.0),) * 3)
    with pytest.raises(ValueError, match="limits_deg"):
        ICubArmSpec(limits_deg=((0.0, 1.0), (0.0, 1.0), (0.0, 1.0), (2.0, 1.0)))
    with pytest.raises(ValueError, match="l_elbow"):
        ICubArmSpec(locked={"l_elbow": 0.3})
    with pytest.raises(ValueError, match="unknown joint"):
        ICubArm(ICubArmSpec(locked={"no_such_joint": 0.3}))


def test_locked_posture_moves_the_arm(ch5) -> None:
    """A locked torso joint at a non-zero angle moves the shoulder, in both models alike."""
    spec = ICubArmSpec.from_config({**ch5["arm"],
                                    "locked": [{"joint": "torso_yaw", "angle": 0.4}]})
    arm = ICubArm(spec)
    q = np.deg2rad([-40.0, 60.0, 20.0, 70.0])
    assert np.linalg.norm(arm.position(q) - ICubArm().position(q)) > 0.02
    with ICubPyBullet(arm, "simulator", passive(ch5), ch5["dt"], q, body="pruned") as sim:
        np.testing.assert_allclose(sim.point_positions(["fingertip"])[0], arm.position(q),
                                   atol=1e-6)


@pytest.mark.parametrize("edit, key", [
    (lambda c: c["ch5"]["arm"].update(limits_deg=[[0.0, 1.0]] * 3), "ch5.arm.limits_deg"),
    (lambda c: c["ch5"]["backends"]["robot"].update(kv=[0.5, -0.1, 0.1, 0.1]),
     "ch5.backends.robot.kv"),
    (lambda c: c["ch5"]["backends"].update(hardware={"sim_dt": 0.001}), "ch5.backends"),
    (lambda c: c["ch5"]["backends"]["robot"].update(latency=0.0015),
     "ch5.backends.robot.latency"),
    (lambda c: c["ch5"]["arm"].update(limits_deg=[[0.0, 1.0]] * 3 + [[2.0, 1.0]]),
     "ch5.arm.limits_deg.3"),
])
def test_bad_chapter5_value_names_its_key(cfg, edit, key) -> None:
    bad = copy.deepcopy(cfg)
    edit(bad)
    with pytest.raises(ValueError, match=key.replace(".", r"\.")):
        validate_config(bad, SCHEMA)
