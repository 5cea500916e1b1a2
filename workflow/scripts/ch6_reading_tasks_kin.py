"""Snakemake script: Fig 6.3-6.4's learnt-kinematics condition for a reading's inverse dynamics
(a learner other than LWPR), one chapter 4 reading and seed."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import json

from redlearn.control.stability import StabilityMonitor
from redlearn.experiments.ch6 import tasks as ch6_tasks
from redlearn.experiments.ch6.readings import Reading
from redlearn.experiments.common.setup import Setup
from redlearn.learners.lwpr import LWPR
from redlearn.robots.analytic import AnalyticArm
from redlearn.smk import logged, write_parquet, write_run_metrics

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    setup = Setup.from_params(smk.params.robot, smk.params.sim, smk.params.control)
    reading = Reading.from_config(smk.params.name, smk.params.reading)
    with open(smk.input.metrics_id) as fh:
        learnt_id = json.load(fh)["metrics"]
    condition = f"{reading.name}_kin_{smk.params.kin}"
    tasks = dict(smk.params.tasks)
    gain = reading.loop_kwargs(tasks.get("velocity_gain"))["velocity_gain"]
    monitor = StabilityMonitor(AnalyticArm(setup.arm()), setup.dt, gain, reading.law,
                               int(smk.params.stability_every))
    ts, metrics = ch6_tasks.run_learnt_kinematics(
        setup, tasks, reading.load_learner(smk.input.id_model),
        {"ee": LWPR.load(smk.input.ee), "wrist": LWPR.load(smk.input.wrist)}, condition,
        learnt_id, reading=reading, monitor=monitor)
    write_parquet(ts, smk.output.series, index=False)
    write_parquet(monitor.frame(), smk.output.stability, index=False)
    write_run_metrics(smk.output.metrics, 6, "tasks", condition, int(smk.params.seed), metrics)
