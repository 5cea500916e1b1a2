"""Chapter 7's scaling figure: samples and learning time to a criterion, per run."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from redlearn.experiments.ch7.scaling_figure import scaling_figure, to_criterion


def rows() -> pd.DataFrame:
    out = []
    for dof, errors in ((10, (0.05, 0.008, 0.002)), (17, (0.09, 0.05, 0.02))):
        for seed in (0, 1):
            for samples, err, secs in zip((1000, 3000, 10000), errors, (0.1, 0.3, 1.0),
                                          strict=True):
                out.append(dict(dof=dof, learner="lwpr", exploration="random", seed=seed,
                                samples=samples, learn_seconds=secs + seed, model_size=1,
                                median_error_m=err, p90_error_m=2 * err,
                                reached_fraction=1 - 10 * err, jacobian_error=0.5))
    return pd.DataFrame(out)


def test_the_first_budget_that_meets_the_criterion() -> None:
    crit = to_criterion(rows())
    ten = crit[crit.dof == 10]
    assert list(ten.samples) == [3000, 3000] and list(ten.learn_seconds) == [0.3, 1.3]
    assert crit[crit.dof == 17].samples.isna().all()  # never <= 1 cm within 10,000
    reached = to_criterion(rows(), "reached_fraction", ">=", 0.75)
    assert list(reached[reached.dof == 17].samples) == [10000, 10000]
    lost = rows()
    lost.loc[(lost.dof == 10) & (lost.seed == 1) & (lost.samples == 10000), "median_error_m"] = 0.02
    again = to_criterion(lost)
    assert np.isnan(again[(again.dof == 10) & (again.seed == 1)].samples).all()  # lost at the end
    lost.loc[(lost.dof == 10) & (lost.seed == 0) & (lost.samples == 1000), "median_error_m"] = 0.0
    lost.loc[(lost.dof == 10) & (lost.seed == 0) & (lost.samples == 3000), "median_error_m"] = 0.2
    again = to_criterion(lost)
    assert list(again[(again.dof == 10) & (again.seed == 0)].samples) == [10000]  # met, lost, met
    with pytest.raises(ValueError, match="op must be"):
        to_criterion(rows(), op="<")


def test_the_figure_is_written(tmp_path) -> None:
    paths = scaling_figure(rows(), tmp_path / "scaling")
    assert [p.suffix for p in paths] == [".png", ".pdf"]
    assert all(p.stat().st_size > 1000 for p in paths)
    assert np.isfinite(to_criterion(rows()).samples.iloc[0])
