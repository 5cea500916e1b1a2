"""Snakemake script: Fig 6.2-6.4 for one reading of ch6.readings and seed, with the stability
margin of every test run."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import pandas as pd

from redlearn.experiments.ch6 import data as ch6_data
from redlearn.experiments.ch6 import tasks as ch6_tasks
from redlearn.experiments.ch6.readings import Reading
from redlearn.experiments.common.setup import Setup
from redlearn.smk import logged, write_parquet, write_run_metrics

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    setup = Setup.from_params(smk.params.robot, smk.params.sim, smk.params.control)
    reading = Reading.from_config(smk.params.name, smk.params.reading)
    boot = {**dict(smk.params.bootstrap), "n_samples": smk.params.tasks["bootstrap_samples"]}
    refined, stability = [], []
    table, series, metrics = ch6_tasks.refine_and_test(
        setup, dict(smk.params.tasks), boot, smk.params.seed, refined=refined,
        data=ch6_data.load_states(smk.input.data, "tasks", seed=smk.params.seed,
                                  spec=smk.params.data_spec, robot=smk.params.robot),
        reading=reading, learner_params=dict(smk.params.learner_params), stability=stability,
        stability_every=int(smk.params.stability_every))
    refined[0].save(smk.output.model)  # the learnt-kinematics condition starts from it
    table.to_csv(smk.output.table, index=False)
    write_parquet(series["analytic"], smk.output.analytic, index=False)
    write_parquet(series[reading.name], smk.output.series, index=False)
    write_parquet(pd.concat(stability, ignore_index=True), smk.output.stability, index=False)
    write_run_metrics(smk.output.metrics, 6, "tasks", reading.name, int(smk.params.seed),
                      {**metrics[reading.name],
                       **{k.replace("ch6.tasks.analytic.", f"ch6.tasks.{reading.name}.analytic_"):
                          v for k, v in metrics["analytic"].items()}})
    print(table.to_string())
