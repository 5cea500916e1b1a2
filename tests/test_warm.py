"""Warm starts (:mod:`redlearn.warm`): a job run by the server's fork writes what it writes in its
own process, reports its exit status and output through the job's process, and dies with it."""

from __future__ import annotations

import ast
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from redlearn import warm

ROOT = Path(__file__).resolve().parents[1]

SCRIPT = '''"""A workflow-like script."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821

import os, sys, time
smk = snakemake  # noqa: F821
with open(smk.output[0], "w") as fh:
    fh.write(f"{smk.params['value']} {os.getcwd()} {os.environ.get('JOB_VAR')} {os.getpid()}")
print("to stdout", smk.params["value"])
print("to stderr", file=sys.stderr)
if smk.params["mode"] == "raise":
    raise RuntimeError("the job failed")
if smk.params["mode"] == "exit":
    sys.exit(3)
if smk.params["mode"] == "sleep":
    time.sleep(60)
if smk.params["mode"] == "gil":  # a C call that holds the GIL, as a compiled kernel does
    import ctypes
    ctypes.PyDLL(None).sleep(60)
if smk.params["mode"] == "os_exit":
    os._exit(7)
if smk.params["mode"] == "segv":
    import signal
    os.kill(os.getpid(), signal.SIGSEGV)
'''

CLIENT = """
import sys, types
script, out, value, mode = sys.argv[1:]
snakemake = types.SimpleNamespace(output=[out], params={"value": value, "mode": mode})
__file__ = script
exec(compile(open(script).read(), script, "exec"))
"""


def _start_server(sock: str, env: dict[str, str], cwd: Path | None = None) -> subprocess.Popen:
    """A warm server on ``sock``, once its socket exists."""
    proc = subprocess.Popen([sys.executable, "-m", "redlearn.warm", "--serve", sock,
                             str(os.getpid())], env=env, cwd=cwd)
    for _ in range(300):
        if os.path.exists(sock):
            break
        time.sleep(0.05)
    assert os.path.exists(sock), "the server did not start"
    return proc


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory):
    """A warm server (without the preload: the mechanism, not the speed) on a socket."""
    sock = str(tmp_path_factory.mktemp("warm") / "s.sock")
    proc = _start_server(sock, {**os.environ, "REDLEARN_WARM_PRELOAD": "none"})
    yield sock
    proc.terminate()
    proc.wait(timeout=10)
    assert not os.path.exists(sock)


def _job(tmp_path: Path, sock: str | None, mode: str = "ok", wait: bool = True):
    script = tmp_path / "job.py"
    script.write_text(SCRIPT)
    out = tmp_path / "out.txt"
    env = {k: v for k, v in os.environ.items() if k != warm.ENV_SOCKET}
    env.update(JOB_VAR="from-the-job", PYTHONUNBUFFERED="1")
    if sock is not None:
        env[warm.ENV_SOCKET] = sock
    work = tmp_path / "cwd"
    work.mkdir(exist_ok=True)
    cmd = [sys.executable, "-c", CLIENT, str(script), str(out), "42", mode]
    proc = subprocess.Popen(cmd, env=env, cwd=work, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    if not wait:
        return proc, out
    stdout, stderr = proc.communicate(timeout=60)
    return proc.returncode, stdout, stderr, out, proc.pid


def test_a_warm_job_runs_in_a_child_with_the_jobs_folder_environment_and_streams(
        server: str, tmp_path: Path) -> None:
    rc, stdout, stderr, out, client_pid = _job(tmp_path, server)
    assert rc == 0, stderr
    value, cwd, var, pid = out.read_text().split()
    assert (value, cwd, var) == ("42", str(tmp_path / "cwd"), "from-the-job")
    assert int(pid) != client_pid  # it ran in the server's child, not in the job's process
    assert "to stdout 42" in stdout and "to stderr" in stderr


def test_without_a_server_the_job_runs_in_its_own_process(tmp_path: Path) -> None:
    for sock in (None, "off", str(tmp_path / "nobody-listens.sock")):
        rc, stdout, _, out, client_pid = _job(tmp_path, sock)
        assert rc == 0
        assert int(out.read_text().split()[3]) == client_pid
        assert "to stdout 42" in stdout


@pytest.mark.parametrize(("mode", "status", "message"),
                         [("raise", 1, "RuntimeError: the job failed"), ("exit", 3, ""),
                          ("os_exit", 7, ""), ("segv", 128 + signal.SIGSEGV, "")])
def test_the_jobs_exit_status_and_traceback_come_back(server: str, tmp_path: Path, mode: str,
                                                      status: int, message: str) -> None:
    rc, _, stderr, _, _ = _job(tmp_path, server, mode)
    assert rc == status
    assert message in stderr


@pytest.mark.parametrize("mode", ["sleep", "gil"])
def test_killing_the_jobs_process_kills_its_child(server: str, tmp_path: Path,
                                                 mode: str) -> None:
    proc, out = _job(tmp_path, server, mode, wait=False)
    for _ in range(200):
        if out.exists() and out.read_text():
            break
        time.sleep(0.05)
    child = int(out.read_text().split()[3])
    assert child != proc.pid
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    if not _wait_gone(child, 5.0):
        os.kill(child, signal.SIGKILL)
        pytest.fail("the job's child outlived the job's process")


def test_a_job_the_server_refuses_runs_in_its_own_process(tmp_path: Path) -> None:
    sock = str(tmp_path / "full.sock")
    env = {**os.environ, "REDLEARN_WARM_PRELOAD": "none", "REDLEARN_WARM_MAX_JOBS": "0"}
    srv = _start_server(sock, env)
    try:
        rc, stdout, _, out, client_pid = _job(tmp_path, sock)
        assert rc == 0
        assert int(out.read_text().split()[3]) == client_pid
        assert "to stdout 42" in stdout
    finally:
        srv.terminate()
        srv.wait(timeout=10)


def _wait_gone(pid: int, seconds: float = 10.0) -> bool:
    for _ in range(int(seconds / 0.05)):
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return True
        time.sleep(0.05)
    return False


def test_the_server_stops_when_its_parent_dies(tmp_path: Path) -> None:
    """A server whose parent (``python -m redlearn.warm``) is killed stops by itself, and a
    command run by ``python -m redlearn.warm`` is told the socket (a job started before the
    server accepts runs cold)."""
    sock = tmp_path / "orphan.sock"
    pidfile = tmp_path / "server.pid"
    parent = subprocess.Popen([sys.executable, "-c", (
        "import os, subprocess, sys, time\n"
        f"p = subprocess.Popen([sys.executable, '-m', 'redlearn.warm', '--serve', {str(sock)!r},"
        " str(os.getpid())])\n"
        f"open({str(pidfile)!r}, 'w').write(str(p.pid))\n"
        "time.sleep(60)\n")], env={**os.environ, "REDLEARN_WARM_PRELOAD": "none"})
    for _ in range(300):
        if sock.exists() and pidfile.exists() and pidfile.read_text():
            break
        time.sleep(0.05)
    assert sock.exists(), "the server did not start"
    server_pid = int(pidfile.read_text())
    parent.kill()
    parent.wait()
    gone = _wait_gone(server_pid)
    if not gone:
        os.kill(server_pid, signal.SIGKILL)
    assert gone, "the server outlived its parent"
    assert not sock.exists()
    rc = subprocess.call([sys.executable, "-m", "redlearn.warm", sys.executable, "-c",
                          f"import os; assert os.environ['{warm.ENV_SOCKET}'].endswith('.sock')"],
                         env={**os.environ, "REDLEARN_WARM_PRELOAD": "none"})
    assert rc == 0


def test_an_edited_package_is_not_served(tmp_path: Path) -> None:
    """Once a module of the package changes on disk, the server's preloaded code is out of
    date: the job runs in its own process, on the code on disk."""
    import shutil

    pkg = tmp_path / "pkg"
    shutil.copytree(Path(warm.__file__).resolve().parent, pkg / "redlearn",
                    ignore=shutil.ignore_patterns("__pycache__"))
    env = {**os.environ, "REDLEARN_WARM_PRELOAD": "none", "PYTHONPATH": str(pkg)}
    sock = str(tmp_path / "s.sock")
    srv = _start_server(sock, env, cwd=pkg)
    try:
        rc, _, stderr, out, client_pid = _job(tmp_path, sock)
        assert rc == 0, stderr
        assert int(out.read_text().split()[3]) != client_pid  # served
        edited = pkg / "redlearn" / "metrics.py"
        edited.write_text(edited.read_text() + "\n# an edit during the run\n")
        rc, _, stderr, out, client_pid = _job(tmp_path, sock)
        assert rc == 0, stderr
        assert int(out.read_text().split()[3]) == client_pid  # refused: run on its own
    finally:
        srv.terminate()
        srv.wait(timeout=10)


def test_every_workflow_script_starts_by_forwarding() -> None:
    """The hook is each script's first statement: a script importing its libraries first
    would pay their import in the job's process."""
    for path in sorted((ROOT / "workflow" / "scripts").glob("*.py")):
        body = ast.parse(path.read_text()).body
        assert ast.unparse(body[1]) == "from redlearn.warm import forward", path
        assert ast.unparse(body[2]) == "forward(snakemake, __file__)", path


def test_the_command_and_the_jobs_get_ctrl_c() -> None:
    """Ctrl-C is for Snakemake (which stops its jobs) and the jobs: the command run by
    ``python -m redlearn.warm`` from a caller that takes Ctrl-C does not inherit the server's
    ignored SIGINT. (The caller's own disposition is set here: under ``nohup`` or in a
    background job, as CI may run the tests, SIGINT is ignored from the start.)"""
    import signal

    out = subprocess.run(
        [sys.executable, "-m", "redlearn.warm", sys.executable, "-c",
         "import signal; print(signal.getsignal(signal.SIGINT) is signal.default_int_handler)"],
        env={**os.environ, "REDLEARN_WARM_PRELOAD": "none"}, capture_output=True, text=True,
        check=True, preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    assert out.stdout.strip() == "True"
