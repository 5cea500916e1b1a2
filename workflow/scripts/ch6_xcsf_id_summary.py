"""Snakemake script: Fig 6.5 over runs (mean ± std)."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import pandas as pd

from redlearn.experiments.ch6 import xcsf_figures as ch6_xcsf_fig
from redlearn.experiments.common.plotting import save_figure
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    summary = ch6_xcsf_fig.summarise_runs([pd.read_csv(p) for p in smk.input])
    summary.to_csv(smk.output.summary, index=False)
    save_figure(ch6_xcsf_fig.fig_learning_curve(summary, int(smk.params.max_pop)),
                smk.output.png[: -len(".png")])
    print(summary.to_string())
