"""Chapter 5, §5.2: the LWPR models of iCub's fingertip and elbow, and the two readings of the
unit of q."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from redlearn.experiments.ch5 import data as ch5_data
from redlearn.experiments.ch5 import init as ch5_init
from redlearn.robots.icub import ICubArm

PARAMS = {"norm_in": [105.5, 160.8, 117.0, 111.5], "init_D": 150.0, "update_D": True,
          "init_alpha": 10000.0, "w_gen": 0.2, "penalty": 1e-6, "meta": False}


@pytest.fixture(scope="module")
def arm() -> ICubArm:
    return ICubArm()


class ExactModel:
    """The analytic kinematics behind an LWPR-like ``predict_J`` taking q in ``reading``
    units: its Jacobian is per unit of that reading."""

    def __init__(self, arm: ICubArm, point: str, reading: str) -> None:
        self.arm, self.point, self.s = arm, point, ch5_init.input_scale(reading)

    def predict_J(self, Q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        out = [self.arm.position_jacobian(q / self.s, self.point) for q in Q]
        return np.array([x for x, _ in out]), np.array([J / self.s for _, J in out])


@pytest.mark.parametrize("reading", ch5_init.READINGS)
def test_exact_model_has_zero_error_in_either_unit(arm, reading) -> None:
    test = ch5_data.test_set(arm, "fingertip", 200, seed=3)
    pos, vel = ch5_init.accuracy(ExactModel(arm, "fingertip", reading), reading, test)
    assert pos < 1e-20 and vel < 1e-20


def test_a_wrong_unit_shows_in_the_velocity_error(arm) -> None:
    """The Jacobian per degree read as per radian: ν̂ off by 180/π."""
    test = ch5_data.test_set(arm, "elbow", 200, seed=3)
    _, vel = ch5_init.accuracy(ExactModel(arm, "elbow", "degrees"), "radians", test)
    assert vel > 0.5


def test_the_two_readings_of_the_unit_of_q(arm) -> None:
    """With norm_in in degrees, q in degrees spans the unit cube and init_D 150 places many
    fields; q in radians spans ~1/57 of it: one field covers everything and stays coarse."""
    rows = {}
    for reading in ch5_init.READINGS:
        curve, model = ch5_init.learn_model(arm, PARAMS, "fingertip", reading, 3000, [3000],
                                            300, seed=0)
        rows[reading] = (curve.iloc[-1], model)
    deg, rad = rows["degrees"][0], rows["radians"][0]
    assert rows["radians"][1].n_rfs == (1, 1, 1)
    assert deg.n_rfs > 100
    assert deg.vel_nmse < 0.5 * rad.vel_nmse


def test_the_bootstrap_improves_with_samples(arm) -> None:
    curve, model = ch5_init.learn_model(arm, PARAMS, "elbow", "degrees", 4000,
                                        [500, 1000, 2000], 300, seed=1)
    assert list(curve.samples) == [500, 1000, 2000, 4000]
    assert curve.vel_nmse.iloc[-1] < 0.5 * curve.vel_nmse.iloc[0]
    assert np.all(np.diff(curve.n_rfs) >= 0)
    assert float(np.mean(model.n_rfs)) == curve.n_rfs.iloc[-1]


def test_sweep_turns_off_update_D_and_finds_its_minimum(arm) -> None:
    sweep = ch5_init.init_D_sweep(arm, PARAMS, [20.0, 150.0], ["degrees"], 800, 200, seed=0)
    assert set(sweep.point) == {"fingertip", "elbow"} and len(sweep) == 4
    # with update_D off the receptive fields keep init_D: more of them for a larger init_D
    fp = sweep[sweep.point == "fingertip"].set_index("init_D")
    assert fp.n_rfs[150.0] > fp.n_rfs[20.0]
    best = ch5_init.best_init_D(sweep, "degrees")
    assert fp.vel_nmse[best] == fp.vel_nmse.min()


def test_sweep_metrics_name_the_best_and_its_distance_to_the_thesis() -> None:
    sweep = pd.DataFrame({
        "point": ["fingertip"] * 3 + ["elbow"] * 3, "reading": ["degrees"] * 6,
        "init_D": [50.0, 150.0, 400.0] * 2, "n_rfs": [10.0, 20.0, 30.0] * 2,
        "pos_nmse": [0.3, 0.1, 0.2] * 2, "vel_nmse": [0.2, 0.3, 0.4, 0.1, 0.1, 0.1]})
    m = ch5_init.sweep_metrics(sweep, 150.0)
    assert m["ch5.init_sweep.lwpr.best_init_D_degrees"]["value"] == 50.0
    assert m["ch5.init_sweep.lwpr.best_init_D_pos_degrees"]["value"] == 150.0
    assert m["ch5.init_sweep.lwpr.log_ratio_to_thesis_degrees"]["value"] == pytest.approx(
        np.log(3.0))
    assert m["ch5.init_sweep.lwpr.vel_nmse_elbow_degrees"]["value"] == 0.1


def test_model_metrics_are_named_by_variant_and_flag_a_model_getting_worse() -> None:
    curve = pd.DataFrame({"samples": [1000, 5000, 50000], "n_rfs": [500.0, 1000.0, 1030.0],
                          "pos_nmse": [0.02, 0.004, 0.02], "vel_nmse": [0.3, 0.04, 0.08]})
    m = ch5_init.model_metrics(curve, "fingertip", "lwpr_fixed_D")
    pre = "ch5.init_fingertip.lwpr_fixed_D"
    assert m[f"{pre}.vel_nmse"]["value"] == 0.08 and m[f"{pre}.samples"]["value"] == 50000
    assert m[f"{pre}.vel_nmse_final_over_best"]["value"] == pytest.approx(2.0)


# ----------------------------------------------------------------------------- §5.3, Fig 5.2
from redlearn.control import ControlLoop, FixedGoal, Task, TaskController  # noqa: E402
from redlearn.experiments.ch5 import tasks as ch5_tasks  # noqa: E402
from redlearn.experiments.ch5 import tasks_figures as ch5_tasks_fig  # noqa: E402
from redlearn.learners.kinematic_models import ScaledLWPRTaskModel  # noqa: E402
from redlearn.sim.icub_backend import ICubPyBullet  # noqa: E402

TASKS = {"goal": [0.0, -0.05, 0.03], "goal_frame": "start_fingertip", "gains": [3.0, 0.2],
         "robot_gains": [1.5, 0.1], "initial_posture_deg": [-30.0, 30.0, 0.0, 45.0],
         "settle": 1.0, "duration": 4.0, "conv_tol": 0.005}


def test_settling_time_and_transient_on_known_curves() -> None:
    t = np.arange(0.0, 10.0, 0.01)
    err = 0.1 * np.exp(-t)  # 10 % of the drop: 0.01 m, reached at t = ln 10
    assert ch5_tasks.settling_time(t, err) == pytest.approx(np.log(10.0), abs=0.011)
    bump = err + 0.008 * np.exp(-((t - 6.0) ** 2))  # within 5 mm at ~3 s, 8.25 mm at 6 s
    assert ch5_tasks_fig.transient(bump, 0.005) == pytest.approx(
        0.008 + 0.1 * np.exp(-6.0) - 0.005, abs=1e-4)
    assert ch5_tasks_fig.transient(err, 0.005) == 0.0
    assert np.isnan(ch5_tasks_fig.transient(err + 1.0, 0.005))


def test_scaled_task_model_gives_the_jacobian_per_radian(arm) -> None:
    """An exact 'learner' in degrees behind the degrees-to-radians wrapper: the analytic ξ, J."""

    class Exact:
        def predict_J(self, q_deg):
            x, J = arm.position_jacobian(np.deg2rad(q_deg), "elbow")
            return x, J * np.pi / 180.0  # per degree

    q = np.deg2rad([-20.0, 50.0, 10.0, 60.0])
    x, J = ScaledLWPRTaskModel(Exact(), "elbow", np.degrees(1.0)).predict(q)
    x0, J0 = arm.position_jacobian(q, "elbow")
    np.testing.assert_allclose(x, x0)
    np.testing.assert_allclose(J, J0, atol=1e-15)


def test_incompatible_tasks_respect_the_hierarchy(arm, cfg) -> None:
    """With the exact models on the simulator backend, the fingertip reaches its goal whether
    or not the elbow is also sent there; the elbow stays a forearm-and-hand length away."""
    from redlearn.config import validate_config

    root = __import__("pathlib").Path(__file__).resolve().parents[1]
    ch5 = validate_config(dict(cfg), root / "workflow/schemas/config.schema.yaml")["ch5"]
    models = ch5_tasks.task_models(arm, "analytic", None, "degrees")
    both = ch5_tasks.run(arm, "simulator", ch5["backends"]["simulator"], ch5["dt"], TASKS, models)
    assert both.err1.iloc[-1] < 1e-3 and both.err1.iloc[0] > 0.05
    forearm_hand = np.linalg.norm(arm.position(np.zeros(4)) - arm.position(np.zeros(4), "elbow"))
    assert both.err2.min() > 0.9 * forearm_hand
    q0 = np.deg2rad(TASKS["initial_posture_deg"])
    goal = ch5_tasks_fig.goal_position(arm, q0, TASKS)
    with ICubPyBullet(arm, "simulator", ch5["backends"]["simulator"], ch5["dt"], q0) as sim:
        alone = ControlLoop(sim, [Task("fingertip", models[0], FixedGoal(goal),
                                       TaskController(3, kp=3.0), components=(0, 1, 2))],
                            None, record_frames=("fingertip",)).run(TASKS["duration"])
    assert alone.errors[0][-1] < 1e-3
    assert abs(alone.errors[0][-1] - both.err1.iloc[-1]) < 1e-3


def test_waist_frame_goal_is_out_of_reach(arm) -> None:
    """The printed coordinates read in root_link: no configuration within the limits puts the
    fingertip within 5 cm of them (why ch5.tasks.goal_frame defaults to start_fingertip)."""
    q0 = np.deg2rad(TASKS["initial_posture_deg"])
    goal = ch5_tasks_fig.goal_position(arm, q0, {**TASKS, "goal_frame": "root_link"})
    Q = arm.random_configurations(np.random.default_rng(0), 20000)
    assert np.linalg.norm(arm.positions_batch(Q) - goal, axis=1).min() > 0.05


# ----------------------------------------------------------------------------- §5.3.1-5.3.2
from redlearn.experiments.ch5 import board as ch5_board  # noqa: E402
from redlearn.experiments.ch5 import board_figures as ch5_board_fig  # noqa: E402

BOARD = {"plane_x": -0.28, "centre_yz": [-0.15, 0.05], "size_yz": [0.3, 0.3], "spacing": 0.05,
         "friction": 0.3}
NUMPAD = {"board": BOARD, "sequence": [1, 5, 9, 3], "press_tol": [0.01, 0.001, 0.01],
          "kp": 3.0, "robot_kp": 3.0, "initial_posture_deg": [-20.0, 68.0, 54.0, 92.0],
          "settle": 0.5, "duration": 6.0}


def test_keypad_layout_as_the_robot_sees_it() -> None:
    keys = ch5_board_fig.key_positions(BOARD)
    b = {k: ch5_board_fig.to_board(v, BOARD) for k, v in keys.items()}
    assert np.allclose(b[5], [-0.15, 0.0, 0.05])  # the centre, on the board (depth 0)
    assert b[7][2] > b[4][2] > b[1][2] and b[1][0] < b[2][0] < b[3][0]  # 7 on top, 1 left
    assert np.allclose(np.linalg.norm(b[9] - b[8]), 0.05)


def test_a_key_is_pressed_only_within_the_depth_tolerance() -> None:
    keys = ch5_board_fig.key_positions(BOARD)
    seq = ch5_board.KeySequence(keys, [1, 5], [0.01, 0.001, 0.01], BOARD)
    near = keys[1] + np.array([0.002, 0.008, -0.008])  # 2 mm off the board: not pressed
    assert np.allclose(seq.reference(near, 0.0).position, keys[1]) and not seq.pressed
    touching = keys[1] + np.array([0.0005, 0.008, -0.008])
    assert np.allclose(seq.reference(touching, 0.1).position, keys[5])
    assert seq.pressed == [(0.1, 1)]


def test_segment_deviation_of_a_straight_and_a_bent_path() -> None:
    keys = ch5_board_fig.key_positions(BOARD)
    t = np.linspace(0.0, 1.0, 101)
    a, b = keys[1], keys[9]
    path = a + t[:, None] * (b - a)
    bent = path + np.sin(np.pi * t)[:, None] * np.array([0.0, 0.01, -0.01]) / np.sqrt(2)
    for P, expected in ((path, 0.0), (bent, 0.01)):
        ts = pd.DataFrame({"t": t, "x": P[:, 0], "y": P[:, 1], "z": P[:, 2]})
        dev = ch5_board.segment_deviation(ts, [(0.0, 1), (1.0, 9)], BOARD)
        assert dev == [pytest.approx(expected, abs=2e-4)]


def test_numpad_with_exact_kinematics_presses_the_sequence_on_the_board(arm, cfg) -> None:
    """On the simulator backend with the analytic model: 1-5-9-3 pressed in order, straight
    movements, and the fingertip never goes through the board (the contact stops it)."""
    from redlearn.config import validate_config

    root = __import__("pathlib").Path(__file__).resolve().parents[1]
    ch5 = validate_config(dict(cfg), root / "workflow/schemas/config.schema.yaml")["ch5"]
    model = ch5_tasks.task_models(arm, "analytic", None, "degrees")[0]
    ts, pressed = ch5_board.run_numpad(arm, "simulator", ch5["backends"]["simulator"],
                                       ch5["dt"], NUMPAD, model)
    assert [k for _, k in pressed] == [1, 5, 9, 3]
    assert max(ch5_board.segment_deviation(ts, pressed, BOARD)) < 0.002
    depth = ch5_board_fig.to_board(ts[["true_x", "true_y", "true_z"]].to_numpy(), BOARD)[:, 1]
    assert depth.min() > -0.002  # the sphere's centre stays in front of the board's face


def test_stiffness_scaling_and_its_metrics() -> None:
    robot = {"kv": [0.5, 0.5, 0.15, 0.15], "ki": [20.0, 20.0, 8.0, 5.0],
             "torque_limit": [5.0, 5.0, 2.5, 1.5], "latency": 0.005}
    s = ch5_board.scaled_robot(robot, 2.0, 4.0)
    assert s["kv"] == [1.0, 1.0, 0.3, 0.3] and s["ki"] == [40.0, 40.0, 16.0, 10.0]
    assert s["torque_limit"] == [20.0, 20.0, 10.0, 6.0] and s["latency"] == 0.005
    assert robot["kv"] == [0.5, 0.5, 0.15, 0.15]  # the config is not changed
    table = ch5_board_fig.stiffness_table([
        {"gain_scale": g, "torque_scale": t, "roundness": r, "plane_err_rms": 0.03,
         "depth_err_max": 0.001}
        for g, t, r in ((1.0, 1.0, 0.02), (4.0, 1.0, 0.01), (4.0, 4.0, 0.005), (1.0, 4.0, 0.02))])
    m = ch5_board_fig.stiffness_metrics(table, "analytic")
    assert m["ch5.stiffness.analytic.roundness_stiffest_over_default"]["value"] == 0.25
    assert m["ch5.stiffness.analytic.depth_err_max_stiffest_over_default"]["value"] == 1.0


def test_refine_metrics_compare_after_with_before() -> None:
    res = {"before": {"roundness": 0.1, "plane_err_rms": 0.03, "depth_err_max": 0.002},
           "after": {"roundness": 0.12, "plane_err_rms": 0.03, "depth_err_max": 0.001},
           "vel_nmse_before": 0.01, "vel_nmse_after": 0.2}
    m = ch5_board.refine_metrics(res, "lwpr")
    assert m["ch5.refine.lwpr.roundness_after_over_before"]["value"] == pytest.approx(1.2)
    assert m["ch5.refine.lwpr.depth_err_max_after_over_before"]["value"] == pytest.approx(0.5)
    assert m["ch5.refine.lwpr.vel_nmse_after"]["value"] == 0.2
