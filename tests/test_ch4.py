"""Chapter 4's task-combination cases with analytic models (§4.3), and their geometry."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from redlearn.experiments.ch4 import cases as ch4
from redlearn.experiments.ch4.geometry import posture_at_distance, wrist_optimum
from redlearn.metrics import max_deviation, nmse, segment_reaches, straightness
from redlearn.robots import AnalyticArm, thesis_arm

ROOT = Path(__file__).resolve().parents[1]


def test_wrist_optimum_thesis_case():
    d, w = wrist_optimum(np.array([0.2, 0.5]), np.array([0.45, 0.25]), (0.5, 0.4, 0.2))
    assert d == pytest.approx(np.hypot(0.25, 0.25) - 0.2, abs=1e-9)
    assert np.linalg.norm(w - [0.2, 0.5]) == pytest.approx(0.2)


def test_wrist_optimum_with_the_annulus_active():
    """When the closest circle point is out of the first two links' reach, the optimum lies on
    the annulus boundary; check against brute force over configurations."""
    lengths = (0.5, 0.4, 0.2)
    g1, g2 = np.array([0.0, 0.25]), np.array([0.0, -0.3])  # pulls the wrist to the origin
    d, w = wrist_optimum(g1, g2, lengths)
    assert np.linalg.norm(w) == pytest.approx(0.1, abs=1e-6)  # |l1 - l2|: inner boundary
    # brute force over a grid of the first two joints: wrists whose distance to g1 is l3
    l1, l2, l3 = lengths
    a1, a2 = np.meshgrid(np.linspace(-np.pi, np.pi, 2001), np.linspace(-np.pi, np.pi, 2001))
    wx = -(l1 * np.sin(a1) + l2 * np.sin(a1 + a2))
    wy = l1 * np.cos(a1) + l2 * np.cos(a1 + a2)
    keep = np.abs(np.hypot(wx - g1[0], wy - g1[1]) - l3) < 2e-3
    assert keep.sum() > 10
    brute = np.hypot(wx[keep] - g2[0], wy[keep] - g2[1]).min()
    assert brute >= d - 2e-3  # nothing feasible beats the optimum (up to the band width)
    assert brute - d < 5e-3


def test_posture_at_distance():
    an = AnalyticArm(thesis_arm())
    g = np.array([0.2, 0.5])
    q = posture_at_distance(lambda q: an.position(q, "ee"), g, 0.65, np.array([0.0, 0.6, 0.6]))
    assert np.linalg.norm(an.position(q, "ee") - g) == pytest.approx(0.65, abs=1e-12)
    np.testing.assert_allclose(q[1:], [0.6, 0.6])


def test_trajectory_metrics():
    line = np.linspace([0, 0], [1, 1], 11)
    assert straightness(line) == pytest.approx(1.0)
    detour = np.array([[0, 0], [1, 0], [1, 1]])
    assert straightness(detour) == pytest.approx(2 / np.sqrt(2))
    t = np.arange(6) * 0.1
    path = np.array([[0, 0], [1, 0], [2, 0], [2, 1], [2, 2], [2, 3]], float)
    reaches = segment_reaches(t, path, [0.2, 0.5], [0.005, 0.008])
    assert list(reaches.duration.round(9)) == [0.2, 0.3]
    assert reaches.straightness.tolist() == pytest.approx([1.0, 1.0])
    assert reaches.max_deviation.tolist() == pytest.approx([0.0, 0.0])
    bow = np.array([[0.0, 0.0], [0.5, 0.03], [1.0, 0.0]])
    assert max_deviation(bow) == pytest.approx(0.03)
    y = np.array([1.0, 2.0, 3.0])
    assert nmse(y, y) == 0 and nmse(y, np.full(3, 2.0)) == pytest.approx(1.0)


def test_under_constrained(setup, cfg):
    r = ch4.run_under(setup, cfg["ch4"]["under"])
    m = {k.split(".")[-1]: v["value"] for k, v in r.metrics.items()}
    # a reach takes ≈ ln(0.5/0.01)/Kp ≈ 0.78 s: about 28 in 22 s
    assert m["n_reaches"] >= 20
    assert m["reach_err_max"] <= 0.01
    assert m["straightness_final"] < 1.001  # RMRC with exact models: straight
    np.testing.assert_allclose(r.timeseries[["ee_x", "ee_y"]].iloc[0], [0.10, 1.00], atol=1e-9)


def test_fully_constrained_methods_agree(setup, cfg):
    r = ch4.run_full(setup, cfg["ch4"]["full"])
    pre = "ch4.full.analytic"
    for method in ("projection", "extended"):
        assert r.metrics[f"{pre}.{method}.task1_err_initial"]["value"] == pytest.approx(0.65)
        assert r.metrics[f"{pre}.{method}.task1_err_after_1s"]["value"] <= 0.01
        assert r.metrics[f"{pre}.{method}.task2_switches"]["value"] >= 5
    # compatible square case: the two inversions are the same linear map
    assert r.metrics[f"{pre}.methods_traj_diff_max"]["value"] < 1e-9


def test_over_constrained_reaches_the_geometric_optimum(setup, cfg, tmp_path):
    r = ch4.run_case("over", setup, cfg["ch4"]["over"], "analytic", 0, tmp_path)
    pre = "ch4.over.analytic"
    assert r.metrics[f"{pre}.task1_err_after_1s"]["value"] <= 0.01
    assert abs(r.metrics[f"{pre}.task2_gap_to_optimum"]["value"]) < 1e-3
    stored = json.loads((tmp_path / "metrics.json").read_text())
    assert stored["model"] == "analytic" and stored["case"] == "over"
    assert {"fig4_6.png", "fig4_7.png", "fig4_6.pdf", "timeseries.parquet"} <= {
        p.name for p in tmp_path.iterdir()
    }


def test_unknown_model_is_a_clear_error(setup, cfg):
    with pytest.raises(ValueError, match="unknown kinematic model"):
        ch4.run_under(setup, cfg["ch4"]["under"], model="gpr")
