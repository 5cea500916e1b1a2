"""Checksums of the generated data sets and learnt models, so that a corrupted one (truncated,
bit-flipped, another profile's copied in its place) is found and regenerated, not read.

Every job that writes under ``data/<profile>/`` or ``models/<profile>/`` removes the records
of its outputs when it starts (:func:`forget`) and records, when it succeeds, a sidecar
``.<name>.sha256`` beside each such file: its path, size and SHA-256 (:func:`record`; both
called by :func:`redlearn.smk.logged`), so that a check during another run never takes a file
being rewritten for a corrupted one. Before a run, ``redlearn run`` and
``make reproduce`` call :func:`repair`: a file whose content no longer matches its record is
removed with its sidecar and named, and the run asks Snakemake for it (which then reruns
what reads it, its input being newer). A file without a record (written by hand, or by an
older tree) is left alone. A job that still reads a bad file fails with an error naming it,
to which :func:`regenerate_hint` adds the command that regenerates it.

    python -m redlearn.integrity --profile quick [--root .] [--check]

(prints the removed files on stdout, one a line, for the run to ask Snakemake for them: a
missing intermediate file is not regenerated when what reads it is up to date).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import re
import sys
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

from redlearn.atomic import write_text

__all__ = ["GENERATED", "sidecar", "record", "forget", "Problem", "verify", "repair",
           "repair_named", "regenerate_hint"]

FORMAT, VERSION = "redlearn.checksum", 1
#: the folders of generated inputs: data sets and learnt models, one subfolder per profile
GENERATED = ("data", "models")


def sidecar(path: str | Path) -> Path:
    """The checksum record of ``path``: ``.<name>.sha256`` beside it."""
    path = Path(path)
    return path.with_name(f".{path.name}.sha256")


def _sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _generated(path: str | Path) -> bool:
    parts = Path(path).parts
    return len(parts) > 2 and parts[0] in GENERATED and not Path(path).is_absolute()


def record(paths: Iterable[str | Path]) -> list[Path]:
    """Record the checksum of each of ``paths`` (relative to the project root, the working
    folder of a job) that lies under ``data/`` or ``models/``; return the sidecars written."""
    written = []
    for p in paths:
        path = Path(p)
        if not _generated(path) or not path.is_file():
            continue
        entry = {"format": FORMAT, "format_version": VERSION, "path": path.as_posix(),
                 "size": path.stat().st_size, "sha256": _sha256(path)}
        write_text(sidecar(path), json.dumps(entry, sort_keys=True) + "\n")
        written.append(sidecar(path))
    return written


def forget(paths: Iterable[str | Path]) -> None:
    """Remove the records of ``paths`` (a job about to rewrite them): while the job runs, a
    file it has replaced is never checked against the record of the file before it."""
    for p in paths:
        if _generated(p):
            sidecar(p).unlink(missing_ok=True)


@dataclass(frozen=True)
class Problem:
    """A generated file that does not match its record, and why."""

    path: Path
    why: str

    def __str__(self) -> str:
        return f"{self.path}: {self.why}"


def _check(root: Path, side: Path) -> Problem | None:
    target = side.with_name(side.name[1:-len(".sha256")])
    rel = target.relative_to(root).as_posix()
    try:
        text = side.read_text(encoding="utf-8")
    except FileNotFoundError:
        return None  # its job has just forgotten it: the file is being rewritten
    try:
        entry = json.loads(text)
        ok = (entry["format"] == FORMAT and entry["format_version"] == VERSION
              and isinstance(entry["sha256"], str) and isinstance(entry["size"], int))
    except (OSError, ValueError, KeyError, TypeError):
        ok = False
    if not ok:
        return Problem(target, f"its checksum record {side.name} is unreadable")
    if not target.is_file():
        return None  # removed: Snakemake regenerates it (its stale record goes with repair)
    if entry["path"] != rel:
        return Problem(target, f"its record is of {entry['path']} (a copied record)")
    size = target.stat().st_size
    if size != entry["size"]:
        return Problem(target, f"{size} bytes, its job wrote {entry['size']} (truncated or "
                       "replaced)")
    if _sha256(target) != entry["sha256"]:
        return Problem(target, "its content differs from what its job wrote (corrupted, or "
                       "another file put in its place)")
    return None


def _sidecars(root: Path, profile: str) -> list[Path]:
    return sorted(s for folder in GENERATED for s in (root / folder / profile).rglob(".*.sha256"))


def verify(root: str | Path, profile: str) -> list[Problem]:
    """Every generated file of ``profile`` whose content does not match its record."""
    root = Path(root).resolve()
    return [p for s in _sidecars(root, profile) if (p := _check(root, s)) is not None]


def repair(root: str | Path, profile: str) -> list[Problem]:
    """Remove every generated file of ``profile`` that does not match its record, with its
    record (and the records of files no longer there), so that the next run regenerates it;
    return what was removed."""
    root = Path(root).resolve()
    problems = []
    for side in _sidecars(root, profile):
        problem = _check(root, side)
        target = side.with_name(side.name[1:-len(".sha256")])
        if problem is not None and not side.exists():
            continue  # forgotten while it was read: a job is rewriting the file
        if problem is not None:
            target.unlink(missing_ok=True)
            problems.append(problem)
        if problem is not None or not target.exists():
            side.unlink(missing_ok=True)
    return problems


_GENERATED_PATH = re.compile(r"(?:^|[\s'\"(/])((?:data|models)/([A-Za-z0-9_-]+)/[^\s'\":,)]+)")


def regenerate_hint(message: str) -> str | None:
    """For an error message naming a generated file, how to regenerate it (None otherwise)."""
    match = _GENERATED_PATH.search(message)
    if match is None:
        return None
    path, profile = match.group(1), match.group(2)
    return (f"{path} is a generated file: regenerate it with `.venv/bin/snakemake --configfile "
            f"workflow/config/{profile}.yaml --force {path}` and rerun the same command; or "
            f"`redlearn run --profile {profile}`, which removes and regenerates every data or "
            "model file that no longer matches its recorded checksum")


def repair_named(root: str | Path, profile: str) -> list[str]:
    """:func:`repair`, each removed file named on stderr; returns their paths relative to
    ``root``, for the run to ask Snakemake for them."""
    root = Path(root).resolve()
    removed = []
    for p in repair(root, profile):
        rel = p.path.relative_to(root).as_posix()
        print(f"redlearn: removed {rel} ({p.why}); the run regenerates it", file=sys.stderr)
        removed.append(rel)
    return removed


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m redlearn.integrity",
                                     description="check (and repair) the generated data "
                                     "sets and models of a profile against their checksums")
    parser.add_argument("--profile", required=True)
    parser.add_argument("--root", default=".")
    parser.add_argument("--check", action="store_true",
                        help="only list the bad files (exit 1 if any); do not remove them")
    args = parser.parse_args(argv)
    if args.check:
        problems = verify(args.root, args.profile)
        for p in problems:
            print(f"redlearn.integrity: {p}", file=sys.stderr)
        return 1 if problems else 0
    for rel in repair_named(args.root, args.profile):
        print(rel)  # stdout: the files to ask Snakemake for (make reproduce does)
    return 0


if __name__ == "__main__":
    sys.exit(main())
