"""Snakemake script: one chapter 7 experiment on a PyBullet backend (experiment, backend,
body, learner, exploration, seed)."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.experiments.ch7.backends import backend_from_config
from redlearn.experiments.ch7.scaling_settings import model_name
from redlearn.smk import logged, write_parquet, write_run_metrics

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    w = smk.wildcards
    ts, metrics = backend_from_config(w.experiment, w.backend, int(w.dof), w.learner,
                                      w.exploration, smk.params.seed, smk.params.settings)
    write_parquet(ts, smk.output.ts, index=False)
    write_run_metrics(smk.output.metrics, 7, f"{w.backend}.{w.experiment}_dof{w.dof}",
                      model_name(w.learner, w.exploration), smk.params.seed, metrics)
