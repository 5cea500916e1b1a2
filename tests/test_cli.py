"""The `redlearn` command: argument handling and the Snakemake calls it makes."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from redlearn import cli
from redlearn.paths import find_project_root, results_path

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture
def calls(monkeypatch):
    seen: list[tuple[list[str], Path]] = []

    def fake_call(cmd, cwd=None):
        seen.append((cmd, Path(cwd)))
        return 0

    monkeypatch.setattr(cli.subprocess, "call", fake_call)
    return seen


def test_run_builds_snakemake_command(calls, monkeypatch) -> None:
    monkeypatch.chdir(ROOT / "workflow")  # any folder inside the project
    rc = cli.main(["run", "--profile", "quick", "--chapter", "4", "--cores", "1", "--dry-run",
                   "--", "--forceall"])
    assert rc == 0
    cmd, cwd = calls[0]
    assert cwd == ROOT
    assert cmd[:3] == [sys.executable, "-m", "snakemake"]
    # targets first: --configfile takes every word up to the next option
    assert cmd[3:] == ["ch4", "--configfile", "workflow/config/quick.yaml", "--cores", "1",
                       "--dry-run", "--forceall"]


def test_run_without_options_keeps_the_target_out_of_configfile(calls, monkeypatch) -> None:
    monkeypatch.chdir(ROOT)
    assert cli.main(["run", "--profile", "quick", "--chapter", "4"]) == 0
    cmd, _ = calls[0]
    # a real run starts its jobs warm (redlearn.warm runs Snakemake with its server)
    assert cmd[:6] == [sys.executable, "-m", "redlearn.warm", sys.executable, "-m", "snakemake"]
    assert cmd[6:] == ["ch4", "--configfile", "workflow/config/quick.yaml"]


def test_report_path_follows_profile(calls, monkeypatch) -> None:
    monkeypatch.chdir(ROOT)
    assert cli.main(["report", "--profile", "quick"]) == 0
    cmd, _ = calls[0]
    assert cmd[-2:] == ["--report", "results/quick/report.html"]


def test_unknown_profile_is_an_error(calls, monkeypatch, capsys) -> None:
    monkeypatch.chdir(ROOT)
    assert cli.main(["run", "--profile", "nope"]) == 2
    assert "nope.yaml" in capsys.readouterr().err
    assert calls == []


def test_project_root_and_results_path(tmp_path: Path) -> None:
    assert find_project_root(ROOT / "src" / "redlearn") == ROOT
    assert results_path(ROOT, "quick") == ROOT / "results" / "quick"
    with pytest.raises(FileNotFoundError):
        find_project_root(tmp_path)


def test_dry_run_through_snakemake(monkeypatch, capfd) -> None:
    monkeypatch.chdir(ROOT)
    args = ["run", "--profile", "quick", "--chapter", "4", "--dry-run", "--", "--forceall"]
    assert cli.main(args) == 0  # --forceall: list the jobs even when results exist
    out = capfd.readouterr().out
    assert "ch4_under" in out and "results/quick/ch4/analytic" in out


def test_run_targets_come_before_configfile(calls, monkeypatch) -> None:
    monkeypatch.chdir(ROOT)
    target = "results/quick/ch6/lwpr/id_bootstrap/trial1/metrics.json"
    assert cli.main(["run", "--profile", "quick", "--chapter", "5", "--target", target]) == 0
    cmd, _ = calls[0]
    assert cmd[6:] == ["ch5", target, "--configfile", "workflow/config/quick.yaml"]


def test_timings_sum_the_jobs_of_each_stage(tmp_path, capsys) -> None:
    (tmp_path / "Snakefile").write_text("")
    (tmp_path / "workflow" / "config").mkdir(parents=True)
    (tmp_path / "workflow" / "config" / "quick.yaml").write_text("profile: quick\n")
    bench = results_path(tmp_path, "quick") / "benchmarks"
    header = "s\th:m:s\tmax_rss\n"
    for rel, s in (("ch4/lwpr/bootstrap_trial0.tsv", 2.5), ("ch4/lwpr/bootstrap_trial12.tsv", 4.0),
                   ("ch5/stiffness_g1.0_t4.0.tsv", 1.0), ("claims.tsv", 0.5)):
        (bench / rel).parent.mkdir(parents=True, exist_ok=True)
        (bench / rel).write_text(f"{header}{s}\t0:00:0{int(s)}\t10\n")
    assert cli.main(["timings", "--profile", "quick", "--root", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    lines = [ln.split() for ln in out.splitlines()]
    assert ["ch4/lwpr/bootstrap_trialN", "2", "6", "81.2", "4.0"] in lines
    assert ["ch5/stiffness_gN_tN", "1", "1", "12.5", "1.0"] in lines
    assert "4 jobs, 8 job-seconds" in out
    before = tmp_path / "before" / "benchmarks" / "ch4" / "lwpr"
    before.mkdir(parents=True)
    (before / "bootstrap_trial0.tsv").write_text(f"{header}13.0\t0:00:13\t10\n")
    assert cli.main(["timings", "--profile", "quick", "--root", str(tmp_path),
                     "--against", str(tmp_path / "before")]) == 0
    lines = [ln.split() for ln in capsys.readouterr().out.splitlines()]
    assert ["ch4", "1", "13", "2", "6", "0.50"] in lines
    assert ["ledger", "0", "0", "1", "0", "-"] in lines  # claims.tsv: 0.5 s
    assert ["total", "1", "13", "4", "8", "0.62"] in lines
    (bench / "bad.tsv").write_text("not a benchmark\n")
    with pytest.raises(ValueError, match="bad.tsv"):
        cli.main(["timings", "--profile", "quick", "--root", str(tmp_path)])
