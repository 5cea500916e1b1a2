"""Saving and loading SSGPR models without pickle.

A tagged ``.npz`` (:mod:`redlearn.tagged_npz`, read with ``allow_pickle=False``): format
:data:`FORMAT` = ``"redlearn.ssgpr"``, version :data:`FORMAT_VERSION`. Header (JSON):

* ``params``: :attr:`SSGPR.params` (the constructor parameters, fitted values filled in);
* ``fitted``: the names the warm-up estimated; ``fit_info``: the marginal-likelihood fit's
  outcome; ``ready``: whether the warm-up is over; ``n_buffered``: samples in the buffer.

Arrays: ``R`` (D, D) the upper Cholesky factor of A, ``W`` (n_out, D) the weights (rows:
outputs), ``omega0`` (D/2, n_u) the unit-length-scale frequencies drawn from the seed,
``omegaT`` (n_u, D/2) the frequencies in use, ``x_mean``/``x_std`` (n_in,), ``y_mean``/``y_std``
(n_out,) the scaling in use, ``par`` the kernel constants, ``cnt`` (int64): samples learnt by the
RLS and the next refreshed diagonal entry, ``buffer_X``/``buffer_Y`` the warm-up buffer
(n_buffered rows).

Loading rebuilds the model from ``params`` and derives Ω, the scaling and the constants from
them as the warm-up did (checked equal to the stored arrays), then installs R, W, the counters
and the buffer: learning continues bit for bit as in the saved model.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeVar

import numpy as np

from redlearn import tagged_npz

if TYPE_CHECKING:
    from redlearn.learners.ssgpr.model import SSGPR

FORMAT = "redlearn.ssgpr"
FORMAT_VERSION = 1
KIND = f"saved {FORMAT} model"

M = TypeVar("M", bound="SSGPR")


def state(model: SSGPR) -> tuple[dict[str, Any], dict[str, np.ndarray]]:
    """The header and arrays of a file of ``model`` (the state a model embedding an SSGPR
    stores, e.g. :mod:`redlearn.learners.semiparametric.io`)."""
    n = model._n_buf
    meta = {"params": model.params, "fitted": list(model._fitted),
            "fit_info": dict(model._fit_info), "ready": bool(model._ready), "n_buffered": n}
    arrays = {
        "R": model._R, "W": model._W, "omega0": model._omega0, "omegaT": model._omT,
        "x_mean": model._xm, "x_std": model._xs, "y_mean": model._ym, "y_std": model._ys,
        "par": model._par, "cnt": model._cnt,
        "buffer_X": model._buf_X[:n], "buffer_Y": model._buf_Y[:n],
    }
    return meta, arrays


def save(model: SSGPR, path: str | Path) -> None:
    tagged_npz.write(path, FORMAT, FORMAT_VERSION, *state(model))


def from_state(cls: type[M], header: dict[str, Any], arrays: dict[str, np.ndarray],
               path: str | Path) -> M:
    """The model of :func:`state`'s header and arrays (read from the file ``path``, named in
    the errors)."""
    return tagged_npz.rebuild(lambda: _from(cls, header, arrays, Path(path)), path, KIND)


def load(cls: type[M], path: str | Path) -> M:
    header, arrays = tagged_npz.read(path, FORMAT, FORMAT_VERSION, KIND)
    return from_state(cls, header, arrays, path)


def _array(a: dict[str, np.ndarray], key: str, shape: tuple[int, ...], path: Path,
           dtype: type = np.float64) -> np.ndarray:
    if key not in a:
        raise ValueError(f"{path}: {KIND} lacks array {key!r}")
    v = a[key]
    if v.dtype != dtype or v.shape != shape:
        raise ValueError(f"{path}: array {key!r} is {v.dtype} {v.shape}, expected "
                         f"{np.dtype(dtype)} {shape}")
    if dtype is np.float64 and not np.all(np.isfinite(v)):
        raise ValueError(f"{path}: array {key!r} is not finite")
    return np.ascontiguousarray(v)


def _from(cls: type[M], header: dict[str, Any], a: dict[str, np.ndarray], path: Path) -> M:
    params = dict(header["params"])
    n_in, n_out = int(params.pop("n_in")), int(params.pop("n_out"))
    model = cls(n_in, n_out, **params)
    D, m, n_u = model._D, model._D // 2, model._n_u
    omega0 = _array(a, "omega0", (m, n_u), path)
    if not np.array_equal(omega0, model._omega0):
        raise ValueError(f"{path}: omega0 differs from the frequencies of the saved seed")
    ready = bool(header["ready"])
    n_buf = int(header["n_buffered"])
    warmup = int(params["warmup"])
    if ready:
        model._start()  # Ω, scaling and constants from the (fitted) params
        for key, mine in (("omegaT", model._omT), ("x_mean", model._xm), ("x_std", model._xs),
                          ("y_mean", model._ym), ("y_std", model._ys), ("par", model._par)):
            if not np.array_equal(_array(a, key, mine.shape, path), mine):
                raise ValueError(f"{path}: array {key!r} does not match the saved params")
        R = _array(a, "R", (D, D), path)
        if np.any(np.tril(R, -1) != 0.0) or np.any(np.diag(R) <= 0.0):
            raise ValueError(f"{path}: R is not upper triangular with a positive diagonal")
        W = _array(a, "W", (n_out, D), path)
        cnt = _array(a, "cnt", model._cnt.shape, path, np.int64)
        if cnt[0] < 0 or not 0 <= cnt[1] < D:
            raise ValueError(f"{path}: bad counters {cnt.tolist()}")
        if n_buf != 0:
            raise ValueError(f"{path}: a warm-up buffer after the warm-up")
        model._R, model._W = R.copy(), W.copy()
        model._cnt[:] = cnt
        model._buf_X = np.zeros((0, n_in))
        model._buf_Y = np.zeros((0, n_out))
        model._n_buf = 0
    else:
        if not 0 <= n_buf < max(warmup, 1):
            raise ValueError(f"{path}: {n_buf} buffered samples, warm-up of {warmup}")
        model._buf_X[:n_buf] = _array(a, "buffer_X", (n_buf, n_in), path)
        model._buf_Y[:n_buf] = _array(a, "buffer_Y", (n_buf, n_out), path)
        model._n_buf = n_buf
    model._fitted = [str(v) for v in header["fitted"]]
    model._fit_info = dict(header["fit_info"])
    return model
