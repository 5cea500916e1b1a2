"""Saving and loading LWPR models without pickle.

File format (``.npz`` read with ``allow_pickle=False``), version :data:`FORMAT_VERSION`:

* ``format`` = ``"redlearn.lwpr"``, ``format_version`` (int);
* ``params_json``: the constructor parameters (JSON);
* ``n_rfs``, ``n_pruned`` (n_out,) int64; ``stats`` (1 + 2 n_in,): n_data, mean and variance of
  the raw inputs;
* ``rf_<field>`` for every receptive-field field of :mod:`redlearn.learners.lwpr.layout`, the
  RFs of all outputs concatenated in order (output 0's first), shape (total, ...) with
  ``(n_in,)`` per RF for vectors, ``(n_in, n_in)`` for matrices, nothing for scalars.

The fields are stored by name, so the file does not depend on the in-memory record layout.
"""

from __future__ import annotations

import json
import zipfile
from pathlib import Path
from typing import Any, Protocol, TypeVar

import numpy as np

from redlearn.atomic import atomic_write
from redlearn.learners.lwpr.layout import C_N_PRUNED, C_N_RFS, FIELDS, Layout, field_offset

FORMAT = "redlearn.lwpr"
FORMAT_VERSION = 1


class ModelState(Protocol):
    """What this module reads and writes of an LWPR model (:class:`redlearn.learners.lwpr.LWPR`
    is one; the protocol keeps this module free of an import of it)."""

    n_in: int
    n_out: int
    _layout: Layout
    _G: np.ndarray
    _F: np.ndarray
    _cnt: np.ndarray
    _stats: np.ndarray

    def __init__(self, n_in: int, n_out: int, **params: Any) -> None: ...

    @property
    def params(self) -> dict[str, Any]: ...

    def _set_state(self, G: np.ndarray, F: np.ndarray, counts: np.ndarray, pruned: np.ndarray,
                   stats: np.ndarray) -> None: ...


M = TypeVar("M", bound=ModelState)


def _field_shape(kind: str, n: int) -> tuple[int, ...]:
    return {"m": (n, n), "v": (n,), "s": ()}[kind]


def save(model: ModelState, path: str | Path) -> None:
    n = model.n_in
    o = model._layout
    counts = model._cnt[:, C_N_RFS]
    recs = {
        "G": np.concatenate([model._G[d, : counts[d]] for d in range(model.n_out)], axis=0),
        "F": np.concatenate([model._F[d, : counts[d]] for d in range(model.n_out)], axis=0),
    }
    total = int(counts.sum())
    arrays: dict[str, Any] = {
        "format": np.array(FORMAT),
        "format_version": np.array(FORMAT_VERSION, dtype=np.int64),
        "params_json": np.array(json.dumps(model.params)),
        "n_rfs": counts.copy(),
        "n_pruned": model._cnt[:, C_N_PRUNED].copy(),
        "stats": model._stats.copy(),
    }
    for name, which, kind in FIELDS:
        shape = _field_shape(kind, n)
        size = int(np.prod(shape)) if shape else 1
        off = field_offset(o, name)
        arrays["rf_" + name] = recs[which][:, off:off + size].reshape((total, *shape))
    with atomic_write(path) as fh:
        np.savez(fh, **arrays)


def load(cls: type[M], path: str | Path) -> M:
    path = Path(path)
    try:
        data = np.load(path, allow_pickle=False)
    except FileNotFoundError:
        raise
    except (OSError, ValueError, EOFError, zipfile.BadZipFile) as exc:
        raise ValueError(f"{path}: not a redlearn LWPR model file ({exc})") from exc
    if not isinstance(data, np.lib.npyio.NpzFile):
        raise ValueError(f"{path}: not a redlearn LWPR model file (not an .npz archive)")
    with data:
        try:
            return _from_arrays(cls, {k: data[k] for k in data.files}, path)
        except ValueError:
            raise
        except Exception as exc:  # corrupt members, wrong dtypes...
            raise ValueError(f"{path}: corrupt LWPR model file ({exc})") from exc


def _from_arrays(cls: type[M], a: dict[str, np.ndarray], path: Path) -> M:
    if "format" not in a or a["format"].shape != () or str(a["format"]) != FORMAT:
        raise ValueError(f"{path}: not a redlearn LWPR model file (no format tag {FORMAT!r})")
    version = int(a.get("format_version", np.array(-1)))
    if version != FORMAT_VERSION:
        raise ValueError(f"{path}: unsupported LWPR file format version {version} "
                         f"(this code reads version {FORMAT_VERSION})")
    params = json.loads(str(a["params_json"]))
    n_in, n_out = int(params.pop("n_in")), int(params.pop("n_out"))
    model = cls(n_in, n_out, **params)
    counts = np.asarray(a["n_rfs"], dtype=np.int64)
    pruned = np.asarray(a["n_pruned"], dtype=np.int64)
    stats = np.asarray(a["stats"], dtype=np.float64)
    if counts.shape != (n_out,) or pruned.shape != (n_out,) or np.any(counts < 0):
        raise ValueError(f"{path}: bad n_rfs / n_pruned")
    if stats.shape != model._stats.shape:
        raise ValueError(f"{path}: bad stats shape {stats.shape}")
    total = int(counts.sum())
    cap = model._F.shape[1]
    while cap < max(int(counts.max()), 1):
        cap *= 2
    arr = {"F": np.zeros((n_out, cap, model._layout.size)),
           "G": np.zeros((n_out, cap, model._layout.g_size))}
    starts = np.concatenate([[0], np.cumsum(counts)])
    o = model._layout
    for name, which, kind in FIELDS:
        key = "rf_" + name
        if key not in a:
            raise ValueError(f"{path}: missing field {key}")
        shape = _field_shape(kind, n_in)
        v = np.asarray(a[key], dtype=np.float64)
        if v.shape != (total, *shape):
            raise ValueError(f"{path}: field {key} has shape {v.shape}, expected {(total, *shape)}")
        if not np.all(np.isfinite(v)):
            raise ValueError(f"{path}: field {key} is not finite")
        size = int(np.prod(shape)) if shape else 1
        off = field_offset(o, name)
        flat = v.reshape(total, size)
        for d in range(n_out):
            arr[which][d, : counts[d], off:off + size] = flat[starts[d]:starts[d + 1]]
    n_reg = arr["F"][:, :, o.n_reg]
    valid = np.arange(cap)[None, :] < counts[:, None]
    if np.any(valid & ((n_reg < 1) | (n_reg > n_in) | (n_reg != np.round(n_reg)))):
        raise ValueError(f"{path}: bad number of PLS projections")
    model._set_state(arr["G"], arr["F"], counts, pruned, stats)
    return model
