"""Chapter 5's numpad and circle on the bigger bodies (issue 28 §2)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from redlearn.experiments.ch7.board import run_circle, run_numpad, start_posture
from redlearn.experiments.ch7.reach import exact_models
from redlearn.robots.icub_body import ICubBody

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def ch5() -> dict:
    cfg = yaml.safe_load((ROOT / "workflow/config/quick.yaml").read_text())["ch5"]
    return {"board": cfg["board"], "numpad": cfg["numpad"], "circle": cfg["circle"]}


def test_the_start_is_chapter_5s_arm_posture(ch5) -> None:
    """With the other joints at 0, the 17-joint body's left fingertip is chapter 5's."""
    from redlearn.robots.icub import ICubArm

    body = ICubBody(17)
    q = start_posture(body, ch5["numpad"]["initial_posture_deg"])
    arm = ICubArm()
    q5 = np.deg2rad(ch5["numpad"]["initial_posture_deg"])
    np.testing.assert_allclose(body.position(q, "left_hand"), arm.position_jacobian(q5)[0],
                               atol=1e-9)


def test_the_exact_models_press_every_key_while_the_right_hand_holds(ch5) -> None:
    body = ICubBody(17)
    ts, scores = run_numpad(body, exact_models(body), ch5)
    assert scores["keys_pressed"] == len(ch5["numpad"]["sequence"])
    assert scores["segment_deviation_max"] < 1e-3  # straight lines, as chapter 5's simulator
    assert scores["right_hand_drift_max"] < 0.02
    exact = exact_models(body)
    wrong = {**exact, "left_hand": lambda q: -exact["left_hand"](q)}
    _, bad = run_numpad(body, wrong, ch5)
    assert bad["keys_pressed"] < scores["keys_pressed"]  # the test can fail


def test_the_exact_models_draw_a_round_circle_with_the_torso_free(ch5) -> None:
    body = ICubBody(10)
    ts, scores = run_circle(body, exact_models(body), ch5)
    assert scores["roundness"] < 0.01 and scores["depth_err_max"] < 1e-3
