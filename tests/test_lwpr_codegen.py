"""The LWPR update kernel's code: compiled once, for the argument types the model passes, with
numba's SLP vectoriser (Eq. 2.7's means and PLS loadings divided in vector instructions)."""

from __future__ import annotations

import os
import platform
import subprocess
import sys

import llvmlite.binding as llvm
import numba
import numpy as np
import pytest

from redlearn.learners.lwpr import LWPR
from redlearn.learners.lwpr.kernels import slp_vectorizer, update_stream_kernel


def test_the_model_calls_the_kernel_compiled_for_its_signature() -> None:
    """A second overload would be compiled lazily, without the SLP vectoriser: the model's
    arrays (after growth, after update() and partial_fit()) match the one compiled for."""
    rng = np.random.default_rng(0)
    m = LWPR(n_in=4, n_out=3, init_D=150.0, update_D=True)
    m.partial_fit(rng.random((300, 4)), rng.random((300, 3)))  # grows the RF arrays
    m.update(rng.random(4), rng.random(3))
    m.update(list(rng.random(4)), list(rng.random(3)))
    X, Y = rng.random((20, 4)), rng.random((20, 3))
    X.flags.writeable = Y.flags.writeable = False
    m.partial_fit(X, Y)  # read-only samples
    kernel = update_stream_kernel(*m._kernel_key)
    assert len(kernel.signatures) == 1
    with pytest.raises(TypeError):  # any other types: an error, not a second compilation
        kernel(m._G, m._F, m._S, m._cnt, m._par, m._stats, np.asfortranarray(X), Y,
               np.empty((20, 3)), 0, m._uw_f, m._uw_i)


def test_slp_vectorizer_restores_numba_s_setting() -> None:
    before = numba.config.SLP_VECTORIZE
    try:
        with slp_vectorizer():
            assert numba.config.SLP_VECTORIZE == 1
            raise KeyError
    except KeyError:
        pass
    assert numba.config.SLP_VECTORIZE == before


PROBE = """
import re, numpy as np
from redlearn.learners.lwpr.kernels import update_stream_kernel, UPDATE_SIGNATURE
asm = update_stream_kernel(4).inspect_asm(UPDATE_SIGNATURE)
print(len(re.findall(r"\\bvdivpd\\b[^\\n]*%[xyz]mm", asm)),
      len(re.findall(r"\\bprefetcht0\\b", asm)))
"""


@pytest.mark.skipif(platform.machine() not in ("x86_64", "AMD64")
                    or not llvm.get_host_cpu_features().get("avx", False),
                    reason="x86-64 assembly with AVX")
def test_the_update_kernel_divides_in_vector_instructions(tmp_path) -> None:
    """Compiled afresh (a kernel loaded from the cache has no assembly to inspect): the
    packed divisions are there (x86-64 with AVX; the chapter 5 kernel, n_in 4)."""
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path), "REDLEARN_NUMBA_CACHE": "off"}
    out = subprocess.run([sys.executable, "-c", PROBE], env=env, capture_output=True,
                         text=True, check=True).stdout.split()
    packed, prefetches = map(int, out)
    assert packed >= 4, packed
    assert prefetches >= 1  # the next records requested during an update


def test_prefetch_changes_nothing() -> None:
    """A prefetch returns at once and writes nothing, even for an index past the end."""
    from numba import njit

    from redlearn.learners.prefetch import prefetch

    @njit
    def total(A):
        s = 0.0
        for i in range(A.shape[0]):
            for j in range(A.shape[1]):
                prefetch(A, i, j + 1000, 0)  # past the end: a prefetch cannot fault
                for k in range(A.shape[2]):
                    prefetch(A, i, j, k)
                    s += A[i, j, k]
        return s

    A = np.random.default_rng(1).random((2, 5, 7))
    before = A.copy()
    assert total(A) == sum(float(v) for v in A.ravel())
    assert np.array_equal(A, before)
