"""What a user may rely on, tried by breaking it (the README's "What is guaranteed").

* The same seed twice gives byte-identical per-run metrics, curves, ``metrics.json`` and
  ``claims.csv`` (a quick-profile job subset, run by Snakemake in two copies of the tree).
* A run killed with SIGKILL in the middle of a job and restarted with the same command
  completes: the stale lock is found and removed (never a live run's), the killed job runs
  again, and what it gives equals an uninterrupted run.
* A truncated model file, one of an unknown format version and one of the other learner each
  fail to load with an error naming the file, and leave it as it was; a save that fails leaves
  the previous file.
* NaN or inf in an update raises and leaves the model unchanged (both learners); the loop at
  a singular Jacobian gives finite velocities (the truncated SVD); absurd config values are
  refused before any job.
"""

from __future__ import annotations

import hashlib
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from trees import copy_tree

from redlearn import locks
from redlearn.claims import write_subset_ledger
from redlearn.config import ConfigError, validate_config
from redlearn.control import (
    AnalyticDynamics,
    AnalyticTaskModel,
    ControlLoop,
    FixedGoal,
    Task,
    TaskController,
)
from redlearn.learners import LWPR, XCSF
from redlearn.paths import profile_config
from redlearn.robots import AnalyticArm, thesis_arm
from redlearn.sim import PyBulletArm

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
#: cheap stochastic jobs of the quick profile: an LWPR inverse-dynamics bootstrap (chapter 6) and
#: the bootstrap of an iCub model (chapter 5), each with its metrics, curve and model
JOBS = {
    "results/quick/ch6/lwpr/id_bootstrap/trial1/metrics.json":
        ["results/quick/ch6/lwpr/id_bootstrap/trial1/curve.csv"],
    "results/quick/ch5/init/seed0/metrics_lwpr_elbow.json":
        ["results/quick/ch5/init/seed0/curve_lwpr_elbow.csv"],
}
MODEL = "models/quick/ch5/lwpr/elbow_seed0.npz"


def run_cmd(root: Path) -> list[str]:
    """``redlearn run`` of the job subset, one core, as a user would type it."""
    cmd = [sys.executable, "-m", "redlearn.cli", "run", "--profile", "quick", "--cores", "1",
           "--root", str(root)]
    for target in JOBS:
        cmd += ["--target", target]
    return cmd


def outputs(root: Path) -> dict[str, bytes]:
    files = [f for metrics, extra in JOBS.items() for f in (metrics, *extra)]
    return {f: (root / f).read_bytes() for f in files}


def ledger_bytes(root: Path, out: Path) -> dict[str, bytes]:
    """metrics.json and claims.csv built from the subset's runs, as the ledger rules do (the
    claims of the subset's metrics, each with the models the subset ran)."""
    write_subset_ledger([root / f for f in JOBS], root / "workflow/config/claims.yaml", out)
    return {n: (out / n).read_bytes() for n in ("metrics.json", "claims.csv")}


@pytest.fixture(scope="module")
def clean_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    root = copy_tree(tmp_path_factory.mktemp("clean") / "tree")
    done = subprocess.run(run_cmd(root), cwd=root, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-3000:]
    return root


def test_same_seed_twice_gives_byte_identical_results(clean_run: Path, tmp_path: Path) -> None:
    other = copy_tree(tmp_path / "tree")
    done = subprocess.run(run_cmd(other), cwd=other, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-3000:]
    assert outputs(other) == outputs(clean_run)
    a, b = ledger_bytes(clean_run, tmp_path / "a"), ledger_bytes(other, tmp_path / "b")
    assert a == b
    assert b"ch6.id_bootstrap" in b["claims.csv"] and b"ch5.init" in b["claims.csv"]
    m1, m2 = LWPR.load(clean_run / MODEL), LWPR.load(other / MODEL)
    assert m1.n_rfs == m2.n_rfs
    x = np.random.default_rng(0).uniform(-1, 1, (50, 4)) * 50
    np.testing.assert_array_equal(m1.predict(x), m2.predict(x))


def _job_process(root: Path) -> int | None:
    """PID of a running job script of a Snakemake run in ``root``."""
    for pid in locks.live_runs(root) or []:
        try:
            if b".snakemake/scripts/" in Path(f"/proc/{pid}/cmdline").read_bytes():
                return pid
        except OSError:
            continue
    return None


@pytest.mark.skipif(not Path("/proc").is_dir(), reason="needs /proc to find the processes")
def test_sigkill_mid_job_then_the_same_command_completes(clean_run: Path, tmp_path: Path) -> None:
    root = copy_tree(tmp_path / "tree")
    cmd = run_cmd(root)
    proc = subprocess.Popen(cmd, cwd=root, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    try:
        deadline = time.monotonic() + 120
        while _job_process(root) is None:
            assert proc.poll() is None, "the run ended before a job could be killed"
            assert time.monotonic() < deadline, "no job started"
            time.sleep(0.05)
        time.sleep(0.5)  # inside the job
        # a live run: its lock is never removed
        assert locks.lock_files(root)
        assert locks.clear_stale_lock(root, say=lambda m: None) == "live"
        assert locks.lock_files(root)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    deadline = time.monotonic() + 10
    while locks.live_runs(root) and time.monotonic() < deadline:  # the kernel reaps them
        time.sleep(0.05)
    assert locks.lock_files(root), "SIGKILL leaves Snakemake's lock behind"
    assert not all((root / f).is_file() for f in JOBS), "the jobs finished before the kill"
    # the same command again: the stale lock is removed, the killed job runs again
    again = subprocess.run(cmd, cwd=root, capture_output=True, text=True)
    assert again.returncode == 0, again.stderr[-3000:]
    assert "stale Snakemake lock" in again.stderr
    assert not locks.lock_files(root)
    assert outputs(root) == outputs(clean_run)


def test_a_live_run_is_never_unlocked(tmp_path: Path) -> None:
    """Locks with a process of a run alive in the directory are kept (``redlearn run`` says
    so and goes on: Snakemake refuses it only if it would write files the live run locked);
    once the process is gone they are stale and removed."""
    lockdir = tmp_path / ".snakemake" / "locks"
    lockdir.mkdir(parents=True)
    (lockdir / "0.input.lock").write_text("x")
    (tmp_path / "Snakefile").write_text("")
    (tmp_path / "workflow" / "config").mkdir(parents=True)
    (tmp_path / "workflow" / "config" / "quick.yaml").write_text("{}\n")
    live = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)", "snakemake"],
                            cwd=tmp_path)
    try:
        deadline = time.monotonic() + 10
        while not locks.live_runs(tmp_path) and time.monotonic() < deadline:
            time.sleep(0.02)
        assert locks.live_runs(tmp_path) == [live.pid]
        assert locks.clear_stale_lock(tmp_path, say=lambda m: None) == "live"
        rc = subprocess.run([sys.executable, "-m", "redlearn.cli", "run", "--profile", "quick",
                             "--root", str(tmp_path)], capture_output=True, text=True)
        assert "is alive" in rc.stderr and "lock is kept" in rc.stderr
        assert (lockdir / "0.input.lock").is_file()
    finally:
        live.kill()
        live.wait()
    assert locks.clear_stale_lock(tmp_path, say=lambda m: None) == "unlocked"
    assert not locks.lock_files(tmp_path)
    assert locks.clear_stale_lock(tmp_path, say=lambda m: None) == "free"


# --- model files -------------------------------------------------------------------------------

def _lwpr() -> LWPR:
    rng = np.random.default_rng(0)
    x = rng.uniform(0, 1, (300, 2))
    model = LWPR(2, 2, init_D=5.0)
    model.partial_fit(x, np.c_[np.sin(3 * x[:, 0]), x[:, 1] ** 2])
    return model


def _xcsf() -> XCSF:
    rng = np.random.default_rng(0)
    z = rng.uniform(0, 1, (300, 2))
    model = XCSF(2, 2, 2, seed=0, max_pop=100)
    model.partial_fit(z, z, np.c_[np.sin(3 * z[:, 0]), z[:, 1] ** 2])
    return model


def _sha(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _with_version(src: Path, dest: Path, version: int) -> None:
    """A copy of a saved model whose format version is ``version``."""
    data = dict(np.load(src, allow_pickle=False))
    if "header" in data:  # XCSF: a JSON header
        header = json.loads(str(data["header"]))
        header["format_version"] = version
        data["header"] = np.array(json.dumps(header))
    else:
        data["format_version"] = np.array(version, dtype=np.int64)
    np.savez(dest, **data)


@pytest.mark.parametrize("learner", ["lwpr", "xcsf"])
def test_bad_model_files_fail_clearly_and_stay_as_they_were(tmp_path: Path, learner: str) -> None:
    cls, other_cls = (LWPR, XCSF) if learner == "lwpr" else (XCSF, LWPR)
    good, other = tmp_path / "good.npz", tmp_path / "other.npz"
    (_lwpr() if learner == "lwpr" else _xcsf()).save(good)
    (_xcsf() if learner == "lwpr" else _lwpr()).save(other)
    truncated = tmp_path / "truncated.npz"
    truncated.write_bytes(good.read_bytes()[: good.stat().st_size // 2])
    future = tmp_path / "future.npz"
    _with_version(good, future, 99)
    for path, words in ((truncated, "not a"), (future, "version 99"), (other, "not a")):
        before = _sha(path)
        with pytest.raises(ValueError) as err:
            cls.load(path)
        assert str(path) in str(err.value) and words in str(err.value), err.value
        assert _sha(path) == before
    assert other_cls.load(other) is not None and cls.load(good) is not None


@pytest.mark.parametrize("learner", ["lwpr", "xcsf"])
def test_a_failed_save_leaves_the_previous_file(tmp_path: Path, learner: str,
                                                monkeypatch: pytest.MonkeyPatch) -> None:
    model = _lwpr() if learner == "lwpr" else _xcsf()
    path = tmp_path / "model.npz"
    model.save(path)
    before = _sha(path)

    def broken_savez(fh, **arrays):  # a disk that fills up half-way
        fh.write(b"PK\x03\x04 half a file")
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(np, "savez", broken_savez)
    with pytest.raises(OSError):
        model.save(path)
    assert _sha(path) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["model.npz"]  # no partial file left
    monkeypatch.undo()
    assert type(model).load(path) is not None


# --- bad numbers -------------------------------------------------------------------------------

def _state(model: LWPR | XCSF, tmp_path: Path) -> dict[str, np.ndarray]:
    path = tmp_path / f"state_{time.monotonic_ns()}.npz"
    model.save(path)
    with np.load(path, allow_pickle=False) as data:
        return {k: data[k] for k in data.files}


def _same(a: dict[str, np.ndarray], b: dict[str, np.ndarray]) -> bool:
    return a.keys() == b.keys() and all(np.array_equal(a[k], b[k]) for k in a)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_nan_or_inf_in_an_update_raises_and_leaves_lwpr_unchanged(tmp_path: Path, bad) -> None:
    model = _lwpr()
    before = _state(model, tmp_path)
    good_x, good_y = np.array([0.3, 0.4]), np.array([0.1, 0.2])
    for x, y in ((np.array([bad, 0.4]), good_y), (good_x, np.array([0.1, bad]))):
        with pytest.raises(ValueError, match="finite"):
            model.update(x, y)
    X = np.array([[0.1, 0.2], [0.5, bad], [0.7, 0.8]])  # a bad row in the middle of a stream
    with pytest.raises(ValueError, match="finite"):
        model.partial_fit(X, np.zeros((3, 2)))
    assert _same(_state(model, tmp_path), before)


@pytest.mark.parametrize("bad", [np.nan, np.inf])
def test_nan_or_inf_in_an_update_raises_and_leaves_xcsf_unchanged(tmp_path: Path, bad) -> None:
    model = _xcsf()
    before = _state(model, tmp_path)
    ok = np.array([0.3, 0.4])
    for z, x, y in ((np.array([bad, 0.4]), ok, ok), (ok, np.array([0.3, bad]), ok),
                    (ok, ok, np.array([bad, 0.4]))):
        with pytest.raises(ValueError, match="NaN or inf"):
            model.update(z, x, y)
    Z = np.array([[0.1, 0.2], [0.5, bad], [0.7, 0.8]])
    with pytest.raises(ValueError, match="NaN or inf"):
        model.partial_fit(Z, Z * 0 + 0.5, np.zeros((3, 2)))
    assert _same(_state(model, tmp_path), before)


def test_a_singular_jacobian_in_the_loop_gives_finite_velocities() -> None:
    """The stretched arm (q = 0) loses the rank of the end effector's Jacobian along the arm;
    driven at a goal straight beyond its reach, ν* lies wholly in the lost direction. The
    truncated SVD (§3.3) drops that direction instead of dividing by σ = 0: q̇* = 0, the arm
    stays put. Near (not at) the singularity the command is large but finite."""
    analytic = AnalyticArm(thesis_arm())
    goal = np.array([0.0, 1.6])  # straight ahead; the arm is 1.1 m long
    assert np.linalg.svd(analytic.jacobian(np.zeros(3), "ee"), compute_uv=False)[-1] < 1e-12
    for q0 in (np.zeros(3), np.array([0.3, 0.2, 0.1])):
        with PyBulletArm(thesis_arm(), q0=q0) as sim:
            task = Task("ee", AnalyticTaskModel(analytic, "ee"), FixedGoal(goal),
                        TaskController(2, kp=5.0))
            rec = ControlLoop(sim, [task], AnalyticDynamics(analytic)).run(2.0)
        assert np.all(np.isfinite(rec.qd_des)) and np.all(np.isfinite(rec.q))
        assert np.all(np.isfinite(rec.tau))
        if not q0.any():
            assert np.abs(rec.qd_des).max() < 1e-9 and np.abs(rec.q).max() < 1e-9
            np.testing.assert_allclose(rec.errors[0], 0.5, atol=1e-9)


@pytest.mark.parametrize("key, value, words", [
    (("sim", "dt"), 10.0, "sim.dt"),
    (("ch5", "dt"), 10.0, "ch5.dt"),
    (("ch4", "lwpr", "bootstrap_combined"), 0, "ch4.lwpr.bootstrap_combined"),
    (("ch6", "id_bootstrap", "n_samples"), 0, "ch6.id_bootstrap.n_samples"),
    (("ch5", "backends", "robot", "sim_dt"), 0.5, "ch5.backends.robot.sim_dt"),
])
def test_absurd_config_values_are_refused(key: tuple, value: float, words: str) -> None:
    cfg = profile_config(ROOT, "quick")
    node = cfg
    for k in key[:-1]:
        node = node.setdefault(k, {})
    node[key[-1]] = value
    with pytest.raises(ConfigError, match=words.replace(".", r"\.")):
        validate_config(cfg, SCHEMA)


def test_an_absurd_value_stops_snakemake_before_any_job(tmp_path: Path) -> None:
    root = copy_tree(tmp_path / "tree")
    done = subprocess.run([sys.executable, "-m", "snakemake", "-n", "--configfile",
                           "workflow/config/quick.yaml", "--config", "sim={'dt': 10.0}"],
                          cwd=root, capture_output=True, text=True)
    assert done.returncode != 0
    assert "sim.dt" in done.stdout + done.stderr
    assert not (root / "results").exists()
