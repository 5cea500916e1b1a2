"""Compaction of the XCSF population (thesis §2.1.5 "Compaction", after Butz & Herbort 2008;
SPEC.md "Compaction"), compiled with numba.

From the chosen iteration on:

* condensation — the GA keeps selecting and reproducing but does no crossover or mutation, so
  no new condition appears (insertion folds a copy into its identical parent);
* types 1 and 3 — closest-classifier matching replaces d² < 1 matching (type 0: neither this
  nor the next);
* types 2 and 3 — one greedy compaction pass (:func:`greedy_compaction`);
* the RLS gains are reset (P_ii += δ_rls) at ``rls_reset_at`` (by default the same iteration).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from redlearn import numba_cache  # noqa: F401  (grouped cache stamp, first)
from redlearn.learners.xcsf.conditions import dist2
from redlearn.learners.xcsf.params import COMP_TYPE, RLS_SCALE, THETA_SUB
from redlearn.learners.xcsf.population import (
    CCM_ON,
    CONDENSE,
    ERR,
    EXP,
    N_MACRO,
    VOTE,
    Pop,
    Work,
    copy_row,
)
from redlearn.learners.xcsf.rls import reset_gain

#: the error given to inexperienced classifiers when sorting for greedy compaction
INEXPERIENCED_ERROR = 1000.0


@njit(cache=True)
def greedy_compaction(pop: Pop, work: Work, theta_sub: float) -> None:
    """Sort by error (exp < θ_sub counts as ε = 1000; stable on ties); each classifier still
    present absorbs the numerosity of every later one whose condition contains its centre.
    The micro count is unchanged; surviving rows keep their order."""
    n = pop.cnt[N_MACRO]
    key = work.fcap[VOTE]
    order = work.cand
    for a in range(n):  # stable insertion sort of the rows by key (runs once)
        k = pop.stat[a, ERR] if pop.stat[a, EXP] >= theta_sub else INEXPERIENCED_ERROR
        b = a
        while b > 0 and key[b - 1] > k:
            key[b] = key[b - 1]
            order[b] = order[b - 1]
            b -= 1
        key[b] = k
        order[b] = a
    alive = work.inm[1]
    for i in range(n):
        alive[i] = True
    dz = pop.tf.shape[2]
    for a in range(n):
        i = order[a]
        if not alive[i]:
            continue
        centre = pop.cond[i, :dz]
        for b in range(a + 1, n):
            j = order[b]
            if alive[j] and dist2(pop.cond, pop.tf, j, centre) < 1.0:
                pop.num[i] += pop.num[j]
                alive[j] = False
    kept = 0
    for i in range(n):
        if alive[i]:
            if kept != i:
                copy_row(pop, i, pop, kept)
            kept += 1
    for i in range(kept, n):
        pop.num[i] = 0
    pop.cnt[N_MACRO] = kept


@njit(cache=True)
def start_compaction(pop: Pop, work: Work, par: np.ndarray) -> None:
    """Switch condensation on, CCM on (types 1, 3), and compact greedily (types 2, 3)."""
    ctype = int(par[COMP_TYPE])
    pop.cnt[CONDENSE] = 1
    if ctype % 2 == 1:
        pop.cnt[CCM_ON] = 1
    if ctype >= 2:
        greedy_compaction(pop, work, par[THETA_SUB])


@njit(cache=True)
def reset_all_gains(pop: Pop, par: np.ndarray) -> None:
    scale = par[RLS_SCALE]
    for i in range(pop.cnt[N_MACRO]):
        reset_gain(pop.gain, i, scale)
