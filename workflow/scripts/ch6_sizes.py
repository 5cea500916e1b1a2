"""Snakemake script: §6.3's model sizes and accuracies, from the chapter 6 runs' metrics."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.aggregate import aggregate, runs_table
from redlearn.experiments.ch6 import sizes as ch6_sizes
from redlearn.smk import logged, write_run_metrics

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    summary = aggregate(runs_table(list(smk.input)))
    table = ch6_sizes.size_table(summary)
    table.to_csv(smk.output.csv, index=False)
    with open(smk.output.md, "w") as fh:
        fh.write(ch6_sizes.size_markdown(table))
    metrics = ch6_sizes.size_metrics(summary, n_outputs=3)
    print(table.to_string())
    write_run_metrics(smk.output.metrics, 6, "sizes", "lwpr", 0, metrics)
