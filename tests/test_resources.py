"""Per-rule resources (redlearn.resources, workflow/resources.yaml): the check flags a job above
its rule's declaration, every rule with a benchmark is declared, the declarations cover what
was measured, and the Snakefile's declarations reach Snakemake's jobs."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest
from snakemake.resources import Resources
from snakemake.settings.types import ResourceSettings
from trees import copy_project

from redlearn import resources as res

ROOT = Path(__file__).resolve().parents[1]
TABLE = ROOT / res.RESOURCES_FILE
HEADER = "s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load\tcpu_time\n"
PATTERNS = {"run": re.compile(r"benchmarks/ch9/run_seed(?P<seed>\d+)\.tsv$"),
            "summary": re.compile(r"benchmarks/ch9/summary\.tsv$")}


def _bench(results: Path, rel: str, seconds: float, rss: float | str) -> Path:
    path = results / "benchmarks" / rel
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(HEADER + f"{seconds}\t0:00:01\t{rss}\t900.0\t200.0\t210.0\t0.1\t0.2\t90.0\t"
                    f"{seconds}\n", encoding="utf-8")
    return path


def _entry(mem_mb: int, runtime: int) -> res.Entry:
    return res.Entry(res.Declared(mem_mb, runtime), res.Measured(1, 1.0, 100.0))


# ------------------------------------------------------------------ the check
def test_check_flags_a_job_above_its_declaration_and_passes_one_below(tmp_path: Path) -> None:
    below = _bench(tmp_path, "ch9/run_seed0.tsv", 100.0, 700.0)
    over_mem = _bench(tmp_path, "ch9/run_seed1.tsv", 100.0, 1200.5)
    over_time = _bench(tmp_path, "ch9/run_seed2.tsv", 301.0, 700.0)
    _bench(tmp_path, "ch9/summary.tsv", 2.0, 300.0)
    by_rule, unmatched = res.assign(tmp_path, PATTERNS)
    assert unmatched == [] and sorted(by_rule) == ["run", "summary"]
    table = {"run": _entry(1000, 5), "summary": _entry(500, 5)}
    found = res.check(by_rule, table)
    assert {(v.path, v.resource) for v in found} == {(over_mem, "mem_mb"),
                                                     (over_time, "runtime")}
    assert all(v.path != below for v in found)
    mem = next(v for v in found if v.resource == "mem_mb")
    assert (mem.rule, mem.measured, mem.declared) == ("run", 1200.5, 1000)
    assert "1200.5 MB > declared 1000 MB" in str(mem)
    # a generous declaration passes every job
    assert res.check(by_rule, {"run": _entry(2000, 6), "summary": _entry(500, 5)}) == []


def test_an_undeclared_rule_is_held_to_the_defaults_or_flagged(tmp_path: Path) -> None:
    _bench(tmp_path, "ch9/summary.tsv", 2.0, 300.0)
    by_rule, _ = res.assign(tmp_path, PATTERNS)
    assert res.check(by_rule, {}, default=res.Declared(2000, 30)) == []
    assert res.check(by_rule, {}, default=res.Declared(200, 30))[0].resource == "mem_mb"
    assert [v.resource for v in res.check(by_rule, {})] == ["undeclared"]


def test_no_benchmark_is_an_error_not_a_pass(tmp_path: Path) -> None:
    with pytest.raises(res.ResourcesError, match="no benchmark file"):
        res.assign(tmp_path, PATTERNS)
    (tmp_path / "benchmarks").mkdir()
    with pytest.raises(res.ResourcesError, match="no benchmark file"):
        res.assign(tmp_path, PATTERNS)
    with pytest.raises(res.ResourcesError, match="no benchmark file"):
        res.check({}, {"run": _entry(1000, 5)})


def test_files_of_no_rule_are_set_apart_and_of_two_rules_an_error(tmp_path: Path) -> None:
    old = _bench(tmp_path, "ch9/gone_seed0.tsv", 1.0, 300.0)
    _bench(tmp_path, "ch9/run_seed0.tsv", 1.0, 300.0)
    by_rule, unmatched = res.assign(tmp_path, PATTERNS)
    assert unmatched == [old] and list(by_rule) == ["run"]
    both = {**PATTERNS, "any": re.compile(r"benchmarks/ch9/run_.*\.tsv$")}
    with pytest.raises(res.ResourcesError, match="any, run|run, any"):
        res.assign(tmp_path, both)


def test_benchmark_files_are_read_with_na_and_malformed_ones_refused(tmp_path: Path) -> None:
    b = res.read_benchmark(_bench(tmp_path, "ch9/run_seed0.tsv", 0.01, "NA"))
    assert (b.seconds, b.max_rss_mb) == (0.01, None)
    bad = tmp_path / "bad.tsv"
    bad.write_text("a\tb\n1\t2\n", encoding="utf-8")
    with pytest.raises(res.ResourcesError, match="not a Snakemake benchmark"):
        res.read_benchmark(bad)


# ------------------------------------------------------------------ the declarations
def test_declare_adds_the_margin() -> None:
    d = res.declare(res.Measured(files=3, max_s=100.0, max_rss_mb=400.0))
    assert d == res.Declared(mem_mb=1100, runtime=5)  # 1.5 x 400 + 500; max(5, ceil(5.0))
    d = res.declare(res.Measured(files=3, max_s=1000.0, max_rss_mb=1001.0))
    assert d == res.Declared(mem_mb=2100, runtime=50)  # 2001.5 -> 2100; ceil(3000 / 60)


def test_a_rule_measured_only_warm_is_refused(tmp_path: Path) -> None:
    warm = res.Benchmark(tmp_path / "x.tsv", 10.0, 26.1)  # redlearn.warm: the waiting process
    assert res.looks_warm(warm)
    with pytest.raises(res.ResourcesError, match="warm"):
        res.measure([warm], "run")
    cold = res.Benchmark(tmp_path / "y.tsv", 2.0, 312.0)
    assert res.measure([warm, cold], "run") == res.Measured(2, 10.0, 312.0)


def test_the_table_round_trips(tmp_path: Path) -> None:
    measured = {"b": res.Measured(4, 12.345, 300.0), "a": res.Measured(1, 0.5, 150.25)}
    text = res.render_table(measured, "made by a test\nsecond line")
    assert text.startswith("# made by a test\n# second line\na:")
    path = tmp_path / "resources.yaml"
    path.write_text(text, encoding="utf-8")
    table = res.load_table(path)
    assert table["a"] == res.Entry(res.declare(measured["a"]), measured["a"])
    assert table["b"].measured == res.Measured(4, 12.35, 300.0)  # two decimals kept


@pytest.fixture(scope="module")
def table() -> dict[str, res.Entry]:
    return res.load_table(TABLE)


@pytest.fixture(scope="module")
def patterns() -> dict[str, re.Pattern[str]]:
    return res.load_rule_patterns(ROOT, "full")


def test_every_rule_with_a_benchmark_is_declared_and_no_other(
        table: dict[str, res.Entry], patterns: dict[str, re.Pattern[str]]) -> None:
    assert len(patterns) >= 60  # the workflow was parsed (70 rules with a benchmark)
    assert sorted(set(patterns) - set(table)) == []  # missing: make resources.yaml again
    assert sorted(set(table) - set(patterns)) == []  # stale


def test_the_declarations_cover_the_measurements_with_the_margin(
        table: dict[str, res.Entry]) -> None:
    for rule, entry in table.items():
        m, d = entry.measured, entry.declared
        assert d == res.declare(m), rule  # the margin of the module, not a hand edit
        assert d.mem_mb >= m.max_rss_mb + res.MEM_EXTRA_MB, rule
        assert d.runtime * 60 >= res.RUNTIME_FACTOR * m.max_s, rule
        assert m.max_rss_mb >= res.WARM_RSS_MB, rule  # a cold job's memory, not a warm one's
    assert "#   redlearn resources --from" in TABLE.read_text(encoding="utf-8")  # how it was made


def test_a_finished_quick_run_is_within_its_declarations() -> None:
    results = ROOT / "results" / "quick"
    if not any((results / "benchmarks").rglob("*.tsv")):
        pytest.skip("no quick run here (tools/e2e.sh checks its own)")
    found = res.check_run(ROOT, results, "quick")
    assert found.violations == [], "\n".join(map(str, found.violations))


# ------------------------------------------------------------------ the Snakefile's side
class _Rule:
    def __init__(self, name: str) -> None:
        self.name = name
        self.resources = Resources.from_mapping({"mem_mb": 2000, "runtime": 30})


class _Workflow:
    def __init__(self, names: list[str], **overwrite: dict[str, int]) -> None:
        self.rules = [_Rule(n) for n in names]
        self.resource_settings = ResourceSettings(overwrite_resources=overwrite)

    def resources_of(self, name: str) -> tuple[int, int]:
        rule = next(r for r in self.rules if r.name == name)
        return rule.resources["mem_mb"].value, rule.resources["runtime"].value


def _table_file(tmp_path: Path, names: list[str]) -> Path:
    path = tmp_path / "resources.yaml"
    path.write_text(res.render_table({n: res.Measured(1, 130.0, 400.0) for n in names}),
                    encoding="utf-8")
    return path


def test_apply_sets_declared_rules_keeps_the_others_and_the_command_line_wins(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv(res.ENV_SWITCH, raising=False)
    path = _table_file(tmp_path, ["a", "b", "c"])
    wf = _Workflow(["a", "b", "c", "ledger"], b={"runtime": 77}, c={"mem": "5G"})
    assert res.apply_resources(wf, path) == 3
    assert wf.resources_of("a") == (1100, 7)  # 1.5 x 400 + 500; ceil(3 x 130 / 60)
    assert wf.resources_of("b") == (1100, 30)  # (Snakemake itself puts 77 there)
    assert wf.resources_of("c") == (2000, 7)
    assert wf.resources_of("ledger") == (2000, 30)  # not in the file: the defaults
    monkeypatch.setenv(res.ENV_SWITCH, "off")
    wf = _Workflow(["a", "b", "c"])
    assert res.apply_resources(wf, path) == 0 and wf.resources_of("a") == (2000, 30)


def test_a_stale_or_missing_table_stops_the_workflow(tmp_path: Path,
                                                     monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv(res.ENV_SWITCH, raising=False)
    with pytest.raises(res.ResourcesError, match="gone_rule"):
        res.apply_resources(_Workflow(["a"]), _table_file(tmp_path, ["a", "gone_rule"]))
    with pytest.raises(res.ResourcesError, match="no resource declarations"):
        res.apply_resources(_Workflow(["a"]), tmp_path / "none.yaml")


def test_the_declarations_reach_snakemakes_jobs(tmp_path: Path,
                                                table: dict[str, res.Entry]) -> None:
    """A dry run with profiles/slurm's default-resources: each job shows its rule's declared
    mem_mb and runtime (what the Slurm executor turns into sbatch's --mem and -t), a rule
    left out the defaults; --set-resources wins."""
    project = copy_project(tmp_path)
    proc = subprocess.run(
        [sys.executable, "-m", "snakemake", "-n", "ch4", "--configfile",
         "workflow/config/quick.yaml", "--default-resources", "mem_mb=2000",
         "runtime=30", "--set-resources", "ch4_full:mem_mb=4321"],
        cwd=project, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr + proc.stdout
    jobs = re.findall(r"^(?:local)?rule (\w+):\n(?:    .*\n)*?    resources: (.*)$",
                      proc.stdout + proc.stderr, flags=re.M)
    assert len(jobs) > 50
    seen = set()
    for rule, line in jobs:
        got = dict(kv.split("=", 1) for kv in line.split(", "))
        want = table[rule].declared if rule in table else res.Declared(2000, 30)
        if rule == "ch4_full":
            want = res.Declared(4321, want.runtime)
        assert (int(got["mem_mb"]), int(got["runtime"])) == (want.mem_mb, want.runtime), rule
        seen.add(rule)
    assert "ch4_full" in seen and len(seen & set(table)) > 20
