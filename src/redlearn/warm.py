"""Warm starts for a local run's jobs: one server imports the heavy libraries once and forks a
process for each job's script (issue 27 §6).

Every job of a local run used to pay about a second before its first line of work: Python,
numpy, pandas, numba (and the LAPACK it links), Pinocchio, PyBullet, matplotlib and redlearn's
modules, i.e. a fifth of the full profile's job-seconds on 2 cores (``docs/pipeline.md``).
``python -m redlearn.warm COMMAND...`` (what ``make reproduce``, ``redlearn run`` and the e2e
run use) starts a server that imports them, then runs ``COMMAND`` (Snakemake) with the server's
socket in ``$REDLEARN_WARM_SOCKET``, and stops the server when the command ends.

Snakemake starts each job's script as usual. The script's first statement,
``forward(snakemake, __file__)``, connects to the server and hands it the ``snakemake`` object,
the working folder, the environment and the process's stdin, stdout and stderr (file
descriptors passed over the Unix socket); the server forks a child that runs the script there,
and the job's process waits for the child's exit status and exits with it. As far as Snakemake
is concerned each job is still its own process, with the same outputs, logs and exit status
(one job per seed, as on a cluster); the script's code runs unchanged, so its numbers are the
same, bit for bit. Killing the job's process kills its child (the child exits when the socket
closes), and the server exits with the command or with its parent.

Without a server (a cluster's jobs, a plain ``snakemake``, ``REDLEARN_WARM_SOCKET`` unset or
``off``, or a socket nobody listens on) ``forward`` returns and the script runs in its own
process, as before. One difference: a warm job's benchmark file measures the waiting process,
so its ``max_rss`` and ``cpu_time`` are not the job's (its wall time ``s`` is); run without the
server (``REDLEARN_WARM=off``) to measure a job's memory.
"""

from __future__ import annotations

import contextlib
import importlib
import os
import pickle
import runpy
import select
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import traceback
from pathlib import Path

ENV_SOCKET = "REDLEARN_WARM_SOCKET"
"""The server's socket, set by :func:`main` for the command it runs."""
ENV_SWITCH = "REDLEARN_WARM"
"""``off`` (or ``0``): :func:`main` runs its command without a server."""
ENV_PRELOAD = "REDLEARN_WARM_PRELOAD"
"""``none``: the server imports nothing before it accepts jobs (the tests of the mechanism)."""

PRELOAD: tuple[str, ...] = (
    "numpy", "scipy.linalg", "pandas", "pyarrow.parquet", "yaml", "numba",
    "matplotlib", "redlearn.experiments.common.plotting", "matplotlib.pyplot",
    "pinocchio", "pybullet", "tqdm",
    "redlearn.smk", "redlearn.robots", "redlearn.sim", "redlearn.control", "redlearn.learners",
    "redlearn.learners.lwpr", "redlearn.learners.xcsf", "redlearn.learners.ssgpr",
    "redlearn.learners.semiparametric", "redlearn.metrics", "redlearn.claims",
    "redlearn.experiments.common.setup", "redlearn.experiments.common.learners",
)
"""What the server imports before it accepts jobs (what most jobs import; a module missing
here is imported by the job that needs it, as without the server)."""

_HEADER = struct.Struct("!Q")
_STATUS = struct.Struct("!i")
_STARTED = b"S"
MAX_JOBS = max(16, 4 * (os.cpu_count() or 1))
"""At most this many jobs at once in the server's children (``$REDLEARN_WARM_MAX_JOBS``); beyond,
a job runs in its own process (a guard: Snakemake runs as many jobs as it has cores)."""
_in_child = False


def _recv_exact(conn: socket.socket, n: int) -> bytes:
    buf = b""
    while len(buf) < n:
        chunk = conn.recv(n - len(buf))
        if not chunk:
            break
        buf += chunk
    return buf


def forward(smk: object, script: str) -> None:
    """Run this job's script in a child of the warm server and exit with its status; return
    (the script then runs here) when there is no server. The first statement of every
    workflow script; a no-op inside the server's child."""
    path = os.environ.get(ENV_SOCKET, "")
    if _in_child or path in ("", "off") or "SLURM_JOB_ID" in os.environ:
        return  # (a Slurm job runs in its own allocation, never in a local server's child)
    conn = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        conn.connect(path)
        job = pickle.dumps({"script": str(Path(script).resolve()), "snakemake": smk,
                            "cwd": os.getcwd(), "env": dict(os.environ), "path": list(sys.path)})
        for stream in (sys.stdout, sys.stderr):
            stream.flush()
        socket.send_fds(conn, [_HEADER.pack(len(job))], [0, 1, 2])
    except OSError:  # no server (or it went away before taking the job): run here
        conn.close()
        return
    try:
        conn.sendall(job)
        started = _recv_exact(conn, 1) == _STARTED
    except OSError:
        started = False
    if not started:  # refused (too many jobs) or the server went away: run here
        conn.close()
        return
    try:
        status = _recv_exact(conn, _STATUS.size)
    except OSError:
        status = b""
    if len(status) != _STATUS.size:
        print(f"redlearn.warm: the process running {script} ended without an exit status "
              "(killed?)", file=sys.stderr)
        sys.exit(1)
    sys.exit(_STATUS.unpack(status)[0])


def _sources_stamp() -> tuple:
    """The stat of every module of the ``redlearn`` package: the server takes no job once it
    changes (an edit during a run), so that no job runs code older than what is on disk."""
    root = Path(__file__).resolve().parent
    return tuple((str(p), st.st_mtime_ns, st.st_size)
                 for p in sorted(root.rglob("*.py")) for st in (p.stat(),))


def _receive(conn: socket.socket) -> tuple[dict, list[int]]:
    """A job sent by :func:`forward`: its description and its stdin, stdout, stderr."""
    conn.settimeout(10.0)
    head, fds, _, _ = socket.recv_fds(conn, _HEADER.size, 3)
    job = pickle.loads(_recv_exact(conn, _HEADER.unpack(head)[0]))
    conn.settimeout(None)
    if len(fds) != 3:
        raise OSError(f"expected 3 file descriptors, got {len(fds)}")
    return job, fds


def _exit_child(status: int) -> None:
    """End a job's child as an interpreter ends (atexit handlers, a collection, the Python and C
    streams flushed), but without the server's own teardown."""
    import atexit
    import ctypes
    import gc

    try:
        atexit._run_exitfuncs()
        gc.collect()
        for stream in (sys.stdout, sys.stderr):
            try:
                stream.flush()
            except (OSError, ValueError):
                pass
        ctypes.CDLL(None).fflush(None)
    finally:
        os._exit(status)


def _run_job(job: dict, fds: list[int]) -> int:
    """In a forked child: run the job's script with its streams, folder and environment."""
    global _in_child
    _in_child = True
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    signal.signal(signal.SIGINT, signal.default_int_handler)  # Ctrl-C as in a cold job
    for fd, target in zip(fds, (0, 1, 2), strict=True):
        os.dup2(fd, target)
        os.close(fd)
    os.chdir(job["cwd"])
    os.environ.clear()
    os.environ.update(job["env"])
    os.environ.pop(ENV_SOCKET, None)  # the script's own forward() runs it here
    sys.path[:] = job["path"]
    sys.argv = [job["script"]]
    # buffered as a new interpreter's streams would be over these descriptors
    unbuffered = bool(os.environ.get("PYTHONUNBUFFERED"))
    sys.stdout.reconfigure(line_buffering=os.isatty(1), write_through=unbuffered)
    sys.stderr.reconfigure(line_buffering=True, write_through=unbuffered)
    try:
        runpy.run_path(job["script"], init_globals={"snakemake": job["snakemake"]},
                       run_name="__main__")
        return 0
    except SystemExit as e:
        if e.code is None or isinstance(e.code, int):
            return e.code or 0
        print(e.code, file=sys.stderr)
        return 1
    except BaseException:
        traceback.print_exc()
        return 1


def _status(wait_status: int) -> int:
    """A process's exit status as a shell reports it (128 + N for a death by signal N)."""
    if os.WIFSIGNALED(wait_status):
        return 128 + os.WTERMSIG(wait_status)
    return os.WEXITSTATUS(wait_status)


def serve(path: str, parent: int) -> None:
    """Import :data:`PRELOAD`, then fork a child per job sent on the socket ``path`` until the
    process ``parent`` is gone or a SIGTERM comes. The server keeps each job's connection: it
    sends the child's exit status when the child ends, and kills the child when the job's
    process is gone (the connection closed), even if the child is inside a compiled kernel."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is for Snakemake and the jobs
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
    if os.environ.get(ENV_PRELOAD, "").strip().lower() != "none":
        for name in PRELOAD:
            try:
                importlib.import_module(name)
            except Exception as e:  # noqa: BLE001 - a job imports it itself, as without us
                print(f"redlearn.warm: not preloaded: {name} ({e})", file=sys.stderr)
        from numba.core.registry import cpu_target

        cpu_target.target_context  # noqa: B018 - numba's registries, loaded once here
    max_jobs = int(os.environ.get("REDLEARN_WARM_MAX_JOBS", MAX_JOBS))
    stamp = _sources_stamp()
    jobs: dict[int, socket.socket] = {}  # child pid -> the job's connection
    server = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        server.bind(path + ".tmp")
    except OSError as e:
        print(f"redlearn.warm: no server ({e}); the jobs start cold", file=sys.stderr)
        return
    server.listen(64)
    os.replace(path + ".tmp", path)  # jobs see the socket only when it accepts
    try:
        while os.getppid() == parent:
            for pid in list(jobs):  # ended children: their status to their job
                done, wait_status = os.waitpid(pid, os.WNOHANG)
                if done:
                    conn = jobs.pop(pid)
                    try:
                        conn.sendall(_STATUS.pack(_status(wait_status)))
                    except OSError:
                        pass
                    conn.close()
            pids = {conn: pid for pid, conn in jobs.items()}
            ready = select.select([server, *pids], [], [], 0.2)[0]
            for conn in ready:
                if conn is not server:  # the job's process is gone: so is its child
                    with contextlib.suppress(ProcessLookupError):
                        os.kill(pids[conn], signal.SIGKILL)
                    continue
                conn, _ = server.accept()
                try:
                    job, fds = _receive(conn)
                except (OSError, EOFError, pickle.UnpicklingError, struct.error):
                    conn.close()
                    continue
                if len(jobs) >= max_jobs or _sources_stamp() != stamp:
                    for fd in fds:
                        os.close(fd)
                    conn.close()  # refused: the job runs in its own process
                    continue
                for stream in (sys.stdout, sys.stderr):
                    stream.flush()
                pid = os.fork()
                if pid == 0:
                    status = 1
                    try:
                        server.close()
                        for other in jobs.values():
                            other.close()
                        conn.close()
                        status = _run_job(job, fds)
                    finally:
                        _exit_child(status)
                for fd in fds:
                    os.close(fd)
                jobs[pid] = conn
                try:
                    conn.sendall(_STARTED)
                except OSError:
                    with contextlib.suppress(ProcessLookupError):
                        os.kill(pid, signal.SIGKILL)
    finally:
        server.close()
        Path(path).unlink(missing_ok=True)
        for pid in jobs:
            with contextlib.suppress(ProcessLookupError):
                os.kill(pid, signal.SIGKILL)


def main(argv: list[str] | None = None) -> int:
    """``python -m redlearn.warm COMMAND...``: run ``COMMAND`` with a warm server."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] == ["--serve"] and len(argv) == 3:
        serve(argv[1], int(argv[2]))
        return 0
    if argv[:1] == ["--"]:
        argv = argv[1:]
    if not argv or argv[0].startswith("-"):
        print("usage: python -m redlearn.warm COMMAND [ARG...]   (REDLEARN_WARM=off: no server)",
              file=sys.stderr)
        return 2
    if os.environ.get(ENV_SWITCH, "").strip().lower() in ("off", "0", "false", "no"):
        return subprocess.call(argv)
    with tempfile.TemporaryDirectory(prefix="redlearn-warm-") as tmp:
        path = os.path.join(tmp, "jobs.sock")
        server = subprocess.Popen([sys.executable, "-m", "redlearn.warm", "--serve", path,
                                   str(os.getpid())], stdin=subprocess.DEVNULL,
                                  stdout=subprocess.DEVNULL)
        try:
            proc = subprocess.Popen(argv, env={**os.environ, ENV_SOCKET: path})
            # Ctrl-C reaches the command itself (same process group), which stops its jobs; a
            # SIGTERM to this process is passed on to it
            signal.signal(signal.SIGINT, signal.SIG_IGN)
            signal.signal(signal.SIGTERM, lambda *_: proc.send_signal(signal.SIGTERM))
            rc = proc.wait()
            return 128 - rc if rc < 0 else rc
        finally:
            server.terminate()
            try:
                server.wait(timeout=10)
            except subprocess.TimeoutExpired:
                server.kill()


if __name__ == "__main__":
    # run as the module redlearn.warm (not __main__), whose forward() the scripts import
    from redlearn import warm

    sys.exit(warm.main())
