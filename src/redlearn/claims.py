"""The claims ledger: what the thesis states, what this replication measures, and a verdict.

``workflow/config/claims.yaml`` lists the claims. Each names a metric template
(``ch4.under.{model}.reach_err_max``) and a criterion; :func:`evaluate` applies the criterion
to every run of every model listed for the claim and gives, per (claim, model):

* ``reproduced`` when the criterion holds on all runs,
* ``not_reproduced`` when it holds on none,
* ``partly`` when it holds on some,
* ``no_thesis_value`` when the thesis gives only a curve (the measured value is still shown).

``thesis_value`` is the thesis's number, or a short quote of a qualitative statement
("drastically decreases") that the criterion turns into a test, or null for a curve only.
* ``not_run`` when the profile does not run that model for the claim's chapter.

A metric missing for a model that the profile runs is an error naming it: a row is never
dropped. Values are reported as measured; a NaN run (not measurable) fails the criterion.
"""

from __future__ import annotations

import dataclasses
import math
import operator
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pandas as pd
import yaml

from redlearn.aggregate import read_runs, summarise, write_aggregate
from redlearn.atomic import write_together

__all__ = [
    "LEDGER_COLUMNS",
    "VERDICTS",
    "ClaimsError",
    "MissingMetricError",
    "Criterion",
    "Claim",
    "load_claims",
    "parse_claims",
    "evaluate",
    "write_ledger",
    "write_subset_ledger",
    "ledger_markdown",
    "read_ledger",
]

LEDGER_COLUMNS = [
    "claim_id",
    "model",
    "chapter",
    "section",
    "figure",
    "statement",
    "thesis_value",
    "criterion",
    "reproduced_mean",
    "reproduced_std",
    "n_runs",
    "verdict",
    "note",
]
VERDICTS = ("reproduced", "partly", "not_reproduced", "no_thesis_value", "not_run")

_COMPARE: dict[str, Callable[[float, float], bool]] = {
    "<=": operator.le,
    ">=": operator.ge,
    "<": operator.lt,
    ">": operator.gt,
}
_OPS = (*_COMPARE, "abs<=", "between")


class ClaimsError(ValueError):
    """``claims.yaml`` is malformed."""


class MissingMetricError(KeyError):
    """A claim's metric is absent for a model the profile runs."""

    def __str__(self) -> str:  # KeyError would quote the message
        return str(self.args[0])


def _number(value: Any, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ClaimsError(f"{where} must be a number, got {value!r}")
    return float(value)


@dataclass(frozen=True)
class Criterion:
    """A test on one measured value: ``op`` with ``value``, or ``between`` ``low`` and ``high``."""

    op: str
    value: float | None = None
    low: float | None = None
    high: float | None = None

    @classmethod
    def parse(cls, raw: Any, where: str) -> Criterion:
        """Build from ``{op: "<=", value: 0.01}`` or ``{op: between, low: a, high: b}``."""
        if not isinstance(raw, dict):
            raise ClaimsError(f"{where}: criterion must be a mapping")
        op = raw.get("op")
        if op not in _OPS:
            raise ClaimsError(f"{where}: criterion op must be one of {list(_OPS)}, got {op!r}")
        if op == "between":
            allowed = {"op", "low", "high"}
            low = _number(raw.get("low"), f"{where}: criterion low")
            high = _number(raw.get("high"), f"{where}: criterion high")
            if low > high:
                raise ClaimsError(f"{where}: criterion low {low} > high {high}")
            crit = cls(op, low=low, high=high)
        else:
            allowed = {"op", "value"}
            crit = cls(op, value=_number(raw.get("value"), f"{where}: criterion value"))
        extra = set(raw) - allowed
        if extra:
            raise ClaimsError(f"{where}: unknown criterion keys {sorted(extra)}")
        return crit

    def holds(self, x: float) -> bool:
        """Whether the measured value ``x`` meets the criterion (NaN never does)."""
        if math.isnan(x):
            return False
        if self.op == "between":
            assert self.low is not None and self.high is not None
            return self.low <= x <= self.high
        assert self.value is not None
        if self.op == "abs<=":
            return abs(x) <= self.value
        return _COMPARE[self.op](x, self.value)

    def formal(self, unit: str = "") -> str:
        """Compact rendering, e.g. ``<= 0.01 m`` or ``in [0.1, 0.2] m``."""
        suffix = f" {unit}" if unit and unit != "1" else ""
        if self.op == "between":
            return f"in [{self.low:g}, {self.high:g}]{suffix}"
        if self.op == "abs<=":
            return f"|x| <= {self.value:g}{suffix}"
        return f"{self.op} {self.value:g}{suffix}"


@dataclass(frozen=True)
class Claim:
    """One quantitative statement of the thesis and how it is tested."""

    id: str
    chapter: int
    section: str
    figure: str
    statement: str
    #: a number, a short qualitative statement the criterion tests ("decreases"), or None
    #: where the thesis only shows a curve
    thesis_value: float | str | None
    unit: str
    metric: str
    criterion: Criterion | None
    criterion_text: str
    models: tuple[str, ...]
    must_hold: tuple[str, ...] = ()
    note: str = ""

    def metric_id(self, model: str) -> str:
        """The metric id of this claim for ``model``."""
        return self.metric.format(model=model)

    def criterion_label(self) -> str:
        """The formal test then the words, for the ledger's ``criterion`` column
        (``<= 0.01 m: largest end-effector error ...``)."""
        if self.criterion is None:
            return self.criterion_text or "none (the thesis shows a curve only)"
        formal = self.criterion.formal(self.unit)
        return f"{formal}: {self.criterion_text}" if self.criterion_text else formal


_REQUIRED = ("id", "chapter", "section", "figure", "statement", "unit", "metric", "models")
_OPTIONAL = ("thesis_value", "criterion", "criterion_text", "must_hold", "note")


def _str_list(raw: Any, where: str) -> tuple[str, ...]:
    if not isinstance(raw, list) or not all(isinstance(m, str) for m in raw):
        raise ClaimsError(f"{where} must be a list of strings")
    return tuple(raw)


def _parse_claim(raw: Any, index: int) -> Claim:
    where = f"claim #{index}"
    if not isinstance(raw, dict):
        raise ClaimsError(f"{where} must be a mapping")
    where = f"claim '{raw.get('id', index)}'"
    missing = [k for k in _REQUIRED if k not in raw]
    if missing:
        raise ClaimsError(f"{where}: missing keys {missing}")
    extra = set(raw) - set(_REQUIRED) - set(_OPTIONAL)
    if extra:
        raise ClaimsError(f"{where}: unknown keys {sorted(extra)}")
    if not isinstance(raw["chapter"], int) or isinstance(raw["chapter"], bool):
        raise ClaimsError(f"{where}: chapter must be an integer")
    if "{model}" not in raw["metric"]:
        raise ClaimsError(f"{where}: metric template must contain '{{model}}'")
    thesis = raw.get("thesis_value")
    if isinstance(thesis, str):
        thesis_value: float | str | None = thesis.strip()
        if not thesis_value:
            raise ClaimsError(f"{where}: thesis_value must not be an empty string")
    else:
        thesis_value = None if thesis is None else _number(thesis, f"{where}: thesis_value")
    crit_raw = raw.get("criterion")
    criterion = None if crit_raw is None else Criterion.parse(crit_raw, where)
    if criterion is None and thesis_value is not None:
        raise ClaimsError(f"{where}: a claim with a thesis_value needs a criterion")
    models = _str_list(raw["models"], f"{where}: models")
    if not models:
        raise ClaimsError(f"{where}: models must not be empty")
    must_hold = _str_list(raw.get("must_hold", []), f"{where}: must_hold")
    if not set(must_hold) <= set(models):
        raise ClaimsError(f"{where}: must_hold {list(must_hold)} not all in models {list(models)}")
    if must_hold and thesis_value is None:
        raise ClaimsError(f"{where}: must_hold needs a thesis_value to test against")
    return Claim(
        id=str(raw["id"]),
        chapter=raw["chapter"],
        section=str(raw["section"]),
        figure=str(raw["figure"]),
        statement=str(raw["statement"]).strip(),
        thesis_value=thesis_value,
        unit=str(raw["unit"]),
        metric=str(raw["metric"]),
        criterion=criterion,
        criterion_text=str(raw.get("criterion_text", "")).strip(),
        models=models,
        must_hold=must_hold,
        note=str(raw.get("note", "") or "").strip(),
    )


def parse_claims(raw: Any) -> list[Claim]:
    """Claims from the parsed YAML (a list of mappings); ids must be unique."""
    if not isinstance(raw, list):
        raise ClaimsError("claims file must hold a list of claims")
    claims = [_parse_claim(item, i) for i, item in enumerate(raw)]
    seen: set[str] = set()
    for claim in claims:
        if claim.id in seen:
            raise ClaimsError(f"claim id '{claim.id}' appears twice")
        seen.add(claim.id)
    return claims


def load_claims(path: str | Path) -> list[Claim]:
    """Read and check ``claims.yaml``."""
    with open(path, encoding="utf-8") as fh:
        return parse_claims(yaml.safe_load(fh))


def _verdict(claim: Claim, values: list[float]) -> str:
    if claim.thesis_value is None or claim.criterion is None:
        return "no_thesis_value"
    holds = [claim.criterion.holds(v) for v in values]
    if all(holds):
        return "reproduced"
    if not any(holds):
        return "not_reproduced"
    return "partly"


@dataclass
class _Row:
    claim: Claim
    model: str
    values: list[float] = field(default_factory=list)
    run: bool = True

    def as_dict(self) -> dict[str, Any]:
        c = self.claim
        mean, std, n = summarise(self.values)
        return {
            "claim_id": c.id,
            "model": self.model,
            "chapter": c.chapter,
            "section": c.section,
            "figure": c.figure,
            "statement": c.statement,
            "thesis_value": math.nan if c.thesis_value is None else c.thesis_value,
            "criterion": c.criterion_label(),
            "reproduced_mean": mean,
            "reproduced_std": std,
            "n_runs": n,
            "verdict": _verdict(c, self.values) if self.run else "not_run",
            "note": c.note,
        }


def evaluate(
    claims: Iterable[Claim],
    runs: pd.DataFrame,
    chapter_models: Mapping[int, Iterable[str]] | None = None,
) -> pd.DataFrame:
    """The ledger: one row per (claim, model), columns :data:`LEDGER_COLUMNS`.

    ``runs`` is the long table of per-run values (``metric_id``, ``seed``, ``value``, ...).
    ``chapter_models`` maps a chapter to the models the profile runs there; a claim's model
    outside it gets ``not_run``, and is an error if the runs measured its metric all the same
    (the model list forgot a model the rules run). Without it every listed model must have
    its metric.
    """
    by_metric = {str(k): list(map(float, g["value"])) for k, g in runs.groupby("metric_id")}
    run_sets = None
    if chapter_models is not None:
        run_sets = {int(ch): set(models) for ch, models in chapter_models.items()}
    rows = []
    for claim in claims:
        for model in claim.models:
            ran = run_sets is None or model in run_sets.get(claim.chapter, set())
            metric_id = claim.metric_id(model)
            if not ran:
                if metric_id in by_metric:  # the runs measured it: the model list is wrong
                    raise MissingMetricError(
                        f"claim '{claim.id}': model '{model}' has runs (metric '{metric_id}') "
                        f"but is not among chapter {claim.chapter}'s models; its rows would "
                        "read not_run (add it to the chapter's CHAPTER_MODELS)"
                    )
                rows.append(_Row(claim, model, run=False))
                continue
            if metric_id not in by_metric:
                raise MissingMetricError(
                    f"claim '{claim.id}': metric '{metric_id}' of model '{model}' is in no run "
                    "(the chapter's rules must write it to the per-run metrics.json)"
                )
            rows.append(_Row(claim, model, by_metric[metric_id]))
    return pd.DataFrame([r.as_dict() for r in rows], columns=LEDGER_COLUMNS)


def _fmt(x: Any, missing: str = "—") -> str:
    if isinstance(x, float):
        return missing if math.isnan(x) else f"{x:.6g}"
    return str(x)


def ledger_markdown(ledger: pd.DataFrame, title: str = "Claims ledger") -> str:
    """The ledger as a Markdown table (numbers to 6 significant digits; the CSV keeps all)."""
    lines = [
        f"# {title}",
        "",
        "Numbers are shown to 6 significant digits; `claims.csv` holds them in full.",
        "",
        "| " + " | ".join(LEDGER_COLUMNS) + " |",
        "|" + "---|" * len(LEDGER_COLUMNS),
    ]
    for row in ledger.itertuples(index=False):
        cells = [_fmt(v).replace("|", "\\|").replace("\n", " ") for v in row]
        lines.append("| " + " | ".join(cells) + " |")
    counts = ledger["verdict"].value_counts()
    lines += ["", "Verdicts: " + ", ".join(f"{v} {counts.get(v, 0)}" for v in VERDICTS), ""]
    return "\n".join(lines)


def write_ledger(ledger: pd.DataFrame, csv_path: str | Path, md_path: str | Path) -> None:
    """Write ``claims.csv`` (full precision) and ``claims.md``."""
    write_together({csv_path: ledger.to_csv(index=False, float_format="%.17g").encode(),
                    md_path: ledger_markdown(ledger).encode()})


def write_subset_ledger(run_files: Sequence[str | Path], claims_path: str | Path,
                        out: str | Path) -> int:
    """The ledger of some runs only, in ``out`` (``metrics.json``, ``metrics_runs.csv``,
    ``claims.csv``, ``claims.md``): the claims of their metrics, each with the models they ran,
    as the ledger rules do for all. Returns the number of claims; none is a ClaimsError."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    write_aggregate([str(f) for f in run_files], out / "metrics.json", out / "metrics_runs.csv")
    table = read_runs(out / "metrics_runs.csv")
    measured = set(table.metric_id)
    claims = []
    for claim in load_claims(claims_path):
        models = tuple(m for m in claim.models if claim.metric_id(m) in measured)
        if models:
            claims.append(dataclasses.replace(claim, models=models))
    if not claims:
        raise ClaimsError(f"the metrics of {len(run_files)} runs are in no claim")
    write_ledger(evaluate(claims, table), out / "claims.csv", out / "claims.md")
    return len(claims)


def read_ledger(csv_path: str | Path) -> pd.DataFrame:
    """Read ``claims.csv`` back (empty cells as NaN, text as text)."""
    ledger = pd.read_csv(csv_path, dtype={"claim_id": str, "model": str, "verdict": str})
    missing = [c for c in LEDGER_COLUMNS if c not in ledger.columns]
    if missing:
        raise ClaimsError(f"{csv_path}: missing columns {missing}")
    return ledger
