"""Snakemake script: Fig 6.2 and 6.4 with every reading and learner."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import json

import pandas as pd

from redlearn.experiments.ch6 import readings_figures as rf
from redlearn.experiments.common.plotting import save_figure
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    names = list(smk.params.names)
    tables = {m: pd.concat([pd.read_csv(f) for f in smk.params.tables[m]], ignore_index=True)
              for m in names}
    series = {m: [pd.read_parquet(f) for f in smk.params.series[m]] for m in names}
    analytic = [pd.read_parquet(f) for f in smk.input.analytic]
    settle, bound = float(smk.params.settle_time), float(smk.params.error_bound)
    err = max(float(a.err1[a.t >= settle].max()) for a in analytic)
    labels = dict(smk.params.labels)
    save_figure(rf.fig_readings_refinement(tables, err, labels, bound),
                smk.output.fig62[: -len(".png")])
    save_figure(rf.fig_readings_errors(series, labels, bound), smk.output.fig64[: -len(".png")])
    print(json.dumps({m: float(t.groupby("refine_movements").ee_err_max.median().iloc[-1])
                      for m, t in tables.items()}, indent=1))
