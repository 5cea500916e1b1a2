"""Two Snakemake runs in one tree keep each other's locks.

Snakemake locks the files a run reads and writes in ``.snakemake/locks/<n>.<input|output>.lock``,
one file per kind and run, and a second run beside it is refused only when it would write what
the first has locked. Two profiles (``results/<p>``, ``data/<p>``, ``models/<p>``) can therefore
run at once in one tree. But Snakemake 9's file backend (``FilePersistence``, 9.27) ends a run
by removing the whole ``locks`` folder, the other runs' locks with it:

* a run still starting (the folder made when it was created, its DAG being built) then fails
  writing its lock with ``FileNotFoundError: .snakemake/locks/0.input.lock``;
* a run already going on loses its locks, so a third run that would write its files is no
  longer refused.

It also picks a lock file's number by checking which names exist before it writes, so two runs
starting together can take the same number and one overwrite the other's lock.

:func:`share_lock_folder`, called at the top of the Snakefile (so every run of this workflow,
``redlearn run``, ``make reproduce`` or a plain ``snakemake``, has it before it locks), makes a
run remove only its own lock files and leave the folder, and create its lock files exclusively
(``open(..., "x")``: a number taken meanwhile is skipped) in a folder it makes again if it was
removed. ``snakemake --unlock`` still removes every lock, as before. What a lock says and when it
is taken are Snakemake's own.
"""

from __future__ import annotations

import contextlib
import os
import shutil
from collections.abc import Iterable
from itertools import count

__all__ = ["share_lock_folder"]

_MARK = "_redlearn_shared_lock_folder"


def _write_locks(self, lock_type: str, keys: Iterable[str]) -> None:
    """This run's ``<n>.<lock_type>.lock``: the first free number, created exclusively."""
    keys = list(keys)
    if not keys:
        return
    text = "".join(f"{key}\n" for key in keys)
    for n in count(0):
        path = os.path.join(self._lockdir, f"{n}.{lock_type}.lock")
        os.makedirs(self._lockdir, exist_ok=True)  # removed by `snakemake --unlock` meanwhile
        try:
            with open(path, "x") as lock:
                lock.write(text)
        except FileExistsError:  # another run's
            continue
        self._lockfile[lock_type] = path
        return


def _delete_locks(self) -> None:
    """Remove this run's lock files only; the folder and the other runs' locks stay."""
    for path in self._lockfile.values():
        with contextlib.suppress(FileNotFoundError):
            os.remove(path)
    self._lockfile.clear()


def _cleanup_locks(self) -> None:
    """``snakemake --unlock``: every lock of the tree removed, as Snakemake does."""
    _delete_locks(self)
    if os.path.exists(self._lockdir):
        shutil.rmtree(self._lockdir)


def share_lock_folder() -> bool:
    """Make Snakemake's file backend keep the other runs' locks (module docstring). Returns
    False when it was already done in this process. Raises RuntimeError when the backend no
    longer has the methods this replaces (a Snakemake other than the 9.x ``pyproject.toml``
    allows): what they do would then have to be read again."""
    from snakemake.persistence.file import FilePersistence

    if getattr(FilePersistence, _MARK, False):
        return False
    missing = [name for name in ("_write_locks", "_delete_locks", "cleanup_locks")
               if not hasattr(FilePersistence, name)]
    if missing:
        raise RuntimeError(f"snakemake's FilePersistence has no {', '.join(missing)}: "
                           "redlearn.snakemake_locks was written for Snakemake 9.27")
    FilePersistence._write_locks = _write_locks
    FilePersistence._delete_locks = _delete_locks
    FilePersistence.cleanup_locks = _cleanup_locks
    setattr(FilePersistence, _MARK, True)
    return True
