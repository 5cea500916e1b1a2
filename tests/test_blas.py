"""redlearn pins OpenBLAS's kernel set (redlearn.blas): the control loop's SVDs, and the XCSF runs
learning from the loop, must not depend on the CPU (AVX-512 SkylakeX kernels vs AVX2 Haswell)."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from redlearn import blas

pytestmark = pytest.mark.skipif(
    not (sys.platform.startswith("linux") and blas.cpu_can_run_core()),
    reason="the pinned kernels need an x86-64 Linux CPU with AVX2 and FMA",
)

# SVD-based pseudo-inverses of fixed matrices, the kernel names, as JSON (bit-exact via hex)
_PROBE = """
import json, sys
import redlearn
import numpy as np
from redlearn.blas import check_cores
from redlearn.control import linalg
rng = np.random.default_rng(5)
P = [linalg.pinv(a, 1e-6, 0.0) for a in rng.normal(size=(300, 2, 3))]
P += [linalg.pinv(np.ascontiguousarray(u @ v), 1e-6, 0.0)
      for u, v in zip(rng.normal(size=(300, 2, 1)), rng.normal(size=(300, 1, 3)))]
json.dump({"cores": check_cores(), "pinv": [x.hex() for p in P for x in p.ravel()]},
          sys.stdout)
"""


def _probe(env_core: str | None) -> dict:
    env = {k: v for k, v in os.environ.items() if k != blas.ENV}
    if env_core is not None:
        env[blas.ENV] = env_core
    out = subprocess.run([sys.executable, "-c", _PROBE], env=env, check=True,
                         capture_output=True, text=True)  # fmt: skip
    return json.loads(out.stdout)


def test_import_pins_the_kernels():
    got = _probe(None)
    assert got["cores"], "no OpenBLAS loaded"
    assert {v.lower() for v in got["cores"].values()} == {blas.CORE.lower()}


def test_pinned_results_equal_an_explicit_haswell_run():
    assert _probe(None)["pinv"] == _probe("Haswell")["pinv"]


def test_explicit_setting_is_kept():
    got = _probe("Sandybridge")
    assert {v.lower() for v in got["cores"].values()} == {"sandybridge"}


# SSGPR's regression (products of 200 x 200 matrices): bit-exact via hex, and the thread counts
_THREADS_PROBE = """
import json, sys
import redlearn
import numpy as np
from redlearn.blas import loaded_threads
from redlearn.learners.ssgpr import SSGPR
rng = np.random.default_rng(3)
X = rng.uniform(-1, 1, (600, 4))
Y = np.c_[np.sin(X @ [1.0, 2.0, -1.0, 0.5]), X[:, 0] * X[:, 1]]
m = SSGPR(4, 2, n_features=200, warmup=300).partial_fit(X, Y)
json.dump({"threads": loaded_threads(), "y": [v.hex() for v in m.predict(X[:50]).ravel()]},
          sys.stdout)
"""


def _threads_probe(threads: str | None) -> dict:
    env = {k: v for k, v in os.environ.items() if k not in blas.THREAD_ENVS}
    if threads is not None:
        env["OPENBLAS_NUM_THREADS"] = threads
    out = subprocess.run([sys.executable, "-c", _THREADS_PROBE], env=env, check=True,
                         capture_output=True, text=True)  # fmt: skip
    return json.loads(out.stdout)


def test_import_pins_one_blas_thread_whatever_the_core_count():
    """Results must not depend on the machine's core count: importing redlearn gives every
    OpenBLAS one thread, and SSGPR's numbers equal those of an explicit one-thread run."""
    got = _threads_probe(None)
    assert got["threads"] and set(got["threads"].values()) == {1}, got["threads"]
    assert got["y"] == _threads_probe("1")["y"]


def test_explicit_thread_count_is_kept():
    assert set(_threads_probe("2")["threads"].values()) == {2}
