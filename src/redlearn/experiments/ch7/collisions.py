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

from redlearn.robots.icub_body import ICubBody

ARM_AXES: dict[str, tuple[str, ...]] = {
    "left_arm": ("left_arm_base", "l_elbow", "l_wrist_pitch", "left_hand"),
    "right_arm": ("right_arm_base", "r_elbow", "r_wrist_pitch", "right_hand"),
}
"""The frames an arm's capsule axes join, from the shoulder out: shoulder, elbow, wrist,
fingertip (the Pinocchio frames of the elbow and wrist joints)."""


def segment_distances(p0: np.ndarray, p1: np.ndarray, q0: np.ndarray,
                      q1: np.ndarray) -> np.ndarray:
    """The smallest distance between segments [p0, p1] and [q0, q1], row by row (arrays of
    shape (k, 3); segments of nonzero length): the closest points minimise |p(s) - q(t)|² over
    s, t in [0, 1], s first on the infinite lines, then each clamped to its segment."""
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
