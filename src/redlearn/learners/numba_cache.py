"""Numba on-disk caching for the learners' kernels that notices edits in *any* kernel module.

numba's ``cache=True`` stamps a cached function with the content hash of the one file that
defines it. A kernel that calls kernels of other modules (XCSF's ``learn_stream`` calls the GA,
which calls the conditions, ...; LWPR's update compiles in the record layout of
:mod:`redlearn.learners.lwpr.layout` and the stack arrays of
:mod:`redlearn.learners.stack_arrays`) embeds their compiled code or constants, yet is not
recompiled when only those other files change: it would silently keep running the old code.

This module registers a cache locator, used for the functions of the files of :data:`GROUPS`
only, that stamps each of them with one hash over every file of its group, so that editing any
file of a learner's group recompiles all of that learner's kernels (the other learner's stay).
Every kernel module imports this module before defining its kernels; other functions are
untouched.

This relies on numba's cache-locator hook (``numba.core.caching.CacheImpl._locator_classes``,
``_CacheImpl`` in older releases); if it is missing, caching falls back to numba's default
behaviour and a warning says so.
"""

from __future__ import annotations

import functools
import hashlib
import os
import warnings
from pathlib import Path

from numba.core import caching

_DIR = Path(__file__).resolve().parent

#: per learner, the files (relative to ``learners/``) that define its kernels or the constants
#: and intrinsics its kernels compile in; this module is in each group
GROUPS: dict[str, tuple[str, ...]] = {
    "lwpr": ("numba_cache.py", "stack_arrays.py", "lwpr/layout.py", "lwpr/kernels.py"),
    "xcsf": ("numba_cache.py",) + tuple(
        f"xcsf/{m}.py" for m in ("rng", "params", "population", "conditions", "rls", "deletion",
                                 "ga", "compaction", "core", "single")
    ),
    "ssgpr": ("numba_cache.py", "ssgpr/kernels.py"),
    "semiparametric": ("numba_cache.py", "semiparametric/kernels.py"),
}
_GROUP_FILES = {g: tuple(_DIR / f for f in files) for g, files in GROUPS.items()}
#: the group of each kernel file (a file of every group, i.e. this one, defines no kernel)
_GROUP_OF = {p: g for g, files in _GROUP_FILES.items() for p in files}


@functools.lru_cache(maxsize=16)
def _stamp_of(group: str, stats: tuple) -> bytes:
    h = hashlib.sha256()
    for p in _GROUP_FILES[group]:
        h.update(str(p.relative_to(_DIR)).encode())
        h.update(p.read_bytes())
    return h.digest()


def stamp(group: str) -> bytes:
    """One content hash over every file of ``group`` (re-read only when a file's stat changes)."""
    files = _GROUP_FILES[group]
    stats = tuple((st.st_mtime_ns, st.st_size) for st in (os.stat(p) for p in files))
    return _stamp_of(group, stats)


def group_of(py_file: str) -> str | None:
    """The learner group whose stamp a function defined in ``py_file`` gets, or None."""
    return _GROUP_OF.get(Path(py_file).resolve())


class _GroupStampMixin:
    _group: str

    def get_source_stamp(self) -> bytes:  # noqa: D102 - see module docstring
        return stamp(self._group)


def _numba(name: str) -> type:
    """A numba caching class by its current name, or by its older underscored one."""
    return getattr(caching, name, None) or getattr(caching, "_" + name)


def _grouped(base: str) -> type:
    """``base`` (a numba locator class) restricted to the files of :data:`GROUPS`."""

    def from_function(cls, py_func, py_file):  # type: ignore[no-untyped-def]
        group = group_of(py_file)
        if group is None:
            return None
        self = super(new, cls).from_function(py_func, py_file)
        if self is not None:
            self._group = group
        return self

    new = type(f"_Group{base}", (_GroupStampMixin, _numba(base)),
               {"from_function": classmethod(from_function), "__module__": __name__})
    return new


_LOCATORS = [_grouped(b) for b in ("UserProvidedCacheLocator", "InTreeCacheLocator",
                                   "UserWideCacheLocator")]


def _register() -> None:
    impl = getattr(caching, "CacheImpl", None) or getattr(caching, "_CacheImpl", None)
    classes = getattr(impl, "_locator_classes", None)
    if not isinstance(classes, list) or os.environ.get("NUMBA_CACHE_LOCATOR_CLASSES"):
        warnings.warn(
            "redlearn learners: cannot register the grouped numba cache locator; editing one "
            "kernel module may leave stale compiled callers in the numba cache",
            RuntimeWarning,
            stacklevel=2,
        )
        return
    if classes[: len(_LOCATORS)] != _LOCATORS:
        classes[:0] = _LOCATORS


_register()
