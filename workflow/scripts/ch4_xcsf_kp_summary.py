"""Snakemake script: why goals of Fig 4.9 are missed, over every run (table and figure)."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import pandas as pd

from redlearn.experiments.ch4 import xcsf_figures as ch4_xcsf_fig
from redlearn.experiments.common.plotting import save_figure
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    att = pd.concat([pd.read_csv(p).assign(seed=s)
                     for s, p in zip(smk.params.seeds, smk.input.goals, strict=True)],
                    ignore_index=True)
    table = ch4_xcsf_fig.miss_table(att)
    table.to_csv(smk.output.table, index=False)
    save_figure(ch4_xcsf_fig.fig_kp_misses(att, smk.params.precision),
                smk.output.fig[: -len(".png")])
    print(table.to_string())
    print(att[att.finished & ~att.reached].to_string())
