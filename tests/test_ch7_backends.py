"""The upper body on PyBullet's simulator and robot backends (issue 28 §2)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from redlearn.experiments.ch7.plants import KinematicPlant, PyBulletPlant
from redlearn.experiments.ch7.reach import ReachSettings, exact_models, goal_pairs, reach
from redlearn.robots.icub_body import CHAINS, ICubBody
from redlearn.sim.icub_body_backend import joint_gains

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
    body = ICubBody(17)
    arm = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
    out = joint_gains(body, {"k": {"torso": [10.0, 11.0, 12.0], "arm": arm, "neck": [0.0] * 3},
                             "s": 0.5})
    assert out["s"] == 0.5
    for j, name in enumerate(body.joints):
        chain = next(c for c, js in CHAINS.items() if name in js)
        expected = [10.0, 11.0, 12.0] if chain == "torso" else arm
        assert out["k"][j] == expected[CHAINS[chain].index(name)]
    with pytest.raises(ValueError, match="one value per joint of the torso"):
        joint_gains(body, {"k": {"torso": [1.0], "arm": arm, "neck": [0.0] * 3}})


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
    assert np.median(errors) < 0.005


def test_the_kinematic_plant_is_the_clipped_integrator(body10) -> None:
    q0 = 0.5 * (body10.lower + body10.upper)
    plant = KinematicPlant(body10, q0, 0.01)
    qd = np.linspace(-300.0, 300.0, body10.n)
    plant.step(qd)
    np.testing.assert_array_equal(plant.true(),
                                  np.clip(q0 + 0.01 * qd, body10.lower, body10.upper))
