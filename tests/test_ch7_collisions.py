"""The two arms' collisions (issue 28 §1): counted with capsule axes, not avoided."""

from __future__ import annotations

import numpy as np
import pytest

from redlearn.experiments.ch7.collisions import (
    ARM_AXES,
    ArmClearance,
    ClosestApproach,
    segment_distances,
)
from redlearn.experiments.ch7.reach import exact_models, goal_pairs, reach
from redlearn.robots.icub_body import ICubBody


def _brute(p0, p1, q0, q1, n=401) -> float:
    s = np.linspace(0, 1, n)[:, None]
    P, Q = p0 + s * (p1 - p0), q0 + s * (q1 - q0)
    return float(np.min(np.linalg.norm(P[:, None] - Q[None], axis=2)))


def test_segment_distances_equal_a_dense_search() -> None:
    rng = np.random.default_rng(0)
    p0, p1, q0, q1 = (rng.normal(size=(200, 3)) for _ in range(4))
    # and the awkward cases: parallel, collinear overlapping, crossing, touching at an end
    p0[:4] = [[0, 0, 0], [0, 0, 0], [-1, 0, 0], [0, 0, 0]]
    p1[:4] = [[1, 0, 0], [2, 0, 0], [1, 0, 0], [1, 0, 0]]
    q0[:4] = [[0, 1, 0], [1, 0, 0], [0, -1, 0], [1, 0, 0]]
    q1[:4] = [[1, 1, 0], [3, 0, 0], [0, 1, 0], [1, 1, 1]]
    d = segment_distances(p0, p1, q0, q1)
    np.testing.assert_allclose(d[:4], [1.0, 0.0, 0.0, 0.0], atol=1e-12)
    brute = np.array([_brute(*x) for x in zip(p0, p1, q0, q1, strict=True)])
    assert np.all(d <= brute + 1e-12)  # never above a sampled pair: it is the minimum
    np.testing.assert_allclose(d, brute, atol=0.02)  # and the grid's spacing bounds the rest


def _segment_distances_by_array_expressions(p0: np.ndarray, p1: np.ndarray, q0: np.ndarray,
                                            q1: np.ndarray) -> np.ndarray:
    """The row-wise numpy expressions :func:`segment_distances` was first written with."""
    d1, d2, r = p1 - p0, q1 - q0, p0 - q0
    a = np.einsum("ij,ij->i", d1, d1)
    e = np.einsum("ij,ij->i", d2, d2)
    b = np.einsum("ij,ij->i", d1, d2)
    c = np.einsum("ij,ij->i", d1, r)
    f = np.einsum("ij,ij->i", d2, r)
    denom = a * e - b * b
    parallel = denom <= 1e-12 * a * e
    s = np.where(parallel, 0.0, np.clip((b * f - c * e) / np.where(parallel, 1.0, denom), 0, 1))
    t = (b * s + f) / e
    s = np.where(t < 0, np.clip(-c / a, 0, 1), np.where(t > 1, np.clip((b - c) / a, 0, 1), s))
    t = np.clip(t, 0, 1)
    gap = (p0 + s[:, None] * d1) - (q0 + t[:, None] * d2)
    return np.sqrt(np.einsum("ij,ij->i", gap, gap))


def test_the_compiled_segment_distances_give_the_bits_of_the_array_expressions() -> None:
    """Random segments at four scales, parallel ones and ones sharing an end, and the arms'
    own segments: the same distances, bit for bit."""
    rng = np.random.default_rng(4)
    for scale in (1e-3, 0.1, 1.0, 10.0):
        p0, p1, q0, q1 = (scale * rng.normal(size=(5000, 3)) for _ in range(4))
        p1[:500] = p0[:500] + 1.7 * (q1[:500] - q0[:500])  # parallel
        q0[500:1000] = p1[500:1000]  # touching at an end
        # nearly parallel: sin² of the angle from 1e-15 to 1e-9, across the 1e-12 threshold
        d2 = q1[1000:1500] - q0[1000:1500]
        tilt = np.cross(d2, rng.normal(size=(500, 3)))
        tilt *= (np.sqrt(np.logspace(-15, -9, 500)) * np.linalg.norm(d2, axis=1)
                 / np.linalg.norm(tilt, axis=1))[:, None]
        p1[1000:1500] = p0[1000:1500] + 0.8 * (d2 + tilt)
        want = _segment_distances_by_array_expressions(p0, p1, q0, q1)
        np.testing.assert_array_equal(segment_distances(p0, p1, q0, q1), want)
    body = ICubBody(17)
    clearance = ArmClearance(body)
    i, j = clearance._i, clearance._j
    for q in body.random_configurations(np.random.default_rng(5), 200):
        P = body.frame_positions(q, clearance._frames)
        left, right = P[:4], P[4:]
        args = (left[i], left[i + 1], right[j], right[j + 1])
        np.testing.assert_array_equal(segment_distances(*args),
                                      _segment_distances_by_array_expressions(*args))


def test_the_clearance_is_the_closest_approach_of_the_arms_axes() -> None:
    body = ICubBody(17)
    clearance = ArmClearance(body)
    Q = body.random_configurations(np.random.default_rng(1), 30)
    for q in Q:
        P = {n: body.frame_positions(q, [body.frame_index(n)])[0]
             for n in ARM_AXES["left_arm"] + ARM_AXES["right_arm"]}
        left = [P[n] for n in ARM_AXES["left_arm"]]
        right = [P[n] for n in ARM_AXES["right_arm"]]
        brute = min(_brute(left[i], left[i + 1], right[j], right[j + 1], 101)
                    for i in range(3) for j in range(3))
        c = clearance(q)
        assert c <= brute + 1e-12 and c > brute - 0.01
        assert c <= np.linalg.norm(body.position(q, "left_hand")
                                   - body.position(q, "right_hand")) + 1e-12
    with pytest.raises(ValueError, match="one arm"):
        ArmClearance(ICubBody(10))


def test_a_reach_reports_every_step_to_its_observer() -> None:
    body = ICubBody(17)
    goals, _ = goal_pairs(body, np.random.default_rng(2), 1)
    seen = []
    q0 = 0.5 * (body.lower + body.upper)
    from redlearn.experiments.ch7.reach import ReachSettings
    reach(body, exact_models(body), goals[0], q0, ReachSettings(duration=0.2), seen.append)
    assert len(seen) == 20 and not np.allclose(seen[0], seen[-1])
    closest = ClosestApproach(ArmClearance(body))
    reach(body, exact_models(body), goals[0], q0, ReachSettings(duration=0.2), closest)
    assert closest.value == pytest.approx(min(ArmClearance(body)(q) for q in seen))
