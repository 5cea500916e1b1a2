"""Saving and loading the semiparametric inverse dynamics without pickle.

A tagged ``.npz`` (:mod:`redlearn.tagged_npz`, read with ``allow_pickle=False``): format
:data:`FORMAT` = ``"redlearn.semiparametric"``, version :data:`FORMAT_VERSION`. Header (JSON):
``params`` (the constructor's, with the arm's lengths and gravity), ``n_data``, and, with a
residual, ``residual`` (the header of its SSGPR file, :mod:`redlearn.learners.ssgpr.io`).
Arrays: ``A`` (p, p) and ``b`` (p,) of the parametric least squares, ``theta`` (p,) π̂, and the
residual's arrays prefixed by ``residual.``. Loading rebuilds the model from ``params`` and
installs the state: learning continues bit for bit.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, TypeVar

import numpy as np

from redlearn import tagged_npz
from redlearn.learners.ssgpr import io as ssgpr_io
from redlearn.robots.planar_arm import PlanarArm

if TYPE_CHECKING:
    from redlearn.learners.semiparametric.model import SemiparametricID

FORMAT = "redlearn.semiparametric"
FORMAT_VERSION = 1
KIND = f"saved {FORMAT} model"
_PREFIX = "residual."

M = TypeVar("M", bound="SemiparametricID")


def save(model: SemiparametricID, path: str | Path) -> None:
    meta = {"params": model.params, "n_data": int(model.n_data)}
    arrays = {"A": model._A, "b": model._b, "theta": model._theta}
    if model._residual is not None:
        r_meta, r_arrays = ssgpr_io.state(model._residual)
        meta["residual"] = r_meta
        arrays.update({_PREFIX + k: v for k, v in r_arrays.items()})
    tagged_npz.write(path, FORMAT, FORMAT_VERSION, meta, arrays)


def load(cls: type[M], path: str | Path) -> M:
    header, arrays = tagged_npz.read(path, FORMAT, FORMAT_VERSION, KIND)
    return tagged_npz.rebuild(lambda: _from(cls, header, arrays, Path(path)), path, KIND)


def _from(cls: type[M], header: dict, a: dict[str, np.ndarray], path: Path) -> M:
    params = dict(header["params"])
    arm_d = params.pop("arm")
    lengths = [float(v) for v in arm_d["lengths"]]
    # the kinematic model only (lengths, gravity): the masses are never read
    arm = PlanarArm(tuple(lengths), (1.0,) * len(lengths), float(arm_d["gravity"]))
    model = cls(arm, **params)
    p = model.n_params
    for key, shape in (("A", (p, p)), ("b", (p,)), ("theta", (p,))):
        v = a.get(key)
        if v is None or v.dtype != np.float64 or v.shape != shape or not np.all(np.isfinite(v)):
            raise ValueError(f"{path}: array {key!r} missing, or not finite float64 {shape}")
    model._A, model._b, model._theta = (np.array(a[k]) for k in ("A", "b", "theta"))
    model._n_data = int(header["n_data"])
    if model._residual is not None:
        if "residual" not in header:
            raise ValueError(f"{path}: {KIND} lacks its residual")
        r_arrays = {k[len(_PREFIX):]: v for k, v in a.items() if k.startswith(_PREFIX)}
        model._residual = ssgpr_io.from_state(type(model._residual), header["residual"],
                                              r_arrays, path)
    return model
