"""A child process of ``test_faults.py``: write one kind of file at a path where an earlier,
smaller version already is, with the kernel's file-size limit (``RLIMIT_FSIZE``) set between
the two sizes, so that the write fails after that many bytes, as on a disk that fills up
mid-write. Prints a JSON line: the error's type and message, or that the write succeeded.

    python disk_full_child.py KIND PATH [--no-limit]
"""

from __future__ import annotations

import json
import resource
import signal
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from redlearn.atomic import write_parquet
from redlearn.claims import write_ledger
from redlearn.learners import LWPR, XCSF
from redlearn.smk import write_run_metrics
from redlearn.tagged_npz import write


def lwpr(n: int) -> LWPR:
    rng = np.random.default_rng(0)
    x = rng.uniform(0, 1, (n, 2))
    model = LWPR(2, 1, init_D=25.0)
    model.partial_fit(x, np.sin(3 * x[:, :1]))
    return model


def xcsf(n: int) -> XCSF:
    rng = np.random.default_rng(0)
    z = rng.uniform(0, 1, (n, 2))
    model = XCSF(2, 2, 1, seed=0, max_pop=400)
    model.partial_fit(z, z, np.sin(3 * z[:, :1]))
    return model


def frame(n: int) -> pd.DataFrame:
    rng = np.random.default_rng(0)
    return pd.DataFrame({"t": np.arange(n) * 0.01, "err": rng.normal(size=n)})


def ledger(n: int) -> pd.DataFrame:
    return pd.DataFrame({"claim_id": [f"c{i}" for i in range(n)], "model": "lwpr",
                         "measured": np.linspace(0, 1, n), "verdict": "reproduced"})


def writer(kind: str, size: int):  # noqa: ANN201 - a callable of a path
    """A function writing version ``size`` (small: 1, large: 2) of a file of ``kind``."""
    n = 20 if size == 1 else 3000
    if kind == "lwpr":
        model = lwpr(n)
        return model.save
    if kind == "xcsf":
        model = xcsf(n)
        return model.save
    if kind == "data":
        arrays = {"X": np.random.default_rng(size).normal(size=(n, 9))}
        return lambda p: write(p, "redlearn.data.test", 1, {"seed": 0}, arrays)
    if kind == "parquet":
        table = frame(n * 10)
        return lambda p: write_parquet(table, p, index=False)
    if kind == "ledger":
        table = ledger(n)
        return lambda p: write_ledger(table, p, Path(p).with_suffix(".md"))
    if kind == "metrics":
        metrics = {f"ch6.x.lwpr.m{i}": {"value": float(i), "unit": "m"}
                   for i in range(n // 10)}
        return lambda p: write_run_metrics(p, 6, "x", "lwpr", 0, metrics)
    raise SystemExit(f"unknown kind {kind}")


def main() -> None:
    kind, path = sys.argv[1], Path(sys.argv[2])
    sys.stdout = sys.stderr  # what the writers print; the result alone goes to stdout
    result = run(kind, path)
    sys.stdout = sys.__stdout__
    print(json.dumps(result))


def run(kind: str, path: Path) -> dict:
    big = writer(kind, 2)
    if "--no-limit" in sys.argv:
        big(path)
        return {"ok": True}
    writer(kind, 1)(path)
    scratch = path.with_name("scratch_" + path.name)
    big(scratch)
    small, large = path.stat().st_size, scratch.stat().st_size
    scratch.unlink()
    scratch.with_suffix(".md").unlink(missing_ok=True)
    assert small < large, (small, large)
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # a write past the limit fails with EFBIG
    resource.setrlimit(resource.RLIMIT_FSIZE, ((small + large) // 2, resource.RLIM_INFINITY))
    try:
        big(path)
    except OSError as exc:
        return {"ok": False, "type": type(exc).__name__, "message": str(exc),
                "limit": (small + large) // 2}
    return {"ok": True}


if __name__ == "__main__":
    main()
