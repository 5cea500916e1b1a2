"""The XCSF population as a few contiguous arrays, and the compiled bookkeeping on it.

One row per macro-classifier (SPEC.md "Classifier state"):

* ``cond``  (cap, 2 dz + na): centre | stretches | angles (na = dz(dz−1)/2 rotating, 0 axis);
* ``tf``    (cap, 2, dz, dz): derived linear transforms, [0] = T⁻¹ = diag(1/s)Rᵀ (z to the unit
  ball) and [1] = T = R diag(s) (unit ball to z);
* ``beta``  (cap, dy, dp): local linear model, column 0 the offset coefficient if any;
* ``gain``  (cap, dp, dp): RLS gain matrix P;
* ``stat``  (cap, 5): fitness F, error ε, set-size estimate as, experience exp, GA time stamp ts;
* ``num``   (cap,): numerosity n.

Rows ``0 .. n_macro−1`` are live; ``cnt`` holds n_macro, the micro count Σn, the iteration and
the compaction flags; ``rng`` the training generator. Few, packed arrays keep numba's compile
time and call overhead low.

The match set is a list of row indices plus a membership mask, kept valid when a row is removed
(the last row moves into its place), so that deletion during the GA never leaves a stale index.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from redlearn import numba_cache  # noqa: F401  (grouped cache stamp, first)

# cnt entries
N_MACRO = 0
N_MICRO = 1
ITER = 2
CONDENSE = 3  # GA without crossover / mutation (compaction)
CCM_ON = 4  # closest-classifier matching switched on by compaction
N_COUNTERS = 5

# stat columns
FIT = 0
ERR = 1
SETSIZE = 2
EXP = 3
TS = 4
N_STAT = 5

# tf planes
TINV = 0
TFWD = 1

# Work.fcap rows
D2 = 0
KAPPA = 1
VOTE = 2
# Work.vec rows
XE = 0
YP = 1
PV = 2
PW = 3
U = 4
V = 5
# Work.ctl entries
NMS = 0
TRACK = 1  # two entries: the parents' rows during a GA, −1 once deleted


class Pop(NamedTuple):
    """Population arrays (capacity ``cap`` rows)."""

    cond: np.ndarray
    tf: np.ndarray
    beta: np.ndarray
    gain: np.ndarray
    stat: np.ndarray
    num: np.ndarray
    cnt: np.ndarray
    rng: np.ndarray


class Work(NamedTuple):
    """Scratch space (never saved)."""

    fcap: np.ndarray  # (3, cap): d², accuracies of the match set, deletion votes
    ms: np.ndarray  # (cap,) match-set rows
    cand: np.ndarray  # (cap,) candidate rows (random subsumer)
    inm: np.ndarray  # (2, cap) bool: [0] match-set membership, [1] alive (greedy compaction)
    ctl: np.ndarray  # (3,) int64: match-set size, tracked parents
    vec: np.ndarray  # (6, m) small vectors: x̃ₑ, a prediction, P x̃ₑ, x̃ₑᵀP, mutation step, point
    rot: np.ndarray  # (dz, dz) rotation scratch


def n_angles(z_dim: int, rotating: bool) -> int:
    return z_dim * (z_dim - 1) // 2 if rotating else 0


def pop_spec(cap: int, dz: int, na: int, dy: int, dp: int) -> dict[str, tuple[tuple, type]]:
    """Shape and dtype of every :class:`Pop` array, in field order."""
    return {
        "cond": ((cap, 2 * dz + na), np.float64),
        "tf": ((cap, 2, dz, dz), np.float64),
        "beta": ((cap, dy, dp), np.float64),
        "gain": ((cap, dp, dp), np.float64),
        "stat": ((cap, N_STAT), np.float64),
        "num": ((cap,), np.int64),
        "cnt": ((N_COUNTERS,), np.int64),
        "rng": ((1,), np.uint64),
    }


def work_spec(cap: int, dz: int, dy: int, dp: int) -> dict[str, tuple[tuple, type]]:
    """Shape and dtype of every :class:`Work` array, in field order."""
    return {
        "fcap": ((3, cap), np.float64),
        "ms": ((cap,), np.int64),
        "cand": ((cap,), np.int64),
        "inm": ((2, cap), np.bool_),
        "ctl": ((3,), np.int64),
        "vec": ((6, max(dz, dy, dp)), np.float64),
        "rot": ((dz, dz), np.float64),
    }


def alloc(cap: int, dz: int, na: int, dy: int, dp: int) -> Pop:
    return Pop(**{k: np.zeros(s, d) for k, (s, d) in pop_spec(cap, dz, na, dy, dp).items()})


def init_work(work: Work) -> Work:
    """A fresh scratch space: no match set, no tracked parents."""
    work.ctl[:] = 0
    work.ctl[TRACK:] = -1
    return work


def alloc_work(cap: int, dz: int, dy: int, dp: int) -> Work:
    spec = work_spec(cap, dz, dy, dp)
    return init_work(Work(**{k: np.zeros(s, d) for k, (s, d) in spec.items()}))


@njit(cache=True)
def copy_row(src: Pop, i: int, dst: Pop, j: int) -> None:
    """dst[j] = src[i] for every per-classifier array."""
    for a in range(src.cond.shape[1]):
        dst.cond[j, a] = src.cond[i, a]
    for p in range(2):
        for a in range(src.tf.shape[2]):
            for b in range(src.tf.shape[3]):
                dst.tf[j, p, a, b] = src.tf[i, p, a, b]
    for a in range(src.beta.shape[1]):
        for b in range(src.beta.shape[2]):
            dst.beta[j, a, b] = src.beta[i, a, b]
    for a in range(src.gain.shape[1]):
        for b in range(src.gain.shape[2]):
            dst.gain[j, a, b] = src.gain[i, a, b]
    for a in range(N_STAT):
        dst.stat[j, a] = src.stat[i, a]
    dst.num[j] = src.num[i]


@njit(cache=True)
def remove_row(pop: Pop, work: Work, i: int) -> None:
    """Remove macro-classifier ``i`` (its numerosity already taken off the micro count) by
    moving the last row into it; the match set and the tracked parents follow the move."""
    last = pop.cnt[N_MACRO] - 1
    ms = work.ms
    if work.inm[0, i]:  # drop i from the match set
        n = work.ctl[NMS]
        for k in range(n):
            if ms[k] == i:
                ms[k] = ms[n - 1]
                break
        work.ctl[NMS] = n - 1
        work.inm[0, i] = False
    for k in range(TRACK, TRACK + 2):
        if work.ctl[k] == i:
            work.ctl[k] = -1
    if last != i:
        copy_row(pop, last, pop, i)
        if work.inm[0, last]:
            for k in range(work.ctl[NMS]):
                if ms[k] == last:
                    ms[k] = i
                    break
            work.inm[0, i] = True
            work.inm[0, last] = False
        for k in range(TRACK, TRACK + 2):
            if work.ctl[k] == last:
                work.ctl[k] = i
    pop.num[last] = 0
    pop.cnt[N_MACRO] = last


@njit(cache=True)
def clear_match_set(work: Work) -> None:
    for k in range(work.ctl[NMS]):
        work.inm[0, work.ms[k]] = False
    work.ctl[NMS] = 0


@njit(cache=True)
def add_to_match_set(work: Work, i: int) -> None:
    work.ms[work.ctl[NMS]] = i
    work.ctl[NMS] += 1
    work.inm[0, i] = True
