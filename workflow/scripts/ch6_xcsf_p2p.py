"""Snakemake script: one run of Fig 6.6 (§6.1.2), point to point with XCSF's torques."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import json
import math

from redlearn.control.stability import StabilityMonitor
from redlearn.experiments.ch6 import xcsf as ch6_xcsf
from redlearn.experiments.ch6 import xcsf_figures as ch6_xcsf_fig
from redlearn.experiments.common.plotting import save_figure
from redlearn.experiments.common.setup import Setup
from redlearn.learners.xcsf import XCSF
from redlearn.robots.analytic import AnalyticArm
from redlearn.smk import logged, write_parquet

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    p = dict(smk.params.p2p)
    setup = Setup.from_params(smk.params.robot, smk.params.sim, smk.params.control)
    analytic = AnalyticArm(setup.arm())
    monitor = StabilityMonitor(analytic, setup.dt, p.get("velocity_gain"), "explicit",
                               int(smk.params.stability_every))
    ts, metrics = ch6_xcsf.run_point_to_point(setup, p, XCSF.load(smk.input.model),
                                              float(smk.params.qd_max), monitor=monitor)
    write_parquet(ts, smk.output.series, index=False)
    write_parquet(monitor.frame(), smk.output.stability, index=False)
    save_figure(ch6_xcsf_fig.fig_point_to_point(ts, p["windows"], p["goal"], p["start"],
                                                float(p["precision"])),
                smk.output.png[: -len(".png")])
    for m in metrics.values():  # not measurable (no reach completed): null, kept as NaN
        if isinstance(m["value"], float) and math.isnan(m["value"]):
            m["value"] = None
    with open(smk.output.metrics, "w") as fh:
        json.dump({"chapter": 6, "case": "xcsf_p2p", "model": "xcsf", "seed": smk.params.seed,
                   "metrics": metrics}, fh, indent=2)
    for key, m in metrics.items():
        print(key, m["value"])
