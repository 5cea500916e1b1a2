"""Snakemake script: Fig 4.8 over all runs, Fig 4.9 of the first run."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import pandas as pd

from redlearn.experiments.ch4 import xcsf_figures as ch4_xcsf_fig
from redlearn.experiments.common.plotting import save_figure
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    curves = [pd.read_csv(p) for p in smk.input.curves]
    allc = pd.concat([c.assign(seed=i) for i, c in enumerate(curves)], ignore_index=True)
    g = allc.groupby("iteration")
    summary = g.mean(numeric_only=True).drop(columns="seed").add_suffix("_mean").join(
        g.std(ddof=1, numeric_only=True).drop(columns="seed").add_suffix("_std"))
    summary.reset_index().to_csv(smk.output.summary, index=False)
    save_figure(ch4_xcsf_fig.fig_learning_curve(curves, smk.params.compaction_start),
                smk.output.fig4_8[: -len(".png")])
    save_figure(ch4_xcsf_fig.fig_kp(pd.read_parquet(smk.input.kp), smk.params.precision),
                smk.output.fig4_9[: -len(".png")])
    print(summary.to_string())
