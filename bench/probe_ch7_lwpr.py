"""Issue 28's first look: how far LWPR or XCSF, bootstrapped on random configurations, take the
reach test of :mod:`redlearn.experiments.ch7.reach` as the body grows (a probe, not the stage).

One model per hand: LWPR learns its position from the joints that move it (normalised by the
joint spans), XCSF its velocity ν = J q̇ (condition q within the limits, q̇ ~ U[-1, 1] rad/s,
as chapter 5's); all hands fed the same random bootstrap; after each budget, the median and 90th
percentile of the hands' final distances to 30 held-out goal pairs, and the share below 1 cm.

    .venv/bin/python bench/probe_ch7_lwpr.py --dof 17 --init-D 2 --budgets 3000 10000 30000
    .venv/bin/python bench/probe_ch7_lwpr.py --learner xcsf --max-pop 2000 --dof 10
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from redlearn.experiments.ch7.reach import goal_pairs, hand_columns, reach
from redlearn.learners.lwpr import LWPR
from redlearn.learners.xcsf import XCSF
from redlearn.robots.icub_body import BODIES, ICubBody


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dof", type=int, default=17, choices=sorted(BODIES))
    ap.add_argument("--init-D", type=float, default=2.0, help="LWPR init_D (normalised units)")
    ap.add_argument("--budgets", type=int, nargs="+", default=[3000, 10000, 30000])
    ap.add_argument("--goals", type=int, default=30)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--learner", choices=("lwpr", "xcsf"), default="lwpr")
    ap.add_argument("--max-pop", type=int, default=2000, help="XCSF population (micro)")
    args = ap.parse_args()
    body = ICubBody(args.dof)
    goals, _ = goal_pairs(body, np.random.default_rng(args.seed + 100), args.goals)
    q0 = 0.5 * (body.lower + body.upper)
    Q = body.random_configurations(np.random.default_rng(args.seed), max(args.budgets))
    cols = {h: hand_columns(body, h) for h in body.points}
    if args.learner == "lwpr":
        models = {h: LWPR(len(c), 3, norm_in=list(body.upper[c] - body.lower[c]),
                          init_D=args.init_D, update_D=True, init_alpha=1e4, w_gen=0.2,
                          penalty=1e-6, meta=False) for h, c in cols.items()}
        Y = {h: np.array([body.position(q, h) for q in Q]) for h in body.points}
    else:
        models = {h: XCSF(len(c), len(c), 3, seed=args.seed, z_low=body.lower[c],
                          z_high=body.upper[c], max_pop=args.max_pop, eps0=0.1, offset=0.0)
                  for h, c in cols.items()}
        Qd = np.random.default_rng(args.seed + 1).uniform(-1.0, 1.0, Q.shape)
        Y = {h: np.array([body.jacobian(q, h) @ qd for q, qd in zip(Q, Qd, strict=True)])
             for h in body.points}
    done, learn = 0, 0.0
    for b in sorted(args.budgets):
        t = time.perf_counter()
        for h, m in models.items():
            if args.learner == "lwpr":
                m.partial_fit(Q[done:b, cols[h]], Y[h][done:b])
            else:
                m.partial_fit(Q[done:b, cols[h]], Qd[done:b, cols[h]], Y[h][done:b])
        learn += time.perf_counter() - t
        done = b
        if args.learner == "lwpr":
            fns = {h: (lambda q, m=m: m.predict_J(q)[1]) for h, m in models.items()}
            rfs = "; ".join("/".join(map(str, m.n_rfs)) for m in models.values())
        else:
            fns = {h: (lambda q, m=m, c=c: m.predict_J(np.clip(q, body.lower[c], body.upper[c])))
                   for (h, m), c in zip(models.items(), cols.values(), strict=True)}
            rfs = "; ".join(f"{m.n_macro} macro" for m in models.values())
        err = np.array([list(reach(body, fns, g, q0).values()) for g in goals])
        print(f"dof {args.dof}, init_D {args.init_D:g}, {b} samples: learning {learn:.1f} s "
              f"(a first compilation included), {rfs}; final error median "
              f"{100 * np.median(err):.2f} cm, p90 {100 * np.percentile(err, 90):.2f} cm, "
              f"below 1 cm {np.mean(err < 0.01):.0%}", flush=True)


if __name__ == "__main__":
    main()
