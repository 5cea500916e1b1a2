"""Chapter 4 with learnt models (LWPR §4.2-4.3, XCSF §4.4, their comparison), at test size."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from redlearn.control.models import StepSample
from redlearn.experiments.ch4 import cases as ch4
from redlearn.experiments.ch4 import compare as ch4_compare
from redlearn.experiments.ch4 import compare_figures as ch4_compare_fig
from redlearn.experiments.ch4 import lwpr as ch4_lwpr
from redlearn.experiments.ch4 import xcsf as ch4_xcsf
from redlearn.experiments.ch4 import xcsf_figures as ch4_xcsf_fig
from redlearn.learners.kinematic_models import LWPRTaskModel, XCSFTaskModel
from redlearn.robots import AnalyticArm, thesis_arm

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def analytic() -> AnalyticArm:
    return AnalyticArm(thesis_arm())


def test_bootstrap_curve_learns_the_jacobian(analytic, cfg):
    curve = ch4_lwpr.bootstrap_curve(analytic, "ee", cfg["ch4"]["lwpr"]["params"],
                                     [200, 3000], seed=0, n_test=300)
    first, last = curve.iloc[0], curve.iloc[-1]
    assert last.nmse_vel < 0.5 * first.nmse_vel  # Fig 4.2: the NMSE falls
    assert last.rfs_mean > first.rfs_mean  # and receptive fields are added
    assert last.coverage == 1.0
    m = ch4_lwpr.trial_metrics(curve, 3000)
    assert m["ch4.bootstrap.lwpr.nmse_vel_final"]["value"] == pytest.approx(last.nmse_vel)
    with pytest.raises(ValueError, match="coverage_at"):
        ch4_lwpr.trial_metrics(curve, 1234)


def test_tuning_stage_selects_the_lowest_nmse(analytic, cfg):
    stage, selected = ch4_lwpr.run_tuning_stage(
        analytic, "ee", dict(cfg["ch4"]["lwpr"]["params"]), "init_D", [5.0, 40.0], 800, [0],
        200)
    means = stage.groupby("value").nmse_vel.mean()
    assert selected["init_D"] == means.idxmin()
    assert set(stage.parameter) == {"init_D"}


def test_lwpr_task_model_wraps_q_and_learns_from_measurements(analytic, cfg):
    model = ch4_lwpr.bootstrap_model(analytic, "ee", cfg["ch4"]["lwpr"]["params"], 500, 0)
    tm = LWPRTaskModel(model, "ee")
    q = np.array([0.3, 0.4, 0.5])
    y1, J1 = tm.predict(q)
    y2, J2 = tm.predict(q + 2 * np.pi)  # q mod 2π (§3.1.3)
    np.testing.assert_allclose(y1, y2)
    np.testing.assert_allclose(J1, J2)
    before = model.n_data
    tm.observe(StepSample(0.0, q, np.zeros(3), np.zeros(3), None,
                          {"ee": analytic.position(q, "ee")}))
    assert model.n_data == before + 1
    tm.learns = False
    tm.observe(StepSample(0.0, q, np.zeros(3), np.zeros(3), None,
                          {"ee": analytic.position(q, "ee")}))
    assert model.n_data == before + 1


def test_lwpr_factory_gives_fresh_copies(analytic, cfg, tmp_path):
    model = ch4_lwpr.bootstrap_model(analytic, "ee", cfg["ch4"]["lwpr"]["params"], 300, 0)
    model.save(tmp_path / "ee.npz")
    model.save(tmp_path / "wrist.npz")
    factory = ch4_lwpr.lwpr_factory({"ee": tmp_path / "ee.npz", "wrist": tmp_path / "wrist.npz"})
    a, b = factory(), factory()
    assert a["ee"].learner is not b["ee"].learner
    q = np.array([0.1, 0.2, 0.3])
    np.testing.assert_array_equal(a["ee"].predict(q)[1], b["ee"].predict(q)[1])


def test_learnt_model_runs_the_under_case(setup, cfg, analytic, tmp_path):
    model = ch4_lwpr.bootstrap_model(analytic, "ee", cfg["ch4"]["lwpr"]["params"], 2000, 0)
    model.save(tmp_path / "ee.npz")
    model.save(tmp_path / "wrist.npz")
    factory = ch4_lwpr.lwpr_factory({"ee": tmp_path / "ee.npz", "wrist": tmp_path / "wrist.npz"})
    params = {**cfg["ch4"]["under"], "duration": 4.0, "windows": [[0.0, 2.0], [2.0, 4.0]]}
    r = ch4.run_case("under", setup, params, "lwpr", 0, tmp_path / "out", factory=factory,
                     reference=ch4.run_under(setup, params).timeseries)
    assert r.metrics["ch4.under.lwpr.n_reaches"]["value"] >= 2
    assert r.metrics["ch4.under.lwpr.reach_err_max"]["value"] <= 0.01
    assert (tmp_path / "out" / "fig4_3.png").is_file()


def test_xcsf_task_model_learns_velocities(analytic, cfg):
    learner = ch4_xcsf.make_xcsf(cfg["ch4"]["xcsf"]["params"], 0)
    tm = XCSFTaskModel(learner, "ee")
    assert tm.wants_task_velocity
    np.testing.assert_array_equal(tm.predict(np.zeros(3))[1], 0.0)  # empty: Ĵ = 0
    rng = np.random.default_rng(0)
    for _ in range(300):
        q, qd = rng.uniform(0, 2 * np.pi, 3), rng.uniform(-1, 1, 3)
        tm.observe(StepSample(0.0, q, qd, np.zeros(3), None, {"ee": np.zeros(2)},
                              {"ee": analytic.jacobian(q, "ee") @ qd}))
    assert learner.n_micro > 0
    assert np.all(np.isnan(tm.predict(np.zeros(3))[0]))  # XCSF predicts no position
    assert np.abs(tm.predict(np.ones(3))[1]).max() > 0


def test_random_reaching_from_scratch(setup):
    params = {"precision": 0.01, "goal_timeout": 10.0, "n_eval": 200, "iterations": 1500,
              "eval_every": 500, "kp": 5.0, "exploration_std": 0.05}
    xp = {"max_pop": 100, "eps0": 0.1, "offset": 0.0, "compaction_start": 1000}
    curve, goals, metrics, learner = ch4_xcsf.run_random_reaching(setup, params, xp, 0)
    assert list(curve.iteration) == [0, 500, 1000, 1500]
    assert curve.n_micro.iloc[-1] <= 100
    assert metrics["ch4.xcsf_reaching.xcsf.goals_attempted"]["value"] == len(goals) > 0
    # the same seed gives the same run
    again = ch4_xcsf.run_random_reaching(setup, params, xp, 0)[0]
    pd.testing.assert_frame_equal(curve, again)
    kp = {"kps": [2.0, 10.0], "duration": 2.0, "precision": 0.01, "goal_timeout": 1.0,
          "stall_window": 0.5, "stall_factor": 0.9, "timeout_time_constants": None}
    ts, att, km = ch4_xcsf.run_kp_versatility(setup, learner, kp, 0)
    assert set(ts.kp) == {2.0, 10.0}
    assert set(att.protocol) == {"fixed"}
    assert 0.0 <= km["ch4.xcsf_kp.xcsf.goal_success_rate"]["value"] <= 1.0
    # the gain-scaled protocol adds rows and metrics, the fixed protocol's stay the same
    ts2, att2, km2 = ch4_xcsf.run_kp_versatility(
        setup, learner, {**kp, "timeout_time_constants": 5.0}, 0)
    pd.testing.assert_frame_equal(ts, ts2)
    pd.testing.assert_frame_equal(att, att2[att2.protocol == "fixed"].reset_index(drop=True))
    assert all(km2[k] == v for k, v in km.items())
    scaled = att2[att2.protocol == "gain_scaled"]
    assert set(scaled.timeout) == {2.5, 1.0}  # max(1 s, 5/K_p)
    # K_p = 10 has the fixed timeout: the same attempts
    assert scaled[scaled.kp == 10.0].t_end.tolist() == att[att.kp == 10.0].t_end.tolist()
    assert "ch4.xcsf_kp.xcsf.goal_success_rate_gain_timeout" in km2
    # every attempt is classified; the one still pursued at the end is listed, not scored
    assert set(att2["class"]) <= {*ch4_xcsf_fig.ATTEMPT_CLASSES, "unfinished"}
    assert (att2.groupby(["protocol", "kp"]).finished.apply(lambda f: (~f).sum()) == 1).all()
    fin = att[att.finished]
    assert km["ch4.xcsf_kp.xcsf.goals_attempted"]["value"] == len(fin)
    assert (fin.reached == (fin["class"] == "reached")).all()
    # the diagnostics see each attempt's own errors (a miss never got under the precision)
    assert (fin.err_min[fin.reached] <= 0.01).all() and (fin.err_min[~fin.reached] > 0.01).all()
    assert (att.d0 >= att.err_min).all()
    # the exact controller from the same state follows the exponential approach of Eq. 3.6
    ok = att.exact_reached
    assert ok.any()
    np.testing.assert_allclose(att.exact_time[ok], att.t_exp[ok], atol=0.05)


def test_exponential_time_and_classes():
    t = ch4_xcsf.exponential_time(1.0, 0.01, 5.0)
    assert 1.0 * np.exp(-5.0 * t) == pytest.approx(0.01)
    assert ch4_xcsf.exponential_time(0.005, 0.01, 5.0) == 0.0
    c = ch4_xcsf.classify_attempt
    assert c(True, True, 0.5, 5.0, 1.0, 0.9) == "reached"
    assert c(False, False, 6.0, 5.0, 1.0, 0.9) == "timeout_short"
    assert c(False, False, 0.5, 5.0, 1.0, 0.9) == "singular"
    assert c(False, True, 0.5, 5.0, 0.5, 0.9) == "slow"
    assert c(False, True, 0.5, 5.0, 0.95, 0.9) == "stalled"


def test_loop_gain_eigenvalue_is_one_for_an_exact_model(analytic):
    rng = np.random.default_rng(1)
    J = np.array([analytic.jacobian(q, "ee") for q in rng.uniform(0, 2 * np.pi, (20, 3))])
    np.testing.assert_allclose(ch4_xcsf.loop_gain_min_eig(J, J), 1.0, atol=1e-9)
    np.testing.assert_allclose(ch4_xcsf.loop_gain_min_eig(J, -J), -1.0, atol=1e-9)
    assert np.all(ch4_xcsf.loop_gain_min_eig(J, 2.0 * J) == pytest.approx(0.5))


def test_match_counts_see_the_learnt_region(analytic, cfg):
    learner = ch4_xcsf.make_xcsf(cfg["ch4"]["xcsf"]["params"], 0)
    q = np.array([[1.0, 2.0, 3.0]])
    assert learner.match_counts(q).tolist() == [0]  # empty: nothing covered
    for _ in range(50):
        learner.update(q[0], np.ones(3), analytic.jacobian(q[0], "ee") @ np.ones(3))
    assert learner.match_counts(q)[0] >= 1  # the covered region contains its samples
    pop = learner.population()
    centre = pop[["center_0", "center_1", "center_2"]].to_numpy()[0] * 2 * np.pi
    assert learner.match_counts(centre)[0] >= 1


def test_path_novelty_on_the_torus():
    rng = np.random.default_rng(0)
    seen = rng.uniform(0, 2 * np.pi, (200, 3))
    assert ch4_xcsf_fig.path_novelty(seen, seen[:10]) == 0.0
    assert ch4_xcsf_fig.path_novelty(seen, seen[:10] + 2 * np.pi) == pytest.approx(0.0, abs=1e-9)
    far = ch4_xcsf_fig.path_novelty(seen[:1], seen[:1] + np.array([[0.3, 0.0, 0.0]]))
    assert far == pytest.approx(0.3)
    assert ch4_xcsf_fig.path_novelty(np.zeros((0, 3)), seen) == float("inf")


def test_posture_drift_sees_self_motion_only():
    t = np.arange(6) * 1.0
    a, b = np.array([0.1, 0.2, 0.3]), np.array([1.0, 1.0, 1.0])
    q = np.array([a, b, a, b, a + [0.0, 0.0, 2 * np.pi], b + [0.0, 0.3, -0.3]])
    drift = ch4_xcsf_fig.posture_drift(t, q, t)
    assert np.isnan(drift[:2]).all()
    np.testing.assert_allclose(drift[2:], [0.0, 0.0, 0.0, np.hypot(0.3, 0.3)], atol=1e-12)


def test_under_seed_table_flags_straight_runs():
    t = np.arange(0, 2.0, 0.01)
    x = np.where(t < 1.0, t, 2.0 - t)  # out and back along a line
    bow = np.where(t < 1.0, 0.0, 0.05 * np.sin(np.pi * (t - 1.0)))
    ts = pd.DataFrame({"t": t, "q1": t, "q2": 0 * t, "q3": 0 * t, "ee_x": x, "ee_y": bow})
    reaches = pd.DataFrame({"reach": [0, 1], "t_start": [0.0, 1.0], "t_end": [1.0, 1.99],
                            "duration": [1.0, 0.99], "max_deviation": [0.0, 0.05]})
    table = ch4_xcsf_fig.under_seed_table({3: (ts, reaches), 4: (ts, reaches.iloc[:1])}, 0.01)
    assert table.straight.tolist() == [False, True]
    assert table.n_reaches.tolist() == [2, 1]
    assert table.novelty_last.iloc[0] > 0  # the return reach visits new q1


def test_iid_run_learns_with_the_reaching_protocol(setup):
    params = {"n_eval": 200, "iterations": 1500, "eval_every": 500}
    xp = {"max_pop": 100, "eps0": 0.1, "offset": 0.0, "compaction_start": 1000}
    curve, metrics, learner = ch4_xcsf.run_iid(setup, params, {"qdot_max": 1.0}, xp, 0)
    assert list(curve.iteration) == [0, 500, 1000, 1500]
    assert learner.iteration == 1500
    assert curve.mae_x.iloc[-1] < curve.mae_x.iloc[0]  # it learns from the random samples
    pre = "ch4.xcsf_iid.xcsf"
    assert metrics[f"{pre}.mae_ratio_after_before_compaction"]["value"] == pytest.approx(
        curve.mae_x.iloc[-1] / curve.mae_x.iloc[2])
    assert not any("goal" in k for k in metrics)
    again = ch4_xcsf.run_iid(setup, params, {"qdot_max": 1.0}, xp, 0)[0]
    pd.testing.assert_frame_equal(curve, again)


def test_comparison_scores_every_learner_in_velocity_space(setup, cfg):
    params = {"n_samples": 600, "checkpoints": [300, 600], "n_test": 100, "kp": 5.0,
              "precision": 0.01, "goal_timeout": 10.0, "xcsf_sizes": [50]}
    curves, metrics = ch4_compare.run_comparison(
        setup, params, {"lwpr": cfg["ch4"]["lwpr"]["params"]}, cfg["ch4"]["xcsf"]["params"], 0)
    assert set(curves.learner) == {"lwpr_pos", "xcsf_vel_50", "xcsf_pos_50"}
    assert set(curves.data) == {"random", "reaching"}
    assert curves.groupby(["data", "learner"]).size().eq(2).all()
    table = ch4_compare_fig.summary_table(curves)
    lines = ch4_compare_fig.verdict_lines(table)
    for line in lines:  # each verdict names the learner with the lowest NMSE of its row set
        data = line.split("trained on the ")[1].split(" stream")[0]
        test = line.split("held-out ")[1].split(" data")[0]
        sub = table[table.data == data]
        best = sub.loc[sub[f"nmse_vel_{test}_mean"].idxmin(), "learner"]
        assert f"{best} wins" in line
    assert "ch4.compare.lwpr_vs_xcsf.random.lwpr_pos.nmse_vel_random" in metrics["lwpr_vs_xcsf"]


def test_tuning_table_flags_choices_on_grid_edges(analytic, cfg):
    thesis = dict(cfg["ch4"]["lwpr"]["params"])
    selected = {**thesis, "init_D": 40.0, "penalty": 1e-8}
    values = {"init_D": [10.0, 20.0, 40.0], "penalty": [1e-10, 1e-8, 1e-6]}
    table, metrics = ch4_lwpr.tuning_table(analytic, "ee", thesis, selected, ["init_D", "penalty"],
                                           values, 200, [0], 50, "lwpr_raw")
    t = table.set_index("parameter")
    # 1e-8 is inside its grid, even though np.isclose's default atol would match it to 1e-10
    assert bool(t.on_grid_edge["init_D"]) and not bool(t.on_grid_edge["penalty"])
    assert not bool(t.match["init_D"]) and not bool(t.match["penalty"])
    assert metrics["ch4.tuning.lwpr_raw.choices_on_grid_edge"]["value"] == 1.0
    assert metrics["ch4.tuning.lwpr_raw.selected.penalty"]["value"] == 1e-8
