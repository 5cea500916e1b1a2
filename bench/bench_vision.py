"""Vision's cost (issue 29 §4): frames rendered and processed per second, PyBullet's CPU
renderer at iCub's 320×240, both eyes on chapter 5's board with two markers, and what the
estimate is worth: its error against the truth at several depths and pixel noises (no filter);
then the control loop's steps per second with vision in it: chapter 5's circle on the robot
backend closed on the cameras, against the same loop on the encoders in the same run.
Targets, chosen before measuring: >= 60 frames/s (both eyes at the 30 Hz camera rate in real
time, one core); the loop closed on vision >= 100 steps/s (real time at the 10 ms control
period, one core).

    .venv/bin/python bench/bench_vision.py [--frames 100] [--loop-seconds 4]
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import numpy as np
import pybullet as p
import yaml

from redlearn.vision.cameras import Camera
from redlearn.vision.icub_eyes import eyes_at
from redlearn.vision.sensor import SensorSettings, StereoSensor

ROOT = Path(__file__).resolve().parents[1]

TARGET_FPS = 60.0
TARGET_LOOP = 100.0  # steps/s


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=100, help="stereo captures timed")
    ap.add_argument("--loop-seconds", type=float, default=4.0,
                    help="seconds of the circle timed on each sensing")
    args = ap.parse_args()
    load0 = os.getloadavg()
    ch5 = yaml.safe_load((ROOT / "workflow/config/full.yaml").read_text())["ch5"]
    eyes = eyes_at(ch5["vision"]["neck"])  # the head turned to the board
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
    rates = {sensing: loop_rate(ch5, sensing, args.loop_seconds)
             for sensing in ("encoders", "vision")}
    for sensing, rate in rates.items():
        print(f"the circle on the robot backend, closed on {sensing}: {rate:7.0f} steps/s")
    print(f"vision costs {rates['encoders'] / rates['vision']:.1f}x the encoders' loop")
    print(f"target: >= {TARGET_FPS:.0f} frames/s: {'met' if fps >= TARGET_FPS else 'NOT met'}")
    print(f"target: the loop on vision >= {TARGET_LOOP:.0f} steps/s: "
          f"{'met' if rates['vision'] >= TARGET_LOOP else 'NOT met'}")
    print(f"load average (1, 5, 15 min) before: {' '.join(f'{v:.2f}' for v in load0)}, after: "
          f"{' '.join(f'{v:.2f}' for v in os.getloadavg())} (2 cores; other jobs slow this)")


def loop_rate(ch5: dict, sensing: str, seconds: float) -> float:
    """Steps per second of chapter 5's circle (exact model, the body with the hand off) on the
    robot backend closed on ``sensing``, settling and start-up excluded."""
    from redlearn.experiments.ch5 import vision, vision_loop

    model = vision.body_arm(ch5["arm"], {"offset_mm": [0.0] * 3, "rpy_deg": [0.0] * 3})
    real = vision.body_arm(ch5["arm"], ch5["vision"]["bodies"]["hand_off"])
    short = {**ch5["circle"], "duration": 0.5}
    tm = vision_loop.task_model(model, "analytic", None, 1.0)
    vision_loop.run(model, real, ch5["backends"]["robot"], ch5["dt"], short, ch5["board"],
                    ch5["vision"], sensing, tm, 0)  # start-up (the renderer, the kernels)
    timed = {**ch5["circle"], "duration": seconds + 0.5}
    t0 = time.perf_counter()
    vision_loop.run(model, real, ch5["backends"]["robot"], ch5["dt"], timed, ch5["board"],
                    ch5["vision"], sensing, tm, 0)
    t1 = time.perf_counter()
    vision_loop.run(model, real, ch5["backends"]["robot"], ch5["dt"], short, ch5["board"],
                    ch5["vision"], sensing, tm, 0)
    t2 = time.perf_counter()  # the short run's cost (settling, set-up) taken off
    return seconds / ch5["dt"] / ((t1 - t0) - (t2 - t1))


if __name__ == "__main__":
    main()
