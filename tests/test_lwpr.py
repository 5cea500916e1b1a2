"""Properties of :class:`redlearn.learners.lwpr.LWPR` (thesis §2.1.4; reference SPEC.md).

Speed is measured in ``bench/bench_lwpr.py`` only.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from redlearn.learners import LWPR as LWPRExported
from redlearn.learners.lwpr import LWPR

L1, L2, L3 = 0.5, 0.4, 0.2
THESIS = dict(norm_in=2 * np.pi, init_D=20.0, init_alpha=1e4, w_gen=0.5, penalty=1e-6)


def fk3(q: np.ndarray) -> np.ndarray:
    """End-effector position of the thesis' 3-link planar arm, links along +y at q = 0."""
    a1 = q[:, 0]
    a2 = a1 + q[:, 1]
    a3 = a2 + q[:, 2]
    x = -(L1 * np.sin(a1) + L2 * np.sin(a2) + L3 * np.sin(a3))
    y = L1 * np.cos(a1) + L2 * np.cos(a2) + L3 * np.cos(a3)
    return np.stack([x, y], axis=1)


def assert_jacobian_matches_fd(model: LWPR, X: np.ndarray, J: np.ndarray, rtol: float,
                               atol: float, h: float = 1e-6) -> None:
    """``J`` (t, n_out, n_in) equals central finite differences of ``model.predict`` at ``X``."""
    for i in range(X.shape[1]):
        e = np.zeros(X.shape[1])
        e[i] = h
        fd = (model.predict(X + e) - model.predict(X - e)) / (2 * h)
        np.testing.assert_allclose(J[:, :, i], fd, rtol=rtol, atol=atol)


@pytest.fixture(scope="module")
def stream() -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(7)
    q = rng.uniform(0.0, 2 * np.pi, (1500, 3))
    return q, fk3(q)


@pytest.fixture(scope="module")
def trained(stream) -> LWPR:
    q, y = stream
    return LWPR(3, 2, **THESIS).partial_fit(q, y)


def state(m: LWPR) -> tuple[np.ndarray, ...]:
    return (m._G.copy(), m._F.copy(), m._cnt.copy(), m._stats.copy())


def assert_same_state(a: tuple[np.ndarray, ...], m: LWPR) -> None:
    for x, y in zip(a, state(m), strict=True):
        np.testing.assert_array_equal(x, y)


def test_exported_from_package() -> None:
    assert LWPRExported is LWPR


def test_shapes(trained: LWPR) -> None:
    x = np.array([1.0, 2.0, 3.0])
    X = np.tile(x, (4, 1))
    assert trained.predict(x).shape == (2,)
    assert trained.predict(X).shape == (4, 2)
    y, J = trained.predict_J(x)
    assert y.shape == (2,) and J.shape == (2, 3)
    Y, JJ = trained.predict_J(X)
    assert Y.shape == (4, 2) and JJ.shape == (4, 2, 3)
    np.testing.assert_allclose(Y[0], y, rtol=0, atol=1e-14)
    yc, conf = trained.predict_conf(X)
    assert yc.shape == conf.shape == (4, 2) and np.all(conf > 0)
    assert isinstance(trained.n_rfs, tuple) and len(trained.n_rfs) == 2
    assert all(isinstance(v, int) and v > 16 for v in trained.n_rfs)  # grew past capacity 16


def test_predict_J_matches_finite_differences(trained: LWPR) -> None:
    rng = np.random.default_rng(1)
    X = rng.uniform(0.3, 2 * np.pi - 0.3, (20, 3))
    _, J = trained.predict_J(X)
    assert_jacobian_matches_fd(trained, X, J, rtol=1e-5, atol=1e-6)


def test_predict_J_value_equals_predict(trained: LWPR) -> None:
    X = np.random.default_rng(2).uniform(0, 2 * np.pi, (50, 3))
    np.testing.assert_allclose(trained.predict_J(X)[0], trained.predict(X), rtol=0, atol=1e-13)


def test_learns_fk3(trained: LWPR) -> None:
    rng = np.random.default_rng(3)
    q = rng.uniform(0, 2 * np.pi, (500, 3))
    y = fk3(q)
    err = np.mean((trained.predict(q) - y) ** 2, axis=0) / np.var(y, axis=0)
    assert np.all(err < 0.3), err


def test_linear_function_recovers_A() -> None:
    rng = np.random.default_rng(4)
    A = np.array([[1.5, -0.5, 0.25], [0.3, 2.0, -1.0]])
    b = np.array([0.7, -0.2])
    X = rng.uniform(-1, 1, (20000, 3))
    Y = X @ A.T + b
    m = LWPR(3, 2, init_D=0.5, w_gen=0.2).partial_fit(X, Y)
    assert all(n <= 5 for n in m.n_rfs)  # wide fields suffice for a linear map
    assert np.all(m.receptive_fields(0)["n_reg"] == 3)  # all PLS projections were added
    Xt = rng.uniform(-0.8, 0.8, (100, 3))
    Yh, J = m.predict_J(Xt)
    # incremental PLS with forgetting converges slowly, not to machine precision
    np.testing.assert_allclose(Yh, Xt @ A.T + b, atol=0.02)
    np.testing.assert_allclose(J, np.broadcast_to(A, J.shape), atol=0.02)
    np.testing.assert_allclose(J.mean(axis=0), A, atol=0.015)


def test_save_load_round_trip(tmp_path: Path, stream) -> None:
    q, y = stream
    m = LWPR(3, 2, **THESIS, meta=True, diag_only=False).partial_fit(q[:800], y[:800])
    path = tmp_path / "model.npz"
    m.save(path)
    m2 = LWPR.load(path)
    assert m2.n_rfs == m.n_rfs and m2.n_pruned == m.n_pruned and m2.n_data == m.n_data
    assert m2.params == m.params
    X = q[800:900]
    np.testing.assert_array_equal(m2.predict(X), m.predict(X))
    for a, b in zip(m2.predict_J(X), m.predict_J(X), strict=True):
        np.testing.assert_array_equal(a, b)
    # identical continued learning
    yp1 = np.array([m.update(qq, yy) for qq, yy in zip(q[800:850], y[800:850], strict=True)])
    yp2 = np.array([m2.update(qq, yy) for qq, yy in zip(q[800:850], y[800:850], strict=True)])
    np.testing.assert_array_equal(yp1, yp2)
    m.partial_fit(q[850:], y[850:])
    m2.partial_fit(q[850:], y[850:])
    assert m2.n_rfs == m.n_rfs
    np.testing.assert_array_equal(m2.predict(X), m.predict(X))


def test_update_equals_partial_fit(stream) -> None:
    q, y = stream
    a = LWPR(3, 2, **THESIS).partial_fit(q[:300], y[:300])
    b = LWPR(3, 2, **THESIS)
    yp = np.array([b.update(qq, yy) for qq, yy in zip(q[:300], y[:300], strict=True)])
    assert a.n_rfs == b.n_rfs
    np.testing.assert_array_equal(a.predict(q[:50]), b.predict(q[:50]))
    assert yp.shape == (300, 2) and np.all(np.isfinite(yp))
    np.testing.assert_array_equal(yp[0], [0.0, 0.0])  # no trustworthy RF yet


def test_n_out_2_equals_two_single_output_models(stream) -> None:
    q, y = stream
    both = LWPR(3, 2, **THESIS, norm_out=[0.5, 2.0]).partial_fit(q[:700], y[:700])
    one = [LWPR(3, 1, **THESIS, norm_out=s).partial_fit(q[:700], y[:700, d:d + 1])
           for d, s in enumerate([0.5, 2.0])]
    X = q[700:800]
    Yb, Jb = both.predict_J(X)
    for d in range(2):
        Yd, Jd = one[d].predict_J(X)
        assert both.n_rfs[d] == one[d].n_rfs[0]
        np.testing.assert_array_equal(Yb[:, d], Yd[:, 0])
        np.testing.assert_array_equal(Jb[:, d], Jd[:, 0])


def test_bisquare_kernel(stream) -> None:
    q, y = stream
    m = LWPR(3, 2, **THESIS, kernel="bisquare").partial_fit(q[:1000], y[:1000])
    assert all(n > 1 for n in m.n_rfs)
    X = np.random.default_rng(5).uniform(0.5, 2 * np.pi - 0.5, (20, 3))
    Y, J = m.predict_J(X)
    assert np.all(np.isfinite(Y)) and np.all(np.isfinite(J))
    assert_jacobian_matches_fd(m, X, J, rtol=1e-4, atol=1e-5)


def test_init_D_forms_are_equivalent(stream) -> None:
    q, y = stream
    forms = [20.0, np.full(3, 20.0), 20.0 * np.eye(3)]
    models = [LWPR(3, 1, norm_in=2 * np.pi, init_D=f, init_alpha=1e4, w_gen=0.5)
              .partial_fit(q[:300], y[:300, :1]) for f in forms]
    preds = [m.predict(q[:40]) for m in models]
    for p in preds[1:]:
        np.testing.assert_array_equal(p, preds[0])


def test_full_init_D_and_full_metric_learn(stream) -> None:
    q, y = stream
    D = np.array([[20.0, 2.0, 0.0], [2.0, 15.0, 1.0], [0.0, 1.0, 25.0]])
    m = LWPR(3, 2, norm_in=2 * np.pi, init_D=D, init_alpha=250.0, w_gen=0.5, diag_only=False,
             meta=True).partial_fit(q[:1000], y[:1000])
    Y = m.predict(q[1000:1200])
    assert np.all(np.isfinite(Y))
    rf = m.receptive_fields(0)
    assert rf["D"].shape == (m.n_rfs[0], 3, 3)
    np.testing.assert_allclose(rf["D"], np.transpose(rf["D"], (0, 2, 1)))
    assert np.all(np.linalg.eigvalsh(rf["D"]) > 0)


def test_one_input() -> None:
    rng = np.random.default_rng(6)
    x = rng.uniform(-2, 2, (2000, 1))
    y = np.sin(2 * x)
    m = LWPR(1, 1, init_D=10.0, w_gen=0.2).partial_fit(x, y)
    xt = np.linspace(-1.8, 1.8, 50)[:, None]
    assert np.sqrt(np.mean((m.predict(xt) - np.sin(2 * xt)) ** 2)) < 0.05


def test_no_receptive_field_predicts_zero() -> None:
    m = LWPR(2, 1)
    np.testing.assert_array_equal(m.predict(np.zeros(2)), [0.0])
    y, J = m.predict_J(np.zeros((3, 2)))
    assert not y.any() and not J.any()
    _, conf = m.predict_conf(np.zeros(2))
    assert conf[0] == pytest.approx(1e20)


# -- bad input --------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "kwargs",
    [
        dict(init_D=-1.0),
        dict(init_D=np.array([[1.0, 2.0], [2.0, 1.0]])),  # indefinite
        dict(init_D=np.array([[1.0, 0.5], [0.0, 1.0]])),  # not symmetric
        dict(init_D=np.ones(3)),  # wrong length
        dict(init_D=np.nan),
        dict(init_alpha=-1.0),
        dict(norm_in=0.0),
        dict(norm_out=[1.0, 2.0]),
        dict(kernel="cauchy"),
        dict(init_lambda=1.5),
        dict(w_gen=float("inf")),
    ],
)
def test_bad_parameters_raise(kwargs) -> None:
    with pytest.raises(ValueError):
        LWPR(2, 1, **kwargs)


@pytest.mark.parametrize("n_in", [0, -1, 2.5, True])
def test_bad_dimensions_raise(n_in) -> None:
    with pytest.raises(ValueError):
        LWPR(n_in, 1)


def test_bad_samples_raise_and_leave_model_unchanged(trained: LWPR) -> None:
    before = state(trained)
    bad_updates = [
        (np.array([1.0, np.nan, 0.0]), np.zeros(2)),
        (np.array([1.0, 0.0, 0.0]), np.array([np.inf, 0.0])),
        (np.zeros(2), np.zeros(2)),
        (np.zeros(3), np.zeros(3)),
        (np.zeros((1, 3)), np.zeros(2)),
    ]
    for x, y in bad_updates:
        with pytest.raises(ValueError):
            trained.update(x, y)
    X = np.random.default_rng(0).uniform(0, 6, (10, 3))
    Y = fk3(X)
    Y[-1, 0] = np.nan
    with pytest.raises(ValueError):
        trained.partial_fit(X, Y)
    with pytest.raises(ValueError):
        trained.partial_fit(X[:, :2], Y)
    with pytest.raises(ValueError):
        trained.partial_fit(X, Y[:5])
    for bad in (np.array([np.nan, 0.0, 0.0]), np.zeros(4), np.zeros((2, 2)), np.zeros((2, 3, 1))):
        for fn in (trained.predict, trained.predict_J, trained.predict_conf):
            with pytest.raises(ValueError):
                fn(bad)
    assert_same_state(before, trained)


def test_load_bad_files_raise(tmp_path: Path, trained: LWPR) -> None:
    text = tmp_path / "model.txt"
    text.write_text("not a model")
    foreign = tmp_path / "foreign.npz"
    np.savez(foreign, a=np.arange(3))
    pickled = tmp_path / "pickled.npy"
    np.save(pickled, np.array([{"a": 1}], dtype=object), allow_pickle=True)
    good = tmp_path / "good.npz"
    trained.save(good)
    with np.load(good, allow_pickle=False) as data:
        arrays = {k: data[k] for k in data.files}
    future = tmp_path / "future.npz"
    np.savez(future, **{**arrays, "format_version": np.array(99)})
    truncated = tmp_path / "truncated.npz"
    np.savez(truncated, **{k: v for k, v in arrays.items() if k != "rf_M"})
    mismatch = tmp_path / "mismatch.npz"
    np.savez(mismatch, **{**arrays, "n_rfs": arrays["n_rfs"] + 1})
    badjson = tmp_path / "badjson.npz"
    params = json.loads(str(arrays["params_json"]))
    params["init_D"] = -5.0
    np.savez(badjson, **{**arrays, "params_json": np.array(json.dumps(params))})
    for path in (text, foreign, pickled, future, truncated, mismatch, badjson):
        with pytest.raises(ValueError):
            LWPR.load(path)
    with pytest.raises(FileNotFoundError):
        LWPR.load(tmp_path / "missing.npz")
    assert LWPR.load(good).n_rfs == trained.n_rfs


# -- fast paths and internal consistency --------------------------------------------------------
def live_state(m: LWPR) -> tuple[np.ndarray, ...]:
    """The RF records, scan table and counters in use (slots past each output's count are free)."""
    k = m.n_rfs
    G = np.concatenate([m._G[d, :k[d]] for d in range(m.n_out)])
    F = np.concatenate([m._F[d, :k[d]] for d in range(m.n_out)])
    S = np.concatenate([m._S[d, :, :k[d]] for d in range(m.n_out)], axis=1)
    return G, F, S, m._cnt.copy(), m._stats.copy()


def assert_same_live_state(a: LWPR, b: LWPR) -> None:
    for x, y in zip(live_state(a), live_state(b), strict=True):
        np.testing.assert_array_equal(x, y)


def test_single_sample_fast_paths_equal_general_paths(trained: LWPR) -> None:
    rng = np.random.default_rng(8)
    X = rng.uniform(0, 2 * np.pi, (30, 3))
    Yb, Jb = trained.predict_J(X)
    Pb = trained.predict(X)
    wide = np.zeros((30, 6))
    wide[:, ::2] = X  # rows of a non-contiguous view take the general path
    for t, x in enumerate(X):
        y, J = trained.predict_J(x)  # fast path
        y2, J2 = trained.predict_J(list(x))  # general path
        y3, J3 = trained.predict_J(wide[t, ::2])
        for a in (y2, y3, Yb[t]):
            np.testing.assert_array_equal(y, a)
        for a in (J2, J3, Jb[t]):
            np.testing.assert_array_equal(J, a)
        np.testing.assert_array_equal(trained.predict(x), Pb[t])
        np.testing.assert_array_equal(trained.predict(x), y)
    y1, J1 = trained.predict_J(X[0])
    y2, J2 = trained.predict_J(X[0])
    assert not np.shares_memory(y1, y2) and not np.shares_memory(J1, J2)  # fresh outputs
    assert y1.shape == (2,) and J1.shape == (2, 3)


def test_update_fast_path_equals_general_path_and_partial_fit(stream) -> None:
    q, y = stream
    fast, general, batch = (LWPR(3, 2, **THESIS) for _ in range(3))
    yp_fast = np.array([fast.update(a, b) for a, b in zip(q[:400], y[:400], strict=True)])
    yp_gen = np.array([general.update(list(a), tuple(b))
                       for a, b in zip(q[:400], y[:400], strict=True)])
    batch.partial_fit(q[:400], y[:400])
    np.testing.assert_array_equal(yp_fast, yp_gen)
    assert_same_live_state(fast, general)
    assert_same_live_state(fast, batch)
    one = LWPR(3, 1, **THESIS)
    for a, b in zip(q[:50], y[:50, :1], strict=True):
        assert one.update(a, b).shape == (1,)
        one.update(a, float(b[0]))  # scalar y of a one-output model: general path


def test_partial_fit_in_chunks_equals_one_stream(stream) -> None:
    """Capacity growth restarts the compiled loop and cached slopes are refreshed at the end
    of every call; neither may change a number."""
    q, y = stream
    whole = LWPR(3, 2, **THESIS, w_prune=0.8).partial_fit(q, y)
    for step in (1, 7, 160):
        chunked = LWPR(3, 2, **THESIS, w_prune=0.8)
        for a in range(0, len(q), step):
            chunked.partial_fit(q[a:a + step], y[a:a + step])
        assert_same_live_state(whole, chunked)
    assert sum(whole.n_pruned) > 0


def test_scan_table_mirrors_records(tmp_path: Path, stream) -> None:
    from redlearn.learners.lwpr.layout import scan_table

    q, y = stream
    for kwargs in (dict(w_prune=0.8), dict(diag_only=False, meta=True, init_alpha=250.0)):
        m = LWPR(3, 2, **{**THESIS, **kwargs}).partial_fit(q[:900], y[:900])
        S = scan_table(m._G, np.array(m.n_rfs), 3)
        for d in range(2):
            k = m.n_rfs[d]
            np.testing.assert_array_equal(m._S[d, :, :k], S[d, :, :k])
        m.save(tmp_path / "m.npz")
        assert_same_live_state(m, LWPR.load(tmp_path / "m.npz"))


def test_fast_paths_reject_non_finite_input_and_leave_model_unchanged(trained: LWPR) -> None:
    before = state(trained)
    S_before = trained._S.copy()
    x_ok = np.array([1.0, 2.0, 3.0])
    for bad in (np.nan, np.inf, -np.inf):
        x = x_ok.copy()
        x[1] = bad
        with pytest.raises(ValueError):
            trained.update(x, np.zeros(2))
        with pytest.raises(ValueError):
            trained.update(x_ok, np.array([0.0, bad]))
        for fn in (trained.predict, trained.predict_J):
            with pytest.raises(ValueError):
                fn(x)
    assert_same_state(before, trained)
    np.testing.assert_array_equal(S_before, trained._S)


def test_update_kernel_refuses_other_options_or_input_size(stream) -> None:
    """The update kernel is compiled per n_in and structural options; one compiled for other
    options (or given X of another width) learns nothing and says so."""
    from redlearn.learners.lwpr.kernels import update_stream_kernel

    q, y = stream
    m = LWPR(3, 2, **THESIS, meta=True, diag_only=False).partial_fit(q[:50], y[:50])
    before = state(m)
    args = (m._G, m._F, m._S, m._cnt, m._par, m._stats)
    work = (m._uw_f, m._uw_i)
    thesis_kernel = update_stream_kernel(3)  # Gaussian, diagonal, update_D, no meta
    assert thesis_kernel(*args, q[50:60], y[50:60], np.empty((10, 2)), 0, *work) == -2
    own = update_stream_kernel(*m._kernel_key)
    assert own(*args, q[50:60, :2].copy(), y[50:60], np.empty((10, 2)), 0, *work) == -2
    assert own(*args, q[50:60], y[50:60], np.empty((10, 2)), 0, m._uw_f[:10], m._uw_i) == -2
    assert_same_state(before, m)
    assert own(*args, q[50:60], y[50:60], np.empty((10, 2)), 0, *work) == 10
    cap = m._G.shape[1]
    assert not m._uw_i[cap:3 * cap].any()  # the stale flags (n_out = 2) are left at zero


@pytest.mark.parametrize("kernel", ["gaussian", "bisquare"])
@pytest.mark.parametrize("w_gen, w_prune", [(0.5, 1.0), (0.2, 0.7), (0.005, 0.9), (0.5, 0.0004)])
def test_skipped_receptive_fields_are_below_every_threshold(kernel, w_gen, w_prune) -> None:
    """An update skips the RFs with q > q_skip; their activation must be below every threshold
    an activation is compared with (0.001, w_gen/10, w_gen, w_prune), rounding included."""
    from redlearn.learners.lwpr.kernels import W_UPDATE_MIN, _weight
    from redlearn.learners.lwpr.layout import P_KERNEL, P_Q_SKIP

    m = LWPR(3, 1, norm_in=2 * np.pi, w_gen=w_gen, w_prune=w_prune, kernel=kernel)
    q_skip = float(m._par[P_Q_SKIP])
    t_min = min(W_UPDATE_MIN, 0.1 * w_gen, w_gen, w_prune)
    code = int(m._par[P_KERNEL])
    for q in (q_skip, np.nextafter(q_skip, np.inf), q_skip * (1 + 1e-12), q_skip + 1.0):
        assert _weight(q, code)[0] < t_min
    # and q_skip is tight: the activation just inside it is within 1e-6 of the threshold
    assert _weight(q_skip * (1 - 1e-6), code)[0] > t_min * (1 - 1e-5)


def test_skipping_far_receptive_fields_changes_nothing(stream) -> None:
    """The update kernel gives the same numbers, bit for bit, when no RF is skipped."""
    from redlearn.learners.lwpr.layout import P_Q_SKIP

    q, y = stream
    kw = dict(THESIS, w_prune=0.7)  # prunes, so that the prune decisions are exercised too
    a = LWPR(3, 2, **kw)
    b = LWPR(3, 2, **kw)
    b._par[P_Q_SKIP] = np.inf  # every RF is a candidate
    a.partial_fit(q[:-50], y[:-50])
    b.partial_fit(q[:-50], y[:-50])
    for x, t in zip(q[-50:], y[-50:], strict=True):  # the predictions updates return
        np.testing.assert_array_equal(a.update(x, t), b.update(x, t))
    assert a.n_pruned[0] > 0
    assert_same_state(state(a), b)
    np.testing.assert_array_equal(a._S, b._S)


def test_many_inputs_learn_in_a_thread_with_a_small_stack() -> None:
    """The scratch of an RF update is on the kernel's stack only for few inputs: a model with
    many inputs still learns in a thread with a 64 KiB stack (run in a subprocess, so that a
    stack overflow fails the test instead of killing the test run)."""
    import subprocess
    import sys
    import textwrap

    script = textwrap.dedent("""
        import threading
        import numpy as np
        from redlearn.learners.lwpr import LWPR
        rng = np.random.default_rng(0)
        X = rng.uniform(0.0, 1.0, (30, 60))
        Y = np.sin(X.sum(axis=1, keepdims=True))
        m = LWPR(60, 1, init_D=1.0).partial_fit(X[:10], Y[:10])
        before = m.n_rfs[0]
        done = []
        threading.stack_size(64 * 1024)
        t = threading.Thread(target=lambda: done.append(m.partial_fit(X[10:], Y[10:])))
        t.start()
        t.join()
        assert done and m.n_rfs[0] > before  # it learnt (and added RFs)
        print("ok")
    """)
    r = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                       timeout=600)
    assert r.returncode == 0 and r.stdout.strip().endswith("ok"), (r.returncode, r.stderr[-2000:])


def _predict_J_in_order(m: LWPR, x: np.ndarray) -> tuple[np.ndarray, np.ndarray, list[float]]:
    """Eq. 2.8 and 2.13 for one sample, written as scalar loops over every RF in index order
    (diagonal D, Gaussian kernel, cutoff 0): the sums the kernel must reproduce bit for bit,
    whichever of its two paths it takes. Also returns the share of contributing RFs per output."""
    import math

    from redlearn.learners.lwpr.kernels import Q_NEGLIGIBLE
    from redlearn.learners.lwpr.layout import C_N_RFS, P_NORM_IN

    o, n, S, par = m._layout, m.n_in, m._S, m._par
    xn = [float(x[i]) / par[P_NORM_IN + i] for i in range(n)]
    Y, J, shares = np.zeros(m.n_out), np.zeros((m.n_out, n)), []
    for d in range(m.n_out):
        nrf = int(m._cnt[d, C_N_RFS])
        qs = []
        for k in range(nrf):
            q = 0.0
            for i in range(n):
                u = xn[i] - S[d, o.s_c + i, k]
                q += u * (S[d, o.s_D + i * (n + 1), k] * u)
            qs.append(q)
        trust = [S[d, o.s_trust, k] != 0.0 for k in range(nrf)]
        q_lim = min(q for q, tr in zip(qs, trust, strict=True) if tr) + Q_NEGLIGIBLE
        sw = swy = 0.0
        sdw, sj = [0.0] * n, [0.0] * n
        nc = 0
        for k in range(nrf):
            if not trust[k] or qs[k] > q_lim:
                continue
            w = math.exp(-0.5 * qs[k])
            if not w > 0.0:
                continue
            nc += 1
            dwdq = -0.5 * w
            y = S[d, o.s_beta0, k]
            for i in range(n):
                y += S[d, o.s_slope + i, k] * (xn[i] - S[d, o.s_mean_x + i, k])
            sw += w
            swy += w * y
            for i in range(n):
                gw = 2.0 * dwdq * (S[d, o.s_D + i * (n + 1), k] * (xn[i] - S[d, o.s_c + i, k]))
                sdw[i] += gw
                sj[i] += y * gw + w * S[d, o.s_slope + i, k]
        no = par[P_NORM_IN + n + d]
        assert sw > 0.0, "no RF contributes: the kernel's zero prediction, not a sum"
        yv = swy / sw
        Y[d] = yv * no
        for i in range(n):
            J[d, i] = (sj[i] - yv * sdw[i]) / sw * no / par[P_NORM_IN + i]
        shares.append(nc / nrf)
    return Y, J, shares


def test_prediction_paths_equal_the_sums_in_order(stream) -> None:
    """Both paths of the prediction kernel -- gathering the few contributing RFs, or running
    over all RFs with zeros for the others -- give the sums over the contributing RFs in index
    order, bit for bit: the printed reading of Table 4.1 takes the second path, the raw reading
    (norm_in 1: ~10 % of the RFs contributing) the first."""
    from redlearn.learners.lwpr.kernels import SPARSE_SHARE

    q, y = stream
    dense = LWPR(3, 2, **THESIS).partial_fit(q, y)
    sparse = LWPR(3, 2, **dict(THESIS, norm_in=1.0)).partial_fit(q, y)
    X = np.random.default_rng(5).uniform(0.0, 2 * np.pi, (12, 3))
    taken = set()
    for m in (dense, sparse):
        for x in X:
            Y_ref, J_ref, shares = _predict_J_in_order(m, x)
            taken.update(s <= SPARSE_SHARE for s in shares)
            Y1, J1 = m.predict_J(x)  # the single-sample kernel
            Yb, Jb = m.predict_J(x[None])  # the batch kernel
            for a, b in ((Y1, Y_ref), (J1, J_ref), (Yb[0], Y_ref), (Jb[0], J_ref)):
                np.testing.assert_array_equal(a, b)
    assert taken == {True, False}  # both paths were exercised


@pytest.mark.parametrize("n", [1, 6, 7, 9])
def test_prediction_equals_the_sums_in_order_for_any_number_of_inputs(n) -> None:
    """The distances take the coordinates in blocks of up to four (one pass over the RFs per
    block): for input counts that leave blocks of every size (1-4), predictions and Jacobians
    are still the scalar sums in order, bit for bit, also at points well outside the data in
    one coordinate."""
    rng = np.random.default_rng(n)
    X = rng.uniform(-1.0, 1.0, (400, n))
    Y = np.stack([np.sin(X.sum(axis=1)), np.cos(X @ np.arange(1.0, n + 1.0))], axis=1)
    m = LWPR(n, 2, norm_in=1.5, init_D=2.0 + n, init_alpha=100.0, w_gen=0.3).partial_fit(X, Y)
    T = rng.uniform(-1.2, 1.2, (10, n))
    T[5:, -1] = 3.0  # outside the data in the last coordinate only
    for x in T:
        Y_ref, J_ref, _ = _predict_J_in_order(m, x)
        Y1, J1 = m.predict_J(x)
        np.testing.assert_array_equal(Y1, Y_ref)
        np.testing.assert_array_equal(J1, J_ref)


def test_trusted_minimum_equals_the_sequential_scan() -> None:
    """The four running minima of the prediction kernel give the number of the sequential
    scan "if trust[k] and q[k] < q_min": untrusted RFs and NaNs never win, every RF count
    (none, fewer than four, not a multiple of four) and the minimum in each lane."""
    from redlearn.learners.lwpr.kernels import _trusted_min

    def scan(q, trust, nrf):
        q_min = np.inf
        for k in range(nrf):
            if trust[k] != 0.0 and q[k] < q_min:
                q_min = q[k]
        return q_min

    rng = np.random.default_rng(0)
    cases = []
    for nrf in (0, 1, 3, 4, 5, 8, 13, 64):
        for lane in range(4):
            q = rng.uniform(0.0, 10.0, nrf)
            trust = (rng.uniform(size=nrf) < 0.7).astype(float)
            if nrf > lane:
                q[lane::4] -= 20.0  # the smallest values in one lane
            q[rng.uniform(size=nrf) < 0.2] = np.nan
            cases.append((q, trust, nrf))
    q = np.array([5.0, np.nan, 1.0, 2.0, 0.5, 3.0])
    cases.append((q, np.array([1.0, 1.0, 1.0, 1.0, 0.0, 1.0]), 6))  # 0.5 is untrusted
    cases.append((np.full(7, np.nan), np.ones(7), 7))
    cases.append((np.zeros(5), np.zeros(5), 5))
    seen_lanes = set()
    for q, trust, nrf in cases:
        want = scan(q, trust, nrf)
        got = _trusted_min(q, trust, nrf)
        assert got == want, (q, trust, got, want)
        ok = [k for k in range(nrf) if trust[k] != 0.0 and q[k] == want]
        seen_lanes.update(k % 4 for k in ok)
    assert seen_lanes == {0, 1, 2, 3}
    assert _trusted_min(cases[-3][0], cases[-3][1], 6) == 1.0


def test_prediction_jacobian_and_confidence_in_one_pass_equal_their_own_calls(stream) -> None:
    """``predict_J_conf`` (one pass, mode 3 of the kernel) gives the numbers of ``predict_J``
    and ``predict_conf`` bit for bit, on both paths of the kernel (printed and raw reading)
    and where no receptive field is active (confidence 1e20·norm_out, Jacobian 0)."""
    q, y = stream
    dense = LWPR(3, 2, **THESIS).partial_fit(q, y)
    sparse = LWPR(3, 2, **dict(THESIS, norm_in=1.0)).partial_fit(q, y)
    rng = np.random.default_rng(6)
    X = np.vstack([rng.uniform(0.0, 2 * np.pi, (200, 3)), [[40.0, -40.0, 40.0]]])
    for m in (dense, sparse):
        Y3, J3, C3 = m.predict_J_conf(X)
        Y1, J1 = m.predict_J(X)
        Y2, C2 = m.predict_conf(X)
        for a, b in ((Y3, Y1), (Y3, Y2), (J3, J1), (C3, C2)):
            np.testing.assert_array_equal(a, b)
        assert np.all(C3[-1] >= 1e19) and np.all(C3[:-1] < 1e19)
        assert np.all(J3[-1] == 0.0)
        y1, j1, c1 = m.predict_J_conf(X[0])
        np.testing.assert_array_equal(y1, Y3[0])
        np.testing.assert_array_equal(j1, J3[0])
        np.testing.assert_array_equal(c1, C3[0])


def test_set_init_D_applies_to_new_fields_only(tmp_path):
    """§6.1.1's refinement: init_D changed after a bootstrap; fields made before keep their
    metric, fields made after, away from the old ones (no trustworthy template within
    0.1·w_gen, SPEC step 2), start from the new one, and a saved model keeps the setting."""
    rng = np.random.default_rng(4)
    X = rng.uniform(0.0, 1.0, (400, 2))
    Y = np.sin(3.0 * X[:, :1]) + X[:, 1:]
    model = LWPR(2, 1, init_D=0.5, update_D=False, w_gen=0.5)
    model.partial_fit(X, Y)
    before = model.n_rfs[0]
    D_before = model.receptive_fields()["D"]
    model.set_init_D(50.0)
    model.partial_fit(rng.uniform(10.0, 11.0, (200, 2)), rng.normal(size=(200, 1)))
    rf = model.receptive_fields()
    assert model.n_rfs[0] > before
    np.testing.assert_array_equal(rf["D"][:before], D_before)
    np.testing.assert_allclose(rf["D"][before:], np.broadcast_to(50.0 * np.eye(2),
                                                                  rf["D"][before:].shape))
    path = tmp_path / "m.npz"
    model.save(path)
    assert LWPR.load(path).params["init_D"] == (50.0 * np.eye(2)).tolist()
    with pytest.raises(ValueError, match="diagonal"):
        model.set_init_D([[2.0, 0.5], [0.5, 2.0]])
    with pytest.raises(ValueError, match="positive definite"):
        model.set_init_D(-1.0)
