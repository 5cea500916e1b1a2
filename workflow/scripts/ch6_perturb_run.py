"""Snakemake script: Fig 6.7-6.8 (§6.2), one learner and seed under the unknown force."""

from redlearn.experiments import ch4, ch6_data, ch6_perturb
from redlearn.smk import logged, write_run_metrics

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0]):
    setup = ch4.Setup.from_params(smk.params.robot, smk.params.sim, smk.params.control)
    series, reaches, metrics = ch6_perturb.run_learner(
        setup, dict(smk.params.perturbation), dict(smk.params.bootstrap), dict(smk.params.xcsf),
        smk.params.learner, int(smk.params.seed),
        data=ch6_data.load_states(smk.input.data, seed=smk.params.seed,
                                  spec=smk.params.data_spec, robot=smk.params.robot))
    series["on"].to_parquet(smk.output.on, index=False)
    series["off"].to_parquet(smk.output.off, index=False)
    reaches.insert(0, "seed", int(smk.params.seed))
    reaches.to_csv(smk.output.reaches, index=False)
    write_run_metrics(smk.output.metrics, 6, "perturb", smk.params.learner,
                      int(smk.params.seed), metrics)
