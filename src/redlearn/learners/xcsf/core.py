"""One XCSF learning iteration and the compiled stream loop (thesis §2.1.5, Algorithm 2;
SPEC.md "Matching" to "Update"), plus the compiled prediction kernels (Eq. 2.16-2.17, 3.2-3.3).

Iteration t on (z, x, y):

1. compaction events due at t (condensation / CCM / greedy compaction, RLS gain reset);
2. match set: d²(z) < 1, or closest-classifier matching once compaction (types 1, 3) or
   ``closest_match`` is on; covering if it is empty (deleting first if the population is full);
3. system prediction ŷ = Σ F_k ŷ_k / Σ F_k over the match set (Eq. 2.16), returned;
4. update of every matching classifier, in the Java order: exp += 1, the RLS step, then the
   error ε += max(1/exp, β)·(Σ_j |ŷ_j − y_j| − ε) from the *post-update* prediction summed over
   outputs, the accuracy κ = 1 if ε ≤ ε₀ else α(ε₀/ε)^ν, the set-size estimate
   as += max(1/exp, β)·(Σ_[M] n − as), and last the fitness F += β(κn / Σ_[M] κn − F);
5. the GA in the match set if due (:mod:`redlearn.learners.xcsf.ga`).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from redlearn import numba_cache  # noqa: F401  (grouped cache stamp, first)
from redlearn.learners.xcsf.compaction import reset_all_gains, start_compaction
from redlearn.learners.xcsf.conditions import (
    all_dist2,
    closest_match,
    cover_condition,
    hard_match,
)
from redlearn.learners.xcsf.deletion import delete_down_to
from redlearn.learners.xcsf.ga import run_ga
from redlearn.learners.xcsf.params import (
    ALPHA,
    BETA,
    CLOSEST,
    COMP_START,
    COVER_RANGE,
    EPS0,
    ERR_INI,
    FIT_INI,
    MAX_POP,
    MIN_STRETCH,
    N_CLOSEST,
    NU,
    OFFSET,
    RLS_LAMBDA,
    RLS_RESET,
    RLS_SCALE,
)
from redlearn.learners.xcsf.population import (
    CCM_ON,
    D2,
    ERR,
    EXP,
    FIT,
    ITER,
    KAPPA,
    N_MACRO,
    N_MICRO,
    NMS,
    PV,
    PW,
    SETSIZE,
    TS,
    XE,
    YP,
    Pop,
    Work,
    add_to_match_set,
    clear_match_set,
)
from redlearn.learners.xcsf.rls import (
    extend_input,
    init_gain,
    linear_predict,
    rls_update,
    rls_update3,
)


@njit(cache=True)
def cover(pop: Pop, work: Work, par: np.ndarray, z: np.ndarray, y: np.ndarray,
          t: float) -> None:  # fmt: skip
    """Covering (SPEC.md "Covering"): a classifier centred on z joins the empty match set."""
    delete_down_to(pop, work, par, int(par[MAX_POP]) - 1)
    i = pop.cnt[N_MACRO]
    cover_condition(pop, i, z, par[MIN_STRETCH], par[COVER_RANGE], work.rot)
    for j in range(pop.beta.shape[1]):
        for k in range(pop.beta.shape[2]):
            pop.beta[i, j, k] = 0.0
        if par[OFFSET] > 0.0:
            pop.beta[i, j, 0] = y[j]
    init_gain(pop.gain, i, par[RLS_SCALE])
    pop.stat[i, FIT] = par[FIT_INI]
    pop.stat[i, ERR] = par[ERR_INI]
    pop.stat[i, EXP] = 0.0
    pop.stat[i, SETSIZE] = 1.0
    pop.stat[i, TS] = t
    pop.num[i] = 1
    pop.cnt[N_MACRO] = i + 1
    pop.cnt[N_MICRO] += 1
    add_to_match_set(work, i)


@njit(cache=True)
def system_predict(pop: Pop, work: Work, xe: np.ndarray, out: np.ndarray) -> None:
    """Fitness-weighted prediction of the match set, Eq. 2.16 (no activity weighting)."""
    yp = work.vec[YP]
    dy = out.shape[0]
    for j in range(dy):
        out[j] = 0.0
    fsum = 0.0
    for m in range(work.ctl[NMS]):
        i = work.ms[m]
        linear_predict(pop.beta, i, xe, yp)
        f = pop.stat[i, FIT]
        fsum += f
        for j in range(dy):
            out[j] += f * yp[j]
    if fsum > 0.0:
        for j in range(dy):
            out[j] /= fsum


@njit(cache=True)
def update_match_set(pop: Pop, work: Work, par: np.ndarray, xe: np.ndarray,
                     y: np.ndarray) -> None:  # fmt: skip
    nms = work.ctl[NMS]
    ms = work.ms
    stat = pop.stat
    beta = par[BETA]
    lam = par[RLS_LAMBDA]
    eps0 = par[EPS0]
    alpha = par[ALPHA]
    nu = par[NU]
    pv = work.vec[PV]
    pw = work.vec[PW]
    yp = work.vec[YP]
    kappa = work.fcap[KAPPA]
    sum_n = 0.0
    for m in range(nms):
        sum_n += pop.num[ms[m]]
    ksum = 0.0
    for m in range(nms):
        i = ms[m]
        stat[i, EXP] += 1.0
        rate = max(1.0 / stat[i, EXP], beta)
        if xe.shape[0] == 3:
            rls_update3(pop.beta, pop.gain, i, xe, y, lam, pv, pw)
        else:
            rls_update(pop.beta, pop.gain, i, xe, y, lam, pv, pw)
        linear_predict(pop.beta, i, xe, yp)
        e = 0.0
        for j in range(y.shape[0]):
            e += abs(yp[j] - y[j])
        err = stat[i, ERR] + rate * (e - stat[i, ERR])
        stat[i, ERR] = err
        stat[i, SETSIZE] += rate * (sum_n - stat[i, SETSIZE])
        k = 1.0 if err <= eps0 else alpha * (eps0 / err) ** nu
        kappa[m] = k
        ksum += k * pop.num[i]
    for m in range(nms):
        i = ms[m]
        rel = kappa[m] * pop.num[i] / ksum if ksum > 0.0 else 1.0 / nms
        stat[i, FIT] += beta * (rel - stat[i, FIT])


@njit(cache=True, inline="always")
def learn_step(pop: Pop, work: Work, off: Pop, par: np.ndarray, z: np.ndarray, x: np.ndarray,
               y: np.ndarray, out: np.ndarray) -> None:  # fmt: skip
    """One learning iteration; ``out`` gets the prediction made before the update."""
    it = pop.cnt[ITER]
    t = float(it)
    if it == int(par[COMP_START]) or it == int(par[RLS_RESET]):
        clear_match_set(work)
        if it == int(par[COMP_START]):
            start_compaction(pop, work, par)
        if it == int(par[RLS_RESET]):
            reset_all_gains(pop, par)
    all_dist2(pop, z, work.fcap[D2])
    if (pop.cnt[CCM_ON] != 0 or par[CLOSEST] > 0.0) and pop.cnt[N_MACRO] > 0:
        closest_match(pop, work, int(par[N_CLOSEST]), pop.rng)
    else:
        hard_match(pop, work)
    if work.ctl[NMS] == 0:
        cover(pop, work, par, z, y, t)
    xe = work.vec[XE, : pop.gain.shape[1]]
    extend_input(x, par[OFFSET], xe)
    system_predict(pop, work, xe, out)
    update_match_set(pop, work, par, xe, y)
    run_ga(pop, work, par, off, z, t)
    pop.cnt[ITER] = it + 1


@njit(cache=True)
def learn_stream(pop: Pop, work: Work, off: Pop, par: np.ndarray, Z: np.ndarray, X: np.ndarray,
                 Y: np.ndarray, out: np.ndarray) -> None:  # fmt: skip
    """Learn the samples (Z[s], X[s], Y[s]) in order; out[s] = prediction before sample s."""
    for s in range(Z.shape[0]):
        learn_step(pop, work, off, par, Z[s], X[s], Y[s], out[s])


@njit(cache=True)
def eval_match(pop: Pop, work: Work, par: np.ndarray, z: np.ndarray, rng: np.ndarray) -> None:
    """Match set for evaluation, with the *evaluation* generator: as in training, except that an
    empty d² < 1 match set falls back to closest-classifier matching instead of covering."""
    all_dist2(pop, z, work.fcap[D2])
    if pop.cnt[CCM_ON] == 0 and par[CLOSEST] == 0.0:
        hard_match(pop, work)
        if work.ctl[NMS] > 0:
            return
    closest_match(pop, work, int(par[N_CLOSEST]), rng)


@njit(cache=True)
def predict_sample(pop: Pop, work: Work, par: np.ndarray, z: np.ndarray, x: np.ndarray,
                   out: np.ndarray, rng: np.ndarray) -> None:  # fmt: skip
    """out = XCSF_predict(M, z, x) for one sample; zeros for an empty model."""
    out[:] = 0.0
    if pop.cnt[N_MACRO] == 0:
        return
    eval_match(pop, work, par, z, rng)
    xe = work.vec[XE, : pop.gain.shape[1]]
    extend_input(x, par[OFFSET], xe)
    system_predict(pop, work, xe, out)


@njit(cache=True)
def predict_batch(pop: Pop, work: Work, par: np.ndarray, Z: np.ndarray, X: np.ndarray,
                  out: np.ndarray, rng: np.ndarray) -> None:  # fmt: skip
    """out[s] = XCSF_predict(M, z_s, x_s) (Eq. 2.16-2.17, 3.12); zeros for an empty model."""
    for s in range(Z.shape[0]):
        predict_sample(pop, work, par, Z[s], X[s], out[s], rng)


@njit(cache=True)
def jacobian_sample(pop: Pop, work: Work, par: np.ndarray, z: np.ndarray, out: np.ndarray,
                    rng: np.ndarray) -> None:  # fmt: skip
    """out (y_dim, x_dim) = Ĵ(z) for one z; zeros for an empty model."""
    out[:, :] = 0.0
    if pop.cnt[N_MACRO] == 0:
        return
    c0 = 1 if par[OFFSET] > 0.0 else 0
    eval_match(pop, work, par, z, rng)
    fsum = 0.0
    for m in range(work.ctl[NMS]):
        i = work.ms[m]
        f = pop.stat[i, FIT]
        fsum += f
        for j in range(out.shape[0]):
            for k in range(out.shape[1]):
                out[j, k] += f * pop.beta[i, j, k + c0]
    if fsum > 0.0:
        for j in range(out.shape[0]):
            for k in range(out.shape[1]):
                out[j, k] /= fsum


@njit(cache=True)
def jacobian_batch(pop: Pop, work: Work, par: np.ndarray, Z: np.ndarray, out: np.ndarray,
                   rng: np.ndarray) -> None:  # fmt: skip
    """out[s] = Ĵ(z_s) = Σ F_k β_k / Σ F_k over the match set, without the offset column
    (SPEC.md "System prediction"; the thesis' Eq. 3.2-3.3 with fitness weights)."""
    for s in range(Z.shape[0]):
        jacobian_sample(pop, work, par, Z[s], out[s], rng)


@njit(cache=True)
def check_inputs(Z: np.ndarray, X: np.ndarray, Y: np.ndarray) -> tuple[int, int, int]:
    """(what, row, column) of the first bad value: what = 1, 2, 3 for a NaN/inf in Z, X, Y,
    4 for z outside [0, 1]; (0, −1, −1) if all is well. One compiled pass, so that checking a
    single sample costs about a microsecond."""
    for s in range(Z.shape[0]):
        for k in range(Z.shape[1]):
            v = Z[s, k]
            if not np.isfinite(v):
                return 1, s, k
            if v < 0.0 or v > 1.0:
                return 4, s, k
    for s in range(X.shape[0]):
        for k in range(X.shape[1]):
            if not np.isfinite(X[s, k]):
                return 2, s, k
    for s in range(Y.shape[0]):
        for k in range(Y.shape[1]):
            if not np.isfinite(Y[s, k]):
                return 3, s, k
    return 0, -1, -1
