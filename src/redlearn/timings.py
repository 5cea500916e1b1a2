"""Job-seconds per rule of a finished run, from Snakemake's benchmark files
(``results/<profile>/benchmarks/**.tsv``, one per job): what each stage costs, so whoever adds
one sees it."""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from redlearn.resources import read_benchmark

__all__ = ["StageTime", "by_chapter", "stage_times"]

#: a wildcard value in a benchmark path (a seed, trial, gain), not the chapter of "ch4"
_NUMBER = re.compile(r"(?<!ch)\d+(\.\d+)?")


@dataclass
class StageTime:
    stage: str  # the benchmark path with its wildcard values (numbers) replaced by N
    jobs: int
    seconds: float  # wall seconds of all its jobs
    max_seconds: float


def stage_times(results: str | Path) -> list[StageTime]:
    """Per stage (benchmark files that differ only in their numbers: seeds, trials, gains),
    the jobs, their total and largest wall seconds; the costliest stage first. Every file
    under ``benchmarks/`` counts, also those of jobs an older version of the pipeline ran."""
    bench = Path(results) / "benchmarks"
    if not bench.is_dir():
        raise FileNotFoundError(f"no benchmark files under {bench}: run the pipeline first")
    groups: dict[str, list[float]] = {}
    for path in sorted(bench.rglob("*.tsv")):
        stage = _NUMBER.sub("N", str(path.relative_to(bench).with_suffix("")))
        groups.setdefault(stage, []).append(read_benchmark(path).seconds)
    out = [StageTime(k, len(v), sum(v), max(v)) for k, v in groups.items()]
    return sorted(out, key=lambda s: (-s.seconds, s.stage))


def by_chapter(times: list[StageTime]) -> dict[str, tuple[int, float]]:
    """{chapter folder (``ch4``, ``ch5``, ``ch6``; ``ledger`` for the rest): (jobs, job-seconds)}
    of :func:`stage_times`' stages."""
    out: dict[str, tuple[int, float]] = {}
    for s in times:
        head = s.stage.split("/", 1)[0]
        key = head if "/" in s.stage and head.startswith("ch") else "ledger"
        jobs, seconds = out.get(key, (0, 0.0))
        out[key] = (jobs + s.jobs, seconds + s.seconds)
    return dict(sorted(out.items()))
