"""Snakemake script: seed k's random bootstrap and test set of chapter 4 (§3.1.1, §4.2)."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.experiments.ch4 import data as ch4_data
from redlearn.robots import analytic_arm
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    n_train, n_test = smk.params.sizes
    data = ch4_data.make_random_data(analytic_arm(smk.params.robot), smk.params.seed, n_train,
                                     n_test)
    ch4_data.save_random_data(data, smk.output[0])
    print(f"seed {smk.params.seed}: {n_train} training and {n_test} test samples, frames "
          f"{', '.join(data.x)}")
