"""Reaching goal pairs with both hands (issue 28 §2): the test of a body's learnt models.

Each hand of the body has a task (its position, 3 rows), taken in priority order (left hand,
then right hand), then a posture task in the last null space that pulls the joints towards the
middle of their ranges; the joint velocities are the k-task projection solution (Eq. 1.34
applied recursively, :func:`redlearn.control.linalg.prioritized_stack`) of the *learnt*
Jacobians, the task errors are measured (the hands' true positions, as the robot's loop
measures them), learning is off. The simulation is kinematic (the joints follow the commanded
velocity, clipped to the joint limits and a velocity bound): the models and the projection are
what is tested, not a dynamics.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

from redlearn.control.linalg import prioritized_stack
from redlearn.robots.icub_body import CHAINS, POINTS, ICubBody

JacobianModel = Callable[[np.ndarray], np.ndarray]
"""A hand's model: the 3 × k Jacobian of its position at the k joints that move it (in the
order of :func:`hand_columns`), given those joints' angles."""


@dataclass(frozen=True)
class ReachSettings:
    """The reach controller: task gain (1/s), posture gain (1/s), time step and duration (s),
    joint speed bound (rad/s)."""

    gain: float = 5.0
    posture_gain: float = 0.5
    dt: float = 0.01
    duration: float = 3.0
    max_speed: float = 2.0

    def __post_init__(self) -> None:
        for name in ("gain", "dt", "duration", "max_speed"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} must be positive, got {getattr(self, name)}")
        if not self.posture_gain >= 0:
            raise ValueError(f"posture_gain must be >= 0, got {self.posture_gain}")


def hand_columns(body: ICubBody, hand: str) -> np.ndarray:
    """The columns (in ``body.joints``) of the joints that move a hand: the torso's, if the
    body has it, then its arm's."""
    chain = POINTS[hand][0]
    return np.concatenate([body.columns("torso"), body.columns(chain)]).astype(int) \
        if CHAINS["torso"][0] in body.joints else body.columns(chain)


def base_frame(hand: str) -> str:
    """The base frame of the arm that moves a hand (``left_arm_base``, ``right_arm_base``)."""
    return f"{POINTS[hand][0]}_base"


def n_torso(body: ICubBody) -> int:
    """How many of a hand's joints (:func:`hand_columns`) are the torso's: they come first."""
    return len(body.columns("torso")) if CHAINS["torso"][0] in body.joints else 0


def exact_models(body: ICubBody) -> dict[str, JacobianModel]:
    """The analytic hand models (the truth), in the form of a learnt one."""
    out = {}
    for hand in body.points:
        cols = hand_columns(body, hand)

        def model(q_sub: np.ndarray, hand: str = hand, cols: np.ndarray = cols) -> np.ndarray:
            q = np.zeros(body.n)  # the joints that do not move this hand do not matter
            q[cols] = q_sub
            return body.jacobian(q, hand)[:, cols]

        out[hand] = model
    return out


def reach(body: ICubBody, models: Mapping[str, JacobianModel], goals: Mapping[str, np.ndarray],
          q0: np.ndarray, settings: ReachSettings = ReachSettings()) -> dict[str, float]:
    """Reach ``goals`` (a position per hand of the body) from ``q0``; the distance of each hand
    to its goal at the end (m)."""
    hands = body.points
    cols = {h: hand_columns(body, h) for h in hands}
    mid = 0.5 * (body.lower + body.upper)
    dims = np.array([3] * len(hands) + [body.n])
    q = np.array(q0, dtype=float)
    steps = int(round(settings.duration / settings.dt))
    # the stacked task Jacobian: each hand's rows are zero outside its joints' columns, the
    # posture's rows the identity; only the hands' blocks change from one step to the next
    J = np.zeros((dims.sum(), body.n))
    J[3 * len(hands):] = np.eye(body.n)
    nu = np.empty(dims.sum())
    for _ in range(steps):
        for i, h in enumerate(hands):
            J[3 * i:3 * i + 3, cols[h]] = models[h](q[cols[h]])
            nu[3 * i:3 * i + 3] = settings.gain * (goals[h] - body.position(q, h))
        nu[3 * len(hands):] = settings.posture_gain * (mid - q)
        qd = np.clip(prioritized_stack(J, nu, dims), -settings.max_speed, settings.max_speed)
        q = np.clip(q + settings.dt * qd, body.lower, body.upper)
    return {h: float(np.linalg.norm(goals[h] - body.position(q, h))) for h in hands}


def goal_pairs(body: ICubBody, rng: np.random.Generator, n: int,
               max_x: float = -0.05) -> tuple[list[dict[str, np.ndarray]], np.ndarray]:
    """``n`` reachable goal sets (one goal per hand, each the hand's position at a random
    configuration in the joint limits) in front of the robot (x < ``max_x`` in ``root_link``,
    whose x points backwards), and the configurations that reach them."""
    goals, qs = [], []
    while len(goals) < n:
        q = body.random_configurations(rng, 1)[0]
        g = {h: body.position(q, h) for h in body.points}
        if all(p[0] < max_x for p in g.values()):
            goals.append(g)
            qs.append(q)
    return goals, np.array(qs)
