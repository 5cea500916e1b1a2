"""The data sets of ``data/<profile>/`` (:mod:`redlearn.experiments.ch4_data`,
:mod:`redlearn.experiments.ch5_data`): a learner fed
from the file learns exactly what it learnt from samples drawn in its own job, a reader takes a
prefix of a longer stream, and a bad file fails with an error naming it."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from redlearn.experiments import ch4_compare, ch4_data, ch4_lwpr
from redlearn.robots import AnalyticArm, thesis_arm


@pytest.fixture(scope="module")
def analytic() -> AnalyticArm:
    return AnalyticArm(thesis_arm())


def test_a_shorter_stream_is_the_prefix_of_a_longer_one(analytic) -> None:
    long = ch4_data.make_random_data(analytic, 3, 400, 60)
    short = ch4_data.make_random_data(analytic, 3, 150, 20)
    for frame in ch4_data.FRAMES:
        for a, b in zip(long.train(frame, 150), short.train(frame, 150), strict=True):
            np.testing.assert_array_equal(a, b)
        for a, b in zip(long.test(frame, 20), short.test(frame, 20), strict=True):
            np.testing.assert_array_equal(a, b)
    other = ch4_data.make_random_data(analytic, 4, 150, 20)
    assert not np.array_equal(other.q, short.q)
    with pytest.raises(ValueError, match="400 training samples"):
        short.train("ee", 400)


def test_learning_from_the_file_is_learning_from_the_seed(analytic, cfg, tmp_path) -> None:
    path = tmp_path / "seed0.npz"
    ch4_data.save_random_data(ch4_data.make_random_data(analytic, 0, 1500, 200), path)
    data = ch4_data.load_random_data(path)
    params = cfg["ch4"]["lwpr"]["params"]
    from_file = ch4_lwpr.bootstrap_curve(analytic, "ee", params, [500, 1000], 0, 150, data=data)
    in_job = ch4_lwpr.bootstrap_curve(analytic, "ee", params, [500, 1000], 0, 150)
    pd.testing.assert_frame_equal(from_file, in_job, check_exact=True)
    (n1, m1), = ch4_lwpr.bootstrap_models(analytic, "wrist", params, [1200], 0, data)
    m2 = ch4_lwpr.bootstrap_model(analytic, "wrist", params, 1200, 0)
    q = data.q_test
    np.testing.assert_array_equal(m1.predict(q), m2.predict(q))
    stage = ch4_lwpr.tuning_stage(analytic, "ee", params, "w_gen", [0.2, 0.5], 800, [0], 100,
                                  data={0: data})
    again = ch4_lwpr.tuning_stage(analytic, "ee", params, "w_gen", [0.2, 0.5], 800, [0], 100)
    pd.testing.assert_frame_equal(stage, again, check_exact=True)


def test_compare_streams_round_trip(tmp_path) -> None:
    rng = np.random.default_rng(0)
    streams = {name: {"q": rng.random((n, 3)), "qd": rng.random((n, 3)), "xi": rng.random((n, 2)),
                      "nu": rng.random((n, 2)), "J": rng.random((n, 2, 3))}
               for name, n in (("random", 30), ("reaching", 30), ("test_random", 7),
                               ("test_reaching", 7))}
    path = tmp_path / "compare.npz"
    ch4_data.save_compare_data(streams, 5, path)
    back = ch4_data.load_compare_data(path)
    assert back.keys() == streams.keys()
    for name, s in streams.items():
        assert back[name].keys() == s.keys()
        for k, v in s.items():
            np.testing.assert_array_equal(back[name][k], v)
    params = {"n_samples": 20, "n_test": 7, "checkpoints": [20]}
    with pytest.raises(ValueError, match="'random' must hold 20"):
        ch4_compare.run_comparison(None, params, {}, {}, 5, back)


def test_bad_data_files_fail_naming_the_file(analytic, tmp_path) -> None:
    good = tmp_path / "good.npz"
    ch4_data.save_random_data(ch4_data.make_random_data(analytic, 0, 10, 5), good)
    truncated = tmp_path / "truncated.npz"
    truncated.write_bytes(good.read_bytes()[:100])
    foreign = tmp_path / "foreign.npz"
    np.savez(foreign, q=np.zeros((3, 3)))
    compare = tmp_path / "compare.npz"
    ch4_data.save_compare_data({"random": {"q": np.zeros((2, 3))}}, 0, compare)
    for path, words in ((truncated, "not a"), (foreign, "no header"), (compare, "format")):
        with pytest.raises(ValueError) as err:
            ch4_data.load_random_data(path)
        assert str(path) in str(err.value) and words in str(err.value)


# --- chapter 5 -----------------------------------------------------------------------------

ICUB_LWPR = {"norm_in": [105.5, 160.8, 117.0, 111.5], "init_D": 150.0, "update_D": True,
             "init_alpha": 1e4, "w_gen": 0.2, "penalty": 1e-6}


def test_icub_learners_learn_the_same_from_the_file(tmp_path) -> None:
    """LWPR's and XCSF's iCub bootstraps read one file per seed; fed from it they learn what
    they learnt from samples drawn in their own jobs, bit for bit; the sweep reads a prefix."""
    from redlearn.experiments import ch5_data, ch5_init, ch5_xcsf
    from redlearn.robots.icub import ICubArm

    arm = ICubArm()
    path = tmp_path / "seed2.npz"
    ch5_data.save_icub_data(
        ch5_data.make_icub_data(arm, 2, {"fingertip": 900, "elbow": 700}, 150), path)
    data = ch5_data.load_icub_data(path)
    a, m1 = ch5_init.learn_model(arm, ICUB_LWPR, "elbow", "degrees", 600, [300, 600], 150, 2,
                                 data=data)
    b, m2 = ch5_init.learn_model(arm, ICUB_LWPR, "elbow", "degrees", 600, [300, 600], 150, 2)
    pd.testing.assert_frame_equal(a, b, check_exact=True)
    xp = {"max_pop": 100}
    c = ch5_xcsf.bootstrap(arm, xp, "fingertip", 500, [500], 150, 2, data)[0]
    d = ch5_xcsf.bootstrap(arm, xp, "fingertip", 500, [500], 150, 2)[0]
    pd.testing.assert_frame_equal(c, d, check_exact=True)
    s1 = ch5_init.init_D_sweep(arm, ICUB_LWPR, [50.0], ["degrees"], 400, 150, 2, data)
    s2 = ch5_init.init_D_sweep(arm, ICUB_LWPR, [50.0], ["degrees"], 400, 150, 2)
    pd.testing.assert_frame_equal(s1, s2, check_exact=True)
    with pytest.raises(ValueError, match="a test set of 100 asked"):
        data.test("elbow", 100)
    with pytest.raises(ValueError, match="1000 samples of elbow"):
        data.positions("elbow", 1000)
    with pytest.raises(ValueError, match="not a redlearn.data.ch5_init"):
        ch5_data.load_icub_data(_foreign(tmp_path))


def _foreign(tmp_path):
    path = tmp_path / "foreign.npz"
    ch4_data.save_compare_data({"random": {"q": np.zeros((2, 3))}}, 0, path)
    return path
