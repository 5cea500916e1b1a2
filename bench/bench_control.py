"""Benchmark: control steps per second of the analytic loop (Algorithm 3) in PyBullet.

Runs the over-constrained case of §4.3.3 (two tasks, projection method, exact RNEA) on one
core, and, in the same process, the bare simulator (torques in, state out) as a baseline, then
times each stage of a step in isolation to show where the time goes.

    .venv/bin/python bench/bench_control.py [--steps 20000]
"""

from __future__ import annotations

import argparse
import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from redlearn.control import (  # noqa: E402
    AnalyticDynamics,
    AnalyticTaskModel,
    ControlLoop,
    FixedGoal,
    Task,
    TaskController,
    linalg,
)
from redlearn.robots import AnalyticArm, thesis_arm  # noqa: E402
from redlearn.sim import PyBulletArm  # noqa: E402


def make_loop(analytic: AnalyticArm, sim: PyBulletArm) -> ControlLoop:
    t1 = Task("ee", AnalyticTaskModel(analytic, "ee"), FixedGoal([0.2, 0.5]), TaskController(2))
    t2 = Task("wrist", AnalyticTaskModel(analytic, "wrist"), FixedGoal([0.45, 0.25]),
              TaskController(2))
    return ControlLoop(sim, [t1, t2], AnalyticDynamics(analytic), record_frames=("elbow",))


def per_call(fn, n: int) -> float:
    """Seconds per call of fn over n calls."""
    t0 = time.perf_counter()
    for _ in range(n):
        fn()
    return (time.perf_counter() - t0) / n


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=20000)
    args = ap.parse_args()
    arm = thesis_arm()
    analytic = AnalyticArm(arm)
    q0 = np.array([-0.3, 0.6, 0.6])

    # warm-up (numba compilation, caches)
    with PyBulletArm(arm, q0=q0) as sim:
        make_loop(analytic, sim).run(1.0)

    with PyBulletArm(arm, q0=q0) as sim:
        tau = analytic.inverse_dynamics(q0, np.zeros(3), np.zeros(3))
        t0 = time.perf_counter()
        for _ in range(args.steps):
            sim.step(tau)
            sim.state()
        base = args.steps / (time.perf_counter() - t0)

    with PyBulletArm(arm, q0=q0) as sim:
        loop = make_loop(analytic, sim)
        t0 = time.perf_counter()
        loop.run(args.steps * sim.dt)
        full = args.steps / (time.perf_counter() - t0)

        # where the time goes: each stage of one step, in isolation, at a typical state
        n = 5000
        q, qd = sim.state()
        J1 = analytic.jacobian(q, "ee")
        J2 = analytic.jacobian(q, "wrist")
        nu = np.array([0.1, -0.1])
        ctrl = loop.tasks[0].controller
        ref = loop.tasks[0].goal.reference(np.zeros(2), 0.0)

        def kin() -> None:
            analytic._q_kin = None  # force recomputation, as a new q does
            loop.tasks[0].model.predict(q)
            loop.tasks[1].model.predict(q)

        stages = {
            "simulator step (PyBullet)": per_call(lambda: sim.step(tau), n),
            "read state (q, q̇)": per_call(sim.state, n),
            "read task positions": per_call(lambda: sim.frame_positions(loop.frames), n),
            "task models ξ, J (Pinocchio)": per_call(kin, n),
            "task controllers (Eq. 3.6)": 2 * per_call(lambda: ctrl.command(ref, J1[:, 0]), n),
            "inversion (Eq. 3.7, numba SVD)": per_call(
                lambda: linalg.prioritized(J1, nu, J2, nu, 1e-6, 0.0), n),
            "inverse dynamics (RNEA)": per_call(
                lambda: analytic.inverse_dynamics(q, qd, qd), n),
        }
    step_time = 1.0 / full
    print(f"analytic control loop (Algorithm 3, 2 tasks, PyBullet): {full:10.0f} steps/s")
    print(f"bare PyBullet step + state read (baseline):            {base:10.0f} steps/s")
    print(f"ratio loop / baseline: {full / base:.2f}   (target: loop > 5000 steps/s: "
          f"{'met' if full > 5000 else 'NOT met'})")
    print("\nwhere the time goes (each stage timed alone, µs per step and share of a step):")
    total = 0.0
    for name, sec in stages.items():
        total += sec
        print(f"  {name:34s} {sec * 1e6:7.1f} µs  {100 * sec / step_time:5.1f} %")
    print(f"  {'loop bookkeeping (rest)':34s} {(step_time - total) * 1e6:7.1f} µs  "
          f"{100 * (step_time - total) / step_time:5.1f} %")


if __name__ == "__main__":
    main()
