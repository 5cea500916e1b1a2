"""``.npz`` files tagged with a format name and version in a JSON header, read back without
pickle: the file format of XCSF models and of the generated data sets. Reading checks the tag,
and anything else (truncated, foreign, another version) is a ``ValueError`` naming the file."""

from __future__ import annotations

import json
import zipfile
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any, TypeVar

import numpy as np

from redlearn.atomic import atomic_write

__all__ = ["write", "read", "rebuild"]

T = TypeVar("T")


def write(path: str | Path, fmt: str, version: int, meta: Mapping[str, Any],
          arrays: Mapping[str, np.ndarray]) -> None:
    """``arrays`` and a header ``{"format": fmt, "format_version": version, **meta}``, written
    whole or not at all (:func:`redlearn.atomic.atomic_write`)."""
    header = {"format": fmt, "format_version": version, **meta}
    with atomic_write(path) as fh:
        np.savez(fh, header=np.array(json.dumps(header, sort_keys=True)), **arrays)


def read(path: str | Path, fmt: str, version: int, kind: str
         ) -> tuple[dict[str, Any], dict[str, np.ndarray]]:
    """(header, arrays) of a file of format ``fmt`` and ``version``; ``kind`` names what it is
    in the errors ("saved redlearn.xcsf model")."""
    try:
        data = np.load(path, allow_pickle=False)
    except FileNotFoundError:
        raise
    except (ValueError, OSError, EOFError, zipfile.BadZipFile, KeyError) as exc:
        raise ValueError(f"{path}: not a {kind} ({exc})") from exc
    if not isinstance(data, np.lib.npyio.NpzFile):
        raise ValueError(f"{path}: not a {kind} (not an .npz archive)")
    try:
        with data:
            arrays = {k: data[k] for k in data.files}
    except (ValueError, OSError, EOFError, zipfile.BadZipFile, KeyError) as exc:
        raise ValueError(f"{path}: not a {kind} ({exc})") from exc
    if "header" not in arrays:
        raise ValueError(f"{path}: not a {kind} (no header)")
    try:
        header = json.loads(str(arrays.pop("header")[()]))
    except (json.JSONDecodeError, TypeError, ValueError) as exc:
        raise ValueError(f"{path}: not a {kind} (bad header)") from exc
    if not isinstance(header, dict) or header.get("format") != fmt:
        raise ValueError(f"{path}: not a {kind} (format {header!r:.80})")
    if header.get("format_version") != version:
        raise ValueError(f"{path}: {fmt} format version {header.get('format_version')!r} is not "
                         f"supported (this code reads version {version})")
    return header, arrays


def rebuild(build: Callable[[], T], path: str | Path, kind: str) -> T:
    """``build()``, the object of a file's header and arrays: its own ``ValueError`` passes,
    any other error (a missing key, a wrong type) is a ``ValueError`` naming the file as a
    corrupt ``kind``."""
    try:
        return build()
    except ValueError:
        raise
    except Exception as exc:  # missing keys, wrong types...
        raise ValueError(f"{path}: corrupt {kind} ({type(exc).__name__}: {exc})") from exc
