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

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from redlearn import tagged_npz
from redlearn.experiments import ch6_id, ch6_joint, ch6_perturb, ch6_tasks
from redlearn.experiments.ch4 import Setup
from redlearn.robots.analytic import AnalyticArm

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


@dataclass
class StatesData:
    """One stream of one seed (module docstring): set name -> array name -> array."""

    stream: str
    seed: int
    sets: dict[str, dict[str, np.ndarray]] = field(default_factory=dict)
    source: str = "(in memory)"

    def arrays(self, name: str) -> dict[str, np.ndarray]:
        if name not in self.sets:
            raise KeyError(f"{self.source}: no set {name!r} in the {self.stream!r} stream "
                           f"(it has {sorted(self.sets)})")
        return self.sets[name]

    def states(self, name: str, n: int, dof: int) -> tuple[np.ndarray, np.ndarray]:
        """The inputs [q, q̇, q̈] (n, 3·dof) and torques (n, dof) of set ``name``: exactly n of
        a ``dof``-joint arm, or an error naming the file (it was written for another config)."""
        d = self.arrays(name)
        X, T = d["X"], d["T"]
        if X.shape != (int(n), 3 * int(dof)) or T.shape != (int(n), int(dof)):
            raise ValueError(
                f"{self.source}: {n} states of a {dof}-joint arm asked from set {name!r}, it "
                f"holds X {X.shape} and T {T.shape}; rerun the rule that writes it (ch6_data)")
        return X, T


def _stream(stream: str, seed: int, **sets: dict[str, np.ndarray]) -> StatesData:
    return StatesData(stream, int(seed), dict(sets))


def make_states(stream: str, setup: Setup, spec: dict[str, Any], seed: int) -> StatesData:
    """Seed k's ``stream`` for the configuration ``spec`` (what the rule ``ch6_data`` passes:
    the sizes and ranges of the stage that reads it)."""
    if stream not in STREAMS:
        raise ValueError(f"unknown chapter 6 stream {stream!r}; expected one of "
                         f"{tuple(STREAMS)}")
    if stream in ("perturb", "perturb_task"):
        analytic = AnalyticArm(ch6_perturb.two_link_arm(setup))
        params = dict(spec["perturbation"])
        n = int(params["bootstrap_samples"])
        if stream == "perturb":
            X, T = ch6_perturb.bootstrap_states(analytic, dict(spec["bootstrap"]), n, seed)
        else:
            X, T = ch6_perturb.task_region_states(analytic, params, params["task_reading"], n,
                                                  seed)
        return _stream(stream, seed, train={"X": X, "T": T})
    analytic = AnalyticArm(setup.arm())
    qd_max, qdd_max = float(spec["qd_max"]), float(spec["qdd_max"])
    if stream == "id":
        (X, T), (Xt, Tt) = ch6_id.trial_states(analytic, seed, int(spec["n_samples"]),
                                               int(spec["n_test"]), qd_max, qdd_max)
        return _stream(stream, seed, train={"X": X, "T": T}, test={"X": Xt, "T": Tt})
    if stream == "tasks":
        X, T = ch6_tasks.bootstrap_states(analytic, int(spec["n_samples"]), qd_max, qdd_max,
                                          seed)
        return _stream(stream, seed, train={"X": X, "T": T})
    Q, positions, X, T = ch6_joint.bootstrap_data(analytic, int(spec["kin_samples"]),
                                                  int(spec["id_samples"]), qd_max, qdd_max,
                                                  seed)
    kin = {"q": Q, **{f"x_{f}": x for f, x in positions.items()}}
    return _stream(stream, seed, train={"X": X, "T": T}, kin=kin)


def save_states(data: StatesData, path: str | Path) -> None:
    arrays = {f"{s}.{k}": v for s, d in data.sets.items() for k, v in d.items()}
    meta = {"seed": data.seed, "stream": data.stream,
            "sets": {s: sorted(d) for s, d in data.sets.items()}}
    tagged_npz.write(path, FORMAT, FORMAT_VERSION, meta, arrays)


def load_states(path: str | Path, stream: str | None = None) -> StatesData:
    """Read a file of :func:`save_states`; with ``stream``, it must hold that stream."""
    header, a = tagged_npz.read(path, FORMAT, FORMAT_VERSION, f"{FORMAT} data file")
    if stream is not None and header["stream"] != stream:
        raise ValueError(f"{path}: holds the {header['stream']!r} stream, {stream!r} expected")
    data = StatesData(str(header["stream"]), int(header["seed"]), source=str(path))
    for s, names in header["sets"].items():
        try:
            data.sets[s] = {k: a[f"{s}.{k}"] for k in names}
        except KeyError as exc:
            raise ValueError(f"{path}: {FORMAT} data file lacks {exc}") from exc
    return data
