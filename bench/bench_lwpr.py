"""Benchmark: LWPR single-output updates/s and predict_J calls/s on the fk3_thesis task.

The ``fk3_thesis`` case of ``shared/reference/lwpr`` (thesis Table 4.1 parameters) extended to
50,000 random samples: q ~ U[0, 2π]^3, output the x coordinate of the end effector of the
3-link arm (0.5, 0.4, 0.2 m, links along +y at q = 0). One core; numba is warmed up first.

Baselines, in the same process:

* a plain-numpy vectorised ``predict_J`` over the same model's receptive fields (same result,
  checked), and a plain-numpy vectorised activation scan (distances + weights of all RFs, the
  first step of every update; a full numpy update would be slower still);
* labelled *external*: the reference library (Edinburgh LWPR 1.2.6 C core through its Python
  binding) measured on this machine class, ≈ 50,000 updates/s and ≈ 40,000 predict_J/s at
  ≈ 450 RFs (shared/reference/lwpr/SPEC.md; noisy, ±25 %).

    .venv/bin/python bench/bench_lwpr.py [--samples 50000] [--calls 20000] [--repeat 3]

Each figure is the best of ``--repeat`` runs (the machine is shared; the load average is
printed); single-call figures include the Python call, batch figures are one compiled call.
"""

from __future__ import annotations

import argparse
import json
import os
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from redlearn.learners.lwpr import LWPR  # noqa: E402

REFERENCE = Path(__file__).resolve().parents[1].parent / "shared" / "reference" / "lwpr"
EXTERNAL_UPDATES_PER_S = 50_000.0
EXTERNAL_PREDICT_J_PER_S = 40_000.0
TARGET_UPDATES_PER_S = 100_000.0
TARGET_PREDICT_J_PER_S = 80_000.0
L1, L2, L3 = 0.5, 0.4, 0.2


def fk3_x(q: np.ndarray) -> np.ndarray:
    a1 = q[:, 0]
    a2 = a1 + q[:, 1]
    a3 = a2 + q[:, 2]
    return -(L1 * np.sin(a1) + L2 * np.sin(a2) + L3 * np.sin(a3))


def thesis_params() -> dict:
    """fk3_thesis parameters from its meta_json (Table 4.1 values if the file is absent)."""
    path = REFERENCE / "fk3_thesis.npz"
    if path.is_file():
        with np.load(path, allow_pickle=False) as ref:
            p = dict(json.loads(str(ref["meta_json"]))["params"])
    else:
        p = dict(init_D=20.0, init_alpha=1e4, w_gen=0.5, penalty=1e-6,
                 norm_in=[2 * np.pi] * 3)
    for key in ("diag_only", "update_D", "meta"):
        if key in p:
            p[key] = bool(p[key])
    return p


def numpy_predict_J(model: LWPR, x: np.ndarray) -> tuple[float, np.ndarray]:
    """Plain-numpy vectorised predict_J of output 0 (same maths as the compiled kernel)."""
    o, n = model._layout, model.n_in
    k = model.n_rfs[0]
    G = model._G[0, :k]
    ni = np.asarray(model.params["norm_in"])
    no = model.params["norm_out"][0]
    xn = x / ni
    c = G[:, o.g_c:o.g_c + n]
    D = G[:, o.g_D:o.g_D + n * n].reshape(k, n, n)
    dx = xn - c
    Ddx = np.einsum("kij,kj->ki", D, dx)
    q = np.einsum("ki,ki->k", dx, Ddx)
    w = np.exp(-0.5 * q) * (G[:, o.g_trust] != 0)
    slope = G[:, o.g_slope:o.g_slope + n]
    yk = G[:, o.g_beta0] + np.einsum("ki,ki->k", slope, xn - G[:, o.g_mean_x:o.g_mean_x + n])
    dw = -w[:, None] * Ddx
    sw = w.sum()
    y = (w @ yk) / sw
    J = ((yk @ dw + w @ slope) - y * dw.sum(axis=0)) / sw
    return y * no, J * no / ni


def numpy_scan(model: LWPR, x: np.ndarray) -> tuple[int, float]:
    """Plain-numpy activation scan of output 0: what every update starts with."""
    o, n = model._layout, model.n_in
    k = model.n_rfs[0]
    G = model._G[0, :k]
    xn = x / np.asarray(model.params["norm_in"])
    dx = xn - G[:, o.g_c:o.g_c + n]
    q = np.einsum("ki,kij,kj->k", dx, G[:, o.g_D:o.g_D + n * n].reshape(k, n, n), dx)
    w = np.exp(-0.5 * q)
    i = int(np.argmax(w))
    return i, float(w[i])


def per_call(fn, args: list) -> float:
    t0 = time.perf_counter()
    for a in args:
        fn(a)
    return (time.perf_counter() - t0) / len(args)


def measure(params: dict, Q: np.ndarray, Y: np.ndarray, Qt: np.ndarray) -> dict:
    """One run: train a model on the stream (timed), then time single calls and batches."""
    n = len(Q)
    model = LWPR(3, 1, **params)
    marks = []
    t0 = time.perf_counter()
    for a, b in [(0, 5_000), (5_000, n - 10_000), (n - 10_000, n)]:
        t = time.perf_counter()
        model.partial_fit(Q[a:b], Y[a:b])
        marks.append((a, b, time.perf_counter() - t, model.n_rfs[0]))
    r = {"model": model, "marks": marks, "ups": n / (time.perf_counter() - t0)}
    r["ups_last"] = (marks[-1][1] - marks[-1][0]) / marks[-1][2]
    r["pj_single"] = 1 / per_call(model.predict_J, list(Qt))
    t = time.perf_counter()
    model.predict_J(Qt)
    r["pj_batch"] = len(Qt) / (time.perf_counter() - t)
    r["p_single"] = 1 / per_call(model.predict, list(Qt[:5000]))
    t = time.perf_counter()
    model.predict(Qt)
    r["p_batch"] = len(Qt) / (time.perf_counter() - t)
    # last: update() changes the model
    r["upd_single"] = 1 / per_call(lambda a: model.update(a[0], a[1]),
                                   list(zip(Qt[:5000], fk3_x(Qt[:5000])[:, None], strict=True)))
    return r


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=50_000)
    ap.add_argument("--calls", type=int, default=20_000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--repeat", type=int, default=3, help="runs; the best figure of each is shown")
    args = ap.parse_args()
    params = thesis_params()
    rng = np.random.default_rng(args.seed)
    Q = rng.uniform(0.0, 2 * np.pi, (args.samples, 3))
    Y = fk3_x(Q)[:, None]
    Qt = rng.uniform(0.0, 2 * np.pi, (args.calls, 3))
    load0 = os.getloadavg()

    # warm-up: compile (or load the cache of) every kernel used below
    warm = LWPR(3, 1, **params).partial_fit(Q[:200], Y[:200])
    warm.update(Q[0], Y[0])
    warm.predict_J(Qt[0])
    warm.predict_J(Qt[:2])
    warm.predict(Qt[0])
    warm.predict(Qt[:2])

    runs = [measure(params, Q, Y, Qt) for _ in range(max(args.repeat, 1))]
    best = {k: max(r[k] for r in runs) for k in runs[0] if k not in ("model", "marks")}
    fastest = max(runs, key=lambda r: r["ups"])
    model = fastest["model"]
    n_rfs = runs[0]["marks"][-1][3]

    # numpy baselines on a trained model (checked against the compiled result first)
    y0, J0 = model.predict_J(Qt[0])
    y1, J1 = numpy_predict_J(model, Qt[0])
    assert abs(y0[0] - y1) < 1e-9 and np.allclose(J0[0], J1, atol=1e-9), "baseline mismatch"
    n_np = min(2000, len(Qt))
    np_pj = 1 / per_call(lambda a: numpy_predict_J(model, a), list(Qt[:n_np]))
    np_scan = 1 / per_call(lambda a: numpy_scan(model, a), list(Qt[:n_np]))

    print(f"LWPR fk3_thesis, {args.samples} samples, 1 output, params {params}")
    print(f"best of {len(runs)} runs; load average (1, 5, 15 min) before: "
          f"{load0[0]:.2f} {load0[1]:.2f} {load0[2]:.2f}, after: "
          f"{' '.join(f'{v:.2f}' for v in os.getloadavg())} (2 cores; other jobs slow this)")
    for a, b, dt, n in fastest["marks"]:
        print(f"  updates {a:>6}-{b:<6}: {(b - a) / dt:10.0f} /s   ({n} RFs after)")
    print(f"receptive fields: {n_rfs}")
    print(f"updates/s (partial_fit, whole stream):  {best['ups']:10.0f}   "
          f"steady (last 10k): {best['ups_last']:10.0f}")
    print(f"updates/s (update() one call/sample):   {best['upd_single']:10.0f}")
    print(f"predict_J calls/s (one sample/call):    {best['pj_single']:10.0f}")
    print(f"predict_J samples/s (one batch call):   {best['pj_batch']:10.0f}")
    print(f"predict calls/s (one sample/call):      {best['p_single']:10.0f}")
    print(f"predict samples/s (one batch call):     {best['p_batch']:10.0f}")
    print("baselines, same process (plain numpy, vectorised over RFs, one sample per call):")
    print(f"  numpy predict_J:          {np_pj:10.0f} /s  -> predict_J ratio "
          f"{best['pj_single'] / np_pj:6.1f}x single call, {best['pj_batch'] / np_pj:6.1f}x batch")
    print(f"  numpy activation scan:    {np_scan:10.0f} /s  -> update ratio    "
          f"{best['ups'] / np_scan:6.1f}x partial_fit, {best['upd_single'] / np_scan:6.1f}x "
          "update() (scan alone is a lower bound on a numpy update)")
    print("baselines, external (reference C library via its Python binding, this machine class,")
    print(f"  from SPEC.md, not run here): {EXTERNAL_UPDATES_PER_S:.0f} updates/s, "
          f"{EXTERNAL_PREDICT_J_PER_S:.0f} predict_J/s (single calls) at ~450 RFs")
    print(f"  ratios: updates {best['ups'] / EXTERNAL_UPDATES_PER_S:.2f}x partial_fit (steady "
          f"{best['ups_last'] / EXTERNAL_UPDATES_PER_S:.2f}x), "
          f"{best['upd_single'] / EXTERNAL_UPDATES_PER_S:.2f}x update(); predict_J "
          f"{best['pj_single'] / EXTERNAL_PREDICT_J_PER_S:.2f}x single call, "
          f"{best['pj_batch'] / EXTERNAL_PREDICT_J_PER_S:.2f}x batch")
    print(f"targets: {TARGET_UPDATES_PER_S:.0f} updates/s: "
          f"{'met' if best['ups'] >= TARGET_UPDATES_PER_S else 'NOT met'}; "
          f"{TARGET_PREDICT_J_PER_S:.0f} predict_J/s: "
          f"{'met' if best['pj_single'] >= TARGET_PREDICT_J_PER_S else 'NOT met'}")


if __name__ == "__main__":
    main()
