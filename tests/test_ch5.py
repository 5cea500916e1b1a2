"""Chapter 5, §5.2: the LWPR models of iCub's fingertip and elbow, and the two readings of the
unit of q."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from redlearn.experiments import ch5_init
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
    test = ch5_init.test_set(arm, "fingertip", 200, seed=3)
    pos, vel = ch5_init.accuracy(ExactModel(arm, "fingertip", reading), reading, test)
    assert pos < 1e-20 and vel < 1e-20


def test_a_wrong_unit_shows_in_the_velocity_error(arm) -> None:
    """The Jacobian per degree read as per radian: ν̂ off by 180/π."""
    test = ch5_init.test_set(arm, "elbow", 200, seed=3)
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
