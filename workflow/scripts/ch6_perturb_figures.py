"""Snakemake script: Fig 6.7 and Fig 6.8 of one learner over its seeds."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import pandas as pd

from redlearn.experiments.ch6 import perturb_figures as ch6_perturb_fig
from redlearn.experiments.common.plotting import save_figure
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    p = dict(smk.params.perturbation)
    learner = smk.params.learner
    on = [pd.read_parquet(f) for f in smk.input.on]
    off = [pd.read_parquet(f) for f in smk.input.off]
    reaches = [pd.read_csv(f) for f in smk.input.reaches]
    table = pd.concat(reaches, ignore_index=True)
    table.to_csv(smk.output.reaches, index=False)
    save_figure(ch6_perturb_fig.fig_perturbation_runs(on, off, reaches, p, learner),
                smk.output.fig67[: -len(".png")])
    save_figure(ch6_perturb_fig.fig_after_effects_runs(on, reaches, p, learner),
                smk.output.fig68[: -len(".png")])
    print(table.groupby(["run", "phase"]).v_dev.describe().to_string())
