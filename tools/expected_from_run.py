#!/usr/bin/env python
"""Print YAML entries for workflow/config/expected/<profile>.yaml from a run's metrics.json.

    .venv/bin/python tools/expected_from_run.py quick --prefix ch4. --rtol 1e-6 --atol 1e-9 \
        --source "analytic, deterministic"

Only metrics not already listed are printed: review them, then append them by hand. An
expected value records what the pipeline gave once (a regression guard); it is never a
thesis number, and a tolerance is never widened to make a failing check pass.
"""

from __future__ import annotations

import argparse
import json
import subprocess
from pathlib import Path

import yaml

root = Path(__file__).resolve().parents[1]
ap = argparse.ArgumentParser()
ap.add_argument("profile")
ap.add_argument("--prefix", default="")
ap.add_argument("--rtol", type=float, default=0.0)
ap.add_argument("--atol", type=float, default=0.0)
ap.add_argument("--source", default="")
args = ap.parse_args()
metrics = json.loads((root / "results" / args.profile / "metrics.json").read_text())
listed = yaml.safe_load((root / "workflow/config/expected" / f"{args.profile}.yaml").read_text())
commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=root, capture_output=True,
                        text=True).stdout.strip()
for mid, m in sorted(metrics.items()):
    if not mid.startswith(args.prefix) or mid in (listed or {}):
        continue
    print(f"{mid}:")
    print(f"  value: {m['mean']!r}")
    print(f"  rtol: {args.rtol:.1e}")  # "1.0e-06": PyYAML reads "1e-06" as a string
    print(f"  atol: {args.atol:.1e}")
    print(f'  source: "quick run of {commit}, {args.source} (n={m["n"]}, {m["unit"]})"')
