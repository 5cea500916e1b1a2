"""SSGPR as chapter 4's forward-kinematics model (not in the thesis): its learnt Jacobian, the
§4.3.1 case run with it, and its configuration (``ch4.ssgpr``)."""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from redlearn.config import ConfigError, validate_config
from redlearn.experiments.ch4 import cases as ch4
from redlearn.experiments.ch4 import data as ch4_data
from redlearn.experiments.ch4 import ssgpr as ch4_ssgpr
from redlearn.experiments.common.setup import Setup
from redlearn.robots import analytic_arm

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
FULL = yaml.safe_load((ROOT / "workflow" / "config" / "full.yaml").read_text(encoding="utf-8"))
PARAMS = FULL["ch4"]["ssgpr"]["params"]  # what the pipeline runs
N_UNDER = FULL["ch4"]["lwpr"]["bootstrap_under"]  # 2,000: §4.3.1's bootstrap
# Bound on the mean relative Jacobian error ‖Ĵ − J‖_F / ‖J‖_F after N_UNDER samples.
# bench/bench_ch4_ssgpr.py, D = 300, seeds 0-4, 2,000 held-out q: end effector 0.0050-0.0063,
# wrist 0.0002-0.0003 (D = 200: 0.013-0.016 at the end effector; D = 100: 0.08-0.11). Twice
# the largest measured value: what D = 300 gives, and what D = 200 (or a wrong encoding,
# scaling or chain rule: a Jacobian off by a factor or a sign is at 1-2) does not.
JAC_BOUND = {"ee": 0.0125, "wrist": 0.001}


@pytest.fixture(scope="module")
def arm():
    return analytic_arm(FULL["robot"])


@pytest.fixture(scope="module")
def data(arm) -> ch4_data.RandomData:
    return ch4_data.make_random_data(arm, 0, N_UNDER, 500)


@pytest.fixture(scope="module")
def models(arm, data) -> dict[str, dict[int, Any]]:
    """Each point's model after 1,000 (the warm-up just over) and N_UNDER samples, and the
    relative Jacobian errors on the held-out set after each."""
    out: dict[str, dict[int, Any]] = {}
    for frame in ("ee", "wrist"):
        Qt, _, Jt = data.test(frame, 500)
        out[frame] = {}
        for n, model in ch4_ssgpr.bootstrap_models(arm, frame, PARAMS, [1000, N_UNDER], 0,
                                                   data):
            err = ch4_ssgpr.jacobian_error(model.predict_J(Qt)[1], Jt).mean()
            out[frame][n] = (copy.deepcopy(model), float(err))
    return out


@pytest.mark.parametrize("frame", ["ee", "wrist"])
def test_learnt_jacobian_converges_to_the_analytic_one(frame: str, models, arm, data) -> None:
    (_, err_1000), (model, err) = models[frame][1000], models[frame][N_UNDER]
    assert err < JAC_BOUND[frame]
    assert err < err_1000  # more samples, a better Jacobian
    # Ĵ is the derivative of ξ̂ (the analytic derivative, not a finite difference of it): the
    # chain rule through sin/cos, the standardisation and the features
    q = data.test(frame, 1)[0][0]
    h = 1e-6
    fd = np.stack([(model.predict(q + h * e) - model.predict(q - h * e)) / (2 * h)
                   for e in np.eye(3)], axis=1)
    np.testing.assert_allclose(model.predict_J(q)[1], fd, atol=1e-6)
    # and the exact Jacobian is Pinocchio's, the one AnalyticArm gives the loop
    np.testing.assert_allclose(model.predict_J(q)[1], arm.jacobian(q, frame), atol=0.02)


def test_a_bootstrap_within_the_warmup_is_refused(arm, data) -> None:
    with pytest.raises(ValueError, match="warm-up"):
        list(ch4_ssgpr.bootstrap_models(arm, "ee", {**PARAMS, "warmup": 1000}, [500], 0, data))


def test_under_case_with_ssgpr_models_reaches_its_goals(models, tmp_path: Path) -> None:
    """§4.3.1 (Fig 4.3) with the models of N_UNDER samples, saved and loaded as the pipeline
    does, learning on: the goals are reached (precision 0.01 m) and the models learn."""
    paths = {}
    for frame in ("ee", "wrist"):
        paths[frame] = str(tmp_path / f"{frame}_n{N_UNDER}.npz")
        models[frame][N_UNDER][0].save(paths[frame])
    made = []

    def factory():
        m = ch4_ssgpr.ssgpr_factory(paths, learn=True)()
        made.append(m)
        return m

    setup = Setup.from_params(FULL["robot"], FULL["sim"], FULL["control"])
    params = {**FULL["ch4"]["under"], "duration": 8.0, "feedback": "measured"}
    result = ch4.run_under(setup, params, model="ssgpr", seed=0, factory=factory)
    m = {k: v["value"] for k, v in result.metrics.items()}
    assert m["ch4.under.ssgpr.n_reaches"] >= 3  # the analytic models: a reach in ~1.3 s
    assert m["ch4.under.ssgpr.reach_err_max"] <= params["precision"]
    assert m["ch4.under.ssgpr.straightness_final"] < 1.05  # the ledger's claim
    (task_models,) = made
    learnt = task_models["ee"].learner.n_data - N_UNDER
    assert learnt == len(result.timeseries) - 1 or learnt == len(result.timeseries)


def _errors(cfg: dict[str, Any]) -> str:
    with pytest.raises(ConfigError) as info:
        validate_config(cfg, SCHEMA)
    return str(info.value)


@pytest.mark.parametrize(("key", "value", "named"), [
    ("n_features", 301, "'ch4.ssgpr.params.n_features': 301 is not a multiple of 2"),
    ("n_features", 0, "'ch4.ssgpr.params.n_features'"),
    ("encoding", "angles", "'ch4.ssgpr.params.encoding'"),
    ("angle_dims", [0, 3], "'ch4.ssgpr.params.angle_dims.1'"),
    ("angle_dims", [1, 1], "'ch4.ssgpr.params.angle_dims.1'"),
    ("angle_dims", None, "'ch4.ssgpr.params.angle_dims': encoding sincos needs"),
    ("forgetting", 1.5, "'ch4.ssgpr.params.forgetting'"),
    ("warmup", 5000, "'ch4.ssgpr.params.warmup': 5000 is longer than the bootstrap"),
    ("n_feature", 200, "'ch4.ssgpr.params.n_feature': unknown key"),
])
def test_config_rejects_a_bad_ssgpr_value_naming_the_key(key: str, value: Any,
                                                         named: str) -> None:
    cfg = copy.deepcopy(FULL)
    validate_config(copy.deepcopy(cfg), SCHEMA)  # the shipped value passes
    cfg["ch4"]["ssgpr"]["params"][key] = value
    assert named in _errors(cfg)


def test_ssgpr_is_a_chapter_4_model_with_its_own_seeds() -> None:
    cfg = copy.deepcopy(FULL)
    assert "ssgpr" in cfg["ch4"]["models"]
    cfg["ch4"]["ssgpr"]["seeds"] = []
    assert "'ch4.ssgpr.seeds'" in _errors(cfg)
    cfg = copy.deepcopy(FULL)
    cfg["ch4"]["models"] = ["analytic", "ssgpr", "sgpr"]
    assert "'ch4.models[2]'" in _errors(cfg)
