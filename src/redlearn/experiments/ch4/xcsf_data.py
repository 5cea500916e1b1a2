"""Chapter 4's XCSF data as files, ``data/<profile>/ch4/xcsf/<stream>/seed<k>.npz``: the
held-out evaluation set of Fig 4.8 (``eval``: q ~ U[0, 2π]³, q̇ ~ U[−1, 1]³, ν = J(q) q̇ and
J(q) of the end-effector, from the seed's generator [seed, 2]) and the i.i.d. samples of the
``xcsf_iid`` run (``iid``: z = q, x = q̇, ν, generator [seed, 4]), each drawn by the function
the runs of :mod:`redlearn.experiments.ch4.xcsf` have always used, so the reaching run and the
i.i.d. run read the same held-out set and learn what they learnt from samples drawn in their
jobs. Written by the rule ``ch4_xcsf_data``; read with :func:`load_xcsf_data` (the header
checks the seed, the sizes and the robot, :mod:`redlearn.experiments.common.seeded_data`). The draws
are here, not in :mod:`redlearn.experiments.ch4.xcsf` (which imports them), so that the rule's
jobs import neither the learners nor the control loop.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from redlearn.experiments.common import seeded_data
from redlearn.experiments.common.sampling import TWO_PI
from redlearn.experiments.common.seeded_data import SeededData, as_json, robot_of
from redlearn.robots.analytic import AnalyticArm
from redlearn.robots.planar_arm import PlanarArm

FORMAT = "redlearn.data.ch4_xcsf"
FORMAT_VERSION = 1
#: stream -> its set: the evaluation set, the i.i.d. run's samples
STREAMS = {"eval": ("q", "qd", "v", "J"), "iid": ("z", "x", "v")}
DOF = 3


def evaluation_set(
    analytic: AnalyticArm, n: int, seed: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Held-out q ~ U[0, 2π]³, q̇ ~ U[−1, 1]³, ν = J(q) q̇ and J(q) of the end-effector (the
    protocol of SPEC.md's Java measurements)."""
    rng = np.random.default_rng([int(seed), 2])
    Q = rng.uniform(0.0, TWO_PI, (n, DOF))
    Qd = rng.uniform(-1.0, 1.0, (n, DOF))
    J = np.array([analytic.jacobian(q, "ee") for q in Q])
    return Q, Qd, np.einsum("tij,tj->ti", J, Qd), J


def _chunks(n_iter: int, every: int) -> list[int]:
    """The sizes of the i.i.d. stream's blocks: up to each evaluation, then to the end."""
    out, done = [], 0
    while done < n_iter:
        n = min(every - done % every, n_iter - done)
        out.append(n)
        done += n
    return out


def iid_stream(analytic: AnalyticArm, n_iter: int, every: int, qdot_max: float, seed: int
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The ``xcsf_iid`` run's samples (z = q, x = q̇, ν = J(q) q̇), drawn block by block as
    :func:`redlearn.experiments.ch4.xcsf.run_iid` learns them, from the seed's stream
    [seed, 4] (not the evaluation set's [seed, 2]); :func:`make_xcsf_data` writes them to a
    file."""
    rng = np.random.default_rng([int(seed), 4])
    Z, X, N = [], [], []
    for n in _chunks(int(n_iter), int(every)):
        Zs = rng.uniform(0.0, TWO_PI, (n, DOF))
        Xs = rng.uniform(-qdot_max, qdot_max, (n, DOF))
        Js = np.array([analytic.jacobian(q, "ee") for q in Zs])
        Z.append(Zs)
        X.append(Xs)
        N.append(np.einsum("tij,tj->ti", Js, Xs))
    empty = np.empty((0, DOF))
    return tuple(np.concatenate(a) if a else empty for a in (Z, X, N))


def make_xcsf_data(stream: str, arm: PlanarArm, spec: dict[str, Any], seed: int
                   ) -> SeededData:
    """Seed k's evaluation set (``eval``: ``spec["n_eval"]`` points) or i.i.d. stream
    (``iid``: ``iterations`` samples in blocks of ``eval_every``, q̇ within ``qdot_max``),
    in a set named like the stream."""
    analytic = AnalyticArm(arm)
    if stream == "eval":
        arrays = evaluation_set(analytic, int(spec["n_eval"]), seed)
    elif stream == "iid":
        arrays = iid_stream(analytic, int(spec["iterations"]), int(spec["eval_every"]),
                            float(spec["qdot_max"]), seed)
    else:
        raise ValueError(f"unknown chapter 4 XCSF stream {stream!r}; expected one of "
                         f"{tuple(STREAMS)}")
    return SeededData(stream, int(seed), {stream: dict(zip(STREAMS[stream], arrays,
                                                            strict=True))},
                      as_json(spec), robot_of(arm))


def save_xcsf_data(data: SeededData, path: str | Path) -> None:
    seeded_data.save(data, path, FORMAT, FORMAT_VERSION)


def load_xcsf_data(path: str | Path, stream: str, *, seed: int | None = None,
                   spec: dict[str, Any] | None = None, robot: dict[str, Any] | None = None
                   ) -> SeededData:
    """Read a file of :func:`save_xcsf_data` holding ``stream``; each of ``seed``, ``spec``,
    ``robot`` given must be the file's."""
    return seeded_data.load(path, FORMAT, FORMAT_VERSION, stream, seed=seed, spec=spec,
                            robot=robot)
