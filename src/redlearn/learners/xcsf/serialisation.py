"""Saving and loading an XCSF model without pickle: one ``.npz`` archive (read back with
``allow_pickle=False``) holding the live rows of the population arrays, the counters, the
generator state, and the parameters as a JSON string, tagged with a format name and version.
"""

from __future__ import annotations

import json
import zipfile
from pathlib import Path

import numpy as np

from redlearn.atomic import atomic_write

FORMAT = "redlearn.xcsf"
FORMAT_VERSION = 1

#: per-classifier arrays stored (the transforms are derived again on load)
ROW_ARRAYS = ("cond", "beta", "gain", "stat", "num")
_DTYPES = {"num": np.int64, "cnt": np.int64, "rng": np.uint64}


def write(path: str | Path, meta: dict, arrays: dict[str, np.ndarray]) -> None:
    header = {"format": FORMAT, "format_version": FORMAT_VERSION, **meta}
    with atomic_write(path) as fh:
        np.savez(fh, header=np.array(json.dumps(header, sort_keys=True)), **arrays)


def read(path: str | Path) -> tuple[dict, dict[str, np.ndarray]]:
    """(header, arrays) of a saved model; ValueError on anything that is not one."""
    try:
        data = np.load(path, allow_pickle=False)
    except FileNotFoundError:
        raise
    except (ValueError, OSError, EOFError, zipfile.BadZipFile, KeyError) as exc:
        raise ValueError(f"{path}: not a saved {FORMAT} model ({exc})") from exc
    if not isinstance(data, np.lib.npyio.NpzFile):
        raise ValueError(f"{path}: not a saved {FORMAT} model (not an .npz archive)")
    try:
        with data:
            arrays = {k: data[k] for k in data.files}
    except (ValueError, OSError, EOFError, zipfile.BadZipFile, KeyError) as exc:
        raise ValueError(f"{path}: not a saved {FORMAT} model ({exc})") from exc
    if "header" not in arrays:
        raise ValueError(f"{path}: not a saved {FORMAT} model (no header)")
    try:
        header = json.loads(str(arrays.pop("header")[()]))
    except (json.JSONDecodeError, TypeError, ValueError) as exc:
        raise ValueError(f"{path}: not a saved {FORMAT} model (bad header)") from exc
    if not isinstance(header, dict) or header.get("format") != FORMAT:
        raise ValueError(f"{path}: not a saved {FORMAT} model (format {header!r:.80})")
    if header.get("format_version") != FORMAT_VERSION:
        raise ValueError(
            f"{path}: {FORMAT} format version {header.get('format_version')!r} is not "
            f"supported (this code reads version {FORMAT_VERSION})"
        )
    missing = [k for k in (*ROW_ARRAYS, "cnt", "rng") if k not in arrays]
    if missing:
        raise ValueError(f"{path}: saved {FORMAT} model lacks arrays {missing}")
    for k, dt in _DTYPES.items():
        if arrays[k].dtype != dt:
            raise ValueError(f"{path}: array {k!r} has dtype {arrays[k].dtype}, expected {dt}")
    return header, arrays
