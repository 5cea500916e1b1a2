"""``redlearn check``: the gate CI applies to a finished pipeline run.

Two things are checked, and every failure is listed (nothing stops at the first):

(a) every (claim, model) in a claim's ``must_hold`` has verdict ``reproduced`` in
    ``claims.csv``;
(b) every metric of ``workflow/config/expected/<profile>.yaml`` is in ``metrics.json`` with
    ``|mean - value| <= atol + rtol * |value|``.

The expected file maps a metric id to ``{value, rtol, atol, source}``; ``rtol`` and ``atol``
default to 0, ``source`` says where the value comes from (a thesis figure, a previous run).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from redlearn.aggregate import read_summary
from redlearn.claims import Claim, load_claims, read_ledger

__all__ = ["CheckError", "Expected", "CheckRow", "load_expected", "check_claims",
           "check_metrics", "run_check"]


class CheckError(ValueError):
    """An input of the check (expected values, ledger, metrics) is missing or malformed."""


@dataclass(frozen=True)
class Expected:
    """The expected value of one metric and its tolerance."""

    metric_id: str
    value: float
    rtol: float = 0.0
    atol: float = 0.0
    source: str = ""

    def tolerance(self) -> float:
        """Largest accepted ``|mean - value|``."""
        return self.atol + self.rtol * abs(self.value)


@dataclass(frozen=True)
class CheckRow:
    """One line of the check's table."""

    kind: str  # "claim" or "metric"
    name: str
    expected: str
    got: str
    ok: bool
    detail: str = ""


def _num(raw: Any, where: str) -> float:
    if isinstance(raw, bool) or not isinstance(raw, int | float):
        raise CheckError(f"{where} must be a number, got {raw!r}")
    return float(raw)


def load_expected(path: str | Path) -> list[Expected]:
    """Read an expected-values file (an empty mapping is allowed)."""
    path = Path(path)
    if not path.is_file():
        raise CheckError(f"no expected-values file {path}")
    raw = yaml.safe_load(path.read_text(encoding="utf-8"))
    if raw is None:
        raw = {}
    if not isinstance(raw, dict):
        raise CheckError(f"{path}: must be a mapping metric_id -> {{value, rtol, atol, source}}")
    out = []
    for metric_id, entry in raw.items():
        where = f"{path}: '{metric_id}'"
        if not isinstance(entry, dict):
            raise CheckError(f"{where} must be a mapping")
        extra = set(entry) - {"value", "rtol", "atol", "source"}
        if extra:
            raise CheckError(f"{where}: unknown keys {sorted(extra)}")
        rtol = _num(entry.get("rtol", 0.0), f"{where} rtol")
        atol = _num(entry.get("atol", 0.0), f"{where} atol")
        if rtol < 0 or atol < 0:
            raise CheckError(f"{where}: rtol and atol must be >= 0")
        out.append(
            Expected(str(metric_id), _num(entry.get("value"), f"{where} value"), rtol, atol,
                     str(entry.get("source", "")))
        )
    return out


def check_claims(claims: list[Claim], ledger_csv: str | Path) -> list[CheckRow]:
    """(a): one row per must_hold (claim, model)."""
    ledger = read_ledger(ledger_csv)
    rows = []
    for claim in claims:
        for model in claim.must_hold:
            name = f"{claim.id} [{model}]"
            hit = ledger[(ledger["claim_id"] == claim.id) & (ledger["model"] == model)]
            if hit.empty:
                rows.append(CheckRow("claim", name, "reproduced", "absent", False,
                                     "missing from claims.csv"))
                continue
            row = hit.iloc[0]
            verdict = str(row["verdict"])
            mean = float(row["reproduced_mean"])
            rows.append(CheckRow("claim", name, "reproduced", verdict, verdict == "reproduced",
                                 f"mean {mean:.6g}, {row['criterion']}"))
    return rows


def check_metrics(expected: list[Expected], metrics_json: str | Path) -> list[CheckRow]:
    """(b): one row per expected metric."""
    summary = read_summary(metrics_json)
    rows = []
    for exp in expected:
        want = f"{exp.value:.6g} ± {exp.tolerance():.3g}"
        entry = summary.get(exp.metric_id)
        if entry is None:
            rows.append(CheckRow("metric", exp.metric_id, want, "absent", False,
                                 "missing from metrics.json"))
            continue
        mean = float(entry["mean"])
        diff = abs(mean - exp.value)
        ok = not math.isnan(mean) and diff <= exp.tolerance()
        rows.append(CheckRow("metric", exp.metric_id, want, f"{mean:.6g}", ok,
                             f"|diff| {diff:.3g}" + (f"; {exp.source}" if exp.source else "")))
    return rows


def run_check(results: str | Path, expected_file: str | Path,
              claims_file: str | Path) -> list[CheckRow]:
    """Both checks on the results folder of one profile."""
    results = Path(results)
    for name in ("claims.csv", "metrics.json"):
        if not (results / name).is_file():
            raise CheckError(f"{results / name} does not exist: run the pipeline first")
    claims = load_claims(claims_file)
    return check_claims(claims, results / "claims.csv") + check_metrics(
        load_expected(expected_file), results / "metrics.json"
    )
