"""The generated data sets of chapter 4 as files under ``data/<profile>/ch4/``, so that every
learner and every notebook reads the very same samples.

* ``random/seed<k>.npz`` — the random bootstrap of seed k (§3.1.1, §4.2: q ~ U[0, 2π]³ and the
  positions ξ = FK(q) of the end effector and the wrist) and its held-out test set (q, ξ and
  the Jacobians J(q), §4.2.2). One file serves the Fig 4.2 trial k, the §4.2.1 tuning and the
  models of seed k: each reads the first n samples it needs (the first n samples of a seed's
  stream do not depend on its length). Written by the rule ``ch4_random_data``.
* ``compare/seed<k>.npz`` — the four streams of the comparison stage (:mod:`.ch4_compare`):
  the random and the online reaching stream, and a held-out set of each. Written by the rule
  ``ch4_compare_data``.

Files are ``.npz`` read with ``allow_pickle=False``, tagged with a format name and version; a
foreign or truncated file fails with an error naming it.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from redlearn import tagged_npz
from redlearn.experiments.common.sampling import (  # noqa: F401  (part of this module's API)
    TWO_PI,
    random_configurations,
    test_rng,
    train_rng,
)
from redlearn.robots.analytic import AnalyticArm

FRAMES = ("ee", "wrist")
RANDOM_FORMAT = "redlearn.data.ch4_random"
COMPARE_FORMAT = "redlearn.data.ch4_compare"
FORMAT_VERSION = 1


@dataclass
class RandomData:
    """Seed k's random bootstrap and test set (module docstring)."""

    seed: int
    q: np.ndarray
    x: dict[str, np.ndarray]
    q_test: np.ndarray
    x_test: dict[str, np.ndarray]
    j_test: dict[str, np.ndarray]
    source: str = "(in memory)"

    def train(self, frame: str, n: int) -> tuple[np.ndarray, np.ndarray]:
        """The first n samples (q, ξ of ``frame``)."""
        if n > self.q.shape[0]:
            raise ValueError(f"{self.source}: {n} training samples asked, it holds "
                             f"{self.q.shape[0]}; rerun the rule that writes it")
        return self.q[:n], self._frame(self.x, frame)[:n]

    def test(self, frame: str, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The first n test samples (q, ξ and J of ``frame``)."""
        if n > self.q_test.shape[0]:
            raise ValueError(f"{self.source}: {n} test samples asked, it holds "
                             f"{self.q_test.shape[0]}; rerun the rule that writes it")
        return (self.q_test[:n], self._frame(self.x_test, frame)[:n],
                self._frame(self.j_test, frame)[:n])

    def _frame(self, arrays: dict[str, np.ndarray], frame: str) -> np.ndarray:
        try:
            return arrays[frame]
        except KeyError:
            raise KeyError(f"{self.source}: no frame {frame!r} (it has {sorted(arrays)})") from None


def make_random_data(analytic: AnalyticArm, seed: int, n_train: int, n_test: int,
                     frames: Sequence[str] = FRAMES) -> RandomData:
    """Seed k's bootstrap of ``n_train`` samples and test set of ``n_test`` (Eq. 1.7, 1.12 by
    Pinocchio)."""
    Q = random_configurations(train_rng(seed), int(n_train))
    Qt = random_configurations(test_rng(seed), int(n_test))
    x, xt, jt = {}, {}, {}
    for f in frames:
        x[f] = analytic.positions_jacobians(Q, f)[0]
        xt[f], jt[f] = analytic.positions_jacobians(Qt, f)
    return RandomData(int(seed), Q, x, Qt, xt, jt)


def save_random_data(data: RandomData, path: str | Path) -> None:
    arrays = {"q": data.q, "q_test": data.q_test}
    for f in data.x:
        arrays[f"x_{f}"] = data.x[f]
        arrays[f"x_test_{f}"] = data.x_test[f]
        arrays[f"j_test_{f}"] = data.j_test[f]
    meta = {"seed": data.seed, "frames": list(data.x),
            "rng": {"train": [data.seed, 0], "test": [data.seed, 1]}}
    tagged_npz.write(path, RANDOM_FORMAT, FORMAT_VERSION, meta, arrays)


def load_random_data(path: str | Path) -> RandomData:
    header, a = tagged_npz.read(path, RANDOM_FORMAT, FORMAT_VERSION, f"{RANDOM_FORMAT} data file")
    frames = header["frames"]
    try:
        return RandomData(int(header["seed"]), a["q"], {f: a[f"x_{f}"] for f in frames},
                          a["q_test"], {f: a[f"x_test_{f}"] for f in frames},
                          {f: a[f"j_test_{f}"] for f in frames}, source=str(path))
    except KeyError as exc:
        raise ValueError(f"{path}: {RANDOM_FORMAT} data file lacks {exc}") from exc


def save_compare_data(streams: Mapping[str, Mapping[str, np.ndarray]], seed: int,
                      path: str | Path) -> None:
    """The comparison's streams (name -> arrays q, qd, xi, nu, J) in one file."""
    arrays = {f"{name}.{k}": v for name, s in streams.items() for k, v in s.items()}
    meta = {"seed": int(seed), "streams": list(streams)}
    tagged_npz.write(path, COMPARE_FORMAT, FORMAT_VERSION, meta, arrays)


def load_compare_data(path: str | Path) -> dict[str, dict[str, np.ndarray]]:
    header, a = tagged_npz.read(path, COMPARE_FORMAT, FORMAT_VERSION,
                                f"{COMPARE_FORMAT} data file")
    streams: dict[str, dict[str, np.ndarray]] = {name: {} for name in header["streams"]}
    for key, value in a.items():
        name, _, field = key.partition(".")
        if name not in streams:
            raise ValueError(f"{path}: unexpected array {key!r}")
        streams[name][field] = value
    return streams
