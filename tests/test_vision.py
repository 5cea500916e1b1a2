"""Vision's groundwork (issue 29 §2): the cameras' matrices, triangulation, detection in a
rendered image, the delayed Kalman filter."""

from __future__ import annotations

import numpy as np
import pybullet as pb
import pytest

from redlearn.vision.cameras import Camera, pixel_matrix, project, render, view_matrix
from redlearn.vision.detection import detect
from redlearn.vision.state_estimation import DelayedKalman, constant_velocity, velocity_driven
from redlearn.vision.triangulation import triangulate

CAM = Camera()
# two eyes 6.7 cm apart (the stereoCalib example's baseline), looking along -x (root_link's
# forward) at a point 0.4 m ahead, z up
LEFT, RIGHT = np.array([-0.05, -0.0335, 0.35]), np.array([-0.05, 0.0335, 0.35])
TARGET = np.array([-0.45, 0.0, 0.2])


def eye_matrix(eye: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    view = view_matrix(eye, TARGET - eye, [0.0, 0.0, 1.0])
    return view, pixel_matrix(CAM, view)


def test_triangulating_points_the_cameras_project_returns_them() -> None:
    Ps = [eye_matrix(LEFT)[1], eye_matrix(RIGHT)[1]]
    rng = np.random.default_rng(0)
    X = TARGET + rng.uniform(-0.15, 0.15, size=(200, 3))
    for x in X:
        uvs = [project(P, x) for P in Ps]
        assert all(np.all((uv >= 0) & (uv <= [CAM.width, CAM.height])) for uv in uvs)
        np.testing.assert_allclose(triangulate(Ps, uvs), x, atol=1e-9)


def test_pixel_noise_gives_a_depth_error_that_grows_with_depth() -> None:
    Ps = [eye_matrix(LEFT)[1], eye_matrix(RIGHT)[1]]
    rng = np.random.default_rng(1)
    errors = []
    for depth in (0.25, 0.5, 1.0):
        x = LEFT + 0.5 * (RIGHT - LEFT) + depth * (TARGET - LEFT) / np.linalg.norm(TARGET - LEFT)
        e = [np.linalg.norm(triangulate(Ps, [project(P, x) + rng.normal(0, 0.5, 2)
                                             for P in Ps]) - x) for _ in range(200)]
        errors.append(np.median(e))
    assert errors[0] < errors[1] < errors[2]
    assert errors[2] > 4 * errors[0]  # the stereo depth error grows as depth² / baseline


def test_one_view_or_a_miss_cannot_triangulate() -> None:
    Ps = [eye_matrix(LEFT)[1], eye_matrix(RIGHT)[1]]
    uv = project(Ps[0], TARGET)
    assert np.all(np.isnan(triangulate(Ps, [uv, np.full(2, np.nan)])))
    assert np.all(np.isnan(project(Ps[0], LEFT + (LEFT - TARGET))))  # behind the camera


def test_a_rendered_marker_is_found_where_the_matrices_project_it() -> None:
    """The pixel matrix is PyBullet's own: the centroid of a red sphere rendered by
    getCameraImage falls on the projection of its centre (within half a pixel), in both
    eyes."""
    cid = pb.connect(pb.DIRECT)
    try:
        centre = TARGET + np.array([0.02, 0.03, -0.01])
        shape = pb.createVisualShape(pb.GEOM_SPHERE, radius=0.01, rgbaColor=[1, 0, 0, 1],
                                     physicsClientId=cid)
        pb.createMultiBody(0.0, -1, shape, centre.tolist(), physicsClientId=cid)
        for eye in (LEFT, RIGHT):
            view, P = eye_matrix(eye)
            uv = detect(render(CAM, view, cid), (255, 0, 0))
            assert np.all(np.isfinite(uv))
            np.testing.assert_allclose(uv, project(P, centre), atol=0.5)
        assert np.all(np.isnan(detect(np.zeros((CAM.height, CAM.width, 3), np.uint8),
                                      (255, 0, 0))))
    finally:
        pb.disconnect(cid)


def _detect_by_array_expressions(rgb: np.ndarray, color: tuple[int, int, int],
                                 tolerance: float = 0.1, min_brightness: int = 60,
                                 min_pixels: int = 3) -> np.ndarray:
    """The whole-image numpy expressions :func:`detect` was first written with."""
    total = rgb.astype(np.float64).sum(axis=2)
    target = np.asarray(color, dtype=np.float64)
    with np.errstate(invalid="ignore", divide="ignore"):
        chroma = rgb / total[..., None]
    close = np.abs(chroma - target / target.sum()).max(axis=2) <= tolerance
    rows, cols = np.nonzero(close & (total >= min_brightness))
    if rows.size < min_pixels:
        return np.full(2, np.nan)
    return np.array([cols.mean() + 0.5, rows.mean() + 0.5])


@pytest.mark.parametrize("min_brightness", [0, 60])
def test_the_compiled_detection_gives_the_bits_of_the_array_expressions(
        min_brightness: int) -> None:
    """Random images (with black pixels, pixels on the tolerance's edge, shades of the
    marker's colour) and rendered ones: the same centroid, bit for bit, or the same miss."""
    rng = np.random.default_rng(3)
    colors = [(255, 0, 0), (0, 200, 0), (30, 60, 90)]
    images = []
    for k in range(60):
        img = rng.integers(0, 256, size=(48, 64, 3), dtype=np.uint8)
        img[rng.random((48, 64)) < 0.2] = 0
        shade = rng.integers(1, 256, size=(48, 64, 1))
        base = np.asarray(colors[k % 3])
        mask = rng.random((48, 64)) < 0.3
        img[mask] = np.minimum(base * shade // 255 + rng.integers(0, 30, size=(48, 64, 3)),
                               255)[mask]
        images.append(img)
    cid = pb.connect(pb.DIRECT)
    try:
        for k, color in enumerate([[1, 0, 0, 1], [0, 200 / 255, 0, 1]]):
            shape = pb.createVisualShape(pb.GEOM_SPHERE, radius=0.01 + 0.01 * k,
                                         rgbaColor=color, physicsClientId=cid)
            pb.createMultiBody(0.0, -1, shape, (TARGET + [0.02 * k, -0.03 * k, 0.01]).tolist(),
                               physicsClientId=cid)
        images += [render(CAM, eye_matrix(eye)[0], cid) for eye in (LEFT, RIGHT)]
    finally:
        pb.disconnect(cid)
    found = 0
    for img in images:
        for color in colors:
            for tolerance in (0.02, 0.1, 0.25):
                want = _detect_by_array_expressions(img, color, tolerance, min_brightness)
                got = detect(img, color, tolerance, min_brightness)
                assert np.array_equal(got, want, equal_nan=True)
                found += bool(np.all(np.isfinite(got)))
    assert found > 100  # most cases find a marker: the comparison is not of misses only


def test_the_filter_equals_the_truth_without_noise_and_delay() -> None:
    dt = 0.01
    model = constant_velocity(dt, accel_std=1.0, meas_std=0.0)
    kf = DelayedKalman(model, np.zeros(6), np.eye(6), horizon=0)
    for k in range(100):
        t = (k + 1) * dt
        truth = np.array([0.1 * np.sin(2 * t), 0.05 * t, -0.02])
        kf.predict()
        np.testing.assert_allclose(kf.update(truth)[:3], truth, atol=1e-12)


def test_a_late_measurement_is_applied_at_its_capture_time() -> None:
    """With exact measurements captured d steps ago, the velocity-driven filter knows the
    position at the capture time exactly and replays the inputs: it is the truth now (the
    inputs are the true velocities); a miss changes nothing."""
    dt, d = 0.01, 7
    model = velocity_driven(dt, vel_std=0.1, meas_std=0.0)
    kf = DelayedKalman(model, np.zeros(3), np.eye(3), horizon=10)
    rng = np.random.default_rng(2)
    truth = [np.array([0.3, -0.1, 0.2])]
    for k in range(60):
        v = rng.normal(0.0, 0.5, 3)
        truth.append(truth[-1] + dt * v)
        kf.predict(v)
        if k >= d:
            kf.update(truth[-1 - d], age=d)
            np.testing.assert_allclose(kf.x, truth[-1], atol=1e-12)
    before = kf.x.copy()
    kf.update(np.full(3, np.nan), age=2)
    np.testing.assert_array_equal(kf.x, before)
    with pytest.raises(ValueError, match="beyond the filter's horizon"):
        kf.update(truth[-1], age=11)


def test_the_filter_reduces_the_noise_of_the_measurements() -> None:
    dt, sigma = 0.01, 0.005
    kf = DelayedKalman(constant_velocity(dt, accel_std=0.5, meas_std=sigma), np.zeros(6),
                       np.eye(6), horizon=0)
    rng = np.random.default_rng(3)
    raw, filtered = [], []
    for k in range(500):
        truth = np.array([0.2 * np.sin(0.5 * k * dt), 0.0, 0.1])
        z = truth + rng.normal(0.0, sigma, 3)
        kf.predict()
        x = kf.update(z)
        if k > 100:
            raw.append(np.linalg.norm(z - truth))
            filtered.append(np.linalg.norm(x[:3] - truth))
    assert np.mean(filtered) < 0.5 * np.mean(raw)


def test_icubs_eyes_are_a_baseline_apart_and_look_ahead() -> None:
    from redlearn.robots.icub_body import ICubBody
    from redlearn.vision.icub_eyes import ICubEyes

    eyes = ICubEyes()
    body = ICubBody(20)
    q = np.zeros(body.n)
    head = body.pose(q, "head")
    poses = eyes.poses(head.position, head.rotation)
    assert np.linalg.norm(poses["left"].eye - poses["right"].eye) == pytest.approx(0.068)
    assert poses["left"].eye[1] < poses["right"].eye[1]  # root_link's y is the robot's right
    for pose in poses.values():
        np.testing.assert_allclose(pose.forward, [-1.0, 0.0, 0.0], atol=1e-12)
        np.testing.assert_allclose(pose.up, [0.0, 0.0, 1.0], atol=1e-12)
    # turning the head turns the eyes with it: the yaw keeps them level (to the URDF's rounding
    # of the yaw axis, 1e-6), the baseline kept
    q[body.joints.index("neck_yaw")] = 0.4
    head = body.pose(q, "head")
    turned = eyes.poses(head.position, head.rotation)
    assert np.linalg.norm(turned["left"].eye - turned["right"].eye) == pytest.approx(0.068)
    assert turned["left"].forward[2] == pytest.approx(0.0, abs=1e-5)
    assert abs(turned["left"].forward[1]) == pytest.approx(np.sin(0.4), abs=1e-5)
    # straight ahead the board is 50° below the eyes (out of the 58° field); with the head
    # pitched down 0.6 rad and turned 0.4 rad to its left, chapter 5's key 5 (the board's
    # centre) is in view of both eyes
    key5 = np.array([-0.28, -0.15, 0.05])
    head0 = body.pose(np.zeros(body.n), "head")
    for pose in eyes.poses(head0.position, head0.rotation).values():
        uv = project(pixel_matrix(CAM, view_matrix(pose.eye, pose.forward, pose.up)), key5)
        assert not np.all((uv > 0) & (uv < [CAM.width, CAM.height])), uv
    q = np.zeros(body.n)
    q[body.joints.index("neck_pitch")], q[body.joints.index("neck_yaw")] = -0.6, 0.4
    head = body.pose(q, "head")
    for pose in eyes.poses(head.position, head.rotation).values():
        uv = project(pixel_matrix(CAM, view_matrix(pose.eye, pose.forward, pose.up)), key5)
        assert np.all((uv > 0) & (uv < [CAM.width, CAM.height])), uv


def _sensor_scene(settings):
    from redlearn.robots.icub_body import ICubBody
    from redlearn.vision.icub_eyes import ICubEyes
    from redlearn.vision.sensor import StereoSensor

    body = ICubBody(20)
    q = np.zeros(body.n)
    q[body.joints.index("neck_pitch")], q[body.joints.index("neck_yaw")] = -0.6, 0.4
    head = body.pose(q, "head")
    cid = pb.connect(pb.DIRECT)
    sensor = StereoSensor(cid, CAM, ICubEyes().poses(head.position, head.rotation),
                          {"fingertip": (255, 0, 0), "elbow": (0, 200, 0)}, settings,
                          np.random.default_rng(0))
    return cid, sensor


def test_the_sensor_triangulates_its_markers_and_delivers_them_late() -> None:
    from redlearn.vision.sensor import SensorSettings

    cid, sensor = _sensor_scene(SensorSettings(rate=30.0, delay=0.07, pixel_noise=0.0))
    try:
        key5 = np.array([-0.26, -0.15, 0.05])
        far = np.array([2.0, 3.0, 0.0])  # behind the robot: out of view
        dt, got = 0.01, []
        for k in range(12):
            t = k * dt
            if sensor.due(t):
                sensor.capture(t, {"fingertip": key5, "elbow": far})
            got += [(t, e) for e in sensor.ready(t)]
        captured = [e.captured for _, e in got]
        # 30 Hz on the loop's 100 Hz ticks: the frames due at 0, 1/30, 2/30, 1/10 s are taken at
        # 0, 0.04, 0.07, 0.10 s; the first two are ready (70 ms later) by 0.11 s
        np.testing.assert_allclose(captured, [0.0, 0.04], atol=1e-9)
        for t, e in got:
            assert t == pytest.approx(e.captured + 0.07, abs=0.01 + 1e-9)
            assert np.linalg.norm(e.positions["fingertip"] - key5) < 1e-3
            assert np.all(np.isnan(e.positions["elbow"]))
        assert sensor.frames == 2 * 4  # captures at 0, 1/30, 2/30, 3/30 s
    finally:
        pb.disconnect(cid)


def test_the_filter_takes_the_delay_out_of_the_sensors_estimate() -> None:
    """A fingertip on chapter 5's circle (2 rad/s, 5 cm) seen at 30 Hz with 70 ms of delay and
    0.5 px of noise: the raw estimate is ~9 mm off (the lag and the noise), the velocity-driven
    filter (fed the true velocity, as a perfect Ĵ q̇; the measurement's std 3 mm, the sensor's at
    that noise, bench/bench_vision.py) applies each estimate at its capture time and is within
    ~1 mm."""
    from redlearn.vision.sensor import SensorSettings

    cid, sensor = _sensor_scene(SensorSettings(rate=30.0, delay=0.07, pixel_noise=0.5))
    try:
        dt, w, r = 0.01, 2.0, 0.05
        centre = np.array([-0.26, -0.15, 0.05])

        def pos(t):
            return centre + r * np.array([0.0, np.cos(w * t), np.sin(w * t)])

        def vel(t):
            return r * w * np.array([0.0, -np.sin(w * t), np.cos(w * t)])

        kf = DelayedKalman(velocity_driven(dt, vel_std=0.01, meas_std=0.003), pos(0.0),
                           1e-4 * np.eye(3), horizon=20)
        latest = None
        raw, filt = [], []
        for k in range(300):
            t = k * dt
            if sensor.due(t):
                sensor.capture(t, {"fingertip": pos(t), "elbow": np.array([2.0, 3.0, 0.0])})
            for e in sensor.ready(t):
                kf.update(e.positions["fingertip"], age=int(round((t - e.captured) / dt)))
                latest = e.positions["fingertip"]
            if latest is not None and t > 1.0:
                raw.append(np.linalg.norm(latest - pos(t)))
                filt.append(np.linalg.norm(kf.x - pos(t)))
            kf.predict(vel(t))
        assert np.mean(raw) > 5e-3
        assert np.mean(filt) < 1.5e-3 and np.mean(filt) < 0.25 * np.mean(raw)
    finally:
        pb.disconnect(cid)


def test_the_loop_reads_the_filtered_vision_estimate_on_chapter_5s_robot() -> None:
    """Chapter 5's arm on the robot backend seen by iCub's eyes (the head turned to the
    board): the points the loop reads are the filters' estimates, within a few mm of the
    fingertip's true position while the arm moves (2.3 mm on average), closer to it than the
    last delayed estimate itself (8 mm), and through the frames that miss it."""
    from pathlib import Path

    import yaml

    from redlearn.robots.icub import ICubArm
    from redlearn.robots.icub_body import ICubBody
    from redlearn.sim.icub_backend import ICubPyBullet
    from redlearn.vision.closed_loop import VisionBackend
    from redlearn.vision.icub_eyes import ICubEyes
    from redlearn.vision.sensor import SensorSettings, StereoSensor

    cfg = yaml.safe_load((Path(__file__).resolve().parents[1]
                          / "workflow/config/full.yaml").read_text())["ch5"]
    body = ICubBody(20)
    q = np.zeros(body.n)
    q[body.joints.index("neck_pitch")], q[body.joints.index("neck_yaw")] = -0.6, 0.4
    head = body.pose(q, "head")
    arm = ICubArm()
    q0 = np.deg2rad([-30.0, 30.0, 0.0, 45.0])
    with ICubPyBullet(arm, "robot", cfg["backends"]["robot"], 0.01, q0) as sim:
        sensor = StereoSensor(sim.cid, CAM, ICubEyes().poses(head.position, head.rotation),
                              {"fingertip": (255, 0, 0)}, SensorSettings(pixel_noise=0.5),
                              np.random.default_rng(0))
        seen = VisionBackend(sim, sensor, ["fingertip"])
        est, raw = [], []
        for k in range(300):
            seen.step(0.2 * np.sin(2.0 * k * 0.01) * np.array([1.0, -1.0, 0.5, 1.0]))
            true = sim.point_positions(["fingertip"])[0]
            if k > 100 and seen.estimates:
                est.append(np.linalg.norm(seen.frame_positions(["fingertip"])[0] - true))
                raw.append(np.linalg.norm(seen.estimates[-1].positions["fingertip"] - true))
        # at the bottom of its swing the fingertip leaves the images (misses, NaN): the filters
        # coast on J q̇ through them
        assert sensor.frames > 150 and 0 < np.isnan(raw).sum() < 0.5 * len(raw)
        assert np.mean(est) < 3e-3 and np.mean(est) < np.nanmean(raw)
        # what the loop reads for another point is still the backend's own
        np.testing.assert_array_equal(seen.frame_positions(["elbow"]),
                                      sim.frame_positions(["elbow"]))
