"""Saving and loading an XCSF model without pickle: one ``.npz`` archive (read back with
``allow_pickle=False``) holding the live rows of the population arrays, the counters, the
generator state, and the parameters as a JSON string, tagged with a format name and version.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from redlearn import tagged_npz

FORMAT = "redlearn.xcsf"
FORMAT_VERSION = 1

#: per-classifier arrays stored (the transforms are derived again on load)
ROW_ARRAYS = ("cond", "beta", "gain", "stat", "num")
_DTYPES = {"num": np.int64, "cnt": np.int64, "rng": np.uint64}


def write(path: str | Path, meta: dict, arrays: dict[str, np.ndarray]) -> None:
    tagged_npz.write(path, FORMAT, FORMAT_VERSION, meta, arrays)


def read(path: str | Path) -> tuple[dict, dict[str, np.ndarray]]:
    """(header, arrays) of a saved model; ValueError on anything that is not one."""
    header, arrays = tagged_npz.read(path, FORMAT, FORMAT_VERSION, f"saved {FORMAT} model")
    missing = [k for k in (*ROW_ARRAYS, "cnt", "rng") if k not in arrays]
    if missing:
        raise ValueError(f"{path}: saved {FORMAT} model lacks arrays {missing}")
    for k, dt in _DTYPES.items():
        if arrays[k].dtype != dt:
            raise ValueError(f"{path}: array {k!r} has dtype {arrays[k].dtype}, expected {dt}")
    return header, arrays
