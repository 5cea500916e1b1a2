"""Chapter 5's numpad and circle on the bigger bodies (issue 28 §2), with the learnt models.

* The numpad (§5.3.1): the left hand presses chapter 5's keys (its board, sequence 1-5-9-3 and
  press tolerance) on the 17-joint body while the right hand holds where it started: the left
  hand's task first, then the right hand's, then the posture.
* The circle (§5.3.2): the left hand draws chapter 5's 2 rad/s circle on the board on the
  10-joint body, the torso free (its joints are the task's as much as the arm's).

Both as chapter 5 commands them, ν* = K_p (ξ† − ξ) for the hands, through the k-task projection
of the learnt Jacobians (learning off), and scored with chapter 5's scores (keys pressed, the
movements' deviation from straight lines; roundness, in-plane and depth errors). By default the
loop is kinematic, as the reach test's (:mod:`redlearn.experiments.ch7.reach`): the joints
follow the commanded velocities (clipped to a speed bound and the joint limits), there is no
contact with the board and the measured positions are the true ones; on this loop the models
are tested, not a dynamics or a backend. Given a PyBullet plant
(:mod:`redlearn.experiments.ch7.backends`), the board is a contact surface and the scores read
the measured positions, as chapter 5's. The start: chapter 5's initial posture on the left
arm's first four joints, every other joint at 0 (chapter 5's arm is this body with them locked
at 0).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from redlearn.control.linalg import DEFAULT_TOL, prioritized_stack
from redlearn.control.task_controllers import circle_reference
from redlearn.experiments.ch7.plants import KinematicPlant, PyBulletPlant
from redlearn.experiments.ch7.reach import JacobianModel, hand_columns
from redlearn.experiments.common.board import (
    CIRCLE_UNITS,
    KeySequence,
    circle_scores,
    key_positions,
    segment_deviation,
)
from redlearn.robots.icub_body import CHAINS, ICubBody

Goal = Callable[[np.ndarray, float], np.ndarray]
"""A hand's goal source: the goal (3) from the hand's measured position and the time."""


@dataclass(frozen=True)
class BoardLoop:
    """The loop's settings: time step (s), joint speed bound (rad/s), posture gain (1/s)."""

    dt: float = 0.01
    max_speed: float = 2.0
    posture_gain: float = 0.5


def start_posture(body: ICubBody, arm_deg) -> np.ndarray:
    """Chapter 5's initial posture (degrees, the left arm's first four joints), every other
    joint at 0 (clipped to the limits)."""
    q = np.zeros(body.n)
    for name, deg in zip(CHAINS["left_arm"][:4], arm_deg, strict=True):
        q[body.joints.index(name)] = np.deg2rad(float(deg))
    return np.clip(q, body.lower, body.upper)


def track(body: ICubBody, models: Mapping[str, JacobianModel], goals: Mapping[str, Goal],
          q0: np.ndarray, kp: float, duration: float, loop: BoardLoop = BoardLoop(),
          plant: PyBulletPlant | None = None) -> pd.DataFrame:
    """Drive the hands of ``goals`` (in priority order) to their goals, ν = K_p (ξ† − ξ), then
    the posture (the middle of the joint ranges); one row per step: t, each hand's measured
    position (``<hand>_x``, ...) and goal (``<hand>_goal_x``, ...). On a PyBullet ``plant``
    (started where it is), also each hand's true position (``<hand>_true_x``, ...) and the
    left fingertip's contact force with the board (``contact_force``, N)."""
    hands = list(goals)
    cols = {h: hand_columns(body, h) for h in hands}
    mid = 0.5 * (body.lower + body.upper)
    dims = np.array([3] * len(hands) + [body.n])
    J = np.zeros((dims.sum(), body.n))
    J[3 * len(hands):] = np.eye(body.n)
    nu = np.empty(dims.sum())
    kinematic = KinematicPlant(body, q0, loop.dt) if plant is None else None
    rows = []
    for k in range(int(round(duration / loop.dt))):
        t = k * loop.dt
        q = kinematic.measured() if plant is None else plant.measured()
        row = [t]
        for i, h in enumerate(hands):
            x = body.position(q, h)
            g = np.asarray(goals[h](x, t), dtype=float)
            J[3 * i:3 * i + 3, cols[h]] = models[h](q[cols[h]])
            nu[3 * i:3 * i + 3] = kp * (g - x)
            row += [*x, *g]
        if plant is not None:
            q_true = plant.true()
            row += [v for h in hands for v in body.position(q_true, h)]
            row.append(plant.contact_force())
        rows.append(row)
        nu[3 * len(hands):] = loop.posture_gain * (mid - q)
        # tolerance and damping passed: numba's dispatch of omitted defaults costs ~30 µs
        qd = np.clip(prioritized_stack(J, nu, dims, DEFAULT_TOL, 0.0), -loop.max_speed,
                     loop.max_speed)
        (kinematic if plant is None else plant).step(qd)
    names = ["t"] + [f"{h}_{c}" for h in hands for c in ("x", "y", "z", "goal_x", "goal_y",
                                                           "goal_z")]
    if plant is not None:
        names += [f"{h}_true_{c}" for h in hands for c in "xyz"] + ["contact_force"]
    return pd.DataFrame(rows, columns=names)


PlantFactory = Callable[[np.ndarray], PyBulletPlant]
"""Makes the PyBullet plant of an experiment, started at rest at the given posture."""


def _track(body, models, goals, q0, kp, duration, loop, plant: PlantFactory | None):
    """:func:`track` on the kinematic loop, or on the plant ``plant(q0)`` makes."""
    if plant is None:
        return track(body, models, goals, q0, kp, duration, loop)
    with plant(q0) as sim:
        return track(body, models, goals, q0, kp, duration, loop, sim)


def _left_hand_goals(body: ICubBody, q0: np.ndarray, left: Goal) -> dict[str, Goal]:
    """The left hand's goal source, then, if the body has the right hand, its start held."""
    goals: dict[str, Goal] = {"left_hand": left}
    if "right_hand" in body.points:
        hold = body.position(q0, "right_hand")
        goals["right_hand"] = lambda x, t: hold
    return goals


def _as_ch5(ts: pd.DataFrame, hand: str) -> pd.DataFrame:
    """A hand's series in chapter 5's columns (on the kinematic loop measured = true and no
    contact)."""
    out = pd.DataFrame({"t": ts.t})
    for c in ("x", "y", "z"):
        out[c] = ts[f"{hand}_{c}"]
        out[f"true_{c}"] = ts.get(f"{hand}_true_{c}", ts[f"{hand}_{c}"])
        out[f"goal_{c}"] = ts[f"{hand}_goal_{c}"]
    out["contact_force"] = ts.get("contact_force", 0.0)
    return out


def run_numpad(body: ICubBody, models: Mapping[str, JacobianModel], ch5: dict[str, Any],
               loop: BoardLoop = BoardLoop(), plant: PlantFactory | None = None
               ) -> tuple[pd.DataFrame, dict[str, float]]:
    """The numpad with the left hand while the right hand (if the body has it) holds its
    start; the series and the scores: keys pressed, the time of the last, the movements'
    largest and mean deviation from straight lines (m), the right hand's largest drift (m)."""
    numpad = ch5["numpad"]
    board = ch5["board"]
    q0 = start_posture(body, numpad["initial_posture_deg"])
    keys = KeySequence(key_positions(board), list(numpad["sequence"]), numpad["press_tol"],
                       board)
    goals = _left_hand_goals(body, q0, lambda x, t: keys.reference(x, t).position)
    ts = _track(body, models, goals, q0, float(numpad["kp"]), float(numpad["duration"]), loop,
                plant)
    pressed = keys.pressed
    dev = segment_deviation(_as_ch5(ts, "left_hand"), pressed, board)
    drift = (np.linalg.norm(ts[["right_hand_x", "right_hand_y", "right_hand_z"]].to_numpy()
                            - body.position(q0, "right_hand"), axis=1).max()
             if "right_hand" in goals else np.nan)
    done = len(pressed) == len(numpad["sequence"])
    return ts, {"keys_pressed": float(len(pressed)),
                "sequence_time": pressed[-1][0] if done else np.nan,
                "segment_deviation_max": max(dev) if dev else np.nan,
                "segment_deviation_mean": float(np.mean(dev)) if dev else np.nan,
                "right_hand_drift_max": float(drift)}


NUMPAD_UNITS = {"keys_pressed": "keys", "sequence_time": "s", "segment_deviation_max": "m",
                "segment_deviation_mean": "m", "right_hand_drift_max": "m"}


def run_circle(body: ICubBody, models: Mapping[str, JacobianModel], ch5: dict[str, Any],
               loop: BoardLoop = BoardLoop(), plant: PlantFactory | None = None
               ) -> tuple[pd.DataFrame, dict[str, float]]:
    """Chapter 5's circle with the left hand (the other tasks, if any, hold their start); the
    series and chapter 5's scores but the contact force (:data:`CIRCLE_SCORES`)."""
    circle, board = ch5["circle"], ch5["board"]
    q0 = start_posture(body, circle["initial_posture_deg"])
    centre = np.array([float(board["plane_x"]), *(float(v) for v in board["centre_yz"])])
    ref = circle_reference(centre, float(circle["radius"]), 2.0 * np.pi / float(circle["omega"]),
                           plane=(1, 2))
    goals = _left_hand_goals(body, q0, lambda x, t: ref.reference(x, t).position)
    ts = _track(body, models, goals, q0, float(circle["kp"]), float(circle["duration"]), loop,
                plant)
    scores = circle_scores(_as_ch5(ts, "left_hand"), {**circle, "board": board})
    return ts, {k: scores[k] for k in CIRCLE_SCORES}


CIRCLE_SCORES = ("radius_mean", "roundness", "radius_rms_dev", "plane_err_rms", "depth_err_rms",
                 "depth_err_max")
CIRCLE_UNITS_CH7 = {k: CIRCLE_UNITS[k] for k in CIRCLE_SCORES}


EXPERIMENTS = {"numpad": (run_numpad, NUMPAD_UNITS), "circle": (run_circle, CIRCLE_UNITS_CH7)}


def board_run(experiment: str, run, ch5: dict[str, Any], loop: BoardLoop = BoardLoop()
              ) -> tuple[pd.DataFrame, dict[str, dict[str, Any]]]:
    """One job: ``run``'s models (a :class:`~redlearn.experiments.ch7.scaling.ScalingRun`:
    body, learner, exploration, seed) learnt to its largest budget as in the scaling run (the
    same models), then the ``experiment`` (numpad or circle) with them, learning off; the
    series and the per-run metrics ``ch7.<experiment>.<learner>-<exploration>.<score>``."""
    from redlearn.experiments.ch7.scaling import explore, make_models
    from redlearn.experiments.ch7.scaling_settings import ANALYTIC, model_name

    if experiment not in EXPERIMENTS:
        raise ValueError(f"unknown experiment {experiment!r}; expected one of "
                         f"{sorted(EXPERIMENTS)}")
    body = ICubBody(run.dof)
    models = make_models(body, run)
    if run.learner != ANALYTIC:
        explore(body, models, run, np.random.default_rng(run.seed))
    fn, units = EXPERIMENTS[experiment]
    ts, scores = fn(body, {t: m.jacobian for t, m in models.items()}, ch5, loop)
    model = model_name(run.learner, run.exploration)
    return ts, {f"ch7.{experiment}.{model}.{k}": {"value": float(v), "unit": units[k]}
                for k, v in scores.items()}


def board_from_config(experiment: str, dof: int, learner: str, exploration: str, seed: int,
                      settings: dict[str, Any]) -> tuple[pd.DataFrame, dict[str, dict]]:
    """One job of the ``ch7`` stage's board experiments, from
    :func:`redlearn.experiments.ch7.scaling_settings.board_settings`."""
    from redlearn.experiments.ch7.exploration import BabblingSettings
    from redlearn.experiments.ch7.scaling import ScalingRun

    cfg = settings["run"]
    run = ScalingRun(dof=int(dof), learner=learner, exploration=exploration, seed=int(seed),
                     budgets=tuple(int(b) for b in cfg.get("budgets", ())),
                     params=dict(cfg.get("params", {})),
                     babbling=BabblingSettings(**cfg.get("babbling", {})))
    return board_run(experiment, run, settings["ch5"], BoardLoop(**settings["loop"]))


def board_figure(experiment: str, series: list[str], board: dict[str, Any], dof: int,
                 stem) -> list:
    """``stem.png/pdf``: the left hand's path in the board plane (x₀ along the board, z₀ up)
    of each run of ``series`` (``<experiment>/<learner>_<exploration>/seed<k>/timeseries.
    parquet``), over the keys (numpad) or the reference circle."""
    from pathlib import Path

    from redlearn.experiments.common.plotting import plt, save_figure

    fig, ax = plt.subplots(figsize=(5.5, 5))
    if experiment == "numpad":
        for k, p in key_positions(board).items():
            ax.plot(p[1], p[2], "s", color="0.8", ms=14)
            ax.annotate(str(k), (p[1], p[2]), ha="center", va="center", fontsize=8)
    for path in series:
        ts = pd.read_parquet(path)
        run = Path(path).parts[-3]
        ax.plot(ts.left_hand_y, ts.left_hand_z, lw=0.9, label=run.replace("_none", ""))
    if experiment == "circle":
        ts = pd.read_parquet(series[0])
        ax.plot(ts.left_hand_goal_y, ts.left_hand_goal_z, "k:", lw=0.8, label="reference")
    ax.set(xlabel="x₀: root_link y (m)", ylabel="z₀ (m)", aspect="equal",
           title=f"chapter 5's {experiment} with the left hand, {dof} joints, learnt models")
    ax.legend(fontsize=7)
    return save_figure(fig, stem)
