"""Benchmark: XCSF learning speed and Jacobian accuracy at 350 micro-classifiers, beside the
PyPI ``xcsf`` package (Preen's XCSF, v1.5) as a peer, on the same stream.

Task: forward velocity kinematics of the 3-link planar arm (lengths 0.5, 0.4, 0.2 m, links
along +y at q = 0). Each sample draws q (uniform in the range below) and q̇ ~ U[−1, 1]³ rad/s.

* ours (thesis §3.1.2, Eq. 3.1-3.3): z = q normalised to [0, 1], x = q̇, y = ν = J(q) q̇, no
  offset; Ĵ(q) = Σ F β / Σ F over the match set (``predict_J``);
* peer (it has no separate condition and prediction inputs): learns the end-effector position
  from the normalised q with linear RLS predictions and hyperellipsoid conditions; its Ĵ is the
  fitness-weighted mean of the local slopes of the matching classifiers (read from its JSON
  population, the nearest one if none matches), divided by the range width. Single-threaded
  (``omp_num_threads=1``).

Both see the same q sequence once, in order, max population 350 micro-classifiers. Ranges:
``half`` q ~ U[−π/2, π/2]³ (where SPEC.md reports the peer) and ``full`` q ~ U[0, 2π)³ (the
thesis protocol). Each side gets the same small parameter grid (its error target, ours ε₀ and
the peer's e0, crossed with the GA threshold θ_GA, which both have) and several seeds; the table
gives learning speed (iterations/s, learning only, after warm-up), relative Jacobian error
‖Ĵ − J‖_F/‖J‖_F on 2,000 held-out q and MAE of ν on 1,000 held-out (q, q̇), then ratios best
against best, with the difference of the Jacobian errors against its standard error over the
seeds (below 2 SE: no significant difference).

Single calls (first section): the control loop calls ``update(q, q̇, ν)`` and ``predict_J(q)``
once per 10 ms step, q a (3,) float64 array in joint units (``z_low``/``z_high`` = 0, 2π), q̇
(3,), ν (2,). They are timed at 350 micro-classifiers (µs per call, best of several repeats),
beside the same sample as a one-row batch (the general path, which single calls used to take)
and beside the batch paths per sample, all in this process.

    .venv/bin/python bench/bench_xcsf.py [--n 150000] [--seeds 4] [--ranges half full] [--pop 350]
    .venv/bin/python bench/bench_xcsf.py --single-only
"""

from __future__ import annotations

import argparse
import copy
import json
import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from redlearn.learners import xcsf_protocol as proto  # noqa: E402
from redlearn.learners.xcsf import XCSF  # noqa: E402

RANGES = {"half": (-np.pi / 2, np.pi / 2), "full": (0.0, 2 * np.pi)}
POP = 350


def make_stream(n: int, lo: float, hi: float, seed: int) -> dict:
    rng = np.random.default_rng(seed)
    q, qd, nu = proto.kinematics_samples(n, rng, lo, hi)
    qt, qdt, nut = proto.kinematics_samples(1_000, rng, lo, hi)
    qj = rng.uniform(lo, hi, (2_000, 3))
    w = hi - lo
    return {
        "z": (q - lo) / w, "qd": qd, "nu": nu, "pos": proto.forward_kinematics(q),
        "zt": (qt - lo) / w, "qdt": qdt, "nut": nut,
        "zj": (qj - lo) / w, "J": proto.jacobian(qj), "width": w,
    }  # fmt: skip


def run_ours(s: dict, eps0: float, theta_ga: int, seed: int) -> dict:
    m = XCSF(3, 3, 2, max_pop=POP, eps0=eps0, theta_ga=theta_ga, offset=0.0, seed=seed)
    t0 = time.perf_counter()
    m.partial_fit(s["z"], s["qd"], s["nu"])
    dt = time.perf_counter() - t0
    J = m.predict_J(s["zj"])
    nu_hat = m.predict(s["zt"], s["qdt"])
    return {
        "it_s": len(s["z"]) / dt,
        "jac": proto.relative_jacobian_error(J, s["J"]),
        "mae": float(np.mean(np.abs(nu_hat - s["nut"]))),
        "macro": m.n_macro,
    }


def peer_jacobian(model, z: np.ndarray, width: float) -> tuple[np.ndarray, float]:
    cls = json.loads(model.json(True, True, True))["classifiers"]
    C = np.array([c["condition"]["center"] for c in cls])
    S = np.array([c["condition"]["spread"] for c in cls])
    W = np.array([c["prediction"]["weights"] for c in cls]).reshape(len(cls), 2, 4)
    F = np.array([c["fitness"] for c in cls])
    d2 = (((z[:, None, :] - C[None]) / S[None]) ** 2).sum(-1)
    M = (d2 < 1.0).astype(float)
    empty = M.sum(1) == 0
    M[empty, np.argmin(d2[empty], axis=1)] = 1.0
    w = M * F[None]
    J = np.einsum("mk,kjd->mjd", w, W[:, :, 1:]) / w.sum(1)[:, None, None]
    return J / width, float(empty.mean())


def run_peer(s: dict, e0: float, theta_ea: int, seed: int) -> dict:
    import xcsf  # the peer, measured in bench/ only

    n = len(s["z"])
    m = xcsf.XCS(
        x_dim=3, y_dim=2, n_actions=1, omp_num_threads=1, random_state=seed, pop_size=POP,
        max_trials=n, perf_trials=n, e0=e0, ea={"theta_ea": theta_ea},
        condition={"type": "hyperellipsoid", "args": {"min": 0.0, "max": 1.0}},
        prediction={"type": "rls_linear", "args": {"x0": 1}},
    )  # fmt: skip
    t0 = time.perf_counter()
    m.fit(s["z"], s["pos"], shuffle=False, verbose=False)
    dt = time.perf_counter() - t0
    J, empty = peer_jacobian(m, s["zj"], s["width"])
    Jt, _ = peer_jacobian(m, s["zt"], s["width"])
    nu_hat = np.einsum("tij,tj->ti", Jt, s["qdt"])
    return {
        "it_s": n / dt,
        "jac": proto.relative_jacobian_error(J, s["J"]),
        "mae": float(np.mean(np.abs(nu_hat - s["nut"]))),
        "macro": int(m.pset_size()),
        "empty": empty,
    }


def _best_us(fn, n: int, repeats: int, fresh=None) -> float:  # type: ignore[no-untyped-def]
    """Best over ``repeats`` of the mean µs per call of fn(k), k < n; ``fresh()`` (untimed)
    gives the state each repeat starts from (the argument fn gets as ``state``)."""
    best = float("inf")
    for _ in range(repeats):
        state = fresh() if fresh is not None else None
        t0 = time.perf_counter()
        for k in range(n):
            fn(k, state)
        best = min(best, time.perf_counter() - t0)
    return best / n * 1e6


def single_calls(n_calls: int = 2_000, repeats: int = 7, seed: int = 5) -> dict[str, dict]:
    """µs per call of update / predict / predict_J on one sample (the control loop's case), the
    same sample as a one-row batch, and the batch path per sample."""
    rng = np.random.default_rng(seed)
    q, qd, nu = proto.kinematics_samples(20_000 + n_calls, rng)
    m = XCSF(3, 3, 2, max_pop=POP, eps0=0.1, offset=0.0, seed=seed,
             z_low=np.zeros(3), z_high=np.full(3, 2 * np.pi))  # fmt: skip
    m.partial_fit(q[:20_000], qd[:20_000], nu[:20_000])
    Q, QD, NU = q[20_000:], qd[20_000:], nu[20_000:]
    rows = [np.mod(r, 2 * np.pi) for r in Q]  # fresh (3,) arrays, as the loop passes
    qds, nus = list(QD), list(NU)
    one = [(Q[k : k + 1], QD[k : k + 1], NU[k : k + 1]) for k in range(n_calls)]

    def fresh() -> XCSF:
        return copy.deepcopy(m)

    t = {"update": {}, "predict": {}, "predict_J": {}}
    t["update"]["single"] = _best_us(lambda k, c: c.update(rows[k], qds[k], nus[k]), n_calls,
                                     repeats, fresh)  # fmt: skip
    t["update"]["one-row batch"] = _best_us(lambda k, c: c.partial_fit(*one[k]), n_calls,
                                            repeats, fresh)  # fmt: skip
    t["update"]["batch per sample"] = _best_us(lambda k, c: c.partial_fit(Q, QD, NU), 1,
                                               repeats, fresh) / n_calls  # fmt: skip
    t["predict"]["single"] = _best_us(lambda k, _: m.predict(rows[k], qds[k]), n_calls, repeats)
    t["predict"]["one-row batch"] = _best_us(lambda k, _: m.predict(*one[k][:2]), n_calls,
                                             repeats)  # fmt: skip
    t["predict"]["batch per sample"] = _best_us(lambda k, _: m.predict(Q, QD), 1,
                                                repeats) / n_calls  # fmt: skip
    t["predict_J"]["single"] = _best_us(lambda k, _: m.predict_J(rows[k]), n_calls, repeats)
    t["predict_J"]["one-row batch"] = _best_us(lambda k, _: m.predict_J(one[k][0]), n_calls,
                                               repeats)  # fmt: skip
    t["predict_J"]["batch per sample"] = _best_us(lambda k, _: m.predict_J(Q), 1,
                                                  repeats) / n_calls  # fmt: skip
    t["model"] = {"macro": m.n_macro, "micro": m.n_micro}
    return t


def print_single_calls(t: dict[str, dict]) -> None:
    load = ", ".join(f"{v:.2f}" for v in os.getloadavg())
    print(f"Single calls at {t['model']['micro']} micro-classifiers ({t['model']['macro']} macro),"
          f" q (3,) in joint units, q̇ (3,), ν (2,); µs per call, best of repeats; "
          f"load average {load}\n")  # fmt: skip
    head = (f"{'call':>9} | {'single':>8} | {'one-row batch':>13} | {'batch/sample':>12} | "
            f"{'one-row/single':>14} | {'single/batch':>12}")  # fmt: skip
    print(head)
    print("-" * len(head))
    for name in ("update", "predict", "predict_J"):
        r = t[name]
        s, o, b = r["single"], r["one-row batch"], r["batch per sample"]
        print(f"{name:>9} | {s:8.2f} | {o:13.2f} | {b:12.2f} | {o / s:14.1f} | {s / b:12.2f}")
    print()


def mean_sd(rows: list[dict], key: str) -> tuple[float, float]:
    a = np.array([r[key] for r in rows], dtype=float)
    return float(a.mean()), float(a.std(ddof=1)) if a.size > 1 else 0.0


def main() -> None:
    global POP
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=150_000, help="samples per run")
    ap.add_argument("--seeds", type=int, default=4)
    ap.add_argument("--ranges", nargs="+", default=["half", "full"], choices=list(RANGES))
    ap.add_argument("--eps0", type=float, nargs="+", default=[0.1, 0.25], help="ours")
    ap.add_argument("--e0", type=float, nargs="+", default=[0.005, 0.01, 0.02], help="peer")
    ap.add_argument("--theta-ga", type=int, nargs="+", default=[50, 500],
                    help="GA threshold θ_GA, both learners (the peer's theta_ea)")
    ap.add_argument("--pop", type=int, default=350,
                    help="max population (micro-classifiers), both learners")
    ap.add_argument("--single-only", action="store_true", help="only the single-call timings")
    args = ap.parse_args()
    POP = args.pop

    single_calls(n_calls=50, repeats=1)  # compile / load the kernels
    print_single_calls(single_calls())
    if args.single_only:
        return

    warm = make_stream(2_000, 0.0, 1.0, 99)  # compile / load the numba kernels, load the peer
    run_ours(warm, 0.1, 50, 0)
    run_peer(warm, 0.01, 50, 0)

    print(f"XCSF at {POP} micro-classifiers, 3-link arm velocity kinematics, {args.n:,} samples,"
          f" {args.seeds} seeds per row (mean ± sd)\n")  # fmt: skip
    header = (f"{'range':>5} {'learner':>26} | {'iterations/s':>16} | {'Jacobian error':>15} | "
              f"{'MAE nu (m/s)':>15} | {'macro':>5}")  # fmt: skip
    for rname in args.ranges:
        lo, hi = RANGES[rname]
        streams = [make_stream(args.n, lo, hi, 1_000 + k) for k in range(args.seeds)]
        results: dict[str, list[dict]] = {}
        for th in args.theta_ga:
            for e in args.eps0:
                results[f"ours eps0={e:g} θ={th}"] = [run_ours(s, e, th, k + 1)
                                                      for k, s in enumerate(streams)]
            for e in args.e0:
                results[f"peer e0={e:g} θ={th}"] = [run_peer(s, e, th, k + 1)
                                                    for k, s in enumerate(streams)]
        print(header)
        print("-" * len(header))
        for name, rows in results.items():
            sp, sps = mean_sd(rows, "it_s")
            j, js = mean_sd(rows, "jac")
            e, es = mean_sd(rows, "mae")
            k, _ = mean_sd(rows, "macro")
            print(f"{rname:>5} {name:>26} | {sp:9,.0f} ± {sps:5,.0f} | {j:6.3f} ± {js:5.3f} | "
                  f"{e:6.4f} ± {es:6.4f} | {k:5.0f}")  # fmt: skip
        ours = {n: r for n, r in results.items() if n.startswith("ours")}
        peer = {n: r for n, r in results.items() if n.startswith("peer")}
        bo = min(ours, key=lambda n: mean_sd(ours[n], "jac")[0])
        bp = min(peer, key=lambda n: mean_sd(peer[n], "jac")[0])
        (jo, so_), (jp, sp_) = mean_sd(ours[bo], "jac"), mean_sd(peer[bp], "jac")
        # the difference against its standard error over the seeds (Welch)
        se = float(np.hypot(so_, sp_)) / np.sqrt(args.seeds)
        z = (jp - jo) / se if se > 0 else float("inf") * np.sign(jp - jo)
        if abs(z) < 2.0:
            verdict = f"no significant difference (|diff| = {abs(jp - jo):.3f}, {abs(z):.1f} SE)"
        else:
            verdict = (f"{'ours' if jo < jp else 'peer'} more accurate "
                       f"(diff {abs(jp - jo):.3f} = {abs(z):.1f} SE)")
        so = np.mean([mean_sd(r, "it_s")[0] for r in ours.values()])
        spp = np.mean([mean_sd(r, "it_s")[0] for r in peer.values()])
        empty = np.mean([r["empty"] for rows in peer.values() for r in rows])
        print(f"\n{rname}: best ours ({bo}) / best peer ({bp}): Jacobian error ratio "
              f"{jo / jp:.3f}: {verdict}; "
              f"speed ratio ours/peer {so / spp:.2f} (mean over the rows); peer test points "
              f"with no matching classifier: {empty:.1%}\n")  # fmt: skip


if __name__ == "__main__":
    main()
