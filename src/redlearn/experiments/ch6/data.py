"""The random states of chapter 6 as files, ``data/<profile>/ch6/<stream>/seed<k>.npz``: the
i.i.d. states (q, q̇, q̈) each inverse-dynamics bootstrap learns, labelled by the analytic
inverse dynamics (RNEA, Eq. 1.17), as inputs ``X`` = [q, q̇, q̈] and torques ``T``:

* ``id``: Fig 6.1's bootstrap (set ``train``) and its held-out states (set ``test``);
* ``tasks``: Fig 6.2-6.4's bootstrap of the LWPR ID before its refinement;
* ``joint``: §6.3's short bootstraps, the LWPR ID's states (``train``) and the kinematics'
  random configurations with the positions of the end-effector and the wrist (``kin``);
* ``perturb``: Fig 6.7-6.8's bootstrap of the 2-DOF arm, read by LWPR and XCSF alike;
* ``perturb_task``: the ``lwpr_task`` reading's bootstrap (states where the task will go).

Each stream is drawn by the function its experiment module has always used, from the same
seeded generator, so a job fed from the file learns what it learnt from the states it drew
itself. A reader asks for exactly the number of samples it was written for (a stream drawn q,
then q̇, then q̈ is not a prefix of a longer one). Written by the rule ``ch6_data``; read with
:func:`load_states`.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from redlearn.experiments.ch6 import states as ch6_states
from redlearn.experiments.common import seeded_data
from redlearn.experiments.common.seeded_data import SeededData, as_json, robot_of
from redlearn.robots.analytic import AnalyticArm
from redlearn.robots.planar_arm import PlanarArm

FORMAT = "redlearn.data.ch6_states"
FORMAT_VERSION = 1
#: stream -> the sets its file holds
STREAMS: dict[str, tuple[str, ...]] = {
    "id": ("train", "test"),
    "tasks": ("train",),
    "joint": ("train", "kin"),
    "perturb": ("train",),
    "perturb_task": ("train",),
}


#: one stream of one seed (set name -> array name -> array; ``spec``, ``robot``)
StatesData = SeededData


def _stream(stream: str, seed: int, spec: dict[str, Any], arm: PlanarArm,
            **sets: dict[str, np.ndarray]) -> StatesData:
    return StatesData(stream, int(seed), dict(sets), as_json(spec), robot_of(arm))


def make_states(stream: str, arm: PlanarArm, spec: dict[str, Any], seed: int) -> StatesData:
    """Seed k's ``stream`` for the chapter 4 arm ``arm`` (the perturbation streams: its first
    two links, §6.2) and the configuration ``spec`` (what the rule ``ch6_data`` passes: the
    sizes and ranges of the stage that reads it)."""
    if stream not in STREAMS:
        raise ValueError(f"unknown chapter 6 stream {stream!r}; expected one of "
                         f"{tuple(STREAMS)}")
    if stream in ("perturb", "perturb_task"):
        analytic = AnalyticArm(arm.two_link())
        params = dict(spec["perturbation"])
        n = int(params["bootstrap_samples"])
        if stream == "perturb":
            X, T = ch6_states.perturb_bootstrap(analytic, dict(spec["bootstrap"]), n, seed)
        else:
            from redlearn.experiments.ch6 import perturb as ch6_perturb  # its IK: the loop

            X, T = ch6_perturb.task_region_states(analytic, params, params["task_reading"], n,
                                                  seed)
        return _stream(stream, seed, spec, arm, train={"X": X, "T": T})
    analytic = AnalyticArm(arm)
    qd_max, qdd_max = float(spec["qd_max"]), float(spec["qdd_max"])
    if stream == "id":
        (X, T), (Xt, Tt) = ch6_states.trial_states(analytic, seed, int(spec["n_samples"]),
                                               int(spec["n_test"]), qd_max, qdd_max)
        return _stream(stream, seed, spec, arm, train={"X": X, "T": T},
                       test={"X": Xt, "T": Tt})
    if stream == "tasks":
        X, T = ch6_states.tasks_bootstrap(analytic, int(spec["n_samples"]), qd_max, qdd_max,
                                          seed)
        return _stream(stream, seed, spec, arm, train={"X": X, "T": T})
    Q, positions, X, T = ch6_states.joint_bootstrap(analytic, int(spec["kin_samples"]),
                                                  int(spec["id_samples"]), qd_max, qdd_max,
                                                  seed)
    kin = {"q": Q, **{f"x_{f}": x for f, x in positions.items()}}
    return _stream(stream, seed, spec, arm, train={"X": X, "T": T}, kin=kin)


def save_states(data: StatesData, path: str | Path) -> None:
    seeded_data.save(data, path, FORMAT, FORMAT_VERSION)


def load_states(path: str | Path, stream: str | None = None, *, seed: int | None = None,
                spec: dict[str, Any] | None = None, robot: dict[str, Any] | None = None
                ) -> StatesData:
    """Read a file of :func:`save_states` (:func:`redlearn.experiments.common.seeded_data.load`:
    each of ``stream``, ``seed``, ``spec``, ``robot`` given must be the file's)."""
    return seeded_data.load(path, FORMAT, FORMAT_VERSION, stream, seed=seed, spec=spec,
                            robot=robot)
