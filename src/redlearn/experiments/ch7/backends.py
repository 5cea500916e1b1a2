"""The chapter 7 experiments on PyBullet (issue 28 §2): the goal pairs, the numpad and the
circle on the ``simulator`` backend, and on ``robot`` for the 10-joint body.

One job: a (experiment, backend, body, learner, exploration, seed). The models are learnt as
in the scaling run to its largest budget (the same models), learning is off, and the experiment
runs on :class:`~redlearn.experiments.ch7.plants.PyBulletPlant` instead of the kinematic loop:

* ``reach``: the held-out goal pairs of the scaling test (the same ones, ``test_seed``), each
  from the middle of the joint ranges after the backend's ``settle`` s held still (the robot
  sags into its controllers; the simulator's motors hold the start); each hand's final distance
  to its goal at the true joints; ``saturated_fraction``: the share of physics substeps in which
  a motor's torque hit its limit;
* ``numpad`` and ``circle``: :mod:`redlearn.experiments.ch7.board`'s, the board a contact
  surface for the left fingertip's sphere (chapter 5's), the scores on the measured positions
  as chapter 5's (``robot``: the encoders through the model).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from redlearn.experiments.ch7.plants import PyBulletPlant
from redlearn.robots.icub_body import GAZE, ICubBody

EXPERIMENTS = ("reach", "numpad", "circle")
REACH_UNITS = {"median_error_m": "m", "p90_error_m": "m", "reached_fraction": "",
               "saturated_fraction": "", "median_gaze_error_rad": "rad"}


def backend_run(experiment: str, backend: str, run, settings: dict[str, Any]
                ) -> tuple[pd.DataFrame, dict[str, dict[str, Any]]]:
    """One job (module docstring): ``run`` a :class:`~redlearn.experiments.ch7.scaling.
    ScalingRun` (body, learner, exploration, seed, the test's goals and reach settings),
    ``settings`` :func:`~redlearn.experiments.ch7.scaling_settings.backend_settings`'s. Returns
    the series (``reach``: one row per goal pair and hand; the board: the loop's) and the
    per-run metrics ``ch7.<backend>.<experiment>_dof<joints>.<model>.<score>``."""
    from redlearn.experiments.ch7.board import EXPERIMENTS as BOARD
    from redlearn.experiments.ch7.board import BoardLoop
    from redlearn.experiments.ch7.scaling import explore, make_models
    from redlearn.experiments.ch7.scaling_settings import ANALYTIC, model_name
    from redlearn.experiments.common.board import make_board

    if experiment not in EXPERIMENTS:
        raise ValueError(f"unknown experiment {experiment!r}; expected one of {EXPERIMENTS}")
    body = ICubBody(run.dof)
    models = make_models(body, run)
    if run.learner != ANALYTIC:
        explore(body, models, run, np.random.default_rng(run.seed))
    fns = {t: m.jacobian for t, m in models.items()}
    params = dict(settings["backends"][backend])
    settle = float(params.pop("settle"))
    if experiment == "reach":
        ts, scores = _reach(body, fns, run, backend, params, settle)
        units = REACH_UNITS
    else:
        ch5 = settings["ch5"]
        tip = float(ch5["tip_radius"])
        board = make_board(ch5["board"], tip)
        loop = BoardLoop(**settings["loop"])

        def plant(q0: np.ndarray) -> PyBulletPlant:
            return PyBulletPlant(body, backend, params, loop.dt, q0, settle, board, tip)

        fn, units = BOARD[experiment]
        ts, scores = fn(body, fns, ch5, loop, plant)
    model = model_name(run.learner, run.exploration)
    case = f"{backend}.{experiment}_dof{run.dof}"
    return ts, {f"ch7.{case}.{model}.{k}": {"value": float(v), "unit": units[k]}
                for k, v in scores.items()}


def _reach(body: ICubBody, fns, run, backend: str, params: dict[str, Any], settle: float
           ) -> tuple[pd.DataFrame, dict[str, float]]:
    """The held-out goal pairs on the backend: the per-goal rows and the scores."""
    from redlearn.experiments.ch7.reach import goal_pairs, reach
    from redlearn.experiments.ch7.scaling import hand_error_scores

    goals, _ = goal_pairs(body, np.random.default_rng(run.test_seed), run.n_goals)
    q0 = 0.5 * (body.lower + body.upper)
    rows, saturated = [], []
    for i, g in enumerate(goals):
        with PyBulletPlant(body, backend, params, run.reach.dt, q0, settle) as plant:
            final = reach(body, fns, g, q0, run.reach, plant=plant)
            saturated.append(plant.saturated_fraction)
        rows += [{"goal": i, "task": t, "error": e} for t, e in final.items()]
    ts = pd.DataFrame(rows, columns=["goal", "task", "error"])
    hands = ts[ts.task != GAZE].error.to_numpy()
    gaze = ts[ts.task == GAZE].error.to_numpy()
    return ts, {**hand_error_scores(hands),
                "saturated_fraction": float(np.mean(saturated)),
                "median_gaze_error_rad": float(np.median(gaze)) if gaze.size else np.nan}


def backend_from_config(experiment: str, backend: str, dof: int, learner: str,
                        exploration: str, seed: int, settings: dict[str, Any]
                        ) -> tuple[pd.DataFrame, dict[str, dict]]:
    """One job of the ``ch7`` stage's backend experiments, from
    :func:`redlearn.experiments.ch7.scaling_settings.backend_settings`."""
    from redlearn.experiments.ch7.exploration import BabblingSettings
    from redlearn.experiments.ch7.reach import ReachSettings
    from redlearn.experiments.ch7.scaling import ScalingRun

    cfg = settings["run"]
    run = ScalingRun(dof=int(dof), learner=learner, exploration=exploration, seed=int(seed),
                     budgets=tuple(int(b) for b in cfg.get("budgets", ())),
                     params=dict(cfg.get("params", {})),
                     babbling=BabblingSettings(**cfg.get("babbling", {})),
                     n_goals=int(settings["n_goals"]), test_seed=int(settings["test_seed"]),
                     reach=ReachSettings(**settings["reach"]))
    return backend_run(experiment, backend, run, settings)


def backends_figure(series: list[str], board: dict[str, Any], stem) -> list:
    """``stem.png/pdf``: the reach's median hand error per seed on each backend and body (log
    scale, one marker per model), and the left hand's path in the board plane of the numpad
    and the circle on each backend (the first seed of each model). ``series``: the jobs'
    ``backends/<backend>/<experiment>_dof<d>/<learner>_<exploration>/seed<k>/timeseries.
    parquet``."""
    from pathlib import Path

    from redlearn.experiments.ch7.scaling_settings import model_name
    from redlearn.experiments.common.board import key_positions
    from redlearn.experiments.common.plotting import plt, save_figure

    jobs = []
    for path in series:
        parts = Path(path).parts
        experiment, dof = parts[-4].split("_dof")
        learner, exploration = parts[-3].rsplit("_", 1)
        jobs.append({"path": path, "backend": parts[-5], "experiment": experiment,
                     "dof": int(dof), "model": model_name(learner, exploration),
                     "seed": int(parts[-2].removeprefix("seed"))})
    table = pd.DataFrame(jobs)
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.6))
    ax = axes[0]
    reach_jobs = table[table.experiment == "reach"]
    groups = sorted({(r.backend, r.dof) for r in reach_jobs.itertuples()})
    models = sorted(set(table.model))
    for m_i, model in enumerate(models):
        xs, ys = [], []
        for g_i, (backend, dof) in enumerate(groups):
            sel = reach_jobs[(reach_jobs.backend == backend) & (reach_jobs.dof == dof)
                             & (reach_jobs.model == model)]
            for r in sel.itertuples():
                ts = pd.read_parquet(r.path)
                xs.append(g_i + 0.15 * (m_i - (len(models) - 1) / 2))
                ys.append(float(np.median(ts[ts.task != GAZE].error)))
        ax.plot(xs, ys, "o", ms=5, color=f"C{m_i}", label=model)
    ax.axhline(0.01, color="0.5", ls=":", lw=0.8)
    ax.set(xticks=range(len(groups)), xticklabels=[f"{b}\n{d} joints" for b, d in groups],
           yscale="log", ylabel="median hand error at the end (m)",
           title="reach: held-out goal pairs, each seed")
    ax.legend(fontsize=7)
    for ax, experiment in zip(axes[1:], ("numpad", "circle"), strict=True):
        sel = table[(table.experiment == experiment)]
        if experiment == "numpad":
            for k, pos in key_positions(board).items():
                ax.plot(pos[1], pos[2], "s", color="0.85", ms=14)
                ax.annotate(str(k), (pos[1], pos[2]), ha="center", va="center", fontsize=8)
        first = sel[sel.seed == sel.groupby(["backend", "dof", "model"]).seed.transform("min")]
        for r in first.itertuples():
            ts = pd.read_parquet(r.path)
            ax.plot(ts.left_hand_true_y, ts.left_hand_true_z, lw=0.9,
                    color=f"C{models.index(r.model)}",
                    ls="-" if r.backend == "simulator" else "--",
                    label=f"{r.model}, {r.backend} ({r.dof} joints)")
        if experiment == "circle" and len(first):
            ts = pd.read_parquet(first.iloc[0].path)
            ax.plot(ts.left_hand_goal_y, ts.left_hand_goal_z, "k:", lw=0.8, label="reference")
        ax.set(xlabel="root_link y (m)", ylabel="z (m)", aspect="equal",
               title=f"{experiment}: the left hand's true path")
        if len(first):
            ax.legend(fontsize=6)
    fig.suptitle("chapter 7's experiments on PyBullet's simulator and robot backends, learnt "
                 "models, learning off")
    return save_figure(fig, stem)
