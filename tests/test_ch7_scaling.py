"""Chapter 7's scaling runs (issue 28 §5): the rows of scaling.csv, reproducible but for the
learning time."""

from __future__ import annotations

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
    assert np.all(np.isfinite(a.drop(columns=["learner", "exploration"]).to_numpy(float)))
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


def test_runs_are_summarised_into_the_scaling_table_and_figure(tmp_path) -> None:
    """summarise writes scaling.csv (every run's rows), the criterion table and the figure."""
    from redlearn.experiments.ch7.scaling_figure import summarise

    budgets = (300, 1000)
    paths = []
    for learner, exploration in (("lwpr", "random"), ("lwpr_composed", "babbling")):
        rows = run_scaling(ScalingRun(4, learner, exploration, 0, budgets, LWPR, n_goals=2,
                                      n_jacobian=3))
        assert list(rows.samples) == list(budgets)
        paths.append(tmp_path / f"{learner}_{exploration}.csv")
        rows.to_csv(paths[-1], index=False)
    criterion = {"column": "median_error_m", "op": "<=", "threshold": 0.01}
    out = summarise([str(p) for p in paths], criterion, tmp_path / "scaling.csv",
                    tmp_path / "criterion.csv", tmp_path / "scaling")
    assert len(out) == 2 * len(budgets)
    assert pd.read_csv(tmp_path / "criterion.csv").shape == (2, 6)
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
