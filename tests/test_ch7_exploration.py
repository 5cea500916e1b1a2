"""Chapter 7's explorations (issue 28 §4): the random bootstrap, goal babbling with reachable
goals or goals chosen by learning progress, all within the joint limits and reproducible."""

from __future__ import annotations

import numpy as np
import pytest

from redlearn.experiments.ch7.exploration import (
    BabblingSettings,
    ProgressGoals,
    ReachableGoals,
    goal_babbling,
    hand_streams,
    random_bootstrap,
)
from redlearn.experiments.ch7.hand_models import make_hand_model
from redlearn.experiments.ch7.reach import exact_models, hand_columns
from redlearn.robots.icub_body import ICubBody

LWPR = dict(init_D=2.0, update_D=True, init_alpha=1e4, w_gen=0.2, penalty=1e-6, meta=False)


@pytest.fixture(scope="module")
def body() -> ICubBody:
    return ICubBody(10)


class ExactHand:
    """The analytic Jacobian in a learner's clothes; it records what it is taught."""

    def __init__(self, body: ICubBody, hand: str) -> None:
        self.J = exact_models(body)[hand]
        self.seen = 0

    def learn(self, Q, Qd, X, V) -> None:
        self.seen += len(Q)

    def jacobian(self, q):
        return self.J(q)

    size = 0


def test_the_random_bootstrap_and_the_hands_streams(body) -> None:
    Q, Qd = random_bootstrap(body, np.random.default_rng(0), 50)
    assert Q.shape == Qd.shape == (50, 10)
    assert np.all((Q >= body.lower) & (Q <= body.upper)) and np.abs(Qd).max() <= 1.0
    (Qh, Qdh, X, V), = hand_streams(body, Q, Qd).values()
    cols = hand_columns(body, "left_hand")
    np.testing.assert_array_equal(Qh, Q[:, cols])
    np.testing.assert_allclose(X[7], body.position(Q[7], "left_hand"), atol=0)
    np.testing.assert_allclose(V[7], body.jacobian(Q[7], "left_hand") @ Qd[7], atol=1e-15)


def test_goal_babbling_with_exact_models_follows_its_paths(body) -> None:
    """Without noise, the analytic Jacobians take the hand most of the way along each 25-step
    straight path to its goal (a path may leave the workspace, the speed bound may lag);
    a model that knows nothing (a zero Jacobian) does not move it (competence −1)."""

    class Recording(ReachableGoals):
        def __init__(self, body: ICubBody) -> None:
            super().__init__(body)
            self.competences: list[float] = []

        def report(self, goals, competence) -> None:
            self.competences.append(competence)

    class Zero(ExactHand):
        def jacobian(self, q):
            return np.zeros((3, len(q)))

    settings = BabblingSettings(noise=0.0, p_home=0.0)
    runs = {}
    for name, model in (("exact", ExactHand(body, "left_hand")), ("zero", Zero(body, "left_hand"))):
        goals = Recording(body)
        Q, Qd = goal_babbling(body, {"left_hand": model}, goals, 500, np.random.default_rng(1),
                              settings)
        assert model.seen == 500 and Q.shape == (500, 10)
        assert np.all((Q >= body.lower) & (Q <= body.upper))
        runs[name] = np.median(goals.competences)
    assert runs["exact"] > -0.3, runs
    assert runs["zero"] == -1.0, runs


def test_goal_babbling_learns_from_the_first_sample_and_is_reproducible(body) -> None:
    runs = []
    for _ in range(2):
        cols = hand_columns(body, "left_hand")
        models = {"left_hand": make_hand_model("lwpr", body.lower[cols], body.upper[cols],
                                               LWPR, 0)}
        rng = np.random.default_rng(2)
        Q, Qd = goal_babbling(body, models, ProgressGoals(body, rng, box_samples=200), 300, rng)
        runs.append((Q, Qd, models["left_hand"].size))
    assert runs[0][2] > 0
    np.testing.assert_array_equal(runs[0][0], runs[1][0])
    np.testing.assert_array_equal(runs[0][1], runs[1][1])
    assert np.std(runs[0][0], axis=0).max() > 0.05  # it moved


def test_progress_goals_split_their_regions_and_stay_in_the_box(body) -> None:
    rng = np.random.default_rng(3)
    goals = ProgressGoals(body, rng, split_after=10, box_samples=300)
    low, high = goals.regions[0].low.copy(), goals.regions[0].high.copy()
    for k in range(60):
        g = goals.draw(rng)["left_hand"]
        assert np.all(g >= low) and np.all(g <= high)
        goals.report({"left_hand": g}, -1.0 if k % 2 else -0.1 * (k % 7))
    assert len(goals.regions) >= 3
    assert sum(len(r.goals) for r in goals.regions) == 60


def test_an_unknown_learner_is_an_error(body) -> None:
    with pytest.raises(ValueError, match="unknown learner 'gp'"):
        make_hand_model("gp", body.lower, body.upper, {}, 0)
