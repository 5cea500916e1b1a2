"""Hyperellipsoid conditions of XCSF (thesis §2.1.5, Eq. 2.13-2.14; SPEC.md "Matching",
"Covering", GA mutation/crossover, generality test), compiled with numba.

A condition is a centre c in the condition space [0, 1]^dz, stretches s (the semi-axes) and,
for the rotating ellipsoid, dz(dz−1)/2 angles. Its linear transform is T = R(angles)·diag(s)
(R the product of plane rotations over the pairs (a, b), a < b, in lexicographic order), so
z = c + T·u for u in the unit ball. Matching uses the squared distance

    d²(z) = |T⁻¹ (z − c)|²,   T⁻¹ = diag(1/s)·Rᵀ,

which for the axis-aligned variant (no angles, R = I) is Σ((z_i − c_i)/s_i)². The activity
φ(z) = exp(−d²) of the thesis' Eq. 2.14 only serves to rank classifiers in closest-classifier
matching; a classifier matches when d² < 1 (φ > e⁻¹).

Kernels take the packed arrays of :mod:`redlearn.learners.xcsf.population` and a row index.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from redlearn import numba_cache  # noqa: F401  (grouped cache stamp, first)
from redlearn.learners.xcsf.population import (
    D2,
    N_MACRO,
    NMS,
    TFWD,
    TINV,
    Pop,
    Work,
    clear_match_set,
)
from redlearn.learners.xcsf.rng import randint, uniform

TWO_PI = 2.0 * math.pi


@njit(cache=True)
def set_transforms(cond: np.ndarray, tf: np.ndarray, i: int, rot: np.ndarray) -> None:
    """Fill T = R·diag(s) and T⁻¹ = diag(1/s)·Rᵀ of row i (``rot`` is scratch).

    Angle k belongs to the k-th plane (a, b), a < b, in lexicographic order, and R is the
    product of the plane rotations taken in the reverse order, R = G_last ··· G_first (the
    Java composition), with G_ab(θ) = I except [a,a] = [b,b] = cos θ, [a,b] = −sin θ,
    [b,a] = sin θ."""
    dz = tf.shape[2]
    for a in range(dz):
        for b in range(dz):
            rot[a, b] = 0.0
        rot[a, a] = 1.0
    k = cond.shape[1] - 1
    if k >= 2 * dz:  # rotating
        for a in range(dz - 1, -1, -1):
            for b in range(dz - 1, a, -1):
                ca = math.cos(cond[i, k])
                sa = math.sin(cond[i, k])
                for r in range(dz):  # R <- R · G_ab(angle k)
                    ra = rot[r, a]
                    rb = rot[r, b]
                    rot[r, a] = ca * ra + sa * rb
                    rot[r, b] = -sa * ra + ca * rb
                k -= 1
    for r in range(dz):
        for c in range(dz):
            s = cond[i, dz + c]
            tf[i, TFWD, r, c] = rot[r, c] * s
            tf[i, TINV, c, r] = rot[r, c] / s


@njit(cache=True)
def dist2(cond: np.ndarray, tf: np.ndarray, i: int, z: np.ndarray) -> float:
    """d²(z) = |T⁻¹ (z − c)|² of row i."""
    dz = tf.shape[2]
    d = 0.0
    for r in range(dz):
        s = 0.0
        for c in range(dz):
            s += tf[i, TINV, r, c] * (z[c] - cond[i, c])
        d += s * s
    return d


@njit(cache=True)
def all_dist2(pop: Pop, z: np.ndarray, d2: np.ndarray) -> None:
    """d²(z) of every classifier; most of the time of a prediction (thesis' kinematics: dz 3,
    hundreds of classifiers). For dz = 3 the loops of :func:`dist2` are written out, with the
    same operations in the same order (the same numbers, bit for bit), twice as fast."""
    cond = pop.cond
    tf = pop.tf
    if tf.shape[2] == 3:
        z0, z1, z2 = z[0], z[1], z[2]
        for i in range(pop.cnt[N_MACRO]):
            a0 = z0 - cond[i, 0]
            a1 = z1 - cond[i, 1]
            a2 = z2 - cond[i, 2]
            t = tf[i, TINV]
            d = 0.0
            s = 0.0
            s += t[0, 0] * a0
            s += t[0, 1] * a1
            s += t[0, 2] * a2
            d += s * s
            s = 0.0
            s += t[1, 0] * a0
            s += t[1, 1] * a1
            s += t[1, 2] * a2
            d += s * s
            s = 0.0
            s += t[2, 0] * a0
            s += t[2, 1] * a1
            s += t[2, 2] * a2
            d += s * s
            d2[i] = d
        return
    for i in range(pop.cnt[N_MACRO]):
        d2[i] = dist2(cond, tf, i, z)


@njit(cache=True)
def hard_match(pop: Pop, work: Work) -> None:
    """Match set = every classifier with d² < 1 (``work.fcap[D2]`` filled beforehand)."""
    clear_match_set(work)
    d2 = work.fcap[D2]
    ms = work.ms
    inm = work.inm
    n = 0
    for i in range(pop.cnt[N_MACRO]):
        if d2[i] < 1.0:
            ms[n] = i
            inm[0, i] = True
            n += 1
    work.ctl[NMS] = n


@njit(cache=True)
def closest_match(pop: Pop, work: Work, n_closest: int, rng: np.ndarray) -> None:
    """Closest-classifier matching (SPEC.md "CCM"): rank by activity exp(−d²), i.e. by d², and
    take the closest classifiers until their numerosity sums to ``n_closest`` (or the whole
    population). Ties are broken at random with ``rng``. Never empty if the population is not.
    """
    clear_match_set(work)
    n = pop.cnt[N_MACRO]
    d2 = work.fcap[D2]
    ms = work.ms
    inm = work.inm
    num = pop.num
    total = 0
    nms = 0
    while total < n_closest and nms < n:
        best = -1
        bestd = np.inf
        ties = 0
        for i in range(n):
            if inm[0, i]:
                continue
            d = d2[i]
            if best < 0 or d < bestd:
                best = i
                bestd = d
                ties = 1
            elif d == bestd:
                ties += 1
                if randint(rng, ties) == 0:
                    best = i
        ms[nms] = best
        inm[0, best] = True
        nms += 1
        total += num[best]
    work.ctl[NMS] = nms


@njit(cache=True)
def more_general(cond_g: np.ndarray, tf_g: np.ndarray, g: int, cond_s: np.ndarray,
                 tf_s: np.ndarray, s: int, v: np.ndarray) -> bool:  # fmt: skip
    """Generality test (SPEC.md "Insertion" 4): the end points c_s ± T_s e_a of the axes of
    ellipsoid s, mapped into ellipsoid g, lie in g's closed unit ball."""
    dz = tf_g.shape[2]
    for a in range(2 * dz):
        sign = 1.0 if a < dz else -1.0
        col = a % dz
        for r in range(dz):
            v[r] = cond_s[s, r] + sign * tf_s[s, TFWD, r, col]
        if dist2(cond_g, tf_g, g, v) > 1.0:
            return False
    return True


@njit(cache=True)
def same_condition(cond_a: np.ndarray, i: int, cond_b: np.ndarray, j: int) -> bool:
    """Identical centre, stretches and angles (exact equality)."""
    for k in range(cond_a.shape[1]):
        if cond_a[i, k] != cond_b[j, k]:
            return False
    return True


@njit(cache=True)
def cover_condition(pop: Pop, i: int, z: np.ndarray, min_stretch: float, cover_range: float,
                    rot: np.ndarray) -> None:  # fmt: skip
    """Covering condition: centre z, stretch r0min + U·r0range, angles U[0, 2π)."""
    dz = z.shape[0]
    for r in range(dz):
        pop.cond[i, r] = z[r]
    for r in range(dz):
        pop.cond[i, dz + r] = min_stretch + uniform(pop.rng) * cover_range
    for k in range(2 * dz, pop.cond.shape[1]):
        pop.cond[i, k] = uniform(pop.rng) * TWO_PI
    set_transforms(pop.cond, pop.tf, i, rot)


@njit(cache=True)
def mutate_condition(cond: np.ndarray, tf: np.ndarray, i: int, p_mutation: float,
                     rng: np.ndarray, u: np.ndarray, rot: np.ndarray) -> None:  # fmt: skip
    """Shape-relative mutation (SPEC.md GA "mutate"): each allele mutates with probability
    pM / (2 dz + n_angles).

    * centre: u ~ U[−1, 1) on the selected dimensions, c += T·u (the step follows the
      ellipsoid's own axes; for axis-aligned conditions c_i += u_i s_i), clamped to [0, 1].
      T is the transform held in ``tf``: after a crossover it is still the parent's shape,
      as in the Java code (crossover does not refresh it; this function does, at the end);
    * stretch: s ×= 1 + U or s ×= 1 − U/2, each with probability ½ (factor in [0.5, 2));
    * angle: ± U·π/4, wrapped into [0, 2π).
    """
    dz = tf.shape[2]
    nk = cond.shape[1]
    p = p_mutation / nk
    moved = False
    for r in range(dz):
        u[r] = 0.0
        if uniform(rng) < p:
            u[r] = 2.0 * uniform(rng) - 1.0
            moved = True
    if moved:
        for r in range(dz):
            step = 0.0
            for c in range(dz):
                step += tf[i, TFWD, r, c] * u[c]
            cond[i, r] = min(1.0, max(0.0, cond[i, r] + step))
    for r in range(dz, 2 * dz):
        if uniform(rng) < p:
            if uniform(rng) < 0.5:
                cond[i, r] *= 1.0 + uniform(rng)
            else:
                cond[i, r] *= 1.0 - 0.5 * uniform(rng)
    for k in range(2 * dz, nk):
        if uniform(rng) < p:
            a = (cond[i, k] + (2.0 * uniform(rng) - 1.0) * (0.25 * math.pi)) % TWO_PI
            cond[i, k] = a if a < TWO_PI else 0.0
    set_transforms(cond, tf, i, rot)


@njit(cache=True)
def crossover_conditions(cond: np.ndarray, i: int, j: int, rng: np.ndarray) -> None:
    """Uniform crossover: every centre, stretch and angle element is swapped between rows i and
    j with probability ½ (SPEC.md GA "crossover"). The transforms are *not* refreshed here:
    the mutation that always follows does it (see :func:`mutate_condition`)."""
    for k in range(cond.shape[1]):
        if uniform(rng) < 0.5:
            t = cond[i, k]
            cond[i, k] = cond[j, k]
            cond[j, k] = t
