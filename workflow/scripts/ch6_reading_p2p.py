"""Snakemake script: Fig 6.6 for a reading's learner (not XCSF), one seed: the point-to-point
task with the torques of its online-learnt model, learning on."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.control.stability import StabilityMonitor
from redlearn.experiments.ch6 import xcsf as ch6_xcsf
from redlearn.experiments.ch6 import xcsf_figures as ch6_xcsf_fig
from redlearn.experiments.ch6.readings import Reading
from redlearn.experiments.common.plotting import save_figure
from redlearn.experiments.common.setup import Setup
from redlearn.robots.analytic import AnalyticArm
from redlearn.smk import logged, write_parquet, write_run_metrics

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    p = dict(smk.params.p2p)
    setup = Setup.from_params(smk.params.robot, smk.params.sim, smk.params.control)
    reading = Reading.from_config(smk.params.name, smk.params.reading)
    gain = reading.loop_kwargs(p.get("velocity_gain"))["velocity_gain"]
    monitor = StabilityMonitor(AnalyticArm(setup.arm()), setup.dt, gain, reading.law,
                               int(smk.params.stability_every))
    learner = reading.load_learner(smk.input.model)
    ts, metrics = ch6_xcsf.run_point_to_point(setup, p, learner, 0.0,
                                              dynamics=reading.dynamics(learner),
                                              name=reading.name, reading=reading,
                                              monitor=monitor)
    write_parquet(ts, smk.output.series, index=False)
    write_parquet(monitor.frame(), smk.output.stability, index=False)
    fig = ch6_xcsf_fig.fig_point_to_point(ts, p["windows"], p["goal"], p["start"],
                                          float(p["precision"]))
    fig.suptitle(f"Fig 6.6 with the {reading.name} inverse dynamics (learning on)", fontsize=10)
    save_figure(fig, smk.output.png[: -len(".png")])
    write_run_metrics(smk.output.metrics, 6, "xcsf_p2p", reading.name, int(smk.params.seed),
                      metrics)
