"""Faults in the middle of work (issue 30 §2; the README's "What is guaranteed").

* A write that runs out of space (the kernel's file-size limit in a child process, a write
  that fails after N bytes; with root, a real full tmpfs) fails with an error that says the
  disk is full and names the file, leaves the previous file as it was and no partial file,
  and the same write once there is room gives the same bytes: models (LWPR, XCSF), data
  sets, parquet time series, per-run metrics and the ledger.
* A corrupted data set or model (truncated, bit-flipped, another profile's put in its place)
  is found against the checksum its job recorded, and ``redlearn run`` removes and
  regenerates it, bit for bit; a job that reads a bad generated file fails with an error
  naming the file and the command that regenerates it.
* Two runs at once, in one tree (two profiles) and in two trees sharing one numba cache
  folder, both finish with the results of a run alone.

The tests that need root (a tmpfs) run with ``REDLEARN_ROOT_TESTS=1`` (``make test-slurm``).
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from trees import copy_tree

from redlearn import integrity
from redlearn.learners import LWPR

ROOT = Path(__file__).resolve().parents[1]
CHILD = Path(__file__).with_name("disk_full_child.py")
KINDS = {"lwpr": "model.npz", "xcsf": "model.npz", "data": "seed0.npz",
         "parquet": "timeseries.parquet", "ledger": "claims.csv", "metrics": "metrics.json"}
#: the quick profile's cheap stochastic jobs (those of test_reliability) and their files
QUICK = ["results/quick/ch6/lwpr/id_bootstrap/trial1/metrics.json",
         "results/quick/ch5/init/seed0/metrics_lwpr_elbow.json"]
QUICK_FILES = [*QUICK, "results/quick/ch6/lwpr/id_bootstrap/trial1/curve.csv",
               "models/quick/ch5/lwpr/elbow_seed0.npz", "data/quick/ch5/init/seed0.npz"]
MODEL = "models/quick/ch5/lwpr/elbow_seed0.npz"
#: a full-profile job as cheap (its data set and one LWPR inverse-dynamics bootstrap)
FULL = "results/full/ch6/lwpr/id_bootstrap/trial1/metrics.json"
root_only = pytest.mark.skipif(
    os.environ.get("REDLEARN_ROOT_TESTS") != "1" or os.geteuid() != 0,
    reason="needs root and REDLEARN_ROOT_TESTS=1 (make test-slurm): it mounts a tmpfs")


def _sha(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _child(kind: str, path: Path, *flags: str) -> dict:
    done = subprocess.run([sys.executable, str(CHILD), kind, str(path), *flags],
                          capture_output=True, text=True, cwd=path.parent)
    assert done.returncode == 0, done.stderr[-3000:]
    return json.loads(done.stdout.strip().splitlines()[-1])


def run(root: Path, profile: str, targets: list[str], **env: str) -> subprocess.Popen:
    """``redlearn run`` of ``targets`` on one core, started (not waited for)."""
    cmd = [sys.executable, "-m", "redlearn.cli", "run", "--profile", profile, "--cores", "1",
           "--root", str(root)]
    for target in targets:
        cmd += ["--target", target]
    return subprocess.Popen(cmd, cwd=root, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, env={**os.environ, **env})


def finished(proc: subprocess.Popen) -> str:
    out, _ = proc.communicate()
    assert proc.returncode == 0, out[-4000:]
    return out


def digests(root: Path, files: list[str]) -> dict[str, str]:
    return {f: _sha(root / f) for f in files}


@pytest.fixture(scope="module")
def quick_alone(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The quick jobs run alone in a copy of the tree: the reference of the other runs."""
    root = copy_tree(tmp_path_factory.mktemp("alone") / "tree")
    finished(run(root, "quick", QUICK))
    return root


# --- a full disk -------------------------------------------------------------------------------

@pytest.mark.parametrize("kind", sorted(KINDS))
def test_a_write_out_of_space_names_the_file_and_leaves_the_previous_one(tmp_path: Path,
                                                                         kind: str) -> None:
    path = tmp_path / KINDS[kind]
    result = _child(kind, path)  # writes a small version, then fails writing a large one
    assert not result["ok"], "the write past the file-size limit succeeded"
    assert result["type"] == "DiskFullError"
    assert "the disk is full" in result["message"] and path.name in result["message"]
    before = _sha(path)
    assert path.stat().st_size < result["limit"]  # the small version, whole
    assert not [p.name for p in tmp_path.iterdir() if p.name.endswith(".part")]
    # with room again, the same write gives the bytes of a write that never failed
    assert _child(kind, path, "--no-limit")["ok"]
    fresh = tmp_path / "fresh" / KINDS[kind]
    fresh.parent.mkdir()
    assert _child(kind, fresh, "--no-limit")["ok"]
    assert _sha(path) == _sha(fresh) != before


@root_only
def test_a_job_on_a_full_tmpfs_fails_saying_so_and_completes_once_there_is_room(
        tmp_path: Path, quick_alone: Path) -> None:
    root = copy_tree(tmp_path / "tree")
    models = root / "models"
    models.mkdir()
    subprocess.run(["mount", "-t", "tmpfs", "-o", "size=1m", "tmpfs", str(models)], check=True)
    try:
        proc = run(root, "quick", [MODEL])
        out, _ = proc.communicate()
        assert proc.returncode != 0
        assert "the disk is full" in out and "elbow_seed0.npz" in out, out[-3000:]
        assert not (root / MODEL).exists()
        assert not list((root / MODEL).parent.glob(".*.part"))
        subprocess.run(["mount", "-o", "remount,size=64m", str(models)], check=True)
        finished(run(root, "quick", [MODEL]))
        assert _sha(root / MODEL) == _sha(quick_alone / MODEL)
    finally:
        subprocess.run(["umount", str(models)], check=False)


@root_only
def test_the_ledger_on_a_full_tmpfs_stays_the_previous_one(tmp_path: Path) -> None:
    import pandas as pd

    from redlearn.atomic import DiskFullError
    from redlearn.claims import write_ledger

    disk = tmp_path / "disk"
    disk.mkdir()
    subprocess.run(["mount", "-t", "tmpfs", "-o", "size=256k", "tmpfs", str(disk)], check=True)
    try:
        small = pd.DataFrame({"claim_id": ["a"], "verdict": ["reproduced"]})
        large = pd.DataFrame({"claim_id": [f"c{i}" for i in range(20000)], "verdict": "x"})
        write_ledger(small, disk / "claims.csv", disk / "claims.md")
        before = {n: _sha(disk / n) for n in ("claims.csv", "claims.md")}
        with pytest.raises(DiskFullError, match="the disk is full.*claims"):
            write_ledger(large, disk / "claims.csv", disk / "claims.md")
        assert {n: _sha(disk / n) for n in before} == before  # neither file changed
        assert sorted(p.name for p in disk.iterdir()) == ["claims.csv", "claims.md"]
    finally:
        subprocess.run(["umount", str(disk)], check=False)


# --- corrupted files ---------------------------------------------------------------------------

def _generated(root: Path, rel: str, content: bytes) -> Path:
    path = root / rel
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(content)
    return path


@pytest.mark.parametrize("fault", ["truncated", "bit-flipped", "another profile's"])
def test_a_corrupted_generated_file_is_found_and_removed(tmp_path: Path, monkeypatch,
                                                         fault: str) -> None:
    monkeypatch.chdir(tmp_path)
    good = bytes(range(256)) * 64
    quick = _generated(tmp_path, "data/quick/ch6/id_seed0.npz", good)
    other = _generated(tmp_path, "data/full/ch6/id_seed0.npz", good[::-1])
    untouched = _generated(tmp_path, "models/quick/ch5/m.npz", good)
    assert len(integrity.record(["data/quick/ch6/id_seed0.npz", "data/full/ch6/id_seed0.npz",
                                 "models/quick/ch5/m.npz", "results/quick/x.json"])) == 3
    assert integrity.verify(tmp_path, "quick") == []
    if fault == "truncated":
        quick.write_bytes(good[:1000])
    elif fault == "bit-flipped":
        flipped = bytearray(good)
        flipped[5000] ^= 0x10
        quick.write_bytes(bytes(flipped))
    else:
        shutil.copy(other, quick)  # same size, another content
    problems = integrity.verify(tmp_path, "quick")
    assert [p.path for p in problems] == [quick.resolve()]
    assert integrity.verify(tmp_path, "full") == []
    removed = integrity.repair(tmp_path, "quick")
    assert [p.path for p in removed] == [quick.resolve()]
    assert not quick.exists() and not integrity.sidecar(quick).exists()
    assert untouched.read_bytes() == good and integrity.verify(tmp_path, "quick") == []


def test_a_job_forgets_the_records_of_what_it_rewrites_until_it_succeeds(
        tmp_path: Path, monkeypatch) -> None:
    from redlearn.smk import logged

    monkeypatch.chdir(tmp_path)
    rel = "models/quick/ch5/m.npz"
    path = _generated(tmp_path, rel, b"old")
    integrity.record([rel])
    with pytest.raises(RuntimeError), logged(str(tmp_path / "a.log"), [rel]):
        path.write_bytes(b"new, being written")  # another run checks now: no record, no removal
        assert integrity.repair(tmp_path, "quick") == [] and path.exists()
        raise RuntimeError("the job fails")
    assert not integrity.sidecar(path).exists()  # a failed job records nothing
    with logged(str(tmp_path / "b.log"), [rel]):
        path.write_bytes(b"new")
    assert integrity.verify(tmp_path, "quick") == [] and integrity.sidecar(path).exists()


def test_a_job_whose_log_is_on_a_full_disk_still_says_the_disk_is_full() -> None:
    import errno

    from redlearn.atomic import DiskFullError
    from redlearn.smk import logged

    with pytest.raises(DiskFullError, match="the disk is full.*models/quick/m.npz"), \
            logged("/dev/full"):
        raise OSError(errno.ENOSPC, "No space left on device", "models/quick/m.npz")
    with pytest.raises(DiskFullError, match="the log /dev/full"), logged("/dev/full"):
        print("a job that succeeds, its log on a full disk")


def test_a_bad_generated_file_is_named_with_the_command_that_regenerates_it(
        tmp_path: Path, monkeypatch) -> None:
    from redlearn.smk import logged

    monkeypatch.chdir(tmp_path)
    path = _generated(tmp_path, "models/quick/ch5/lwpr/elbow_seed0.npz", b"PK\x03\x04 half")
    with pytest.raises(ValueError) as err, logged(str(tmp_path / "job.log")):
        LWPR.load("models/quick/ch5/lwpr/elbow_seed0.npz")
    message = str(err.value)
    assert "models/quick/ch5/lwpr/elbow_seed0.npz" in message
    assert ("snakemake --configfile workflow/config/quick.yaml --force "
            "models/quick/ch5/lwpr/elbow_seed0.npz") in message
    assert "redlearn run --profile quick" in message
    assert path.read_bytes() == b"PK\x03\x04 half"  # the error leaves the file as it was
    assert integrity.regenerate_hint("results/quick/ch4/x.json: bad") is None


def test_redlearn_run_regenerates_a_bit_flipped_model_bit_for_bit(tmp_path: Path,
                                                                  quick_alone: Path) -> None:
    root = tmp_path / "tree"
    shutil.copytree(quick_alone, root, symlinks=True)
    model = root / MODEL
    assert integrity.sidecar(model).is_file()  # its job recorded its checksum
    data = bytearray(model.read_bytes())
    data[len(data) // 2] ^= 0xFF
    model.write_bytes(bytes(data))
    out = finished(run(root, "quick", QUICK))
    assert f"removed {MODEL}" in out
    assert _sha(model) == _sha(quick_alone / MODEL)
    assert integrity.verify(root, "quick") == []


# --- two runs at once --------------------------------------------------------------------------

def test_two_profiles_at_once_in_one_tree(tmp_path: Path, quick_alone: Path) -> None:
    root = copy_tree(tmp_path / "tree")
    quick = run(root, "quick", QUICK)
    locks = root / ".snakemake" / "locks"
    for _ in range(600):  # the second starts once the first holds its lock
        if proc_done := quick.poll() is not None:
            break
        if locks.is_dir() and any(locks.glob("*.lock")):
            break
        time.sleep(0.1)
    assert not proc_done, "the quick run ended before it was seen holding its lock"
    full = run(root, "full", [FULL])
    finished(quick)
    finished(full)
    assert digests(root, QUICK_FILES) == digests(quick_alone, QUICK_FILES)
    metrics = json.loads((root / FULL).read_text())
    assert metrics["seed"] == 1 and all(np.isfinite(m["value"])
                                        for m in metrics["metrics"].values()
                                        if m["value"] is not None)
    alone = copy_tree(tmp_path / "alone")  # the full job alone gives the same bytes
    finished(run(alone, "full", [FULL]))
    assert _sha(root / FULL) == _sha(alone / FULL)


def test_a_snakemake_run_that_ends_leaves_another_runs_lock(tmp_path: Path,
                                                            quick_alone: Path) -> None:
    """The Snakefile's redlearn.snakemake_locks: plain Snakemake removes the whole locks folder
    when a run ends (test_two_profiles_at_once_in_one_tree failed in CI when the quick run
    ended while the full one was building its DAG: its lock could not be written)."""
    root = tmp_path / "tree"
    shutil.copytree(quick_alone, root, symlinks=True)
    other = root / ".snakemake" / "locks" / "7.output.lock"  # a live full-profile run's
    other.parent.mkdir(parents=True, exist_ok=True)
    other.write_text(f"{root / FULL}\n")
    done = subprocess.run([sys.executable, "-m", "snakemake", *QUICK, "--configfile",
                           "workflow/config/quick.yaml", "--cores", "1"],
                          cwd=root, capture_output=True, text=True)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    assert "Nothing to be done" in done.stdout + done.stderr  # it locked, and unlocked
    assert [p.name for p in other.parent.iterdir()] == [other.name]
    assert other.read_text() == f"{root / FULL}\n"


def test_two_trees_at_once_sharing_one_empty_numba_cache(tmp_path: Path,
                                                         quick_alone: Path) -> None:
    cache = tmp_path / "numba"
    cache.mkdir()
    a, b = copy_tree(tmp_path / "a"), copy_tree(tmp_path / "b")
    env = {"REDLEARN_NUMBA_CACHE": str(cache), "REDLEARN_WARM": "off"}
    procs = [run(a, "quick", QUICK, **env), run(b, "quick", QUICK, **env)]
    for proc in procs:
        finished(proc)
    assert digests(a, QUICK_FILES) == digests(quick_alone, QUICK_FILES)
    assert digests(b, QUICK_FILES) == digests(quick_alone, QUICK_FILES)
    assert any(cache.rglob("*.nbi")), "the kernels were not cached in the shared folder"
    # the cache both wrote is whole: a third run that loads its kernels from it agrees
    c = copy_tree(tmp_path / "c")
    finished(run(c, "quick", QUICK, **env))
    assert digests(c, QUICK_FILES) == digests(quick_alone, QUICK_FILES)
