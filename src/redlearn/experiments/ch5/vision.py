"""Vision for the operational positions (§5.4, §7.2.3, Fig 7.1; issue 29): chapter 5's arm on
the ``robot`` backend watched by iCub's two eye cameras.

The setting every vision job shares:

* the eyes (:func:`redlearn.vision.icub_eyes.eyes_at`) with the head turned to the board
  (``ch5.vision.neck``), 320×240 cameras at 30 Hz, each estimate delivered ``delay`` s after
  its capture (:class:`~redlearn.vision.sensor.StereoSensor`), markers on the fingertip (red)
  and the elbow (green);
* the body: chapter 5's arm, or one whose hand sits on the forearm a few millimetres and
  degrees off what the analytic model says (``ch5.vision.bodies``): the fingertip's offset in
  the hand frame becomes R(rpy) · offset + δ, a rigid error of the hand about the wrist that
  the model (KDL's part, §5.2), and so every encoder-and-model sample, cannot see;
* the babbling that gathers what the cameras see (:func:`collect`): the robot moves its 4
  joints to random goals around the board posture (``ch5.vision.babble``); at each captured
  frame the encoders' q, q̇ and the triangulated markers are recorded with the truth beside;
* the state estimate learnt from (:func:`filtered`): a constant-velocity Kalman filter over
  the frames, model-free (the learnt models are what is being learnt), its estimate at each
  frame (the learning keeps the frames that saw the fingertip).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

from redlearn import tagged_npz
from redlearn.robots.icub import ICubArm, ICubArmSpec
from redlearn.vision.cameras import Camera
from redlearn.vision.sensor import SensorSettings, StereoSensor
from redlearn.vision.state_estimation import DelayedKalman, constant_velocity

if TYPE_CHECKING:
    import pandas as pd

FORMAT = "redlearn.data.ch5_vision"
FORMAT_VERSION = 1
MARKERS = {"fingertip": (255, 0, 0), "elbow": (0, 200, 0)}
"""The markers' colours (RGB)."""
DATA_ARRAYS = ("t", "q", "qd", "raw_fingertip", "raw_elbow", "true_fingertip", "true_elbow")


# ----------------------------------------------------------------------------- the setting
def body_arm(arm_params: dict[str, Any], error: Mapping[str, Any]) -> ICubArm:
    """Chapter 5's arm with the hand off by ``error`` (``offset_mm``: δ in the hand frame,
    ``rpy_deg``: the rotation R about the wrist): the fingertip at R · offset + δ."""
    from scipy.spatial.transform import Rotation

    spec = ICubArmSpec.from_config(arm_params)
    link, offset = spec.points["fingertip"]
    R = Rotation.from_euler("xyz", np.deg2rad(np.asarray(error["rpy_deg"], dtype=float)))
    moved = R.as_matrix() @ np.asarray(offset, dtype=float) + 1e-3 * np.asarray(
        error["offset_mm"], dtype=float)
    points = {**spec.points, "fingertip": (link, tuple(float(v) for v in moved))}
    return ICubArm(ICubArmSpec(limits_deg=spec.limits_deg, locked=spec.locked, points=points,
                               tip_radius=spec.tip_radius, gravity=spec.gravity))


def arms(arm_params: dict[str, Any], params: dict[str, Any], body: str
         ) -> tuple[ICubArm, ICubArm]:
    """(the analytic model, the robot's body ``body`` of ``ch5.vision.bodies``)."""
    if body not in params["bodies"]:
        raise ValueError(f"no body {body!r} in ch5.vision.bodies ({sorted(params['bodies'])})")
    return (body_arm(arm_params, {"offset_mm": [0.0] * 3, "rpy_deg": [0.0] * 3}),
            body_arm(arm_params, params["bodies"][body]))


def camera(params: dict[str, Any]) -> Camera:
    c = params["camera"]
    return Camera(width=int(c["width"]), height=int(c["height"]), focal=float(c["focal"]))


def sensor_settings(params: dict[str, Any]) -> SensorSettings:
    s = params["sensor"]
    return SensorSettings(rate=float(s["rate"]), delay=float(s["delay"]),
                          pixel_noise=float(s["pixel_noise"]),
                          marker_radius=float(s["marker_radius"]))


SENSOR_STREAMS = {"babble": 0, "loop": 1, "accuracy": 2}
"""Each use of the cameras draws its pixel noise from its own stream of the job's seed."""


def make_sensor(client: int, params: dict[str, Any], seed: int, use: str,
                markers: Mapping[str, tuple[int, int, int]] = MARKERS) -> StereoSensor:
    """The two eyes of ``ch5.vision`` in a PyBullet client, their pixel noise seeded by the
    job's ``seed`` and the ``use`` (:data:`SENSOR_STREAMS`)."""
    from redlearn.vision.icub_eyes import eyes_at

    return StereoSensor(client, camera(params), eyes_at(params["neck"]), markers,
                        sensor_settings(params),
                        np.random.default_rng([int(seed), 29, SENSOR_STREAMS[use]]))


# ----------------------------------------------------------------------------- babbling
def babble_goals(arm: ICubArm, babble: dict[str, Any], n: int, rng: np.random.Generator
                 ) -> np.ndarray:
    """n joint goals (rad) uniform in posture ± range (degrees), within the limits."""
    c = np.asarray(babble["posture_deg"], dtype=float)
    r = np.asarray(babble["range_deg"], dtype=float)
    goals = np.deg2rad(c + r * (2.0 * rng.random((n, c.size)) - 1.0))
    return np.clip(goals, arm.spec.lower, arm.spec.upper)


def collect(model_arm: ICubArm, real_arm: ICubArm, robot: dict, dt: float,
            params: dict[str, Any], duration: float, seed: int, progress: bool = False
            ) -> dict[str, np.ndarray]:
    """``duration`` s of babbling on the robot backend (the body ``real_arm``), watched by the
    eyes: one row per captured frame (``DATA_ARRAYS``: capture time, the encoders' q and q̇
    then, the triangulated markers (NaN: a miss), their true positions)."""
    from tqdm import tqdm

    from redlearn.sim.icub_backend import ICubPyBullet

    babble = params["babble"]
    rng = np.random.default_rng([int(seed), 290])
    hold = float(babble["hold"])
    n_goals = int(np.ceil(duration / hold)) + 1
    goals = babble_goals(model_arm, babble, n_goals, rng)
    q0 = np.deg2rad(np.asarray(babble["posture_deg"], dtype=float))
    gain, vmax = float(babble["gain"]), float(babble["max_speed"])
    rows: dict[str, list] = {k: [] for k in DATA_ARRAYS}
    points = ["fingertip", "elbow"]
    with ICubPyBullet(model_arm, "robot", robot, dt, q0, body_arm=real_arm) as sim:
        sim.settle(float(babble["settle"]))
        sensor = make_sensor(sim.cid, params, seed, "babble")
        n = int(round(duration / dt))
        for k in tqdm(range(n), desc="ch5 vision babbling", disable=not progress,
                      mininterval=1.0):
            t = k * dt
            q, qd = sim.state()
            if sensor.due(t):
                true = sim.point_positions(points)
                e = sensor.capture(t, dict(zip(points, true, strict=True)))
                for key, v in (("t", t), ("q", q), ("qd", qd),
                               ("raw_fingertip", e.positions["fingertip"]),
                               ("raw_elbow", e.positions["elbow"]),
                               ("true_fingertip", true[0]), ("true_elbow", true[1])):
                    rows[key].append(np.array(v, dtype=float))
            goal = goals[min(int(t // hold), n_goals - 1)]
            sim.step(np.clip(gain * (goal - q), -vmax, vmax))
    return {k: np.asarray(v, dtype=float) for k, v in rows.items()}


def save_data(path: str, data: dict[str, np.ndarray], meta: dict[str, Any]) -> None:
    tagged_npz.write(path, FORMAT, FORMAT_VERSION, meta, data)


def load_data(path: str) -> dict[str, np.ndarray]:
    _, arrays = tagged_npz.read(path, FORMAT, FORMAT_VERSION, f"{FORMAT} data file")
    missing = [k for k in DATA_ARRAYS if k not in arrays]
    if missing:
        raise ValueError(f"{path}: {FORMAT} data file lacks {missing}")
    return {k: np.asarray(arrays[k]) for k in DATA_ARRAYS}


# ----------------------------------------------------------------------------- the estimate
def filtered(t: np.ndarray, z: np.ndarray, dt: float, accel_std: float, meas_std: float
             ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The constant-velocity Kalman filter (no model of the arm) run at the control period
    over measurements ``z`` (n, 3; NaN: a miss) captured at times ``t``, each applied at its
    capture step, started at the first measurement (at rest, the velocity's variance 1 m²/s²):
    the (position, velocity) estimate at each frame from the first seen on (NaN before; the
    prediction at a miss), and which frames had a measurement. Offline the delay only
    postpones the learning, not the estimate."""
    ok = np.all(np.isfinite(z), axis=1)
    if not ok.any():
        raise ValueError("no frame saw the marker: nothing to filter")
    steps = np.rint(np.asarray(t) / dt).astype(int)
    first = int(np.argmax(ok))
    kf = DelayedKalman(constant_velocity(dt, accel_std, meas_std),
                       np.concatenate([z[first], np.zeros(3)]),
                       np.diag([meas_std ** 2] * 3 + [1.0] * 3), horizon=0)
    pos = np.full((len(t), 3), np.nan)
    vel = np.full((len(t), 3), np.nan)
    pos[first], vel[first] = kf.x[:3], kf.x[3:]  # the first measurement is the start
    k = steps[first]
    for i in range(first + 1, len(t)):
        while k < steps[i]:
            kf.predict()
            k += 1
        kf.update(z[i])  # a miss (NaN) changes nothing: the prediction
        pos[i], vel[i] = kf.x[:3], kf.x[3:]
    return pos, vel, ok


# ----------------------------------------------------------------------------- the estimate's error
def estimate_accuracy(params: dict[str, Any], depths: list[float], noises: list[float],
                      n_points: int, draws: int, seed: int) -> pd.DataFrame:
    """The triangulated estimate's error against the true position, against depth (m, along
    the eyes' forward axis from their midpoint) and pixel noise (px): ``n_points`` fingertip
    markers per depth, uniform over the central 60 % of the image at that depth, each rendered
    once and its detections perturbed ``draws`` times per noise level. Rows: depth, noise,
    point, draw, error (m; NaN: a miss)."""
    import pandas as pd
    import pybullet as p

    from redlearn.vision.triangulation import triangulate

    rng = np.random.default_rng([int(seed), 293])
    quiet = {**params, "sensor": {**params["sensor"], "pixel_noise": 0.0}}
    cid = p.connect(p.DIRECT)
    try:
        sensor = make_sensor(cid, quiet, seed, "accuracy", {"fingertip": MARKERS["fingertip"]})
        from redlearn.vision.icub_eyes import eyes_at

        eyes = eyes_at(params["neck"])
        left, right = eyes["left"], eyes["right"]
        mid = 0.5 * (left.eye + right.eye)
        fwd = left.forward / np.linalg.norm(left.forward)
        up = left.up / np.linalg.norm(left.up)
        side = np.cross(fwd, up)
        cam = camera(params)
        half_w, half_h = 0.5 * cam.width / cam.focal, 0.5 * cam.height / cam.focal
        sides = list(sensor.P)
        rows = []
        for depth in depths:
            for i in range(int(n_points)):
                a, b = 0.6 * (2.0 * rng.random(2) - 1.0)
                x = mid + depth * (fwd + a * half_w * side + b * half_h * up)
                pixels, _ = sensor.look({"fingertip": x})
                for noise in noises:
                    for k in range(int(draws)):
                        uvs = [pixels[s]["fingertip"] + (rng.normal(0.0, noise, 2) if noise > 0
                                                         else 0.0) for s in sides]
                        est = triangulate([sensor.P[s] for s in sides], uvs)
                        rows.append((float(depth), float(noise), i, k,
                                     float(np.linalg.norm(est - x))))
    finally:
        p.disconnect(cid)
    return pd.DataFrame(rows, columns=["depth", "pixel_noise", "point", "draw", "error"])


# ----------------------------------------------------------------------------- a camera frame
SNAPSHOT_FORMAT = "redlearn.results.ch5_vision_frame"


def save_snapshot(path: str, snapshot: dict[str, Any] | None) -> None:
    """Both eyes' images of a run with the detections and the reprojected estimate and truth
    (an empty file with ``has_frame`` false for a run without cameras)."""
    if snapshot is None:
        tagged_npz.write(path, SNAPSHOT_FORMAT, FORMAT_VERSION, {"has_frame": False}, {})
        return
    meta = {"has_frame": True, "t": float(snapshot["t"]),
            "sides": list(snapshot["images"])}
    arrays = {f"image_{s}": im for s, im in snapshot["images"].items()}
    for s in snapshot["images"]:
        arrays[f"detected_{s}"] = np.asarray(snapshot["pixels"][s]["fingertip"], dtype=float)
        arrays[f"estimate_{s}"] = np.asarray(snapshot["estimate"][s], dtype=float)
        arrays[f"truth_{s}"] = np.asarray(snapshot["truth"][s], dtype=float)
    tagged_npz.write(path, SNAPSHOT_FORMAT, FORMAT_VERSION, meta, arrays)


def load_snapshot(path: str) -> tuple[dict[str, Any], dict[str, np.ndarray]]:
    return tagged_npz.read(path, SNAPSHOT_FORMAT, FORMAT_VERSION, "chapter 5 vision frame")
