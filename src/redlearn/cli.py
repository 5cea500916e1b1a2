"""``redlearn``: run the pipeline, read the claims ledger, build the report, check a run.

    redlearn run [--profile full] [--chapter 4] [--target FILE] [--cores N] [--dry-run]
                 [-- SNAKEMAKE ARGS]
    redlearn claims [--profile full] [--all-columns]
    redlearn report [--profile full]
    redlearn check [--profile full] [--root DIR]
    redlearn timings [--profile full] [--top N] [--against RESULTS]
    redlearn resources [--profile full] [--from RESULTS ...] [--check] [--note TEXT]

Every command works from anywhere inside the project: the root is the nearest folder above the
current one that holds the ``Snakefile``. ``run`` first removes a stale Snakemake lock (a killed
run's; :mod:`redlearn.locks`; a live run's is kept, and Snakemake runs beside it what writes
other files); then it removes every data set or model whose content no longer matches the
checksum its job recorded (:mod:`redlearn.integrity`), so that the run regenerates it.
"""

from __future__ import annotations

import argparse
import math
import subprocess
import sys
from collections.abc import Sequence
from pathlib import Path

from redlearn.check import CheckError, run_check
from redlearn.claims import ClaimsError, read_ledger
from redlearn.integrity import repair_named
from redlearn.locks import clear_stale_lock
from redlearn.paths import (
    claims_path,
    expected_path,
    find_project_root,
    profile_config,
    results_path,
)
from redlearn.texttable import format_table
from redlearn.timings import by_chapter, stage_times

__all__ = ["main", "snakemake_command"]

_SHORT_COLUMNS = ["claim_id", "model", "thesis_value", "criterion", "reproduced_mean",
                  "reproduced_std", "n_runs", "verdict"]


def _root(arg: str | None) -> Path:
    return find_project_root(arg) if arg else find_project_root()


def snakemake_command(profile: str, *extra: str, targets: Sequence[str] = ()) -> list[str]:
    """The Snakemake call for ``profile`` (the interpreter running this, so the same venv).
    Targets come first: ``--configfile`` takes every following word up to the next option."""
    return [sys.executable, "-m", "snakemake", *targets, "--configfile",
            f"workflow/config/{profile}.yaml", *extra]


def _check_profile(root: Path, profile: str) -> None:
    # Raises FileNotFoundError naming the missing workflow/config/<profile>.yaml.
    profile_config(root, profile)


def _run(args: argparse.Namespace, extra: list[str]) -> int:
    root = _root(args.root)
    _check_profile(root, args.profile)
    opts: list[str] = []
    if args.cores is not None:
        opts += ["--cores", str(args.cores)]
    if args.dry_run:
        opts.append("--dry-run")
    targets = [f"ch{n}" for n in args.chapter or []] + list(args.target or [])
    dry = args.dry_run or any(a in ("-n", "--dry-run", "--dryrun") for a in extra)
    if not dry:
        clear_stale_lock(root)  # a stale lock removed; a live run's kept
        removed = repair_named(root, args.profile)  # corrupted data or models
        if removed:  # asked for by name: Snakemake does not remake a missing intermediate
            targets = (targets or ["all"]) + removed
    cmd = snakemake_command(args.profile, *opts, *extra, targets=targets)
    print("+", " ".join(cmd[1:]), flush=True)
    if not args.dry_run:  # the jobs start warm (redlearn.warm; REDLEARN_WARM=off: they do not)
        cmd = [sys.executable, "-m", "redlearn.warm", *cmd]
    return subprocess.call(cmd, cwd=root)


def _report(args: argparse.Namespace, extra: list[str]) -> int:
    root = _root(args.root)
    report = (results_path(root, args.profile) / "report.html").relative_to(root)
    cmd = snakemake_command(args.profile, "--report", str(report), *extra)
    print("+", " ".join(cmd[1:]), flush=True)
    rc = subprocess.call(cmd, cwd=root)
    if rc == 0:
        print(f"report: {root / report}")
    return rc


def _cell(x: object) -> str:
    if isinstance(x, float):
        return "—" if math.isnan(x) else f"{x:.6g}"
    return str(x)


def _claims(args: argparse.Namespace, extra: list[str]) -> int:
    root = _root(args.root)
    csv = results_path(root, args.profile) / "claims.csv"
    if not csv.is_file():
        print(f"{csv} does not exist: run `redlearn run --profile {args.profile}` first",
              file=sys.stderr)
        return 2
    ledger = read_ledger(csv)
    columns = list(ledger.columns) if args.all_columns else _SHORT_COLUMNS
    rows = [[_cell(v) for v in rec] for rec in ledger[columns].itertuples(index=False)]
    print(format_table(columns, rows, max_width=200 if args.all_columns else 60))
    counts = ledger["verdict"].value_counts()
    print("\n" + ", ".join(f"{k}: {v}" for k, v in counts.items()) + f"   ({csv})")
    return 0


def _check(args: argparse.Namespace, extra: list[str]) -> int:
    root = _root(args.root)
    results = results_path(root, args.profile)
    try:
        rows = run_check(results, expected_path(root, args.profile), claims_path(root))
    except (CheckError, ClaimsError, FileNotFoundError) as exc:
        print(f"check: {exc}", file=sys.stderr)
        return 2
    header = ["kind", "name", "expected", "got", "result", "detail"]
    table = [[r.kind, r.name, r.expected, r.got, "ok" if r.ok else "FAIL", r.detail]
             for r in rows]
    print(format_table(header, table, max_width=90))
    failures = [r for r in rows if not r.ok]
    print(f"\n{len(rows) - len(failures)} passed, {len(failures)} failed ({results})")
    if not rows:
        print("check: nothing to check (no must_hold claim, no expected metric)",
              file=sys.stderr)
    for r in failures:
        print(f"FAIL {r.kind} {r.name}: expected {r.expected}, got {r.got} ({r.detail})",
              file=sys.stderr)
    return 1 if failures else 0


def _timings(args: argparse.Namespace, extra: list[str]) -> int:
    results = results_path(_root(args.root), args.profile)
    times = stage_times(results)
    total = sum(t.seconds for t in times)
    rows = [[t.stage, t.jobs, f"{t.seconds:.0f}", f"{100 * t.seconds / total:.1f}",
             f"{t.max_seconds:.1f}"] for t in times[: args.top or None]]
    print(format_table(["stage (N: a seed, trial or value)", "jobs", "job-s", "%", "max s"],
                       rows, max_width=80))
    jobs = sum(t.jobs for t in times)
    print(f"\n{jobs} jobs, {total:.0f} job-seconds ({total / 60:.1f} min of one core, at least "
          f"{total / 120:.1f} min of wall time on 2 cores), from {results / 'benchmarks'}")
    if args.against:
        other = by_chapter(stage_times(args.against))
        here = by_chapter(times)
        rows = []
        for key in sorted(set(here) | set(other)):
            (j1, s1), (j0, s0) = here.get(key, (0, 0.0)), other.get(key, (0, 0.0))
            rows.append([key, j0, f"{s0:.0f}", j1, f"{s1:.0f}",
                         f"{s1 / s0:.2f}" if s0 else "-"])
        s0, s1 = sum(v[1] for v in other.values()), sum(v[1] for v in here.values())
        rows.append(["total", sum(v[0] for v in other.values()), f"{s0:.0f}", jobs,
                     f"{s1:.0f}", f"{s1 / s0:.2f}" if s0 else "-"])
        print(f"\nper chapter, against {Path(args.against) / 'benchmarks'} (before) :")
        print(format_table(["chapter", "jobs before", "job-s before", "jobs", "job-s",
                            "ratio"], rows, max_width=80))
    return 0


def _resources(args: argparse.Namespace, extra: list[str]) -> int:
    from redlearn import resources

    root = _root(args.root)
    runs = [Path(r) for r in args.runs] or [results_path(root, args.profile)]
    try:
        if not args.check:
            text, missing = resources.generate(root, runs, args.profile, note=args.note)
            sys.stdout.write(text)
            if missing:
                print(f"resources: no benchmark of {', '.join(missing)}: they keep the "
                      "default resources", file=sys.stderr)
            return 0
        failed = 0
        for run in runs:
            result = resources.check_run(root, run, args.profile)
            for v in result.violations:
                print(f"FAIL {v}", file=sys.stderr)
            for path in result.unmatched:
                print(f"resources: {path} belongs to no rule (an older run's?): not checked",
                      file=sys.stderr)
            warm = (f"; {result.warm} measured warm (redlearn.warm): their memory is the "
                    "waiting process's" if result.warm else "")
            print(f"resources: {result.files} benchmark files of {run} against "
                  f"{resources.RESOURCES_FILE}: {len(result.violations)} above their rule's "
                  f"mem_mb or runtime{warm}")
            failed += bool(result.violations)
        return 1 if failed else 0
    except resources.ResourcesError as exc:
        print(f"resources: {exc}", file=sys.stderr)
        return 2


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="redlearn", description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)

    def add(name: str, help_: str) -> argparse.ArgumentParser:
        p = sub.add_parser(name, help=help_)
        p.add_argument("--profile", default="full",
                       help="config profile: workflow/config/<profile>.yaml (default: full)")
        p.add_argument("--root", default=None,
                       help="project root (default: found from the current folder)")
        return p

    run = add("run", "run the pipeline (extra Snakemake arguments after --)")
    run.add_argument("--chapter", type=int, action="append",
                     help="only this chapter (rule ch<N>); repeatable")
    run.add_argument("--target", action="append",
                     help="an output file or rule to make; repeatable")
    run.add_argument("--cores", type=int, default=None,
                     help="cores (default: from profiles/default)")
    run.add_argument("--dry-run", "-n", action="store_true", help="only show the jobs")
    run.set_defaults(func=_run)

    claims = add("claims", "print the claims ledger (claims.csv) of a profile")
    claims.add_argument("--all-columns", action="store_true", help="every ledger column")
    claims.set_defaults(func=_claims)

    report = add("report", "build <results>/report.html with snakemake --report")
    report.set_defaults(func=_report)

    check = add("check", "gate a finished run: must-hold claims and expected metrics")
    check.set_defaults(func=_check)

    timings = add("timings", "job-seconds per stage of a finished run (its benchmark files)")
    timings.add_argument("--top", type=int, default=0, help="only the N costliest stages")
    timings.add_argument("--against", default=None, metavar="RESULTS",
                         help="another run's results folder: job-seconds per chapter beside it")
    timings.set_defaults(func=_timings)
    res = add("resources", "per-rule mem_mb and runtime from benchmark files (print the "
              "resources.yaml), or --check a run against them")
    res.add_argument("--from", dest="runs", action="append", default=[], metavar="RESULTS",
                     help="a run's results folder (repeatable; default: the profile's)")
    res.add_argument("--check", action="store_true",
                     help="list the jobs above their rule's declared mem_mb or runtime")
    res.add_argument("--note", default="", help="a line for the file's header (the runs)")
    res.set_defaults(func=_resources)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``redlearn`` console script."""
    argv = list(sys.argv[1:] if argv is None else argv)
    extra: list[str] = []
    if "--" in argv:
        cut = argv.index("--")
        argv, extra = argv[:cut], argv[cut + 1:]
    args = _parser().parse_args(argv)
    if extra and args.command not in ("run", "report"):
        _parser().error(f"extra Snakemake arguments are only for run and report: {extra}")
    try:
        return int(args.func(args, extra))
    except FileNotFoundError as exc:
        print(f"redlearn: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
