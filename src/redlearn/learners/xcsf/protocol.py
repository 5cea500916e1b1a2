"""The faithfulness protocol of the XCSF port: the thesis' kinematics setting (§3.1.2, §4.4)
run as the Java XCSF was run for ``tests/reference/xcsf/SPEC.md`` ("The Java XCSF itself"), so
that our figures can be set beside the Java ones (the CI test runs a few seeds, the benchmark
``bench/bench_xcsf_faithfulness.py`` all 20).

Setting: 3-link planar arm, lengths 0.5, 0.4, 0.2 m, links along +y at q = 0, so
x_ee = −(l1 sin q1 + l2 sin q12 + l3 sin q123), y_ee = l1 cos q1 + l2 cos q12 + l3 cos q123.
Each iteration draws q ~ U[0, 2π]³ and q̇ ~ U[−1, 1]³ rad/s and learns (z, x, y) = (q/2π, q̇,
ν = J(q) q̇) (Eq. 3.1); ε₀ = 0.1, 350 micro-classifiers, no offset, compaction type 1 from
iteration 100,000 (gain reset there too), 150,000 iterations, all else default. Measured at
each checkpoint: MAE of ν_x on 1,000 held-out (q, q̇) and the number of macro-classifiers; at the
end, the relative Jacobian error ‖Ĵ − J‖_F / ‖J‖_F (Eq. 3.2-3.3) averaged over 2,000 held-out q.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from redlearn.learners.xcsf import XCSF

LINKS = (0.5, 0.4, 0.2)
CHECKPOINTS = (5_000, 50_000, 100_000, 105_000, 150_000)

#: What the Java XCSF gives on this protocol (20 runs; mean, standard deviation).
JAVA_MAE = {5_000: (0.216, 0.019), 50_000: (0.191, 0.014), 100_000: (0.190, 0.015),
            105_000: (0.174, 0.010), 150_000: (0.186, 0.010)}  # fmt: skip
JAVA_MACRO = {5_000: (326.0, 6.0), 50_000: (329.0, 4.0), 100_000: (327.0, 4.0),
              105_000: (41.0, 3.0), 150_000: (16.8, 2.7)}  # fmt: skip
JAVA_JACOBIAN_ERROR = (0.73, 0.03)
#: predicting ν = 0 gives these (the scale of "barely learns")
ZERO_MAE = 0.262
JAVA_ITER_PER_S = 80_000.0


def forward_kinematics(q: np.ndarray, links: tuple[float, ...] = LINKS) -> np.ndarray:
    """End-effector (x, y) of the planar arm, shape (..., 2)."""
    a = np.cumsum(q, axis=-1)
    l = np.asarray(links)
    return np.stack([-(l * np.sin(a)).sum(-1), (l * np.cos(a)).sum(-1)], axis=-1)


def jacobian(q: np.ndarray, links: tuple[float, ...] = LINKS) -> np.ndarray:
    """J(q) = ∂(x, y)/∂q of the planar arm, shape (..., 2, n) (Eq. 1.12)."""
    a = np.cumsum(q, axis=-1)
    l = np.asarray(links)
    c = l * np.cos(a)
    s = l * np.sin(a)
    # column k sums the links from k on
    cx = np.flip(np.cumsum(np.flip(c, -1), -1), -1)
    sy = np.flip(np.cumsum(np.flip(s, -1), -1), -1)
    return np.stack([-cx, -sy], axis=-2)


def kinematics_samples(
    n: int, rng: np.random.Generator, q_low: float = 0.0, q_high: float = 2 * np.pi
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(q, q̇, ν) with q ~ U[q_low, q_high]³, q̇ ~ U[−1, 1]³, ν = J(q) q̇."""
    q = rng.uniform(q_low, q_high, (n, len(LINKS)))
    qd = rng.uniform(-1.0, 1.0, (n, len(LINKS)))
    nu = np.einsum("tij,tj->ti", jacobian(q), qd)
    return q, qd, nu


def relative_jacobian_error(J_hat: np.ndarray, J: np.ndarray) -> float:
    """Mean over samples of ‖Ĵ − J‖_F / ‖J‖_F."""
    err = np.linalg.norm(J_hat - J, axis=(-2, -1)) / np.linalg.norm(J, axis=(-2, -1))
    return float(np.mean(err))


@dataclass
class RunResult:
    seed: int
    mae: dict[int, float] = field(default_factory=dict)
    macro: dict[int, int] = field(default_factory=dict)
    jacobian_error: float = float("nan")
    seconds_learning: float = 0.0
    iterations: int = 0


def run(seed: int, *, iterations: int = 150_000, compaction_start: int | None = 100_000,
        checkpoints: tuple[int, ...] = CHECKPOINTS, max_pop: int = 350, eps0: float = 0.1,
        **xcsf_kwargs) -> RunResult:  # fmt: skip
    """One run of the protocol; the stream, held-out sets and model all derive from ``seed``."""
    ss = np.random.SeedSequence(seed)
    s_train, s_test, s_jac, s_model = ss.spawn(4)
    q, qd, nu = kinematics_samples(iterations, np.random.default_rng(s_train))
    qt, qdt, nut = kinematics_samples(1_000, np.random.default_rng(s_test))
    qj = np.random.default_rng(s_jac).uniform(0.0, 2 * np.pi, (2_000, len(LINKS)))
    Jj = jacobian(qj)
    z = q / (2 * np.pi)
    zt = qt / (2 * np.pi)
    model = XCSF(3, 3, 2, max_pop=max_pop, eps0=eps0, offset=0.0,
                 seed=int(s_model.generate_state(1)[0]), compaction_start=compaction_start,
                 **xcsf_kwargs)  # fmt: skip
    res = RunResult(seed=seed, iterations=iterations)
    done = 0
    for cp in sorted(c for c in checkpoints if c <= iterations):
        t0 = time.perf_counter()
        model.partial_fit(z[done:cp], qd[done:cp], nu[done:cp])
        res.seconds_learning += time.perf_counter() - t0
        done = cp
        pred = model.predict(zt, qdt)
        res.mae[cp] = float(np.mean(np.abs(pred[:, 0] - nut[:, 0])))
        res.macro[cp] = model.n_macro
    if done < iterations:
        t0 = time.perf_counter()
        model.partial_fit(z[done:], qd[done:], nu[done:])
        res.seconds_learning += time.perf_counter() - t0
    res.jacobian_error = relative_jacobian_error(model.predict_J(qj / (2 * np.pi)), Jj)
    return res


def summarise(results: list[RunResult]) -> dict:
    """Mean and standard deviation (ddof=1 when possible) of every figure over the runs."""

    def ms(v: list[float]) -> tuple[float, float]:
        a = np.asarray(v, dtype=float)
        return float(a.mean()), float(a.std(ddof=1)) if a.size > 1 else 0.0

    cps = sorted(results[0].mae)
    total_s = sum(r.seconds_learning for r in results)
    total_it = sum(r.iterations for r in results)
    return {
        "runs": len(results),
        "mae": {c: ms([r.mae[c] for r in results]) for c in cps},
        "macro": {c: ms([r.macro[c] for r in results]) for c in cps},
        "jacobian_error": ms([r.jacobian_error for r in results]),
        "iter_per_s": total_it / total_s if total_s > 0 else float("nan"),
    }


def table(summary: dict) -> str:
    """Our figures beside the Java ones, as plain text."""
    lines = [
        f"{'iteration':>9} | {'MAE nu_x ours':>15} {'Java':>15} {'ratio':>6} | "
        f"{'macro ours':>12} {'Java':>12} {'ratio':>6}",
        "-" * 90,
    ]
    for c, (m, s) in summary["mae"].items():
        jm, js = JAVA_MAE.get(c, (float("nan"), float("nan")))
        km, ks = summary["macro"][c]
        jkm, jks = JAVA_MACRO.get(c, (float("nan"), float("nan")))
        lines.append(
            f"{c:>9,} | {m:8.3f} ± {s:5.3f} {jm:8.3f} ± {js:5.3f} {m / jm:6.3f} | "
            f"{km:6.1f} ± {ks:4.1f} {jkm:6.1f} ± {jks:4.1f} {km / jkm:6.3f}"
        )
    jm, js = summary["jacobian_error"]
    lines.append("-" * 90)
    lines.append(
        f"final relative Jacobian error: ours {jm:.3f} ± {js:.3f}, "
        f"Java {JAVA_JACOBIAN_ERROR[0]:.2f} ± {JAVA_JACOBIAN_ERROR[1]:.2f} "
        f"(ratio {jm / JAVA_JACOBIAN_ERROR[0]:.3f}); "
        f"runs {summary['runs']}; {summary['iter_per_s']:,.0f} iterations/s"
    )
    return "\n".join(lines)
