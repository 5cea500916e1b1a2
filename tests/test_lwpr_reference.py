"""Faithfulness of :class:`redlearn.learners.lwpr.LWPR` to the reference LWPR library.

Every ``*.npz`` of ``tests/reference/lwpr/`` (see its README.md) is a stream fed in order to the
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

import hashlib
import json
from pathlib import Path

import numpy as np
import pytest

from redlearn.learners.lwpr import LWPR

REFERENCE_DIR = Path(__file__).resolve().parent / "reference" / "lwpr"

EXACT_UNTIL = 1000
TOL_EXACT = 1e-8
TOL_COUNT = 0.02
TOL_NMSE = 0.05


#: the cases the suite must run: Table 4.1 as printed (norm_in 2π) and read with norm_in 1
#: (``fk3_raw``, issue 10), meta learning with a full metric, and chapter 6's inverse dynamics
CASES = ("fk3_thesis", "fk3_raw", "fk3_meta_fullM", "id3_table61", "id2_traj_prune")
#: sha256 of each file as received from the reference library (its README lists them too): a
#: missing, truncated or edited vector fails the run, it is never skipped
SHA256 = {
    "fk3_meta_fullM": "33215ed3955ac80edea11d0b2878ad70fb2e57cc6b874eb2fae9bb6fd9a059aa",
    "fk3_raw": "4053b44f5776543e0e69451e4fd3f68e83c6ac023cd1ae83a07a9fcad746191e",
    "fk3_thesis": "a952dcd62e038b3e2d00d0ff884c9f8dedb3dd5d7645ebd6a63f5cf8adf659c5",
    "id2_traj_prune": "7a03b6f4b6f5e2e0c277324687fa59df2487378323aa20613b5d0c2b4efd9eeb",
    "id3_table61": "e928b2ea6cfda16ac525b07c910aa0a0d774eae98c7ec932b52d46da42cd15e6",
}


def test_every_reference_case_is_there() -> None:
    """The set of vectors is exactly the cases, byte for byte the library's files."""
    found = {f.stem: f for f in REFERENCE_DIR.glob("*.npz")}
    assert set(found) == set(CASES), f"{REFERENCE_DIR}: {sorted(found)}, expected {sorted(CASES)}"
    for case, path in found.items():
        digest = hashlib.sha256(path.read_bytes()).hexdigest()
        assert digest == SHA256[case], f"{path}: sha256 {digest}, expected {SHA256[case]}"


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


@pytest.mark.parametrize("case", CASES)
def test_reference_stream(case: str) -> None:
    path = REFERENCE_DIR / f"{case}.npz"
    assert path.is_file(), f"reference vector {path} is missing (see {REFERENCE_DIR}/README.md)"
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
