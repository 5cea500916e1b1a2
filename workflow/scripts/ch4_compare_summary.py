"""Snakemake script: the LWPR / XCSF comparison over seeds: table, figure, verdicts."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import pandas as pd

from redlearn.experiments.ch4 import compare_figures as ch4_compare_fig
from redlearn.experiments.common.plotting import save_figure
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    curves = pd.concat([pd.read_csv(p) for p in smk.input], ignore_index=True)
    table = ch4_compare_fig.summary_table(curves)
    table.to_csv(smk.output.table, index=False)
    with open(smk.output.md, "w") as fh:
        fh.write("# LWPR and XCSF on identical data\n\n")
        fh.write(table.to_markdown(index=False, floatfmt=".4g") + "\n\n## Who wins where\n\n")
        fh.writelines(f"- {line}\n" for line in ch4_compare_fig.verdict_lines(table))
    save_figure(ch4_compare_fig.fig_comparison(curves), smk.output.png[: -len(".png")])
    print(table.to_string())
