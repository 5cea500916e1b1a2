"""The data sets of ``data/<profile>/`` (:mod:`redlearn.experiments.ch4.data`,
:mod:`redlearn.experiments.ch5.data`): a learner fed
from the file learns exactly what it learnt from samples drawn in its own job, a reader takes a
prefix of a longer stream, and a bad file fails with an error naming it."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from redlearn.experiments.ch4 import compare as ch4_compare
from redlearn.experiments.ch4 import data as ch4_data
from redlearn.experiments.ch4 import lwpr as ch4_lwpr
from redlearn.experiments.common.setup import Setup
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


def test_xcsf_runs_learn_the_same_from_the_files(analytic, tmp_path) -> None:
    """Fig 4.8's reaching run and the i.i.d. run fed from the seed's files (the evaluation set,
    the i.i.d. samples) give their in-job curves bit for bit; a file of another stream, size
    or seed fails naming it."""
    from redlearn.experiments.ch4 import xcsf as ch4_xcsf
    from redlearn.experiments.ch4 import xcsf_data as ch4_xcsf_data

    setup = Setup.from_params(CH6_SETUP, {"dt": 0.01}, {"sv_tol": 1e-6, "damping": 0.0})
    params = {"precision": 0.01, "goal_timeout": 10.0, "n_eval": 150, "iterations": 700,
              "eval_every": 300, "kp": 5.0, "exploration_std": 0.05}
    xp = {"max_pop": 60, "eps0": 0.1, "offset": 0.0, "compaction_start": 500}
    specs = {"eval": {"n_eval": 150},
             "iid": {"iterations": 700, "eval_every": 300, "qdot_max": 1.0}}
    data = {}
    for stream, spec in specs.items():
        path = tmp_path / f"{stream}.npz"
        ch4_xcsf_data.save_xcsf_data(
            ch4_xcsf_data.make_xcsf_data(stream, setup.arm(), spec, 1), path)
        data[stream] = ch4_xcsf_data.load_xcsf_data(path, stream, seed=1, spec=spec,
                                                    robot=CH6_SETUP)
    a = ch4_xcsf.run_iid(setup, params, {"qdot_max": 1.0}, xp, 1, data=data)[0]
    b = ch4_xcsf.run_iid(setup, params, {"qdot_max": 1.0}, xp, 1)[0]
    pd.testing.assert_frame_equal(a, b, check_exact=True)
    short = {**params, "iterations": 300}
    c = ch4_xcsf.run_random_reaching(setup, short, xp, 1, data=data["eval"])[0]
    d = ch4_xcsf.run_random_reaching(setup, short, xp, 1)[0]
    pd.testing.assert_frame_equal(c, d, check_exact=True)
    with pytest.raises(ValueError, match="i.i.d. stream of 300 samples asked"):
        ch4_xcsf.run_iid(setup, short, {"qdot_max": 1.0}, xp, 1, data=data)
    with pytest.raises(ValueError, match="evaluation set of 100 asked"):
        ch4_xcsf.run_random_reaching(setup, {**short, "n_eval": 100}, xp, 1, data=data["eval"])
    with pytest.raises(ValueError, match=f"{tmp_path / 'iid.npz'}: drawn for stream 'iid'"):
        ch4_xcsf_data.load_xcsf_data(tmp_path / "iid.npz", "eval")
    with pytest.raises(ValueError, match="drawn for seed 1"):
        ch4_xcsf_data.load_xcsf_data(tmp_path / "eval.npz", "eval", seed=2)
    with pytest.raises(ValueError, match="unknown chapter 4 XCSF stream"):
        ch4_xcsf_data.make_xcsf_data("test", setup.arm(), {}, 0)


# --- chapter 5 -----------------------------------------------------------------------------

ICUB_LWPR = {"norm_in": [105.5, 160.8, 117.0, 111.5], "init_D": 150.0, "update_D": True,
             "init_alpha": 1e4, "w_gen": 0.2, "penalty": 1e-6}


def test_icub_learners_learn_the_same_from_the_file(tmp_path) -> None:
    """LWPR's and XCSF's iCub bootstraps read one file per seed; fed from it they learn what
    they learnt from samples drawn in their own jobs, bit for bit; the sweep reads a prefix."""
    from redlearn.experiments.ch5 import data as ch5_data
    from redlearn.experiments.ch5 import init as ch5_init
    from redlearn.experiments.ch5 import xcsf as ch5_xcsf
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


# --- chapter 6 -----------------------------------------------------------------------------

CH6_SETUP = {"lengths": [0.5, 0.4, 0.2], "masses": [1.0, 0.8, 0.2], "gravity": 9.81}
CH6_RANGES = {"qd_max": 10.0, "qdd_max": 200.0}


def _ch6_file(tmp_path, stream, spec, seed):
    from redlearn.experiments.ch6 import data as ch6_data

    setup = Setup.from_params(CH6_SETUP, {"dt": 0.01}, {"sv_tol": 1e-6, "damping": 0.0})
    path = tmp_path / f"{stream}_seed{seed}.npz"
    ch6_data.save_states(ch6_data.make_states(stream, setup.arm(), spec, seed), path)
    return setup, ch6_data.load_states(path, stream, seed=seed, spec=spec, robot=CH6_SETUP)


def test_ch6_learners_learn_the_same_from_the_file(tmp_path) -> None:
    """Every chapter 6 bootstrap fed from its stream's file learns, bit for bit, what it
    learnt from the states drawn in its own job (Fig 6.1, Fig 6.2-6.4, §6.3, Fig 6.7-6.8,
    the last for LWPR and XCSF from the same file)."""
    from test_ch6 import BOOT, PERTURB, TABLE_6_1

    from redlearn.experiments.ch6 import inverse_dynamics as ch6_id
    from redlearn.experiments.ch6 import joint as ch6_joint
    from redlearn.experiments.ch6 import perturb as ch6_perturb
    from redlearn.experiments.ch6 import states as ch6_states

    setup, data = _ch6_file(tmp_path, "id", {**CH6_RANGES, "n_samples": 600, "n_test": 80}, 3)
    an3 = AnalyticArm(setup.arm())
    a = ch6_id.bootstrap_curve(an3, TABLE_6_1, 600, 300, 80, 10.0, 200.0, 3, data=data)
    b = ch6_id.bootstrap_curve(an3, TABLE_6_1, 600, 300, 80, 10.0, 200.0, 3)
    pd.testing.assert_frame_equal(a, b, check_exact=True)
    with pytest.raises(ValueError, match="600 states of a 3-joint arm asked from set 'test'"):
        data.states("test", 600, 3)

    _, data = _ch6_file(tmp_path, "tasks", {**CH6_RANGES, "n_samples": 400}, 1)
    for x, y in zip(data.states("train", 400, 3),
                    ch6_states.tasks_bootstrap(an3, 400, 10.0, 200.0, 1), strict=True):
        np.testing.assert_array_equal(x, y)

    spec = {**CH6_RANGES, "kin_samples": 300, "id_samples": 400}
    _, data = _ch6_file(tmp_path, "joint", spec, 2)
    params = {"kin_samples": 300, "id_samples": 400}
    kin_params = {"norm_in": 2 * np.pi, "init_D": 20.0, "update_D": True, "init_alpha": 1e4,
                  "w_gen": 0.5, "penalty": 1e-6, "meta": False}
    probe = np.random.default_rng(0).uniform(0, 6, (20, 9))
    (k1, d1), (k2, d2) = (ch6_joint.bootstrap_models(an3, params, kin_params, TABLE_6_1,
                                                     CH6_RANGES, 2, data=d)
                          for d in (data, None))
    np.testing.assert_array_equal(d1.predict(probe), d2.predict(probe))
    for f in ("ee", "wrist"):
        np.testing.assert_array_equal(k1[f].predict(probe[:, :3]), k2[f].predict(probe[:, :3]))

    an2 = AnalyticArm(ch6_perturb.two_link_arm(setup))
    pert = {**PERTURB, "bootstrap_samples": 500}
    x = np.array([0.0, 1.57, 0.1, -0.1, 1.0, -1.0])
    for stream, learners in (("perturb", ("lwpr", "xcsf")), ("perturb_task", ("lwpr_task",))):
        _, data = _ch6_file(tmp_path, stream, {"perturbation": pert, "bootstrap": BOOT}, 0)
        for learner in learners:
            xp = {"max_pop": 100}
            m1 = ch6_perturb.make_model(learner, an2, pert, BOOT, xp, 0, data)
            m2 = ch6_perturb.make_model(learner, an2, pert, BOOT, xp, 0)
            np.testing.assert_array_equal(m1.torques(x[:2], x[2:4], x[4:]),
                                          m2.torques(x[:2], x[2:4], x[4:]))
        with pytest.raises(ValueError, match="learns the 'perturb"):
            ch6_perturb.make_model("lwpr" if stream == "perturb_task" else "lwpr_task", an2,
                                   pert, BOOT, {}, 0, data)


def test_bad_ch6_files_fail_naming_the_file(tmp_path) -> None:
    """A file drawn for another stream, seed, spec or robot than the job's, asked for
    another size, foreign or with a malformed header fails with an error naming it."""
    from redlearn import tagged_npz
    from redlearn.experiments.ch6 import data as ch6_data

    spec = {**CH6_RANGES, "n_samples": 50}
    _, data = _ch6_file(tmp_path, "tasks", spec, 0)
    path = data.source
    with pytest.raises(ValueError, match=f"{path}: drawn for stream 'tasks'"):
        ch6_data.load_states(path, "id")
    for kwargs, word in (({"seed": 1}, "seed"), ({"spec": {**spec, "qd_max": 5.0}}, "spec"),
                         ({"robot": {**CH6_SETUP, "gravity": 1.62}}, "robot")):
        with pytest.raises(ValueError, match=f"{path}: drawn for {word}"):
            ch6_data.load_states(path, "tasks", **kwargs)
    bad = tmp_path / "bad_header.npz"
    tagged_npz.write(bad, ch6_data.FORMAT, ch6_data.FORMAT_VERSION, {"seed": 0}, {})
    with pytest.raises(ValueError, match=f"{bad}: malformed"):
        ch6_data.load_states(bad)
    with pytest.raises(ValueError, match="lacks"):
        data.arrays("train", ("X", "Z"))
    with pytest.raises(ValueError, match=f"{data.source}.*60 states"):
        data.states("train", 60, 3)
    with pytest.raises(ValueError, match="not a redlearn.data.ch6_states"):
        ch6_data.load_states(_foreign(tmp_path))
    with pytest.raises(ValueError, match="unknown chapter 6 stream"):
        ch6_data.make_states("gp", None, {}, 0)
