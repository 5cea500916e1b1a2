"""Snakemake script: Fig 6.5-6.6 with every learner beside XCSF."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import pandas as pd

from redlearn.experiments.ch6 import readings_figures as rf
from redlearn.experiments.common.plotting import save_figure
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    curves = {"xcsf": [pd.read_csv(f) for f in smk.input.xcsf]}
    p2p = {"xcsf": [pd.read_parquet(f) for f in smk.input.p2p_xcsf]}
    for name in smk.params.names:
        curves[name] = [pd.read_csv(f) for f in smk.params.curves[name]]
        p2p[name] = [pd.read_parquet(f) for f in smk.params.p2p_files[name]]
    labels = {"xcsf": "XCSF (§6.1.2)", **dict(smk.params.labels)}
    p = dict(smk.params.p2p)
    save_figure(rf.fig_online(curves, p2p, labels, p["windows"], p["start"], p["goal"]),
                smk.output.png[: -len(".png")])
