"""One OpenBLAS kernel set on every x86-64 CPU, so that learnt-model runs do not depend on it.

The control loop's pseudo-inverse (:func:`redlearn.control.linalg.pinv`) takes the SVD of the
Jacobian with numba's ``np.linalg.svd``, i.e. LAPACK's ``dgesdd`` of the OpenBLAS bundled with
SciPy. That OpenBLAS is built with ``DYNAMIC_ARCH``: at load time it picks its BLAS kernels for
the CPU it runs on (``SkylakeX`` on a CPU with AVX-512, ``Haswell`` on AVX2-only Intel CPUs and
on AMD Zen, ...). The kernels round differently (vector width, FMA contraction), so the SVD, and
J⁺, differ in the last bits between CPUs. For the exact models and LWPR that stays at ~1e-16 in
the metrics; XCSF, which learns online from the trajectory it drives (covering, GA and deletion
decisions follow the visited states), amplifies it into a different run.

Importing :mod:`redlearn` therefore defaults ``OPENBLAS_CORETYPE`` to :data:`CORE` (the kernel
set the regression values of ``workflow/config/expected/`` were recorded with), when the CPU
can run it (x86-64 with AVX2 and FMA); the Snakefile does the same for every job it starts.
OpenBLAS reads the variable once, when the library is loaded: this only works if nothing loaded
it before (SciPy's copy, the one that matters, loads with the first ``scipy.linalg`` import or
the first compiled SVD). :func:`loaded_cores` says which kernels the loaded libraries use, and
:func:`check_cores` warns when they are not :data:`CORE`. An explicit ``OPENBLAS_CORETYPE`` in
the environment is left alone.

The number of OpenBLAS threads is pinned to one the same way (:func:`pin_threads`): a threaded
product splits its work by the thread count, and the splits round differently, so SSGPR's
random-feature regression (500 × 500 products) gave other bits on a machine with another number
of cores. One thread per process is also what a pipeline job has (every rule runs with one
core): two jobs on two cores each starting two spinning OpenBLAS threads ran SSGPR's fit three
times slower than one thread each.
"""

from __future__ import annotations

import ctypes
import os
import platform
import warnings

#: the OpenBLAS kernel set every run uses (the expected values were recorded with it)
CORE = "Haswell"
ENV = "OPENBLAS_CORETYPE"
_CORENAME_SYMBOLS = ("scipy_openblas_get_corename", "scipy_openblas_get_corename64_",
                     "openblas_get_corename", "openblas_get_corename64_")  # fmt: skip


def cpu_can_run_core() -> bool:
    """True on an x86-64 Linux CPU with AVX2 and FMA (what the Haswell kernels need)."""
    if platform.machine().lower() not in ("x86_64", "amd64"):
        return False
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("flags"):
                    flags = set(line.split(":", 1)[1].split())
                    return {"avx2", "fma"} <= flags
    except OSError:
        pass
    return False


def pin_core() -> bool:
    """Default ``OPENBLAS_CORETYPE`` to :data:`CORE` if the CPU can run it; True if it is set
    (by us or before). Effective only for OpenBLAS libraries loaded afterwards."""
    if ENV in os.environ:
        return True
    if not cpu_can_run_core():
        return False
    os.environ[ENV] = CORE
    return True


THREAD_ENVS = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


def pin_threads() -> None:
    """Default the BLAS thread counts (:data:`THREAD_ENVS`) to 1; values already set are left
    alone. Effective only for libraries loaded afterwards, like :func:`pin_core`."""
    for name in THREAD_ENVS:
        os.environ.setdefault(name, "1")


_THREADS_SYMBOLS = ("scipy_openblas_get_num_threads64_", "scipy_openblas_get_num_threads",
                    "openblas_get_num_threads64_", "openblas_get_num_threads")  # fmt: skip


def _loaded_openblas() -> list[ctypes.CDLL]:
    """The OpenBLAS libraries loaded in this process (Linux)."""
    try:
        with open("/proc/self/maps") as fh:
            fields = [ln.split() for ln in fh]
        libs = {f[-1] for f in fields if len(f) >= 6}
        paths = sorted(p for p in libs if "openblas" in os.path.basename(p).lower())
    except OSError:
        return []
    out = []
    for p in paths:
        try:
            out.append(ctypes.CDLL(p))  # already loaded: the same handle
        except OSError:
            continue
    return out


def loaded_threads() -> dict[str, int]:
    """{library file: thread count} of the OpenBLAS libraries loaded in this process (Linux)."""
    out = {}
    for lib in _loaded_openblas():
        for sym in _THREADS_SYMBOLS:
            f = getattr(lib, sym, None)
            if f is not None:
                f.restype = ctypes.c_int
                out[os.path.basename(lib._name)] = int(f())
                break
    return out


def loaded_cores() -> dict[str, str]:
    """{library file: kernel set} of the OpenBLAS libraries loaded in this process (Linux)."""
    out = {}
    for lib in _loaded_openblas():
        for sym in _CORENAME_SYMBOLS:
            f = getattr(lib, sym, None)
            if f is not None:
                f.restype = ctypes.c_char_p
                out[os.path.basename(lib._name)] = f().decode()
                break
    return out


def check_cores() -> dict[str, str]:
    """Warn if a loaded OpenBLAS does not use :data:`CORE` (results of learnt models, XCSF
    above all, may then differ from the expected values); returns :func:`loaded_cores`."""
    cores = loaded_cores()
    other = {k: v for k, v in cores.items() if v.lower() != CORE.lower()}
    if other:
        warnings.warn(
            f"OpenBLAS kernels {other} instead of {CORE}: SVD results differ in the last bits "
            f"and online-learnt XCSF runs differ from the expected values ({ENV}="
            f"{os.environ.get(ENV)!r}; set it before numpy/scipy are imported)",
            RuntimeWarning,
            stacklevel=2,
        )
    return cores
