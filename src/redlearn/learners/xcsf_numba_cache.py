"""Numba on-disk caching for the XCSF kernels that notices edits in *any* kernel module.

numba's ``cache=True`` stamps a cached function with the content hash of the one file that
defines it. A kernel that calls kernels of other modules (``learn_stream`` calls the GA, which
calls the conditions, ...) embeds their compiled code, yet is not recompiled when only those
other files change: it would silently keep running the old code. Importing this module (every
XCSF kernel module does, before defining its kernels) registers a cache locator that is used for
the functions of the ``xcsf_*.py`` modules only and stamps them with one hash over all of those
files, so that editing any of them recompiles all XCSF kernels. Other functions are untouched.

This relies on numba's cache-locator hook (``numba.core.caching.CacheImpl._locator_classes``,
``_CacheImpl`` in older releases); if it is missing, caching falls back to
numba's default behaviour and a warning says so.
"""

from __future__ import annotations

import functools
import hashlib
import os
import warnings
from pathlib import Path

from numba.core import caching

_DIR = Path(__file__).resolve().parent
#: the modules that define XCSF kernels or constants the kernels compile in
KERNEL_MODULES = ("xcsf_numba_cache", "xcsf_rng", "xcsf_params", "xcsf_population",
                  "xcsf_conditions", "xcsf_rls", "xcsf_deletion", "xcsf_ga",
                  "xcsf_compaction", "xcsf_core", "xcsf_single")  # fmt: skip
_FILES = tuple(_DIR / f"{m}.py" for m in KERNEL_MODULES)


@functools.lru_cache(maxsize=8)
def _stamp_of(stats: tuple) -> bytes:
    h = hashlib.sha256()
    for p in _FILES:
        h.update(p.name.encode())
        h.update(p.read_bytes())
    return h.digest()


def _stamp() -> bytes:
    """One content hash over every kernel module (re-read only when a file's stat changes)."""
    stats = tuple((st.st_mtime_ns, st.st_size) for st in (os.stat(p) for p in _FILES))
    return _stamp_of(stats)


def _is_kernel_file(py_file: str) -> bool:
    return Path(py_file).resolve() in _FILES


class _GroupStampMixin:
    def get_source_stamp(self) -> bytes:  # noqa: D102 - see module docstring
        return _stamp()


def _numba(name: str) -> type:
    """A numba caching class by its current name, or by its older underscored one."""
    return getattr(caching, name, None) or getattr(caching, "_" + name)


class _GroupUserProvided(_GroupStampMixin, _numba("UserProvidedCacheLocator")):
    @classmethod
    def from_function(cls, py_func, py_file):  # type: ignore[no-untyped-def]
        return super().from_function(py_func, py_file) if _is_kernel_file(py_file) else None


class _GroupInTree(_GroupStampMixin, _numba("InTreeCacheLocator")):
    @classmethod
    def from_function(cls, py_func, py_file):  # type: ignore[no-untyped-def]
        return super().from_function(py_func, py_file) if _is_kernel_file(py_file) else None


class _GroupUserWide(_GroupStampMixin, _numba("UserWideCacheLocator")):
    @classmethod
    def from_function(cls, py_func, py_file):  # type: ignore[no-untyped-def]
        return super().from_function(py_func, py_file) if _is_kernel_file(py_file) else None


def _register() -> None:
    impl = getattr(caching, "CacheImpl", None) or getattr(caching, "_CacheImpl", None)
    classes = getattr(impl, "_locator_classes", None)
    if not isinstance(classes, list) or os.environ.get("NUMBA_CACHE_LOCATOR_CLASSES"):
        warnings.warn(
            "redlearn XCSF: cannot register the grouped numba cache locator; editing one XCSF "
            "kernel module may leave stale compiled callers in the numba cache",
            RuntimeWarning,
            stacklevel=2,
        )
        return
    ours = [_GroupUserProvided, _GroupInTree, _GroupUserWide]
    if classes[: len(ours)] != ours:
        classes[:0] = ours


_register()
