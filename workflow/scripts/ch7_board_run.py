"""Snakemake script: one chapter 7 board run (numpad or circle, learner, exploration, seed)."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.experiments.ch7.board import board_from_config
from redlearn.experiments.ch7.scaling_settings import model_name
from redlearn.smk import logged, write_parquet, write_run_metrics

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    w = smk.wildcards
    ts, metrics = board_from_config(w.experiment, smk.params.dof, w.learner, w.exploration,
                                    smk.params.seed, smk.params.settings)
    write_parquet(ts, smk.output.ts, index=False)
    write_run_metrics(smk.output.metrics, 7, w.experiment, model_name(w.learner, w.exploration),
                      smk.params.seed, metrics)
