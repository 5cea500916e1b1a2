"""Snakemake script: Fig 4.2 with every reading of Table 4.1's normalisation."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import pandas as pd

from redlearn.experiments.ch4 import lwpr_figures as ch4_lwpr_fig
from redlearn.experiments.common.plotting import save_figure
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    summaries = {
        f"{smk.params.labels[m]} ({m})": pd.read_csv(path)
        for m, path in zip(smk.params.models, smk.input, strict=True)
    }
    save_figure(ch4_lwpr_fig.fig_bootstrap_readings(summaries), smk.output.png[: -len(".png")])
    for label, summary in summaries.items():
        last = summary.iloc[-1]
        print(f"{label}: {int(last.n_samples)} samples, NMSE {last.nmse_vel_mean:.4g}, "
              f"receptive fields per output {last.rfs_mean_mean:.0f}")
