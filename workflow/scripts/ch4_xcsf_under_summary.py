"""Snakemake script: Fig 4.10 over every seed, what separates the straight runs."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import pandas as pd

from redlearn.experiments.ch4 import xcsf_figures as ch4_xcsf_fig
from redlearn.experiments.common.plotting import save_figure
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    runs = {
        s: (pd.read_parquet(ts), pd.read_csv(r))
        for s, ts, r in zip(smk.params.seeds, smk.input.timeseries, smk.input.reaches,
                            strict=True)
    }
    precision = float(smk.params.precision)
    table = ch4_xcsf_fig.under_seed_table(runs, precision, smk.params.windows[-1])
    table.to_csv(smk.output.table, index=False)
    save_figure(ch4_xcsf_fig.fig_under_seeds(runs, table, smk.params.points, precision),
                smk.output.fig_seeds[: -len(".png")])
    save_figure(ch4_xcsf_fig.fig_under_deviation(runs, table, precision),
                smk.output.fig_deviation[: -len(".png")])
    print(table.to_string())
    if table.straight.notna().any():
        print(table.groupby("straight").mean(numeric_only=True).T.to_string())
        # what goes with the deviation of the last reach, over seeds (rank correlation)
        print(table.corr(method="spearman", numeric_only=True)["deviation_final"].to_string())
