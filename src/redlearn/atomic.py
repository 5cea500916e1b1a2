"""Files written whole or not at all: a save that fails (a full disk, a kill) leaves the file
that was there before, never a truncated one that a later run would take as finished.

A write that fails for want of space (``ENOSPC``, a quota's ``EDQUOT``, a file-size limit's
``EFBIG``) raises :class:`DiskFullError`, an ``OSError`` whose message names the file and
says that the disk is full; the temporary file is removed, so the space it took is freed.
"""

from __future__ import annotations

import errno
import os
import tempfile
from collections.abc import Iterator, Mapping
from contextlib import ExitStack, contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Any, BinaryIO

if TYPE_CHECKING:
    import pandas as pd

__all__ = ["DiskFullError", "NO_SPACE", "disk_full", "atomic_write", "write_bytes", "write_text",
           "write_parquet", "write_together"]

#: the errors of a write that found no room: no space, a quota, a file-size limit
NO_SPACE = frozenset({errno.ENOSPC, errno.EDQUOT, errno.EFBIG})


class DiskFullError(OSError):
    """A file could not be written for want of space; the message names it."""


def disk_full(exc: OSError, what: str, after: str = "",
              filename: str | Path | None = None) -> DiskFullError:
    """The :class:`DiskFullError` of ``exc`` (a write that found no room): "the disk is full:
    <what> failed (<the system's reason>)<after>"."""
    return DiskFullError(exc.errno, f"the disk is full: {what} failed ({exc.strerror or exc})"
                         f"{after}", None if filename is None else str(filename))


def _disk_full(exc: OSError, path: Path) -> DiskFullError:
    return disk_full(exc, f"writing {path}", "; the file is as it was before (no partial file "
                     "is left). Free some space and rerun the same command", path)


@contextmanager
def atomic_write(path: str | Path) -> Iterator[BinaryIO]:
    """A binary file handle whose content replaces ``path`` only when the block succeeds (a
    temporary file in the same folder, flushed to disk, then renamed over ``path``)."""
    path = Path(path)
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".part", dir=path.parent)
    except OSError as exc:
        if exc.errno in NO_SPACE:
            raise _disk_full(exc, path) from exc
        raise
    try:
        with os.fdopen(fd, "wb") as fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    except OSError as exc:
        Path(tmp).unlink(missing_ok=True)
        if exc.errno in NO_SPACE and not isinstance(exc, DiskFullError):
            raise _disk_full(exc, path) from exc
        raise
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_bytes(path: str | Path, data: bytes) -> None:
    """``data`` as the whole content of ``path`` (:func:`atomic_write`)."""
    with atomic_write(path) as fh:
        fh.write(data)


def write_text(path: str | Path, text: str) -> None:
    """``text`` in UTF-8 as the whole content of ``path`` (:func:`atomic_write`)."""
    write_bytes(path, text.encode("utf-8"))


def write_together(contents: Mapping[str | Path, bytes]) -> None:
    """Several files that go together (the ledger's CSV and Markdown): each is written whole
    to its temporary file, flushed to disk, and only then are they renamed, so that a write
    that fails changes none of them."""
    with ExitStack() as stack:
        for path, data in contents.items():
            fh = stack.enter_context(atomic_write(path))
            fh.write(data)
            fh.flush()  # no room: its atomic_write says so, naming this file
            os.fsync(fh.fileno())


def write_parquet(frame: pd.DataFrame, path: str | Path, **kwargs: Any) -> None:
    """``frame.to_parquet(path, **kwargs)``, written whole or not at all."""
    with atomic_write(path) as fh:
        frame.to_parquet(fh, **kwargs)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
