"""Chapter 7's scaling runs (issue 28 §5): the rows of scaling.csv, reproducible but for the
learning time."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from redlearn.experiments.ch7.reach import exact_models
from redlearn.experiments.ch7.scaling import COLUMNS, ScalingRun, jacobian_error, run_scaling
from redlearn.robots.icub_body import ICubBody

LWPR = dict(init_D=2.0, update_D=True, init_alpha=1e4, w_gen=0.2, penalty=1e-6, meta=False)


@pytest.mark.parametrize("exploration", ["random", "progress"])
def test_a_run_gives_one_reproducible_row_per_budget(exploration: str) -> None:
    run = ScalingRun(4, "lwpr", exploration, 0, (100, 300), LWPR, n_goals=3, n_jacobian=10)
    a, b = run_scaling(run), run_scaling(run)
    assert tuple(a.columns) == COLUMNS and list(a.samples) == [100, 300]
    assert a.model_size.iloc[1] >= a.model_size.iloc[0] > 0
    one_arm = ["arms_contact_fraction", "median_gaze_error_rad"]
    assert np.all(np.isfinite(a.drop(columns=["learner", "exploration", *one_arm]).to_numpy(
        float)))
    assert a[one_arm].isna().all().all()  # one arm, no neck: nothing to collide, no gaze
    pd.testing.assert_frame_equal(a.drop(columns="learn_seconds"),
                                  b.drop(columns="learn_seconds"))


def test_the_jacobian_error_of_exact_models_is_zero() -> None:
    body = ICubBody(10)

    class Exact:
        def __init__(self, J) -> None:
            self.jacobian = J

    models = {h: Exact(J) for h, J in exact_models(body).items()}
    Q = body.random_configurations(np.random.default_rng(0), 5)
    assert jacobian_error(body, models, Q) < 1e-15
    models = {h: Exact(lambda q, J=J: 1.5 * J(q)) for h, J in exact_models(body).items()}
    assert jacobian_error(body, models, Q) == pytest.approx(0.5)


def test_bad_runs_are_refused() -> None:
    with pytest.raises(ValueError, match="unknown exploration"):
        ScalingRun(4, "lwpr", "curious", 0, (100,), LWPR)
    with pytest.raises(ValueError, match="budgets must be increasing"):
        ScalingRun(4, "lwpr", "random", 0, (300, 100), LWPR)


def test_the_stage_job_reads_its_config_section(tmp_path) -> None:
    """run_from_config takes the config's ch7 section (quick profile's values, two budgets)
    and summarise writes scaling.csv, the criterion table and the figure."""
    import yaml

    from redlearn.config import validate_config
    from redlearn.experiments.ch7.scaling import run_from_config, run_settings
    from redlearn.experiments.ch7.scaling_figure import summarise

    root = Path(__file__).resolve().parents[1]
    cfg = validate_config(yaml.safe_load((root / "workflow/config/quick.yaml").read_text()),
                          root / "workflow/schemas/config.schema.yaml")["ch7"]
    cfg = {**cfg, "n_goals": 2, "n_jacobian": 3}
    paths = []
    for learner, exploration in (("lwpr", "random"), ("lwpr_composed", "babbling")):
        rows = run_from_config(4, learner, exploration, 0, run_settings(cfg, learner))
        assert list(rows.samples) == cfg["budgets"]
        paths.append(tmp_path / f"{learner}_{exploration}.csv")
        rows.to_csv(paths[-1], index=False)
    rows = run_from_config(4, "analytic", "none", 0, run_settings(cfg, "analytic"))
    assert list(rows.samples) == [0]
    paths.append(tmp_path / "analytic_none.csv")
    rows.to_csv(paths[-1], index=False)
    out = summarise([str(p) for p in paths], cfg["criterion"], tmp_path / "scaling.csv",
                    tmp_path / "criterion.csv", tmp_path / "scaling")
    assert len(out) == 2 * len(cfg["budgets"]) + 1
    assert pd.read_csv(tmp_path / "criterion.csv").shape == (3, 6)
    assert (tmp_path / "scaling.png").stat().st_size > 1000


@pytest.mark.parametrize("exploration", ["random", "babbling"])
def test_a_budget_does_not_depend_on_the_other_budgets(exploration: str) -> None:
    """The models at 300 samples are the same whether the run stops there or goes on (the
    random samples are drawn first; the babbling is tested on its way)."""
    short = run_scaling(ScalingRun(4, "lwpr", exploration, 1, (300,), LWPR, n_goals=2,
                                   n_jacobian=5))
    long = run_scaling(ScalingRun(4, "lwpr", exploration, 1, (100, 300, 600), LWPR, n_goals=2,
                                  n_jacobian=5))
    cols = ["model_size", "median_error_m", "p90_error_m", "reached_fraction", "jacobian_error"]
    pd.testing.assert_frame_equal(short[cols], long[long.samples == 300][cols].reset_index(
        drop=True))


def test_the_schema_refuses_per_input_lwpr_values() -> None:
    import yaml

    from redlearn.config import ConfigError, validate_config

    root = Path(__file__).resolve().parents[1]
    cfg = yaml.safe_load((root / "workflow/config/quick.yaml").read_text())
    for key, value in (("norm_in", 1.0), ("init_D", [1.0, 2.0])):
        bad = {**cfg, "ch7": {**cfg["ch7"], "lwpr": {"params": {
            **cfg["ch7"]["lwpr"]["params"], key: value}}}}
        with pytest.raises(ConfigError, match="ch7.lwpr.params"):
            validate_config(bad, root / "workflow/schemas/config.schema.yaml")


def test_the_analytic_baseline_reaches_with_exact_models_and_learns_nothing() -> None:
    rows = run_scaling(ScalingRun(17, "analytic", "none", 0, (), {}, n_goals=5, n_jacobian=5))
    assert len(rows) == 1 and rows.samples.iloc[0] == 0 and rows.model_size.iloc[0] == 0
    assert rows.jacobian_error.iloc[0] < 1e-15
    assert rows.median_error_m.iloc[0] < 1e-5
    assert 0 <= rows.arms_contact_fraction.iloc[0] <= 1  # two arms: counted
    huge = run_scaling(ScalingRun(17, "analytic", "none", 0, (), {}, n_goals=5, n_jacobian=5,
                                  collision_radius=10.0))
    assert huge.arms_contact_fraction.iloc[0] == 1.0  # 20 m capsules always touch
    with pytest.raises(ValueError, match="explores nothing"):
        ScalingRun(10, "analytic", "random", 0, (100,), {})


def _rows(learner: str, exploration: str, reached: float, jac: float,
          samples: tuple = (100, 300), seed: int = 0) -> pd.DataFrame:
    n = len(samples)
    return pd.DataFrame({"dof": 17, "learner": learner, "exploration": exploration,
                         "seed": seed, "samples": list(samples), "learn_seconds": 1.0,
                         "model_size": [10] * n, "median_error_m": [0.1] * (n - 1) + [0.004],
                         "p90_error_m": 0.2, "reached_fraction": [0.0] * (n - 1) + [reached],
                         "jacobian_error": [1.0] * (n - 1) + [jac],
                         "arms_contact_fraction": 0.1})


def test_ledger_metrics_are_the_last_budget_and_the_comparison_with_the_baseline() -> None:
    from redlearn.experiments.ch7.ledger import run_metrics

    m = run_metrics("lwpr_composed-babbling", _rows("lwpr_composed", "babbling", 0.7, 0.3),
                    _rows("lwpr_composed", "random", 0.9, 0.2))
    key = "ch7.scaling.lwpr_composed-babbling."
    assert m[key + "median_error_m"] == {"value": 0.004, "unit": "m"}
    assert m[key + "samples"]["value"] == 300 and m[key + "dof"]["value"] == 17
    assert m[key + "reached_fraction_minus_baseline"]["value"] == pytest.approx(-0.2)
    assert m[key + "jacobian_error_over_baseline"]["value"] == pytest.approx(1.5)
    assert key + "reached_fraction_minus_baseline" not in run_metrics(
        "lwpr-random", _rows("lwpr", "random", 0.7, 0.3))
    with pytest.raises(ValueError, match="not at the same budget"):
        run_metrics("x", _rows("lwpr_composed", "babbling", 0.7, 0.3),
                    _rows("lwpr_composed", "random", 0.9, 0.2, samples=(100, 1000)))
    with pytest.raises(ValueError, match="not at the same budget"):
        run_metrics("x", _rows("lwpr_composed", "babbling", 0.7, 0.3),
                    _rows("lwpr_composed", "random", 0.9, 0.2, seed=1))


def test_the_stage_refuses_a_ledger_body_not_run_and_a_run_without_its_baseline() -> None:
    from redlearn.experiments.ch7.scaling_settings import stage_errors

    cfg = {"dofs": [4, 10], "ledger_dof": 10, "runs": [
        {"learner": "lwpr", "exploration": "random"},
        {"learner": "lwpr_composed", "exploration": "random"},
        {"learner": "lwpr_composed", "exploration": "babbling"}]}
    assert stage_errors(cfg) == []
    assert "not among ch7.dofs" in stage_errors({**cfg, "ledger_dof": 17})[0]
    errors = stage_errors({**cfg, "runs": cfg["runs"][1:]})
    assert errors == ["ch7.runs: the ledger compares lwpr_composed-random with lwpr-random; "
                      "add {learner: lwpr, exploration: random} to ch7.runs"]
    assert "lwpr_composed-babbling with lwpr_composed-random" in stage_errors(
        {**cfg, "runs": cfg["runs"][::2]})[0]


def test_the_composed_gaze_model_equals_the_whole_chains_with_exact_sub_models() -> None:
    """d = R_B d_B: the neck's direction in its base frame and the torso's rotation of that
    frame, composed, give the gaze direction's Jacobian (to 1e-12)."""
    from redlearn.control.composition import skew
    from redlearn.experiments.ch7.hand_models import ComposedHand
    from redlearn.experiments.ch7.reach import hand_columns

    body = ICubBody(20)
    cols = hand_columns(body, "gaze")
    torso, neck = cols[:3], cols[3:]
    q = body.random_configurations(np.random.default_rng(4), 1)[0]

    def full(sub, where):
        x = q.copy()
        x[where] = sub
        return x

    class Neck:  # d_B(q_neck) = R_Bᵀ d, exact
        def predict_J(self, qn):
            x = full(qn, neck)
            R = body.pose(x, "neck_base").rotation
            return R.T @ body.gaze_direction(x), (R.T @ body.gaze_direction_jacobian(x))[:, neck]

    class Rotation:  # R_B(q_torso) and ∂R_B/∂q_i = [ω_i]× R_B, its 9 entries row-major
        def predict_J(self, qt):
            x = full(qt, torso)
            R = body.pose(x, "neck_base").rotation
            W = body.frame_jacobian(x, "neck_base")[3:, torso]
            return R.ravel(), np.stack([(skew(w) @ R).ravel() for w in W.T], 1)

    model = ComposedHand(3, Neck(), None, Rotation(), direction=True)
    np.testing.assert_allclose(model.jacobian(q[cols]),
                               body.gaze_direction_jacobian(q)[:, cols], atol=1e-12)


@pytest.mark.parametrize("learner", ["lwpr", "lwpr_composed", "xcsf"])
def test_a_20_joint_run_learns_the_gaze_too(learner: str) -> None:
    params = dict(max_pop=200, eps0=0.1, offset=0.0) if learner == "xcsf" else LWPR
    rows = run_scaling(ScalingRun(20, learner, "random", 0, (200,), params, n_goals=2,
                                  n_jacobian=3))
    assert np.isfinite(rows.median_gaze_error_rad.iloc[0])
    assert np.isfinite(rows.arms_contact_fraction.iloc[0])
    exact = run_scaling(ScalingRun(20, "analytic", "none", 0, (), {}, n_goals=2, n_jacobian=3))
    assert exact.median_gaze_error_rad.iloc[0] < 0.05


def test_ssgpr_learns_the_hands_jacobian_from_a_random_bootstrap() -> None:
    """SSGPR (sin, cos of each joint) as a fourth learner: its Jacobian, the derivative of
    the predictive mean, approaches the analytic one as the samples grow."""
    params = dict(n_features=200, warmup=300, fit_samples=300, fit_maxiter=50)
    rows = run_scaling(ScalingRun(4, "ssgpr", "random", 0, (300, 3000), params, n_goals=3,
                                  n_jacobian=20))
    err = rows.jacobian_error.to_numpy()
    assert err[1] < err[0] and err[1] < 0.1, err
    assert list(rows.model_size) == [200, 200]
