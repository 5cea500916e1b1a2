"""Seeded data sets as files: named sets of arrays drawn from one seed for one stage, with a
header saying what they were drawn for (the stream, the seed, the stage's sizes and ranges,
the robot), so that a job reading a file left from another config fails with an error naming
it. Chapter 4's XCSF data (:mod:`redlearn.experiments.ch4.xcsf_data`) and chapter 6's states
(:mod:`redlearn.experiments.ch6.data`) are written and read through it, each in its own
format (the tagged npz of :mod:`redlearn.tagged_npz`).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from redlearn import tagged_npz
from redlearn.robots.planar_arm import PlanarArm


def as_json(obj: Any) -> Any:
    """A JSON value as the header holds it (tuples become lists, numpy floats floats)."""
    return json.loads(json.dumps(obj, default=float))


def robot_of(arm: PlanarArm | dict[str, Any]) -> dict[str, Any]:
    """The robot a stream was drawn for (an arm, or a config's ``robot`` section)."""
    get = arm.get if isinstance(arm, dict) else lambda k: getattr(arm, k)
    return as_json({"lengths": [float(v) for v in get("lengths")],
                    "masses": [float(v) for v in get("masses")],
                    "gravity": float(get("gravity"))})


@dataclass
class SeededData:
    """One stream of one seed (module docstring): set name -> array name -> array, and what
    it was drawn for (``spec``, the sizes and ranges of its stage; ``robot``)."""

    stream: str
    seed: int
    sets: dict[str, dict[str, np.ndarray]] = field(default_factory=dict)
    spec: dict[str, Any] = field(default_factory=dict)
    robot: dict[str, Any] = field(default_factory=dict)
    source: str = "(in memory)"

    def arrays(self, name: str, keys: tuple[str, ...] = ()) -> dict[str, np.ndarray]:
        """Set ``name``, which must hold ``keys``."""
        if name not in self.sets:
            raise ValueError(f"{self.source}: no set {name!r} in the {self.stream!r} stream "
                             f"(it has {sorted(self.sets)})")
        d = self.sets[name]
        missing = [k for k in keys if k not in d]
        if missing:
            raise ValueError(f"{self.source}: set {name!r} lacks {missing}")
        return d

    def states(self, name: str, n: int, dof: int) -> tuple[np.ndarray, np.ndarray]:
        """The inputs [q, q̇, q̈] (n, 3·dof) and torques (n, dof) of set ``name``: exactly n of
        a ``dof``-joint arm, or an error naming the file (it was written for another config)."""
        d = self.arrays(name, ("X", "T"))
        X, T = d["X"], d["T"]
        if X.shape != (int(n), 3 * int(dof)) or T.shape != (int(n), int(dof)):
            raise ValueError(
                f"{self.source}: {n} states of a {dof}-joint arm asked from set {name!r}, it "
                f"holds X {X.shape} and T {T.shape}; rerun the rule that writes it")
        return X, T

    def configurations(self, name: str, n: int, dof: int, frames: tuple[str, ...]
                       ) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        """Set ``name``'s n configurations ``q`` (n, dof) and the positions ``x_<frame>``
        (n, 2) of each frame."""
        d = self.arrays(name, ("q", *(f"x_{f}" for f in frames)))
        Q = d["q"]
        positions = {f: d[f"x_{f}"] for f in frames}
        if Q.shape != (int(n), int(dof)) or any(x.shape != (int(n), 2)
                                                for x in positions.values()):
            raise ValueError(
                f"{self.source}: {n} configurations of a {dof}-joint arm asked from set "
                f"{name!r}, it holds q {Q.shape}; rerun the rule that writes it")
        return Q, positions


def save(data: SeededData, path: str | Path, fmt: str, version: int) -> None:
    """Write ``data`` as a ``fmt`` file of format ``version``."""
    arrays = {f"{s}.{k}": v for s, d in data.sets.items() for k, v in d.items()}
    meta = {"seed": data.seed, "stream": data.stream, "spec": data.spec, "robot": data.robot,
            "sets": {s: sorted(d) for s, d in data.sets.items()}}
    tagged_npz.write(path, fmt, version, meta, arrays)


def load(path: str | Path, fmt: str, version: int, stream: str | None = None, *,
         seed: int | None = None, spec: dict[str, Any] | None = None,
         robot: dict[str, Any] | None = None) -> SeededData:
    """Read a ``fmt`` file of :func:`save`. Each of ``stream``, ``seed``, ``spec`` and
    ``robot`` that is given must be what the file was drawn for (a job passes its own: a file
    left from another config fails here, even when Snakemake was told not to rerun on a
    changed parameter)."""
    header, a = tagged_npz.read(path, fmt, version, f"{fmt} data file")
    try:
        data = SeededData(str(header["stream"]), int(header["seed"]), spec=header["spec"],
                          robot=header["robot"], source=str(path))
        sets = dict(header["sets"])
    except (KeyError, TypeError, ValueError) as exc:
        raise ValueError(f"{path}: malformed {fmt} header ({exc!r})") from exc
    expected = {"stream": stream, "seed": None if seed is None else int(seed),
                "spec": None if spec is None else as_json(spec),
                "robot": None if robot is None else robot_of(dict(robot))}
    for key, want in expected.items():
        have = getattr(data, key)
        if want is not None and have != want:
            raise ValueError(f"{path}: drawn for {key} {have!r}, this job's is {want!r}; rerun "
                             f"the rule that writes it")
    for s, names in sets.items():
        try:
            data.sets[s] = {k: a[f"{s}.{k}"] for k in names}
        except KeyError as exc:
            raise ValueError(f"{path}: {fmt} data file lacks {exc}") from exc
    return data
