"""Snakemake script: the LWPR forward-kinematics models of one point (§3.1.1) after each
bootstrap length of the profile, from one random stream, each saved."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.experiments.ch4 import data as ch4_data
from redlearn.experiments.ch4 import lwpr as ch4_lwpr
from redlearn.robots import analytic_arm
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    analytic = analytic_arm(smk.params.robot)
    paths = dict(zip(smk.params.budgets, smk.output, strict=True))
    for n, model in ch4_lwpr.bootstrap_models(
        analytic, smk.wildcards.frame, dict(smk.params.lwpr), smk.params.budgets,
        smk.params.seed, ch4_data.load_random_data(smk.input.data),
    ):
        model.save(paths[n])
        print(f"{smk.wildcards.frame}: {n} samples, receptive fields {model.n_rfs}")
