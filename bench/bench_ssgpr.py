"""Benchmark: SSGPR (I-SSGPR) on chapter 6's inverse dynamics, against LWPR on the same stream.

Workload: Fig 6.1's protocol for the thesis 3-DOF arm (lengths 0.5, 0.4, 0.2 m, masses 1.0,
0.8, 0.2 kg, g = 9.81): ``ch6_states.trial_states(analytic, seed, 15000, 1000, 10, 200)``, i.e.
15,000 i.i.d. training states x = (q ∈ [0, 2π]³, q̇ ∈ ±10³, q̈ ∈ ±200³) → τ (3 torques, RNEA)
and 1,000 held-out states. Accuracy: held-out NMSE per torque (MSE / variance of τ_j on the
held-out set). One core (OMP/OpenBLAS/numba threads set to 1 before numpy loads); numba is
warmed up first; the load average is printed (2 cores, other jobs slow this).

For each ``--features`` D and ``--encoding`` (``raw``: the defaults, ``SSGPR(9, 3,
n_features=D)``; ``sincos``: ``angle_dims=(0, 1, 2)``):

* fit: a fresh model learns the 15,000 samples by ``partial_fit`` (warm-up buffer, marginal
  likelihood fit on it, then the RLS) and predicts the 1,000 held-out states in one batch:
  wall time of the whole, of the warm-up (buffer + fit) alone, and the NMSE;
* single calls on the trained model (as a control loop makes them): ``predict`` and
  ``predict_J`` calls/s on held-out states, ``update`` calls/s on held-out samples (last: it
  changes the model), and one control step = one ``predict`` + one ``update``, in µs.

Baseline in the same run: LWPR with Table 6.1's parameters (``make_lwpr(id_params(p, 3),
n_in=9, n_out=3)``, p = norm_in (2π, 10, 200), init_D 0.1, update_D, init_alpha 1e4, w_gen
0.5, penalty 1e-6) on the same stream: fit time, NMSE, the same single-call rates; ratios
SSGPR / LWPR are printed.

Targets, fixed before measuring:

1. the defaults, ``SSGPR(9, 3)`` on the raw inputs: held-out NMSE ≤ 0.05 on τ1 and τ2 and
   ≤ 0.5 on τ3 after the 15,000 samples, and fit + predict within 60 s;
2. the same accuracy bound for ``encoding="sincos"`` at the default D;
3. the chapter 6 control loop at ≥ 2,000 steps/s leaves ≈ 400 µs for the learner: at the
   default D, one ``predict`` + one ``update`` single call ≤ 400 µs. The report also names
   the largest measured D that fits the 400 µs.

    OMP_NUM_THREADS=1 .venv/bin/python bench/bench_ssgpr.py [--features 200 300 500 700 1000]
        [--encoding raw sincos] [--samples 15000] [--test 1000] [--calls 2000] [--seed 0]
        [--repeat 3] [--no-lwpr]

Single-call figures are the best of ``--repeat`` runs and include the Python call; the fit is
timed once per configuration (it is deterministic; its time includes the O(n³) marginal-
likelihood fit on the first 1,000 samples).
"""

from __future__ import annotations

import argparse
import copy
import math
import os
import time

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

from redlearn.learners.ssgpr import SSGPR  # noqa: E402

TABLE_6_1 = {"norm_in": [2 * math.pi, 10.0, 200.0], "init_D": 0.1, "update_D": True,
             "init_alpha": 10000.0, "w_gen": 0.5, "penalty": 1e-6}
TARGET_NMSE = np.array([0.05, 0.05, 0.5])
TARGET_FIT_S = 60.0
BUDGET_STEP_US = 400.0
DEFAULT_D = SSGPR(9, 3).n_features


def stream(seed: int, n: int, n_test: int):
    from redlearn.experiments.ch6 import states as ch6_states
    from redlearn.robots.analytic import AnalyticArm
    from redlearn.robots.planar_arm import PlanarArm

    arm = PlanarArm((0.5, 0.4, 0.2), (1.0, 0.8, 0.2), 9.81)
    return ch6_states.trial_states(AnalyticArm(arm), seed, n, n_test, 10.0, 200.0)


def nmse(pred: np.ndarray, target: np.ndarray) -> np.ndarray:
    return ((pred - target) ** 2).mean(axis=0) / target.var(axis=0)


def per_call(fn, args: list) -> float:
    """Seconds per call of ``fn(a)`` over ``args``."""
    t0 = time.perf_counter()
    for a in args:
        fn(a)
    return (time.perf_counter() - t0) / len(args)


def single_calls(model, Xt: np.ndarray, Tt: np.ndarray, calls: int, repeat: int) -> dict:
    """Best-of-``repeat`` single-call rates on (a copy of) a trained model."""
    Q = [np.ascontiguousarray(x) for x in Xt[:calls]]
    pairs = [(np.ascontiguousarray(x), np.ascontiguousarray(y))
             for x, y in zip(Xt[:calls], Tt[:calls], strict=True)]
    best: dict[str, float] = {}
    for _ in range(max(repeat, 1)):
        m = copy.deepcopy(model)
        r = {"predict": 1 / per_call(m.predict, Q), "predict_J": 1 / per_call(m.predict_J, Q)}

        def step(p, m=m) -> None:
            m.predict(p[0])
            m.update(p[0], p[1])

        r["update"] = 1 / per_call(lambda p, m=m: m.update(p[0], p[1]), pairs)
        r["step_us"] = -1e6 * per_call(step, pairs)  # negative: max() keeps the fastest
        for k, v in r.items():
            best[k] = max(best.get(k, -math.inf), v)
    best["step_us"] = -best["step_us"]
    return best


def run_ssgpr(D: int, encoding: str, data, args) -> dict:
    (X, T), (Xt, Tt) = data
    kw = {"encoding": "sincos", "angle_dims": (0, 1, 2)} if encoding == "sincos" else {}
    warm = SSGPR(9, 3, n_features=D, warmup=0, length_scale=1.0, signal_std=1.0,
                 noise_std=0.1, **kw)  # compile (or load the cache of) every kernel
    warm.partial_fit(X[:3], T[:3])
    warm.update(X[0], T[0])
    warm.predict(Xt[0])
    warm.predict_J(Xt[0])
    warm.predict(Xt[:2])
    t0 = time.perf_counter()
    m = SSGPR(9, 3, n_features=D, **kw)
    w = m.params["warmup"]
    m.partial_fit(X[:w], T[:w])
    t_warm = time.perf_counter() - t0
    m.partial_fit(X[w:], T[w:])
    P = m.predict(Xt)
    t_fit = time.perf_counter() - t0
    r = {"D": D, "encoding": encoding, "fit_s": t_fit, "warm_s": t_warm,
         "rls_ups": (len(X) - w) / (t_fit - t_warm), "nmse": nmse(P, Tt), "model": m}
    r.update(single_calls(m, Xt, Tt, args.calls, args.repeat))
    return r


def run_lwpr(data, args) -> dict:
    from redlearn.experiments.ch6.inverse_dynamics import id_params
    from redlearn.experiments.common.learners import make_lwpr

    (X, T), (Xt, Tt) = data
    warm = make_lwpr(id_params(TABLE_6_1, 3), n_in=9, n_out=3).partial_fit(X[:300], T[:300])
    warm.update(X[0], T[0])  # compile (or load the cache of) every kernel used below
    warm.predict(Xt[0])
    warm.predict_J(Xt[0])
    warm.predict(Xt[:2])
    t0 = time.perf_counter()
    m = make_lwpr(id_params(TABLE_6_1, 3), n_in=9, n_out=3)
    m.partial_fit(X, T)
    P = m.predict(Xt)
    r = {"fit_s": time.perf_counter() - t0, "nmse": nmse(P, Tt), "n_rfs": m.n_rfs}
    r.update(single_calls(m, Xt, Tt, args.calls, args.repeat))
    return r


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--features", type=int, nargs="+", default=[200, 300, 500, 700, 1000],
                    help=f"values of n_features D (the default is {DEFAULT_D})")
    ap.add_argument("--encoding", nargs="+", choices=("raw", "sincos"), default=["raw", "sincos"])
    ap.add_argument("--samples", type=int, default=15_000)
    ap.add_argument("--test", type=int, default=1_000)
    ap.add_argument("--calls", type=int, default=2_000, help="single calls per figure")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--repeat", type=int, default=3, help="runs of the single calls; best shown")
    ap.add_argument("--no-lwpr", action="store_true", help="skip the LWPR baseline")
    args = ap.parse_args()
    load0 = os.getloadavg()
    data = stream(args.seed, args.samples, args.test)
    lwpr = None if args.no_lwpr else run_lwpr(data, args)
    rows = [run_ssgpr(D, e, data, args) for e in args.encoding for D in args.features]

    print(f"SSGPR vs LWPR, chapter 6 inverse dynamics (3-DOF), {args.samples} training samples, "
          f"{args.test} held-out, seed {args.seed}; default n_features {DEFAULT_D}")
    print(f"load average (1, 5, 15 min) before: {' '.join(f'{v:.2f}' for v in load0)}, after: "
          f"{' '.join(f'{v:.2f}' for v in os.getloadavg())} (2 cores; other jobs slow this)")
    head = (f"{'learner':<16}{'fit+pred s':>11}{'warm-up s':>10}{'NMSE t1':>9}{'t2':>8}"
            f"{'t3':>8}{'upd/s':>9}{'pred/s':>9}{'predJ/s':>9}{'step us':>9}")
    print(head)
    if lwpr is not None:
        e = lwpr["nmse"]
        print(f"{'LWPR Table 6.1':<16}{lwpr['fit_s']:>11.2f}{'':>10}{e[0]:>9.4f}{e[1]:>8.4f}"
              f"{e[2]:>8.4f}{lwpr['update']:>9.0f}{lwpr['predict']:>9.0f}"
              f"{lwpr['predict_J']:>9.0f}{lwpr['step_us']:>9.1f}   "
              f"({'/'.join(map(str, lwpr['n_rfs']))} RFs)")
    for r in rows:
        e = r["nmse"]
        name = f"SSGPR {r['encoding']} {r['D']}"
        print(f"{name:<16}{r['fit_s']:>11.2f}{r['warm_s']:>10.2f}{e[0]:>9.4f}{e[1]:>8.4f}"
              f"{e[2]:>8.4f}{r['update']:>9.0f}{r['predict']:>9.0f}{r['predict_J']:>9.0f}"
              f"{r['step_us']:>9.1f}   (RLS in partial_fit: {r['rls_ups']:.0f} samples/s)")
    if lwpr is not None:
        print("ratios SSGPR / LWPR (single calls: update, predict, predict_J, control step time):")
        for r in rows:
            print(f"  {r['encoding']:>6} D={r['D']:<5} update {r['update'] / lwpr['update']:6.2f}x"
                  f"  predict {r['predict'] / lwpr['predict']:6.2f}x  predict_J "
                  f"{r['predict_J'] / lwpr['predict_J']:6.2f}x  step time "
                  f"{r['step_us'] / lwpr['step_us']:6.2f}x  NMSE t1 "
                  f"{r['nmse'][0] / lwpr['nmse'][0]:.3f}x")
    for r in {r["encoding"]: r for r in rows}.values():  # the fit does not depend on D
        m = r["model"]
        print(f"  fitted ({r['encoding']}): length scales "
              f"{np.array2string(np.asarray(m.params['length_scale']), precision=3)}, "
              f"signal {m.params['signal_std']:.4g}, noise {m.params['noise_std']:.4g}, "
              f"{m.fit_info}")
    default = {r["encoding"]: r for r in rows if r["D"] == DEFAULT_D}
    verdicts = []
    if "raw" in default:
        r = default["raw"]
        ok = bool(np.all(r["nmse"] <= TARGET_NMSE) and r["fit_s"] <= TARGET_FIT_S)
        verdicts.append(f"(1) defaults, raw: NMSE <= {TARGET_NMSE.tolist()} and fit+predict <= "
                        f"{TARGET_FIT_S:.0f} s: {'met' if ok else 'NOT met'}")
    if "sincos" in default:
        ok = bool(np.all(default["sincos"]["nmse"] <= TARGET_NMSE))
        verdicts.append(f"(2) sincos at D={DEFAULT_D}: {'met' if ok else 'NOT met'}")
    if default:
        ok = all(r["step_us"] <= BUDGET_STEP_US for r in default.values())
        verdicts.append(f"(3) predict + update <= {BUDGET_STEP_US:.0f} us at D={DEFAULT_D}: "
                        f"{'met' if ok else 'NOT met'}")
    fits = [r for r in rows if r["step_us"] <= BUDGET_STEP_US]
    for enc in args.encoding:
        f = [r for r in fits if r["encoding"] == enc]
        if f:
            best = max(f, key=lambda r: r["D"])
            verdicts.append(f"largest measured D within {BUDGET_STEP_US:.0f} us ({enc}): "
                            f"{best['D']} ({best['step_us']:.0f} us, NMSE "
                            f"{np.array2string(best['nmse'], precision=4)})")
    if not default:
        verdicts.append(f"targets (1)-(3) are about the default D={DEFAULT_D}: not measured")
    print("targets: " + "; ".join(verdicts))


if __name__ == "__main__":
    main()
