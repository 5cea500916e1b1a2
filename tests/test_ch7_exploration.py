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

    def learn(self, Q, Qd, X, V, base) -> None:
        self.seen += len(Q)

    def jacobian(self, q):
        return self.J(q)

    size = 0


def test_the_random_bootstrap_and_the_hands_streams(body) -> None:
    Q, Qd = random_bootstrap(body, np.random.default_rng(0), 50)
    assert Q.shape == Qd.shape == (50, 10)
    assert np.all((Q >= body.lower) & (Q <= body.upper)) and np.abs(Qd).max() <= 1.0
    (Qh, Qdh, X, V, (P, R)), = hand_streams(body, Q, Qd).values()
    cols = hand_columns(body, "left_hand")
    np.testing.assert_array_equal(Qh, Q[:, cols])
    np.testing.assert_allclose(X[7], body.position(Q[7], "left_hand"), atol=0)
    np.testing.assert_allclose(V[7], body.jacobian(Q[7], "left_hand") @ Qd[7], atol=1e-15)
    pose = body.pose(Q[7], "left_arm_base")
    np.testing.assert_array_equal(P[7], pose.position)
    np.testing.assert_array_equal(R[7], pose.rotation)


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
        Q, Qd, _ = goal_babbling(body, {"left_hand": model}, goals, 500, np.random.default_rng(1),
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
        Q, Qd, _ = goal_babbling(body, models, ProgressGoals(body, rng, box_samples=200), 300,
                                 rng)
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


class _Exact:
    """A sub-model answering predict_J(x) -> (value, Jacobian) from a function of x."""

    def __init__(self, f) -> None:
        self.f = f

    def predict_J(self, x):
        return self.f(np.asarray(x, float))

    def partial_fit(self, X, Y) -> None:
        """Exact already: nothing to learn."""


def _exact_sub_models(torso_body: ICubBody, arm_body: ICubBody, hand: str):
    """The exact sub-chain models of a hand: its arm base frame's position and rotation (and
    their derivatives) from the torso's joints, the hand in that frame from the arm's."""
    from redlearn.robots.icub_body import POINTS

    chain = POINTS[hand][0]
    base = f"{chain}_base"
    tt = torso_body.columns("torso")

    def q_torso(qt):
        q = np.zeros(torso_body.n)
        q[tt] = qt
        return q

    def position(qt):
        q = q_torso(qt)
        return torso_body.pose(q, base).position, torso_body.frame_jacobian(q, base)[:3, tt]

    def rotation(qt):
        from redlearn.control.composition import skew

        q = q_torso(qt)
        R = torso_body.pose(q, base).rotation
        Jw = torso_body.frame_jacobian(q, base)[3:, tt]
        return R.ravel(), np.stack([(skew(w) @ R).ravel() for w in Jw.T], axis=1)

    ac = arm_body.columns(chain)
    rest = arm_body.pose(np.zeros(arm_body.n), base)

    def arm(qa):
        q = np.zeros(arm_body.n)
        q[ac] = qa
        a = rest.rotation.T @ (arm_body.position(q, hand) - rest.position)
        return a, rest.rotation.T @ arm_body.jacobian(q, hand)[:, ac]

    return _Exact(position), _Exact(rotation), _Exact(arm)


def test_the_composed_model_with_exact_sub_models_is_the_whole_chain(body) -> None:
    """Base position, base rotation (the angular Jacobian from ∂R/∂q) and the arm, each exact:
    the composed hand Jacobian is the 10-joint body's, to 1e-12; and the 7-joint arm alone
    with its fixed base measured."""
    from redlearn.experiments.ch7.hand_models import ComposedHand

    arm7 = ICubBody(7)
    p, r, a = _exact_sub_models(body, arm7, "left_hand")
    composed = ComposedHand(3, a, p, r)
    cols = hand_columns(body, "left_hand")
    for q in body.random_configurations(np.random.default_rng(6), 10):
        np.testing.assert_allclose(composed.jacobian(q[cols]),
                                   body.jacobian(q, "left_hand")[:, cols], atol=1e-12)
    fixed = ComposedHand(0, a)
    Q, Qd = random_bootstrap(arm7, np.random.default_rng(7), 3)
    fixed.learn(*hand_streams(arm7, Q, Qd)["left_hand"])  # measures the fixed base
    for q in arm7.random_configurations(np.random.default_rng(8), 5):
        np.testing.assert_allclose(fixed.jacobian(q), arm7.jacobian(q, "left_hand"), atol=1e-12)


def test_the_composed_lwpr_model_learns_its_sub_chains(body) -> None:
    cols = hand_columns(body, "left_hand")
    m = make_hand_model("lwpr_composed", body.lower[cols], body.upper[cols], LWPR, 0, 3)
    Q, Qd = random_bootstrap(body, np.random.default_rng(9), 500)
    m.learn(*hand_streams(body, Q, Qd)["left_hand"])
    assert m.size > 0 and m.base_position.n_in == 3 and m.arm.n_in == 7
    J = m.jacobian(Q[0, cols])
    assert J.shape == (3, 10) and np.all(np.isfinite(J))


def test_the_polar_factor_and_its_angular_jacobian() -> None:
    """A learnt rotation matrix is a rotation times a symmetric distortion, r = R S: the
    nearest rotation is R and its angular velocity R's, whatever the (fixed) distortion."""
    import pinocchio as pin

    from redlearn.experiments.ch7.hand_models import polar_rotation_jacobian

    def rot(q):
        return pin.rpy.rpyToMatrix(np.asarray(q, float))

    rng = np.random.default_rng(10)
    A = rng.normal(size=(3, 3))
    for S0 in (np.eye(3), 1.1 * np.eye(3), np.eye(3) + 0.1 * (A + A.T)):
        q, h = rng.uniform(-1, 1, 3), 1e-6
        R = rot(q)
        dR = np.stack([((rot(q + h * e) - rot(q - h * e)) / (2 * h)).ravel() for e in np.eye(3)], 1)
        omega = np.stack([(d.reshape(3, 3) @ R.T)[[2, 0, 1], [1, 2, 0]] for d in dR.T], 1)
        dr = np.stack([(d.reshape(3, 3) @ S0).ravel() for d in dR.T], 1)
        Rp, Jw = polar_rotation_jacobian(R @ S0, dr)
        np.testing.assert_allclose(Rp, R, atol=1e-12)
        np.testing.assert_allclose(Jw, omega, atol=1e-8)
    R0, J0 = polar_rotation_jacobian(np.zeros((3, 3)), np.zeros((9, 3)))  # nothing learnt yet
    assert np.allclose(R0 @ R0.T, np.eye(3)) and np.all(J0 == 0.0)
