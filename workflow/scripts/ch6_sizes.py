"""Snakemake script: §6.3's model sizes and accuracies, from the aggregated metrics."""

from redlearn.aggregate import read_summary
from redlearn.experiments import ch6_sizes
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0]):
    table = ch6_sizes.size_table(read_summary(smk.input[0]))
    table.to_csv(smk.output.csv, index=False)
    with open(smk.output.md, "w") as fh:
        fh.write(ch6_sizes.size_markdown(table))
    print(table.to_string())
