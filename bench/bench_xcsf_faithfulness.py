"""Benchmark: the XCSF port against the Java XCSF on the thesis' kinematics setting.

Runs the protocol of :mod:`redlearn.learners.xcsf.protocol` (the one the Java XCSF was run on
for SPEC.md: 3-link arm, z = q/2π, x = q̇, y = ν, ε₀ 0.1, 350 micro-classifiers, compaction
type 1 from 100,000 of 150,000 iterations) for 20 seeds and prints our table beside the Java
one, with ratios, and the learning speed.

    .venv/bin/python bench/bench_xcsf_faithfulness.py [--runs 20] [--jobs 1] [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("NUMBA_NUM_THREADS", "1")

from concurrent.futures import ProcessPoolExecutor  # noqa: E402

from redlearn.learners.xcsf import protocol as proto  # noqa: E402


def _run(seed: int) -> proto.RunResult:
    return proto.run(seed)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=20)
    ap.add_argument("--jobs", type=int, default=1, help="processes (1 = the timing is clean)")
    ap.add_argument("--first-seed", type=int, default=0)
    ap.add_argument("--json", help="also write the summary here")
    args = ap.parse_args()

    proto.run(10_000, iterations=2_000, compaction_start=1_000, checkpoints=(1_000, 2_000))
    seeds = list(range(args.first_seed, args.first_seed + args.runs))
    t0 = time.perf_counter()
    if args.jobs > 1:
        with ProcessPoolExecutor(args.jobs) as ex:
            results = list(ex.map(_run, seeds))
    else:
        results = [_run(s) for s in seeds]
    wall = time.perf_counter() - t0
    summary = proto.summarise(results)
    print(f"XCSF faithfulness: {args.runs} runs x 150,000 iterations ({wall:.1f} s wall)\n")
    print(proto.table(summary))
    speed = summary["iter_per_s"]
    print(
        f"\nspeed: ours {speed:,.0f} iterations/s (learning only, one core), "
        f"Java ~{proto.JAVA_ITER_PER_S:,.0f}; ratio {speed / proto.JAVA_ITER_PER_S:.2f}"
    )
    print(f"predicting zero: MAE {proto.ZERO_MAE}, Jacobian error 1.0")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump({"summary": summary, "runs": [r.__dict__ for r in results]}, fh, indent=1,
                      default=str)  # fmt: skip


if __name__ == "__main__":
    main()
