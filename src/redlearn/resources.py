"""Per-rule resources (``mem_mb``, ``runtime``) from the rules' measured benchmark files, and
the check that no job of a run went above what its rule declares (issue 30 §3).

Every rule with a ``benchmark:`` writes one Snakemake benchmark file per job
(``<results>/benchmarks/**.tsv``: wall seconds ``s``, peak ``max_rss`` in MB, ...). A rule's
declaration is the largest of its jobs' measurements with a margin (:func:`declare`)::

    mem_mb  = 1.5 x max_rss + 500 MB, rounded up to 100 MB
    runtime = max(5, ceil(3 x max_s / 60)) minutes

The factors cover what one benchmark does not see: ``max_rss`` is sampled (every 0.5 s for the
first 15 s of a job, then every 30 s: GNU time saw a job's true peak 35 % above it), a job of
another seed or on another machine may need more; the 500 MB are the Snakemake processes a Slurm
job runs beside the script (the job step's and the one ``srun`` starts, ~177 MB each), whose
memory counts against the job's ``--mem``. Measured on 2026-12-24: docs/pipeline.md.

``workflow/resources.yaml`` holds the declarations with the measurements they come from; the
Snakefile applies them to its rules (:func:`apply_resources`), so that Slurm (``--mem``, ``-t``)
and a local ``--resources mem_mb=...`` see them. ``redlearn resources --from RESULTS ...`` makes
the file, ``redlearn resources --check`` lists the jobs of a run above their declarations.

A warm job's benchmark (``redlearn.warm``: the job's process hands the script to a forked server
and waits) measures the waiting process, ~26 MB, not the job: memory must be measured on jobs
started cold (``REDLEARN_WARM=off``); :func:`measure` refuses a rule measured only warm.
"""

from __future__ import annotations

import contextlib
import csv
import math
import os
import re
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

__all__ = [
    "ENV_SWITCH",
    "RESOURCES_FILE",
    "Benchmark",
    "Declared",
    "Entry",
    "Measured",
    "CheckResult",
    "ResourcesError",
    "Violation",
    "apply_resources",
    "assign",
    "check",
    "check_run",
    "declare",
    "generate",
    "load_rule_patterns",
    "load_table",
    "looks_warm",
    "margin_text",
    "measure",
    "read_benchmark",
    "render_table",
    "rule_patterns",
    "slurm_defaults",
]

RESOURCES_FILE = "workflow/resources.yaml"
"""The declarations, relative to the project root."""
ENV_SWITCH = "REDLEARN_RESOURCES"
"""``off``: :func:`apply_resources` leaves every rule at the default resources."""

MEM_FACTOR = 1.5
"""mem_mb: this times the largest measured ``max_rss`` ..."""
MEM_EXTRA_MB = 500
"""... plus this (the Slurm job's own Snakemake processes) ..."""
MEM_STEP_MB = 100
"""... rounded up to a multiple of this."""
RUNTIME_FACTOR = 3.0
"""runtime: this times the largest measured wall time, in whole minutes ..."""
MIN_RUNTIME = 5
"""... and at least this many minutes."""
WARM_RSS_MB = 60.0
"""A benchmark's ``max_rss`` below this is a warm job's (the waiting process: ~26 MB), not a
job's: a cold job imports numpy and more (>= 100 MB)."""

_COLUMNS = ("s", "max_rss")


class ResourcesError(ValueError):
    """Benchmark files or the declarations are missing, malformed or do not fit the rules."""


@dataclass(frozen=True)
class Benchmark:
    """One job's benchmark file: its wall seconds and peak resident memory (MB)."""

    path: Path
    seconds: float
    max_rss_mb: float | None  # None: Snakemake wrote NA (the job ended before a sample)


@dataclass(frozen=True)
class Measured:
    """The largest measurements over a rule's benchmark files (its jobs, of one or more runs)."""

    files: int
    max_s: float
    max_rss_mb: float


@dataclass(frozen=True)
class Declared:
    """What a rule asks for: memory in MB, wall time in minutes."""

    mem_mb: int
    runtime: int


@dataclass(frozen=True)
class Entry:
    """A rule's line of ``resources.yaml``: its declaration and what it was made from."""

    declared: Declared
    measured: Measured


@dataclass(frozen=True)
class Violation:
    """A job whose benchmark is above its rule's declaration."""

    rule: str
    path: Path
    resource: str  # "mem_mb" or "runtime"
    measured: float  # MB, or minutes
    declared: int

    def __str__(self) -> str:
        unit = "MB" if self.resource == "mem_mb" else "min"
        return (f"{self.rule}: {self.path} {self.resource} {self.measured:.1f} {unit} > "
                f"declared {self.declared} {unit}")


# ------------------------------------------------------------------ benchmark files
def read_benchmark(path: str | Path) -> Benchmark:
    """A Snakemake benchmark file (a header row, then one row; with ``repeat``, the largest)."""
    path = Path(path)
    with open(path, newline="", encoding="utf-8") as fh:
        rows = list(csv.reader(fh, delimiter="\t"))
    if len(rows) < 2 or any(c not in rows[0] for c in _COLUMNS):
        raise ResourcesError(f"{path}: not a Snakemake benchmark file (no s and max_rss)")
    col = {name: rows[0].index(name) for name in _COLUMNS}

    def value(row: list[str], name: str) -> float | None:
        text = row[col[name]].strip()
        if text in ("", "NA"):
            return None
        try:
            return float(text)
        except ValueError:
            raise ResourcesError(f"{path}: {name} is {text!r}, not a number") from None

    seconds = [value(r, "s") for r in rows[1:] if r]
    rss = [v for r in rows[1:] if r and (v := value(r, "max_rss")) is not None]
    if not seconds or any(s is None for s in seconds):
        raise ResourcesError(f"{path}: no wall time s")
    return Benchmark(path, max(s for s in seconds if s is not None), max(rss) if rss else None)


def looks_warm(bench: Benchmark) -> bool:
    """Whether ``bench`` is a warm job's (its ``max_rss`` is the waiting process's)."""
    return bench.max_rss_mb is not None and bench.max_rss_mb < WARM_RSS_MB


def rule_patterns(workflow: Any) -> dict[str, re.Pattern[str]]:
    """{rule name: regular expression of its benchmark files relative to the results folder
    (``benchmarks/...``)}, for the rules of a parsed Snakemake ``workflow`` that have a
    ``benchmark:``. The expression carries the rule's wildcard constraints."""
    from snakemake.io import regex_from_filepattern

    results = str(workflow.globals["RESULTS"]).rstrip("/") + "/"
    out: dict[str, re.Pattern[str]] = {}
    for rule in workflow.rules:
        if not rule.benchmark:
            continue
        pattern = str(rule.benchmark.file)
        if not pattern.startswith(results):
            raise ResourcesError(f"rule {rule.name}: its benchmark {pattern} is not under "
                                 f"{results}")
        out[rule.name] = re.compile(regex_from_filepattern(pattern[len(results):]))
    return out


@contextlib.contextmanager
def _env(name: str, value: str) -> Iterator[None]:
    old = os.environ.get(name)
    os.environ[name] = value
    try:
        yield
    finally:
        if old is None:
            os.environ.pop(name, None)
        else:
            os.environ[name] = old


def load_rule_patterns(root: str | Path, profile: str = "full") -> dict[str, re.Pattern[str]]:
    """:func:`rule_patterns` of the project at ``root`` parsed with the profile's config
    (``workflow/config/<profile>.yaml``, whose lists are the wildcards' constraints). The
    declarations are not applied while parsing, so a stale ``resources.yaml`` does not stop
    the making of a new one."""
    from snakemake.api import SnakemakeApi
    from snakemake.settings.types import (
        ConfigSettings,
        OutputSettings,
        Quietness,
        ResourceSettings,
    )

    root = Path(root).resolve()
    configfile = root / "workflow" / "config" / f"{profile}.yaml"
    if not configfile.is_file():
        raise FileNotFoundError(f"no profile config {configfile}")
    cwd = Path.cwd()
    try:
        with _env(ENV_SWITCH, "off"), SnakemakeApi(OutputSettings(quiet={Quietness.ALL})) as api:
            workflow_api = api.workflow(
                resource_settings=ResourceSettings(),
                config_settings=ConfigSettings(configfiles=[configfile]),
                snakefile=root / "Snakefile",
                workdir=root,
            )
            return rule_patterns(workflow_api._workflow)
    finally:
        os.chdir(cwd)


def assign(results: str | Path, patterns: Mapping[str, re.Pattern[str]]
           ) -> tuple[dict[str, list[Benchmark]], list[Path]]:
    """The benchmark files under ``<results>/benchmarks`` by rule, and the files no rule's
    pattern matches (left by an older version of the pipeline). A file two rules match is an
    error, and so is a folder without any benchmark file."""
    results = Path(results)
    bench = results / "benchmarks"
    files = sorted(bench.rglob("*.tsv")) if bench.is_dir() else []
    if not files:
        raise ResourcesError(f"no benchmark file under {bench}: run the pipeline first")
    by_rule: dict[str, list[Benchmark]] = {}
    unmatched: list[Path] = []
    for path in files:
        rel = path.relative_to(results).as_posix()
        rules = [name for name, rx in patterns.items() if rx.match(rel)]
        if len(rules) > 1:
            raise ResourcesError(f"{path}: matches the benchmarks of rules {', '.join(rules)}")
        if rules:
            by_rule.setdefault(rules[0], []).append(read_benchmark(path))
        else:
            unmatched.append(path)
    return by_rule, unmatched


# ------------------------------------------------------------------ declarations
def measure(benchmarks: Iterable[Benchmark], rule: str = "?") -> Measured:
    """The largest wall time and memory over a rule's jobs (of one or more runs). A rule
    whose every memory measurement is a warm job's (:func:`looks_warm`) is an error."""
    benchmarks = list(benchmarks)
    if not benchmarks:
        raise ResourcesError(f"rule {rule}: no benchmark file")
    rss = [b.max_rss_mb for b in benchmarks if b.max_rss_mb is not None]
    if not rss:
        raise ResourcesError(f"rule {rule}: no max_rss in any of its {len(benchmarks)} "
                             "benchmark files")
    if max(rss) < WARM_RSS_MB:
        raise ResourcesError(
            f"rule {rule}: max_rss {max(rss):.1f} MB is a warm job's (redlearn.warm measures "
            "the waiting process): add a run of its jobs started cold (REDLEARN_WARM=off)")
    return Measured(len(benchmarks), max(b.seconds for b in benchmarks), max(rss))


def declare(measured: Measured) -> Declared:
    """The declaration of a rule measured as ``measured`` (the margin: module docstring)."""
    mem = MEM_FACTOR * measured.max_rss_mb + MEM_EXTRA_MB
    runtime = math.ceil(RUNTIME_FACTOR * measured.max_s / 60.0)
    return Declared(mem_mb=MEM_STEP_MB * math.ceil(mem / MEM_STEP_MB),
                    runtime=max(MIN_RUNTIME, runtime))


def render_table(measured: Mapping[str, Measured], header: str = "") -> str:
    """``resources.yaml``: ``header`` as comments, then per rule (sorted) its declaration and
    the measurements it comes from."""
    lines = [f"# {line}".rstrip() for line in header.splitlines()]
    for name in sorted(measured):
        m = measured[name]
        d = declare(m)
        lines += [f"{name}:", f"  mem_mb: {d.mem_mb}", f"  runtime: {d.runtime}",
                  f"  measured: {{files: {m.files}, max_s: {m.max_s:.2f}, "
                  f"max_rss_mb: {m.max_rss_mb:.2f}}}"]
    return "\n".join(lines) + "\n"


def load_table(path: str | Path) -> dict[str, Entry]:
    """``resources.yaml``: {rule: :class:`Entry`}."""
    path = Path(path)
    if not path.is_file():
        raise ResourcesError(f"no resource declarations {path}: make it with "
                             "`redlearn resources --from RESULTS`")
    data = yaml.safe_load(path.read_text(encoding="utf-8")) or {}
    if not isinstance(data, dict):
        raise ResourcesError(f"{path}: not a mapping of rule names")
    out: dict[str, Entry] = {}
    for name, item in data.items():
        try:
            m = item["measured"]
            out[str(name)] = Entry(
                Declared(int(item["mem_mb"]), int(item["runtime"])),
                Measured(int(m["files"]), float(m["max_s"]), float(m["max_rss_mb"])))
        except (KeyError, TypeError, ValueError) as exc:
            raise ResourcesError(f"{path}: rule {name}: needs mem_mb, runtime and measured "
                                 f"{{files, max_s, max_rss_mb}} ({exc!r})") from None
    return out


def check(by_rule: Mapping[str, Iterable[Benchmark]], table: Mapping[str, Entry],
          default: Declared | None = None) -> list[Violation]:
    """Every job whose benchmark is above its rule's declared ``mem_mb`` or ``runtime``. A
    rule missing from ``table`` is held to ``default`` (the profile's default-resources), or,
    without one, each of its jobs is a violation (``resource`` ``undeclared``). No benchmark
    at all is an error, not a pass."""
    out: list[Violation] = []
    seen = 0
    for rule in sorted(by_rule):
        entry = table.get(rule)
        limit = entry.declared if entry else default
        for b in by_rule[rule]:
            seen += 1
            if limit is None:
                out.append(Violation(rule, b.path, "undeclared", 0.0, 0))
                continue
            if b.max_rss_mb is not None and b.max_rss_mb > limit.mem_mb:
                out.append(Violation(rule, b.path, "mem_mb", b.max_rss_mb, limit.mem_mb))
            if b.seconds / 60.0 > limit.runtime:
                out.append(Violation(rule, b.path, "runtime", b.seconds / 60.0, limit.runtime))
    if not seen:
        raise ResourcesError("no benchmark file to check")
    return out


# ------------------------------------------------------------------ the command line's side
def margin_text() -> str:
    """The margin of :func:`declare`, in words (two lines of the header of
    ``resources.yaml``)."""
    return (f"mem_mb = {MEM_FACTOR:g} x max_rss_mb + {MEM_EXTRA_MB} MB, rounded up to "
            f"{MEM_STEP_MB} MB;\nruntime = max({MIN_RUNTIME}, ceil({RUNTIME_FACTOR:g} x max_s "
            "/ 60)) minutes")


def generate(root: str | Path, runs: Iterable[str | Path], profile: str = "full",
             note: str = "") -> tuple[str, list[str]]:
    """``resources.yaml`` from the benchmark files of the results folders ``runs`` (the
    largest measurement per rule over all of them), and the rules with a ``benchmark:`` that
    none of them measured (they keep the default resources). A benchmark file that no rule
    of the workflow at ``root`` writes is an error (a run of another version)."""
    runs = [Path(r) for r in runs]
    if not runs:
        raise ResourcesError("no results folder to measure")
    patterns = load_rule_patterns(root, profile)
    merged: dict[str, list[Benchmark]] = {}
    for run in runs:
        by_rule, unmatched = assign(run, patterns)
        if unmatched:
            raise ResourcesError(f"{len(unmatched)} benchmark files of {run} belong to no rule "
                                 f"of the workflow, e.g. {unmatched[0]}")
        for rule, benchmarks in by_rule.items():
            merged.setdefault(rule, []).extend(benchmarks)
    measured = {rule: measure(b, rule) for rule, b in merged.items()}
    command = " ".join(["redlearn resources", *(["--profile", profile] if profile != "full"
                                                 else []), *(f"--from {r}" for r in runs)])
    header = "\n".join([
        "Per-rule resources (issue 30 §3), applied by the Snakefile to every rule it names:",
        "mem_mb (MB) and runtime (minutes) from the largest measurement over the rule's",
        "benchmark files (measured: files, max_s = wall seconds, max_rss_mb = peak resident MB).",
        "Made by:",
        f"  {command} > {RESOURCES_FILE}",
        *(f"{'Margin:' if i == 0 else ''.ljust(7)} {line}"
          for i, line in enumerate(margin_text().splitlines())),
        *note.splitlines(),
        "A rule left out keeps default-resources (profiles/slurm/config.yaml). Do not edit: "
        "make again.",
    ])
    return render_table(measured, header), sorted(set(patterns) - set(measured))


def slurm_defaults(root: str | Path) -> Declared | None:
    """``mem_mb`` and ``runtime`` of the default-resources of ``profiles/slurm``, what a rule
    missing from ``resources.yaml`` gets (None if the profile sets neither)."""
    path = Path(root) / "profiles" / "slurm" / "config.yaml"
    if not path.is_file():
        return None
    cfg = yaml.safe_load(path.read_text(encoding="utf-8")) or {}
    res = cfg.get("default-resources") or {}
    if isinstance(res, list):  # the list form, ["mem_mb=2000", ...]
        res = dict(str(item).split("=", 1) for item in res)
    try:
        return Declared(int(res["mem_mb"]), int(res["runtime"]))
    except (KeyError, ValueError):
        return None


@dataclass(frozen=True)
class CheckResult:
    """What :func:`check_run` found in a run's benchmark files."""

    violations: list[Violation]
    files: int
    warm: int  # files whose max_rss is a warm job's: their memory is not checked
    unmatched: list[Path]


def check_run(root: str | Path, results: str | Path, profile: str = "full") -> CheckResult:
    """:func:`check` of the benchmark files of the run ``results`` against the project's
    ``resources.yaml`` (a rule it leaves out: against :func:`slurm_defaults`)."""
    table = load_table(Path(root) / RESOURCES_FILE)
    by_rule, unmatched = assign(results, load_rule_patterns(root, profile))
    benchmarks = [b for v in by_rule.values() for b in v]
    violations = check(by_rule, table, slurm_defaults(root))
    return CheckResult(violations, len(benchmarks), sum(map(looks_warm, benchmarks)),
                       unmatched)


# ------------------------------------------------------------------ the Snakefile's side
def apply_resources(workflow: Any, path: str | Path) -> int:
    """Set each rule's ``mem_mb`` and ``runtime`` from ``resources.yaml`` (the Snakefile
    calls it after its last ``include:``); return how many rules were set. A rule the file
    leaves out keeps the default resources, a resource set on the command line
    (``--set-resources``) wins, and a rule the file names that the workflow does not have is
    an error (a stale file). ``$REDLEARN_RESOURCES=off`` sets nothing."""
    if os.environ.get(ENV_SWITCH, "").strip().lower() in ("off", "0", "false", "no"):
        return 0
    table = load_table(path)
    rules = {rule.name: rule for rule in workflow.rules}
    stale = sorted(set(table) - set(rules))
    if stale:
        raise ResourcesError(f"{path} declares resources of rules the workflow does not have: "
                             f"{', '.join(stale)}; make it again (redlearn resources)")
    # --set-resources as Snakemake applied it to the rules: its sizes under one name (mem,
    # mem_mib and mem_mb are all "mem_mb")
    overwrite = workflow.resource_settings._parsed_overwrite_resources
    for name, entry in table.items():
        given = overwrite.get(name, {})
        update = {key: value for key, value in (("mem_mb", entry.declared.mem_mb),
                                                ("runtime", entry.declared.runtime))
                  if key not in given}
        rules[name].resources.update(update)
    return len(table)
