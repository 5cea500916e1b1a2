"""Snakemake script: Fig 6.2 over seeds (the learnt ID's error against refining movements)."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import json

import numpy as np
import pandas as pd

from redlearn.experiments.ch6 import tasks_figures as ch6_tasks_fig
from redlearn.experiments.common.plotting import save_figure
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    table = pd.concat([pd.read_csv(p) for p in smk.input.tables], ignore_index=True)
    table.to_csv(smk.output.table, index=False)
    analytic = [json.load(open(p))["metrics"]["ch6.tasks.analytic.ee_err_max"]["value"]
                for p in smk.input.metrics_analytic]
    save_figure(ch6_tasks_fig.fig_refinement(table, float(np.mean(analytic))),
                smk.output.png[: -len(".png")])
    print(table.to_string())
