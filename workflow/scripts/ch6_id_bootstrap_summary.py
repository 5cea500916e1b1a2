"""Snakemake script: Fig 6.1 over all trials (mean ± std)."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import pandas as pd

from redlearn.experiments.ch6 import id_figures as ch6_id_fig
from redlearn.experiments.common.plotting import save_figure
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    summary = ch6_id_fig.summarise_trials([pd.read_csv(p) for p in smk.input])
    summary.to_csv(smk.output.summary, index=False)
    save_figure(ch6_id_fig.fig_id_bootstrap(summary), smk.output.png[: -len(".png")])
    print(summary.iloc[:: max(1, len(summary) // 20)].to_string())
