"""Snakemake script: one seed, each run closed on vision against the same model on the
encoders (issue 29 §3, §5.4)."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.experiments.ch5 import vision_loop
from redlearn.smk import logged, write_run_metrics

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    p = smk.params
    metrics = vision_loop.compare_metrics(
        {tuple(run): path for run, path in zip(p.runs, smk.input.runs, strict=True)})
    for model, path in zip(p.compared, smk.output.metrics, strict=True):
        write_run_metrics(path, 5, "vision.compare", model, p.seed, metrics[model])
