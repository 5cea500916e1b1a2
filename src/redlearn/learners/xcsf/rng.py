"""A small counter-based random generator (SplitMix64) for the compiled XCSF kernels.

XCSF is stochastic (covering, selection, crossover, mutation, deletion, closest-classifier
tie-breaks). The kernels draw from a generator whose whole state is one ``uint64`` held in a
numpy array, so that a run is reproducible per seed, the state is saved with the model (no
pickle), and evaluation can use a *separate* generator that never touches the training one
(SPEC.md, "details that matter for faithfulness").

SplitMix64 (Steele, Lea & Flood, 2014) passes BigCrush; one step is an add and two multiplies.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from redlearn import numba_cache  # noqa: F401  (grouped cache stamp, first)

_GOLDEN = np.uint64(0x9E3779B97F4A7C15)
_MIX1 = np.uint64(0xBF58476D1CE4E5B9)
_MIX2 = np.uint64(0x94D049BB133111EB)
_S30 = np.uint64(30)
_S27 = np.uint64(27)
_S31 = np.uint64(31)
_S11 = np.uint64(11)
_TO_UNIT = 1.0 / 9007199254740992.0  # 2**-53

#: Added to the training seed to derive the evaluation generator's seed.
EVAL_STREAM = 0x5DEECE66D


@njit(cache=True)
def next_u64(state: np.ndarray) -> np.uint64:
    """Advance ``state`` (uint64[1]) and return 64 random bits."""
    s = state[0] + _GOLDEN
    state[0] = s
    s = (s ^ (s >> _S30)) * _MIX1
    s = (s ^ (s >> _S27)) * _MIX2
    return s ^ (s >> _S31)


@njit(cache=True)
def uniform(state: np.ndarray) -> float:
    """A double in [0, 1) with 53 random bits."""
    return float(next_u64(state) >> _S11) * _TO_UNIT


@njit(cache=True)
def randint(state: np.ndarray, n: int) -> int:
    """An integer in [0, n) (n ≥ 1); the modulo bias is below 2**-50 for the n used here."""
    return int(next_u64(state) >> _S11) % n


def make_state(seed: int) -> np.ndarray:
    """A fresh generator state for an integer seed (any size, taken modulo 2**64)."""
    s = np.array([int(seed) % (1 << 64)], dtype=np.uint64)
    next_u64(s)  # one mixing step so that nearby seeds start far apart
    return s
