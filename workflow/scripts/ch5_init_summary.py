"""Snakemake script: §5.2 over the seeds, the sweep and bootstrap figure and tables."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import pandas as pd

from redlearn.experiments.ch5 import init_figures as ch5_init_fig
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    sweeps = pd.concat([pd.read_csv(f) for f in smk.input.sweeps], ignore_index=True)
    curves = pd.concat([pd.read_csv(f) for f in smk.input.curves], ignore_index=True)
    keys = ["point", "reading", "init_D"]
    summary = sweeps.groupby(keys)[["n_rfs", "pos_nmse", "vel_nmse"]].agg(["mean", "std"])
    summary.columns = [f"{a}_{b}" for a, b in summary.columns]
    summary.reset_index().to_csv(smk.output.sweep, index=False)
    print(summary.to_string())
    boot = curves.groupby(["model", "point", "samples"])[["n_rfs", "pos_nmse", "vel_nmse"]].agg(
        ["mean", "std"])
    boot.columns = [f"{a}_{b}" for a, b in boot.columns]
    boot.reset_index().to_csv(smk.output.bootstrap, index=False)
    print(boot.to_string())
    fig = ch5_init_fig.figure(sweeps, curves, float(smk.params.thesis_init_D))
    fig.savefig(smk.output.png, dpi=150)
    fig.savefig(smk.output.pdf)
