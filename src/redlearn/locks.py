"""Stale Snakemake locks: found, reported and removed, never under a live run.

Snakemake locks its working directory (``.snakemake/locks/*.lock``) for a run and removes the locks
when it exits (only its own: :mod:`redlearn.snakemake_locks`). A run killed with SIGKILL (an
out-of-memory kill, a ``kill -9``, a lost node) cannot remove them, and the next run stops with
"Directory cannot be locked" until the user runs ``snakemake --unlock``. ``redlearn run`` and ``make
reproduce`` call :func:`clear_stale_lock` first: when the directory is locked but no process of a
Snakemake run (the Snakemake process itself, or a job it started) is alive in it, the locks are
stale and are removed, with a message. When such a process is alive the locks are left alone, and
the new run goes on: Snakemake runs it beside the live one when they write different files (two
profiles, two chapters) and refuses it, as it should, when they would write the same ones. Processes
are found through ``/proc`` (Linux); where there is no ``/proc``, nothing is unlocked.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable
from pathlib import Path

__all__ = ["lock_files", "live_runs", "clear_stale_lock", "main"]


def lock_files(root: str | Path) -> list[Path]:
    """The Snakemake lock files of the working directory ``root``."""
    return sorted((Path(root) / ".snakemake" / "locks").glob("*.lock"))


def _is_run_process(cmdline: list[str]) -> bool:
    """Snakemake itself, or a job it started (its scripts live in ``.snakemake/scripts``)."""
    for arg in cmdline:
        name = os.path.basename(arg)
        if name == "snakemake" or name.startswith("snakemake-") or ".snakemake/scripts/" in arg:
            return True  # also `python -m snakemake`: its argument is "snakemake"
    return False


def live_runs(root: str | Path, proc: str | Path = "/proc") -> list[int] | None:
    """PIDs of the processes of a Snakemake run working in ``root`` (this process excluded);
    None when processes cannot be listed (no ``/proc``)."""
    proc = Path(proc)
    if not proc.is_dir():
        return None
    root = Path(root).resolve()
    pids = []
    for entry in proc.iterdir():
        if not entry.name.isdigit() or int(entry.name) == os.getpid():
            continue
        try:
            cwd = Path(os.readlink(entry / "cwd"))
            raw = (entry / "cmdline").read_bytes()
        except OSError:  # exited meanwhile, or not ours to read
            continue
        if cwd != root and root not in cwd.parents:
            continue
        cmdline = [a.decode(errors="replace") for a in raw.split(b"\0") if a]
        if _is_run_process(cmdline):
            pids.append(int(entry.name))
    return sorted(pids)


def clear_stale_lock(root: str | Path, say: Callable[[str], None] | None = None) -> str:
    """Remove the locks of ``root`` if no Snakemake run is alive there. Returns ``"free"`` (no
    lock), ``"unlocked"`` (stale locks removed), ``"live"`` (a live run holds them: kept) or
    ``"unknown"`` (processes cannot be listed: kept)."""
    say = say or (lambda msg: print(msg, file=sys.stderr, flush=True))
    locks = lock_files(root)
    if not locks:
        return "free"
    pids = live_runs(root)
    where = Path(root) / ".snakemake" / "locks"
    if pids is None:
        say(f"redlearn: {where} is locked and this system cannot list processes; if no run is "
            "alive, unlock with `snakemake --unlock --configfile workflow/config/<profile>.yaml`")
        return "unknown"
    if pids:
        say(f"redlearn: a Snakemake run is alive in {root} (pid {', '.join(map(str, pids))}); "
            "its lock is kept (Snakemake refuses this run only if it would write the same files)")
        return "live"
    for path in locks:
        path.unlink(missing_ok=True)
    say(f"redlearn: stale Snakemake lock in {where} (left by a run that was killed; no "
        "Snakemake process is alive in this directory): unlocked")
    return "unlocked"


def main(argv: list[str] | None = None) -> int:
    """``python -m redlearn.locks [ROOT]``: clear a stale lock; exit 0 (a live run's lock is
    kept, and Snakemake itself refuses a run whose files another run has locked)."""
    argv = sys.argv[1:] if argv is None else argv
    from redlearn.paths import find_project_root

    root = find_project_root(argv[0] if argv else None)
    clear_stale_lock(root)
    return 0


if __name__ == "__main__":
    sys.exit(main())
