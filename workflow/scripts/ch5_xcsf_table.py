"""Snakemake script: LWPR against XCSF on iCub (simulator), one table."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.aggregate import runs_table
from redlearn.experiments.ch5 import xcsf_table as ch5_xcsf_table
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    table = ch5_xcsf_table.comparison_table(runs_table(list(smk.input)))
    table.to_csv(smk.output.csv)
    with open(smk.output.md, "w") as fh:
        fh.write(table.to_markdown() + "\n")
    print(table.to_string())
