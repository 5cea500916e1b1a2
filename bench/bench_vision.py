"""Vision's cost (issue 29 §4): frames rendered and processed per second, PyBullet's CPU
renderer at iCub's 320×240, both eyes on chapter 5's board with two markers, and what the
estimate is worth: its error against the truth at several depths and pixel noises (no filter).
Target, chosen before measuring: >= 60 frames/s (both eyes at the 30 Hz camera rate in real
time, one core).

    .venv/bin/python bench/bench_vision.py [--frames 100]
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np
import pybullet as p

from redlearn.robots.icub_body import ICubBody
from redlearn.vision.cameras import Camera
from redlearn.vision.icub_eyes import ICubEyes
from redlearn.vision.sensor import SensorSettings, StereoSensor

TARGET_FPS = 60.0
HEAD = {"neck_pitch": -0.6, "neck_yaw": 0.4}  # the head turned to the board (rad)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=100, help="stereo captures timed")
    args = ap.parse_args()
    load0 = os.getloadavg()
    body = ICubBody(20)
    q = np.zeros(body.n)
    for joint, angle in HEAD.items():
        q[body.joints.index(joint)] = angle
    head = body.pose(q, "head")
    eyes = ICubEyes().poses(head.position, head.rotation)
    centre = np.array([-0.26, -0.15, 0.05])  # chapter 5's key 5, 2 cm off the board
    for noise in (0.0, 0.5, 1.0):
        cid = p.connect(p.DIRECT)
        sensor = StereoSensor(cid, Camera(), eyes, {"fingertip": (255, 0, 0),
                                                    "elbow": (0, 200, 0)},
                              SensorSettings(pixel_noise=noise), np.random.default_rng(0))
        rng = np.random.default_rng(1)
        errors, depths = [], []
        t0 = time.perf_counter()
        for k in range(args.frames):
            x = centre + rng.uniform(-0.08, 0.08, 3) * [0.5, 1.0, 1.0]
            e = sensor.capture(k / 30.0, {"fingertip": x, "elbow": x + [0.0, 0.0, -0.3]})
            errors.append(np.linalg.norm(e.positions["fingertip"] - x))
            depths.append(np.linalg.norm(x - eyes["left"].eye))
        elapsed = time.perf_counter() - t0
        p.disconnect(cid)
        errors = np.array(errors)
        found = np.isfinite(errors)
        print(f"pixel noise {noise:.1f} px: {sensor.frames / elapsed:6.0f} frames/s; fingertip "
              f"found {found.mean():.0%}, error median {1e3 * np.median(errors[found]):.2f} mm, "
              f"p90 {1e3 * np.percentile(errors[found], 90):.2f} mm at depths "
              f"{min(depths):.2f}-{max(depths):.2f} m")
    fps = sensor.frames / elapsed
    print(f"target: >= {TARGET_FPS:.0f} frames/s: {'met' if fps >= TARGET_FPS else 'NOT met'}")
    print(f"load average (1, 5, 15 min) before: {' '.join(f'{v:.2f}' for v in load0)}, after: "
          f"{' '.join(f'{v:.2f}' for v in os.getloadavg())} (2 cores; other jobs slow this)")


if __name__ == "__main__":
    main()
