"""Where each learner stops as the robot grows (issue 28 §5): one run of a (body, learner,
exploration, seed), its models evaluated at growing sample budgets.

At each budget, learning off (``learn_seconds``: the time spent in the models' ``learn``, the
same for every exploration), each hand's final distance to its goal over held-out goal sets
(:func:`redlearn.experiments.ch7.reach.reach`, from the middle of the joint ranges), and the
learnt Jacobians' error on held-out configurations (relative Frobenius norm, the median over
configurations and hands), a finer measure than the reach, which closes on measured positions
and forgives a poor model; and the fraction of reaches in which the two arms came into
contact (:mod:`redlearn.experiments.ch7.collisions`: not avoided, counted; NaN for one arm),
and on the 20-joint body the gaze's median final angle to its goal (NaN without the neck).
One row per budget, the columns of ``scaling.csv``. The ``analytic`` learner is the baseline
(the exact Jacobians, exploration ``none``, one row at 0 samples).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pandas as pd

from redlearn.experiments.ch7.collisions import ArmClearance, ClosestApproach, has_two_arms
from redlearn.experiments.ch7.exploration import (
    BabblingSettings,
    ProgressGoals,
    ReachableGoals,
    goal_babbling,
    hand_streams,
    random_bootstrap,
)
from redlearn.experiments.ch7.hand_models import make_hand_model
from redlearn.experiments.ch7.reach import (
    ReachSettings,
    exact_models,
    goal_pairs,
    hand_columns,
    n_torso,
    reach,
)
from redlearn.experiments.ch7.scaling_settings import ANALYTIC, run_settings  # noqa: F401
from redlearn.robots.icub_body import GAZE, ICubBody

EXPLORATIONS = ("random", "babbling", "progress")
COLUMNS = ("dof", "learner", "exploration", "seed", "samples", "learn_seconds", "model_size",
           "median_error_m", "p90_error_m", "reached_fraction", "jacobian_error",
           "arms_contact_fraction", "median_gaze_error_rad")
REACHED_M = 0.01
"""A hand within this distance of its goal at the end of the reach has reached it (1 cm)."""


def hand_error_scores(errors: np.ndarray) -> dict[str, float]:
    """The reach's scores of the hands' final distances to their goals (m): median, 90th
    percentile, and the fraction within :data:`REACHED_M`."""
    err = np.asarray(errors, dtype=float)
    return {"median_error_m": float(np.median(err)),
            "p90_error_m": float(np.percentile(err, 90)),
            "reached_fraction": float(np.mean(err < REACHED_M))}


@dataclass(frozen=True)
class ScalingRun:
    """What one job runs: the body's degrees of freedom, the learner and its parameters, the
    exploration, the seed (of the exploration and the learner; the held-out goals and
    configurations have their own, ``test_seed``), the budgets, the test's size and settings."""

    dof: int
    learner: str
    exploration: str
    seed: int
    budgets: tuple[int, ...]
    params: dict[str, Any]
    n_goals: int = 200
    n_jacobian: int = 200
    test_seed: int = 1000
    collision_radius: float = 0.03
    reach: ReachSettings = field(default_factory=ReachSettings)
    babbling: BabblingSettings = field(default_factory=BabblingSettings)

    def __post_init__(self) -> None:
        if self.learner == ANALYTIC:
            if self.exploration != "none":
                raise ValueError(f"the {ANALYTIC} baseline explores nothing: exploration must "
                                 f"be 'none', got {self.exploration!r}")
            return
        if self.exploration not in EXPLORATIONS:
            raise ValueError(f"unknown exploration {self.exploration!r}; expected one of "
                             f"{EXPLORATIONS}")
        if not self.budgets or any(b <= 0 for b in self.budgets) or list(self.budgets) != sorted(
                set(self.budgets)):
            raise ValueError(f"budgets must be increasing positive sample counts, got "
                             f"{self.budgets}")


def jacobian_error(body: ICubBody, models, Q: np.ndarray) -> float:
    """Median over the configurations ``Q`` and the hands of ‖Ĵ − J‖_F / ‖J‖_F (the gaze's
    model is judged by the gaze's final error)."""
    errs = []
    for hand in body.points:
        model, cols = models[hand], hand_columns(body, hand)
        for q in Q:
            J = body.jacobian(q, hand)[:, cols]
            errs.append(np.linalg.norm(model.jacobian(q[cols]) - J) / np.linalg.norm(J))
    return float(np.median(errs))


class ExactHand:
    """The analytic model of a hand in the form of a learnt one: it learns nothing."""

    size = 0

    def __init__(self, jacobian) -> None:
        self.jacobian = jacobian

    def learn(self, *samples) -> None:
        """Nothing to learn (the truth)."""


def run_scaling(run: ScalingRun) -> pd.DataFrame:
    """The rows of one run (see the module docstring)."""
    body = ICubBody(run.dof)
    rng = np.random.default_rng(run.seed)
    test_rng = np.random.default_rng(run.test_seed)
    goals, _ = goal_pairs(body, test_rng, run.n_goals)
    Q_test = body.random_configurations(test_rng, run.n_jacobian)
    q0 = 0.5 * (body.lower + body.upper)
    models = make_models(body, run)
    rows: list[dict[str, Any]] = []

    clearance = ArmClearance(body) if has_two_arms(body) else None

    def test(budget: int, learning: float) -> None:
        fns = {h: m.jacobian for h, m in models.items()}
        errs, gaze, contacts = [], [], 0
        for g in goals:
            closest = None if clearance is None else ClosestApproach(clearance)
            final = reach(body, fns, g, q0, run.reach, closest)
            errs.extend(final[h] for h in body.points)
            gaze.extend([final[GAZE]] if GAZE in final else [])
            contacts += closest is not None and closest.value < 2 * run.collision_radius
        err = np.array(errs)
        rows.append({"dof": run.dof, "learner": run.learner, "exploration": run.exploration,
                     "seed": run.seed, "samples": budget, "learn_seconds": learning,
                     "model_size": sum(m.size for m in models.values()),
                     **hand_error_scores(err),
                     "jacobian_error": jacobian_error(body, models, Q_test),
                     # NaN for a body with one arm: nothing to collide
                     "arms_contact_fraction": contacts / len(goals) if clearance else np.nan,
                     # NaN for a body without the neck
                     "median_gaze_error_rad": float(np.median(gaze)) if gaze else np.nan})

    if run.learner == ANALYTIC:
        test(0, 0.0)
    else:
        explore(body, models, run, rng, test)
    return pd.DataFrame(rows, columns=list(COLUMNS))


def make_models(body: ICubBody, run: ScalingRun) -> dict[str, Any]:
    """Each task's model for ``run``'s learner, before any sample (the exact ones for the
    ``analytic`` baseline); the seed of task i is 10 × seed + i."""
    if run.learner == ANALYTIC:
        return {h: ExactHand(J) for h, J in exact_models(body).items()}
    models = {}
    for i, task in enumerate(body.tasks):
        cols = hand_columns(body, task)
        models[task] = make_hand_model(run.learner, body.lower[cols], body.upper[cols],
                                       run.params, 10 * run.seed + i, n_torso(body),
                                       direction=task == GAZE)
    return models


def explore(body: ICubBody, models: dict[str, Any], run: ScalingRun, rng: np.random.Generator,
            at_budget=None) -> None:
    """Feed the ``models`` ``run``'s exploration up to its largest budget (``rng`` the run's,
    ``default_rng(seed)``), calling ``at_budget(budget, learn_seconds)`` at each budget."""
    n = max(run.budgets)
    if run.exploration == "random":  # all samples drawn first: a budget's models do not
        streams = hand_streams(body, *random_bootstrap(body, rng, n))  # depend on the others
        done, learning = 0, 0.0
        for budget in run.budgets:
            t0 = time.perf_counter()
            for task, (Q, Qd, X, V, (P, R)) in streams.items():
                sl = slice(done, budget)
                models[task].learn(Q[sl], Qd[sl], X[sl], V[sl], (P[sl], R[sl]))
            learning += time.perf_counter() - t0
            done = budget
            if at_budget is not None:
                at_budget(budget, learning)
    else:  # one babbling, the models tested at each budget on the way
        goal_source = ReachableGoals(body) if run.exploration == "babbling" else \
            ProgressGoals(body, rng)
        goal_babbling(body, models, goal_source, n, rng, run.babbling, run.budgets, at_budget)


def run_from_config(dof: int, learner: str, exploration: str, seed: int,
                    cfg: dict[str, Any]) -> pd.DataFrame:
    """One job of the ``ch7`` stage: the run of a (dof, learner, exploration, seed) with the
    settings :func:`run_settings` takes from a config's ``ch7`` section."""
    return run_scaling(ScalingRun(
        dof=int(dof), learner=learner, exploration=exploration, seed=int(seed),
        budgets=tuple(int(b) for b in cfg.get("budgets", ())), params=dict(cfg.get("params", {})),
        n_goals=int(cfg["n_goals"]), n_jacobian=int(cfg["n_jacobian"]),
        test_seed=int(cfg["test_seed"]), collision_radius=float(cfg["collision_radius"]),
        reach=ReachSettings(**cfg["reach"]),
        babbling=BabblingSettings(**cfg.get("babbling", {}))))
