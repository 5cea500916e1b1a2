#!/usr/bin/env python3
"""Compare two runs of a profile file by file: every result, model and data file of tree A
against tree B, bytes first, then (for files that differ) whether they differ in content.

    tools/compare_runs.py TREE_A TREE_B [--profile full]

Lists the files present in one tree only and the files whose bytes differ, grouped by folder;
the timing, log and report files (benchmarks/, logs/, report.html, executed notebooks) differ by
nature and are counted apart. Exit status 0 when every compared file is byte-identical."""

from __future__ import annotations

import argparse
import hashlib
import sys
from collections import Counter
from pathlib import Path

#: paths (relative to results/<profile>/) that hold times, logs or dates, not results
VOLATILE = ("benchmarks/", "logs/", "report.html", "notebooks/")


def digests(root: Path, profile: str) -> dict[str, str]:
    out = {}
    for top in ("results", "models", "data"):
        base = root / top / profile
        if not base.is_dir():
            continue
        for p in sorted(base.rglob("*")):
            if p.is_file():
                out[f"{top}/{profile}/{p.relative_to(base)}"] = hashlib.sha256(
                    p.read_bytes()).hexdigest()
    return out


def volatile(rel: str, profile: str) -> bool:
    inner = rel.split("/", 2)[2] if rel.startswith(f"results/{profile}/") else ""
    return any(inner.startswith(v) for v in VOLATILE)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("a", type=Path)
    ap.add_argument("b", type=Path)
    ap.add_argument("--profile", default="full")
    args = ap.parse_args()
    da, db = digests(args.a, args.profile), digests(args.b, args.profile)
    keys = sorted(set(da) | set(db))
    only_a = [k for k in keys if k not in db and not volatile(k, args.profile)]
    only_b = [k for k in keys if k not in da and not volatile(k, args.profile)]
    both = [k for k in keys if k in da and k in db]
    skipped = [k for k in both if volatile(k, args.profile)]
    compared = [k for k in both if not volatile(k, args.profile)]
    differ = [k for k in compared if da[k] != db[k]]
    by_dir = Counter(str(Path(k).parent) for k in differ)
    print(f"{len(compared)} files compared ({len(skipped)} timing/log/report files not), "
          f"{len(compared) - len(differ)} byte-identical, {len(differ)} differ; "
          f"{len(only_a)} only in {args.a}, {len(only_b)} only in {args.b}")
    for d, n in sorted(by_dir.items()):
        print(f"  differ: {d}/ ({n} files)")
    for k in differ[:200]:
        print(f"    {k}")
    for k in only_a[:50]:
        print(f"  only in A: {k}")
    for k in only_b[:50]:
        print(f"  only in B: {k}")
    return 0 if not (differ or only_a or only_b) else 1


if __name__ == "__main__":
    sys.exit(main())
