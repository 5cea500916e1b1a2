"""Snakemake script: §6.3's two schedules over seeds."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import pandas as pd

from redlearn.experiments.ch6 import joint_figures as ch6_joint_fig
from redlearn.experiments.common.plotting import save_figure
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    series = {name: [pd.read_parquet(f) for f in getattr(smk.input, name)]
              for name in ch6_joint_fig.SCHEDULES}
    save_figure(ch6_joint_fig.fig_schedules(series), smk.output.png[: -len(".png")])
