"""Chapter 7's reach test (issue 28 §2): goal pairs for both hands, reached through the k-task
projection of the hands' Jacobians, with the analytic models as the learnt ones' ceiling."""

from __future__ import annotations

import numpy as np
import pytest

from redlearn.experiments.ch7.reach import (
    ReachSettings,
    exact_models,
    goal_pairs,
    hand_columns,
    reach,
)
from redlearn.robots.icub_body import ICubBody


@pytest.fixture(scope="module")
def body17() -> ICubBody:
    return ICubBody(17)


def test_a_hand_is_moved_by_the_torso_and_its_arm(body17) -> None:
    assert [body17.joints[i] for i in hand_columns(body17, "right_hand")] == [
        "torso_pitch", "torso_roll", "torso_yaw", "r_shoulder_pitch", "r_shoulder_roll",
        "r_shoulder_yaw", "r_elbow", "r_wrist_prosup", "r_wrist_pitch", "r_wrist_yaw"]
    assert list(hand_columns(ICubBody(7), "left_hand")) == list(range(7))


def test_goal_pairs_are_in_front_and_reached_by_their_configurations(body17) -> None:
    goals, Q = goal_pairs(body17, np.random.default_rng(0), 5, max_x=-0.05)
    assert len(goals) == 5 and Q.shape == (5, 17)
    for g, q in zip(goals, Q, strict=True):
        assert set(g) == {"left_hand", "right_hand"}
        for hand, p in g.items():
            assert p[0] < -0.05
            np.testing.assert_allclose(body17.position(q, hand), p, atol=1e-15)


@pytest.mark.parametrize("dof", [4, 10, 17])
def test_the_exact_models_reach_the_goals(dof: int) -> None:
    """The analytic Jacobians through the projection reach most goal pairs to a micrometre
    (a pair can conflict through the shared torso or the joint limits: the median is tested)."""
    body = ICubBody(dof)
    goals, _ = goal_pairs(body, np.random.default_rng(dof), 8)
    q0 = 0.5 * (body.lower + body.upper)
    errors = [e for g in goals for e in reach(body, exact_models(body), g, q0).values()]
    assert np.median(errors) < 1e-6, errors
    start = [float(np.linalg.norm(g[h] - body.position(q0, h))) for g in goals for h in g]
    assert np.median(start) > 0.05  # the goals were far


def test_a_wrong_model_does_not_reach() -> None:
    """The test can fail: a Jacobian of the wrong sign drives the hand away."""
    body = ICubBody(7)
    goals, _ = goal_pairs(body, np.random.default_rng(1), 4)
    exact = exact_models(body)["left_hand"]
    q0 = 0.5 * (body.lower + body.upper)
    errors = [reach(body, {"left_hand": lambda q: -exact(q)}, g, q0)["left_hand"] for g in goals]
    assert np.median(errors) > 0.02


def test_settings_are_checked() -> None:
    with pytest.raises(ValueError, match="gain must be positive"):
        ReachSettings(gain=0.0)
    with pytest.raises(ValueError, match="posture_gain"):
        ReachSettings(posture_gain=-1.0)


def test_on_20_joints_the_head_looks_at_its_goal_below_the_hands() -> None:
    """The gaze is the third task (after both hands): with the exact models the hands still
    reach to a micrometre (the median), and the head turns to look at its goal."""
    from redlearn.experiments.ch7.reach import final_error

    body = ICubBody(20)
    assert body.tasks == ("left_hand", "right_hand", "gaze")
    assert [body.joints[i] for i in hand_columns(body, "gaze")] == [
        "torso_pitch", "torso_roll", "torso_yaw", "neck_pitch", "neck_roll", "neck_yaw"]
    goals, _ = goal_pairs(body, np.random.default_rng(3), 6)
    q0 = 0.5 * (body.lower + body.upper)
    finals = [reach(body, exact_models(body), g, q0) for g in goals]
    assert np.median([f[h] for f in finals for h in body.points]) < 1e-6
    start = [final_error(body, q0, "gaze", g["gaze"]) for g in goals]
    gaze = [f["gaze"] for f in finals]
    assert np.median(start) > 0.5 and np.median(gaze) < 0.01, (gaze, start)  # rad
