"""Snakemake script: Fig 6.7-6.8 (§6.2), one learner (or reading of ch6.readings) and seed
under the unknown force, with the stability margin of both runs."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.experiments.ch6 import data as ch6_data
from redlearn.experiments.ch6 import perturb as ch6_perturb
from redlearn.experiments.ch6.readings import Reading
from redlearn.experiments.common.setup import Setup
from redlearn.smk import logged, write_parquet, write_run_metrics

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    setup = Setup.from_params(smk.params.robot, smk.params.sim, smk.params.control)
    section = getattr(smk.params, "reading", None)
    reading = None if section is None else Reading.from_config(smk.params.name, section)
    name = smk.params.learner if reading is None else reading.name
    stability = {}
    series, reaches, metrics = ch6_perturb.run_learner(
        setup, dict(smk.params.perturbation), dict(smk.params.bootstrap),
        dict(getattr(smk.params, "xcsf", {})), name, int(smk.params.seed),
        data=ch6_data.load_states(smk.input.data, seed=smk.params.seed,
                                  spec=smk.params.data_spec, robot=smk.params.robot),
        reading=reading, learner_params=getattr(smk.params, "learner_params", None),
        stability=stability, stability_every=int(smk.params.stability_every))
    write_parquet(series["on"], smk.output.on, index=False)
    write_parquet(series["off"], smk.output.off, index=False)
    write_parquet(stability["on"], smk.output.stability_on, index=False)
    write_parquet(stability["off"], smk.output.stability_off, index=False)
    reaches.insert(0, "seed", int(smk.params.seed))
    reaches.to_csv(smk.output.reaches, index=False)
    write_run_metrics(smk.output.metrics, 6, "perturb", name, int(smk.params.seed), metrics)
