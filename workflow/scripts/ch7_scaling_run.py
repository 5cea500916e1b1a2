"""Snakemake script: one chapter 7 scaling run (body, learner, exploration, seed)."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.experiments.ch7.scaling import run_from_config
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    w = smk.wildcards
    rows = run_from_config(int(w.dof), w.learner, w.exploration, smk.params.seed,
                           smk.params.run)
    rows.to_csv(smk.output[0], index=False)
    print(rows.to_string(index=False))
