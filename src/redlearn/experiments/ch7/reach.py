"""Reaching goal pairs with both hands (issue 28 §2): the test of a body's learnt models.

Each hand of the body has a task (its position, 3 rows), taken in priority order (left hand,
then right hand), then, on the 20-joint body, the gaze (the head's forward axis towards a
point, 2 rows: lateral and vertical), then a posture task in the last null space that pulls the
joints towards the middle of their ranges; the joint velocities are the k-task projection
solution (Eq. 1.34 applied recursively, :func:`redlearn.control.linalg.prioritized_stack`) of
the *learnt* Jacobians, the task errors are measured (the hands' true positions and the head's
true orientation, as the robot's loop measures them), learning is off. The scaling grid's
plant is kinematic (the joints follow the commanded velocity, clipped to the joint limits and
a velocity bound): the models and the projection are what is tested, not a dynamics; the
same reach runs on PyBullet's ``simulator`` and ``robot`` (:mod:`redlearn.experiments.ch7.
plants`, :mod:`redlearn.experiments.ch7.backends`).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

from redlearn.control.linalg import DEFAULT_TOL, prioritized_stack
from redlearn.experiments.ch7.plants import KinematicPlant, Plant
from redlearn.robots.icub_body import CHAINS, GAZE, GAZE_ROWS, TASK_CHAINS, ICubBody

GAZE_DISTANCE = 1.0
"""How far (m) along the head's axis the gaze's goal point is drawn (:func:`goal_pairs`)."""

JacobianModel = Callable[[np.ndarray], np.ndarray]
"""A task's model: the 3 × k Jacobian of its value (a hand's position, the gaze's direction) at
the k joints that move it (in the order of :func:`hand_columns`), given those joints' angles."""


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


def hand_columns(body: ICubBody, task: str) -> np.ndarray:
    """The columns (in ``body.joints``) of the joints that move a task (a hand, or the gaze):
    the torso's, if the body has it, then its sub-chain's (:data:`TASK_CHAINS`)."""
    chain = TASK_CHAINS[task]
    return np.concatenate([body.columns("torso"), body.columns(chain)]).astype(int) \
        if CHAINS["torso"][0] in body.joints else body.columns(chain)


def base_frame(task: str) -> str:
    """The base frame of the sub-chain that moves a task (``left_arm_base``,
    ``right_arm_base``, ``neck_base``)."""
    return f"{TASK_CHAINS[task]}_base"


def n_torso(body: ICubBody) -> int:
    """How many of a hand's joints (:func:`hand_columns`) are the torso's: they come first."""
    return len(body.columns("torso")) if CHAINS["torso"][0] in body.joints else 0


def task_rows(task: str) -> slice:
    """The rows of a task's 3-row model that the task controls: a hand's 3, the gaze's 2."""
    return GAZE_ROWS if task == GAZE else slice(0, 3)


def task_layout(tasks) -> tuple[np.ndarray, dict[str, slice]]:
    """The stacked tasks' row counts (a hand 3, the gaze 2) and each task's rows, in order."""
    dims = np.array([len(range(3)[task_rows(t)]) for t in tasks], dtype=int)
    starts = np.concatenate([[0], np.cumsum(dims)])
    return dims, {t: slice(starts[i], starts[i + 1]) for i, t in enumerate(tasks)}


def task_error(body: ICubBody, q: np.ndarray, task: str, goal: np.ndarray) -> np.ndarray:
    """The desired task value minus the current one (3): a hand's goal minus its position; for
    the gaze, whose goal is a point to look at, the unit direction from the head to it minus
    the head's forward axis."""
    if task == GAZE:
        to_goal = goal - body.position(q, "head")
        return to_goal / np.linalg.norm(to_goal) - body.gaze_direction(q)
    return goal - body.position(q, task)


def final_error(body: ICubBody, q: np.ndarray, task: str, goal: np.ndarray) -> float:
    """A task's error at the end of a reach: a hand's distance to its goal (m), the angle
    between the gaze and the direction to its goal (rad)."""
    if task == GAZE:
        to_goal = goal - body.position(q, "head")
        c = float(np.dot(to_goal / np.linalg.norm(to_goal), body.gaze_direction(q)))
        return float(np.arccos(np.clip(c, -1.0, 1.0)))
    return float(np.linalg.norm(goal - body.position(q, task)))


def exact_models(body: ICubBody) -> dict[str, JacobianModel]:
    """The analytic task models (the truth), in the form of a learnt one."""
    out = {}
    for task in body.tasks:
        cols = hand_columns(body, task)

        def model(q_sub: np.ndarray, task: str = task, cols: np.ndarray = cols) -> np.ndarray:
            q = np.zeros(body.n)  # the joints that do not move this task do not matter
            q[cols] = q_sub
            return body.task_jacobian(q, task)[:, cols]

        out[task] = model
    return out


def reach(body: ICubBody, models: Mapping[str, JacobianModel], goals: Mapping[str, np.ndarray],
          q0: np.ndarray, settings: ReachSettings = ReachSettings(),
          observe: Callable[[np.ndarray], None] | None = None,
          plant: Plant | None = None) -> dict[str, float]:
    """Reach ``goals`` (a position per hand of the body, and the point the gaze looks at if the
    body has the neck) from ``q0`` on ``plant`` (by default the kinematic one, started at
    ``q0``; a given plant starts where it is); each task's :func:`final_error` at the true
    joints. ``observe``, if given, is called with the true q after every step."""
    tasks = body.tasks
    cols = {t: hand_columns(body, t) for t in tasks}
    mid = 0.5 * (body.lower + body.upper)
    task_dims, rows = task_layout(tasks)
    dims = np.append(task_dims, body.n)
    posture = slice(int(task_dims.sum()), None)
    plant = KinematicPlant(body, q0, settings.dt) if plant is None else plant
    steps = int(round(settings.duration / settings.dt))
    # the stacked task Jacobian: each task's rows are zero outside its joints' columns, the
    # posture's rows the identity; only the tasks' blocks change from one step to the next
    J = np.zeros((dims.sum(), body.n))
    J[posture] = np.eye(body.n)
    nu = np.empty(dims.sum())
    for _ in range(steps):
        q = plant.measured()
        for t in tasks:
            J[rows[t], cols[t]] = models[t](q[cols[t]])[task_rows(t)]
            nu[rows[t]] = settings.gain * task_error(body, q, t, goals[t])[task_rows(t)]
        nu[posture] = settings.posture_gain * (mid - q)
        # tolerance and damping passed: numba's dispatch of omitted defaults costs ~30 µs
        plant.step(np.clip(prioritized_stack(J, nu, dims, DEFAULT_TOL, 0.0),
                           -settings.max_speed, settings.max_speed))
        if observe is not None:
            observe(plant.true())
    q = plant.true()
    return {t: final_error(body, q, t, goals[t]) for t in tasks}


def goal_pairs(body: ICubBody, rng: np.random.Generator, n: int,
               max_x: float = -0.05) -> tuple[list[dict[str, np.ndarray]], np.ndarray]:
    """``n`` reachable goal sets (one goal per hand, each the hand's position at a random
    configuration in the joint limits) in front of the robot (x < ``max_x`` in ``root_link``,
    whose x points backwards), and the configurations that reach them. With the neck, the gaze's
    goal is the point :data:`GAZE_DISTANCE` along the head's axis at that configuration (a
    direction the neck can reach, as the hands' goals are positions they can)."""
    goals, qs = [], []
    while len(goals) < n:
        q = body.random_configurations(rng, 1)[0]
        g = {h: body.position(q, h) for h in body.points}
        if all(p[0] < max_x for p in g.values()):
            if GAZE in body.tasks:  # where the head looks at q: a point 1 m along its axis
                g[GAZE] = body.position(q, "head") + GAZE_DISTANCE * body.gaze_direction(q)
            goals.append(g)
            qs.append(q)
    return goals, np.array(qs)
