"""Issue 28's scaling grid, run outside the pipeline until the ``ch7`` stage (with its claims
and notebook) lands: every (body, learner, exploration, seed) of :mod:`redlearn.experiments.ch7.
scaling`, then ``scaling.csv``, the samples to the criterion and the figure.

The defaults are the grid of docs/ch7.md (bodies of 4, 10 and 17 joints, five (learner,
exploration) pairs, 3 seeds, budgets 1,000-30,000, 50 goal pairs, 100 held-out
configurations; ~630 s of one core); ``--small`` is a one-minute version.

    .venv/bin/python bench/probe_ch7_scaling.py --out results/ch7_probe [--small]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from redlearn.experiments.ch7.scaling import ScalingRun, run_scaling
from redlearn.experiments.ch7.scaling_figure import summarise

LWPR = dict(init_D=2.0, update_D=True, init_alpha=1e4, w_gen=0.2, penalty=1e-6, meta=False)
XCSF = dict(max_pop=2000, eps0=0.1, offset=0.0)  # offset 0 as chapter 5's: ν = J q̇
RUNS = (("lwpr", "random"), ("lwpr_composed", "random"), ("lwpr_composed", "babbling"),
        ("lwpr_composed", "progress"), ("xcsf", "random"))
CRITERION = {"column": "median_error_m", "op": "<=", "threshold": 0.01}  # the issue's


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, required=True, help="folder of the outputs")
    ap.add_argument("--small", action="store_true", help="4 and 10 joints, 2 runs, 1 seed")
    args = ap.parse_args()
    if args.small:
        dofs, runs, seeds, budgets, goals, configs = (4, 10), RUNS[::2][:2], (0,), (300, 1000), \
            10, 20
    else:
        dofs, runs, seeds, budgets, goals, configs = (4, 10, 17), RUNS, (0, 1, 2), \
            (1000, 3000, 10000, 30000), 50, 100
    (args.out / "runs").mkdir(parents=True, exist_ok=True)
    paths = []
    for dof in dofs:
        for learner, exploration in runs:
            for seed in seeds:
                t = time.perf_counter()
                rows = run_scaling(ScalingRun(dof, learner, exploration, seed, budgets,
                                              XCSF if learner == "xcsf" else LWPR,
                                              n_goals=goals, n_jacobian=configs))
                paths.append(args.out / "runs" / f"dof{dof}_{learner}_{exploration}_seed{seed}.csv")
                rows.to_csv(paths[-1], index=False)
                print(f"{paths[-1].name}: {time.perf_counter() - t:.1f} s", flush=True)
    rows = summarise([str(p) for p in paths], CRITERION, args.out / "scaling.csv",
                     args.out / "scaling_criterion.csv", args.out / "scaling")
    print(f"{len(rows)} rows: {args.out / 'scaling.csv'}, {args.out / 'scaling.png'}")


if __name__ == "__main__":
    main()
