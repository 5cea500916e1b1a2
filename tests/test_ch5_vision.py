"""The vision stage of chapter 5 (issue 29 §3): a body whose hand the model does not know, the
filtered stream the models learn from, the learning and the comparison's bookkeeping, the
estimate's error against depth, the config's cross-checks."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from redlearn.experiments.ch5 import vision, vision_learn, vision_loop

ROOT = Path(__file__).resolve().parents[1]
FULL = yaml.safe_load((ROOT / "workflow/config/full.yaml").read_text())
CH5 = FULL["ch5"]
VISION = CH5["vision"]
ZERO = {"offset_mm": [0.0, 0.0, 0.0], "rpy_deg": [0.0, 0.0, 0.0]}


def test_the_hand_off_body_moves_the_fingertip_only_by_its_rigid_error() -> None:
    model = vision.body_arm(CH5["arm"], ZERO)
    real = vision.body_arm(CH5["arm"], VISION["bodies"]["hand_off"])
    rng = np.random.default_rng(0)
    Q = model.random_configurations(rng, 50)
    d = np.array([real.position(q) - model.position(q) for q in Q])
    # a rigid error of the hand: the same distance at every configuration (7.9 mm here), in a
    # direction that turns with the hand
    assert np.allclose(np.linalg.norm(d, axis=1), np.linalg.norm(d[0]), atol=1e-12)
    assert 5e-3 < np.linalg.norm(d[0]) < 1.2e-2
    assert np.std(d, axis=0).max() > 1e-3
    for q in Q[:5]:  # the elbow is before the wrist: untouched
        np.testing.assert_array_equal(real.position(q, "elbow"), model.position(q, "elbow"))
    # no error: chapter 5's own arm, bit for bit
    from redlearn.robots.icub import ICubArm, ICubArmSpec

    ch5_arm = ICubArm(ICubArmSpec.from_config(CH5["arm"]))
    for q in Q[:5]:
        for point in ("fingertip", "elbow"):
            np.testing.assert_array_equal(model.position(q, point), ch5_arm.position(q, point))


def test_the_robot_body_is_the_real_arm_and_the_loop_sees_the_model() -> None:
    """On the robot backend with ``body_arm``, the simulator's fingertip is the real arm's at
    the true joints; what the loop reads is the model's at the encoders."""
    from redlearn.sim.icub_backend import ICubPyBullet

    model = vision.body_arm(CH5["arm"], ZERO)
    real = vision.body_arm(CH5["arm"], VISION["bodies"]["hand_off"])
    q0 = np.deg2rad(np.asarray(CH5["numpad"]["initial_posture_deg"]))
    with ICubPyBullet(model, "robot", CH5["backends"]["robot"], 0.01, q0, body_arm=real) as sim:
        for _ in range(20):
            sim.step(np.array([0.2, -0.1, 0.1, 0.2]))
        q, _ = sim.true_state()
        q_enc, _ = sim.state()
        true = sim.point_positions(["fingertip"])[0]
        np.testing.assert_allclose(true, real.position(q), atol=1e-9)
        assert np.linalg.norm(true - model.position(q)) > 5e-3
        np.testing.assert_allclose(sim.frame_positions(["fingertip"])[0], model.position(q_enc),
                                   atol=1e-12)
    with pytest.raises(ValueError, match="reduced body"):
        ICubPyBullet(model, "robot", CH5["backends"]["robot"], 0.01, q0, body="pruned",
                     body_arm=real)


def test_the_learning_filter_recovers_a_moving_point_through_misses() -> None:
    dt = 0.01
    t = np.arange(0.0, 3.0, 1.0 / 30.0)
    t = np.round(t / dt) * dt  # captured on the loop's ticks
    truth = np.stack([0.1 * t, -0.05 * t, 0.02 * np.ones_like(t)], axis=1)
    z = truth.copy()
    z[10:15] = np.nan  # the marker out of view for five frames
    z[0] = np.nan
    pos, vel, ok = vision.filtered(t, z, dt, accel_std=0.5, meas_std=1e-4)
    assert not ok[0] and not ok[12] and ok[1:10].all()
    np.testing.assert_allclose(pos[ok][20:], truth[ok][20:], atol=1e-5)
    np.testing.assert_allclose(vel[ok][20:], np.tile([0.1, -0.05, 0.0], (ok.sum() - 20, 1)),
                               atol=1e-3)
    with pytest.raises(ValueError, match="no frame saw"):
        vision.filtered(t, np.full_like(z, np.nan), dt, 0.5, 1e-4)


def _synthetic_babble(model, real, seconds: float, noise: float, seed: int):
    """What collect() would record, without rendering: a smooth joint path, the true fingertip,
    a noisy estimate of it."""
    rng = np.random.default_rng(seed)
    t = np.round(np.arange(0.0, seconds, 1.0 / 30.0) / 0.01) * 0.01
    c = np.deg2rad(VISION["babble"]["posture_deg"])
    Q = c + np.deg2rad(10.0) * np.sin(np.outer(t, [0.9, 1.3, 0.7, 1.7]) + [0.0, 1.0, 2.0, 3.0])
    Qd = np.deg2rad(10.0) * np.cos(np.outer(t, [0.9, 1.3, 0.7, 1.7])
                                   + [0.0, 1.0, 2.0, 3.0]) * [0.9, 1.3, 0.7, 1.7]
    X, _ = real.positions_velocities(Q, Qd)
    return {"t": t, "q": Q, "qd": Qd, "raw_fingertip": X + rng.normal(0.0, noise, X.shape),
            "raw_elbow": np.full_like(X, np.nan), "true_fingertip": X,
            "true_elbow": np.full_like(X, np.nan)}


def test_the_streams_are_the_filter_the_raw_estimate_and_the_model_at_the_encoders() -> None:
    model = vision.body_arm(CH5["arm"], ZERO)
    real = vision.body_arm(CH5["arm"], VISION["bodies"]["hand_off"])
    data = _synthetic_babble(model, real, 20.0, 0.002, 0)
    s = vision_learn.streams(data, model, 0.01, VISION["filter"])
    Q, _, X_enc, _ = s["encoders"]
    np.testing.assert_allclose(X_enc, [model.position(q) for q in Q], atol=1e-12)
    err = {k: np.sqrt(np.mean(np.sum((v[2] - data["true_fingertip"]) ** 2, axis=1)))
           for k, v in s.items()}
    # the encoders' targets are the model's, 7.9 mm off the body; the filter is closer to the
    # truth than the raw estimate
    assert err["encoders"] > 5e-3 and err["vision"] < err["raw"] < 5e-3


def test_learning_from_vision_reports_every_learner_stream_and_pass() -> None:
    from redlearn.experiments.ch5.init import input_scale
    from redlearn.experiments.common.learners import make_lwpr

    model = vision.body_arm(CH5["arm"], ZERO)
    real = vision.body_arm(CH5["arm"], VISION["bodies"]["hand_off"])
    data = _synthetic_babble(model, real, 20.0, 0.002, 1)
    params = {**VISION, "learn": {**VISION["learn"], "passes": 2}}
    start = make_lwpr(CH5["lwpr"]["params"], n_in=4, n_out=3)
    s = input_scale(CH5["init"]["reading"])
    start.partial_fit(model.random_configurations(np.random.default_rng(2), 500) * s,
                      np.zeros((500, 3)))  # a start model, far from the arm
    before = copy.deepcopy(start)
    curve, models = vision_learn.learn(data, model, real, 0.01, params, CH5["lwpr"]["params"],
                                       CH5["xcsf"]["params"], s, start, 0)
    counts = curve.groupby(["learner", "stream"]).size().to_dict()
    assert counts == {("lwpr", "encoders"): 2, ("lwpr", "raw"): 2, ("lwpr", "vision"): 2,
                      ("lwpr_refined", "encoders"): 3, ("lwpr_refined", "raw"): 3,
                      ("lwpr_refined", "vision"): 3, ("xcsf", "encoders"): 2,
                      ("xcsf", "vision"): 2}
    # the refined model learnt (from about 0.2 m off), the one given was not touched
    ref = curve[(curve.learner == "lwpr_refined") & (curve.stream == "vision")]
    assert ref.pos_rmse_m.iloc[-1] < 0.5 * ref.pos_rmse_m.iloc[0]
    np.testing.assert_array_equal(before.predict(data["q"][:3] * s),
                                  start.predict(data["q"][:3] * s))
    per = vision_learn.learn_metrics(curve, "hand_off")
    assert set(per) == {"lwpr@hand_off", "lwpr_refined@hand_off", "xcsf@hand_off"}
    for model, metrics in per.items():  # one file per learner: its ids carry its model
        assert all(k.startswith(f"ch5.vision.learn.{model}.") for k in metrics)
    last = curve[curve["pass"] == 2].set_index(["learner", "stream"])
    lwpr, xcsf = per["lwpr@hand_off"], per["xcsf@hand_off"]
    assert lwpr["ch5.vision.learn.lwpr@hand_off.error_vision_over_encoders"]["value"] == (
        last.loc[("lwpr", "vision"), "pos_rmse_m"] / last.loc[("lwpr", "encoders"), "pos_rmse_m"])
    assert xcsf["ch5.vision.learn.xcsf@hand_off.error_vision_over_encoders"]["value"] == (
        last.loc[("xcsf", "vision"), "vel_nmse"] / last.loc[("xcsf", "encoders"), "vel_nmse"])
    assert "ch5.vision.learn.lwpr_refined@hand_off.start_pos_rmse_m" in per[
        "lwpr_refined@hand_off"] and not any("start" in k for k in lwpr)
    assert set(models) >= {"lwpr_refined_vision", "lwpr_vision", "xcsf_encoders"}


def test_the_comparison_pairs_each_vision_run_with_its_encoders_baseline(tmp_path) -> None:
    def write(exp, body, config, metrics):
        path = tmp_path / f"{exp}_{body}_{config}.json"
        pre = f"ch5.vision.{exp}.{config}@{body}"
        path.write_text(json.dumps({"metrics": {f"{pre}.{k}": {"value": v}
                                                for k, v in metrics.items()}}))
        return (exp, body, config), str(path)

    runs = dict([
        write("circle", "hand_off", "encoders-lwpr", {"true_roundness": 0.2,
                                                      "true_plane_err_rms": 0.04,
                                                      "true_depth_err_max": 0.001,
                                                      "contact_force_max": 50.0}),
        write("circle", "hand_off", "vision-lwpr", {"true_roundness": 0.1,
                                                    "true_plane_err_rms": 0.03,
                                                    "true_depth_err_max": 0.004,
                                                    "contact_force_max": 20.0}),
        write("circle", "hand_off", "vision-lwpr_vision", {"true_roundness": 0.05,
                                                           "true_plane_err_rms": 0.03,
                                                           "true_depth_err_max": 0.002,
                                                           "contact_force_max": 10.0}),
        write("numpad", "hand_off", "encoders-lwpr", {"keys_pressed": 0.0,
                                                      "true_segment_deviation_max": None,
                                                      "contact_force_max": 40.0}),
        write("numpad", "hand_off", "vision-lwpr", {"keys_pressed": 4.0,
                                                    "true_segment_deviation_max": 0.01,
                                                    "contact_force_max": 20.0}),
        write("numpad", "hand_off", "vision-analytic", {"keys_pressed": 4.0}),  # no baseline
    ])
    from redlearn.experiments.ch5.vision_runs import compared_runs

    per = vision_loop.compare_metrics(runs)
    assert list(per) == [f"{c}@{b}" for c, b in compared_runs(list(runs))] == [
        "vision-lwpr@hand_off", "vision-lwpr_vision@hand_off"]
    for model, metrics in per.items():
        assert all(k.startswith(f"ch5.vision.compare.{model}.") for k in metrics)
    m = {k: v["value"] for metrics in per.values() for k, v in metrics.items()}
    pre = "ch5.vision.compare."
    assert m[pre + "vision-lwpr@hand_off.circle_true_roundness_vision_over_encoders"] == 0.5
    # the vision-refined model is compared with chapter 5's loop (its model on the encoders)
    assert m[pre + "vision-lwpr_vision@hand_off.circle_true_roundness_vision_over_encoders"] \
        == 0.25
    assert m[pre + "vision-lwpr@hand_off.circle_true_depth_err_max_vision_minus_encoders"] \
        == pytest.approx(0.003)
    assert m[pre + "vision-lwpr@hand_off.numpad_keys_pressed_vision_minus_encoders"] == 4.0
    assert np.isnan(m[pre + "vision-lwpr@hand_off.numpad_true_segment_deviation_max_vision_"
                      "over_encoders"])
    assert not any("vision-analytic" in k for k in m)
    assert not any("encoders-" in k for k in m)


def test_the_estimate_is_exact_near_without_noise_and_worse_far_and_noisy() -> None:
    acc = vision.estimate_accuracy(VISION, [0.3, 0.8], [0.0, 1.0], n_points=4, draws=3, seed=0)
    med = acc.groupby(["depth", "pixel_noise"]).error.median()
    assert med[(0.3, 0.0)] < 1.5e-3  # the centroid's own quantisation
    assert med[(0.3, 1.0)] > med[(0.3, 0.0)] and med[(0.8, 1.0)] > 2 * med[(0.3, 1.0)]
    assert acc.error.notna().all()


def test_bad_vision_config_values_are_named() -> None:
    from redlearn.config import ConfigError, validate_config

    schema = ROOT / "workflow/schemas/config.schema.yaml"

    def errors(cfg):
        with pytest.raises(ConfigError) as info:
            validate_config(cfg, schema)
        return str(info.value)

    cfg = copy.deepcopy(FULL)
    cfg["ch5"]["vision"]["run_bodies"] = ["exact", "hand_of"]
    assert "config key 'ch5.vision.run_bodies.1'" in errors(cfg)
    cfg = copy.deepcopy(FULL)
    cfg["ch5"]["vision"]["learn"]["learners"] = ["lwpr", "xcsf"]
    assert "config key 'ch5.vision.learn.learners'" in errors(cfg)
    assert "lwpr_refined" in errors(cfg)
    cfg = copy.deepcopy(FULL)
    cfg["ch5"]["vision"]["seeds"] = [0, 7]
    assert "config key 'ch5.vision.seeds.1'" in errors(cfg)
    cfg = copy.deepcopy(FULL)
    cfg["ch5"]["vision"]["bodies"]["hand_off"]["offset_mm"] = [4.0, -3.0]
    assert "ch5.vision.bodies.hand_off.offset_mm" in errors(cfg)
    cfg = copy.deepcopy(FULL)
    cfg["ch5"]["vision"]["sensor"]["rate"] = 0.0
    assert "ch5.vision.sensor.rate" in errors(cfg)


def test_the_exact_body_on_the_encoders_is_chapter_5s_robot_circle() -> None:
    """The vision stage's baseline on the body the model knows is chapter 5's own robot loop:
    the same commands, the same arm, bit for bit."""
    from redlearn.control.models import AnalyticTaskModel
    from redlearn.experiments.ch5 import board
    from redlearn.robots.icub import ICubArm, ICubArmSpec

    short = {**CH5["circle"], "duration": 1.5, "settle": 0.5}
    model, real = vision.arms(CH5["arm"], VISION, "exact")
    ours = vision_loop.run(model, real, CH5["backends"]["robot"], CH5["dt"], short,
                           CH5["board"], VISION, "encoders",
                           vision_loop.task_model(model, "analytic", None, 1.0), 0)["ts"]
    ch5_arm = ICubArm(ICubArmSpec.from_config(CH5["arm"]))  # as chapter 5's jobs build it
    theirs = board.run_circle(ch5_arm, "robot", CH5["backends"]["robot"], CH5["dt"],
                              {**short, "board": CH5["board"]},
                              AnalyticTaskModel(ch5_arm, "fingertip"))
    for col in ("x", "y", "z", "true_x", "true_y", "true_z", "goal_x", "q1", "q4",
                "contact_force"):
        np.testing.assert_array_equal(ours[col].to_numpy(), theirs[col].to_numpy(), err_msg=col)
    assert np.isnan(ours[["raw_x", "raw_y", "raw_z"]].to_numpy()).all()  # no camera


def test_the_loops_scores_compare_the_estimate_with_the_truth_of_its_time() -> None:
    """What the loop read at t is scored against the fingertip at t, the last raw estimate
    against the fingertip when it was delivered; the numpad's true keys by the numpad's own
    rule on the true fingertip."""
    import pandas as pd

    from redlearn.experiments.common.board import key_positions

    b = CH5["board"]
    keys = key_positions(b)
    t = np.arange(0.0, 4.0, 0.01)
    now = np.array([keys[[1, 5, 9, 3][min(int(tk), 3)]] for tk in t])  # on each key for 1 s
    after = np.roll(now, -1, axis=0)
    after[-1] = now[-1]
    ts = pd.DataFrame({"t": t, "now_x": now[:, 0], "now_y": now[:, 1], "now_z": now[:, 2],
                       "true_x": after[:, 0], "true_y": after[:, 1], "true_z": after[:, 2]})
    ts[["x", "y", "z"]] = now + [0.0, 0.002, 0.0]  # the loop's estimate 2 mm off in y
    ts[["raw_x", "raw_y", "raw_z"]] = after + [0.0, 0.0, 0.004]  # the raw one 4 mm off in z
    ts[["goal_x", "goal_y", "goal_z"]] = now
    ts["contact_force"] = 0.0
    errors = vision_loop.estimate_errors(ts, 0.0)
    assert errors["seen_err_mean"] == pytest.approx(0.002)
    assert errors["raw_err_mean"] == pytest.approx(0.004)
    params = CH5["numpad"]
    assert vision_loop.true_keys(ts, params, b) == 4
    result = {"ts": ts, "pressed": [(0.0, 1), (1.0, 5)], "counts": {}}
    m = vision_loop.metrics("numpad", result, params, b, "hand_off", "vision-lwpr")
    pre = "ch5.vision.numpad.vision-lwpr@hand_off."
    assert m[pre + "keys_pressed"]["value"] == 2 and m[pre + "true_keys_pressed"]["value"] == 4
    assert m[pre + "seen_over_raw"]["value"] == pytest.approx(0.5)
    assert m[pre + "true_press_error_mean"]["value"] == pytest.approx(0.0, abs=1e-12)
    ts_off = ts.copy()
    ts_off[["now_x", "now_y", "now_z"]] = now + [0.0, 0.0, 0.02]  # 2 cm above every key
    assert vision_loop.true_keys(ts_off, params, b) == 0


def test_the_camera_frame_kept_for_the_figure_changes_nothing_in_the_run() -> None:
    model, real = vision.arms(CH5["arm"], VISION, "hand_off")
    short = {**CH5["circle"], "duration": 0.4, "settle": 0.2}
    tm = vision_loop.task_model(model, "analytic", None, 1.0)
    runs = [vision_loop.run(model, real, CH5["backends"]["robot"], CH5["dt"], short,
                            CH5["board"], VISION, "vision", tm, 0, snapshot_at=at)
            for at in (None, 0.15)]
    assert runs[0]["snapshot"] is None and runs[1]["snapshot"] is not None
    assert runs[1]["snapshot"]["images"]["left"].shape == (240, 320, 3)
    import pandas as pd

    pd.testing.assert_frame_equal(runs[0]["ts"], runs[1]["ts"])
