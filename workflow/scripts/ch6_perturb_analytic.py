"""Snakemake script: the analytic ID on the §6.2 task, without and with the force."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.experiments.ch6 import perturb as ch6_perturb
from redlearn.experiments.common.setup import Setup
from redlearn.smk import logged, write_run_metrics

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    setup = Setup.from_params(smk.params.robot, smk.params.sim, smk.params.control)
    _, reaches, metrics = ch6_perturb.run_analytic(setup, dict(smk.params.perturbation))
    reaches.to_csv(smk.output.reaches, index=False)
    write_run_metrics(smk.output.metrics, 6, "perturb", "analytic", 0, metrics)
