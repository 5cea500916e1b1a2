"""Snakemake script: Fig 6.2-6.4 for one seed (§6.1.1, Algorithm 5)."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import json
import math

import pandas as pd

from redlearn.experiments.ch6 import data as ch6_data
from redlearn.experiments.ch6 import tasks as ch6_tasks
from redlearn.experiments.ch6 import tasks_figures as ch6_tasks_fig
from redlearn.experiments.common.plotting import save_figure
from redlearn.experiments.common.setup import Setup
from redlearn.smk import logged, write_parquet

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    setup = Setup.from_params(smk.params.robot, smk.params.sim, smk.params.control)
    boot = {**dict(smk.params.bootstrap), "n_samples": smk.params.tasks["bootstrap_samples"]}
    refined, stability = [], []
    table, series, metrics = ch6_tasks.refine_and_test(
        setup, dict(smk.params.tasks), boot, smk.params.seed, refined=refined,
        data=ch6_data.load_states(smk.input.data, "tasks", seed=smk.params.seed,
                                  spec=smk.params.data_spec, robot=smk.params.robot),
        stability=stability, stability_every=int(smk.params.stability_every))
    write_parquet(pd.concat(stability, ignore_index=True), smk.output.stability, index=False)
    refined[0].save(smk.output.model)  # the learnt-kinematics condition starts from it
    table.to_csv(smk.output.table, index=False)
    write_parquet(series["analytic"], smk.output.analytic, index=False)
    write_parquet(series["lwpr"], smk.output.lwpr, index=False)
    save_figure(ch6_tasks_fig.fig_errors(series), smk.output.png[: -len(".png")])
    for model, out in (("analytic", smk.output.metrics_analytic),
                       ("lwpr", smk.output.metrics_lwpr)):
        for m in metrics[model].values():  # not measurable (never as accurate): null, NaN
            if isinstance(m["value"], float) and math.isnan(m["value"]):
                m["value"] = None
        with open(out, "w") as fh:
            json.dump({"chapter": 6, "case": "tasks", "model": model, "seed": smk.params.seed,
                       "metrics": metrics[model]}, fh, indent=2)
        for key, m in metrics[model].items():
            print(key, m["value"])
    print(table.to_string())
