"""XCSF parameters: their defaults (those of the Java XCSF, SPEC.md "Defaults") and their layout
in the float64 vector that the compiled kernels read.

Names are the keyword arguments of :class:`redlearn.learners.xcsf.XCSF`; the comment after each
gives the Java name. Integer and boolean parameters are stored as floats in the vector.
"""

from __future__ import annotations

import math

import numpy as np

#: keyword -> (default, Java name). Order fixes the index in the parameter vector.
DEFAULTS: dict[str, tuple[float | int | bool | str | None, str]] = {
    "max_pop": (6400, "maxPopSize"),
    "eps0": (0.01, "epsilon_0"),
    "offset": (1.0, "predictionOffsetValue (0 = no offset)"),
    "condition": ("rotating", "conditionType (rotating | axis)"),
    "min_stretch": (0.01, "minConditionStretch"),
    "cover_range": (0.99, "coverConditionRange"),
    "beta": (0.1, "beta (learning rate of error, set size, fitness)"),
    "delta": (0.1, "delta (deletion fitness fraction)"),
    "alpha": (1.0, "alpha (accuracy fall-off scale)"),
    "nu": (5.0, "nu (accuracy fall-off exponent)"),
    "theta_ga": (50, "theta_GA"),
    "selection_tau": (0.4, "selectionType (tournament fraction; 0 = roulette)"),
    "p_mutation": (1.0, "pM (relative: expected mutated alleles)"),
    "p_crossover": (1.0, "pX"),
    "theta_del": (20, "theta_del"),
    "theta_sub": (20, "theta_sub"),
    "ga_subsumption": (True, "doGASubsumption"),
    "error_reduction": (1.0, "predictionErrorReduction"),
    "fitness_reduction": (0.1, "fitnessReduction"),
    "error_ini": (0.0, "predictionErrorIni"),
    "fitness_ini": (0.01, "fitnessIni"),
    "rls_scale": (1000.0, "rlsInitScaleFactor"),
    "rls_lambda": (1.0, "lambdaRLS"),
    "closest_match": (False, "doNumClosestMatch"),
    "n_closest": (20, "numClosestMatch"),
    "compaction_type": (1, "compactionType (0 none, 1 CCM, 2 greedy, 3 both; all condense)"),
    "compaction_start": (None, "startCompaction·maxLearningIterations (None = never)"),
    "rls_reset_at": (None, "resetRLSPredictionsAfterSteps·maxLearningIterations"),
}

# index of each numeric parameter in the vector the kernels read
EPS0 = 0
ALPHA = 1
NU = 2
BETA = 3
DELTA = 4
THETA_GA = 5
TAU = 6
P_MUT = 7
P_X = 8
THETA_DEL = 9
THETA_SUB = 10
GA_SUBSUME = 11
ERR_RED = 12
FIT_RED = 13
ERR_INI = 14
FIT_INI = 15
RLS_SCALE = 16
RLS_LAMBDA = 17
MIN_STRETCH = 18
COVER_RANGE = 19
OFFSET = 20
MAX_POP = 21
CLOSEST = 22
N_CLOSEST = 23
COMP_TYPE = 24
COMP_START = 25
RLS_RESET = 26
ROTATING = 27
N_PARAMS = 28

_VECTOR = {
    "eps0": EPS0, "alpha": ALPHA, "nu": NU, "beta": BETA, "delta": DELTA,
    "theta_ga": THETA_GA, "selection_tau": TAU, "p_mutation": P_MUT, "p_crossover": P_X,
    "theta_del": THETA_DEL, "theta_sub": THETA_SUB, "ga_subsumption": GA_SUBSUME,
    "error_reduction": ERR_RED, "fitness_reduction": FIT_RED, "error_ini": ERR_INI,
    "fitness_ini": FIT_INI, "rls_scale": RLS_SCALE, "rls_lambda": RLS_LAMBDA,
    "min_stretch": MIN_STRETCH, "cover_range": COVER_RANGE, "offset": OFFSET,
    "max_pop": MAX_POP, "closest_match": CLOSEST, "n_closest": N_CLOSEST,
    "compaction_type": COMP_TYPE,
}  # fmt: skip

_POSITIVE = ("max_pop", "eps0", "alpha", "nu", "beta", "theta_sub", "n_closest", "rls_scale")
_UNIT = ("beta", "delta", "selection_tau", "p_crossover", "rls_lambda")
_NONNEG = ("min_stretch", "cover_range", "theta_ga", "p_mutation", "theta_del",
           "error_reduction", "fitness_reduction", "error_ini", "fitness_ini")  # fmt: skip
_INTS = ("max_pop", "theta_ga", "theta_del", "theta_sub", "n_closest", "compaction_type")


def check(params: dict) -> dict:
    """Validate and normalise a full parameter dict; ValueError names the bad parameter."""
    unknown = set(params) - set(DEFAULTS)
    if unknown:
        raise ValueError(f"unknown XCSF parameters: {sorted(unknown)}")
    p = dict(params)
    for name in _INTS:
        v = p[name]
        if isinstance(v, bool) or int(v) != v:
            raise ValueError(f"{name} must be an integer, got {v!r}")
        p[name] = int(v)
    for name in ("ga_subsumption", "closest_match"):
        p[name] = bool(p[name])
    for name, (default, _) in DEFAULTS.items():
        if isinstance(default, float):
            v = float(p[name])
            if not math.isfinite(v):
                raise ValueError(f"{name} must be finite, got {p[name]!r}")
            p[name] = v
    for name in _POSITIVE:
        if not p[name] > 0:
            raise ValueError(f"{name} must be > 0, got {p[name]!r}")
    for name in _NONNEG:
        if not p[name] >= 0:
            raise ValueError(f"{name} must be >= 0, got {p[name]!r}")
    for name in _UNIT:
        if not 0.0 <= p[name] <= 1.0:
            raise ValueError(f"{name} must be in [0, 1], got {p[name]!r}")
    if p["rls_lambda"] == 0.0:
        raise ValueError("rls_lambda must be in (0, 1]")
    if p["offset"] < 0:
        raise ValueError(f"offset must be >= 0 (0 = no offset), got {p['offset']!r}")
    if p["condition"] not in ("rotating", "axis"):
        raise ValueError(f"condition must be 'rotating' or 'axis', got {p['condition']!r}")
    if p["compaction_type"] not in (0, 1, 2, 3):
        raise ValueError(f"compaction_type must be 0, 1, 2 or 3, got {p['compaction_type']!r}")
    for name in ("compaction_start", "rls_reset_at"):
        v = p[name]
        if v is not None:
            if isinstance(v, bool) or int(v) != v or int(v) < 0:
                raise ValueError(f"{name} must be None or an integer >= 0, got {v!r}")
            p[name] = int(v)
    return p


def to_vector(p: dict) -> np.ndarray:
    """The float64 parameter vector of a checked parameter dict.

    ``compaction_start`` and ``rls_reset_at`` count iterations from 1, as the Java main loop
    does: compaction is on from the ``compaction_start``-th sample, i.e. it is switched on once
    ``compaction_start − 1`` samples have been learnt. The vector holds that sample count."""
    v = np.zeros(N_PARAMS)
    for name, idx in _VECTOR.items():
        v[idx] = float(p[name])
    start = p["compaction_start"]
    reset = p["rls_reset_at"] if p["rls_reset_at"] is not None else start
    v[COMP_START] = -1.0 if start is None else float(max(start - 1, 0))
    v[RLS_RESET] = -1.0 if reset is None else float(max(reset - 1, 0))
    v[ROTATING] = 1.0 if p["condition"] == "rotating" else 0.0
    return v
