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

Both see the same q sequence once, in order, with the same maximum population (``--pop``, 350
micro-classifiers by default, the thesis's). Ranges: ``half`` q ~ U[−π/2, π/2]³ (where SPEC.md
reports the peer) and ``full`` q ~ U[0, 2π)³ (the thesis protocol).

Configurations, the same kinds for both sides:

* ``default``: ours with the thesis's ε₀ = 0.1 and the Java defaults (θ_GA = 50); the peer with
  its own defaults (e0 = 0.01, θ_EA = 50);
* ``θ=500``: the same with the GA threshold at 500 (the better θ of an earlier error target × θ
  grid, for both; ``--grid`` runs that whole grid again);
* ``tuned``: the best of a random search with the same budget for both sides, on tuning streams
  and model seeds the benchmark never uses (``--search N`` reruns it and prints the result;
  ``TUNED`` below records what it found, per population size). Ours searches the Java XCSF's
  own parameters (ε₀, α, ν, θ_GA, β, tournament size τ, pX, the covering stretch, the RLS
  initial scale), the peer the matching ones of its own (e0, α, ν, θ_EA, β, selection type and
  tournament size, pX, minimum spread, RLS scale factor); neither searches subsumption (on in
  the Java defaults, off in the peer's).

The table gives learning speed (iterations/s, learning only, after warm-up), relative Jacobian
error ‖Ĵ − J‖_F/‖J‖_F on 2,000 held-out q and MAE of ν on 1,000 held-out (q, q̇), per row over
the seeds. The verdict compares the two ``tuned`` rows, chosen in advance on the tuning streams:
the difference of the Jacobian errors against its standard error over the seeds (Welch, with
the two-sided 5 % t threshold) and the paired t over the seeds (every row of both sides runs on
the same streams). A second line compares the best row of each side on these same seeds, which
is picked after the fact, so its test overstates significance.

Single calls (first section): the control loop calls ``update(q, q̇, ν)`` and ``predict_J(q)``
once per 10 ms step, q a (3,) float64 array in joint units (``z_low``/``z_high`` = 0, 2π), q̇
(3,), ν (2,). They are timed at 350 micro-classifiers (µs per call, best of several repeats),
beside the same sample as a one-row batch (the general path, which single calls used to take)
and beside the batch paths per sample, all in this process.

    .venv/bin/python bench/bench_xcsf.py [--n 150000] [--seeds 20] [--ranges half full]
                                         [--pop 350] [--grid]
    .venv/bin/python bench/bench_xcsf.py --single-only
    .venv/bin/python bench/bench_xcsf.py --search 40 [--pop 350]     # redo the tuning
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

from redlearn.learners.xcsf import XCSF  # noqa: E402
from redlearn.learners.xcsf import protocol as proto  # noqa: E402

RANGES = {"half": (-np.pi / 2, np.pi / 2), "full": (0.0, 2 * np.pi)}

OURS_DEFAULT = {"eps0": 0.1, "theta_ga": 50}
PEER_DEFAULT = {"e0": 0.01, "theta_ea": 50}
#: What ``--search`` found on the full range with 150,000 samples per run, per maximum
#: population: ``--search 40`` at 350, ``--search 20`` at 1,000 (peer runs cost 5x more there);
#: mean Jacobian error on the two tuning streams in the comments.
TUNED = {
    350: {
        "ours": {"eps0": 0.25, "alpha": 1.0, "nu": 15.0, "theta_ga": 800, "beta": 0.05,
                 "selection_tau": 0.8, "p_crossover": 0.5, "min_stretch": 0.1,
                 "cover_range": 0.6, "rls_scale": 1000.0},  # 0.488
        "peer": {"e0": 0.01, "alpha": 0.1, "nu": 10.0, "theta_ea": 800, "beta": 0.2,
                 "select_type": "tournament", "select_size": 0.4, "p_crossover": 1.0,
                 "spread_min": 0.05, "scale_factor": 1000.0},  # 0.504
    },
    1000: {
        "ours": {"eps0": 0.25, "alpha": 0.1, "nu": 10.0, "theta_ga": 800, "beta": 0.05,
                 "selection_tau": 0.6, "p_crossover": 0.8, "min_stretch": 0.01,
                 "cover_range": 0.3, "rls_scale": 3.0},  # 0.336
        "peer": {"e0": 0.01, "theta_ea": 500},  # 0.370: no sampled configuration beat this
    },
}  # fmt: skip
#: tuning streams and model seeds (the benchmark's are 1000 + k and k + 1)
TUNE_STREAMS = (5_000, 5_001)
TUNE_MODEL_SEED = 21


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


def run_ours(s: dict, cfg: dict, seed: int, pop: int) -> dict:
    """Ours on stream ``s``: ``cfg`` holds XCSF keyword arguments (the rest are the defaults)."""
    m = XCSF(3, 3, 2, max_pop=pop, offset=0.0, seed=seed, **cfg)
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


_PEER_TOP = {"e0", "alpha", "nu", "beta"}
_PEER_EA = {"theta_ea", "select_type", "select_size", "p_crossover"}


def peer_model(cfg: dict, n: int, seed: int, pop: int):  # type: ignore[no-untyped-def]
    """The peer with ``cfg`` (its own parameter names; absent ones keep its defaults)."""
    import xcsf  # the peer, measured in bench/ only

    unknown = set(cfg) - _PEER_TOP - _PEER_EA - {"spread_min", "scale_factor"}
    if unknown:
        raise ValueError(f"unknown peer parameters: {sorted(unknown)}")
    cond = {"min": 0.0, "max": 1.0}
    if "spread_min" in cfg:
        cond["spread_min"] = cfg["spread_min"]
    pred: dict = {"x0": 1}
    if "scale_factor" in cfg:
        pred["scale_factor"] = cfg["scale_factor"]
    return xcsf.XCS(
        x_dim=3, y_dim=2, n_actions=1, omp_num_threads=1, random_state=seed, pop_size=pop,
        max_trials=n, perf_trials=n, **{k: v for k, v in cfg.items() if k in _PEER_TOP},
        ea={k: v for k, v in cfg.items() if k in _PEER_EA},
        condition={"type": "hyperellipsoid", "args": cond},
        prediction={"type": "rls_linear", "args": pred},
    )  # fmt: skip


def run_peer(s: dict, cfg: dict, seed: int, pop: int) -> dict:
    n = len(s["z"])
    m = peer_model(cfg, n, seed, pop)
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


RUNNERS = {"ours": run_ours, "peer": run_peer}


def tuned(pop: int) -> tuple[int, dict]:
    """The ``TUNED`` entry for ``pop``, or for the nearest population size searched."""
    key = min(TUNED, key=lambda k: abs(np.log(k / pop)))
    return key, TUNED[key]


def configurations(pop: int, grid: bool) -> tuple[dict[str, tuple[str, dict]], str]:
    """(row name -> (side, configuration), the tuned rows' label). Every side has the same rows
    (one configuration may stand under two names; it is run once)."""
    key, t = tuned(pop)
    tag = "tuned" if key == pop else f"tuned@{key}"
    rows = {
        "ours default": ("ours", OURS_DEFAULT),
        "ours θ=500": ("ours", {**OURS_DEFAULT, "theta_ga": 500}),
        f"ours {tag}": ("ours", t["ours"]),
        "peer default": ("peer", PEER_DEFAULT),
        "peer θ=500": ("peer", {**PEER_DEFAULT, "theta_ea": 500}),
        f"peer {tag}": ("peer", t["peer"]),
    }
    if grid:
        for th in (50, 500):
            for e in (0.1, 0.25):
                rows[f"ours eps0={e:g} θ={th}"] = ("ours", {"eps0": e, "theta_ga": th})
            for e in (0.005, 0.01, 0.02):
                rows[f"peer e0={e:g} θ={th}"] = ("peer", {"e0": e, "theta_ea": th})
    return rows, tag


def sampler(side: str, pop: int):  # type: ignore[no-untyped-def]
    """The random search's configurations for ``side``, a fixed sequence per population size."""
    rng = np.random.default_rng(777 + pop + (0 if side == "ours" else 1))

    def ch(*a):  # type: ignore[no-untyped-def]
        return a[int(rng.integers(len(a)))]

    def ours() -> dict:
        return dict(eps0=ch(0.1, 0.15, 0.25, 0.4), alpha=ch(1.0, 0.3, 0.1), nu=ch(5.0, 10.0, 15.0),
                    theta_ga=ch(200, 500, 800), beta=ch(0.05, 0.1, 0.2),
                    selection_tau=ch(0.4, 0.6, 0.8), p_crossover=ch(0.5, 0.8, 1.0),
                    min_stretch=ch(0.01, 0.05, 0.1), cover_range=ch(0.3, 0.6, 0.99),
                    rls_scale=ch(3.0, 10.0, 30.0, 100.0, 1000.0))  # fmt: skip

    def peer() -> dict:
        return dict(e0=ch(0.002, 0.005, 0.01, 0.02), alpha=ch(1.0, 0.3, 0.1),
                    nu=ch(5.0, 10.0, 15.0), theta_ea=ch(200, 500, 800), beta=ch(0.05, 0.1, 0.2),
                    select_type=ch("roulette", "tournament"), select_size=ch(0.4, 0.6, 0.8),
                    p_crossover=ch(0.5, 0.8, 1.0), spread_min=ch(0.0, 0.05, 0.1),
                    scale_factor=ch(3.0, 10.0, 30.0, 100.0, 1000.0))  # fmt: skip

    return ours if side == "ours" else peer


def search(n_cfg: int, pop: int, n: int) -> None:
    """Same-budget random search on the full range: the current best-known point(s) of each
    side, then ``n_cfg`` sampled configurations each, two tuning streams; prints the best."""
    lo, hi = RANGES["full"]
    streams = [make_stream(n, lo, hi, s) for s in TUNE_STREAMS]
    start = {
        "ours": [{"eps0": 0.25, "theta_ga": 500}, {"eps0": 0.25, "theta_ga": 500, "alpha": 0.1}],
        "peer": [{"e0": 0.01, "theta_ea": 500},
                 {"e0": 0.01, "theta_ea": 500, "spread_min": 0.0}],
    }  # fmt: skip
    print(f"Random search at {pop} micro-classifiers, full range, {n:,} samples, tuning streams "
          f"{TUNE_STREAMS}, {n_cfg} sampled configurations per side\n")  # fmt: skip
    for side in ("ours", "peer"):
        draw = sampler(side, pop)
        cfgs = start[side] + [draw() for _ in range(n_cfg)]
        run = RUNNERS[side]
        scored = []
        for i, c in enumerate(cfgs):
            err = [run(s, c, TUNE_MODEL_SEED + j, pop)["jac"] for j, s in enumerate(streams)]
            scored.append((float(np.mean(err)), i, c))
            print(f"{side} {i:3d}/{len(cfgs)}: {np.mean(err):.3f} {c}", flush=True)
        scored.sort(key=lambda r: r[0])
        print(f"\n{side}: best 5 of {len(cfgs)}")
        for e, i, c in scored[:5]:
            print(f"  {e:.3f}  #{i:<3d} {c}")
        print(f"{side} TUNED[{pop}] = {scored[0][2]}\n")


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


def single_calls(
    n_calls: int = 2_000, repeats: int = 7, seed: int = 5, pop: int = 350
) -> dict[str, dict]:
    """µs per call of update / predict / predict_J on one sample (the control loop's case), the
    same sample as a one-row batch, and the batch path per sample."""
    rng = np.random.default_rng(seed)
    q, qd, nu = proto.kinematics_samples(20_000 + n_calls, rng)
    m = XCSF(3, 3, 2, max_pop=pop, eps0=0.1, offset=0.0, seed=seed,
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


def verdict(ours: list[dict], peer: list[dict]) -> str:
    """Jacobian errors of two rows over the same seeds: the Welch difference against its
    standard error, significant when beyond the two-sided 5 % t quantile (Welch's degrees of
    freedom), then the paired t over the seeds (k − 1 degrees of freedom)."""
    from scipy import stats

    a = np.array([r["jac"] for r in ours])
    b = np.array([r["jac"] for r in peer])
    k = len(a)
    diff = float(b.mean() - a.mean())
    if k < 2 or a.std() + b.std() == 0.0:
        return f"diff {diff:+.3f} (peer − ours); no test with {k} seed(s) or no spread"
    va, vb = a.var(ddof=1) / k, b.var(ddof=1) / k
    se = float(np.sqrt(va + vb))
    df = (va + vb) ** 2 / (va**2 / (k - 1) + vb**2 / (k - 1))
    crit = float(stats.t.ppf(0.975, df))
    z = diff / se
    who = "ours" if diff > 0 else "peer"
    if abs(z) < crit:
        text = f"no significant difference (|diff| = {abs(diff):.3f}, {abs(z):.1f} SE"
    else:
        text = f"{who} more accurate (diff {abs(diff):.3f} = {abs(z):.1f} SE"
    text += f"; 5 % threshold {crit:.2f} SE)"
    d = b - a
    if d.std(ddof=1) > 0:
        t = d.mean() / d.std(ddof=1) * np.sqrt(k)
        tc = float(stats.t.ppf(0.975, k - 1))
        text += (f"; paired over the {k} seeds: t = {t:.1f} (5 % threshold {tc:.2f}), "
                 f"ours lower on {int((d > 0).sum())}/{k}")  # fmt: skip
    return text


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=150_000, help="samples per run")
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--ranges", nargs="+", default=["half", "full"], choices=list(RANGES))
    ap.add_argument("--pop", type=int, default=350,
                    help="max population (micro-classifiers), both learners")  # fmt: skip
    ap.add_argument("--grid", action="store_true",
                    help="also the error target x θ grid (ours ε0 0.1, 0.25; peer e0 0.005, "
                         "0.01, 0.02; θ 50, 500)")  # fmt: skip
    ap.add_argument("--search", type=int, metavar="N",
                    help="instead: the same-budget random search, N sampled configurations per "
                         "side, on the full range and the tuning streams (--seeds, --ranges "
                         "and --grid do not apply)")  # fmt: skip
    ap.add_argument("--single-only", action="store_true", help="only the single-call timings")
    args = ap.parse_args()
    for name, low in (("n", 1), ("seeds", 1), ("pop", 2), ("search", 0)):
        v = getattr(args, name)
        if v is not None and v < low:
            ap.error(f"--{name} must be at least {low}")

    warm = make_stream(2_000, 0.0, 1.0, 99)  # compile / load the numba kernels, load the peer
    run_ours(warm, OURS_DEFAULT, 0, args.pop)
    run_peer(warm, PEER_DEFAULT, 0, args.pop)
    if args.search is not None:
        search(args.search, args.pop, args.n)
        return

    single_calls(n_calls=50, repeats=1)
    print_single_calls(single_calls())
    if args.single_only:
        return

    rows, tag = configurations(args.pop, args.grid)
    print(f"XCSF at {args.pop} micro-classifiers, 3-link arm velocity kinematics, {args.n:,} "
          f"samples, {args.seeds} seeds per row (mean ± sd)\n")  # fmt: skip
    key, _ = tuned(args.pop)
    for side in ("ours", "peer"):
        print(f"{side} {tag} (random search at {key}): {rows[f'{side} {tag}'][1]}")
    print()
    header = (f"{'range':>5} {'learner':>26} | {'iterations/s':>18} | {'Jacobian error':>15} | "
              f"{'MAE nu (m/s)':>15} | {'macro':>5}")  # fmt: skip
    for rname in args.ranges:
        lo, hi = RANGES[rname]
        results: dict[str, list[dict]] = {name: [] for name in rows}
        for k in range(args.seeds):
            s = make_stream(args.n, lo, hi, 1_000 + k)
            done: dict[str, dict] = {}  # a configuration under two names runs once
            for name, (side, cfg) in rows.items():
                ck = side + json.dumps(cfg, sort_keys=True)
                if ck not in done:
                    done[ck] = RUNNERS[side](s, cfg, k + 1, args.pop)
                results[name].append(done[ck])
        print(header)
        print("-" * len(header))
        for name, res in results.items():
            sp, sps = mean_sd(res, "it_s")
            j, js = mean_sd(res, "jac")
            e, es = mean_sd(res, "mae")
            m, _ = mean_sd(res, "macro")
            print(f"{rname:>5} {name:>26} | {sp:9,.0f} ± {sps:7,.0f} | {j:6.3f} ± {js:5.3f} | "
                  f"{e:6.4f} ± {es:6.4f} | {m:5.0f}")  # fmt: skip
        ours = {n: r for n, r in results.items() if rows[n][0] == "ours"}
        peer = {n: r for n, r in results.items() if rows[n][0] == "peer"}
        to, tp = results[f"ours {tag}"], results[f"peer {tag}"]
        jo, jp = mean_sd(to, "jac")[0], mean_sd(tp, "jac")[0]
        speed = mean_sd(to, "it_s")[0] / mean_sd(tp, "it_s")[0]
        print(f"\n{rname}: ours {tag} / peer {tag} (chosen in advance, on the tuning streams): "
              f"Jacobian error ratio {jo / jp:.3f}: {verdict(to, tp)}; "
              f"speed ratio {speed:.2f}")  # fmt: skip
        bo = min(ours, key=lambda n: mean_sd(ours[n], "jac")[0])
        bp = min(peer, key=lambda n: mean_sd(peer[n], "jac")[0])
        jo, jp = mean_sd(ours[bo], "jac")[0], mean_sd(peer[bp], "jac")[0]
        so = np.mean([mean_sd(r, "it_s")[0] for r in ours.values()])
        spp = np.mean([mean_sd(r, "it_s")[0] for r in peer.values()])
        empty = np.mean([r["empty"] for res in peer.values() for r in res])
        print(f"{rname}: best row of each side on these seeds, ours ({bo}) / peer ({bp}): "
              f"Jacobian error ratio {jo / jp:.3f}: {verdict(ours[bo], peer[bp])} (picked after "
              f"the fact: the test overstates significance); speed ratio ours/peer "
              f"{so / spp:.2f} (mean over the rows); peer test points with no matching "
              f"classifier: {empty:.1%}\n")  # fmt: skip


if __name__ == "__main__":
    main()
