"""Properties of :class:`redlearn.learners.ssgpr.SSGPR` (incremental sparse spectrum GP
regression, Gijsberts & Metta 2013).

Speed is measured in ``bench/bench_ssgpr.py`` only; the chapter 6 accuracy of the defaults is
tested here too (issue 26's bar) and measured for every D there.
"""

from __future__ import annotations

import copy
import json
import math
from pathlib import Path

import numpy as np
import pytest

from redlearn import numba_cache, tagged_npz
from redlearn.learners import SSGPR as SSGPRExported
from redlearn.learners.lwpr import LWPR
from redlearn.learners.ssgpr import SSGPR
from redlearn.learners.ssgpr import io as ssgpr_io
from redlearn.learners.ssgpr.hyper import _nlml
from redlearn.learners.ssgpr.kernels import P_REFRESH, update_stream
from redlearn.learners.xcsf import XCSF

FIXED = dict(length_scale=1.5, signal_std=1.0, noise_std=0.1)  # no fit: features known upfront


def smooth(X: np.ndarray) -> np.ndarray:
    """A smooth 2-output test function of 3 inputs (the first an angle)."""
    return np.c_[np.sin(X[:, 0]) + 0.5 * X[:, 1] * X[:, 2], np.cos(2 * X[:, 1]) - X[:, 2]]


@pytest.fixture(scope="module")
def data() -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(3)
    X = np.c_[rng.uniform(0, 2 * np.pi, 600), rng.uniform(-1, 1, (600, 2))]
    return X, smooth(X)


@pytest.fixture(scope="module")
def arm2() -> tuple[tuple[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]:
    """The 2-DOF arm's inverse dynamics, x = (q, q̇, q̈) → τ (chapter 6's protocol)."""
    from redlearn.experiments.ch6 import states as ch6_states
    from redlearn.robots.analytic import AnalyticArm
    from redlearn.robots.planar_arm import PlanarArm

    arm = PlanarArm((0.5, 0.4, 0.2), (1.0, 0.8, 0.2), 9.81).two_link()
    return ch6_states.trial_states(AnalyticArm(arm), 0, 3000, 500, 10.0, 200.0)


def nmse(pred: np.ndarray, target: np.ndarray) -> np.ndarray:
    return ((pred - target) ** 2).mean(axis=0) / target.var(axis=0)


def state(m: SSGPR) -> dict[str, object]:
    return {"R": m._R.copy(), "W": m._W.copy(), "cnt": m._cnt.copy(), "n_buf": m._n_buf,
            "buf_X": m._buf_X.copy(), "buf_Y": m._buf_Y.copy(), "omT": m._omT.copy(),
            "par": m._par.copy(), "params": json.dumps(m.params), "ready": m._ready}


def assert_same_state(a: dict[str, object], b: dict[str, object]) -> None:
    assert a.keys() == b.keys()
    for k in a:
        if isinstance(a[k], np.ndarray):
            np.testing.assert_array_equal(a[k], b[k], err_msg=k)
        else:
            assert a[k] == b[k], k


# --- API, validation -------------------------------------------------------------------------

def test_exported_lazily_and_kernels_stamped_with_their_group() -> None:
    assert SSGPRExported is SSGPR
    locator = update_stream._cache._impl._locator
    assert locator._group == "ssgpr"
    assert locator.get_source_stamp() == numba_cache.stamp("ssgpr")
    assert numba_cache.stamp("ssgpr") != numba_cache.stamp("lwpr")


@pytest.mark.parametrize("kwargs, words", [
    ({"n_in": 0}, "n_in"),
    ({"n_in": 2.5}, "n_in"),
    ({"n_in": True}, "n_in"),
    ({"n_out": 0}, "n_out"),
    ({"n_features": 7}, "even"),
    ({"n_features": 0}, "n_features"),
    ({"noise_std": -0.1}, "noise_std"),
    ({"noise_std": 0.0}, "noise_std"),
    ({"signal_std": math.nan}, "signal_std"),
    ({"length_scale": [1.0, 2.0]}, "length_scale"),
    ({"length_scale": -1.0}, "length_scale"),
    ({"forgetting": 0.0}, "forgetting"),
    ({"forgetting": 1.01}, "forgetting"),
    ({"encoding": "fourier"}, "encoding"),
    ({"encoding": "sincos"}, "angle_dims"),
    ({"encoding": "sincos", "angle_dims": [3]}, "angle_dims"),
    ({"encoding": "sincos", "angle_dims": [-1]}, "angle_dims"),
    ({"encoding": "sincos", "angle_dims": [0, 0]}, "angle_dims"),
    ({"encoding": "sincos", "angle_dims": 5}, "angle_dims"),
    ({"angle_dims": [0]}, "angle_dims"),
    ({"warmup": 0}, "warmup=0"),
    ({"warmup": -1}, "warmup"),
    ({"noise_floor": 0.0}, "noise_floor"),
    ({"input_std": [1.0, 0.0, 1.0]}, "input_std"),
    ({"output_mean": [1.0, 2.0, 3.0]}, "output_mean"),
    ({"seed": -1}, "seed"),
])
def test_constructor_validation(kwargs: dict, words: str) -> None:
    args = {"n_in": 3, "n_out": 2, **kwargs}
    with pytest.raises(ValueError, match=words):
        SSGPR(args.pop("n_in"), args.pop("n_out"), **args)


def test_params_are_json_and_rebuild_the_fitted_model(data) -> None:
    X, Y = data
    m = SSGPR(3, 2, n_features=60, warmup=100, encoding="sincos", angle_dims=[0], seed=4)
    assert m.warming_up and m.fitted == ()
    m.partial_fit(X, Y)
    p = m.params
    json.dumps(p)
    assert set(m.fitted) == {"length_scale", "signal_std", "noise_std", "input_mean",
                             "input_std", "output_mean", "output_std"}
    assert len(p["length_scale"]) == 3 and p["noise_std"] >= p["noise_floor"] * p["signal_std"]
    # the fitted values given explicitly: the same model, no fit
    again = SSGPR(**p)
    again.partial_fit(X, Y)
    assert again.fitted == () and again.fit_info == {}
    np.testing.assert_array_equal(again.predict(X[:50]), m.predict(X[:50]))


def test_explicit_hyperparameters_are_not_fitted(data) -> None:
    X, Y = data
    m = SSGPR(3, 2, n_features=40, warmup=50, length_scale=[1.0, 2.0, 3.0])
    m.partial_fit(X[:60], Y[:60])
    assert m.params["length_scale"] == [1.0, 2.0, 3.0]
    assert "length_scale" not in m.fitted and {"signal_std", "noise_std"} <= set(m.fitted)
    m = SSGPR(3, 2, n_features=40, warmup=50, noise_std=0.05, input_mean=[0.0, 0.0, 0.0])
    m.partial_fit(X[:60], Y[:60])
    assert m.params["noise_std"] == 0.05 and m.params["input_mean"] == [0.0, 0.0, 0.0]
    assert "noise_std" not in m.fitted and "input_mean" not in m.fitted
    assert m.params["signal_std"] <= 0.05 / m.params["noise_floor"] * (1 + 1e-12)


def test_the_seed_decides_the_frequencies() -> None:
    a, b, c = (SSGPR(3, 1, warmup=0, seed=s, **FIXED) for s in (1, 1, 2))
    np.testing.assert_array_equal(a._omT, b._omT)
    assert not np.allclose(a._omT, c._omT)


def test_predictions_during_the_warmup_are_the_buffered_mean(data) -> None:
    X, Y = data
    m = SSGPR(3, 2, n_features=40, warmup=20)
    np.testing.assert_array_equal(m.predict(X[0]), np.zeros(2))
    ups = [m.update(x, y) for x, y in zip(X[:10], Y[:10], strict=True)]
    np.testing.assert_array_equal(ups[0], np.zeros(2))
    np.testing.assert_allclose(ups[5], Y[:5].mean(axis=0), rtol=1e-15)
    y, J = m.predict_J(X[:3])
    np.testing.assert_allclose(y, np.tile(Y[:10].mean(axis=0), (3, 1)), rtol=1e-15)
    np.testing.assert_array_equal(J, np.zeros((3, 2, 3)))
    assert m.n_data == 10 and m.warming_up
    m.finish_warmup()  # early: fits on the 10 samples, then learns them
    assert not m.warming_up and m.n_data == 10 and m.fit_info["n_samples"] == 10


# --- the maths -------------------------------------------------------------------------------

def test_marginal_likelihood_gradient_matches_finite_differences() -> None:
    rng = np.random.default_rng(0)
    U, Y = rng.standard_normal((40, 4)), rng.standard_normal((40, 2))
    groups = np.array([0, 1, 1, 2])
    le, lsf, lsn = np.log([1.0, 2.0, 0.7]), 0.3, -1.0
    _, g_ell, g_sf, g_sn = _nlml(U, groups, 3, Y, le, lsf, lsn)
    h = 1e-6

    def f(d_le: np.ndarray | None = None, d_sf: float = 0.0, d_sn: float = 0.0) -> float:
        d_le = np.zeros(3) if d_le is None else d_le
        return _nlml(U, groups, 3, Y, le + d_le, lsf + d_sf, lsn + d_sn)[0]

    for i in range(3):
        e = np.zeros(3)
        e[i] = h
        assert g_ell[i] == pytest.approx((f(e) - f(-e)) / (2 * h), rel=1e-6)
    assert g_sf == pytest.approx((f(d_sf=h) - f(d_sf=-h)) / (2 * h), rel=1e-6)
    assert g_sn == pytest.approx((f(d_sn=h) - f(d_sn=-h)) / (2 * h), rel=1e-6)


@pytest.mark.parametrize("encoding", ["raw", "sincos"])
def test_features_are_the_random_fourier_features(data, encoding: str) -> None:
    """φ = σ_f/√m [cos Ωu, sin Ωu], Ω = Ω₀/ℓ, and φᵀφ' approximates the Gaussian kernel."""
    X, _ = data
    kw = {"encoding": "sincos", "angle_dims": [0]} if encoding == "sincos" else {}
    ell = np.array([0.8, 1.5, 2.0])
    m = SSGPR(3, 2, n_features=2000, warmup=0, length_scale=ell, signal_std=1.3,
              noise_std=0.1, input_mean=[0.0, 0.1, -0.1], input_std=[1.0, 0.5, 0.7], **kw)
    U = m.encode(X[:30])
    groups = np.repeat(np.arange(3), [2, 1, 1] if encoding == "sincos" else [1, 1, 1])
    Z = U @ (m._omega0 / ell[groups]).T
    Phi = m.features(X[:30])
    np.testing.assert_allclose(Phi, 1.3 / math.sqrt(1000) * np.c_[np.cos(Z), np.sin(Z)],
                               rtol=0, atol=1e-13)
    d2 = (((U[:, None, :] - U[None, :, :]) / ell[groups]) ** 2).sum(axis=2)
    err = np.abs(Phi @ Phi.T - 1.3**2 * np.exp(-0.5 * d2))  # Monte Carlo: ~σ_f²/√m
    assert err.mean() < 0.04 and err.max() < 0.25, (err.mean(), err.max())


@pytest.mark.parametrize("encoding", ["raw", "sincos"])
def test_predict_J_matches_finite_differences(arm2, encoding: str) -> None:
    (X, T), (Xt, _) = arm2
    kw = {"encoding": "sincos", "angle_dims": (0, 1)} if encoding == "sincos" else {}
    m = SSGPR(6, 2, n_features=200, warmup=300, fit_samples=300, **kw).partial_fit(X[:800],
                                                                                  T[:800])
    Q = Xt[:20]
    y, J = m.predict_J(Q)
    np.testing.assert_array_equal(y, m.predict(Q))
    h = 1e-5 * np.array([1, 1, 10, 10, 200, 200])  # steps scaled like the inputs
    scale = np.abs(J).max(axis=(0, 2))[None, :]  # per output
    for i in range(6):
        e = np.zeros(6)
        e[i] = h[i]
        fd = (m.predict(Q + e) - m.predict(Q - e)) / (2 * h[i])
        np.testing.assert_allclose(J[:, :, i] / scale, fd / scale, rtol=0, atol=1e-6)
    y1, J1 = m.predict_J(Q[3])  # single-sample fast path: same numbers
    np.testing.assert_array_equal(y1, y[3])
    np.testing.assert_array_equal(J1, J[3])
    np.testing.assert_array_equal(m.predict(Q[3]), y[3])


def _batch_solution(m: SSGPR, X: np.ndarray, Y: np.ndarray, beta: float = 1.0
                    ) -> tuple[np.ndarray, np.ndarray]:
    """The exact A and W of ``m`` learning X, Y from A = λI, W = 0, by numpy: A = β^t λI +
    Σ_s β^{t-s} (φ_sφ_sᵀ + c e_{k_s} e_{k_s}ᵀ), b = Σ_s β^{t-s} φ_s y_sᵀ, W = A⁻¹b."""
    Phi = m.features(X)
    Ys = (Y - m._ym) / m._ys
    t, D = Phi.shape
    lam = m.params["noise_std"] ** 2
    c = D * (1 - beta) * lam
    w = beta ** np.arange(t - 1, -1, -1.0)  # β^{t-s}
    A = beta**t * lam * np.eye(D) + (Phi * w[:, None]).T @ Phi
    k = np.arange(t) % D
    np.add.at(A, (k, k), c * w)
    b = (Phi * w[:, None]).T @ Ys
    return A, np.linalg.solve(A, b)


@pytest.mark.parametrize("warmup", [0, 40])
def test_incremental_fit_equals_the_batch_least_squares_solution(data, warmup: int) -> None:
    X, Y = data
    X, Y = X[:400], Y[:400]
    m = SSGPR(3, 2, n_features=60, warmup=warmup, **FIXED)
    for x, y in zip(X, Y, strict=True):
        m.update(x, y)
    A, W = _batch_solution(m, X, Y)
    np.testing.assert_allclose(m.weights, W, rtol=0, atol=1e-8 * np.abs(W).max())
    R = m.cholesky_factor
    np.testing.assert_array_equal(np.tril(R, -1), 0.0)
    np.testing.assert_allclose(R.T @ R, A, rtol=0, atol=1e-12 * np.abs(A).max())
    # and the predictions are those of the batch weights
    Phi = m.features(X[:20])
    np.testing.assert_allclose(m.predict(X[:20]), m._ym + m._ys * (Phi @ W), rtol=1e-8)


def test_forgetting_equals_the_weighted_batch_solution_with_the_prior_refresh(data) -> None:
    """β < 1 with the cyclic refresh: A_t = β^t λI + Σ β^{t-s}(φφᵀ + c e_k e_kᵀ), c = D(1-β)λ,
    k = s mod D; 400 samples wrap the refresh cycle of D = 60 several times."""
    X, Y = data
    X, Y = X[:400], Y[:400]
    beta = 0.98
    m = SSGPR(3, 2, n_features=60, warmup=0, forgetting=beta, **FIXED)
    m.partial_fit(X[:150], Y[:150])
    for x, y in zip(X[150:], Y[150:], strict=True):
        m.update(x, y)
    A, W = _batch_solution(m, X, Y, beta)
    assert m._par[P_REFRESH] == pytest.approx(60 * (1 - beta) * 0.01)
    np.testing.assert_allclose(m.weights, W, rtol=0, atol=1e-8 * np.abs(W).max())
    R = m.cholesky_factor
    np.testing.assert_allclose(R.T @ R, A, rtol=0, atol=1e-12 * np.abs(A).max())
    # the refresh matters at this tolerance: without its terms (c = 0), W is another one
    refresh = np.bincount(np.arange(400) % 60, beta ** np.arange(399, -1, -1.0), minlength=60)
    W0 = np.linalg.solve(A - np.diag(refresh * m._par[P_REFRESH]), A @ W)
    assert np.abs(W0 - W).max() > 1e-3 * np.abs(W).max()


def test_forgetting_does_not_wind_up_under_poor_excitation(data) -> None:
    """After a long stream at one constant input (β = 0.95: the data prior decays as 0.95^t),
    the weights stay bounded and predictions elsewhere finite and of the output's size; the
    same stream without the refresh (c = 0) winds up."""
    X, Y = data
    kw = dict(n_features=40, warmup=0, forgetting=0.95, **FIXED)
    good, bad = SSGPR(3, 2, **kw), SSGPR(3, 2, **kw)
    bad._par[P_REFRESH] = 0.0
    x0, y0 = X[:1], Y[:1]
    Xc, Yc = np.repeat(x0, 3000, axis=0), np.repeat(y0, 3000, axis=0)
    for m in (good, bad):
        m.partial_fit(X[:300], Y[:300])
        w0 = np.abs(m.weights).max()
        m.partial_fit(Xc, Yc)
    np.testing.assert_allclose(good.predict(X[0]), Y[0], atol=1e-3)
    assert np.abs(good.weights).max() < 10 * w0
    for x, y in zip(X[300:320], Y[300:320], strict=True):  # new inputs after the long stream
        good.update(x, y)
        with np.errstate(all="ignore"):
            try:
                bad.update(x, y)
            except ValueError:
                pass
    assert np.abs(good.weights).max() < 10 * w0
    P = good.predict(X[400:])
    assert np.all(np.isfinite(P)) and np.abs(P).max() < 5 * np.abs(Y).max()
    assert np.diag(good.cholesky_factor).min() > 0.01 * math.sqrt(0.01)  # A ≥ ~1e-4 λ I
    with np.errstate(all="ignore"):
        Pb = bad.predict(X[400:])
    assert not (np.all(np.isfinite(Pb)) and np.abs(Pb).max() < 5 * np.abs(Y).max())


def test_partial_fit_equals_update_one_by_one(data) -> None:
    X, Y = data
    for kw in ({"warmup": 50}, {"warmup": 0, "forgetting": 0.99, **FIXED}):
        a = SSGPR(3, 2, n_features=40, **kw)
        b = SSGPR(3, 2, n_features=40, **kw)
        a.partial_fit(X[:30], Y[:30]).partial_fit(X[30:], Y[30:])  # across the warm-up end
        ups = [b.update(x, y) for x, y in zip(X, Y, strict=True)]
        assert_same_state(state(a), state(b))
        np.testing.assert_array_equal(a.predict(X[:10]), b.predict(X[:10]))
        # update returns the prediction *before* learning the sample
        c = copy.deepcopy(b)
        np.testing.assert_array_equal(c.update(X[5], Y[5]), b.predict(X[5]))
    assert not np.allclose(ups[-1], b.predict(X[-1]), rtol=1e-12, atol=0)


def test_deepcopy_is_independent(data) -> None:
    X, Y = data
    m = SSGPR(3, 2, n_features=40, warmup=0, **FIXED).partial_fit(X[:100], Y[:100])
    c = copy.deepcopy(m)
    before = state(m)
    c.partial_fit(X[100:200], Y[100:200])
    assert_same_state(before, state(m))
    m.partial_fit(X[100:200], Y[100:200])
    assert_same_state(state(m), state(c))


# --- learning ------------------------------------------------------------------------------

def test_learns_a_sine_with_the_defaults() -> None:
    rng = np.random.default_rng(1)
    x = rng.uniform(-np.pi, np.pi, (1500, 1))
    m = SSGPR(1, 1, n_features=100, warmup=200)
    m.partial_fit(x, np.sin(x))
    q = np.linspace(-3, 3, 200)[:, None]
    y, J = m.predict_J(q)
    assert np.abs(y - np.sin(q)).max() < 1e-4
    assert np.abs(J[:, 0, 0] - np.cos(q[:, 0])).max() < 1e-3


@pytest.mark.parametrize("encoding, bound", [("raw", 0.005), ("sincos", 1e-4)])
def test_learns_the_2dof_inverse_dynamics(arm2, encoding: str, bound: float) -> None:
    (X, T), (Xt, Tt) = arm2
    kw = {"encoding": "sincos", "angle_dims": (0, 1)} if encoding == "sincos" else {}
    m = SSGPR(6, 2, n_features=300, warmup=500, **kw)
    for x, y in zip(X[:500], T[:500], strict=True):
        m.update(x, y)
    m.partial_fit(X[500:], T[500:])
    err = nmse(m.predict(Xt), Tt)
    assert np.all(err < bound), err


def test_the_defaults_learn_the_3dof_inverse_dynamics_of_fig_6_1() -> None:
    """Issue 26's bar for the defaults: ``SSGPR(9, 3)`` with nothing else set, fed the raw
    (q, q̇, q̈) → τ of Fig 6.1's protocol (the thesis's 3-DOF arm), reaches at 15,000 samples
    an NMSE ≤ 0.05 on τ1 and τ2 and ≤ 0.5 on τ3 (measured: 0.003 / 0.006 / 0.03; Table 6.1's
    LWPR on the same stream 0.27 / 0.62 / 1.0)."""
    from redlearn.experiments.ch6 import states as ch6_states
    from redlearn.robots.analytic import AnalyticArm
    from redlearn.robots.planar_arm import PlanarArm

    arm = AnalyticArm(PlanarArm((0.5, 0.4, 0.2), (1.0, 0.8, 0.2), 9.81))
    (X, T), (Xt, Tt) = ch6_states.trial_states(arm, 0, 15000, 1000, 10.0, 200.0)
    m = SSGPR(9, 3)
    m.partial_fit(X, T)
    err = nmse(m.predict(Xt), Tt)
    assert err[0] <= 0.05 and err[1] <= 0.05 and err[2] <= 0.5, err


# --- bad numbers -----------------------------------------------------------------------------

@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
@pytest.mark.parametrize("warm", [True, False])
def test_nan_or_inf_in_an_update_raises_and_leaves_the_model_unchanged(data, bad, warm) -> None:
    X, Y = data
    m = SSGPR(3, 2, n_features=40, warmup=50)
    m.partial_fit(X[:30] if warm else X[:80], Y[:30] if warm else Y[:80])
    assert m.warming_up is warm
    before = state(m)
    x, y = X[100].copy(), Y[100].copy()
    for xb, yb in ((np.r_[bad, x[1:]], y), (x, np.r_[y[0], bad])):
        with pytest.raises(ValueError, match="finite"):
            m.update(xb, yb)
    Xs, Ys = X[100:140].copy(), Y[100:140].copy()  # a stream that would end the warm-up
    Xs[35, 1] = bad
    with pytest.raises(ValueError, match="finite"):
        m.partial_fit(Xs, Ys)
    Xs[35, 1], Ys[-1, 0] = 0.0, bad
    with pytest.raises(ValueError, match="finite"):
        m.partial_fit(Xs, Ys)
    assert_same_state(state(m), before)
    for q in (np.r_[bad, x[1:]], np.array([x, np.r_[x[:2], bad]])):
        with pytest.raises(ValueError, match="finite"):
            m.predict(q)
        with pytest.raises(ValueError, match="finite"):
            m.predict_J(q)


def test_shapes_are_checked(data) -> None:
    X, Y = data
    m = SSGPR(3, 2, n_features=20, warmup=0, **FIXED)
    with pytest.raises(ValueError, match="shape"):
        m.update(X[0, :2], Y[0])
    with pytest.raises(ValueError, match="shape"):
        m.partial_fit(X[:5], Y[:4])
    with pytest.raises(ValueError, match="shape"):
        m.predict(X[:5, :2])
    one = SSGPR(3, 1, n_features=20, warmup=0, **FIXED)
    one.update(X[0], 1.0)
    one.partial_fit(X[:5], Y[:5, 0])
    assert one.predict(X[:4]).shape == (4, 1) and one.predict_J(X[0])[1].shape == (1, 3)


# --- files -----------------------------------------------------------------------------------

@pytest.mark.parametrize("n_first", [30, 200])  # saved during and after the warm-up
def test_save_load_round_trip_continues_bit_for_bit(tmp_path: Path, data, n_first: int) -> None:
    X, Y = data
    m = SSGPR(3, 2, n_features=40, warmup=50, forgetting=0.99, encoding="sincos",
              angle_dims=[0])
    m.partial_fit(X[:n_first], Y[:n_first])
    path = tmp_path / "m.npz"
    m.save(path)
    m2 = SSGPR.load(path)
    assert_same_state(state(m), state(m2))
    assert m2.fitted == m.fitted and m2.fit_info == m.fit_info
    if not m.warming_up:
        np.testing.assert_array_equal(m2.predict(X[:50]), m.predict(X[:50]))
        np.testing.assert_array_equal(m2.predict_J(X[:5])[1], m.predict_J(X[:5])[1])
    for a, b in ((X[n_first:n_first + 100], Y[n_first:n_first + 100]),):
        ya = [m.update(x, y) for x, y in zip(a, b, strict=True)]
        yb = [m2.update(x, y) for x, y in zip(a, b, strict=True)]
        np.testing.assert_array_equal(ya, yb)
    assert_same_state(state(m), state(m2))
    np.testing.assert_array_equal(m2.predict(X[:50]), m.predict(X[:50]))


def _with_header(src: Path, dest: Path, **changes) -> None:
    header, arrays = tagged_npz.read(src, ssgpr_io.FORMAT, ssgpr_io.FORMAT_VERSION, "x")
    header.update(changes)
    fmt, version = header.pop("format"), header.pop("format_version")
    tagged_npz.write(dest, fmt, version, header, arrays)


def test_bad_model_files_fail_clearly(tmp_path: Path, data) -> None:
    X, Y = data
    good = tmp_path / "good.npz"
    m = SSGPR(3, 2, n_features=20, warmup=0, **FIXED).partial_fit(X[:50], Y[:50])
    m.save(good)
    truncated = tmp_path / "truncated.npz"
    truncated.write_bytes(good.read_bytes()[: good.stat().st_size // 2])
    future, foreign_tag = tmp_path / "future.npz", tmp_path / "tag.npz"
    _with_header(good, future, format_version=2)
    _with_header(good, foreign_tag, format="redlearn.gpr")
    lwpr, xcsf = tmp_path / "lwpr.npz", tmp_path / "xcsf.npz"
    LWPR(3, 2).save(lwpr)  # the other learners' files (untrained: nothing to compile)
    XCSF(2, 2, 2, seed=0, max_pop=20).save(xcsf)
    header, arrays = tagged_npz.read(good, ssgpr_io.FORMAT, ssgpr_io.FORMAT_VERSION, "x")
    broken = {}
    for name, key, value in (("shape", "W", np.zeros((2, 10))), ("nan", "R", np.full((20, 20),
                                                                                     np.nan)),
                             ("omega", "omegaT", arrays["omegaT"] * 2)):
        broken[name] = tmp_path / f"{name}.npz"
        tagged_npz.write(broken[name], ssgpr_io.FORMAT, ssgpr_io.FORMAT_VERSION,
                         {k: v for k, v in header.items() if not k.startswith("format")},
                         {**arrays, key: value})
    missing = tmp_path / "missing.npz"
    tagged_npz.write(missing, ssgpr_io.FORMAT, ssgpr_io.FORMAT_VERSION,
                     {k: v for k, v in header.items() if not k.startswith("format")},
                     {k: v for k, v in arrays.items() if k != "R"})
    cases = [(truncated, "not a"), (future, "version 2"), (foreign_tag, "not a"),
             (lwpr, "not a"), (xcsf, "not a"), (broken["shape"], "'W'"),
             (broken["nan"], "not finite"), (broken["omega"], "omegaT"), (missing, "'R'")]
    for path, words in cases:
        with pytest.raises(ValueError) as err:
            SSGPR.load(path)
        assert str(path) in str(err.value) and words in str(err.value), err.value
    assert SSGPR.load(good) is not None
    with pytest.raises(FileNotFoundError):
        SSGPR.load(tmp_path / "absent.npz")
