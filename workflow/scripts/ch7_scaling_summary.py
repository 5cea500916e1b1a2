"""Snakemake script: chapter 7's scaling.csv, the samples to the criterion, the figure, and the
ledger's per-run metrics."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from pathlib import Path

from redlearn.experiments.ch7.ledger import write_ledger_metrics
from redlearn.experiments.ch7.scaling_figure import summarise
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    rows = summarise(list(smk.input), smk.params.criterion, smk.output.csv,
                     smk.output.criterion, Path(smk.output.png).with_suffix(""))
    print(f"{len(rows)} rows from {len(smk.input)} runs")
    write_ledger_metrics(smk.params.ledger, list(smk.output.metrics))
