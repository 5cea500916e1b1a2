"""Numba on-disk caching of redlearn's kernels: stamped by the content of every module a kernel
depends on, and shared between clones of the same sources.

**Grouped stamps.** numba's ``cache=True`` stamps a cached function with the content hash of the
one file that defines it. A kernel that calls kernels of other modules (XCSF's ``learn_stream``
calls the GA, which calls the conditions, ...; LWPR's update compiles in the record layout of
:mod:`redlearn.learners.lwpr.layout` and the stack arrays of
:mod:`redlearn.learners.stack_arrays`; the control loop calls :mod:`redlearn.control.linalg`)
embeds their compiled code or constants, yet is not recompiled when only those other files
change: it would silently keep running the old code. Each file of :data:`GROUPS` is stamped with
one hash over every file of its group, so that editing any file of a group recompiles all of
that group's kernels (the other groups' stay).

**Shared between clones.** numba keys its cache folder by the source file's *path*, so every
fresh clone (and every copy of the tree) compiled all the kernels again: about 3 CPU-minutes
on the development machine, half of a cold ``make unit``. The kernels of a group are instead
cached in a folder named after the group's content hash and numba's version,
``<root>/<group>-<hash>-<numba, llvmlite, numpy versions>/<folder of the file>``, where the root is
``$REDLEARN_NUMBA_CACHE`` or else ``$XDG_CACHE_HOME/redlearn/numba`` (``~/.cache/redlearn/numba``):
two clones of the same kernel sources share their compiled kernels, and an edit moves its group
to a new folder (the old one is left for the other clones; delete the root to reclaim the space,
about 15 MB per version of the sources). The compiled code is the same whichever clone
compiled it, so the numbers are too, bit for bit. ``REDLEARN_NUMBA_CACHE=off`` (or an
unwritable root) falls back to numba's folder next to the file, and ``NUMBA_CACHE_DIR`` keeps
its numba meaning and comes first.

Every kernel module imports this module before defining its kernels; other functions are
untouched. This relies on numba's cache-locator hook
(``numba.core.caching.CacheImpl._locator_classes``, ``_CacheImpl`` in older releases); if it is
missing, caching falls back to numba's default behaviour and a warning says so.
"""

from __future__ import annotations

import functools
import hashlib
import os
import warnings
from pathlib import Path

import numba
from numba.core import caching

_DIR = Path(__file__).resolve().parent
"""The ``redlearn`` package: the files of :data:`GROUPS` are relative to it."""

#: per group of kernels, the files (relative to the ``redlearn`` package) that define them or
#: the constants and intrinsics they compile in; this module is in each group
GROUPS: dict[str, tuple[str, ...]] = {
    "lwpr": ("numba_cache.py", "learners/stack_arrays.py", "learners/prefetch.py",
             "learners/lwpr/layout.py", "learners/lwpr/kernels.py"),
    "xcsf": ("numba_cache.py",) + tuple(
        f"learners/xcsf/{m}.py" for m in ("rng", "params", "population", "conditions", "rls",
                                          "deletion", "ga", "compaction", "core", "single")
    ),
    "ssgpr": ("numba_cache.py", "learners/ssgpr/kernels.py"),
    "semiparametric": ("numba_cache.py", "learners/semiparametric/kernels.py"),
    "control": ("numba_cache.py", "control/linalg.py", "control/loop.py"),
    "sim": ("numba_cache.py", "sim/arboris_backend.py", "sim/icub_controllers.py"),
    "vision": ("numba_cache.py", "vision/detection.py"),
    "ch7": ("numba_cache.py", "experiments/ch7/collisions.py"),
}
_GROUP_FILES = {g: tuple(_DIR / f for f in files) for g, files in GROUPS.items()}
#: the group of each kernel file (a file of every group, i.e. this one, defines no kernel)
_GROUP_OF = {p: g for g, files in _GROUP_FILES.items() for p in files}

ENV_ROOT = "REDLEARN_NUMBA_CACHE"
"""Environment variable: the shared cache's root folder, or ``off`` for numba's own folders."""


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
    """The group whose stamp a function defined in ``py_file`` gets, or None."""
    return _GROUP_OF.get(Path(py_file).resolve())


def shared_root() -> Path | None:
    """The root of the shared cache (``$REDLEARN_NUMBA_CACHE``, else the user's cache folder), or
    None when ``$REDLEARN_NUMBA_CACHE`` is ``off``, ``0``, ``none`` or empty."""
    env = os.environ.get(ENV_ROOT)
    if env is not None:
        if env.strip().lower() in ("", "0", "off", "none", "false"):
            return None
        return Path(env).expanduser()
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "redlearn" / "numba"


def shared_folder(group: str, root: Path) -> Path:
    """The folder of ``group``'s kernels under ``root``: named after its content and the
    versions of numba, llvmlite and numpy."""
    import llvmlite
    import numpy

    versions = f"numba{numba.__version__}-llvmlite{llvmlite.__version__}-numpy{numpy.__version__}"
    return root / f"{group}-{stamp(group).hex()[:16]}-{versions}"


class _GroupStampMixin:
    _group: str

    def get_source_stamp(self) -> bytes:  # noqa: D102 - see module docstring
        return stamp(self._group)


class _SharedCacheLocator(_GroupStampMixin, caching._CacheLocator):
    """The folder of :func:`shared_folder`, then the file's folder relative to the package."""

    def __init__(self, py_func, py_file: str, group: str, root: Path) -> None:
        self._py_file = py_file
        self._lineno = py_func.__code__.co_firstlineno
        self._group = group
        rel = Path(py_file).resolve().parent.relative_to(_DIR)
        self._cache_path = str(shared_folder(group, root) / rel)

    def get_cache_path(self) -> str:  # noqa: D102
        return self._cache_path

    def get_disambiguator(self) -> str:  # noqa: D102 - numba's: the first line of the function
        return str(self._lineno)

    @classmethod
    def from_function(cls, py_func, py_file):  # type: ignore[no-untyped-def]  # noqa: D102
        group = group_of(py_file)
        root = shared_root()
        if group is None or root is None:
            return None
        self = cls(py_func, py_file, group, root)
        try:
            self.ensure_cache_path()
        except OSError:  # not writable: the next locator (the file's __pycache__)
            return None
        return self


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


_LOCATORS = [_grouped("UserProvidedCacheLocator"), _SharedCacheLocator,
             _grouped("InTreeCacheLocator"), _grouped("UserWideCacheLocator")]


def _register() -> None:
    impl = getattr(caching, "CacheImpl", None) or getattr(caching, "_CacheImpl", None)
    classes = getattr(impl, "_locator_classes", None)
    if not isinstance(classes, list) or os.environ.get("NUMBA_CACHE_LOCATOR_CLASSES"):
        warnings.warn(
            "redlearn: cannot register the grouped numba cache locator; editing one kernel "
            "module may leave stale compiled callers in the numba cache",
            RuntimeWarning,
            stacklevel=2,
        )
        return
    if classes[: len(_LOCATORS)] != _LOCATORS:
        classes[:0] = _LOCATORS


_register()
