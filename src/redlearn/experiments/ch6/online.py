"""Chapter 6, Fig 6.5-6.6 with another learner in XCSF's place (issue 26): the inverse dynamics
learnt from scratch while the arm reaches random goals with the analytic models (§6.1.2's
protocol, :func:`redlearn.experiments.ch6.xcsf.run_learning_curve`), the online error of each
torque (the prediction made before each update, per ``eval_every`` steps); then that model
drives the §4.3.1 point-to-point task (Fig 6.6, :func:`~redlearn.experiments.ch6.xcsf.
run_point_to_point`).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from redlearn.experiments.ch6 import xcsf as ch6_xcsf
from redlearn.experiments.ch6.readings import Reading
from redlearn.experiments.common.setup import Setup
from redlearn.learners.dynamics_models import OnlineErrors


def run_learning_curve(setup: Setup, params: dict[str, Any], reading: Reading,
                       learner_params: dict[str, Any], seed: int
                       ) -> tuple[pd.DataFrame, OnlineErrors]:
    """Fig 6.5 for the reading's learner, one run (``params``: ch6.xcsf_id's protocol)."""
    learner = reading.make_learner(setup.arm(), learner_params, seed)
    return ch6_xcsf.run_learning_curve(setup, params, {}, seed, model=OnlineErrors(learner),
                                       reading=reading)


def run_metrics(curve: pd.DataFrame, window: int, name: str) -> dict[str, dict[str, Any]]:
    """The online MAE of each torque over the last ``window`` steps (``ch6.online.<name>``)."""
    it = curve.iteration.to_numpy()
    end = int(it[-1])
    if window <= 0 or window >= end:
        raise ValueError(f"the stability window must lie in (0, {end}), got {window}")
    last = curve[it > end - window]
    pre = f"ch6.online.{name}"
    cols = sorted(c for c in curve.columns if c.startswith("mae_tau"))
    return {f"{pre}.{c}_final": {"value": float(np.nanmean(last[c])), "unit": "N m"}
            for c in cols}
