"""The steady-state niche GA of XCSF in the match set (thesis §2.1.5 "Evolutionary component",
Algorithm 2 steps 4-8; SPEC.md "GA in the match set", "Insertion"), compiled with numba.

A GA runs when the numerosity-weighted mean time stamp of the match set is θ_GA or more
iterations old. Two parents are chosen by set-size-relative tournament selection (each
micro-classifier takes part with probability τ, the participant with the highest F/n wins;
roulette on F when τ = 0). Their offspring copy condition and β, restart P at δ_rls·I, take
ε·predictionErrorReduction and (F/n)·fitnessReduction, exp = 0, n = 1. Unless the population is
condensing, the two offspring share their mean ε, mean F and mean β, exchange condition
alleles by uniform crossover (probability pX) and are mutated (shape-relative). Insertion
deletes first, then lets an accurate, experienced, more general parent (else a random such
classifier of the match set) subsume a matching offspring, else adds the offspring or raises
the numerosity of an identical condition.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from redlearn import numba_cache  # noqa: F401  (grouped cache stamp, first)
from redlearn.learners.xcsf.conditions import (
    crossover_conditions,
    dist2,
    more_general,
    mutate_condition,
    same_condition,
)
from redlearn.learners.xcsf.deletion import delete_down_to
from redlearn.learners.xcsf.params import (
    EPS0,
    ERR_RED,
    FIT_RED,
    GA_SUBSUME,
    MAX_POP,
    P_MUT,
    P_X,
    RLS_SCALE,
    TAU,
    THETA_GA,
    THETA_SUB,
)
from redlearn.learners.xcsf.population import (
    CONDENSE,
    ERR,
    EXP,
    FIT,
    N_MACRO,
    N_MICRO,
    NMS,
    TRACK,
    TS,
    Pop,
    U,
    V,
    Work,
    copy_row,
)
from redlearn.learners.xcsf.rls import init_gain
from redlearn.learners.xcsf.rng import randint, uniform


@njit(cache=True)
def select_parent(pop: Pop, work: Work, tau: float) -> int:
    """Set-size-relative tournament (Butz et al. 2003) over the match set; roulette if τ = 0."""
    nms = work.ctl[NMS]
    ms = work.ms
    rng = pop.rng
    if tau <= 0.0:
        total = 0.0
        stat = pop.stat
        for k in range(nms):
            total += stat[ms[k], FIT]
        r = uniform(rng) * total
        acc = 0.0
        for k in range(nms):
            acc += stat[ms[k], FIT]
            if acc > r:
                return ms[k]
        return ms[nms - 1]
    q = 1.0 - tau
    num = pop.num
    stat = pop.stat
    while True:
        best = -1
        bestv = -np.inf
        for k in range(nms):
            i = ms[k]
            n = num[i]
            # one of the n micro-classifiers takes part with probability 1 - (1 - τ)^n
            miss = q
            for _ in range(1, n):
                miss *= q
            if uniform(rng) >= miss:
                v = stat[i, FIT] / n
                if v > bestv:
                    best = i
                    bestv = v
        if best >= 0:
            return best


@njit(cache=True)
def reproduce(pop: Pop, p: int, off: Pop, k: int, par: np.ndarray, t: float) -> None:
    copy_row(pop, p, off, k)
    init_gain(off.gain, k, par[RLS_SCALE])
    off.stat[k, ERR] = pop.stat[p, ERR] * par[ERR_RED]
    off.stat[k, FIT] = pop.stat[p, FIT] / pop.num[p] * par[FIT_RED]
    off.stat[k, EXP] = 0.0
    off.stat[k, TS] = t
    off.num[k] = 1


@njit(cache=True)
def crossover_offspring(off: Pop, par: np.ndarray, rng: np.ndarray) -> None:
    """Mean ε, mean F and mean β for both offspring; uniform condition crossover with pX."""
    e = 0.5 * (off.stat[0, ERR] + off.stat[1, ERR])
    f = 0.5 * (off.stat[0, FIT] + off.stat[1, FIT])
    off.stat[0, ERR] = e
    off.stat[1, ERR] = e
    off.stat[0, FIT] = f
    off.stat[1, FIT] = f
    for j in range(off.beta.shape[1]):
        for c in range(off.beta.shape[2]):
            b = 0.5 * (off.beta[0, j, c] + off.beta[1, j, c])
            off.beta[0, j, c] = b
            off.beta[1, j, c] = b
    if uniform(rng) < par[P_X]:
        crossover_conditions(off.cond, 0, 1, rng)


@njit(cache=True)
def is_subsumer(stat: np.ndarray, i: int, par: np.ndarray) -> bool:
    """Experienced (exp > θ_sub) and accurate (ε < ε₀). Takes arrays, not the population
    tuple: a tuple argument costs numba reference counting on each of its arrays per call."""
    return stat[i, EXP] > par[THETA_SUB] and stat[i, ERR] < par[EPS0]


@njit(cache=True)
def find_subsumer(pop: Pop, work: Work, off: Pop, k: int, par: np.ndarray) -> int:
    """A parent that may subsume offspring k, else a random one of the match set, else −1."""
    stat = pop.stat
    cond = pop.cond
    tf = pop.tf
    ocond = off.cond
    otf = off.tf
    v = work.vec[V]
    ctl = work.ctl
    ms = work.ms
    cand = work.cand
    for q in range(2):  # the parents first
        i = ctl[TRACK + q]
        if i >= 0 and is_subsumer(stat, i, par):
            if more_general(cond, tf, i, ocond, otf, k, v):
                return i
    nc = 0
    for m in range(ctl[NMS]):
        i = ms[m]
        if is_subsumer(stat, i, par):
            if more_general(cond, tf, i, ocond, otf, k, v):
                cand[nc] = i
                nc += 1
    if nc > 0:
        return cand[randint(pop.rng, nc)]
    return -1


@njit(cache=True)
def insert_offspring(pop: Pop, work: Work, off: Pop, k: int, z: np.ndarray,
                     par: np.ndarray) -> None:  # fmt: skip
    """GA subsumption (if the offspring matches z), else an identical condition (in the match
    set if the offspring matches, else anywhere in the population) gains one
    micro-classifier, else the offspring is added."""
    matches = dist2(off.cond, off.tf, k, z) < 1.0
    target = -1
    if matches and par[GA_SUBSUME] > 0.0:
        target = find_subsumer(pop, work, off, k, par)
    if target < 0:
        cond = pop.cond
        ocond = off.cond
        if matches:
            ms = work.ms
            for m in range(work.ctl[NMS]):
                if same_condition(cond, ms[m], ocond, k):
                    target = ms[m]
                    break
        else:
            for i in range(pop.cnt[N_MACRO]):
                if same_condition(cond, i, ocond, k):
                    target = i
                    break
    if target >= 0:
        pop.num[target] += 1
    else:
        n = pop.cnt[N_MACRO]
        copy_row(off, k, pop, n)
        pop.cnt[N_MACRO] = n + 1
    pop.cnt[N_MICRO] += 1


@njit(cache=True)
def run_ga(pop: Pop, work: Work, par: np.ndarray, off: Pop, z: np.ndarray, t: float) -> bool:
    """Run the GA in the current match set if it is due; True if it ran."""
    nms = work.ctl[NMS]
    if nms == 0:
        return False
    sn = 0.0
    stn = 0.0
    for m in range(nms):
        i = work.ms[m]
        sn += pop.num[i]
        stn += pop.stat[i, TS] * pop.num[i]
    if t - stn / sn < par[THETA_GA]:
        return False
    for m in range(nms):
        pop.stat[work.ms[m], TS] = t
    for k in range(2):
        p = select_parent(pop, work, par[TAU])
        work.ctl[TRACK + k] = p
        reproduce(pop, p, off, k, par, t)
    condensing = pop.cnt[CONDENSE] != 0
    if not condensing:
        crossover_offspring(off, par, pop.rng)
    for k in range(2):
        if not condensing:
            mutate_condition(off.cond, off.tf, k, par[P_MUT], pop.rng, work.vec[U], work.rot)
    delete_down_to(pop, work, par, max(int(par[MAX_POP]) - 2, 0))
    for k in range(2):
        insert_offspring(pop, work, off, k, z, par)
    work.ctl[TRACK] = -1
    work.ctl[TRACK + 1] = -1
    return True
