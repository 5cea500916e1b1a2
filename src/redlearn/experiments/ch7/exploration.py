"""How the learners' samples are gathered (issue 28 §4), each with the same sample budget.

* :func:`random_bootstrap`: the thesis's way (§4.2, §5.2): configurations drawn uniformly in the
  joint limits, velocities in [−1, 1] rad/s; the models learn afterwards.
* :func:`goal_babbling` (Rolf, Steil & Gienger 2010): goals in task space, one per hand; the
  arm moves towards them along straight task-space paths with the *current* learnt models
  (their Jacobians through the k-task projection, Eq. 1.34), plus exploratory noise, and every
  step is a sample the models learn at once, from the first one. Where the goals come from:
  :class:`ReachableGoals` (each hand's position at a random configuration) or
  :class:`ProgressGoals`, an active choice by learning progress (Oudeyer & Kaplan's intrinsic
  motivation; a SAGG-RIAC-like split of the goal space into regions, goals drawn where the
  competence has been changing most).

A sample is (q, q̇) of the body's joints; each hand's model sees its own joints' part, the
hand's measured position and velocity and its arm base frame's pose (:func:`hand_streams`).
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from redlearn.control.linalg import DEFAULT_TOL, prioritized_stack
from redlearn.experiments.ch7.hand_models import HandModel
from redlearn.experiments.ch7.reach import base_frame, hand_columns, task_layout, task_rows
from redlearn.robots.icub_body import ICubBody


def random_bootstrap(body: ICubBody, rng: np.random.Generator, n: int,
                     max_speed: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """``n`` i.i.d. samples: q uniform in the limits, q̇ uniform in [−max_speed, max_speed]."""
    Q = body.random_configurations(rng, n)
    Qd = rng.uniform(-max_speed, max_speed, size=Q.shape)
    return Q, Qd


def hand_streams(body: ICubBody, Q: np.ndarray, Qd: np.ndarray) -> dict[str, tuple]:
    """Per task (each hand, and the gaze on the 20-joint body), what its model learns from at
    the samples ``Q``, ``Qd``: its joints' angles and velocities, its value (a hand's position,
    the gaze's direction) and velocity, and its sub-chain's base frame pose (positions,
    rotations), all the truth, as the robot measures them."""
    out = {}
    for task in body.tasks:
        cols = hand_columns(body, task)
        base = base_frame(task)
        X, V, P = (np.empty((len(Q), 3)) for _ in range(3))
        R = np.empty((len(Q), 3, 3))
        for t, (q, qd) in enumerate(zip(Q, Qd, strict=True)):
            X[t] = body.task_value(q, task)
            V[t] = body.task_jacobian(q, task) @ qd
            pose = body.pose(q, base)
            P[t], R[t] = pose.position, pose.rotation
        out[task] = (Q[:, cols], Qd[:, cols], X, V, (P, R))
    return out


class ReachableGoals:
    """Goals that can be reached: each hand's position at a configuration drawn uniformly in the
    joint limits."""

    def __init__(self, body: ICubBody) -> None:
        self.body = body

    def draw(self, rng: np.random.Generator) -> dict[str, np.ndarray]:
        q = self.body.random_configurations(rng, 1)[0]
        return {t: self.body.task_value(q, t) for t in self.body.tasks}

    def report(self, goals: Mapping[str, np.ndarray], competence: float) -> None:
        """Nothing to learn from the outcome."""


@dataclass(eq=False)  # regions compare by identity
class _Region:
    low: np.ndarray
    high: np.ndarray
    goals: list[np.ndarray] = field(default_factory=list)
    competences: list[float] = field(default_factory=list)


class ProgressGoals:
    """Goals chosen by learning progress (SAGG-RIAC-like, Baranes & Oudeyer 2010).

    The goal space (the tasks' values, concatenated: the hands' positions, the gaze's
    direction) is the box the hands reach over random
    configurations; it is split into regions, a region in two along its widest axis at the
    median of its goals once it holds ``split_after`` of them. A region's interest is the
    absolute difference between the mean competence of its last ``window`` goals' older and
    newer halves; a goal is drawn uniformly in the whole box with probability ``p_random``,
    else in a region chosen with probability proportional to its interest (uniformly among
    regions if none has any). Competence of a reach: −(final distance) / (initial distance),
    clipped to [−1, 0].
    """

    def __init__(self, body: ICubBody, rng: np.random.Generator, split_after: int = 20,
                 window: int = 10, p_random: float = 0.3, box_samples: int = 2000) -> None:
        self.body = body
        Q = body.random_configurations(rng, box_samples)
        P = np.array([np.concatenate([body.task_value(q, t) for t in body.tasks]) for q in Q])
        self.regions = [_Region(P.min(axis=0), P.max(axis=0))]
        self.split_after, self.window, self.p_random = split_after, window, p_random
        self._last: tuple[_Region, np.ndarray] | None = None

    def _interest(self, r: _Region) -> float:
        c = r.competences[-self.window:]
        if len(c) < 4:
            return 0.0
        half = len(c) // 2
        return abs(float(np.mean(c[half:])) - float(np.mean(c[:half])))

    def draw(self, rng: np.random.Generator) -> dict[str, np.ndarray]:
        whole = _Region(np.min([r.low for r in self.regions], axis=0),
                        np.max([r.high for r in self.regions], axis=0))
        if rng.random() < self.p_random:
            g = rng.uniform(whole.low, whole.high)
            region = next((r for r in self.regions
                           if np.all(g >= r.low) and np.all(g <= r.high)), self.regions[0])
        else:
            w = np.array([self._interest(r) for r in self.regions])
            p = w / w.sum() if w.sum() > 0 else np.full(len(w), 1.0 / len(w))
            region = self.regions[int(rng.choice(len(self.regions), p=p))]
            g = rng.uniform(region.low, region.high)
        self._last = (region, g)
        return {t: g[3 * i:3 * i + 3] for i, t in enumerate(self.body.tasks)}

    def report(self, goals: Mapping[str, np.ndarray], competence: float) -> None:
        if self._last is None:
            return
        region, g = self._last
        region.goals.append(g)
        region.competences.append(float(competence))
        if len(region.goals) >= self.split_after:
            G = np.array(region.goals)
            axis = int(np.argmax(region.high - region.low))
            cut = float(np.median(G[:, axis]))
            if region.low[axis] < cut < region.high[axis]:
                lo_high = region.high.copy()
                lo_high[axis] = cut
                hi_low = region.low.copy()
                hi_low[axis] = cut
                lo, hi = _Region(region.low.copy(), lo_high), _Region(hi_low, region.high.copy())
                for goal, c in zip(region.goals, region.competences, strict=True):
                    (lo if goal[axis] <= cut else hi).goals.append(goal)
                    (lo if goal[axis] <= cut else hi).competences.append(c)
                self.regions.remove(region)
                self.regions += [lo, hi]
        self._last = None


@dataclass(frozen=True)
class BabblingSettings:
    """Goal babbling: steps per goal (dt each, s), task gain (1/s), exploratory noise on the
    joint velocities (rad/s, standard deviation), joint speed bound (rad/s), and the chance of
    going back home (the middle of the joint ranges) after a goal."""

    steps_per_goal: int = 25
    dt: float = 0.02
    gain: float = 5.0
    noise: float = 0.3
    max_speed: float = 2.0
    p_home: float = 0.1


def goal_babbling(body: ICubBody, models: Mapping[str, HandModel], goals, n: int,
                  rng: np.random.Generator, settings: BabblingSettings = BabblingSettings(),
                  checkpoints: Sequence[int] = (), at_checkpoint=None
                  ) -> tuple[np.ndarray, np.ndarray, float]:
    """``n`` samples gathered by goal babbling, the ``models`` learning each as it comes; the
    samples (q, q̇) in order and the seconds spent in the models' ``learn``. ``goals`` is a
    :class:`ReachableGoals` or :class:`ProgressGoals`. After the sample number ``c`` of
    ``checkpoints`` is learnt, ``at_checkpoint(c, learn_seconds)`` is called (the models can
    be tested there: the babbling then goes on where it was)."""
    tasks = body.tasks
    cols = {k: hand_columns(body, k) for k in tasks}
    home = 0.5 * (body.lower + body.upper)
    dims, rows = task_layout(tasks)
    Q, Qd = np.empty((n, body.n)), np.empty((n, body.n))
    J = np.zeros((dims.sum(), body.n))  # each task's rows: zero outside its joints' columns
    nu = np.empty(dims.sum())
    q = home.copy()
    t, learning, marks = 0, 0.0, set(int(c) for c in checkpoints)
    while t < n:
        going_home = t > 0 and rng.random() < settings.p_home
        target = ({k: body.task_value(home, k) for k in tasks} if going_home
                  else goals.draw(rng))
        start = {k: body.task_value(q, k) for k in tasks}
        steps = 0
        for s in range(1, settings.steps_per_goal + 1):
            if t >= n:
                break
            steps += 1
            a = s / settings.steps_per_goal
            for k in tasks:
                J[rows[k], cols[k]] = models[k].jacobian(q[cols[k]])[task_rows(k)]
                path = start[k] + a * (target[k] - start[k])
                feed = (target[k] - start[k]) / (settings.steps_per_goal * settings.dt)
                nu[rows[k]] = (feed + settings.gain * (path - body.task_value(q, k)))[
                    task_rows(k)]
            qd = (prioritized_stack(J, nu, dims, DEFAULT_TOL, 0.0)
                  + settings.noise * rng.normal(size=body.n))
            qd = np.clip(qd, -settings.max_speed, settings.max_speed)
            Q[t], Qd[t] = q, qd
            for k in tasks:
                x = body.task_value(q, k)
                v = body.task_jacobian(q, k) @ qd
                pose = body.pose(q, base_frame(k))
                t0 = time.perf_counter()
                models[k].learn(q[None, cols[k]], qd[None, cols[k]], x[None], v[None],
                                (pose.position[None], pose.rotation[None]))
                learning += time.perf_counter() - t0
            q = np.clip(q + settings.dt * qd, body.lower, body.upper)
            t += 1
            if t in marks and at_checkpoint is not None:
                at_checkpoint(t, learning)
        if not going_home and steps == settings.steps_per_goal:  # a path cut short: not scored
            d0 = sum(float(np.linalg.norm(target[k] - start[k])) for k in tasks)
            d1 = sum(float(np.linalg.norm(target[k] - body.task_value(q, k))) for k in tasks)
            goals.report(target, max(-1.0, -d1 / d0) if d0 > 0 else 0.0)
    return Q, Qd, learning
