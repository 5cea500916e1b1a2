"""Benchmark: SSGPR as chapter 4's forward-kinematics model (not in the thesis), against LWPR.

Accuracy and cost of the models :mod:`redlearn.experiments.ch4.ssgpr` bootstraps for §4.3 (the
choice of ``ch4.ssgpr.params.n_features`` rests on it). For each ``--features`` D, seed and
point (end effector, wrist): an SSGPR model (``--params``: the other keywords, default
full.yaml's ``ch4.ssgpr.params``) learns seed k's random bootstrap (the stream of
``data/<profile>/ch4/random/seed<k>.npz``: q ~ U[0, 2π]³, ξ = FK(q)) and, after each of
``--budgets`` samples, predicts the Jacobians of the seed's held-out configurations (the
``--test`` first of its test set), scored by the relative Jacobian error ‖Ĵ − J‖_F / ‖J‖_F
(mean over the configurations; J: Pinocchio's, ``AnalyticArm.jacobian``) and the velocity NMSE
of Fig 4.2 (Ĵ·q̇ against J·q̇, q̇ = 1 rad/s). Costs: the warm-up (buffer + marginal-likelihood
fit) and the whole bootstrap of the longest budget (what the rule ``ch4_ssgpr_model`` does for
one point), single ``update`` and ``predict_J`` calls on the trained model (µs, best of
``--repeat``). Beside it, unless ``--no-lwpr``: the LWPR readings of ``ch4.lwpr.readings``
(Table 4.1 as printed and raw) on the same streams, the same scores.

Then (unless ``--no-loop``) the loop of §4.3.3 (two tasks, projection method, exact RNEA, as
``bench_control.py``) with each seed's SSGPR models of ``--loop-budget`` samples learning on
(two ``predict_J`` and two ``update`` calls a step), against the analytic loop in the same run:
steps/s, best of ``--repeat`` runs of ``--loop-steps`` steps.

Targets, fixed before measuring: at the chosen D, the relative Jacobian error of both points
below 0.05 after ``ch4.lwpr.bootstrap_under`` (2,000) samples, and a model job (the longest
bootstrap, 50,000 samples) within 10 s; the learnt loop at >= 2,500 steps/s (the as_printed
LWPR loop's target in ``bench_control.py``).

    OMP_NUM_THREADS=1 .venv/bin/python bench/bench_ch4_ssgpr.py [--features 50 100 200 300 500]
        [--budgets 1000 2000 5000 10000 50000] [--seeds 0 1 2] [--test 2000] [--repeat 3]
        [--no-lwpr] [--no-loop] [--loop-budget 50000] [--loop-steps 3000]
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
import time
from pathlib import Path

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402
import yaml  # noqa: E402

from redlearn.experiments.ch4 import data as ch4_data  # noqa: E402
from redlearn.experiments.ch4 import lwpr as ch4_lwpr  # noqa: E402
from redlearn.experiments.ch4 import ssgpr as ch4_ssgpr  # noqa: E402
from redlearn.robots import analytic_arm, planar_arm  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
FRAMES = ("ee", "wrist")
TARGET_JERR = 0.05
TARGET_JOB_S = 10.0
TARGET_LOOP = 2_500.0


def best_us(fn, args: list, repeat: int) -> float:
    best = np.inf
    for _ in range(max(repeat, 1)):
        t0 = time.perf_counter()
        for a in args:
            fn(*a)
        best = min(best, (time.perf_counter() - t0) / len(args))
    return 1e6 * best


def scores(model, Qt: np.ndarray, Jt: np.ndarray) -> tuple[float, float]:
    _, J_hat = model.predict_J(Qt)
    return (float(ch4_ssgpr.jacobian_error(J_hat, Jt).mean()),
            ch4_lwpr.velocity_nmse(model, Qt, Jt, J_hat=J_hat))


def timed(gen):
    """(seconds spent in the generator so far, item) for each item of ``gen``."""
    spent = 0.0
    while True:
        t0 = time.perf_counter()
        try:
            item = next(gen)
        except StopIteration:
            return
        spent += time.perf_counter() - t0
        yield spent, item


def ssgpr_rows(analytic, data, frame: str, D: int, params: dict, budgets: list[int], seed: int,
               args) -> tuple[list[dict], object]:
    Qt, _, Jt = data.test(frame, args.test)
    rows, model = [], None
    for t, (n, model) in timed(ch4_ssgpr.bootstrap_models(
            analytic, frame, {**params, "n_features": D}, budgets, seed, data)):
        jerr, nm = scores(model, Qt, Jt)
        rows.append({"learner": "ssgpr", "D": D, "seed": seed, "frame": frame, "n": n,
                     "jac_rel_err": jerr, "nmse_vel": nm, "bootstrap_s": t})
    return rows, model


def lwpr_rows(analytic, data, frame: str, reading: str, params: dict, budgets: list[int],
              seed: int, args) -> list[dict]:
    Qt, _, Jt = data.test(frame, args.test)
    rows = []
    for t, (n, model) in timed(ch4_lwpr.bootstrap_models(analytic, frame, params, budgets,
                                                         seed, data)):
        jerr, nm = scores(model, Qt, Jt)
        rows.append({"learner": reading, "D": None, "seed": seed, "frame": frame, "n": n,
                     "jac_rel_err": jerr, "nmse_vel": nm, "bootstrap_s": t,
                     "rfs": float(np.mean(model.n_rfs))})
    return rows


def loop_rates(args, cfg: dict, params: dict, D: int) -> dict:
    """Steps/s of §4.3.3's loop: analytic, and each seed's SSGPR models learning on."""
    import sys

    sys.path.insert(0, str(Path(__file__).parent))
    from bench_control import timed_loop  # the over-constrained loop of bench_control.py

    from redlearn.experiments.ch4.cases import _task1_start

    arm, analytic = planar_arm(cfg["robot"]), analytic_arm(cfg["robot"])
    _, q0 = _task1_start(analytic, cfg["ch4"]["over"])
    timed_loop(arm, analytic, q0, 200)
    out = {"analytic": max(timed_loop(arm, analytic, q0, args.loop_steps)[0]
                           for _ in range(args.repeat))}
    with tempfile.TemporaryDirectory(prefix="bench_ch4_ssgpr_") as tmp:
        for seed in args.seeds:
            data = ch4_data.make_random_data(analytic, seed, args.loop_budget, 0)
            paths = {}
            for f in FRAMES:
                ((_, m),) = ch4_ssgpr.bootstrap_models(
                    analytic, f, {**params, "n_features": D}, [args.loop_budget], seed, data)
                paths[f] = str(Path(tmp) / f"{f}.npz")
                m.save(paths[f])
            factory = ch4_ssgpr.ssgpr_factory(paths, learn=True)
            timed_loop(arm, analytic, q0, 100, factory())
            runs = [timed_loop(arm, analytic, q0, args.loop_steps, factory())
                    for _ in range(args.repeat)]
            out[f"ssgpr_seed{seed}"] = max(v for v, _ in runs)
            out[f"ssgpr_seed{seed}_task_errors"] = [float(e[-1]) for e in runs[0][1].errors]
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--features", type=int, nargs="+", default=[50, 100, 200, 300, 500])
    ap.add_argument("--budgets", type=int, nargs="+", default=[1000, 2000, 5000, 10000, 50000])
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    ap.add_argument("--test", type=int, default=2000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--params", type=json.loads, default=None,
                    help="SSGPR keywords as JSON (default: full.yaml's ch4.ssgpr.params)")
    ap.add_argument("--no-lwpr", action="store_true")
    ap.add_argument("--no-loop", action="store_true")
    ap.add_argument("--loop-features", type=int, default=None,
                    help="D of the loop's models (default: full.yaml's)")
    ap.add_argument("--loop-budget", type=int, default=50000)
    ap.add_argument("--loop-steps", type=int, default=3000)
    ap.add_argument("--csv", type=Path, default=None, help="write the accuracy rows here")
    args = ap.parse_args()

    import pandas as pd

    cfg = yaml.safe_load((ROOT / "workflow/config/full.yaml").read_text(encoding="utf-8"))
    params = dict(args.params if args.params is not None else cfg["ch4"]["ssgpr"]["params"])
    params.pop("n_features", None)
    analytic = analytic_arm(cfg["robot"])
    print(f"load average {os.getloadavg()[0]:.2f}; SSGPR {params}")
    # compile (or load the cache of) the kernels before timing anything
    warm = ch4_ssgpr.make_ssgpr({**params, "n_features": 10, "warmup": 0, "length_scale": 1.0,
                                 "signal_std": 1.0, "noise_std": 0.1}, 0)
    warm.partial_fit(np.zeros((2, 3)), np.zeros((2, 2)))
    warm.update(np.zeros(3), np.zeros(2))
    warm.predict_J(np.zeros(3))
    warm.predict_J(np.zeros((2, 3)))

    rows, calls = [], []
    n_max = max(args.budgets)
    for seed in args.seeds:
        data = ch4_data.make_random_data(analytic, seed, n_max, args.test)
        for frame in FRAMES:
            Qt, Xt, _ = data.test(frame, args.test)
            pairs = [(np.ascontiguousarray(q), np.ascontiguousarray(x))
                     for q, x in zip(Qt[:1000], Xt[:1000], strict=True)]
            for D in args.features:
                r, model = ssgpr_rows(analytic, data, frame, D, params, args.budgets, seed, args)
                rows += r
                if seed == args.seeds[0]:
                    calls.append({"D": D, "frame": frame,
                                  "predict_J_us": best_us(model.predict_J,
                                                          [(q,) for q, _ in pairs], args.repeat),
                                  "update_us": best_us(model.update, pairs, args.repeat)})
                print(f"seed {seed} {frame} D {D}: " + ", ".join(
                    f"n {x['n']} err {x['jac_rel_err']:.4f}" for x in r)
                    + f"; bootstrap {r[-1]['bootstrap_s']:.2f} s", flush=True)
            if not args.no_lwpr:
                for reading, rd in cfg["ch4"]["lwpr"]["readings"].items():
                    p = {**cfg["ch4"]["lwpr"]["params"], **rd["params"]}
                    rows += lwpr_rows(analytic, data, frame, reading, p, args.budgets, seed, args)
    df = pd.DataFrame(rows)
    if args.csv:
        df.to_csv(args.csv, index=False)
    key = df.D.fillna(-1).astype(int)
    df = df.assign(model=np.where(key < 0, df.learner, "ssgpr_D" + key.astype(str)))
    print("\nrelative Jacobian error, mean over seeds (± std) of the mean over held-out q")
    for frame in FRAMES:
        sub = df[df.frame == frame]
        tab = sub.groupby(["model", "n"]).jac_rel_err.agg(["mean", "std"]).unstack("n")
        print(f"\n{frame}:")
        cols = tab["mean"].columns
        for name, row in tab.iterrows():
            print(f"  {name:>14}: " + "  ".join(
                f"{row[('mean', c)]:.4f}±{row[('std', c)]:.4f}" for c in cols))
        print("  " + " " * 16 + "  ".join(f"{f'n={c}':>13}" for c in cols))
    print("\nvelocity NMSE (Fig 4.2's score), mean over seeds and points")
    print(df.groupby(["model", "n"]).nmse_vel.mean().unstack("n").to_string(float_format="%.2e"))
    boot = df[df.n == n_max].groupby("model").bootstrap_s.mean()
    print(f"\nbootstrap of one point on {n_max} samples (s, mean):")
    print(boot.to_string(float_format="%.2f"))
    print("\nsingle calls on the trained models (µs, best of repeats, first seed):")
    print(pd.DataFrame(calls).to_string(index=False, float_format="%.1f"))
    D_cfg = args.loop_features or cfg["ch4"]["ssgpr"]["params"]["n_features"]
    n_under = cfg["ch4"]["lwpr"]["bootstrap_under"]
    at = df[(df.D == D_cfg) & (df.n == n_under)]
    if len(at):
        worst = at.groupby("frame").jac_rel_err.mean().max()
        print(f"\ntarget 1: D {D_cfg}, {n_under} samples: worst point's error {worst:.4f} "
              f"{'<' if worst < TARGET_JERR else '>='} {TARGET_JERR}")
    job = df[(df.D == D_cfg) & (df.n == n_max)].bootstrap_s.mean()
    if np.isfinite(job):
        print(f"target 2: D {D_cfg}, one point's bootstrap of {n_max} samples {job:.2f} s "
              f"{'<=' if job <= TARGET_JOB_S else '>'} {TARGET_JOB_S} s")
    if not args.no_loop:
        rates = loop_rates(args, cfg, params, D_cfg)
        print(f"\n§4.3.3 loop, {args.loop_steps} steps, best of {args.repeat} "
              f"(SSGPR D {D_cfg}, {args.loop_budget} bootstrap samples, learning on):")
        for k, v in rates.items():
            print(f"  {k}: " + (f"{v:,.0f} steps/s" if isinstance(v, float) else
                                ", ".join(f"{e:.4f} m" for e in v)))
        worst = min(v for k, v in rates.items() if k.startswith("ssgpr") and
                    isinstance(v, float))
        print(f"target 3: learnt loop {worst:,.0f} steps/s "
              f"{'>=' if worst >= TARGET_LOOP else '<'} {TARGET_LOOP:,.0f}")


if __name__ == "__main__":
    main()
