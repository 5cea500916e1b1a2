"""Runs in one tree keep each other's Snakemake locks (redlearn.snakemake_locks).

Snakemake 9's file backend ends a run by removing the whole ``.snakemake/locks`` folder: a run
still starting then fails to lock (``FileNotFoundError``, seen in CI with two profiles at once),
and a run going on loses its locks. With :func:`share_lock_folder` (the Snakefile's) a run
removes only its own locks; ``snakemake --unlock`` removes them all.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

CHILD = Path(__file__).with_name("snakemake_locks_child.py")
LOCKS_OF_C = ["input:data/c.npz", "output:models/c.npz", "output:results/c.json"]


def _three_runs(root: Path, mode: str) -> dict:
    done = subprocess.run([sys.executable, str(CHILD), str(root), mode], capture_output=True,
                          text=True)
    assert done.returncode == 0, done.stderr[-3000:]
    return json.loads(done.stdout.strip().splitlines()[-1])


def test_plain_snakemake_removes_the_other_runs_locks(tmp_path: Path) -> None:
    """The Snakemake bug the module works around: if this fails, Snakemake no longer has it and
    redlearn.snakemake_locks can go."""
    plain = _three_runs(tmp_path, "plain")
    assert plain["error"] == "FileNotFoundError"  # B could not lock once A had ended
    assert plain["left"] == []  # and B's end took C's locks with it


def test_a_run_that_ends_leaves_the_other_runs_locks(tmp_path: Path) -> None:
    shared = _three_runs(tmp_path, "shared")
    assert shared["error"] is None
    assert shared["left"] == LOCKS_OF_C
    # B took the numbers A freed, C the next ones; B's end left C's
    assert shared["files"] == ["1.input.lock", "1.output.lock"]


def _shared(path: Path):
    """A lock holder of the shared backend in ``path``."""
    from snakemake.persistence.file import FilePersistence

    from redlearn.snakemake_locks import share_lock_folder

    share_lock_folder()
    return FilePersistence(path=path / ".snakemake")


def test_a_lock_file_taken_is_never_overwritten(tmp_path: Path,
                                                monkeypatch: pytest.MonkeyPatch) -> None:
    run = _shared(tmp_path)
    locks = tmp_path / ".snakemake" / "locks"
    (locks / "0.output.lock").write_text("results/other.json\n")
    with monkeypatch.context() as m:  # as if the other run took 0 just after a check
        m.setattr(os.path, "exists", lambda p: False)
        run._write_locks("output", ["results/mine.json"])
    assert (locks / "0.output.lock").read_text() == "results/other.json\n"
    assert (locks / "1.output.lock").read_text() == "results/mine.json\n"
    run.unlock()
    assert sorted(p.name for p in locks.iterdir()) == ["0.output.lock"]
    # removed under it (`snakemake --unlock` elsewhere): the folder is made again
    run.cleanup_locks()
    assert not locks.exists()
    run._write_locks("input", ["data/mine.npz"])
    assert (locks / "0.input.lock").read_text() == "data/mine.npz\n"


def test_a_lock_file_removed_while_the_locks_are_read_is_skipped(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    run = _shared(tmp_path)
    run._write_locks("output", ["results/mine.json"])
    listdir = os.listdir
    with monkeypatch.context() as m:  # listed, then removed by its run before it is read
        m.setattr(os, "listdir", lambda p: [*listdir(p), "5.output.lock"])
        assert list(run._read_locks()) == [("output", "results/mine.json")]


def test_unlock_still_removes_every_lock_and_nolock_none(tmp_path: Path) -> None:
    from snakemake.persistence.file import FilePersistence

    a, b = _shared(tmp_path), _shared(tmp_path)
    a._write_locks("output", ["results/a.json"])
    b._write_locks("output", ["results/b.json"])
    FilePersistence(path=tmp_path / ".snakemake", nolock=True).cleanup_locks()  # a no-op
    assert len(list(_shared(tmp_path)._read_locks())) == 2
    FilePersistence(path=tmp_path / ".snakemake").cleanup_locks()  # what --unlock calls
    assert list(_shared(tmp_path)._read_locks()) == []


def test_installing_twice_is_a_no_op_and_a_foreign_backend_is_refused(
        monkeypatch: pytest.MonkeyPatch) -> None:
    from snakemake.persistence import file

    from redlearn import snakemake_locks

    snakemake_locks.share_lock_folder()
    assert snakemake_locks.share_lock_folder() is False

    class Other:  # a backend without the methods replaced
        pass

    monkeypatch.setattr(file, "FilePersistence", Other)
    with pytest.raises(RuntimeError, match="_write_locks, _read_locks, _delete_locks, cleanup"):
        snakemake_locks.share_lock_folder()
    monkeypatch.setitem(sys.modules, "snakemake.persistence.file", None)  # before 9.19
    with pytest.raises(RuntimeError, match="written for Snakemake 9.19-9.27"):
        snakemake_locks.share_lock_folder()
