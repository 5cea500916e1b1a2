"""Claims ledger: aggregation, criteria, verdicts, and the `redlearn check` gate."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from pipeline_fakes import ALL_PASS, make_project, run_metrics

from redlearn import cli
from redlearn.aggregate import (
    MetricsFormatError,
    aggregate,
    read_runs,
    read_summary,
    runs_table,
    write_aggregate,
)
from redlearn.check import check_claims, check_metrics, load_expected, run_check
from redlearn.claims import (
    LEDGER_COLUMNS,
    ClaimsError,
    Criterion,
    MissingMetricError,
    evaluate,
    load_claims,
    parse_claims,
    read_ledger,
    write_ledger,
)

ROOT = Path(__file__).resolve().parents[1]


def claim(**over) -> dict:
    base = {
        "id": "c1", "chapter": 4, "section": "4.3.1", "figure": "Fig 4.3",
        "statement": "errors smaller than 0.01m", "thesis_value": 0.01, "unit": "m",
        "metric": "ch4.under.{model}.err", "criterion": {"op": "<=", "value": 0.01},
        "criterion_text": "error at most 0.01 m", "models": ["analytic"],
        "must_hold": ["analytic"], "note": "",
    }
    base.update(over)
    return base


def runs(values: list[float], metric: str = "ch4.under.analytic.err") -> pd.DataFrame:
    return pd.DataFrame({
        "metric_id": metric, "chapter": 4, "case": "under", "model": "analytic",
        "seed": list(range(len(values))), "value": values, "unit": "m",
    })


def verdict(values: list[float], **over) -> str:
    ledger = evaluate(parse_claims([claim(**over)]), runs(values))
    return str(ledger.loc[0, "verdict"])


# --------------------------------------------------------------------------- criteria
@pytest.mark.parametrize(
    ("crit", "x", "holds"),
    [
        ({"op": "<=", "value": 1.0}, 1.0, True),
        ({"op": "<", "value": 1.0}, 1.0, False),
        ({"op": ">=", "value": 1.0}, 1.0, True),
        ({"op": ">", "value": 1.0}, 1.5, True),
        ({"op": "abs<=", "value": 0.001}, -0.0009, True),
        ({"op": "abs<=", "value": 0.001}, -0.0011, False),
        ({"op": "abs<=", "value": 0.001}, 0.0011, False),
        ({"op": "between", "low": 0.9, "high": 1.1}, 0.9, True),
        ({"op": "between", "low": 0.9, "high": 1.1}, 1.1, True),
        ({"op": "between", "low": 0.9, "high": 1.1}, 1.2, False),
        ({"op": "between", "low": 0.9, "high": 1.1}, 0.8, False),
        ({"op": "<=", "value": 1.0}, math.nan, False),
        ({"op": "abs<=", "value": 1.0}, math.nan, False),
    ],
)
def test_criterion(crit: dict, x: float, holds: bool) -> None:
    assert Criterion.parse(crit, "t").holds(x) is holds


@pytest.mark.parametrize(
    "crit",
    [{"op": "=="}, {"op": "<=", "value": "a"}, {"op": "between", "low": 2, "high": 1},
     {"op": "<=", "value": 1, "low": 0}, {"op": "between", "low": 1}],
)
def test_bad_criterion_rejected(crit: dict) -> None:
    with pytest.raises(ClaimsError):
        Criterion.parse(crit, "t")


# --------------------------------------------------------------------------- verdicts
def test_verdict_all_none_some() -> None:
    assert verdict([0.005, 0.0099, 0.01]) == "reproduced"
    assert verdict([0.02, 0.011]) == "not_reproduced"
    assert verdict([0.005, 0.02]) == "partly"
    assert verdict([0.005, math.nan]) == "partly"
    assert verdict([math.nan]) == "not_reproduced"


def test_verdict_without_thesis_value_keeps_measurement() -> None:
    ledger = evaluate(
        parse_claims([claim(thesis_value=None, criterion=None, must_hold=[])]), runs([3.0, 5.0])
    )
    row = ledger.iloc[0]
    assert row["verdict"] == "no_thesis_value"
    assert row["reproduced_mean"] == 4.0 and row["n_runs"] == 2
    assert math.isnan(row["thesis_value"])


def test_abs_and_between_verdicts() -> None:
    assert verdict([-0.0005, 0.0008], criterion={"op": "abs<=", "value": 0.001}) == "reproduced"
    assert verdict([-0.002, 0.0008], criterion={"op": "abs<=", "value": 0.001}) == "partly"
    between = {"op": "between", "low": 1.0, "high": 1.05}
    assert verdict([1.0, 1.04], criterion=between) == "reproduced"
    assert verdict([0.99, 1.06], criterion=between) == "not_reproduced"


def test_values_reported_as_measured() -> None:
    values = [0.0123456789012345, 0.0234567890123456, 0.00345678901234567]
    row = evaluate(parse_claims([claim()]), runs(values)).iloc[0]
    assert row["reproduced_mean"] == float(np.mean(values))
    assert row["reproduced_std"] == float(np.std(values, ddof=1))
    assert row["n_runs"] == 3 and row["verdict"] == "partly"


def test_missing_metric_raises_naming_it() -> None:
    claims = parse_claims([claim(models=["analytic", "lwpr"], must_hold=["analytic"])])
    with pytest.raises(MissingMetricError, match=r"ch4\.under\.lwpr\.err.*lwpr"):
        evaluate(claims, runs([0.001]))


def test_model_not_run_by_profile_is_a_row_not_a_drop() -> None:
    claims = parse_claims([claim(models=["analytic", "lwpr"], must_hold=["analytic"])])
    ledger = evaluate(claims, runs([0.001]), chapter_models={4: ["analytic"]})
    assert list(ledger["model"]) == ["analytic", "lwpr"]
    assert list(ledger["verdict"]) == ["reproduced", "not_run"]
    with pytest.raises(MissingMetricError):  # run by the profile but absent: still an error
        evaluate(claims, runs([0.001]), chapter_models={4: ["analytic", "lwpr"]})
    # measured but left out of the chapter's models (a variant the rules run): an error, not a
    # silent not_run row
    both = pd.concat([runs([0.001]), runs([0.002], "ch4.under.lwpr.err")], ignore_index=True)
    with pytest.raises(MissingMetricError, match="'lwpr' has runs.*not among chapter 4"):
        evaluate(claims, both, chapter_models={4: ["analytic"]})


def test_ledger_columns_and_files(tmp_path: Path) -> None:
    ledger = evaluate(parse_claims([claim(), claim(id="c2", statement="a | b")]), runs([0.001]))
    assert list(ledger.columns) == LEDGER_COLUMNS
    assert LEDGER_COLUMNS[:12] == ["claim_id", "model", "chapter", "section", "figure",
                                   "statement", "thesis_value", "criterion", "reproduced_mean",
                                   "reproduced_std", "n_runs", "verdict"]
    write_ledger(ledger, tmp_path / "claims.csv", tmp_path / "claims.md")
    back = read_ledger(tmp_path / "claims.csv")
    assert back["reproduced_mean"].tolist() == ledger["reproduced_mean"].tolist()
    md = (tmp_path / "claims.md").read_text()
    assert "| c1 | analytic |" in md and "a \\| b" in md


@pytest.mark.parametrize(
    "bad",
    [
        {"extra_key": 1},
        {"must_hold": ["lwpr"]},
        {"metric": "ch4.under.analytic.err"},
        {"thesis_value": 0.01, "criterion": None},
        {"thesis_value": None, "criterion": None, "must_hold": ["analytic"]},
        {"chapter": "four"},
    ],
)
def test_malformed_claims_rejected(bad: dict) -> None:
    with pytest.raises(ClaimsError):
        parse_claims([claim(**bad)])


def test_qualitative_thesis_value_is_judged_by_its_criterion() -> None:
    c = parse_claims([claim(thesis_value="drastically decreases",
                            criterion={"op": "<=", "value": 0.5})])[0]
    assert c.thesis_value == "drastically decreases"
    runs = pd.DataFrame({"metric_id": [c.metric_id("analytic")] * 2, "seed": [0, 1],
                         "value": [0.1, 0.9], "model": "analytic", "chapter": 4,
                         "case": "under", "unit": "m"})
    ledger = evaluate([c], runs, chapter_models={4: ["analytic"]})
    assert ledger.verdict.tolist() == ["partly"]
    with pytest.raises(ClaimsError):
        parse_claims([claim(thesis_value="  ")])


def test_duplicate_claim_ids_rejected() -> None:
    with pytest.raises(ClaimsError, match="twice"):
        parse_claims([claim(), claim()])


def test_shipped_claims_file() -> None:
    claims = {c.id: c for c in load_claims(ROOT / "workflow" / "config" / "claims.yaml")}
    expected = {
        "ch4.under.reach_precision": "ch4.under.{model}.reach_err_max",
        "ch4.under.straightness_final": "ch4.under.{model}.straightness_final",
        "ch4.full.task1_err_after_1s.projection": "ch4.full.{model}.projection.task1_err_after_1s",
        "ch4.full.task1_err_after_1s.extended": "ch4.full.{model}.extended.task1_err_after_1s",
        "ch4.full.methods_agree": "ch4.full.{model}.methods_err_diff",
        "ch4.over.task1_err_after_1s": "ch4.over.{model}.task1_err_after_1s",
        "ch4.over.task2_err_vs_optimum": "ch4.over.{model}.task2_gap_to_optimum",
    }
    lwpr_only = {
        "ch4.under.adapts_during_control": "ch4.under.{model}.deviation_improvement",
        "ch4.bootstrap.rfs_per_output_final": "ch4.bootstrap.{model}.rfs_per_output_final",
        "ch4.bootstrap.coverage_5000": "ch4.bootstrap.{model}.coverage_5000",
        "ch4.bootstrap.nmse_vel_final": "ch4.bootstrap.{model}.nmse_vel_final",
        "ch4.tuning.table_4_1": "ch4.tuning.{model}.table_4_1_nmse_ratio",
    }
    assert {k: c.metric for k, c in claims.items()
            if not k.startswith(("ch4.xcsf.", "ch4.compare.", "ch5.", "ch6.", "ch7."))} == {
        **expected, **lwpr_only}
    for k in expected:  # the analytic baseline must hold in CI; learnt models are reported
        assert claims[k].must_hold == ("analytic",) and claims[k].statement
        assert {"lwpr", "lwpr_raw"} <= set(claims[k].models)
    xcsf_only = {
        "ch4.xcsf.mae_after_compaction":
            "ch4.xcsf_reaching.{model}.mae_ratio_after_before_compaction",
        "ch4.xcsf.macro_drop_at_compaction":
            "ch4.xcsf_reaching.{model}.macro_ratio_after_before_compaction",
        "ch4.xcsf.no_bootstrap_needed": "ch4.xcsf_reaching.{model}.goal_success_rate",
        "ch4.xcsf.trajectories_straight_40s": "ch4.under.{model}.deviation_final",
        "ch4.xcsf.kp_versatility": "ch4.xcsf_kp.{model}.goal_success_rate",
    }
    for k in lwpr_only:
        assert claims[k].must_hold == ()
        under = k.startswith("ch4.under")  # SSGPR's §4.3.1 runs learn too (issue 26)
        assert claims[k].models == (("lwpr", "lwpr_raw", "ssgpr", "xcsf") if under
                                    else ("lwpr", "lwpr_raw"))
    for k, metric in xcsf_only.items():
        assert claims[k].metric == metric and claims[k].models == ("xcsf",)
    ch5 = {  # §5.2: LWPR only, reported (no exact-model baseline in this stage)
        "ch5.init.init_D": "ch5.init_sweep.{model}.log_ratio_to_thesis_degrees",
        "ch5.init.init_D_radians": "ch5.init_sweep.{model}.log_ratio_to_thesis_radians",
        "ch5.init.fingertip_precise": "ch5.init_fingertip.{model}.vel_nmse",
        "ch5.init.elbow_precise": "ch5.init_elbow.{model}.vel_nmse",
    }
    ch5_tasks = {  # §5.3, Fig 5.2
        "ch5.tasks.simulator.task1_sooner":
            "ch5.tasks_simulator.{model}.settle_time_ratio_1_over_2",
        "ch5.tasks.robot.task1_sooner": "ch5.tasks_robot.{model}.settle_time_ratio_1_over_2",
        "ch5.tasks.simulator.transient": "ch5.tasks_simulator.{model}.task1_transient",
        "ch5.tasks.robot_smaller_coupling": "ch5.tasks_compare.{model}.transient_robot_over_sim",
        "ch5.robot.velocity_discrepancy": "ch5.tasks_robot.{model}.qd_tracking_rel_rms",
        "ch5.numpad.simulator.sequence_done": "ch5.numpad_simulator.{model}.keys_pressed",
        "ch5.numpad.robot.sequence_done": "ch5.numpad_robot.{model}.keys_pressed",
        "ch5.numpad.simulator.straight": "ch5.numpad_simulator.{model}.segment_deviation_max",
        "ch5.numpad.robot.not_straight": "ch5.numpad_robot.{model}.segment_deviation_max",
        "ch5.circle.simulator.round": "ch5.circle_simulator.{model}.roundness",
        "ch5.circle.robot.noisy": "ch5.circle_robot.{model}.roundness",
        "ch5.circle.simulator.depth": "ch5.circle_simulator.{model}.depth_err_max",
        "ch5.circle.robot.depth_mm": "ch5.circle_robot.{model}.depth_err_max",
        "ch5.circle.robot.plane_cm": "ch5.circle_robot.{model}.plane_err_rms",
    }
    ch5_beyond = {"ch5.stiffness.stiffer_better":
                  "ch5.stiffness.{model}.roundness_stiffest_over_default",
                  "ch5.refine.no_gain": "ch5.refine.{model}.roundness_after_over_before"}
    # issue 29: vision, each claim on the bodies it names (<config>@<body>, <learner>@<body>)
    ch5_vision = {
        "ch5.vision.filter_beats_raw": "ch5.vision.circle.{model}.seen_over_raw",
        "ch5.vision.model_quality": "ch5.vision.learn.{model}.error_vision_over_encoders",
        "ch5.vision.model_quality_exact": "ch5.vision.learn.{model}.error_vision_over_encoders",
        "ch5.vision.velocities_from_vision_harder":
            "ch5.vision.learn.{model}.error_vision_over_encoders",
        "ch5.vision.control_circle":
            "ch5.vision.compare.{model}.circle_true_roundness_vision_over_encoders",
        "ch5.vision.control_circle_exact":
            "ch5.vision.compare.{model}.circle_true_roundness_vision_over_encoders",
        "ch5.vision.control_numpad":
            "ch5.vision.compare.{model}.numpad_keys_pressed_vision_minus_encoders",
        "ch5.vision.control_numpad_true":
            "ch5.vision.compare.{model}.numpad_true_keys_pressed_vision_minus_encoders",
    }
    assert {k: c.metric for k, c in claims.items() if k.startswith("ch5.")} == {
        **ch5, **ch5_tasks, **ch5_beyond, **ch5_vision}
    vision = yaml.safe_load((ROOT / "workflow" / "config" / "full.yaml").read_text("utf-8"))[
        "ch5"]["vision"]
    for k in ch5_vision:
        c = claims[k]
        body = "exact" if k.endswith("_exact") else "hand_off"
        assert c.must_hold == () and all(m.endswith(f"@{body}") for m in c.models)
        assert body in vision["run_bodies"]
        names = (vision["learn"]["learners"] if ".learn." in c.metric
                 else vision["loop"]["configs"])
        assert all(m.split("@")[0] in names for m in c.models), k
    for k in ch5_tasks:
        assert claims[k].must_hold == () and "lwpr" in claims[k].models
    for k in ch5:
        assert claims[k].must_hold == () and claims[k].models == (
            ("lwpr", "lwpr_fixed_D", "xcsf") if k.endswith("_precise") else ("lwpr",))
    ch6 = {
        "ch6.id_bootstrap.nmae_tau1": "ch6.id_bootstrap.{model}.nmae_tau1_final",
        # the same error normalised by the mean |τ1| instead (issue 26: the reading of 0.4)
        "ch6.id_bootstrap.nmae_tau1_mean_normalised": "ch6.id_bootstrap.{model}.mae_rel_tau1_final",
        "ch6.id_bootstrap.rfs_bound": "ch6.id_bootstrap.{model}.rfs_per_output_final",
        "ch6.id_bootstrap.rfs_reach_thesis": "ch6.id_bootstrap.{model}.rfs_per_output_final",
        "ch6.id_bootstrap.nmae_stable": "ch6.id_bootstrap.{model}.nmae_tau1_change_last_window",
        "ch6.id_bootstrap.rfs_stable": "ch6.id_bootstrap.{model}.rfs_growth_last_window",
        "ch6.refine.movements_needed": "ch6.tasks.{model}.refine_movements_needed",
    }
    ch6_xcsf = {
        "ch6.xcsf_id.micro_at_max": "ch6.xcsf_id.{model}.micro_share_final",
        "ch6.xcsf_id.macro_stable": "ch6.xcsf_id.{model}.macro_growth_last_window",
        "ch6.xcsf_p2p.straight": "ch6.xcsf_p2p.{model}.straightness_final",
    }
    ch6_perturb = {  # Fig 6.7-6.8: learnt by LWPR (the thesis) and XCSF (not in the thesis)
        "ch6.perturb.off_not_compensated": "ch6.perturb.{model}.off_dev_last",
        "ch6.perturb.on_straight": "ch6.perturb.{model}.on_dev_fifth",
        "ch6.after.deviation_at_first": "ch6.perturb.{model}.after_dev_first",
        "ch6.after.reach_time": "ch6.perturb.{model}.after_reach_time",
        "ch6.after.recovery_time": "ch6.perturb.{model}.after_recovery_time",
    }
    ch6_baselines = {  # the exact models: must hold
        "ch6.perturb.force_check": "ch6.perturb.{model}.force_check_max_diff",
        "ch6.perturb.analytic_straight": "ch6.perturb.{model}.free_dev_max",
    }
    assert {k: c.metric for k, c in claims.items() if k.startswith("ch6.")} == {
        **ch6, **ch6_xcsf, **ch6_perturb, **ch6_baselines,
        "ch6.tasks.ee_err_bound": "ch6.tasks.{model}.ee_err_max",
        "ch6.tasks.learnt_conditions_alike": "ch6.tasks.{model}.ee_err_mean_gap_vs_learnt_id",
        "ch6.perturb_compare.xcsf_slower": "ch6.perturb_compare.{model}.on_adapt_time_ratio",
        "ch6.joint.simultaneous_possible": "ch6.joint.{model}.simultaneous_ee_err_max",
        "ch6.sizes.lwpr_larger": "ch6.sizes.{model}.over_xcsf_classifiers"}
    # chapter 6's other readings and learners (issue 26): rows beside the printed setup's,
    # every one a reading of full.yaml's ch6.readings (or its learnt-kinematics condition)
    full = yaml.safe_load((ROOT / "workflow" / "config" / "full.yaml").read_text("utf-8"))
    readings = set(full["ch6"]["readings"])
    kin = {f"{r}_kin_{k}" for r in readings for k in ("lwpr", "lwpr_raw")}

    def printed_first(k: str, printed: tuple[str, ...]) -> None:
        models = claims[k].models
        assert models[: len(printed)] == printed, k
        assert set(models[len(printed):]) <= readings | kin, k
        assert set(models[len(printed):]) & readings, k  # the readings do have rows

    for k in ch6_perturb:
        assert claims[k].must_hold == ()
        printed_first(k, ("lwpr", "lwpr_task", "xcsf"))
    for k in ch6_baselines:
        assert claims[k].must_hold == ("analytic",) and claims[k].models == ("analytic",)
    alike = claims["ch6.tasks.learnt_conditions_alike"].models
    assert alike[:2] == ("kin_lwpr", "kin_lwpr_raw") and set(alike[2:]) <= kin
    for k in ch6:  # learnt inverse dynamics: reported, never required
        assert claims[k].chapter == 6 and claims[k].must_hold == ()
        printed_first(k, ("lwpr",))
    for k in ch6_xcsf:
        assert claims[k].must_hold == () and claims[k].models[0] == "xcsf"
        assert set(claims[k].models[1:]) <= readings
    bound = claims["ch6.tasks.ee_err_bound"]  # the exact RNEA is the baseline that must hold
    # and, since issue 26, the learnt inverse dynamics that control the arm on every seed of
    # the full profile: SSGPR's and the semiparametric model's (the CI gate fails if either
    # loses it); §6.3 is not among them: with 5,000-sample LWPR kinematics it fails in full
    assert bound.must_hold == ("analytic", "ssgpr", "semiparametric")
    assert claims["ch6.joint.simultaneous_possible"].must_hold == ()
    printed_first("ch6.tasks.ee_err_bound", ("analytic", "lwpr", "kin_lwpr", "kin_lwpr_raw"))
    # chapter 7 (issue 28): every (learner, exploration) of full.yaml's ch7.runs has its rows;
    # only the exact models' reach must hold, the learnt ones are reported
    runs = {f"{r['learner']}-{r['exploration']}" for r in full["ch7"]["runs"]}
    ch7 = {k: c for k, c in claims.items() if k.startswith("ch7.")}
    assert {k: c.metric for k, c in ch7.items()} == {
        "ch7.scaling.beyond_10_dof": "ch7.scaling.{model}.median_error_m",
        "ch7.scaling.reached_fraction": "ch7.scaling.{model}.reached_fraction",
        "ch7.scaling.sub_models": "ch7.scaling.{model}.jacobian_error_over_baseline",
        "ch7.scaling.active_exploration": "ch7.scaling.{model}.reached_fraction_minus_baseline",
        "ch7.scaling.reach_test_exact": "ch7.scaling.{model}.median_error_m",
        # issue 28 §2: the same reach on PyBullet, the simulator at 17 joints, the robot at 10
        "ch7.backends.beyond_10_dof_simulator": "ch7.simulator.reach_dof17.{model}.median_error_m",
        "ch7.backends.beyond_10_dof_robot": "ch7.robot.reach_dof10.{model}.median_error_m",
        "ch7.backends.reach_exact_simulator": "ch7.simulator.reach_dof17.{model}.median_error_m",
        "ch7.backends.reach_exact_robot": "ch7.robot.reach_dof10.{model}.median_error_m"}
    assert set(ch7["ch7.scaling.beyond_10_dof"].models) == runs
    assert set(ch7["ch7.scaling.reached_fraction"].models) == runs | {"analytic"}
    assert ch7["ch7.scaling.beyond_10_dof"].criterion == Criterion(">", 0.01)  # the 1 cm
    # the backends' rows: the learners full.yaml runs on them, on the bodies it runs them on
    backend_runs = {f"{r['learner']}-{r['exploration']}" for r in full["ch7"]["backends"]["runs"]}
    reach = full["ch7"]["backends"]["experiments"]["reach"]
    assert 17 in reach["simulator"] and 10 in reach["robot"]
    for k in ("ch7.backends.beyond_10_dof_simulator", "ch7.backends.beyond_10_dof_robot"):
        assert set(ch7[k].models) == backend_runs and ch7[k].criterion == Criterion(">", 0.01)
    exact = {"ch7.scaling.reach_test_exact", "ch7.backends.reach_exact_simulator",
             "ch7.backends.reach_exact_robot"}
    for k, c in ch7.items():
        assert c.chapter == 7 and set(c.models) <= runs | {"analytic"}
        assert c.must_hold == (("analytic",) if k in exact else ())
    assert claims["ch4.over.task2_err_vs_optimum"].criterion == Criterion("abs<=", 0.001)
    assert claims["ch4.under.straightness_final"].criterion == Criterion("<=", 1.05)


# --------------------------------------------------------------------------- aggregation
def _write_runs(tmp_path: Path, docs: list[dict]) -> list[Path]:
    paths = []
    for i, doc in enumerate(docs):
        p = tmp_path / f"run{i}.json"
        p.write_text(json.dumps(doc))
        paths.append(p)
    return paths


def test_aggregate_mean_std_n(tmp_path: Path) -> None:
    vals = [0.004, 0.006, 0.011]
    docs = [run_metrics("under", "analytic", s, {"reach_err_max": v, "straightness_final": 1.0})
            for s, v in enumerate(vals)]
    summary = write_aggregate(_write_runs(tmp_path, docs), tmp_path / "m.json", tmp_path / "r.csv")
    e = summary["ch4.under.analytic.reach_err_max"]
    assert e == {"mean": float(np.mean(vals)), "std": float(np.std(vals, ddof=1)), "n": 3,
                 "unit": "m"}
    assert summary["ch4.under.analytic.straightness_final"]["std"] == 0.0
    assert read_summary(tmp_path / "m.json") == summary
    table = read_runs(tmp_path / "r.csv")
    assert list(table.columns) == ["metric_id", "chapter", "case", "model", "seed", "value",
                                   "unit"]
    assert table["value"].tolist()[:3] == vals
    assert set(table["unit"]) == {"m", "1"}  # "1" stays a unit string


def test_single_run_std_zero_and_nan_kept(tmp_path: Path) -> None:
    doc = run_metrics("under", "analytic", 0, {"reach_err_max": None, "straightness_final": 1.2})
    summary = write_aggregate(_write_runs(tmp_path, [doc]), tmp_path / "m.json", tmp_path / "r.csv")
    assert math.isnan(summary["ch4.under.analytic.reach_err_max"]["mean"])
    assert summary["ch4.under.analytic.straightness_final"] == {"mean": 1.2, "std": 0.0, "n": 1,
                                                               "unit": "1"}
    assert math.isnan(read_summary(tmp_path / "m.json")["ch4.under.analytic.reach_err_max"]["mean"])
    assert math.isnan(read_runs(tmp_path / "r.csv")["value"].iloc[0])


def test_bad_run_files_rejected(tmp_path: Path) -> None:
    good = run_metrics("under", "analytic", 0, {"reach_err_max": 0.1, "straightness_final": 1.0})
    with pytest.raises(MetricsFormatError, match="more than once"):
        runs_table(_write_runs(tmp_path, [good, good]))
    wrong_prefix = json.loads(json.dumps(good))
    wrong_prefix["model"] = "lwpr"
    with pytest.raises(MetricsFormatError, match="must start with 'ch4.under.lwpr.'"):
        runs_table(_write_runs(tmp_path, [wrong_prefix]))
    other = json.loads(json.dumps(good))
    other["seed"] = 1
    other["metrics"]["ch4.under.analytic.reach_err_max"]["unit"] = "mm"
    with pytest.raises(MetricsFormatError, match="several units"):
        aggregate(runs_table(_write_runs(tmp_path, [good, other])))
    no_unit = json.loads(json.dumps(good))
    del no_unit["metrics"]["ch4.under.analytic.reach_err_max"]["unit"]
    with pytest.raises(MetricsFormatError):
        runs_table(_write_runs(tmp_path, [no_unit]))


# --------------------------------------------------------------------------- check
def test_check_passes_on_good_run(tmp_path: Path, capsys) -> None:
    expected = {"ch4.under.analytic.reach_err_max": {"value": 0.00801, "atol": 1e-4,
                                                     "source": "test"}}
    root = make_project(tmp_path, ALL_PASS, expected)
    assert cli.main(["check", "--profile", "quick", "--root", str(root)]) == 0
    out = capsys.readouterr().out
    # 15 must-hold rows (7 of ch4; 5 of ch6: 3 analytic, Fig 6.4's for SSGPR and the
    # semiparametric ID; 3 of ch7, the exact models' reach on the kinematic loop, the
    # simulator and the robot), 1 metric
    assert "16 passed, 0 failed" in out


def test_check_catches_metric_out_of_tolerance(tmp_path: Path) -> None:
    expected = {
        "ch4.under.analytic.reach_err_max": {"value": 0.0081, "rtol": 0.01},  # tol 8.1e-5
        "ch4.over.analytic.task1_err_after_1s": {"value": 0.004, "atol": 0.0},
        "ch4.over.analytic.nonexistent": {"value": 1.0, "atol": 1.0},
    }
    root = make_project(tmp_path, ALL_PASS, expected)
    rows = check_metrics(load_expected(root / "workflow/config/expected/quick.yaml"),
                         root / "results/quick/metrics.json")
    by_name = {r.name: r for r in rows}
    assert not by_name["ch4.under.analytic.reach_err_max"].ok  # |0.008 - 0.0081| > 8.1e-5
    assert by_name["ch4.over.analytic.task1_err_after_1s"].ok  # exact, atol 0
    assert not by_name["ch4.over.analytic.nonexistent"].ok
    assert by_name["ch4.over.analytic.nonexistent"].got == "absent"


def test_check_catches_must_hold_not_reproduced(tmp_path: Path, capsys) -> None:
    values = dict(ALL_PASS, methods_err_diff=0.004)  # > 0.001: not reproduced
    root = make_project(tmp_path, values, {})
    rows = check_claims(load_claims(root / "workflow/config/claims.yaml"),
                        root / "results/quick/claims.csv")
    failed = [r.name for r in rows if not r.ok]
    assert failed == ["ch4.full.methods_agree [analytic]"]
    assert cli.main(["check", "--profile", "quick", "--root", str(root)]) == 1
    err = capsys.readouterr().err
    assert "FAIL claim ch4.full.methods_agree [analytic]" in err


def test_check_fails_when_must_hold_row_absent(tmp_path: Path) -> None:
    root = make_project(tmp_path, ALL_PASS, {})
    csv = root / "results/quick/claims.csv"
    ledger = read_ledger(csv)
    ledger[ledger["claim_id"] != "ch4.under.reach_precision"].to_csv(csv, index=False)
    rows = run_check(root / "results/quick", root / "workflow/config/expected/quick.yaml",
                     root / "workflow/config/claims.yaml")
    bad = [r for r in rows if not r.ok]
    assert [r.name for r in bad] == ["ch4.under.reach_precision [analytic]"]
    assert bad[0].got == "absent"


def test_check_without_results_is_an_error(tmp_path: Path) -> None:
    root = make_project(tmp_path, ALL_PASS, {})
    (root / "results/quick/claims.csv").unlink()
    assert cli.main(["check", "--profile", "quick", "--root", str(root)]) == 2


def test_claims_command_prints_ledger(tmp_path: Path, capsys) -> None:
    root = make_project(tmp_path, ALL_PASS, {})
    assert cli.main(["claims", "--profile", "quick", "--root", str(root)]) == 0
    out = capsys.readouterr().out
    # the 15 must-hold rows the fake runs (7 of chapter 4; 3 analytic of chapter 6, and the
    # Fig 6.4 rows of the two learnt IDs; chapter 7's exact reach, kinematic and on PyBullet's
    # simulator and robot)
    assert "ch4.over.task2_err_vs_optimum" in out and "reproduced: 15" in out
