"""The §4.3.2-4.3.3 ablation: its settings, metric names and the judging of each setting."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from redlearn.claims import parse_claims
from redlearn.experiments.ch4 import ablation as ch4_ablation

CLAIMS = parse_claims([
    {"id": "ch4.full.task1_err_after_1s.projection", "chapter": 4, "section": "4.3.2",
     "figure": "Fig 4.5", "statement": "s", "thesis_value": 0.01, "unit": "m",
     "metric": "ch4.full.{model}.projection.task1_err_after_1s",
     "criterion": {"op": "<=", "value": 0.01}, "models": ["lwpr"]},
    {"id": "ch4.over.task2_err_vs_optimum", "chapter": 4, "section": "4.3.3",
     "figure": "Fig 4.7", "statement": "s", "thesis_value": 0.0, "unit": "m",
     "metric": "ch4.over.{model}.task2_gap_to_optimum",
     "criterion": {"op": "abs<=", "value": 0.001}, "models": ["lwpr"]},
    {"id": "ch4.bootstrap.rfs", "chapter": 4, "section": "4.2.2", "figure": "Fig 4.2",
     "statement": "s", "thesis_value": 2000, "unit": "1",
     "metric": "ch4.bootstrap.{model}.rfs", "criterion": {"op": ">=", "value": 2000},
     "models": ["lwpr"]},
])


def test_settings_change_one_thing_at_a_time():
    abl = {"bootstraps": [2000, 50000], "variants": {"frozen": {"learn": False},
                                                     "own": {"feedback": "model"}}}
    s = ch4_ablation.settings(abl, 50000)
    assert list(s) == ["n2000", "n50000", "frozen", "own"]
    assert s["n2000"] == {"bootstrap": 2000, "feedback": "measured", "learn": True}
    assert s["frozen"] == {"bootstrap": 50000, "feedback": "measured", "learn": False}
    assert s["own"] == {"bootstrap": 50000, "feedback": "model", "learn": True}
    with pytest.raises(ValueError, match="reserved"):
        ch4_ablation.settings({"bootstraps": [], "variants": {"n10": {"learn": False}}}, 1)


def test_metrics_are_renamed_under_the_setting():
    m = {"ch4.full.lwpr_raw.projection.task1_err_after_1s": {"value": 0.1, "unit": "m"}}
    out = ch4_ablation.rename_metrics(m, "full", "lwpr_raw", "n5000")
    assert out == {"ch4.ablation.lwpr_raw.n5000.full.projection.task1_err_after_1s":
                   {"value": 0.1, "unit": "m"}}
    with pytest.raises(ValueError, match="does not start"):
        ch4_ablation.rename_metrics(m, "over", "lwpr_raw", "n5000")


def _runs(values: dict[str, list[float]]) -> pd.DataFrame:
    return pd.DataFrame([{"metric_id": k, "seed": i, "value": v}
                         for k, vs in values.items() for i, v in enumerate(vs)])


def test_table_judges_each_setting_with_the_claims_criteria():
    defs = {"n1000": {"bootstrap": 1000, "feedback": "measured", "learn": True},
            "n5000": {"bootstrap": 5000, "feedback": "measured", "learn": True},
            "n9000": {"bootstrap": 9000, "feedback": "measured", "learn": True},
            "frozen": {"bootstrap": 5000, "feedback": "measured", "learn": False}}
    key = "ch4.ablation.lwpr.{}.full.projection.task1_err_after_1s"
    runs = _runs({key.format("n1000"): [0.05, 0.02], key.format("n5000"): [0.005, 0.02],
                  key.format("n9000"): [0.004, 0.006], key.format("frozen"): [0.009, 0.008],
                  "ch4.ablation.lwpr.n9000.over.task2_gap_to_optimum": [-0.0005, 0.002]})
    table = ch4_ablation.ablation_table(runs, CLAIMS, ["lwpr"], defs, {"lwpr": "as_printed"})
    # only the §4.3.2-4.3.3 claims, only the settings that ran
    assert set(table.claim_id) == {"ch4.full.task1_err_after_1s.projection",
                                   "ch4.over.task2_err_vs_optimum"}
    v = table.set_index(["setting", "claim_id"]).verdict
    assert v["n1000", "ch4.full.task1_err_after_1s.projection"] == "not_reproduced"
    assert v["n5000", "ch4.full.task1_err_after_1s.projection"] == "partly"
    assert v["n9000", "ch4.full.task1_err_after_1s.projection"] == "reproduced"
    assert v["frozen", "ch4.full.task1_err_after_1s.projection"] == "reproduced"
    assert v["n9000", "ch4.over.task2_err_vs_optimum"] == "partly"  # |gap| <= 0.001
    row = table[(table.setting == "n1000")].iloc[0]
    assert row["mean"] == pytest.approx(0.035) and row["std"] == pytest.approx(np.std(
        [0.05, 0.02], ddof=1)) and row["n_runs"] == 2 and row["reading"] == "as_printed"
    needed = ch4_ablation.bootstrap_needed(table).set_index("claim_id").bootstrap_needed
    # the variant at 5000 does not count: the sweep needs 9000 from which all hold
    assert needed["ch4.full.task1_err_after_1s.projection"] == 9000
    assert np.isnan(needed["ch4.over.task2_err_vs_optimum"])
    text = ch4_ablation.markdown(table, ch4_ablation.bootstrap_needed(table))
    assert "| as_printed | n9000 | 9000 | measured | on |" in text
    assert "not within the sweep" in text
