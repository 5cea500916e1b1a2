"""Faithfulness of :class:`redlearn.learners.lwpr.LWPR` to the reference LWPR library.

Every ``*.npz`` of ``shared/reference/lwpr/`` (see its README.md) is a stream fed in order to the
Edinburgh LWPR library (C core 1.2.6) with the answers at checkpoints. We feed the same stream
and compare at each checkpoint:

* up to 1000 updates: receptive-field (and pruned) counts equal, predictions and Jacobians
  within 1e-8 of the output scale (std of the test outputs). Where the reference's Jacobian is
  not finite (it overflows at a few test points of ``id3_table61``, where a barely trained
  receptive field extrapolates: its prediction there, which ours equals, has a confidence
  bound of 1e157), ours must be finite, and such points must stay rare (at most 1 %);
* later: counts within 2 % and test NMSE within 5 % of the reference's.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from redlearn.learners.lwpr import LWPR

REFERENCE_DIR = Path(__file__).resolve().parents[1].parent / "shared" / "reference" / "lwpr"
FILES = sorted(REFERENCE_DIR.glob("*.npz")) if REFERENCE_DIR.is_dir() else []

EXACT_UNTIL = 1000
TOL_EXACT = 1e-8
TOL_COUNT = 0.02
TOL_NMSE = 0.05


#: the cases the suite must run: Table 4.1 as printed (norm_in 2π) and read with norm_in 1
#: (``fk3_raw``, issue 10), meta learning with a full metric, and chapter 6's inverse dynamics
CASES = ("fk3_thesis", "fk3_raw", "fk3_meta_fullM", "id3_table61", "id2_traj_prune")


@pytest.mark.skipif(not REFERENCE_DIR.is_dir(), reason=f"{REFERENCE_DIR} not found")
def test_every_reference_case_is_there() -> None:
    assert set(CASES) <= {f.stem for f in FILES}


def model_from_meta(meta: dict, n_in: int, n_out: int) -> LWPR:
    """The LWPR of a reference case (params not listed take the library defaults)."""
    p = dict(meta["params"])
    for key in ("diag_only", "update_D", "meta"):
        if key in p:
            p[key] = bool(p[key])
    if "kernel" in p:
        p["kernel"] = str(p["kernel"]).lower()
    return LWPR(n_in, n_out, norm_out=meta.get("norm_out", 1.0), **p)


def nmse(pred: np.ndarray, y: np.ndarray) -> np.ndarray:
    return np.mean((pred - y) ** 2, axis=0) / np.var(y, axis=0)


@pytest.mark.skipif(not FILES, reason=f"reference vectors not found in {REFERENCE_DIR}")
@pytest.mark.parametrize("path", FILES, ids=[f.stem for f in FILES])
def test_reference_stream(path: Path) -> None:
    ref = np.load(path, allow_pickle=False)
    meta = json.loads(str(ref["meta_json"]))
    assert meta.get("one_model_per_output", True)
    X, Y = ref["X_train"], ref["Y_train"]
    Xt, Yt = ref["X_test"], ref["Y_test"]
    model = model_from_meta(meta, X.shape[1], Y.shape[1])
    scale = np.std(Yt, axis=0)
    done = 0
    for i, c in enumerate(ref["checkpoints"]):
        model.partial_fit(X[done:c], Y[done:c])
        done = int(c)
        pred = model.predict(Xt)
        yj, jac = model.predict_J(Xt)
        n_rfs = np.array(model.n_rfs)
        where = f"{path.stem} after {c} updates"
        if c <= EXACT_UNTIL:
            np.testing.assert_array_equal(n_rfs, ref["n_rfs"][i], err_msg=where)
            np.testing.assert_array_equal(model.n_pruned, ref["n_pruned"][i], err_msg=where)
            dev_p = np.max(np.abs(pred - ref["pred"][i]), axis=0) / scale
            dev_pj = np.max(np.abs(yj - ref["pred"][i]), axis=0) / scale
            ref_jac = ref["jac"][i]
            finite = np.isfinite(ref_jac)
            assert np.isfinite(jac).all(), where
            assert np.mean(~finite.all(axis=(1, 2))) <= 0.01, where
            dev_j = np.max(np.where(finite, np.abs(jac - ref_jac), 0.0), axis=(0, 2)) / scale
            assert np.all(dev_p <= TOL_EXACT), (where, dev_p)
            assert np.all(dev_pj <= TOL_EXACT), (where, dev_pj)
            assert np.all(dev_j <= TOL_EXACT), (where, dev_j)
        else:
            ref_n = ref["n_rfs"][i]
            assert np.all(np.abs(n_rfs - ref_n) <= TOL_COUNT * ref_n), (where, n_rfs, ref_n)
            ours, theirs = nmse(pred, Yt), nmse(ref["pred"][i], Yt)
            assert np.all(np.abs(ours - theirs) <= TOL_NMSE * theirs), (where, ours, theirs)
    assert done == X.shape[0]
