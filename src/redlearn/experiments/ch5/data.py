"""The random data of chapter 5 as files, ``data/<profile>/ch5/init/seed<k>.npz``: for each
point of iCub's arm (fingertip, elbow), seed k's random configurations q (uniform within the
limits) with the point's position ξ (what LWPR learns, §5.2), the joint velocities q̇ and task
velocities ν = J q̇ XCSF learns from the same q, and the held-out test set (q, q̇, ξ, ν). The
init_D sweep, the LWPR bootstraps of every variant and XCSF's all read this one file, each the
first n samples it needs (the first n of a seed's stream do not depend on its length). Written
by the rule ``ch5_init_data``; read with :func:`load_icub_data`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from redlearn import tagged_npz
from redlearn.robots.icub import ICubArm

FORMAT = "redlearn.data.ch5_init"
FORMAT_VERSION = 1
POINTS = ("fingertip", "elbow")
#: test joint velocities, rad/s (only the direction matters for an NMSE; the scale is that of
#: the reaching motions)
QD_TEST = 1.0
ARRAYS = ("q", "x", "qd", "v", "q_test", "qd_test", "x_test", "v_test")


def train_rng(seed: int, point: str) -> np.random.Generator:
    """The generator of seed k's configurations of ``point`` (LWPR's and XCSF's)."""
    return np.random.default_rng([int(seed), 50, POINTS.index(point)])


def xcsf_qd_rng(seed: int, point: str) -> np.random.Generator:
    """The generator of the joint velocities XCSF learns with those configurations."""
    return np.random.default_rng([int(seed), 52, POINTS.index(point)])


def test_set(arm: ICubArm, point: str, n: int, seed: int
             ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Held-out (q, q̇, ξ, ν) of ``point``: q uniform within the limits, q̇ ~ U[-1, 1] rad/s."""
    rng = np.random.default_rng([int(seed), 51, POINTS.index(point)])
    Q = arm.random_configurations(rng, n)
    Qd = rng.uniform(-QD_TEST, QD_TEST, size=Q.shape)
    X, V = arm.positions_velocities(Q, Qd, point)
    return Q, Qd, X, V


@dataclass
class ICubData:
    """Seed k's data of each point (module docstring): point -> array name -> array."""

    seed: int
    points: dict[str, dict[str, np.ndarray]] = field(default_factory=dict)
    source: str = "(in memory)"

    def _get(self, point: str) -> dict[str, np.ndarray]:
        if point not in self.points:
            raise KeyError(f"{self.source}: no point {point!r} (it has {sorted(self.points)})")
        return self.points[point]

    def positions(self, point: str, n: int) -> tuple[np.ndarray, np.ndarray]:
        """The first n configurations and positions (LWPR's bootstrap)."""
        d = self._check(point, n)
        return d["q"][:n], d["x"][:n]

    def velocities(self, point: str, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The first n (q, q̇, ν) (XCSF's bootstrap)."""
        d = self._check(point, n)
        return d["q"][:n], d["qd"][:n], d["v"][:n]

    def test(self, point: str, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """The held-out (q, q̇, ξ, ν), exactly n of them (a test set is not a prefix: its q̇ are
        drawn after its q)."""
        d = self._get(point)
        if d["q_test"].shape[0] != n:
            raise ValueError(f"{self.source}: a test set of {n} asked, it holds "
                             f"{d['q_test'].shape[0]}")
        return d["q_test"], d["qd_test"], d["x_test"], d["v_test"]

    def _check(self, point: str, n: int) -> dict[str, np.ndarray]:
        d = self._get(point)
        if n > d["q"].shape[0]:
            raise ValueError(f"{self.source}: {n} samples of {point} asked, it holds "
                             f"{d['q'].shape[0]}; rerun the rule that writes it")
        return d


def make_icub_data(arm: ICubArm, seed: int, n_train: dict[str, int], n_test: int) -> ICubData:
    """Seed k's data: ``n_train[point]`` samples of each point and ``n_test`` test samples."""
    data = ICubData(int(seed))
    for point, n in n_train.items():
        Q = arm.random_configurations(train_rng(seed, point), int(n))
        Qd = xcsf_qd_rng(seed, point).uniform(-1.0, 1.0, size=Q.shape)
        X = arm.positions_batch(Q, point)  # LWPR's targets, as its bootstrap computes them
        V = arm.positions_velocities(Q, Qd, point)[1]  # XCSF's
        Qt, Qdt, Xt, Vt = test_set(arm, point, int(n_test), seed)
        data.points[point] = dict(zip(ARRAYS, (Q, X, Qd, V, Qt, Qdt, Xt, Vt), strict=True))
    return data


def save_icub_data(data: ICubData, path: str | Path) -> None:
    arrays = {f"{p}.{k}": v for p, d in data.points.items() for k, v in d.items()}
    meta = {"seed": data.seed, "points": list(data.points)}
    tagged_npz.write(path, FORMAT, FORMAT_VERSION, meta, arrays)


def load_icub_data(path: str | Path) -> ICubData:
    header, a = tagged_npz.read(path, FORMAT, FORMAT_VERSION, f"{FORMAT} data file")
    data = ICubData(int(header["seed"]), source=str(path))
    for p in header["points"]:
        try:
            data.points[p] = {k: a[f"{p}.{k}"] for k in ARRAYS}
        except KeyError as exc:
            raise ValueError(f"{path}: {FORMAT} data file lacks {exc}") from exc
    return data
