"""Chapter 4's XCSF data as files, ``data/<profile>/ch4/xcsf/<stream>/seed<k>.npz``: the
held-out evaluation set of Fig 4.8 (``eval``: q ~ U[0, 2π]³, q̇ ~ U[−1, 1]³, ν = J(q) q̇ and
J(q) of the end-effector, from the seed's generator [seed, 2]) and the i.i.d. samples of the
``xcsf_iid`` run (``iid``: z = q, x = q̇, ν, generator [seed, 4]), each drawn by the function
:mod:`redlearn.experiments.ch4_xcsf` has always used, so the reaching run and the i.i.d. run
read the same held-out set and learn what they learnt from samples drawn in their jobs. Written
by the rule ``ch4_xcsf_data``; read with :func:`load_xcsf_data` (the header checks the seed,
the sizes and the robot, :mod:`redlearn.experiments.seeded_data`).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from redlearn.experiments import ch4_xcsf, seeded_data
from redlearn.experiments.seeded_data import SeededData, as_json, robot_of
from redlearn.robots.analytic import AnalyticArm
from redlearn.robots.planar_arm import PlanarArm

FORMAT = "redlearn.data.ch4_xcsf"
FORMAT_VERSION = 1
#: stream -> its set: the evaluation set, the i.i.d. run's samples
STREAMS = {"eval": ("q", "qd", "v", "J"), "iid": ("z", "x", "v")}


def make_xcsf_data(stream: str, arm: PlanarArm, spec: dict[str, Any], seed: int
                   ) -> SeededData:
    """Seed k's evaluation set (``eval``: ``spec["n_eval"]`` points) or i.i.d. stream
    (``iid``: ``iterations`` samples in blocks of ``eval_every``, q̇ within ``qdot_max``),
    in a set named like the stream."""
    analytic = AnalyticArm(arm)
    if stream == "eval":
        arrays = ch4_xcsf.evaluation_set(analytic, int(spec["n_eval"]), seed)
    elif stream == "iid":
        arrays = ch4_xcsf.iid_stream(analytic, int(spec["iterations"]),
                                     int(spec["eval_every"]), float(spec["qdot_max"]), seed)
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
