"""Snakemake script: per-run metrics files -> metrics.json and metrics_runs.csv."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.aggregate import write_aggregate
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    summary = write_aggregate(smk.input.runs, smk.output.summary, smk.output.runs)
    print(f"{len(smk.input.runs)} run files, {len(summary)} metrics")
    for metric_id, entry in summary.items():
        print(f"{metric_id} = {entry['mean']:.6g} ± {entry['std']:.3g} {entry['unit']} "
              f"(n={entry['n']})")
