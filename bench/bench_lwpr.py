"""Benchmark: LWPR updates/s and predict_J calls/s on the fk3_thesis and fk3_raw tasks.

Workload ``thesis``: the ``fk3_thesis`` case of ``tests/reference/lwpr`` (thesis Table 4.1
parameters) extended to 50,000 random samples: q ~ U[0, 2π]^3, output the x coordinate of the
end effector of the 3-link arm (0.5, 0.4, 0.2 m, links along +y at q = 0), one output.
One core; numba is warmed up first.

Baselines, in the same process:

* a plain-numpy vectorised ``predict_J`` over the same model's receptive fields (same result,
  checked), and a plain-numpy vectorised activation scan (distances + weights of all RFs, the
  first step of every update; a full numpy update would be slower still);
* labelled *external*: the reference library (Edinburgh LWPR 1.2.6 C core through its Python
  binding) measured on this machine class, ≈ 50,000 updates/s and ≈ 40,000 predict_J/s at
  ≈ 450 RFs (tests/reference/lwpr/SPEC.md; noisy, ±25 %).

Workload ``raw`` (issue 10, second reading of Table 4.1's normalisation): the ``fk3_raw`` case,
the same parameters with norm_in = 1 (init_D = 20 acting on raw radians), on the same 50,000
random samples; it grows ≈ 15 times more receptive fields (≈ 2,900 per output at 5k samples,
≈ 7,300 at 50k). Timed: the single-output model (x) and the 2-output model of the pipeline
(x and y of the end effector, one independent RF set per output) over the whole stream, with
the figures over its first 5k and first 20k samples; predict_J single calls (as the control
loop makes them) and one batch call at 50k samples; update() single calls on the 2-output
model at 50k (the control loop's learning step); the RF counts. A *model-update* is one sample
learnt by one output's model (a 2-output model makes two per sample). Baselines:

* the same plain-numpy ``predict_J`` and activation scan as above, on the single-output model;
* labelled *external* (not run here): the reference library on fk3_raw, from the
  ``samples_per_second`` of ``fk3_raw.npz``'s meta_json (2 outputs, 5k samples, a noisy
  machine: 2,191 samples/s, i.e. 4,382 model-updates/s), and issue 10's side-by-side
  measurement on 20k samples of the same task: 6,700 model-updates/s (ours 74k there);
* a check that the fields are the reference's: the 2-output model learns the fk3_raw stream
  itself (5k samples) and its RF counts at the reference's checkpoints are printed beside the
  reference's (also timed: the exact stream of the external figure).

Targets for ``raw``, chosen before any raw figure was measured: (1) 2-output model-updates/s over
the whole 50k stream >= 10x issue 10's external 6,700/s (conservative: that figure is over 20k
samples, i.e. fewer RFs to scan than over 50k); (2) samples/s of the 2-output model over the first
5k samples >= 10x fk3_raw's 2,191/s (same footing); (3) 2-output predict_J single calls at 50k
samples >= 5,000/s (≤ 200 µs: two such calls and two updates per control step leave a
1,000 steps/s loop room for the rest).

Workload ``ch6`` (issue 11): the inverse-dynamics models of chapter 6, with Table 6.1's
parameters (norm_in (2π, 10, 200) per joint kind, init_D 0.1, 3 outputs for the 3-DOF arm):

* ``id3_table61`` itself (12k Table 6.1 states fed to the reference library): our samples/s
  beside the file's ``samples_per_second`` (same machine class), RF counts checked equal;
* Fig 6.1's i.i.d. stream, ``--id-samples`` (20k) random states: model-updates/s beside issue
  11's side-by-side figure for the reference library (73k model-updates/s);
* the refinement of Fig 6.2: the model bootstrapped on 30k random states, init_D set to 5,
  then the stream the pipeline feeds it while the analytic ID drives the two tasks of §6.1.1
  (``--refine-steps`` steps, recorded once from PyBullet);
* the perturbation of Fig 6.7: the 2-DOF model with w_prune 0.9 bootstrapped on 30k random
  states, then the stream of the pipeline's run under the 30 N force (learning on, the
  printed loop: the arm is lost and fields are created and pruned all the time), recorded once
  by running it; and ``id2_traj_prune`` (the reference library on a smooth 2-DOF trajectory
  with w_prune 0.9) beside its file's samples/s, RF counts checked.

For the two recorded streams: updates/s replaying the stream on a fresh copy of the
bootstrapped model (the same updates the run made), single predict() calls/s on the final model
(as the loop makes them, one per step), and the RF counts. Targets, chosen before measuring:
(1) ``id3_table61`` samples/s >= 10x the file's; (2) Fig 6.1 stream >= 10x 73k model-updates/s;
(3) refinement and perturbation replays >= 20,000 samples/s (an update <= 50 µs, leaving a
3,000 steps/s loop room) and single predict() >= 20,000 calls/s on their final models.

Workload ``ch5`` (issue 27 §1): the Fig 5.2 models (iCub's left arm, q in degrees, the
pipeline's ``ch5.lwpr.params``: init_D 150, w_gen 0.2; 4 inputs, 3 outputs), built as the
pipeline builds them (``ch5_init.learn_model``, ``--ch5-samples`` random configurations of the
fingertip), then timed on the next ``--ch5-updates`` configurations: ns per field update = the
time of those updates (one ``partial_fit`` call) / the RF updates performed (the RFs with
w > 0.001, summed over the samples and outputs, counted on a copy of the model fed the same
samples one at a time). With ``--old-src DIR`` (the ``src`` of a checkout of the kernel to
compare with, e.g. a worktree of 8355c67) the same is measured with that kernel in a
subprocess, alternating runs, and the ratio printed. Targets, chosen before measuring (issue
27): ≤ 40 ns per field update; also, with the other workloads, the thesis stream ≥ 10x the
reference (≈ 50,000 updates/s), id2_traj_prune ≥ 5x its file's figure, and
``bench_control.py --chapters 5``'s robot loop with ``lwpr`` ≥ 2,000 steps/s.

    .venv/bin/python bench/bench_lwpr.py [--workload thesis raw ch6 ch5] [--samples 50000]
        [--calls 20000] [--raw-calls 2000] [--repeat 3] [--id-samples 20000]
        [--refine-steps 4000] [--perturb-steps 6000]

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

REFERENCE = Path(__file__).resolve().parents[1] / "tests" / "reference" / "lwpr"
EXTERNAL_UPDATES_PER_S = 50_000.0
EXTERNAL_PREDICT_J_PER_S = 40_000.0
TARGET_UPDATES_PER_S = 100_000.0
TARGET_PREDICT_J_PER_S = 80_000.0
# raw workload (issue 10): external figures and targets (chosen before measuring)
EXTERNAL_RAW_MODEL_UPDATES_20K = 6_700.0  # issue 10, reference library, 20k samples of fk3_raw
EXTERNAL_RAW_SAMPLES_PER_S_5K = 2_191.0  # fk3_raw.npz meta (2 outputs, 5k samples); file wins
TARGET_RAW_LEAD = 10.0  # x the external figures, targets (1) and (2)
TARGET_RAW_PREDICT_J_PER_S = 5_000.0  # 2-output model at 50k samples, single calls
RAW_MARKS = (5_000, 20_000)  # the stream is timed in pieces ending here, then at its end
L1, L2, L3 = 0.5, 0.4, 0.2


def fk3_x(q: np.ndarray) -> np.ndarray:
    a1 = q[:, 0]
    a2 = a1 + q[:, 1]
    a3 = a2 + q[:, 2]
    return -(L1 * np.sin(a1) + L2 * np.sin(a2) + L3 * np.sin(a3))


def fk3_xy(q: np.ndarray) -> np.ndarray:
    """End-effector (x, y), (t, 2): the 2-output model's targets (fk3_raw's Y_train)."""
    a1 = q[:, 0]
    a2 = a1 + q[:, 1]
    a3 = a2 + q[:, 2]
    y = L1 * np.cos(a1) + L2 * np.cos(a2) + L3 * np.cos(a3)
    return np.ascontiguousarray(np.stack([fk3_x(q), y], axis=1))


def case_params(case: str = "fk3_thesis", norm_in: float = 2 * np.pi) -> dict:
    """A reference case's parameters from its meta_json (Table 4.1 values with ``norm_in`` if
    the file is absent)."""
    path = REFERENCE / f"{case}.npz"
    if path.is_file():
        with np.load(path, allow_pickle=False) as ref:
            p = dict(json.loads(str(ref["meta_json"]))["params"])
    else:
        p = dict(init_D=20.0, init_alpha=1e4, w_gen=0.5, penalty=1e-6, norm_in=[norm_in] * 3)
    for key in ("diag_only", "update_D", "meta"):
        if key in p:
            p[key] = bool(p[key])
    return p


def thesis_params() -> dict:
    """fk3_thesis parameters from its meta_json (Table 4.1 values if the file is absent)."""
    return case_params("fk3_thesis", 2 * np.pi)


def raw_params() -> dict:
    """fk3_raw parameters: Table 4.1 with norm_in = 1."""
    return case_params("fk3_raw", 1.0)


def numpy_predict_J(model: LWPR, x: np.ndarray) -> tuple[float, np.ndarray]:
    """Plain-numpy vectorised predict_J of output 0 (same maths as the compiled kernel)."""
    o, n = model._layout, model.n_in
    k = model.n_rfs[0]
    S = model._S[0, :, :k]  # the scan table: the RFs' entries, one row per value
    ni = np.asarray(model.params["norm_in"])
    no = model.params["norm_out"][0]
    xn = x / ni
    c = S[o.s_c:o.s_c + n].T
    D = S[o.s_D:o.s_D + n * n].T.reshape(k, n, n)
    dx = xn - c
    Ddx = np.einsum("kij,kj->ki", D, dx)
    q = np.einsum("ki,ki->k", dx, Ddx)
    w = np.exp(-0.5 * q) * (S[o.s_trust] != 0)
    slope = S[o.s_slope:o.s_slope + n].T
    yk = S[o.s_beta0] + np.einsum("ki,ki->k", slope, xn - S[o.s_mean_x:o.s_mean_x + n].T)
    dw = -w[:, None] * Ddx
    sw = w.sum()
    y = (w @ yk) / sw
    J = ((yk @ dw + w @ slope) - y * dw.sum(axis=0)) / sw
    return y * no, J * no / ni


def numpy_scan(model: LWPR, x: np.ndarray) -> tuple[int, float]:
    """Plain-numpy activation scan of output 0: what every update starts with."""
    o, n = model._layout, model.n_in
    k = model.n_rfs[0]
    S = model._S[0, :, :k]  # the scan table: the RFs' entries, one row per value
    xn = x / np.asarray(model.params["norm_in"])
    dx = xn - S[o.s_c:o.s_c + n].T
    q = np.einsum("ki,kij,kj->k", dx, S[o.s_D:o.s_D + n * n].T.reshape(k, n, n), dx)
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


def streams(args: argparse.Namespace) -> tuple[np.ndarray, np.ndarray]:
    """The training stream and the query points (the same for both workloads)."""
    rng = np.random.default_rng(args.seed)
    Q = rng.uniform(0.0, 2 * np.pi, (args.samples, 3))
    Qt = rng.uniform(0.0, 2 * np.pi, (args.calls, 3))
    return Q, Qt


def print_load(n_runs: int, load0: tuple[float, float, float]) -> None:
    print(f"best of {n_runs} runs; load average (1, 5, 15 min) before: "
          f"{load0[0]:.2f} {load0[1]:.2f} {load0[2]:.2f}, after: "
          f"{' '.join(f'{v:.2f}' for v in os.getloadavg())} (2 cores; other jobs slow this)")


ISSUE27: dict[str, tuple[str, bool]] = {}
"""Issue 27 §1's targets, filled by the workloads that measure them: name -> (figure, met)."""


def run_thesis(args: argparse.Namespace) -> None:
    params = thesis_params()
    Q, Qt = streams(args)
    Y = fk3_x(Q)[:, None]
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
    lead = best["ups"] / EXTERNAL_UPDATES_PER_S
    ISSUE27["thesis"] = (f"the thesis's stream (Table 4.1 as printed) >= "
                         f"{CH5_TARGET_THESIS_LEAD:.0f}x the reference's updates/s (SPEC.md's "
                         f"figure, not run here): {lead:.2f}x", lead >= CH5_TARGET_THESIS_LEAD)
    print(f"targets: {TARGET_UPDATES_PER_S:.0f} updates/s: "
          f"{'met' if best['ups'] >= TARGET_UPDATES_PER_S else 'NOT met'}; "
          f"{TARGET_PREDICT_J_PER_S:.0f} predict_J/s: "
          f"{'met' if best['pj_single'] >= TARGET_PREDICT_J_PER_S else 'NOT met'}")



def timed_fit(model: LWPR, Q: np.ndarray, Y: np.ndarray, ends: list[int]) -> list[tuple]:
    """partial_fit over the stream in pieces ending at ``ends``: (start, end, s, n_rfs)."""
    marks, a = [], 0
    for b in ends:
        t = time.perf_counter()
        model.partial_fit(Q[a:b], Y[a:b])
        marks.append((a, b, time.perf_counter() - t, model.n_rfs))
        a = b
    return marks


def up_to(marks: list[tuple], end: int) -> float:
    """Samples/s over the stream's first ``end`` samples (``end`` one of the marks)."""
    dt = sum(m[2] for m in marks if m[1] <= end)
    return end / dt


def measure_raw(params: dict, Q: np.ndarray, Qt: np.ndarray, ref: dict | None) -> dict:
    """One run of the raw workload: single- and 2-output models trained on the stream
    (timed), single calls and a batch of predict_J on each, update() calls on the 2-output
    model, and the fk3_raw stream itself."""
    n = len(Q)
    ends = [e for e in RAW_MARKS if e < n] + [n]
    Y1 = fk3_x(Q)[:, None]
    Y2 = fk3_xy(Q)
    r: dict = {}
    m1 = LWPR(3, 1, **params)
    r["marks1"] = timed_fit(m1, Q, Y1, ends)
    m2 = LWPR(3, 2, **params)
    r["marks2"] = timed_fit(m2, Q, Y2, ends)
    r["m1"], r["m2"] = m1, m2
    r["ups1"] = up_to(r["marks1"], n)
    r["sps2"] = up_to(r["marks2"], n)
    for e in ends[:-1]:
        r[f"ups1_{e}"] = up_to(r["marks1"], e)
        r[f"sps2_{e}"] = up_to(r["marks2"], e)
    r["pj1_single"] = 1 / per_call(m1.predict_J, list(Qt))
    r["pj2_single"] = 1 / per_call(m2.predict_J, list(Qt))
    for key, m in (("pj1_batch", m1), ("pj2_batch", m2)):
        t = time.perf_counter()
        m.predict_J(Qt)
        r[key] = len(Qt) / (time.perf_counter() - t)
    # last: update() changes the model (the control loop's learning step, 2 outputs)
    nu = min(2000, len(Qt))
    r["upd2_single"] = 1 / per_call(lambda a: m2.update(a[0], a[1]),
                                    list(zip(Qt[:nu], fk3_xy(Qt[:nu]), strict=True)))
    if ref is not None:
        m = LWPR(3, 2, **params)
        marks = timed_fit(m, ref["X_train"], ref["Y_train"], [int(c) for c in ref["checkpoints"]])
        r["ref_sps"] = len(ref["X_train"]) / sum(mk[2] for mk in marks)
        r["ref_rfs"] = [mk[3] for mk in marks]
    return r


def run_raw(args: argparse.Namespace) -> None:
    params = raw_params()
    Q, Qt = streams(args)
    Qt = Qt[:args.raw_calls]
    path = REFERENCE / "fk3_raw.npz"
    ref, ext_sps = None, EXTERNAL_RAW_SAMPLES_PER_S_5K
    if path.is_file():
        with np.load(path, allow_pickle=False) as f:
            ref = {k: f[k] for k in ("X_train", "Y_train", "checkpoints", "n_rfs")}
            ext_sps = float(json.loads(str(f["meta_json"]))["samples_per_second"])
    ext_ups_5k = 2 * ext_sps
    load0 = os.getloadavg()

    # warm-up: the raw parameters compile the same kernels as the thesis ones (same options)
    warm = LWPR(3, 2, **params).partial_fit(Q[:200], fk3_xy(Q[:200]))
    warm.update(Q[0], fk3_xy(Q[:1])[0])
    warm.predict_J(Qt[0])
    warm.predict_J(Qt[:2])
    LWPR(3, 1, **params).partial_fit(Q[:200], fk3_x(Q[:200])[:, None]).predict_J(Qt[0])

    runs = [measure_raw(params, Q, Qt, ref) for _ in range(max(args.repeat, 1))]
    skip = ("m1", "m2", "marks1", "marks2", "ref_rfs")
    best = {k: max(r[k] for r in runs) for k in runs[0] if k not in skip}
    fastest = max(runs, key=lambda r: r["sps2"])
    m1, m2 = fastest["m1"], fastest["m2"]
    n = len(Q)

    y0, J0 = m1.predict_J(Qt[0])
    y1, J1 = numpy_predict_J(m1, Qt[0])
    assert abs(y0[0] - y1) < 1e-9 and np.allclose(J0[0], J1, atol=1e-9), "baseline mismatch"
    n_np = min(500, len(Qt))  # ~5 ms a call at 7,300 RFs
    np_pj = 1 / per_call(lambda a: numpy_predict_J(m1, a), list(Qt[:n_np]))
    np_scan = 1 / per_call(lambda a: numpy_scan(m1, a), list(Qt[:n_np]))

    print(f"LWPR fk3_raw (issue 10), {n} samples, params {params}")
    print_load(len(runs), load0)
    for label, key in (("1 output (x)", "marks1"), ("2 outputs (x, y)", "marks2")):
        print(f"  {label}, fastest run:")
        for a, b, dt, rfs in fastest[key]:
            ups = (b - a) / dt * len(rfs)
            print(f"    samples {a:>6}-{b:<6}: {ups:10.0f} model-updates/s   "
                  f"({'/'.join(str(v) for v in rfs)} RFs after)")
    print(f"receptive fields at {n}: 1-output model {m1.n_rfs[0]}, 2-output model "
          f"{'/'.join(str(v) for v in m2.n_rfs)} (x/y)")
    print(f"model-updates/s, whole stream: 1 output {best['ups1']:10.0f}   2 outputs "
          f"{2 * best['sps2']:10.0f} ({best['sps2']:.0f} samples/s)")
    for e in (e for e in RAW_MARKS if e < n):
        print(f"model-updates/s, first {e:>6}:  1 output {best[f'ups1_{e}']:10.0f}   2 outputs "
              f"{2 * best[f'sps2_{e}']:10.0f} ({best[f'sps2_{e}']:.0f} samples/s)")
    print(f"update() one call/sample at {n}, 2 outputs: {best['upd2_single']:10.0f} calls/s "
          f"({2 * best['upd2_single']:.0f} model-updates/s)")
    print(f"predict_J calls/s (one sample/call):  1 output {best['pj1_single']:10.0f}   "
          f"2 outputs {best['pj2_single']:10.0f}")
    print(f"predict_J samples/s (one batch call): 1 output {best['pj1_batch']:10.0f}   "
          f"2 outputs {best['pj2_batch']:10.0f}")
    print("baselines, same process (plain numpy, vectorised over RFs, one sample per call, "
          "1-output model):")
    print(f"  numpy predict_J:          {np_pj:10.0f} /s  -> predict_J ratio "
          f"{best['pj1_single'] / np_pj:6.1f}x single call, "
          f"{best['pj1_batch'] / np_pj:6.1f}x batch")
    print(f"  numpy activation scan:    {np_scan:10.0f} /s  -> update ratio    "
          f"{best['ups1'] / np_scan:6.1f}x partial_fit (scan alone is a lower bound on a numpy "
          "update)")
    if ref is not None:
        cps = [int(c) for c in ref["checkpoints"]]
        ours = "  ".join(f"{c}:{'/'.join(str(v) for v in rf)}"
                         for c, rf in zip(cps, runs[0]["ref_rfs"], strict=True))
        theirs = "  ".join(f"{c}:{'/'.join(str(int(v)) for v in rf)}"
                           for c, rf in zip(cps, ref["n_rfs"], strict=True))
        same = all(tuple(int(v) for v in b) == a
                   for a, b in zip(runs[0]["ref_rfs"], ref["n_rfs"], strict=True))
        print(f"fk3_raw stream itself ({len(ref['X_train'])} samples, 2 outputs): "
              f"{best['ref_sps']:.0f} samples/s; RF counts {'identical' if same else 'DIFFER'}")
        print(f"  ours:      {ours}")
        print(f"  reference: {theirs}")
    print("baselines, external (reference C library via its Python binding, not run here):")
    print(f"  fk3_raw meta: {ext_sps:.0f} samples/s = {ext_ups_5k:.0f} model-updates/s "
          f"(2 outputs, 5k samples, noisy machine)")
    print(f"  issue 10: {EXTERNAL_RAW_MODEL_UPDATES_20K:.0f} model-updates/s (20k samples)")
    parts = []
    if 5_000 < n:
        parts.append(f"first 5000 {2 * best['sps2_5000'] / ext_ups_5k:.1f}x fk3_raw meta")
    if ref is not None:
        parts.append(f"fk3_raw stream itself {best['ref_sps'] / ext_sps:.1f}x fk3_raw meta")
    if 20_000 < n:
        parts.append(f"first 20000 {2 * best['sps2_20000'] / EXTERNAL_RAW_MODEL_UPDATES_20K:.1f}x"
                     " issue 10")
    parts.append(f"whole stream {2 * best['sps2'] / EXTERNAL_RAW_MODEL_UPDATES_20K:.1f}x issue 10")
    print("  ratios (model-updates/s, 2-output model): " + "; ".join(parts))
    t1 = 2 * best["sps2"] >= TARGET_RAW_LEAD * EXTERNAL_RAW_MODEL_UPDATES_20K
    t2 = 5000 < n and best["sps2_5000"] >= TARGET_RAW_LEAD * ext_sps
    t3 = best["pj2_single"] >= TARGET_RAW_PREDICT_J_PER_S
    ISSUE27["raw"] = ("the raw reading's leads kept (this workload's targets 1 and 2)", t1 and t2)
    print(f"targets: (1) 2-output model-updates/s over {n} >= {TARGET_RAW_LEAD:.0f}x "
          f"{EXTERNAL_RAW_MODEL_UPDATES_20K:.0f} = "
          f"{TARGET_RAW_LEAD * EXTERNAL_RAW_MODEL_UPDATES_20K:.0f}: {'met' if t1 else 'NOT met'};"
          f" (2) 2-output samples/s over the first 5000 >= {TARGET_RAW_LEAD:.0f}x {ext_sps:.0f}"
          f" = {TARGET_RAW_LEAD * ext_sps:.0f}: {'met' if t2 else 'NOT met'}; (3) 2-output "
          f"predict_J >= {TARGET_RAW_PREDICT_J_PER_S:.0f}/s: {'met' if t3 else 'NOT met'}")


EXTERNAL_ID3_IID_MODEL_UPDATES = 73_000.0  # issue 11: the reference library, 20k i.i.d. states
TARGET_CH6_LEAD = 10.0  # x the external figures, targets (1) and (2)
TARGET_CH6_STREAM = 20_000.0  # samples/s and predict() calls/s, target (3)
TABLE_6_1 = {"norm_in": [2 * np.pi, 10.0, 200.0], "init_D": 0.1, "update_D": True,
             "init_alpha": 1e4, "w_gen": 0.5, "penalty": 1e-6}


class _Recorder:
    """Wraps a dynamics model: records what it learns ([q mod 2π, q̇, q̈], τ) and learns it."""

    def __init__(self, model) -> None:
        self.model, self.learns, self.X, self.T = model, True, [], []

    def torques(self, q, qd, qdd):
        return self.model.torques(q, qd, qdd)

    def observe(self, sample) -> None:
        from redlearn.learners.kinematic_models import wrap_joint

        if sample.tau is not None:
            self.X.append(np.concatenate([wrap_joint(sample.q), sample.qd, sample.qdd]))
            self.T.append(np.array(sample.tau, dtype=float))
        self.model.observe(sample)


def ch6_streams(args: argparse.Namespace) -> dict:
    """The chapter 6 models and streams (built once, untimed)."""
    import copy

    from redlearn.control import AnalyticDynamics
    from redlearn.experiments.ch6 import inverse_dynamics as ch6_id
    from redlearn.experiments.ch6 import perturb as ch6_perturb
    from redlearn.experiments.ch6 import states as ch6_states
    from redlearn.experiments.ch6 import tasks as ch6_tasks
    from redlearn.experiments.common.setup import Setup
    from redlearn.learners.dynamics_models import LWPRDynamicsModel
    from redlearn.robots import AnalyticArm, thesis_arm
    from redlearn.sim import PyBulletArm

    out: dict = {}
    setup = Setup((0.5, 0.4, 0.2), (1.0, 0.8, 0.2), 9.81, 0.01, 1e-6, 0.0)
    # Fig 6.1 i.i.d. stream and the refinement's bootstrap (3 DOF)
    an3 = AnalyticArm(thesis_arm(3))
    rng = np.random.default_rng([args.seed, 62])
    out["iid"] = ch6_states.id_dataset(an3, *ch6_states.random_states(rng, args.id_samples, 3, 10.0,
                                                              200.0))
    Xb, Tb = ch6_states.id_dataset(
        an3, *ch6_states.random_states(np.random.default_rng([args.seed, 63]), 30_000, 3,
                                       10.0, 200.0))
    boot3 = ch6_id.make_lwpr(ch6_id.id_params(TABLE_6_1, 3), n_in=9, n_out=3).partial_fit(Xb, Tb)
    boot3.set_init_D(5.0)
    tasks = {"ee_goal": [0.0, 0.5], "wrist_goals": [-0.15, 0.15], "precision": 0.001,
             "kp1": 40.0, "kp2": 0.5, "start_guess": [0.0, 0.6, 0.6], "velocity_gain": None}
    q0 = ch6_tasks.start_posture(an3, tasks["ee_goal"], -0.15, tasks["start_guess"])
    rec = _Recorder(LWPRDynamicsModel(copy.deepcopy(boot3)))
    with PyBulletArm(setup.arm(), setup.dt, q0=q0) as sim:
        loop, _ = ch6_tasks._loop(setup, an3, sim, tasks, AnalyticDynamics(an3), observers=[rec])
        for k in range(args.refine_steps):
            loop.step(k * setup.dt)
    out["refine"] = (boot3, np.array(rec.X), np.array(rec.T))
    # Fig 6.7: the 2-DOF model with w_prune 0.9 under the force, as the pipeline runs it
    params = {"bootstrap_samples": 30_000, "lwpr": {"w_prune": 0.9}, "goals_x": [-0.4, 0.4],
              "height": 0.5, "ik_guess": [-0.3, 0.8], "precision": 0.05, "kp": 2.0,
              "force": 30.0, "force_direction": "down", "force_application": "joint_torque",
              "velocity_gain": None}
    boot = {"params": TABLE_6_1, "qd_max": 10.0, "qdd_max": 200.0}
    an2 = AnalyticArm(thesis_arm(2))
    dyn = ch6_perturb.make_model("lwpr", an2, params, boot, {}, args.seed)
    boot2 = copy.deepcopy(dyn.learner)
    rec = _Recorder(dyn)
    ch6_perturb.run_reaching(setup, params, rec, 0.0, None, args.perturb_steps * setup.dt)
    out["perturb"] = (boot2, np.array(rec.X), np.array(rec.T))
    return out


def run_ch6(args: argparse.Namespace) -> None:
    import copy

    load0 = os.getloadavg()
    refs = {}
    for name in ("id3_table61", "id2_traj_prune"):
        path = REFERENCE / f"{name}.npz"
        if path.is_file():
            with np.load(path, allow_pickle=False) as f:
                refs[name] = {k: f[k] for k in ("X_train", "Y_train", "checkpoints", "n_rfs")}
                meta = json.loads(str(f["meta_json"]))
                refs[name]["sps"] = float(meta["samples_per_second"])
                refs[name]["params"] = meta["params"]
                refs[name]["norm_out"] = meta.get("norm_out", 1.0)
    data = ch6_streams(args)
    X, T = data["iid"]

    def lwpr_from(ref: dict, n_in: int, n_out: int) -> LWPR:
        p = dict(ref["params"])
        for k in ("update_D", "meta", "diag_only"):
            p[k] = bool(p[k])
        return LWPR(n_in, n_out, norm_out=ref["norm_out"], **p)

    # warm-up (compilation)
    from redlearn.experiments.ch6 import inverse_dynamics as ch6_id

    ch6_id.make_lwpr(ch6_id.id_params(TABLE_6_1, 3), n_in=9, n_out=3).partial_fit(X[:300], T[:300])
    runs = []
    for _ in range(max(args.repeat, 1)):
        r: dict = {}
        for name, ref in refs.items():
            n_in, n_out = ref["X_train"].shape[1], ref["Y_train"].shape[1]
            m = lwpr_from(ref, n_in, n_out)
            marks = timed_fit(m, ref["X_train"], ref["Y_train"],
                              [int(c) for c in ref["checkpoints"]])
            r[f"{name}_sps"] = len(ref["X_train"]) / sum(mk[2] for mk in marks)
            r[f"{name}_same"] = all(tuple(int(v) for v in b) == a for a, b in
                                    zip([mk[3] for mk in marks], ref["n_rfs"], strict=True))
        m = ch6_id.make_lwpr(ch6_id.id_params(TABLE_6_1, 3), n_in=9, n_out=3)
        t = time.perf_counter()
        m.partial_fit(X, T)
        r["iid_mups"] = 3 * len(X) / (time.perf_counter() - t)
        r["iid_rfs"] = m.n_rfs
        for key in ("refine", "perturb"):
            boot, Xs, Ts = data[key]
            m = copy.deepcopy(boot)
            t = time.perf_counter()
            for x, y in zip(Xs, Ts, strict=True):  # one update() per step, as the loop does
                m.update(x, y)
            r[f"{key}_sps"] = len(Xs) / (time.perf_counter() - t)
            r[f"{key}_rfs"] = (boot.n_rfs, m.n_rfs)
            r[f"{key}_pred"] = 1 / per_call(m.predict, list(Xs[-min(2000, len(Xs)):]))
        runs.append(r)
    best = {k: max(r[k] for r in runs) for k in runs[0] if k.endswith(("sps", "mups", "pred"))}
    r0 = runs[0]
    print("LWPR chapter 6 inverse dynamics (issue 11), Table 6.1 parameters")
    print_load(len(runs), load0)
    for name, ref in refs.items():
        lead = best[f"{name}_sps"] / ref["sps"]
        print(f"  {name} stream ({len(ref['X_train'])} samples, {ref['Y_train'].shape[1]} "
              f"outputs): {best[f'{name}_sps']:10.0f} samples/s vs the reference library's "
              f"{ref['sps']:.0f} (its file): {lead:.1f}x; RF counts "
              f"{'identical' if r0[f'{name}_same'] else 'DIFFER'}")
    print(f"  Fig 6.1 i.i.d. stream ({len(X)} states, 3 outputs): {best['iid_mups']:10.0f} "
          f"model-updates/s vs issue 11's {EXTERNAL_ID3_IID_MODEL_UPDATES:.0f}: "
          f"{best['iid_mups'] / EXTERNAL_ID3_IID_MODEL_UPDATES:.1f}x "
          f"({'/'.join(map(str, r0['iid_rfs']))} RFs)")
    for key, label in (("refine", f"Fig 6.2 refinement (init_D 5, {args.refine_steps} steps)"),
                       ("perturb", f"Fig 6.7 perturbation (2 DOF, w_prune 0.9, "
                                   f"{args.perturb_steps} steps)")):
        before, after = r0[f"{key}_rfs"]
        print(f"  {label}: {best[f'{key}_sps']:10.0f} samples/s "
              f"({best[f'{key}_sps'] * len(before):.0f} model-updates/s), predict() "
              f"{best[f'{key}_pred']:10.0f} calls/s; RFs {'/'.join(map(str, before))} -> "
              f"{'/'.join(map(str, after))}")
    t1 = all(best[f"{n}_sps"] >= TARGET_CH6_LEAD * ref["sps"] for n, ref in refs.items()
             if n == "id3_table61")
    if "id2_traj_prune" in refs:
        lead = best["id2_traj_prune_sps"] / refs["id2_traj_prune"]["sps"]
        ISSUE27["id2"] = (f"id2_traj_prune >= {CH5_TARGET_ID2_LEAD:.0f}x the reference's samples/s "
                          f"(its file): {lead:.2f}x", lead >= CH5_TARGET_ID2_LEAD)
    if "id3_table61" in refs:
        lead = best["id3_table61_sps"] / refs["id3_table61"]["sps"]
        ISSUE27["table61"] = (f"Table 6.1's lead kept (id3_table61 >= {TARGET_CH6_LEAD:.0f}x the "
                              f"reference): {lead:.1f}x", lead >= TARGET_CH6_LEAD)
    t2 = best["iid_mups"] >= TARGET_CH6_LEAD * EXTERNAL_ID3_IID_MODEL_UPDATES
    t3 = all(best[f"{k}_{v}"] >= TARGET_CH6_STREAM for k in ("refine", "perturb")
             for v in ("sps", "pred"))
    print(f"targets: (1) id3_table61 >= {TARGET_CH6_LEAD:.0f}x the reference: "
          f"{'met' if t1 and 'id3_table61' in refs else 'NOT met'}; (2) Fig 6.1 stream >= "
          f"{TARGET_CH6_LEAD * EXTERNAL_ID3_IID_MODEL_UPDATES:.0f} model-updates/s: "
          f"{'met' if t2 else 'NOT met'}; (3) refinement and perturbation >= "
          f"{TARGET_CH6_STREAM:.0f} samples/s and predict() calls/s: {'met' if t3 else 'NOT met'}")


CH5_TARGET_NS_PER_FIELD = 40.0  # issue 27 §1, chosen before measuring
CH5_TARGET_THESIS_LEAD = 10.0  # x the reference's updates/s on the thesis stream
CH5_TARGET_ID2_LEAD = 5.0  # x id2_traj_prune's samples/s


def ch5_model(args: argparse.Namespace):
    """The Fig 5.2 fingertip model (the pipeline's bootstrap) and the timing stream."""
    import yaml

    from redlearn.config import validate_config
    from redlearn.experiments.ch5 import init as ch5_init
    from redlearn.experiments.ch5.data import make_icub_data
    from redlearn.robots.icub import ICubArm, ICubArmSpec

    root = Path(__file__).resolve().parents[1]
    cfg = validate_config(yaml.safe_load((root / "workflow/config/full.yaml").read_text()),
                          root / "workflow/schemas/config.schema.yaml")["ch5"]
    arm = ICubArm(ICubArmSpec.from_config(cfg["arm"]))
    n, u = args.ch5_samples, args.ch5_updates
    data = make_icub_data(arm, args.seed, {"fingertip": n + u}, 10)
    _, model = ch5_init.learn_model(arm, cfg["lwpr"]["params"], "fingertip", "degrees", n, [n],
                                    10, args.seed, data=data)
    Q, Y = data.positions("fingertip", n + u)
    s = ch5_init.input_scale("degrees")
    return model, np.ascontiguousarray(Q[n:] * s), np.ascontiguousarray(Y[n:])


def rf_updates(model: LWPR, Q: np.ndarray, Y: np.ndarray) -> int:
    """The RF updates (w > 0.001) that learning ``Q``, ``Y`` in order makes (on ``model``)."""
    from redlearn.learners.lwpr.kernels import W_UPDATE_MIN

    o, n = model._layout, model.n_in
    ni = model._par[15:15 + n]
    total = 0
    for t in range(Q.shape[0]):
        G = model._G
        if G.ndim == 4:  # blocked records (issue 27)
            G = np.ascontiguousarray(G.transpose(0, 1, 3, 2)).reshape(G.shape[0], -1, G.shape[2])
        xn = Q[t] / ni
        for d in range(model.n_out):
            g = G[d, :model.n_rfs[d]]
            u = xn - g[:, o.g_c:o.g_c + n]
            D = g[:, o.g_D:o.g_D + n * n].reshape(-1, n, n)
            q = np.einsum("ki,kij,kj->k", u, D, u)
            total += int(np.count_nonzero(np.exp(-0.5 * q) > W_UPDATE_MIN))
        model.update(Q[t].copy(), Y[t].copy())
    return total


def measure_ch5(args: argparse.Namespace) -> dict:
    """One kernel's ch5 figures: the best of --repeat timings of the stream."""
    import copy

    model, Q, Y = ch5_model(args)
    count = rf_updates(copy.deepcopy(model), Q, Y)
    best = np.inf
    for _ in range(args.repeat):
        m = copy.deepcopy(model)
        t0 = time.perf_counter()
        m.partial_fit(Q, Y)
        best = min(best, time.perf_counter() - t0)
    return {"rfs": list(model.n_rfs), "updates": count, "seconds": best,
            "ns_per_field": best / count * 1e9, "per_sample": count / Q.shape[0] / model.n_out}


def run_ch5(args: argparse.Namespace) -> None:
    import subprocess
    import sys

    load0 = os.getloadavg()
    runs = {"new": [], "old": []}
    for _ in range(2 if args.old_src else 1):  # alternating processes
        for which in (("new", "old") if args.old_src else ("new",)):
            env = dict(os.environ)
            if which == "old":
                env["PYTHONPATH"] = args.old_src
            out = subprocess.run([sys.executable, __file__, "--workload", "ch5-measure",
                                  "--ch5-samples", str(args.ch5_samples), "--ch5-updates",
                                  str(args.ch5_updates), "--repeat", str(args.repeat),
                                  "--seed", str(args.seed)],
                                 env=env, check=True, capture_output=True, text=True).stdout
            runs[which].append(json.loads(out.strip().splitlines()[-1]))
    new = min(runs["new"], key=lambda r: r["ns_per_field"])
    print(f"ch5: Fig 5.2 fingertip model ({args.ch5_samples} samples, RFs per output "
          f"{new['rfs']}), {args.ch5_updates} updates timed, {new['per_sample']:.0f} RF "
          f"updates per sample and output")
    print(f"  this kernel: {new['ns_per_field']:.1f} ns per field update "
          f"({args.ch5_updates / new['seconds']:.0f} updates/s)")
    if runs["old"]:
        old = min(runs["old"], key=lambda r: r["ns_per_field"])
        assert old["updates"] == new["updates"], "the two kernels did not make the same updates"
        print(f"  kernel of {args.old_src}: {old['ns_per_field']:.1f} ns per field update "
              f"({args.ch5_updates / old['seconds']:.0f} updates/s); ratio "
              f"{old['ns_per_field'] / new['ns_per_field']:.2f}x")
    ok = new["ns_per_field"] <= CH5_TARGET_NS_PER_FIELD
    ISSUE27["ch5"] = (f"chapter 5 (Fig 5.2 models) <= {CH5_TARGET_NS_PER_FIELD:.0f} ns per field "
                      f"update: {new['ns_per_field']:.1f} ns", ok)
    print(f"  target: <= {CH5_TARGET_NS_PER_FIELD:.0f} ns per field update: "
          f"{'met' if ok else 'NOT met'}")
    print_load(2 * args.repeat, load0)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workload", nargs="+", choices=("thesis", "raw", "ch6", "ch5",
                                                      "ch5-measure"),
                    default=["thesis", "raw", "ch6", "ch5"], help="workloads to run, in order")
    ap.add_argument("--ch5-samples", type=int, default=50_000,
                    help="bootstrap samples of the ch5 workload's model (Fig 5.2: 50,000)")
    ap.add_argument("--ch5-updates", type=int, default=2_000,
                    help="updates timed in the ch5 workload")
    ap.add_argument("--old-src", default="",
                    help="src directory of another checkout: its kernel is timed beside (ch5)")
    ap.add_argument("--id-samples", type=int, default=20_000,
                    help="i.i.d. Table 6.1 states of the ch6 workload")
    ap.add_argument("--refine-steps", type=int, default=4_000,
                    help="steps of the recorded Fig 6.2 refinement stream")
    ap.add_argument("--perturb-steps", type=int, default=6_000,
                    help="steps of the recorded Fig 6.7 perturbation stream")
    ap.add_argument("--samples", type=int, default=50_000)
    ap.add_argument("--calls", type=int, default=20_000)
    ap.add_argument("--raw-calls", type=int, default=2_000,
                    help="predict_J single calls of the raw workload (at most --calls)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--repeat", type=int, default=3, help="runs; the best figure of each is shown")
    args = ap.parse_args()
    for i, w in enumerate(args.workload):
        if i:
            print()
        if w == "ch5-measure":  # one kernel's figures as JSON (run_ch5's subprocess)
            print(json.dumps(measure_ch5(args)))
            continue
        {"thesis": run_thesis, "raw": run_raw, "ch6": run_ch6, "ch5": run_ch5}[w](args)
    if ISSUE27:
        print("\nissue 27 §1 targets (chosen before measuring; the chapter 5 robot loop's "
              ">= 2,000 steps/s is bench_control.py --chapters 5's):")
        for key in ("ch5", "thesis", "id2", "raw", "table61"):
            if key in ISSUE27:
                text, ok = ISSUE27[key]
                print(f"  {text}: {'met' if ok else 'NOT met'}")


if __name__ == "__main__":
    main()
