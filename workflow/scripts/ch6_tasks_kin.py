"""Snakemake script: Fig 6.3-6.4's learnt-kinematics condition, one reading and seed."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import json

from redlearn.experiments.ch6 import tasks as ch6_tasks
from redlearn.experiments.common.setup import Setup
from redlearn.learners.lwpr import LWPR
from redlearn.smk import logged, write_parquet, write_run_metrics

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    setup = Setup.from_params(smk.params.robot, smk.params.sim, smk.params.control)
    with open(smk.input.metrics_lwpr) as fh:
        learnt_id = json.load(fh)["metrics"]
    condition = f"kin_{smk.params.reading}"
    ts, metrics = ch6_tasks.run_learnt_kinematics(
        setup, dict(smk.params.tasks), LWPR.load(smk.input.id_model),
        {"ee": LWPR.load(smk.input.ee), "wrist": LWPR.load(smk.input.wrist)}, condition,
        learnt_id)
    write_parquet(ts, smk.output.series, index=False)
    write_run_metrics(smk.output.metrics, 6, "tasks", condition, int(smk.params.seed), metrics)
