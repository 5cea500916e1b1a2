"""Chapter 4, §4.2: initialising forward-kinematics models with LWPR on random data.

* :func:`bootstrap_curve` — Fig 4.2: NMSE of the task-space velocity Ĵ(q)·q̇ against J(q)·q̇
  (q̇ = 1 rad/s on every joint) on held-out random configurations, and receptive fields per
  output, as the random bootstrap grows.
* :func:`tuning_stage` — §4.2.1 / Table 4.1: one step of the parameter-by-parameter tuning of
  Klanke et al. (2008), each candidate value scored by that velocity NMSE.
* :func:`bootstrap_model` — a model of one point's forward kinematics trained on n random
  samples, the starting point of the learnt-model runs of §4.3.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from redlearn.experiments.ch4.data import RandomData, make_random_data
from redlearn.experiments.common.learners import make_lwpr
from redlearn.metrics import nmse
from redlearn.robots import AnalyticArm


def velocity_nmse(model, Q: np.ndarray, J: np.ndarray, qdot: float = 1.0,
                  J_hat: np.ndarray | None = None) -> float:
    """NMSE of Ĵ(q)·q̇ against J(q)·q̇, q̇ = qdot on every joint (§4.2.2), averaged over the
    task dimensions; ``J_hat``: the model's Ĵ(Q) if already predicted."""
    qd = np.full(Q.shape[1], float(qdot))
    if J_hat is None:
        _, J_hat = model.predict_J(Q)
    return nmse(J @ qd, np.asarray(J_hat) @ qd)


def coverage(model, Q: np.ndarray, conf: np.ndarray | None = None) -> float:
    """Fraction of configurations where the model has an output: at least one trustworthy
    receptive field active (LWPR reports an infinite-like confidence, 1e20, where none is);
    ``conf``: the model's confidence bounds at ``Q`` if already predicted."""
    if conf is None:
        _, conf = model.predict_conf(Q)
    conf = np.asarray(conf)
    return float(np.mean(np.all(conf < 1e19, axis=-1)))


def bootstrap_curve(
    analytic: AnalyticArm, frame: str, params: dict[str, Any], checkpoints: Sequence[int],
    seed: int, n_test: int, qdot: float = 1.0, data: RandomData | None = None,
) -> pd.DataFrame:
    """Fig 4.2 for one trial: metrics after each checkpoint number of random samples, on the
    seed's random bootstrap and test set (``data``, the file of :mod:`.ch4_data`; None: made
    here, the same numbers)."""
    checkpoints = sorted(int(c) for c in checkpoints)
    if data is None:
        data = make_random_data(analytic, seed, checkpoints[-1], n_test, (frame,))
    Q, X = data.train(frame, checkpoints[-1])
    Qt, Xt, Jt = data.test(frame, n_test)
    model = make_lwpr(params)
    rows, done = [], 0
    for c in checkpoints:
        model.partial_fit(Q[done:c], X[done:c])
        done = c
        rfs = np.asarray(model.n_rfs)
        # one pass for ξ̂, Ĵ and the confidence (the same kernel computes each as
        # model.predict, predict_J and predict_conf do, bit for bit)
        X_hat, J_hat, conf = model.predict_J_conf(Qt)
        rows.append({
            "seed": seed, "n_samples": c,
            "nmse_vel": velocity_nmse(model, Qt, Jt, qdot, J_hat),
            "nmse_pos": nmse(Xt, X_hat),
            "coverage": coverage(model, Qt, conf),
            **{f"rfs_out{k + 1}": int(r) for k, r in enumerate(rfs)},
            "rfs_mean": float(rfs.mean()),
        })
    return pd.DataFrame(rows)


def seeds_data(analytic: AnalyticArm, frame: str, seeds: Sequence[int], n_samples: int,
               n_test: int, data: Mapping[int, RandomData] | None = None
               ) -> dict[int, RandomData]:
    """Each seed's random data: its file's (``data``) or, for a seed without one, made here
    (the same numbers)."""
    data = data or {}
    return {s: data.get(s) or make_random_data(analytic, s, n_samples, n_test, (frame,))
            for s in seeds}


def tuning_stage(
    analytic: AnalyticArm, frame: str, base: dict[str, Any], name: str,
    values: Sequence[Any], n_samples: int, seeds: Sequence[int], n_test: int,
    overrides: dict[str, Any] | None = None, data: Mapping[int, RandomData] | None = None,
) -> pd.DataFrame:
    """Score each candidate value of one parameter (the others fixed to ``base``), mean over
    seeds; ``overrides`` are forced during this stage only (update_D off while init_D is
    swept, §5.2)."""
    rows = []
    for seed, d in seeds_data(analytic, frame, seeds, n_samples, n_test, data).items():
        Q, X = d.train(frame, n_samples)
        Qt, _, Jt = d.test(frame, n_test)
        for v in values:
            params = {**base, **(overrides or {}), name: v}
            model = make_lwpr(params)
            model.partial_fit(Q, X)
            rows.append({"parameter": name, "value": v, "seed": seed,
                         "nmse_vel": velocity_nmse(model, Qt, Jt),
                         "rfs_mean": float(np.mean(model.n_rfs))})
    return pd.DataFrame(rows)


def select_value(stage: pd.DataFrame) -> Any:
    """The candidate with the lowest mean velocity NMSE (ties: the first listed)."""
    means = stage.groupby("value", sort=False)["nmse_vel"].mean()
    return means.idxmin()


def bootstrap_model(
    analytic: AnalyticArm, frame: str, params: dict[str, Any], n_samples: int, seed: int,
    data: RandomData | None = None,
):
    """An LWPR model of ``frame``'s forward kinematics trained on n random samples."""
    ((_, model),) = bootstrap_models(analytic, frame, params, [n_samples], seed, data)
    return model


def bootstrap_models(
    analytic: AnalyticArm, frame: str, params: dict[str, Any], budgets: Sequence[int], seed: int,
    data: RandomData | None = None,
):
    """Models of ``frame`` after each of ``budgets`` random samples, from one stream: the model
    after n samples is :func:`bootstrap_model` (n, seed) bit for bit, since the first n samples
    of the seed's stream do not depend on its length. Yields (n, model) in increasing n.
    ``data``: the seed's file of :mod:`.ch4_data` (None: made here, the same numbers)."""
    budgets = sorted({int(b) for b in budgets})
    if data is None:
        data = make_random_data(analytic, seed, budgets[-1], 0, (frame,))
    Q, X = data.train(frame, budgets[-1])
    model = make_lwpr(params)
    done = 0
    for n in budgets:
        model.partial_fit(Q[done:n], X[done:n])
        done = n
        yield n, model


def lwpr_factory(paths: dict[str, str], learn: bool = True):
    """A model factory for :mod:`redlearn.experiments.ch4.cases`: each call loads fresh copies of
    the bootstrapped models (frame -> saved LWPR file), so every run starts from the same
    models."""
    from redlearn.learners.kinematic_models import LWPRTaskModel
    from redlearn.learners.lwpr import LWPR

    def factory() -> dict[str, LWPRTaskModel]:
        return {frame: LWPRTaskModel(LWPR.load(path), frame, learn) for frame, path in
                paths.items()}

    return factory


# ------------------------------------------------------------------ Fig 4.2 over trials
def trial_metrics(
    curve: pd.DataFrame, coverage_at: int, model: str = "lwpr"
) -> dict[str, dict[str, Any]]:
    """Per-trial metrics of Fig 4.2 for the claims ledger (``model``: the reading's name)."""
    last = curve.iloc[-1]
    at = curve[curve.n_samples == int(coverage_at)]
    if at.empty:
        raise ValueError(f"coverage_at={coverage_at} is not one of the checkpoints")
    at = at.iloc[0]
    pre = f"ch4.bootstrap.{model}"
    return {
        f"{pre}.rfs_per_output_final": {"value": float(last.rfs_mean), "unit": "1"},
        f"{pre}.nmse_vel_final": {"value": float(last.nmse_vel), "unit": "1"},
        f"{pre}.nmse_pos_final": {"value": float(last.nmse_pos), "unit": "1"},
        f"{pre}.n_samples_final": {"value": float(last.n_samples), "unit": "1"},
        f"{pre}.coverage_5000": {"value": float(at.coverage), "unit": "1"},
        f"{pre}.nmse_vel_5000": {"value": float(at.nmse_vel), "unit": "1"},
    }


# ------------------------------------------------------------------ Table 4.1
def run_tuning_stage(
    analytic: AnalyticArm, frame: str, selected: dict[str, Any], name: str,
    values: Sequence[Any], n_samples: int, seeds: Sequence[int], n_test: int,
    data: Mapping[int, RandomData] | None = None,
) -> tuple[pd.DataFrame, dict[str, Any]]:
    """One stage of §4.2.1: sweep ``name`` from the parameters selected so far; init_D is swept
    with update_D off (§5.2). Returns the scores and the parameters with the new choice.
    ``data``: seed -> its file of :mod:`.ch4_data` (missing seeds: made here)."""
    overrides = {"update_D": False} if name == "init_D" else None
    stage = tuning_stage(analytic, frame, selected, name, values, n_samples, seeds, n_test,
                         overrides, data)
    best = select_value(stage)
    return stage, {**selected, name: float(best)}


def _same(a: float, b: float) -> bool:
    """Equal to a relative 1e-9 (np.isclose's default atol of 1e-8 would call a penalty of 1e-8
    equal to one of 1e-10)."""
    return bool(np.isclose(a, b, rtol=1e-9, atol=0.0))


def tuning_table(
    analytic: AnalyticArm, frame: str, thesis: dict[str, Any], selected: dict[str, Any],
    swept: Sequence[str], values: dict[str, Sequence[Any]], n_samples: int,
    seeds: Sequence[int], n_test: int, reading: str = "lwpr",
    data: Mapping[int, RandomData] | None = None,
) -> tuple[pd.DataFrame, dict[str, dict[str, Any]]]:
    """Table 4.1 next to the swept choice, and the velocity NMSE of both parameter sets on the
    same data (metrics for the ledger; ``reading``: the reading's model name). Each swept parameter
    also says whether its choice sits on an edge of its grid (then the grid is too narrow to
    call it an optimum)."""
    scores = {}
    datas = seeds_data(analytic, frame, seeds, n_samples, n_test, data)
    for label, params in (("thesis", thesis), ("selected", selected)):
        nm = []
        for seed, d in datas.items():
            model = bootstrap_model(analytic, frame, params, n_samples, seed, d)
            Qt, _, Jt = d.test(frame, n_test)
            nm.append(velocity_nmse(model, Qt, Jt))
        scores[label] = float(np.mean(nm))
    rows = [
        {"parameter": k, "candidates": " ".join(f"{v:g}" for v in values[k]),
         "selected": selected[k], "thesis_table_4_1": thesis[k],
         "match": _same(selected[k], thesis[k]),
         "on_grid_edge": _same(selected[k], min(values[k])) or _same(selected[k], max(values[k]))}
        for k in swept
    ]
    table = pd.DataFrame(rows)
    pre = f"ch4.tuning.{reading}"
    metrics = {
        f"{pre}.nmse_vel_thesis_params": {"value": scores["thesis"], "unit": "1"},
        f"{pre}.nmse_vel_selected_params": {"value": scores["selected"], "unit": "1"},
        f"{pre}.table_4_1_nmse_ratio": {"value": scores["thesis"] / scores["selected"],
                                        "unit": "1"},
        f"{pre}.params_matching_table_4_1": {"value": float(table.match.mean()), "unit": "1"},
        f"{pre}.choices_on_grid_edge": {"value": float(table.on_grid_edge.sum()), "unit": "1"},
        **{f"{pre}.selected.{k}": {"value": float(selected[k]), "unit": "1"} for k in swept},
    }
    return table, metrics
