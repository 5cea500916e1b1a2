"""The upper body on PyBullet's simulator and robot backends (issue 28 §2)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pybullet as pb
import pytest
import yaml
from numba import njit

from redlearn.experiments.ch7.board import run_numpad
from redlearn.experiments.ch7.plants import KinematicPlant, PyBulletPlant
from redlearn.experiments.ch7.reach import ReachSettings, exact_models, goal_pairs, reach
from redlearn.robots.icub_body import CHAINS, ICubBody
from redlearn.sim.icub_body_backend import ICubBodyPyBullet, joint_gains
from redlearn.sim.icub_controllers import velocity_pid

SIMULATOR = {
    "sim_dt": 0.001,
    "solver_iterations": 10,
    "position_gain": {"torso": [1.0] * 3, "arm": [1.0] * 7, "neck": [1.0] * 3},
    "velocity_gain": {"torso": [1.0] * 3, "arm": [1.0] * 7, "neck": [1.0] * 3},
    "torque_limit": {"torso": [100.0] * 3, "arm": [20.0] * 7, "neck": [10.0] * 3},
}
ROBOT = {
    "sim_dt": 0.001,
    "solver_iterations": 10,
    "k_pos": {"torso": [20.0] * 3, "arm": [20.0] * 7, "neck": [20.0] * 3},
    "integral_limit": 0.3,
    "torque_limit": {"torso": [40.0, 30.0, 15.0], "arm": [5.0, 5.0, 2.5, 1.5, 0.5, 0.5, 0.5],
                     "neck": [3.0, 3.0, 1.0]},
    "latency": 0.005,
    "encoder_resolution_deg": 0.088,
    "velocity_window": 10,
    "joint_damping": 0.0,
}


@pytest.fixture(scope="module")
def body10() -> ICubBody:
    return ICubBody(10)


def test_joint_gains_give_each_joint_its_chains_value() -> None:
    body = ICubBody(20)
    values = {"torso": [10.0, 11.0, 12.0], "arm": [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0],
              "neck": [20.0, 21.0, 22.0]}
    out = joint_gains(body, {"k": values, "s": 0.5})
    assert out["s"] == 0.5
    for j, name in enumerate(body.joints):
        chain = next(c for c, js in CHAINS.items() if name in js)
        group = {"left_arm": "arm", "right_arm": "arm"}.get(chain, chain)
        assert out["k"][j] == values[group][CHAINS[chain].index(name)], name
    with pytest.raises(ValueError, match="one value per joint of the torso"):
        joint_gains(body, {"k": {**values, "torso": [1.0]}})


def test_every_link_the_simulator_moves_has_a_rotational_inertia() -> None:
    body = ICubBody(20)
    assert {"neck_yaw", "l_wrist_pitch"} <= set(body.inertia_added)
    for i in range(1, body.model.njoints):
        Y = body.model.inertias[i]
        assert np.linalg.eigvalsh(Y.inertia).min() > 0, body.model.names[i]


def test_the_simulator_holds_the_body_under_gravity_and_follows_a_command(body10) -> None:
    q0 = 0.5 * (body10.lower + body10.upper)
    with PyBulletPlant(body10, "simulator", SIMULATOR, 0.01, q0, settle=0.5) as plant:
        assert np.abs(plant.true() - q0).max() < 3e-3  # a few mrad: the motors are stiff
        v = np.full(body10.n, 0.2)
        for _ in range(30):
            plant.step(v)
        assert np.abs(plant.true() - (q0 + 0.3 * v)).max() < 0.01


def test_the_robot_sees_quantised_encoders_and_sags_without_a_model(body10) -> None:
    q0 = 0.5 * (body10.lower + body10.upper)
    res = math.radians(ROBOT["encoder_resolution_deg"])
    with PyBulletPlant(body10, "robot", ROBOT, 0.01, q0, settle=1.0) as plant:
        seen = plant.measured()
        np.testing.assert_allclose(seen / res, np.round(seen / res), atol=1e-9)
        sag = np.abs(plant.true() - q0).max()
        assert 1e-4 < sag < 0.05  # held by the integral of the velocity error, not exactly


def test_the_robots_motors_count_their_torque_limit(body10) -> None:
    q0 = 0.5 * (body10.lower + body10.upper)
    weak = {**ROBOT, "torque_limit": {"torso": [0.5] * 3, "arm": [0.01] * 7,
                                      "neck": [0.1] * 3}}
    with PyBulletPlant(body10, "robot", weak, 0.01, q0) as plant:
        for _ in range(20):
            plant.step(np.zeros(body10.n))
        assert plant.saturated_fraction > 0.5  # too weak to hold the arm: always at the limit
        assert np.abs(plant.true() - q0).max() > 0.05


@pytest.mark.parametrize("backend", ["simulator", "robot"])
def test_the_exact_models_reach_their_goals_on_both_backends(body10, backend) -> None:
    goals, _ = goal_pairs(body10, np.random.default_rng(1000), 3)
    q0 = 0.5 * (body10.lower + body10.upper)
    params = SIMULATOR if backend == "simulator" else ROBOT
    errors = []
    for g in goals:
        with PyBulletPlant(body10, backend, params, 0.01, q0, settle=0.5) as plant:
            errors += list(reach(body10, exact_models(body10), g, q0, ReachSettings(),
                                 plant=plant).values())
    assert np.median(errors) < 1e-3  # the must-hold rows' 1 mm


def test_pybullet_moves_the_joints_pinocchio_names(body10) -> None:
    """The backend's joint i is the body's joint i: a configuration set through the backend
    puts the fingertip where Pinocchio puts it at that configuration."""
    q = body10.random_configurations(np.random.default_rng(3), 1)[0]
    with ICubBodyPyBullet(body10, "simulator", SIMULATOR, 0.01, q) as sim:
        joint, offset = body10.link_offset("left_hand")
        link = next(j for j in range(pb.getNumJoints(sim.body, physicsClientId=sim.cid))
                    if pb.getJointInfo(sim.body, j, physicsClientId=sim.cid)[12].decode()
                    == f"link_{joint}")
        s = pb.getLinkState(sim.body, link, computeForwardKinematics=1,
                            physicsClientId=sim.cid)
        rot = np.array(pb.getMatrixFromQuaternion(s[5])).reshape(3, 3)
        np.testing.assert_allclose(np.array(s[4]) + rot @ offset,
                                   body10.position(q, "left_hand"), atol=1e-5)
        np.testing.assert_array_equal(sim.true_state()[0], q)


def test_the_body_gravity_torques_are_its_inverse_dynamics_at_rest(body10) -> None:
    q = body10.random_configurations(np.random.default_rng(4), 1)[0]
    zero = np.zeros(body10.n)
    np.testing.assert_allclose(body10.gravity_torques(q),
                               body10.inverse_dynamics(q, zero, zero), atol=1e-12)


def test_the_kinematic_plant_keeps_the_loops_bits(body10) -> None:
    """The reach and the board's loop on :class:`KinematicPlant` give what the inline
    integration gave before the plants (4d49c07), bit for bit."""
    goals, _ = goal_pairs(body10, np.random.default_rng(1000), 2)
    q0 = 0.5 * (body10.lower + body10.upper)
    final = [reach(body10, exact_models(body10), g, q0, ReachSettings(duration=0.5))["left_hand"]
             for g in goals]
    assert final == [0.018061521891233293, 0.016206273409482323]
    body = ICubBody(17)
    ch5 = yaml.safe_load((Path(__file__).resolve().parents[1]
                          / "workflow/config/full.yaml").read_text())["ch5"]
    ts, scores = run_numpad(body, exact_models(body), {k: ch5[k] for k in ("board", "numpad")})
    assert ts.iloc[150].tolist() == [
        1.5, -0.27955055040001064, -0.1694886630677131, 0.030416265832609913, -0.28, -0.15,
        0.05, -0.030050326960533662, 0.09456607972362258, -0.17730674484086678,
        -0.029969648144994268, 0.09425923714308303, -0.17729759684202034]
    assert scores["right_hand_drift_max"] == 0.007704800490704451
    plant = KinematicPlant(body10, q0, 0.01)
    qd = np.linspace(-300.0, 300.0, body10.n)
    plant.step(qd)
    np.testing.assert_array_equal(plant.true(),
                                  np.clip(q0 + 0.01 * qd, body10.lower, body10.upper))


@njit(cache=False)
def _velocity_pid_4d49c07(q_true, cmd, queue, head, enc, enc_head, q_ref, kv, ki, e_max, tau_max,
                 resolution, sim_dt, q_seen, qd_seen, tau) -> int:
    # chapter 5's velocity PID as it was before the upper body's backends (4d49c07)
    n = q_true.shape[0]
    w = enc.shape[0]
    k = enc_head[0]
    for i in range(n):
        enc[k, i] = np.round(q_true[i] / resolution) * resolution
    oldest = (k + 1) % w
    enc_head[0] = oldest
    span = sim_dt * (w - 1)
    L = queue.shape[0]
    h = head[0]
    sat = 0
    for i in range(n):
        q_seen[i] = enc[k, i]
        qd_seen[i] = (enc[k, i] - enc[oldest, i]) / span
        if L > 0:
            cmd_d = queue[h, i]
            queue[h, i] = cmd[i]
        else:
            cmd_d = cmd[i]
        e = q_ref[i] + cmd_d * sim_dt - q_seen[i]
        if e > e_max:
            e = e_max
        elif e < -e_max:
            e = -e_max
        q_ref[i] = q_seen[i] + e
        t = kv[i] * (cmd_d - qd_seen[i]) + ki[i] * e
        if t > tau_max[i]:
            t = tau_max[i]
            sat = 1
        elif t < -tau_max[i]:
            t = -tau_max[i]
            sat = 1
        tau[i] = t
    if L > 0:
        head[0] = (h + 1) % L
    return sat


def test_chapter_5s_velocity_pid_keeps_its_bits() -> None:
    """The robot's velocity PID, split into the encoders and the delayed reference shared with
    the upper body's servo, computes what it computed before, bit for bit, over substeps with
    latency, quantisation, anti-windup and saturation."""
    rng = np.random.default_rng(5)
    n, lat, window = 4, 5, 10
    res = np.radians(0.088)
    kv, ki = np.array([0.5, 0.5, 0.15, 0.15]), np.array([20.0, 20.0, 8.0, 5.0])
    tau_max = np.array([5.0, 5.0, 2.5, 1.5])
    states = []
    for _ in range(2):
        q0 = rng.uniform(-1, 1, n)
        states.append([np.zeros((lat, n)), np.zeros(1, dtype=np.int64),
                       np.tile(np.round(q0 / res) * res, (window + 1, 1)),
                       np.zeros(1, dtype=np.int64), q0.copy(), np.zeros(n), np.zeros(n),
                       np.zeros(n)])
    states[1] = [a.copy() for a in states[0]]
    sats = [0, 0]
    for _ in range(200):
        q, cmd = rng.uniform(-1, 1, n), rng.normal(0.0, 3.0, n)
        for k, fn in enumerate((velocity_pid, _velocity_pid_4d49c07)):
            queue, head, enc, enc_head, q_ref, q_seen, qd_seen, tau = states[k]
            sats[k] += fn(q, cmd, queue, head, enc, enc_head, q_ref, kv, ki, 0.3, tau_max, res,
                          0.001, q_seen, qd_seen, tau)
        for a, b in zip(states[0], states[1], strict=True):
            np.testing.assert_array_equal(a, b)
    assert sats[0] == sats[1] > 0
