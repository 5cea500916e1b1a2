"""Bit-identity check of the LWPR kernels against another source tree (issue 27 §1).

``python tools/lwpr_bits.py dump OUT.npz`` feeds fixed streams to the :class:`LWPR` of the
``redlearn`` on the path and stores every answer: the ``update`` returns, the predictions,
Jacobians and confidences at test points after each piece of a stream, the RF counts and the
bytes of every member of the saved model file (``.npz`` members, i.e. the file's contents);
``python tools/lwpr_bits.py compare A.npz B.npz`` says whether two dumps are equal bit for bit.
Run ``dump`` once with ``PYTHONPATH=<old tree>/src`` and once with this tree, then ``compare``.

Streams: the five reference streams of ``tests/reference/lwpr`` (their parameters), and random
ones covering the structural options: n_in 1..9, 1-3 outputs, meta learning, a full (non-
diagonal) metric and a non-diagonal init_D, the BiSquare kernel, update_D off, pruning
(w_prune < 1), a chapter 5 model (n_in 4, 3 outputs, init_D 150 in degrees, w_gen 0.2).
"""

from __future__ import annotations

import io
import json
import sys
import tempfile
import zipfile
from pathlib import Path

import numpy as np

from redlearn.learners.lwpr import LWPR

REF = Path(__file__).resolve().parents[1] / "tests" / "reference" / "lwpr"


def ref_cases():
    for path in sorted(REF.glob("*.npz")):
        ref = np.load(path, allow_pickle=False)
        meta = json.loads(str(ref["meta_json"]))
        p = dict(meta["params"])
        for key in ("diag_only", "update_D", "meta"):
            if key in p:
                p[key] = bool(p[key])
        if "kernel" in p:
            p["kernel"] = str(p["kernel"]).lower()
        X, Y = ref["X_train"], ref["Y_train"]
        p["norm_out"] = meta.get("norm_out", 1.0)
        yield path.stem, X.shape[1], Y.shape[1], p, X, Y, ref["X_test"], list(ref["checkpoints"])


def random_cases():
    rng = np.random.default_rng(27)
    specs = [
        ("n1", 1, 1, {"init_D": 5.0}),
        ("n2_meta", 2, 2, {"meta": True, "init_D": 10.0, "init_alpha": 100.0}),
        ("n3_full_meta", 3, 1, {"diag_only": False, "meta": True, "init_D": 8.0,
                                "init_alpha": 50.0}),
        ("n3_fullD_init", 3, 2, {"diag_only": False,
                                 "init_D": [[9.0, 2.0, 0.5], [2.0, 7.0, 1.0], [0.5, 1.0, 6.0]]}),
        ("n4_bisq", 4, 2, {"kernel": "bisquare", "init_D": 3.0}),
        ("n4_prune", 4, 1, {"w_prune": 0.7, "init_D": 4.0, "w_gen": 0.4}),
        ("n5_fixedD", 5, 3, {"update_D": False, "init_D": 6.0}),
        ("n6_meta_prune", 6, 1, {"meta": True, "w_prune": 0.8, "init_D": 3.0}),
        ("n7_full", 7, 1, {"diag_only": False, "init_D": 2.0, "init_alpha": 20.0}),
        ("n8", 8, 2, {"init_D": 1.5, "add_threshold": 0.9}),
        ("n9_id", 9, 3, {"init_D": 0.5, "norm_in": 2.0, "w_prune": 0.9}),
        ("ch5", 4, 3, {"norm_in": [105.5, 160.8, 117.0, 111.5], "init_D": 150.0,
                       "init_alpha": 10000.0, "w_gen": 0.2}),
    ]
    for name, n, m, p in specs:
        T = 3000
        scale = 60.0 if name == "ch5" else 1.0
        X = rng.uniform(-1, 1, (T, n)) * scale
        # a smooth stream part (trajectory) then i.i.d. samples
        t = np.linspace(0, 20, T // 3)[:, None]
        X[: T // 3] = np.sin(t * (1 + np.arange(n)) * 0.7 + np.arange(n)) * scale
        W = rng.normal(size=(n, m))
        Xs = X / scale
        Y = np.sin(Xs @ W) + 0.3 * np.cos(2 * Xs @ W[:, ::-1]) + 0.01 * rng.normal(size=(T, m))
        Xt = rng.uniform(-1, 1, (60, n)) * scale
        yield name, n, m, p, X, np.ascontiguousarray(Y), Xt, [200, 1000, 2000, T]


def members(model: LWPR) -> dict[str, bytes]:
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "m.npz"
        model.save(path)
        raw = path.read_bytes()
        with zipfile.ZipFile(io.BytesIO(raw)) as z:
            out = {n: z.read(n) for n in z.namelist()}
        loaded = LWPR.load(path)
        loaded.save(path)  # a round trip gives the same contents
        with zipfile.ZipFile(path) as z:
            again = {n: z.read(n) for n in z.namelist()}
    assert again == out, "save(load(save(m))) differs from save(m)"
    return out


def dump(out: str) -> None:
    res: dict[str, np.ndarray] = {}
    for name, n, m, p, X, Y, Xt, cps in [*ref_cases(), *random_cases()]:
        model = LWPR(n, m, **p)
        done = 0
        for i, c in enumerate(cps):
            c = int(c)
            if i % 2 == 1:  # single updates (the control loop's call)
                ups = np.array([model.update(X[t].copy(), Y[t].copy()) for t in range(done, c)])
                res[f"{name}/{c}/update"] = ups
            else:
                model.partial_fit(X[done:c], Y[done:c])
            done = c
            res[f"{name}/{c}/pred"] = model.predict(Xt)
            y, J = model.predict_J(Xt)
            res[f"{name}/{c}/predJ_y"], res[f"{name}/{c}/J"] = y, J
            res[f"{name}/{c}/J1"] = np.array([model.predict_J(x.copy())[1] for x in Xt[:10]])
            yc, C = model.predict_conf(Xt)
            res[f"{name}/{c}/conf"] = C
            res[f"{name}/{c}/pred_cut"] = model.predict(Xt, cutoff=0.001)
            res[f"{name}/{c}/n_rfs"] = np.array(model.n_rfs + model.n_pruned)
        for k, v in members(model).items():
            res[f"{name}/file/{k}"] = np.frombuffer(v, dtype=np.uint8)
        print(name, model.n_rfs, model.n_pruned, flush=True)
    np.savez(out, **res)


def compare(a: str, b: str) -> int:
    A, B = np.load(a), np.load(b)
    bad = 0
    if set(A.files) != set(B.files):
        print("different keys:", sorted(set(A.files) ^ set(B.files)))
        bad += 1
    for k in sorted(set(A.files) & set(B.files)):
        x, y = A[k], B[k]
        if x.shape != y.shape or x.dtype != y.dtype or x.tobytes() != y.tobytes():
            print("DIFFERENT:", k)
            bad += 1
    print(f"{len(A.files)} arrays compared, {bad} different")
    return 1 if bad else 0


if __name__ == "__main__":
    if sys.argv[1] == "dump":
        dump(sys.argv[2])
    else:
        sys.exit(compare(sys.argv[2], sys.argv[3]))
