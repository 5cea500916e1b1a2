"""Chapter 7's ledger metrics (issue 28 §5): one per-run metrics file per (learner,
exploration, seed) at the body the ledger reads (``ch7.ledger_dof``: 17 joints in the full
profile), from the run's rows at its largest budget.

Each file has the run's final reach and model (``median_error_m``, ``p90_error_m``,
``reached_fraction``, ``jacobian_error``, ``arms_contact_fraction`` (NaN with one arm),
``model_size``, ``samples``, ``dof``) and, where the run has a baseline
(:func:`redlearn.experiments.ch7.scaling_settings.ledger_baseline`), the comparison with it at
the same budget and seed: ``reached_fraction_minus_baseline`` and
``jacobian_error_over_baseline``. The learning time is left out: it is the machine's, not the
method's, and the ledger is bit-identical from run to run (it is in ``scaling.csv``).
"""

from __future__ import annotations

import pandas as pd

FINAL = {"median_error_m": "m", "p90_error_m": "m", "reached_fraction": "1",
         "jacobian_error": "1", "arms_contact_fraction": "1", "model_size": "1",
         "samples": "1", "dof": "1"}


def _final(rows: pd.DataFrame) -> pd.Series:
    return rows.loc[rows.samples.idxmax()]


def run_metrics(model: str, rows: pd.DataFrame,
                baseline: pd.DataFrame | None = None) -> dict[str, dict]:
    """The metrics (``{id: {value, unit}}``, ids ``ch7.scaling.<model>.<name>``) of one run's
    rows, compared with its ``baseline``'s rows if given (same body, seed and budgets)."""
    last = _final(rows)
    out = {f"ch7.scaling.{model}.{k}": {"value": float(last[k]), "unit": u}
           for k, u in FINAL.items()}
    if baseline is not None:
        base = _final(baseline)
        if (base.samples, base.dof, base.seed) != (last.samples, last.dof, last.seed):
            raise ValueError(f"{model}: the baseline run is not at the same budget, body and "
                             f"seed ({base.samples}, {base.dof}, {base.seed} against "
                             f"{last.samples}, {last.dof}, {last.seed})")
        out[f"ch7.scaling.{model}.reached_fraction_minus_baseline"] = {
            "value": float(last.reached_fraction - base.reached_fraction), "unit": "1"}
        out[f"ch7.scaling.{model}.jacobian_error_over_baseline"] = {
            "value": float(last.jacobian_error / base.jacobian_error), "unit": "1"}
    return out


def write_ledger_metrics(ledger: list, paths: list[str]) -> None:
    """Write each ``[model, seed, run_csv, baseline_csv or None]`` of ``ledger`` as the per-run
    metrics file at the same place of ``paths``."""
    from pathlib import Path

    from redlearn.smk import write_run_metrics

    if len(ledger) != len(paths):
        raise ValueError(f"{len(ledger)} ledger runs for {len(paths)} metrics files")
    for (model, seed, run_csv, base_csv), path in zip(ledger, paths, strict=True):
        base = None if base_csv is None else pd.read_csv(base_csv)
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        write_run_metrics(path, 7, "scaling", model, int(seed),
                          run_metrics(model, pd.read_csv(run_csv), base))
