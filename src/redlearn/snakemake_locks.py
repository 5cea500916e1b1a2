"""Two Snakemake runs in one tree keep each other's locks.

Snakemake locks the files a run reads and writes in ``.snakemake/locks/<n>.<input|output>.lock``,
one file per kind and run, and a second run beside it is refused only when it would write what
the first has locked. Two profiles (``results/<p>``, ``data/<p>``, ``models/<p>``) can therefore
run at once in one tree. But Snakemake's file backend (``FilePersistence`` of 9.19-9.27) ends a
run by removing the whole ``locks`` folder, the other runs' locks with it:

* a run still starting (the folder made when it was created, its DAG being built) then fails
  writing its lock with ``FileNotFoundError: .snakemake/locks/0.input.lock``;
* a run already going on loses its locks, so a third run that would write its files is no
  longer refused;
* a run checking the locks (listing the files, then reading each) fails with
  ``FileNotFoundError`` on a lock file removed between the two.

It also picks a lock file's number by checking which names exist before it writes, so two runs
starting together can take the same number and one overwrite the other's lock.

:func:`share_lock_folder`, called at the top of the Snakefile (so every run of this workflow,
``redlearn run``, ``make reproduce`` or a plain ``snakemake``, has it before it locks), makes a
run remove only its own lock files and leave the folder, create its lock files exclusively
(``open(..., "x")``: a number taken meanwhile is skipped) in a folder it makes again if it was
removed, and read the others' locks skipping a file removed while it reads (its run ended).
``snakemake --unlock`` still removes every lock, as before. What a lock says and when it is
taken are Snakemake's own; in particular Snakemake's check that no live run has locked this
run's files, and its writing of this run's locks, are still two steps: two runs that would
write the same files and start at the same moment can both pass the check, as before.

A stale lock (a run killed with SIGKILL) is no longer swept away by the next run that ends:
``redlearn run`` and ``make reproduce`` remove it when no run is alive (:mod:`redlearn.locks`),
and ``snakemake --unlock`` does in any case.

Written for Snakemake 9.19-9.27, whose ``snakemake/persistence/file.py`` has the same lock code
(``pyproject.toml`` allows those).
"""

from __future__ import annotations

import contextlib
import os
import re
import shutil
from collections.abc import Iterable, Iterator

__all__ = ["share_lock_folder"]

#: a lock file's name, as Snakemake's pattern ``{n,[0-9]+}.<input|output>.lock`` matches it
_LOCK_NAME = re.compile(r"[0-9]+\.(input|output)\.lock")


def _write_locks(self, lock_type: str, keys: Iterable[str]) -> None:
    """This run's ``<n>.<lock_type>.lock``: the first free number, created exclusively."""
    keys = list(keys)
    if not keys:
        return
    text = "".join(f"{key}\n" for key in keys)  # what Snakemake writes
    n = 0
    while True:
        path = os.path.join(self._lockdir, f"{n}.{lock_type}.lock")
        os.makedirs(self._lockdir, exist_ok=True)  # removed by `snakemake --unlock`?
        try:
            lock = open(path, "x")  # noqa: SIM115 - closed below, or removed on error
        except FileExistsError:  # another run's
            n += 1
            continue
        except FileNotFoundError:  # the folder removed between the two lines: again
            continue
        self._lockfile[lock_type] = path  # removed by unlock() even if the write fails
        with lock:
            lock.write(text)
        return


def _read_locks(self) -> Iterator[tuple[str, str]]:
    """Every run's locks as ``(kind, file)``, the input locks first as in Snakemake; a lock file
    removed meanwhile is skipped."""
    try:
        names = sorted(os.listdir(self._lockdir))
    except FileNotFoundError:
        return
    for lock_type in ("input", "output"):
        for name in names:
            match = _LOCK_NAME.fullmatch(name)
            path = os.path.join(self._lockdir, name)
            if match is None or match[1] != lock_type or os.path.isdir(path):
                continue
            try:
                with open(path) as lock:
                    lines = lock.read().splitlines()
            except FileNotFoundError:  # its run ended
                continue
            for line in lines:
                yield lock_type, line.strip()


def _delete_locks(self) -> None:
    """Remove this run's lock files only; the folder and the other runs' locks stay."""
    for path in self._lockfile.values():
        with contextlib.suppress(FileNotFoundError):
            os.remove(path)
    self._lockfile.clear()


def _cleanup_locks(self) -> None:
    """``snakemake --unlock``: every lock of the tree removed, as Snakemake does (nothing with
    ``--nolock``, whose ``unlock`` is a no-op)."""
    if "unlock" in vars(self):  # replaced on the instance: nolock or warn-only
        self.unlock()
        return
    _delete_locks(self)
    if os.path.exists(self._lockdir):
        shutil.rmtree(self._lockdir)


def share_lock_folder() -> bool:
    """Make Snakemake's file backend keep the other runs' locks (module docstring). Returns
    False when it was already done in this process. Raises RuntimeError when the backend no
    longer has the methods this replaces (a Snakemake other than the 9.x ``pyproject.toml``
    allows): what they do would then have to be read again."""
    try:
        from snakemake.persistence.file import FilePersistence
    except ImportError as exc:
        raise RuntimeError(f"{exc}: redlearn.snakemake_locks was written for Snakemake "
                           "9.19-9.27 (snakemake/persistence/file.py)") from None

    missing = [name for name in ("_write_locks", "_read_locks", "_delete_locks", "cleanup_locks")
               if not hasattr(FilePersistence, name)]
    if missing:
        raise RuntimeError(f"snakemake's FilePersistence has no {', '.join(missing)}: "
                           "redlearn.snakemake_locks was written for Snakemake 9.19-9.27")
    if FilePersistence._write_locks is _write_locks:
        return False
    FilePersistence._write_locks = _write_locks
    FilePersistence._read_locks = _read_locks
    FilePersistence._delete_locks = _delete_locks
    FilePersistence.cleanup_locks = _cleanup_locks
    return True
