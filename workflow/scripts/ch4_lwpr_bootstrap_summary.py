"""Snakemake script: Fig 4.2 over all trials (mean ± std), one reading of Table 4.1."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import pandas as pd

from redlearn.experiments.ch4 import lwpr_figures as ch4_lwpr_fig
from redlearn.experiments.common.plotting import save_figure
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    summary = ch4_lwpr_fig.summarise_trials([pd.read_csv(p) for p in smk.input])
    summary.to_csv(smk.output.summary, index=False)
    save_figure(ch4_lwpr_fig.fig_bootstrap(summary, smk.params.label),
                smk.output.png[: -len(".png")])
    print(summary.to_string())
