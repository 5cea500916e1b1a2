"""Chapter 4, §4.3: combining tasks on the 3-DOF planar arm.

Three cases, each run in PyBullet with the loop of Algorithm 3 (projection, Eq. 3.7) or
Algorithm 4 (extended Jacobian, Eq. 3.8) and an exact inverse dynamics (chapter 4 assumes it
known):

* :func:`run_under` — §4.3.1, under-constrained: the end-effector goes from (0.10, 1.00) to
  (0.20, 0.50) and back, the goal switching at 0.01 m, no secondary task (Fig 4.3).
* :func:`run_full` — §4.3.2, fully constrained: the end-effector held on (0.20, 0.50), the
  wrist's x alternately 0.10 and 0.30; projection and extended Jacobian (Fig 4.4-4.5).
* :func:`run_over` — §4.3.3, over-constrained: the wrist sent to (0.45, 0.25), incompatible with
  task 1; projection only; the final task-2 error is compared with the geometric optimum
  (Fig 4.6-4.7).

Each returns a :class:`CaseResult` (a time-series table, extra tables, metrics keyed by
``ch4.<case>.<model>[.<method>].<name>``) that :func:`write_case` stores.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from redlearn.atomic import write_parquet
from redlearn.control import (
    AnalyticDynamics,
    AnalyticTaskModel,
    ControlLoop,
    FixedGoal,
    GoalSequence,
    Record,
    Task,
    TaskController,
)
from redlearn.control.ik import solve_ik
from redlearn.experiments.ch4.geometry import posture_at_distance, wrist_optimum
from redlearn.experiments.common.setup import Setup
from redlearn.metrics import max_after, segment_reaches
from redlearn.robots import AnalyticArm
from redlearn.sim import PyBulletArm

FRAMES = ("elbow", "wrist", "ee")
MODELS = ("analytic",)


@dataclass
class CaseResult:
    case: str
    model: str
    seed: int
    timeseries: pd.DataFrame
    metrics: dict[str, dict[str, Any]]
    tables: dict[str, pd.DataFrame] = field(default_factory=dict)
    info: dict[str, Any] = field(default_factory=dict)


#: makes fresh task models for one run: frame name -> TaskModel (``"ee"``, ``"wrist"``)
ModelFactory = Callable[[], dict[str, Any]]


def _kinematic_models(
    model: str, analytic: AnalyticArm, factory: ModelFactory | None
) -> dict[str, Any]:
    """The task models of a run: analytic (Pinocchio), or learnt ones made by ``factory``."""
    if factory is not None:
        models = factory()
        missing = {"ee", "wrist"} - set(models)
        if missing:
            raise ValueError(f"the {model} model factory gave no model for {sorted(missing)}")
        return models
    if model == "analytic":
        return {f: AnalyticTaskModel(analytic, f) for f in ("ee", "wrist")}
    raise ValueError(
        f"unknown kinematic model {model!r} without a model factory; built in: {MODELS}"
    )


def _metric(value: float, unit: str) -> dict[str, Any]:
    return {"value": float(value), "unit": unit}


def record_table(rec: Record, method: str) -> pd.DataFrame:
    """The time-series table of a run (one row per 10 ms step)."""
    cols: dict[str, Any] = {"t": rec.t, "method": method}
    for i in range(rec.q.shape[1]):
        cols[f"q{i + 1}"] = rec.q[:, i]
    for i in range(rec.q.shape[1]):
        cols[f"dq{i + 1}"] = rec.qd[:, i]
    for i in range(rec.q.shape[1]):
        cols[f"tau{i + 1}"] = rec.tau[:, i]
    for f in FRAMES:
        cols[f"{f}_x"] = rec.frames[f][:, 0]
        cols[f"{f}_y"] = rec.frames[f][:, 1]
    n = len(rec.t)
    for k in (1, 2):
        gx = np.full(n, np.nan)
        gy = np.full(n, np.nan)
        err = np.full(n, np.nan)
        if len(rec.goals) >= k:
            g = rec.goals[k - 1]
            gx = g[:, 0]
            if g.shape[1] > 1:
                gy = g[:, 1]
            err = rec.errors[k - 1]
        cols[f"goal{k}_x"] = gx
        cols[f"goal{k}_y"] = gy
        cols[f"err{k}"] = err
    return pd.DataFrame(cols)


def _loop(
    setup: Setup, analytic: AnalyticArm, sim: PyBulletArm, tasks, method: str,
    params: dict | None = None, seed: int = 0,
):
    """Algorithm 3/4 with the exact inverse dynamics; ``params["exploration_std"]`` (rad/s,
    default 0) adds seeded exploration noise to q̇*, for models learning from scratch;
    ``params["feedback"]`` ("measured", the default, or "model") is what the controllers close
    the loop on (§3.4)."""
    params = params or {}
    return ControlLoop(
        sim, tasks, AnalyticDynamics(analytic), method=method, record_frames=FRAMES,
        sv_tol=setup.sv_tol, damping=setup.damping,
        exploration_std=float(params.get("exploration_std", 0.0)),
        exploration_seed=seed, feedback=str(params.get("feedback", "measured")),
    )


# ------------------------------------------------------------------------ §4.3.1
def run_under(
    setup: Setup, params: dict, model: str = "analytic", seed: int = 0, progress: bool = False,
    factory: ModelFactory | None = None,
) -> CaseResult:
    """Under-constrained reaching (§4.3.1, Fig 4.3)."""
    arm = setup.arm()
    analytic = AnalyticArm(arm)
    models = _kinematic_models(model, analytic, factory)
    start = np.asarray(params["start"], float)
    goal = np.asarray(params["goal"], float)
    q0 = solve_ik(AnalyticTaskModel(analytic, "ee").predict, start, np.asarray(params["ik_guess"]))
    goals = GoalSequence([goal, start], float(params["precision"]), cyclic=True)
    task = Task("ee", models["ee"], goals, TaskController(2, kp=float(params["kp"])))
    with PyBulletArm(arm, setup.dt, q0=q0) as sim:
        rec = _loop(setup, analytic, sim, [task], "projection", params, seed).run(
            float(params["duration"]), progress=progress, desc=f"ch4 under {model} s{seed}"
        )
    ts = record_table(rec, "rmrc")
    path = np.stack([ts.ee_x.to_numpy(), ts.ee_y.to_numpy()], axis=1)
    reaches = segment_reaches(
        rec.t, path, [s.t for s in goals.switches], [s.error for s in goals.switches]
    )
    pre = f"ch4.under.{model}"
    n_reach = len(reaches)
    metrics = {
        f"{pre}.n_reaches": _metric(n_reach, "1"),
        f"{pre}.reach_err_max": _metric(reaches.err_end.max() if n_reach else np.nan, "m"),
        f"{pre}.reach_time_mean": _metric(reaches.duration.mean() if n_reach else np.nan, "s"),
        f"{pre}.straightness_first": _metric(
            reaches.straightness.iloc[0] if n_reach else np.nan, "1"),
        f"{pre}.straightness_final": _metric(
            reaches.straightness.iloc[-1] if n_reach else np.nan, "1"),
        f"{pre}.straightness_max": _metric(
            reaches.straightness.max() if n_reach else np.nan, "1"),
        f"{pre}.straightness_improvement": _metric(
            reaches.straightness.iloc[0] - reaches.straightness.iloc[-1] if n_reach > 1
            else np.nan, "1"),
        f"{pre}.deviation_first": _metric(
            reaches.max_deviation.iloc[0] if n_reach else np.nan, "m"),
        f"{pre}.deviation_final": _metric(
            reaches.max_deviation.iloc[-1] if n_reach else np.nan, "m"),
        f"{pre}.deviation_improvement": _metric(
            reaches.max_deviation.iloc[:2].max() - reaches.max_deviation.iloc[-2:].max()
            if n_reach > 3 else np.nan, "m"),
    }
    return CaseResult("under", model, seed, ts, metrics, {"reaches": reaches},
                      {"q0": q0.tolist()})


# ------------------------------------------------------------------------ §4.3.2
def _task1_start(analytic: AnalyticArm, params: dict) -> tuple[np.ndarray, np.ndarray]:
    """Task 1's goal and the start posture whose end-effector is ``initial_distance`` from it
    (§4.3.2: "the initial error ... is 0.65m")."""
    g1 = np.asarray(params["task1_goal"], float)
    q0 = posture_at_distance(
        lambda q: analytic.position(q, "ee"), g1, float(params["initial_distance"]),
        np.asarray(params["initial_posture"], float),
    )
    return g1, q0


def run_full(
    setup: Setup, params: dict, model: str = "analytic", seed: int = 0, progress: bool = False,
    factory: ModelFactory | None = None,
) -> CaseResult:
    """Fully constrained case, projection and extended Jacobian (§4.3.2, Fig 4.4-4.5)."""
    arm = setup.arm()
    analytic = AnalyticArm(arm)
    g1, q0 = _task1_start(analytic, params)
    settle = float(params["settle_time"])
    tables, metrics, max_err = [], {}, {}
    pre = f"ch4.full.{model}"
    for method in ("projection", "extended"):
        models = _kinematic_models(model, analytic, factory)
        kp = float(params["kp"])
        t1 = Task("ee", models["ee"], FixedGoal(g1), TaskController(2, kp=kp))
        seq = GoalSequence([[x] for x in params["task2_goals"]], float(params["precision"]))
        t2 = Task("wrist_x", models["wrist"], seq, TaskController(1, kp=kp), components=(0,))
        with PyBulletArm(arm, setup.dt, q0=q0) as sim:
            rec = _loop(setup, analytic, sim, [t1, t2], method, params, seed).run(
                float(params["duration"]), progress=progress,
                desc=f"ch4 full {method} {model} s{seed}",
            )
        ts = record_table(rec, method)
        tables.append(ts)
        max_err[method] = max_after(rec.t, rec.errors[0], settle)
        metrics[f"{pre}.{method}.task1_err_after_1s"] = _metric(max_err[method], "m")
        metrics[f"{pre}.{method}.task2_switches"] = _metric(len(seq.switches), "1")
        metrics[f"{pre}.{method}.task2_reach_err_max"] = _metric(
            max((s.error for s in seq.switches), default=np.nan), "m")
        metrics[f"{pre}.{method}.task1_err_initial"] = _metric(rec.errors[0][0], "m")
    metrics[f"{pre}.methods_err_diff"] = _metric(
        abs(max_err["projection"] - max_err["extended"]), "m")
    a, b = tables
    metrics[f"{pre}.methods_traj_diff_max"] = _metric(
        float(np.max(np.hypot(a.ee_x.to_numpy() - b.ee_x.to_numpy(),
                              a.ee_y.to_numpy() - b.ee_y.to_numpy()))), "m")
    return CaseResult("full", model, seed, pd.concat(tables, ignore_index=True), metrics, {},
                      {"q0": q0.tolist()})


# ------------------------------------------------------------------------ §4.3.3
def run_over(
    setup: Setup, params: dict, model: str = "analytic", seed: int = 0, progress: bool = False,
    factory: ModelFactory | None = None,
) -> CaseResult:
    """Over-constrained case, projection method (§4.3.3, Fig 4.6-4.7)."""
    arm = setup.arm()
    analytic = AnalyticArm(arm)
    models = _kinematic_models(model, analytic, factory)
    g1, q0 = _task1_start(analytic, params)
    g2 = np.asarray(params["task2_goal"], float)
    kp = float(params["kp"])
    t1 = Task("ee", models["ee"], FixedGoal(g1), TaskController(2, kp=kp))
    t2 = Task("wrist", models["wrist"], FixedGoal(g2), TaskController(2, kp=kp))
    with PyBulletArm(arm, setup.dt, q0=q0) as sim:
        rec = _loop(setup, analytic, sim, [t1, t2], "projection", params, seed).run(
            float(params["duration"]), progress=progress, desc=f"ch4 over {model} s{seed}"
        )
    ts = record_table(rec, "projection")
    optimum, w_star = wrist_optimum(g1, g2, tuple(arm.lengths))
    final = float(rec.errors[1][-1])
    pre = f"ch4.over.{model}"
    metrics = {
        f"{pre}.task1_err_after_1s": _metric(
            max_after(rec.t, rec.errors[0], float(params["settle_time"])), "m"),
        f"{pre}.task2_err_final": _metric(final, "m"),
        f"{pre}.task2_err_optimum": _metric(optimum, "m"),
        f"{pre}.task2_gap_to_optimum": _metric(final - optimum, "m"),
        f"{pre}.task2_err_min": _metric(float(np.min(rec.errors[1])), "m"),
    }
    return CaseResult("over", model, seed, ts, metrics, {},
                      {"q0": q0.tolist(), "wrist_optimum": w_star.tolist()})


CASES = {"under": run_under, "full": run_full, "over": run_over}


def write_case(result: CaseResult, out_dir: str | Path) -> dict[str, Path]:
    """Store a case: ``timeseries.parquet``, ``metrics.json`` and one CSV per extra table."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = {"timeseries": out / "timeseries.parquet", "metrics": out / "metrics.json"}
    write_parquet(result.timeseries, paths["timeseries"], index=False)
    for name, table in result.tables.items():
        paths[name] = out / f"{name}.csv"
        table.to_csv(paths[name], index=False)
    payload = {
        "chapter": 4, "case": result.case, "model": result.model, "seed": int(result.seed),
        "metrics": result.metrics, "info": result.info,
    }
    paths["metrics"].write_text(json.dumps(payload, indent=2, allow_nan=True) + "\n")
    return paths


def write_figures(
    result: CaseResult, params: dict, out_dir: str | Path,
    reference: pd.DataFrame | None = None,
) -> list[Path]:
    """The thesis figures of a case, as PNG and PDF (Fig 4.3; 4.4-4.5; 4.6-4.7). A
    ``reference`` time series (the analytic run) is drawn beside a learnt-model run."""
    from redlearn.experiments.ch4 import figures as figs

    out = Path(out_dir)
    ts = result.timeseries
    runs = {result.model: ts}
    if reference is not None and result.model != "analytic":
        runs = {"analytic": reference, result.model: ts}
    paths: list[Path] = []
    if result.case == "under":
        fig = figs.fig_under(runs, params["windows"], [params["start"], params["goal"]],
                             float(params["precision"]))
        if result.model == "xcsf":  # §4.4: the same task learnt from scratch with XCSF
            fig.suptitle("Fig 4.10: end-effector trajectories learning with XCSF from scratch",
                         fontsize=10)
        paths += figs.save_figure(fig, out / ("fig4_10" if result.model == "xcsf" else "fig4_3"))
    elif result.case == "full":
        proj = ts[ts.method == "projection"].reset_index(drop=True)
        fig = figs.fig_strobe(
            proj, params["task1_goal"], float(params["precision"]), every=0.2,
            t_max=min(4.0, float(params["duration"])), goal2_lines=params["task2_goals"],
            title=f"Fig 4.4: fully constrained case, projection method ({result.model})",
        )
        paths += figs.save_figure(fig, out / "fig4_4")
        fig = figs.fig_full_errors(runs, float(params["precision"]),
                                   float(params["settle_time"]))
        paths += figs.save_figure(fig, out / "fig4_5")
    elif result.case == "over":
        l3 = float(np.hypot(ts.ee_x.iloc[0] - ts.wrist_x.iloc[0],
                            ts.ee_y.iloc[0] - ts.wrist_y.iloc[0]))
        fig = figs.fig_strobe(
            ts, params["task1_goal"], 0.01, every=0.2, t_max=min(4.0, float(params["duration"])),
            goal2_point=params["task2_goal"], optimum=result.info["wrist_optimum"],
            circle_radius=l3,
            title=f"Fig 4.6: over-constrained case, projection method ({result.model})",
        )
        paths += figs.save_figure(fig, out / "fig4_6")
        optimum = result.metrics[f"ch4.over.{result.model}.task2_err_optimum"]["value"]
        fig = figs.fig_over_errors(runs, optimum, 0.01)
        paths += figs.save_figure(fig, out / "fig4_7")
    return paths


def run_case(
    case: str, setup: Setup, params: dict, model: str, seed: int, out_dir: str | Path,
    progress: bool = False, factory: ModelFactory | None = None,
    reference: pd.DataFrame | None = None,
) -> CaseResult:
    """Run one case of §4.3 and store its tables, metrics and figures in ``out_dir``."""
    if case not in CASES:
        raise ValueError(f"unknown chapter 4 case {case!r}; known: {tuple(CASES)}")
    result = CASES[case](setup, params, model=model, seed=seed, progress=progress,
                         factory=factory)
    write_case(result, out_dir)
    write_figures(result, params, out_dir, reference)
    return result
