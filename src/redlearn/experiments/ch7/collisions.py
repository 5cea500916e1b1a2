"""The two arms' collisions (issue 28 §1): ignored by the controller, and counted.

Neither the reach nor the explorations avoid them: the k-task projection has no collision task,
and the bodies are simulated kinematically (nothing stops one arm passing through the other).
What is measured instead is how close the arms come. Each arm is a chain of capsules whose axes
join the shoulder (the arm's base frame), the elbow, the wrist and the fingertip; the arms are in
contact where an axis of one comes within ``2 * radius`` of an axis of the other
(:func:`arms_clearance`, the smallest distance between the two arms' axes). A body with one arm
has no such contact. The torso, the head and the hands' own volumes are not modelled.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from redlearn import numba_cache  # noqa: F401  (grouped cache stamp, first)
from redlearn.robots.icub_body import ICubBody

ARM_AXES: dict[str, tuple[str, ...]] = {
    "left_arm": ("left_arm_base", "l_elbow", "l_wrist_pitch", "left_hand"),
    "right_arm": ("right_arm_base", "r_elbow", "r_wrist_pitch", "right_hand"),
}
"""The frames an arm's capsule axes join, from the shoulder out: shoulder, elbow, wrist,
fingertip (the Pinocchio frames of the elbow and wrist joints)."""


@njit(cache=True, inline="always")
def _unit_clip(x: float) -> float:
    """x clamped to [0, 1] as ``np.clip(x, 0, 1)`` does (−0.0 becomes +0.0, NaN stays)."""
    x = 0.0 if x <= 0.0 else x
    return 1.0 if x >= 1.0 else x


@njit(cache=True, inline="always")
def _dot3(u: np.ndarray, v: np.ndarray) -> float:
    """u · v summed in the order of numpy's ``einsum("ij,ij->i")`` on C-ordered float64 rows of
    3 (numpy 2.4's x86-64 wheel here, two lanes and no fused multiply-add; measured: the first
    and last products, then the middle one). Another layout or build of numpy may sum otherwise;
    the tests compare the bits."""
    return (u[0] * v[0] + u[2] * v[2]) + u[1] * v[1]


@njit(cache=True, error_model="numpy")  # a zero length gives inf or NaN, as in numpy
def segment_distances(p0: np.ndarray, p1: np.ndarray, q0: np.ndarray,
                      q1: np.ndarray) -> np.ndarray:
    """The smallest distance between segments [p0, p1] and [q0, q1], row by row (arrays of
    shape (k, 3); segments of nonzero length): the closest points minimise |p(s) - q(t)|² over
    s, t in [0, 1], s first on the infinite lines, then each clamped to its segment. Compiled,
    with the operations and their order of the row-wise numpy expressions it replaced, the
    same bits on C-ordered float64 rows (what :class:`ArmClearance` passes; the tests compare)."""
    out = np.empty(p0.shape[0])
    d1, d2, r, gap = np.empty(3), np.empty(3), np.empty(3), np.empty(3)
    for k in range(p0.shape[0]):
        for j in range(3):
            d1[j] = p1[k, j] - p0[k, j]
            d2[j] = q1[k, j] - q0[k, j]
            r[j] = p0[k, j] - q0[k, j]
        a, e, b = _dot3(d1, d1), _dot3(d2, d2), _dot3(d1, d2)
        c, f = _dot3(d1, r), _dot3(d2, r)
        denom = a * e - b * b
        s = 0.0 if denom <= 1e-12 * a * e else _unit_clip((b * f - c * e) / denom)
        t = (b * s + f) / e
        if t < 0:
            s = _unit_clip(-c / a)
        elif t > 1:
            s = _unit_clip((b - c) / a)
        t = _unit_clip(t)
        for j in range(3):
            gap[j] = (p0[k, j] + s * d1[j]) - (q0[k, j] + t * d2[j])
        out[k] = np.sqrt(_dot3(gap, gap))
    return out


class ArmClearance:
    """The smallest distance between the two arms' capsule axes at a configuration of a body
    with both arms (:data:`ARM_AXES`)."""

    def __init__(self, body: ICubBody) -> None:
        if not has_two_arms(body):
            raise ValueError(f"the {body.dof}-DOF body has one arm: nothing to collide")
        self.body = body
        names = ARM_AXES["left_arm"] + ARM_AXES["right_arm"]
        self._frames = np.array([body.frame_index(n) for n in names])
        k = len(ARM_AXES["left_arm"]) - 1  # segments per arm
        self._i, self._j = (a.ravel() for a in np.meshgrid(np.arange(k), np.arange(k),
                                                           indexing="ij"))
        self._k = k

    def __call__(self, q: np.ndarray) -> float:
        P = self.body.frame_positions(q, self._frames)
        left, right = P[:self._k + 1], P[self._k + 1:]
        return float(segment_distances(left[self._i], left[self._i + 1], right[self._j],
                                       right[self._j + 1]).min())


class ClosestApproach:
    """Observes a reach (the ``observe`` of :func:`redlearn.experiments.ch7.reach.reach`): the
    smallest clearance met, in ``value``."""

    def __init__(self, clearance: ArmClearance) -> None:
        self.clearance = clearance
        self.value = np.inf

    def __call__(self, q: np.ndarray) -> None:
        self.value = min(self.value, self.clearance(q))


def has_two_arms(body: ICubBody) -> bool:
    """Whether the body moves both arms (so that they can collide)."""
    return "left_hand" in body.points and "right_hand" in body.points
