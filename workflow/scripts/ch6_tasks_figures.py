"""Snakemake script: Fig 6.3 (first seed) and Fig 6.4 over seeds, every condition."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import pandas as pd

from redlearn.experiments.ch6 import tasks_figures as ch6_tasks_fig
from redlearn.experiments.common.plotting import save_figure
from redlearn.experiments.common.setup import Setup
from redlearn.robots.analytic import AnalyticArm
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    p = dict(smk.params.tasks)
    setup = Setup.from_params(smk.params.robot, smk.params.sim, smk.params.control)
    runs = {"analytic": [pd.read_parquet(f) for f in smk.input.analytic],
            "lwpr": [pd.read_parquet(f) for f in smk.input.lwpr]}
    kin = list(smk.input.kin)
    n = len(smk.params.kin_seeds)
    for i, reading in enumerate(smk.params.readings):
        runs[f"kin_{reading}"] = [pd.read_parquet(f) for f in kin[i * n:(i + 1) * n]]
    first = {name: r[0] for name, r in runs.items() if r}
    save_figure(ch6_tasks_fig.fig_stroboscope(first, AnalyticArm(setup.arm()),
                                              float(p["strobe_every"]), float(p["strobe_duration"]),
                                              p["ee_goal"]),
                smk.output.fig63[: -len(".png")])
    save_figure(ch6_tasks_fig.fig_errors_over_seeds(runs), smk.output.fig64[: -len(".png")])
    for name, r in runs.items():
        print(name, len(r), "runs")
