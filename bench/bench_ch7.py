"""Chapter 7's reach loop at 17 joints (issue 28 §6): steps/s with learnt models, and where the
time goes. Target, chosen before measuring: >= 1,000 steps/s with LWPR models of both hands.

The loop of :func:`redlearn.experiments.ch7.reach.reach` (both hands' tasks, then the posture
task, through the k-task projection; measured positions; kinematic simulation), with the
analytic models and with LWPR models bootstrapped on ``--samples`` random configurations
(init_D 2, as docs/ch7.md's probe). The parts are timed in a copy of the loop that does the
same calls: the models' Jacobians, the measured positions (Pinocchio), the projection.

With ``--backend simulator`` or ``robot`` the loop drives the body on PyBullet instead
(:class:`~redlearn.experiments.ch7.plants.PyBulletPlant`, the full profile's
``ch7.backends``: 10 physics substeps per control step); the same target, per control step,
and the share of the plant's step (the physics and its motors) in it.

    .venv/bin/python bench/bench_ch7.py [--dof 17] [--samples 10000] [--steps 3000]
                                        [--backend kinematic|simulator|robot]
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np

from redlearn.control.linalg import prioritized_stack
from redlearn.experiments.ch7.exploration import hand_streams, random_bootstrap
from redlearn.experiments.ch7.hand_models import make_hand_model
from redlearn.experiments.ch7.reach import (
    ReachSettings,
    exact_models,
    goal_pairs,
    hand_columns,
    reach,
)
from redlearn.robots.icub_body import BODIES, ICubBody

TARGET_STEPS_PER_S = 1_000.0
LWPR = dict(init_D=2.0, update_D=True, init_alpha=1e4, w_gen=0.2, penalty=1e-6, meta=False)


def parts(body: ICubBody, models, goals, q0, steps: int) -> dict[str, float]:
    """Seconds per step of each part of the reach loop, the same calls as ``reach``."""
    hands = body.points
    cols = {h: hand_columns(body, h) for h in hands}
    dims = np.array([3] * len(hands) + [body.n])
    mid = 0.5 * (body.lower + body.upper)
    q = np.array(q0, dtype=float)
    spent = {"models' Jacobians": 0.0, "measured positions": 0.0, "projection": 0.0}
    for _ in range(steps):
        J = np.zeros((dims.sum(), body.n))
        nu = np.empty(dims.sum())
        t0 = time.perf_counter()
        for i, h in enumerate(hands):
            J[3 * i:3 * i + 3, cols[h]] = models[h](q[cols[h]])
        t1 = time.perf_counter()
        for i, h in enumerate(hands):
            nu[3 * i:3 * i + 3] = 5.0 * (goals[h] - body.position(q, h))
        t2 = time.perf_counter()
        J[3 * len(hands):] = np.eye(body.n)
        nu[3 * len(hands):] = 0.5 * (mid - q)
        qd = np.clip(prioritized_stack(J, nu, dims), -2.0, 2.0)
        q = np.clip(q + 0.01 * qd, body.lower, body.upper)
        t3 = time.perf_counter()
        spent["models' Jacobians"] += t1 - t0
        spent["measured positions"] += t2 - t1
        spent["projection"] += t3 - t2
    return {k: v / steps for k, v in spent.items()}


def on_backend(name: str, body: ICubBody, models, goals, q0, settings: ReachSettings,
               args) -> float:
    """Steps/s of the reach on a PyBullet backend (best of ``--repeat``), and the plant's
    share of a step."""
    from pathlib import Path

    import yaml

    from redlearn.experiments.ch7.plants import PyBulletPlant

    config = Path(__file__).resolve().parents[1] / "workflow/config/full.yaml"
    params = dict(yaml.safe_load(config.read_text())["ch7"]["backends"][args.backend])
    settle = float(params.pop("settle"))
    best, plant_share = np.inf, 0.0
    for _ in range(args.repeat):
        with PyBulletPlant(body, args.backend, params, settings.dt, q0, settle) as plant:
            spent = [0.0]
            step = plant.step

            def timed(qd, step=step, spent=spent):
                t = time.perf_counter()
                step(qd)
                spent[0] += time.perf_counter() - t

            plant.step = timed
            t = time.perf_counter()
            reach(body, models, goals, q0, settings, plant=plant)
            elapsed = time.perf_counter() - t
        if elapsed < best:
            best, plant_share = elapsed, spent[0] / elapsed
    print(f"  {name:9s} {args.steps / best:8.0f} steps/s on {args.backend}, the plant's step "
          f"(physics, motors) {100 * plant_share:.0f} %")
    return args.steps / best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dof", type=int, default=17, choices=sorted(BODIES))
    ap.add_argument("--samples", type=int, default=10_000, help="LWPR bootstrap samples")
    ap.add_argument("--steps", type=int, default=3_000, help="loop steps timed per model")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--backend", default="kinematic", choices=["kinematic", "simulator", "robot"])
    args = ap.parse_args()
    load0 = os.getloadavg()
    body = ICubBody(args.dof)
    rng = np.random.default_rng(0)
    Q, Qd = random_bootstrap(body, rng, args.samples)
    learnt = {}
    for i, (hand, stream) in enumerate(hand_streams(body, Q, Qd).items()):
        cols = hand_columns(body, hand)
        m = make_hand_model("lwpr", body.lower[cols], body.upper[cols], LWPR, i)
        m.learn(*stream)
        learnt[hand] = m
    goals = goal_pairs(body, np.random.default_rng(1), 1)[0][0]
    q0 = 0.5 * (body.lower + body.upper)
    settings = ReachSettings(duration=args.steps * ReachSettings().dt)
    print(f"chapter 7 reach loop, {args.dof} joints, hands {', '.join(body.points)}; LWPR "
          f"models of {args.samples} random samples ("
          f"{', '.join(str(m.size) for m in learnt.values())} receptive fields)")
    results = {}
    for name, models in (("analytic", exact_models(body)),
                         ("lwpr", {h: m.jacobian for h, m in learnt.items()})):
        reach(body, models, goals, q0, ReachSettings(duration=0.05))  # warm-up
        if args.backend != "kinematic":
            results[name] = on_backend(name, body, models, goals, q0, settings, args)
            continue
        best = np.inf
        for _ in range(args.repeat):
            t = time.perf_counter()
            reach(body, models, goals, q0, settings)
            best = min(best, time.perf_counter() - t)
        results[name] = args.steps / best
        share = parts(body, models, goals, q0, min(args.steps, 1000))
        total = sum(share.values())
        print(f"  {name:9s} {results[name]:8.0f} steps/s")
        for part, s in share.items():
            print(f"      {part:22s} {1e6 * s:7.1f} µs  {100 * s / total:5.1f} %")
    ok = results["lwpr"] >= TARGET_STEPS_PER_S
    print(f"target: {args.dof}-joint loop with LWPR models >= {TARGET_STEPS_PER_S:.0f} steps/s: "
          f"{'met' if ok else 'NOT met'}")
    print(f"load average (1, 5, 15 min) before: {' '.join(f'{v:.2f}' for v in load0)}, after: "
          f"{' '.join(f'{v:.2f}' for v in os.getloadavg())} (2 cores; other jobs slow this)")


if __name__ == "__main__":
    main()
