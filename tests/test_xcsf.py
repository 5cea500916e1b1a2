"""Properties of the XCSF learner (redlearn.learners.xcsf; thesis §2.1.5, SPEC.md).

Kept fast: small populations and streams. The faithfulness protocol against the Java XCSF is in
test_xcsf_faithfulness.py; speed is measured in bench/ only.
"""

from __future__ import annotations

import copy
import json
import pickle
import zipfile

import numpy as np
import pandas as pd
import pytest

from redlearn.learners.kinematic_models import XCSFTaskModel, wrap_joint
from redlearn.learners.xcsf import XCSF
from redlearn.learners.xcsf import protocol as proto
from redlearn.learners.xcsf import single as xcsf_single
from redlearn.learners.xcsf.compaction import greedy_compaction, reset_all_gains
from redlearn.learners.xcsf.conditions import (
    all_dist2,
    closest_match,
    dist2,
    more_general,
    set_transforms,
)
from redlearn.learners.xcsf.deletion import delete_down_to
from redlearn.learners.xcsf.params import to_vector
from redlearn.learners.xcsf.population import (
    D2,
    N_MACRO,
    N_MICRO,
    NMS,
    alloc,
    alloc_work,
)
from redlearn.learners.xcsf.rls import (
    extend_input,
    init_gain,
    linear_predict,
    rls_update,
    rls_update3,
)
from redlearn.learners.xcsf.rng import make_state

A1 = np.array([[1.0, -2.0], [0.5, 3.0]])
A2 = np.array([[-1.5, 0.5], [2.0, -1.0]])


def piecewise(z: np.ndarray, x: np.ndarray) -> np.ndarray:
    A = np.where((z[:, 0] < 0.5)[:, None, None], A1, A2)
    return np.einsum("tij,tj->ti", A, x)


def kin_stream(n: int, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    q, qd, nu = proto.kinematics_samples(n, np.random.default_rng(seed))
    return q / (2 * np.pi), qd, nu


def states_equal(a: dict, b: dict) -> bool:
    return a.keys() == b.keys() and all(np.array_equal(a[k], b[k]) for k in a)


def small_model(**kw) -> XCSF:
    args = dict(max_pop=120, eps0=0.1, offset=0.0, seed=7)
    args.update(kw)
    return XCSF(3, 3, 2, **args)


@pytest.fixture(scope="module")
def trained() -> XCSF:
    Z, X, Y = kin_stream(6_000, 1)
    return small_model().partial_fit(Z, X, Y)


# ---------------------------------------------------------------- RLS and learning
def test_rls_recovers_a_linear_map() -> None:
    """RLS with P₀ = δ·I is exactly ridge regression with penalty 1/δ (Eq. A.9): it matches the
    closed form to rounding and the true map to O(1/(δ n))."""
    rng = np.random.default_rng(0)
    A = rng.normal(size=(2, 3))
    b = np.array([0.3, -0.7])
    for offset in (0.0, 1.0):
        dp = 3 + (offset > 0)
        beta = np.zeros((1, 2, dp))
        gain = np.zeros((1, dp, dp))
        init_gain(gain, 0, 1000.0)
        xe, pv, pw, yp = np.zeros(dp), np.zeros(dp), np.zeros(dp), np.zeros(2)
        Xe, Ys = [], []
        for _ in range(200):
            x = rng.uniform(-1, 1, 3)
            y = A @ x + (b if offset else 0.0)
            extend_input(x, offset, xe)
            rls_update(beta, gain, 0, xe, y, 1.0, pv, pw)
            Xe.append(xe.copy())
            Ys.append(y)
        Xe, Ys = np.array(Xe), np.array(Ys)
        ridge = np.linalg.solve(Xe.T @ Xe + np.eye(dp) / 1000.0, Xe.T @ Ys).T
        np.testing.assert_allclose(beta[0], ridge, atol=1e-10)
        np.testing.assert_allclose(gain[0], np.linalg.inv(Xe.T @ Xe + np.eye(dp) / 1000.0),
                                   atol=1e-10)  # fmt: skip
        want = np.column_stack([b, A]) if offset else A
        np.testing.assert_allclose(beta[0], want, atol=1e-4)
        linear_predict(beta, 0, xe, yp)
        np.testing.assert_allclose(yp, y, atol=1e-4)


def test_model_recovers_a_global_linear_map() -> None:
    rng = np.random.default_rng(1)
    A = rng.normal(size=(2, 3))
    b = np.array([0.5, -0.25])
    Z = rng.uniform(0, 1, (3_000, 2))
    X = rng.uniform(-1, 1, (3_000, 3))
    for offset, bias in ((0.0, 0.0), (1.0, b)):
        m = XCSF(2, 3, 2, max_pop=60, eps0=0.01, offset=offset, seed=3)
        m.partial_fit(Z, X, X @ A.T + bias)
        zt = rng.uniform(0, 1, (200, 2))
        xt = rng.uniform(-1, 1, (200, 3))
        np.testing.assert_allclose(m.predict_J(zt), np.broadcast_to(A, (200, 2, 3)), atol=1e-4)
        np.testing.assert_allclose(m.predict(zt, xt), xt @ A.T + bias, atol=1e-4)
        assert m.predict_J(zt[0]).shape == (2, 3)  # offset column left out


def test_learns_a_piecewise_linear_map_exactly() -> None:
    """Away from the kink the fittest matching classifier holds the exact local map and the
    fitness-weighted prediction is accurate; the kink itself is blurred by the straddlers."""
    rng = np.random.default_rng(0)
    Z = rng.uniform(0, 1, (20_000, 1))
    X = rng.uniform(-1, 1, (20_000, 2))
    m = XCSF(1, 2, 2, max_pop=200, eps0=1e-3, offset=0.0, seed=0)
    m.partial_fit(Z, X, piecewise(Z, X))
    zt = np.linspace(0, 1, 401)[:, None]
    xt = rng.uniform(-1, 1, (401, 2))
    away = np.abs(zt[:, 0] - 0.5) > 0.1
    pop = m.population()
    c, s, F = pop.center_0.to_numpy(), pop.stretch_0.to_numpy(), pop.fitness.to_numpy()
    B = pop[["beta_0_0", "beta_0_1", "beta_1_0", "beta_1_1"]].to_numpy().reshape(-1, 2, 2)
    for z in zt[away, 0]:
        match = ((z - c) / s) ** 2 < 1
        best = np.flatnonzero(match)[np.argmax(F[match])]
        np.testing.assert_allclose(B[best], A1 if z < 0.5 else A2, atol=1e-5)
    err = np.abs(m.predict(zt, xt) - piecewise(zt, xt)).max(axis=1)
    assert np.median(err[away]) < 1e-3
    assert err[away].max() < 0.05
    J_true = np.where((zt[:, 0] < 0.5)[:, None, None], A1, A2)
    assert np.median(np.abs(m.predict_J(zt) - J_true).max(axis=(1, 2))[away]) < 1e-3


# ---------------------------------------------------------------- conditions
def _condition(cond: np.ndarray, centre, stretch, angles) -> None:
    dz = len(centre)
    cond[0, :dz] = centre
    cond[0, dz : 2 * dz] = stretch
    cond[0, 2 * dz :] = angles


@pytest.mark.parametrize("dz", [1, 2, 3, 4])
def test_generality_test_is_consistent(dz: int) -> None:
    rng = np.random.default_rng(dz)
    na = dz * (dz - 1) // 2
    big, small = alloc(1, dz, na, 1, 1), alloc(1, dz, na, 1, 1)
    rot, v = np.zeros((dz, dz)), np.zeros(dz)
    for _ in range(50):
        centre = rng.uniform(0.2, 0.8, dz)
        stretch = rng.uniform(0.05, 0.5, dz)
        angles = rng.uniform(0, 2 * np.pi, na)
        _condition(big.cond, centre, stretch, angles)
        set_transforms(big.cond, big.tf, 0, rot)
        _condition(small.cond, centre, stretch * rng.uniform(0.3, 0.95), angles)
        set_transforms(small.cond, small.tf, 0, rot)
        assert more_general(big.cond, big.tf, 0, small.cond, small.tf, 0, v)
        assert not more_general(small.cond, small.tf, 0, big.cond, big.tf, 0, v)
        # the shrunk copy moved a little inside the big one is still contained
        u = rng.normal(size=dz)
        step = big.tf[0, 1] @ (0.02 * u / np.linalg.norm(u))
        small.cond[0, :dz] = centre + step
        set_transforms(small.cond, small.tf, 0, rot)
        _condition(small.cond, centre + step, stretch * 0.5, angles)
        set_transforms(small.cond, small.tf, 0, rot)
        assert more_general(big.cond, big.tf, 0, small.cond, small.tf, 0, v)


def test_transforms_are_inverse_and_match_the_ellipsoid() -> None:
    rng = np.random.default_rng(5)
    for rotating in (True, False):
        na = 3 if rotating else 0
        p = alloc(1, 3, na, 1, 1)
        _condition(p.cond, rng.uniform(0, 1, 3), rng.uniform(0.05, 0.4, 3),
                   rng.uniform(0, 2 * np.pi, na))  # fmt: skip
        set_transforms(p.cond, p.tf, 0, np.zeros((3, 3)))
        np.testing.assert_allclose(p.tf[0, 0] @ p.tf[0, 1], np.eye(3), atol=1e-12)
        R = p.tf[0, 1] / p.cond[0, 3:6]
        np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)  # a rotation
        if not rotating:
            np.testing.assert_allclose(p.tf[0, 1], np.diag(p.cond[0, 3:6]))


def test_closest_classifier_matching_is_never_empty() -> None:
    rng = np.random.default_rng(2)
    for trial in range(40):
        n = int(rng.integers(1, 60))
        p = alloc(64, 3, 3, 1, 1)
        w = alloc_work(64, 3, 1, 1)
        rot = np.zeros((3, 3))
        for i in range(n):
            p.cond[i, :3] = rng.uniform(0, 1, 3)
            p.cond[i, 3:6] = rng.uniform(0.001, 0.02, 3)  # tiny: z almost never inside
            p.cond[i, 6:] = rng.uniform(0, 2 * np.pi, 3)
            set_transforms(p.cond, p.tf, i, rot)
        p.num[:n] = rng.integers(1, 6, n)
        p.cnt[N_MACRO] = n
        p.cnt[N_MICRO] = p.num[:n].sum()
        z = rng.uniform(0, 1, 3)
        k = int(rng.integers(1, 30))
        all_dist2(p, z, w.fcap[D2])
        closest_match(p, w, k, make_state(trial))
        sel = w.ms[: w.ctl[NMS]]
        assert len(sel) >= 1
        assert p.num[sel].sum() >= min(k, p.cnt[N_MICRO])
        assert p.num[sel[:-1]].sum() < k  # no more than needed
        others = np.setdiff1d(np.arange(n), sel)
        if len(others):
            assert w.fcap[D2, sel].max() <= w.fcap[D2, others].min()


# ---------------------------------------------------------------- population bookkeeping
def test_deletion_and_greedy_compaction_keep_the_counts(trained: XCSF) -> None:
    st = trained.get_state()
    m = small_model()
    m._set_state(st, "test")
    p, w = m._pop, m._work
    micro = m.n_micro
    greedy_compaction(p, w, 20.0)
    assert m.n_micro == micro == p.num[: m.n_macro].sum()
    assert m.n_macro < trained.n_macro
    delete_down_to(p, w, m._par, micro - 25)
    assert m.n_micro == micro - 25 == p.num[: m.n_macro].sum()
    assert np.all(p.num[: m.n_macro] >= 1)
    before = p.gain[: m.n_macro].copy()
    reset_all_gains(p, m._par)  # the Java gain reset adds the initial scale to the diagonal
    np.testing.assert_allclose(p.gain[: m.n_macro] - before,
                               np.broadcast_to(1000 * np.eye(3), before.shape))  # fmt: skip


def test_greedy_compaction_lets_the_accurate_absorb() -> None:
    p = alloc(8, 1, 0, 1, 1)
    w = alloc_work(8, 1, 1, 1)
    rot = np.zeros((1, 1))
    # (centre, stretch, error, experience, numerosity)
    rows = [(0.50, 0.30, 0.20, 50, 2), (0.50, 0.05, 0.01, 50, 3), (0.70, 0.30, 0.02, 50, 1),
            (0.10, 0.05, 0.00, 5, 4)]  # fmt: skip
    for i, (c, s, e, x, n) in enumerate(rows):
        p.cond[i] = (c, s)
        set_transforms(p.cond, p.tf, i, rot)
        p.stat[i, 1], p.stat[i, 3], p.num[i] = e, x, n
    p.cnt[N_MACRO], p.cnt[N_MICRO] = 4, 10
    greedy_compaction(p, w, 20.0)
    # row 1 (lowest error) absorbs rows 0 and 2 (both contain 0.5); row 3 is inexperienced and
    # sorted last, but nothing after it: it survives
    assert p.cnt[N_MACRO] == 2
    kept = {float(p.cond[i, 0]): int(p.num[i]) for i in range(2)}
    assert kept == {0.5: 6, 0.1: 4}


def test_invariants_after_learning(trained: XCSF) -> None:
    st = trained.get_state()
    n = trained.n_macro
    assert st["num"].sum() == trained.n_micro <= trained.params["max_pop"]
    assert np.all(st["num"] >= 1)
    dz = 3
    assert np.all((st["cond"][:, :dz] >= 0) & (st["cond"][:, :dz] <= 1))
    assert np.all(st["cond"][:, dz : 2 * dz] > 0)
    tf = np.zeros((n, 2, 3, 3))
    for i in range(n):
        set_transforms(st["cond"], tf, i, np.zeros((3, 3)))
    np.testing.assert_array_equal(tf, trained._pop.tf[:n])
    pop = trained.population()
    assert isinstance(pop, pd.DataFrame) and len(pop) == n
    for col in ("center_0", "stretch_2", "angle_2", "numerosity", "fitness", "error",
                "experience", "set_size", "timestamp", "beta_1_2"):  # fmt: skip
        assert col in pop.columns
    assert pop.numerosity.sum() == trained.n_micro


def test_condensation_never_creates_new_conditions() -> None:
    Z, X, Y = kin_stream(9_000, 4)
    for ctype in (1, 3):
        m = small_model(compaction_start=5_001, compaction_type=ctype)
        m.partial_fit(Z[:5_000], X[:5_000], Y[:5_000])
        assert not m.condensing
        before = {tuple(r) for r in m.get_state()["cond"]}
        m.partial_fit(Z[5_000:5_001], X[5_000:5_001], Y[5_000:5_001])
        assert m.condensing and m.closest_matching
        m.partial_fit(Z[5_001:], X[5_001:], Y[5_001:])
        after = {tuple(r) for r in m.get_state()["cond"]}
        assert after <= before
        assert m.n_macro < len(before)


def test_compaction_falls_back_to_the_tens_and_ccm_predicts_everywhere() -> None:
    Z, X, Y = kin_stream(12_000, 5)
    m = small_model(max_pop=200, compaction_start=8_000)
    m.partial_fit(Z, X, Y)
    assert m.n_micro == 200 and m.n_macro < 40
    far = np.array([[0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [0.0, 1.0, 0.5]])
    J = m.predict_J(far)
    assert np.all(np.isfinite(J)) and np.all(np.abs(J).sum(axis=(1, 2)) > 0)


def test_update_returns_the_prediction_before_learning() -> None:
    Z, X, Y = kin_stream(500, 6)
    a, b = small_model(), small_model()
    online = np.array([a.update(z, x, y) for z, x, y in zip(Z, X, Y, strict=True)])
    out = np.zeros((500, 2))
    b.partial_fit(Z, X, Y, out=out)
    np.testing.assert_array_equal(online, out)
    assert states_equal(a.get_state(), b.get_state())
    assert a.iteration == 500
    # the first sample is covered by a fresh classifier: β = 0 predicts 0
    np.testing.assert_array_equal(online[0], 0.0)


# ---------------------------------------------------------------- determinism, evaluation
def test_determinism_per_seed() -> None:
    Z, X, Y = kin_stream(4_000, 2)
    a = small_model(seed=11).partial_fit(Z, X, Y)
    b = small_model(seed=11).partial_fit(Z, X, Y)
    c = small_model(seed=12).partial_fit(Z, X, Y)
    assert states_equal(a.get_state(), b.get_state())
    assert not states_equal(a.get_state(), c.get_state())


def test_evaluation_does_not_change_training() -> None:
    Z, X, Y = kin_stream(6_000, 3)
    kw = dict(compaction_start=3_000)
    a, b = small_model(**kw), small_model(**kw)
    zt, xt, _ = kin_stream(50, 9)
    for lo, hi in ((0, 2_000), (2_000, 4_000), (4_000, 6_000)):  # before and during CCM
        a.partial_fit(Z[lo:hi], X[lo:hi], Y[lo:hi])
        b.partial_fit(Z[lo:hi], X[lo:hi], Y[lo:hi])
        s = b.get_state()
        p1, j1 = b.predict(zt, xt), b.predict_J(zt)
        p2, j2 = b.predict(zt, xt), b.predict_J(zt)
        b.population()
        np.testing.assert_array_equal(p1, p2)
        np.testing.assert_array_equal(j1, j2)
        assert states_equal(s, b.get_state())
    assert states_equal(a.get_state(), b.get_state())


def test_single_and_batch_shapes(trained: XCSF) -> None:
    zt, xt, _ = kin_stream(5, 8)
    assert trained.predict(zt[0], xt[0]).shape == (2,)
    assert trained.predict(zt, xt).shape == (5, 2)
    assert trained.predict_J(zt[0]).shape == (2, 3)
    J = trained.predict_J(zt)
    assert J.shape == (5, 2, 3)
    np.testing.assert_array_equal(trained.predict_J(zt[2]), J[2])
    # no offset: the prediction is the local linear map applied to x
    np.testing.assert_allclose(trained.predict(zt, xt), np.einsum("tij,tj->ti", J, xt),
                               atol=1e-12)  # fmt: skip


def test_z_bounds_normalise_for_the_caller() -> None:
    q, qd, nu = proto.kinematics_samples(2_000, np.random.default_rng(10))
    a = small_model(z_low=0.0, z_high=2 * np.pi).partial_fit(q, qd, nu)
    b = small_model().partial_fit(q / (2 * np.pi), qd, nu)
    assert states_equal(a.get_state(), b.get_state())
    np.testing.assert_allclose(a.predict_J(q[:10]), b.predict_J(q[:10] / (2 * np.pi)))


# ---------------------------------------------------------------- persistence
def test_save_load_round_trip(tmp_path, trained: XCSF) -> None:
    m = small_model(z_low=[0, 0, 0], z_high=[1, 1, 1], compaction_start=9_000)
    Z, X, Y = kin_stream(5_000, 1)
    m.partial_fit(Z, X, Y)
    path = tmp_path / "model.xcsf"
    m.save(path)
    r = XCSF.load(path)
    assert r.params == m.params and r.seed == m.seed and r.iteration == m.iteration
    assert states_equal(r.get_state(), m.get_state())
    zt, xt, _ = kin_stream(100, 2)
    np.testing.assert_array_equal(r.predict(zt, xt), m.predict(zt, xt))
    np.testing.assert_array_equal(r.predict_J(zt), m.predict_J(zt))
    Z2, X2, Y2 = kin_stream(5_000, 12)  # crosses compaction_start: identical continuation
    m.partial_fit(Z2, X2, Y2)
    r.partial_fit(Z2, X2, Y2)
    assert m.condensing and r.condensing
    assert states_equal(r.get_state(), m.get_state())
    pd.testing.assert_frame_equal(r.population(), m.population())


def test_loading_a_bad_file_fails_clearly(tmp_path, trained: XCSF) -> None:
    text = tmp_path / "x.txt"
    text.write_text("not a model")
    with pytest.raises(ValueError, match="not a saved"):
        XCSF.load(text)
    npy = tmp_path / "a.npy"
    np.save(npy, np.zeros(3))
    with pytest.raises(ValueError, match="not an .npz"):
        XCSF.load(npy)
    other = tmp_path / "other.npz"
    np.savez(other, a=np.zeros(3))
    with pytest.raises(ValueError, match="no header"):
        XCSF.load(other)
    good = tmp_path / "good.npz"
    trained.save(good)
    with np.load(good) as d:
        arrays = {k: d[k] for k in d.files}
    header = json.loads(str(arrays["header"][()]))
    for change, msg in (({"format": "lwpr"}, "not a saved"), ({"format_version": 99}, "version")):
        bad = tmp_path / "bad.npz"
        np.savez(bad, **{**arrays, "header": np.array(json.dumps({**header, **change}))})
        with pytest.raises(ValueError, match=msg):
            XCSF.load(bad)
    bad = tmp_path / "shape.npz"
    np.savez(bad, **{**arrays, "beta": arrays["beta"][:, :, :2]})
    with pytest.raises(ValueError, match="shape"):
        XCSF.load(bad)
    trunc = tmp_path / "trunc.npz"
    trunc.write_bytes(good.read_bytes()[:200])
    with pytest.raises((ValueError, zipfile.BadZipFile)):
        XCSF.load(trunc)
    with pytest.raises(FileNotFoundError):
        XCSF.load(tmp_path / "missing.npz")


# ---------------------------------------------------------------- bad input
def test_bad_input_raises_and_leaves_the_model_unchanged(trained: XCSF) -> None:
    m = small_model()
    Z, X, Y = kin_stream(300, 13)
    m.partial_fit(Z, X, Y)
    before = m.get_state()
    bad_calls = [
        lambda: m.update(Z[0, :2], X[0], Y[0]),  # wrong z length
        lambda: m.update(Z[0], X[0], Y[0, :1]),  # wrong y length
        lambda: m.update(Z[:2], X[:2], Y[:2]),  # a batch to update
        lambda: m.update([np.nan, 0.5, 0.5], X[0], Y[0]),
        lambda: m.update(Z[0], [np.inf, 0, 0], Y[0]),
        lambda: m.update([1.5, 0.5, 0.5], X[0], Y[0]),  # z outside [0, 1]
        lambda: m.update([-1e-9, 0.5, 0.5], X[0], Y[0]),
        lambda: m.update(["a", "b", "c"], X[0], Y[0]),
        lambda: m.partial_fit(Z, X[:-1], Y),  # lengths differ
        lambda: m.partial_fit(Z, X, np.vstack([Y[:-1], [np.nan, 0]])),  # NaN in the last row
        lambda: m.partial_fit(np.vstack([Z[:-1], [[0.5, 2.0, 0.5]]]), X, Y),
        lambda: m.partial_fit(Z[:, :, None], X, Y),
        lambda: m.partial_fit(Z, X, Y, out=np.zeros((300, 3))),
        lambda: m.predict(Z[:3], X[:2]),
        lambda: m.predict(Z[0], X[:1]),
        lambda: m.predict_J([0.5, 0.5]),
        lambda: m.predict_J([[0.5, 0.5, 1.01]]),
    ]
    for call in bad_calls:
        with pytest.raises(ValueError):
            call()
        assert states_equal(before, m.get_state())


@pytest.mark.parametrize(
    "kw",
    [dict(max_pop=1), dict(eps0=0.0), dict(beta=1.5), dict(condition="cube"),
     dict(compaction_type=4), dict(compaction_start=-1), dict(compaction_start=1.5),
     dict(theta_ga=2.5), dict(offset=-1.0), dict(rls_lambda=0.0), dict(z_low=0.0),
     dict(z_low=[0, 0, 0], z_high=[1, 0, 1]), dict(nu=float("nan"))],
)  # fmt: skip
def test_bad_parameters_raise(kw: dict) -> None:
    with pytest.raises(ValueError):
        XCSF(3, 3, 2, **kw)


def test_defaults_are_the_java_ones() -> None:
    p = XCSF(2, 2, 1).params
    assert p["max_pop"] == 6400 and p["eps0"] == 0.01 and p["offset"] == 1.0
    assert p["theta_ga"] == 50 and p["selection_tau"] == 0.4 and p["n_closest"] == 20
    assert p["compaction_start"] is None and p["condition"] == "rotating"
    v = to_vector({**p, "compaction_start": 100_000})
    assert v[25] == 99_999 and v[26] == 99_999  # Java: on from the 100,000th iteration


def test_dynamics_setting_learns_an_affine_map() -> None:
    """The thesis' inverse-dynamics use (§3.2.2, §6.1.2, Eq. 3.10-3.12): z = (q, q̇), x = q̈ with
    offset 1 so that β = [b | A], closest-classifier matching always, r0min 0.25."""
    rng = np.random.default_rng(4)
    n = 6_000
    Zq = rng.uniform(0, 1, (n, 4))
    qdd = rng.uniform(-1, 1, (n, 2))

    def tau(z: np.ndarray, a: np.ndarray) -> np.ndarray:
        A = np.stack([np.stack([1.5 + 0.3 * np.cos(z[:, 1]), 0.2 * np.ones(len(z))], -1),
                      np.stack([0.2 * np.ones(len(z)), 0.8 + 0.1 * z[:, 0]], -1)], -2)  # fmt: skip
        b = np.stack([0.5 * z[:, 2] * z[:, 3], np.sin(z[:, 0])], -1)
        return np.einsum("tij,tj->ti", A, a) + b

    m = XCSF(4, 2, 2, max_pop=300, eps0=0.01, offset=1.0, closest_match=True, min_stretch=0.25,
             seed=2)  # fmt: skip
    m.partial_fit(Zq, qdd, tau(Zq, qdd))
    assert m.closest_matching and not m.condensing
    zt, at = rng.uniform(0, 1, (500, 4)), rng.uniform(-1, 1, (500, 2))
    err = np.abs(m.predict(zt, at) - tau(zt, at)).mean()
    # the local maps b_k + A_k q̈ (constant over each condition) beat a single global one fitted
    # by least squares (observed ratio ≈ 0.6 with these 6,000 samples)
    F = np.column_stack([np.ones(n), qdd])
    coef = np.linalg.lstsq(F, tau(Zq, qdd), rcond=None)[0]
    base = np.abs(np.column_stack([np.ones(500), at]) @ coef - tau(zt, at)).mean()
    assert err < 0.75 * base and err < 0.15 * np.abs(tau(zt, at)).mean()
    assert "beta_0_offset" in m.population().columns
    assert m.predict_J(zt).shape == (500, 2, 2)


# ---------------------------------------------------------------- one-sample fast paths
# update / predict / predict_J on 1-D float64 arrays take compiled one-sample kernels
# (redlearn.learners.xcsf.single); they must give exactly what the batch paths give.
FAST_CASES = {
    "bounds, no offset, CCM from 1,500": dict(
        z_low=0.0, z_high=2 * np.pi, compaction_start=1_500, compaction_type=3
    ),
    "offset, axis": dict(offset=1.0, condition="axis"),
    "closest matching": dict(closest_match=True, z_low=[0, 0, 0], z_high=[2 * np.pi] * 3),
    "forgetting": dict(rls_lambda=0.999, max_pop=60),
}


def _case_stream(kw: dict, n: int, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    q, qd, nu = proto.kinematics_samples(n, np.random.default_rng(seed))
    return (q if "z_low" in kw else q / (2 * np.pi)), qd, nu


def _no_general_path(monkeypatch) -> None:
    def general(*args, **kwargs):
        raise AssertionError("the general path was taken")

    monkeypatch.setattr(XCSF, "_check", general)


@pytest.mark.parametrize("case", list(FAST_CASES))
def test_repeated_update_learns_what_partial_fit_learns(case: str, monkeypatch) -> None:
    """Same predictions before each update, same population, counters and generator states
    (training and evaluation) after a stream through covering, the GA, deletion, subsumption
    and (first case) compaction, greedy and closest-classifier matching."""
    kw = FAST_CASES[case]
    Z, X, Y = _case_stream(kw, 3_000, 21)
    a, b = small_model(**kw), small_model(**kw)
    out = np.zeros((len(Z), 2))
    b.partial_fit(Z, X, Y, out=out)
    with monkeypatch.context() as mp:
        _no_general_path(mp)
        online = np.array([a.update(z, x, y) for z, x, y in zip(Z, X, Y, strict=True)])
    np.testing.assert_array_equal(online, out)
    assert states_equal(a.get_state(), b.get_state())
    np.testing.assert_array_equal(a._eval_state, b._eval_state)
    if "compaction_start" in kw:
        assert a.condensing and a.closest_matching


@pytest.mark.parametrize("case", list(FAST_CASES))
def test_single_predictions_equal_the_batch_paths(case: str, monkeypatch) -> None:
    kw = FAST_CASES[case]
    Z, X, Y = _case_stream(kw, 2_500, 22)
    m = small_model(**kw).partial_fit(Z, X, Y)
    zt, xt, _ = _case_stream(kw, 200, 23)
    far = np.array([[0.0, 0.0, 0.0], [1.0, 1.0, 1.0]]) * (2 * np.pi if "z_low" in kw else 1.0)
    zt = np.vstack([zt, far])  # no d² < 1 match there: closest-classifier fallback
    xt = np.vstack([xt, xt[:2]])
    before, ev = m.get_state(), m._eval_state.copy()
    with monkeypatch.context() as mp:
        _no_general_path(mp)
        J1 = np.array([m.predict_J(z) for z in zt])
        P1 = np.array([m.predict(z, x) for z, x in zip(zt, xt, strict=True)])
    for s in range(len(zt)):  # a one-row batch: the general path, its own fresh generator copy
        np.testing.assert_array_equal(J1[s], m.predict_J(zt[s : s + 1])[0])
        np.testing.assert_array_equal(P1[s], m.predict(zt[s : s + 1], xt[s : s + 1])[0])
    # the whole batch in one call agrees too (ties in the closest-classifier ranking aside,
    # which these random points do not have)
    np.testing.assert_array_equal(J1, m.predict_J(zt))
    np.testing.assert_array_equal(P1, m.predict(zt, xt))
    assert J1.shape == (len(zt), 2, 3) and P1.shape == (len(zt), 2)
    assert states_equal(before, m.get_state())
    np.testing.assert_array_equal(ev, m._eval_state)


def test_single_predictions_break_ties_with_a_fresh_evaluation_generator(trained: XCSF) -> None:
    """Closest-classifier matching breaks exact d² ties with the evaluation generator, a fresh
    copy per call: duplicated classifiers (with different linear models) make the ties decide
    the prediction, and the one-sample calls must still equal one-row batches, call after
    call, and leave the generator as it was."""
    st = trained.get_state()
    n = 40
    dup = {k: np.concatenate([v[:n], v[:n]]) for k, v in st.items() if k not in ("cnt", "rng")}
    dup["beta"][n:] *= -1.0
    dup["cnt"] = st["cnt"].copy()
    dup["cnt"][N_MACRO], dup["cnt"][N_MICRO] = 2 * n, dup["num"].sum()
    dup["rng"] = st["rng"]
    models = []
    for seed in (7, 8):  # the evaluation generator derives from the seed
        m = small_model(seed=seed, closest_match=True, n_closest=5)
        m._set_state(dup, "test")
        models.append(m)
    zt, xt, _ = kin_stream(60, 28)
    results = []
    for m in models:
        ev = m._eval_state.copy()
        J1 = np.array([m.predict_J(z) for z in zt])
        P1 = np.array([m.predict(z, x) for z, x in zip(zt, xt, strict=True)])
        for s in range(len(zt)):
            np.testing.assert_array_equal(J1[s], m.predict_J(zt[s : s + 1])[0])
            np.testing.assert_array_equal(P1[s], m.predict(zt[s : s + 1], xt[s : s + 1])[0])
        np.testing.assert_array_equal(J1, [m.predict_J(z) for z in zt])
        np.testing.assert_array_equal(ev, m._eval_state)
        results.append(J1)
    assert not np.array_equal(*results)  # the ties do decide: another generator, other Ĵ


def test_single_calls_on_other_input_kinds_agree(trained: XCSF, monkeypatch) -> None:
    """Lists, float32 and strided arrays take the general path, with the same results (numba's
    dispatcher turns away from the fast kernels whatever is not a 1-D C-contiguous writeable
    float64 array); the control loop's inputs (np.mod output, (3,), (3,), (2,)) take the fast
    path."""
    zt, xt, yt = kin_stream(20, 24)
    z, x = zt[3], xt[3]
    J, P = trained.predict_J(z), trained.predict(z, x)
    strided = np.repeat(z, 2)[::2]
    for other in (list(z), strided):
        np.testing.assert_array_equal(trained.predict_J(other), J)
        np.testing.assert_array_equal(trained.predict(other, list(x)), P)
        np.testing.assert_array_equal(trained.predict(z, np.repeat(x, 2)[::2]), P)
    z32, x32 = z.astype(np.float32), x.astype(np.float32)
    np.testing.assert_array_equal(trained.predict_J(z32), trained.predict_J(z32.astype(float)))
    P32 = trained.predict(z32.astype(float), x32.astype(float))
    np.testing.assert_array_equal(trained.predict(z32, x32), P32)
    read_only = z.copy()
    read_only.flags.writeable = False
    for other in (read_only, strided, z32, z[None], z.astype(np.int64)):
        with pytest.raises(TypeError):
            xcsf_single.jacobian_one(trained._block, other, np.empty((2, 3)))
    # the loop: XCSFTaskModel with q in joint units, as ch4_xcsf builds it
    q = zt * 2 * np.pi
    a = small_model(z_low=np.zeros(3), z_high=np.full(3, 2 * np.pi))
    b = small_model(z_low=np.zeros(3), z_high=np.full(3, 2 * np.pi))
    tm = XCSFTaskModel(a, "ee")
    with monkeypatch.context() as mp:
        _no_general_path(mp)
        for k in range(len(q)):
            a.update(wrap_joint(q[k] + 2 * np.pi), xt[k], yt[k])  # np.mod output
            pos, Jk = tm.predict(q[k])
            assert np.all(np.isnan(pos)) and Jk.shape == (2, 3)
    # the same stream through the general path (lists) learns the same model
    for k in range(len(q)):
        b.update(list(wrap_joint(q[k] + 2 * np.pi)), list(xt[k]), list(yt[k]))
    assert states_equal(a.get_state(), b.get_state())
    np.testing.assert_array_equal(tm.predict(q[5])[1], b.predict_J(q[5:6])[0])


@pytest.mark.parametrize("bounds", [False, True])
def test_bad_single_inputs_raise_and_leave_the_model_unchanged(bounds: bool) -> None:
    """Bad samples in the fast path's own format (1-D C-contiguous float64) raise the general
    path's ValueError and change nothing, with z bounds or without."""
    kw = dict(z_low=0.0, z_high=2 * np.pi) if bounds else {}
    m = small_model(**kw)
    Z, X, Y = _case_stream(kw, 400, 25)
    m.partial_fit(Z, X, Y)
    hi = 2 * np.pi if bounds else 1.0
    z, x, y = Z[0].copy(), X[0].copy(), Y[0].copy()
    a = np.array
    nan, inf = np.nan, np.inf
    cases = [
        (m.update, (z[:2].copy(), x, y), "shape"),
        (m.update, (np.append(z, 0.5), x, y), "shape"),
        (m.update, (z, x[:2].copy(), y), "shape"),
        (m.update, (z, x, np.append(y, 0.0)), "shape"),
        (m.update, (np.zeros(0), x, y), "shape"),
        (m.update, (a([nan, 0.5, 0.5]), x, y), "NaN"),
        (m.update, (a([0.5, inf, 0.5]), x, y), "NaN"),
        (m.update, (z, a([0.0, -inf, 0.0]), y), "NaN"),
        (m.update, (z, x, a([0.0, nan])), "NaN"),
        (m.update, (a([0.5, 0.5, 1.01 * hi]), x, y), r"\[0, 1\]"),
        (m.update, (a([0.5, -1e-9, 0.5]), x, y), r"\[0, 1\]"),
        (m.predict, (a([0.5, 0.5, 1.5 * hi]), x), r"\[0, 1\]"),
        (m.predict, (z, a([nan, 0.0, 0.0])), "NaN"),
        (m.predict, (z, x[:2].copy()), "shape"),
        (m.predict_J, (a([0.5, nan, 0.5]),), "NaN"),
        (m.predict_J, (a([-0.1, 0.5, 0.5]),), r"\[0, 1\]"),
        (m.predict_J, (z[:2].copy(),), "shape"),
    ]
    before, ev = m.get_state(), m._eval_state.copy()
    for call, args, msg in cases:
        with pytest.raises(ValueError, match=msg):
            call(*args)
        assert states_equal(before, m.get_state())
        np.testing.assert_array_equal(ev, m._eval_state)
    # the edges of the range are fine
    m.update(a([0.0, hi, 0.5 * hi]), x, y)
    assert m.iteration == 401


def test_copies_and_pickles_keep_the_fast_path_bound_to_their_own_arrays() -> None:
    """All arrays of a model are views into one block that the fast path hands to numba; a
    copy or an unpickled model must get views into its *own* block."""
    Z, X, Y = kin_stream(3_000, 26)
    m = small_model().partial_fit(Z[:1_500], X[:1_500], Y[:1_500])
    ref = small_model().partial_fit(Z, X, Y)
    for c in (copy.deepcopy(m), pickle.loads(pickle.dumps(m))):
        before = m.get_state()
        for k in range(1_500, 2_000):  # the fast path on the copy ...
            c.update(Z[k], X[k], Y[k])
        c.partial_fit(Z[2_000:], X[2_000:], Y[2_000:])  # ... then the batch path
        assert states_equal(c.get_state(), ref.get_state())
        assert states_equal(m.get_state(), before)  # the original is untouched
        assert not np.shares_memory(c._block, m._block)
        assert np.shares_memory(c._pop.cond, c._block) and np.shares_memory(c._par, c._block)


def test_the_block_layout_is_disjoint_and_complete() -> None:
    m = XCSF(3, 3, 2, max_pop=50, offset=1.0)
    views = {f"pop.{k}": v for k, v in m._pop._asdict().items()}
    views |= {f"work.{k}": v for k, v in m._work._asdict().items()}
    views |= {f"eval.{k}": v for k, v in m._eval_work._asdict().items()}
    views |= {f"off.{k}": v for k, v in m._off._asdict().items()}
    views |= {"par": m._par, "eval_state": m._eval_state}
    fresh = {f"pop.{k}": v for k, v in alloc(52, 3, 3, 2, 4)._asdict().items()}
    fresh |= {f"work.{k}": v for k, v in alloc_work(52, 3, 2, 4)._asdict().items()}
    lo, hi = m._block.__array_interface__["data"][0], m._block.nbytes
    spans = []
    for name, v in views.items():
        assert v.flags.c_contiguous and v.flags.writeable and v.flags.aligned, name
        assert np.shares_memory(v, m._block), name
        start = v.__array_interface__["data"][0] - lo
        assert start % 64 == 0 and 0 <= start and start + v.nbytes <= hi, name
        spans.append((start, start + v.nbytes, name))
        if name in fresh:  # the same arrays alloc / alloc_work give
            assert v.shape == fresh[name].shape and v.dtype == fresh[name].dtype, name
    spans.sort()
    for (_, end, a), (start, _, b) in zip(spans, spans[1:], strict=False):
        assert end <= start, (a, b)
    # the views read back from the block are these arrays
    again = xcsf_single.model_views(m._block)
    assert all(np.shares_memory(a, b) for a, b in zip(again.pop, m._pop, strict=True))
    assert np.array_equal(m._work.ctl, [0, -1, -1]) and np.array_equal(m._eval_work.ctl,
                                                                       [0, -1, -1])  # fmt: skip


def test_written_out_kernels_equal_the_general_loops() -> None:
    """all_dist2 (dz = 3) and rls_update3 are the loops of dist2 and rls_update written out:
    the same numbers, bit for bit."""
    rng = np.random.default_rng(27)
    p = alloc(64, 3, 3, 1, 1)
    rot = np.zeros((3, 3))
    for i in range(64):
        p.cond[i] = np.r_[rng.uniform(0, 1, 3), rng.uniform(0.01, 1.0, 3),
                          rng.uniform(0, 2 * np.pi, 3)]  # fmt: skip
        set_transforms(p.cond, p.tf, i, rot)
    p.cnt[N_MACRO] = 64
    d2 = np.zeros(64)
    for _ in range(50):
        z = rng.uniform(0, 1, 3)
        all_dist2(p, z, d2)
        np.testing.assert_array_equal(d2, [dist2(p.cond, p.tf, i, z) for i in range(64)])
    for lam in (1.0, 0.97):
        b1, b2 = np.zeros((2, 2, 3)), np.zeros((2, 2, 3))
        g1, g2 = np.zeros((2, 3, 3)), np.zeros((2, 3, 3))
        for g in (g1, g2):
            init_gain(g, 1, 1000.0)
        s1, s2 = np.zeros((2, 3)), np.zeros((2, 3))
        for _ in range(300):
            xe, y = rng.uniform(-1, 1, 3), rng.normal(size=2)
            rls_update(b1, g1, 1, xe, y, lam, s1[0], s1[1])
            rls_update3(b2, g2, 1, xe, y, lam, s2[0], s2[1])
            assert np.array_equal(b1, b2) and np.array_equal(g1, g2) and np.array_equal(s1, s2)
