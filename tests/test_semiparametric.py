"""Properties of :class:`redlearn.learners.semiparametric.SemiparametricID` (issue 26 §3): the
rigid-body model with unknown inertial parameters learnt by recursive least squares
(Pinocchio's joint torque regressor) plus an SSGPR of the residual (Camoriano et al. 2016)."""

from __future__ import annotations

import copy

import numpy as np
import pytest

from redlearn.experiments.ch6 import states as ch6_states
from redlearn.learners.semiparametric import SemiparametricID
from redlearn.robots import AnalyticArm, thesis_arm


@pytest.fixture(scope="module")
def analytic() -> AnalyticArm:
    return AnalyticArm(thesis_arm())


@pytest.fixture(scope="module")
def stream(analytic):
    (X, T), (Xt, Tt) = ch6_states.trial_states(analytic, 0, 1200, 200, 10.0, 200.0)
    return X, T, Xt, Tt


def _nmse(P, T):
    return np.mean((P - T) ** 2, axis=0) / np.var(T, axis=0)


def test_semiparametric_matches_rnea_after_a_few_hundred_samples(stream):
    X, T, Xt, Tt = stream
    m = SemiparametricID(thesis_arm(), residual_inputs="none")
    m.partial_fit(X[:300], T[:300])
    assert np.all(_nmse(m.predict(Xt), Tt) < 1e-10)
    # the parametric part is the regularised least squares over the stream, exactly
    Ys = m.regressors(X[:300])
    A = m._lam * np.eye(m.n_params) + np.einsum("tnp,tnq->pq", Ys, Ys)
    b = np.einsum("tnp,tn->p", Ys, T[:300])
    theta = np.linalg.solve(A, b)  # the same predictions (θ itself is ill-conditioned: the
    # data tell only some combinations of the 30 parameters apart)
    np.testing.assert_allclose(np.einsum("tnp,p->tn", Ys, m.theta),
                               np.einsum("tnp,p->tn", Ys, theta), rtol=1e-9, atol=1e-9)
    # it is told the kinematics only: a different mass in the arm it is given changes nothing
    heavy = SemiparametricID(thesis_arm().__class__((0.5, 0.4, 0.2), (5.0, 5.0, 5.0), 9.81),
                             residual_inputs="none")
    heavy.partial_fit(X[:300], T[:300])
    np.testing.assert_array_equal(heavy.theta, m.theta)


def test_semiparametric_incremental_equals_partial_fit_and_round_trips(stream, tmp_path):
    X, T, Xt, Tt = stream
    a = SemiparametricID(thesis_arm(), residual_inputs="q", residual_start=100,
                         residual_params={"n_features": 40, "forgetting": 0.99})
    b = copy.deepcopy(a)
    a.partial_fit(X[:250], T[:250])
    for x, y in zip(X[:250], T[:250], strict=True):
        b.update(x, y)
    np.testing.assert_allclose(a.predict(Xt), b.predict(Xt), rtol=1e-10, atol=1e-10)
    assert a.residual.n_data == 150
    path = tmp_path / "semi.npz"
    a.save(path)
    c = SemiparametricID.load(path)
    np.testing.assert_array_equal(c.predict(Xt), a.predict(Xt))
    a.partial_fit(X[250:400], T[250:400])
    c.partial_fit(X[250:400], T[250:400])
    np.testing.assert_array_equal(c.predict(Xt), a.predict(Xt))
    bad = tmp_path / "bad.npz"
    bad.write_bytes(path.read_bytes()[:200])
    with pytest.raises(ValueError, match="bad.npz"):
        SemiparametricID.load(bad)
    from redlearn.learners.ssgpr import SSGPR

    with pytest.raises(ValueError, match="ssgpr"):
        SSGPR.load(path)


def test_semiparametric_jacobian_and_nan_rejection(stream, analytic):
    X, T, Xt, Tt = stream
    m = SemiparametricID(thesis_arm(), residual_inputs="all",
                         residual_params={"n_features": 40})
    m.partial_fit(X[:700], T[:700] + 0.3 * np.sin(X[:700, :3]))  # a residual to learn
    x = Xt[0]
    y, J = m.predict_J(x)
    h = 1e-5
    num = np.array([(m.predict(x + h * e) - m.predict(x - h * e)) / (2 * h)
                    for e in np.eye(9)]).T
    np.testing.assert_allclose(J, num, rtol=1e-4, atol=1e-5)
    np.testing.assert_array_equal(y, m.predict(x))
    before = m.predict(Xt)
    for bad in (np.nan, np.inf):
        Y = T[:5].copy()
        Y[3, 1] = bad
        with pytest.raises(ValueError, match="finite"):
            m.partial_fit(X[:5], Y)
        with pytest.raises(ValueError, match="finite"):
            m.update(np.full(9, bad), T[0])
    np.testing.assert_array_equal(m.predict(Xt), before)
    with pytest.raises(ValueError, match="residual_inputs"):
        SemiparametricID(thesis_arm(), residual_inputs="tau")


def test_semiparametric_residual_learns_an_unknown_tip_force(analytic, stream):
    """Under a constant tip force the torques are τ − Jᵀf (Eq. 6.4): the q residual learns
    Jᵀf, the rigid-body part of a long bootstrap without the force barely moves."""
    X, T, Xt, Tt = stream
    f = np.array([0.0, -30.0])
    m = SemiparametricID(thesis_arm(), residual_inputs="q", residual_std=10.0,
                         residual_params={"forgetting": 0.995})
    m.partial_fit(X, T)
    theta = m.theta
    Xf = X[:800]
    Tf = T[:800] - np.array([analytic.jacobian(x[:3], "ee").T @ f for x in Xf])
    Ttf = Tt - np.array([analytic.jacobian(x[:3], "ee").T @ f for x in Xt])
    err0 = np.abs(m.predict(Xt) - Ttf).mean()
    m.partial_fit(Xf, Tf)
    assert np.abs(m.predict(Xt) - Ttf).mean() < 0.2 * err0
    # most of the force is in the residual: the rigid-body part still predicts the torques
    # without it within a quarter of the force's torques
    force = np.abs(Tt - Ttf).mean()
    assert np.abs(m.residual.predict(Xt[:, :3])).mean() > 0.5 * force
    assert np.abs(m.predict_parametric(Xt) - Tt).mean() < 0.25 * force
    assert not np.array_equal(m.theta, theta)
