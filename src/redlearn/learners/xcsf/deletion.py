"""Deletion by vote (SPEC.md "Deletion"; thesis §2.1.5 "Deletion"), compiled with numba.

Each spin of a roulette over the votes takes one micro-classifier away. The vote of a
classifier is as·n (its set-size estimate times its numerosity), multiplied by F̄/(F/n) when it
is experienced (exp ≥ θ_del) and its fitness per micro-classifier F/n is below δ·F̄, with
F̄ = ΣF/Σn the population's mean fitness per micro-classifier. As in the Java code, the wheel is
built once for all the deletions one insertion (or covering) needs; a spin that lands on a
classifier already brought to zero in this batch is re-rolled, and emptied classifiers are
removed at the end.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from redlearn import numba_cache  # noqa: F401  (grouped cache stamp, first)
from redlearn.learners.xcsf.params import DELTA, THETA_DEL
from redlearn.learners.xcsf.population import (
    EXP,
    FIT,
    N_MACRO,
    N_MICRO,
    SETSIZE,
    VOTE,
    Pop,
    Work,
    remove_row,
)
from redlearn.learners.xcsf.rng import uniform


@njit(cache=True)
def delete_down_to(pop: Pop, work: Work, par: np.ndarray, limit: int) -> None:
    """Delete micro-classifiers until Σn ≤ limit."""
    n = pop.cnt[N_MACRO]
    number = pop.cnt[N_MICRO] - limit
    if number <= 0 or n == 0:
        return
    stat = pop.stat
    num = pop.num
    fsum = 0.0
    for i in range(n):
        fsum += stat[i, FIT]
    mean_fit = fsum / pop.cnt[N_MICRO]
    theta_del = par[THETA_DEL]
    low = par[DELTA] * mean_fit
    wheel = work.fcap[VOTE]  # cumulative votes
    total = 0.0
    for i in range(n):
        k = num[i]
        v = stat[i, SETSIZE] * k
        f = stat[i, FIT] / k
        if stat[i, EXP] >= theta_del and f < low:
            v *= mean_fit / max(f, 1e-300)
        total += v
        wheel[i] = total
    emptied = 0
    deleted = 0
    while deleted < number and emptied < n:
        r = uniform(pop.rng) * total
        lo = 0
        hi = n - 1
        while lo < hi:  # first index with wheel[index] > r
            mid = (lo + hi) >> 1
            if r < wheel[mid]:
                hi = mid
            else:
                lo = mid + 1
        if num[lo] == 0:
            continue  # emptied in this batch: spin again
        num[lo] -= 1
        pop.cnt[N_MICRO] -= 1
        deleted += 1
        if num[lo] == 0:
            emptied += 1
    if emptied > 0:
        for i in range(n - 1, -1, -1):  # from the end, so lower rows stay in place
            if num[i] == 0:
                remove_row(pop, work, i)
