"""Snakemake script: Fig 6.5 for a reading's learner (not XCSF), one seed: it learns the inverse
dynamics from scratch while the arm reaches random goals with the analytic models."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.experiments.ch6 import online as ch6_online
from redlearn.experiments.ch6.readings import Reading
from redlearn.experiments.common.setup import Setup
from redlearn.smk import logged, write_run_metrics

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    p = dict(smk.params.xcsf_id)
    setup = Setup.from_params(smk.params.robot, smk.params.sim, smk.params.control)
    reading = Reading.from_config(smk.params.name, smk.params.reading)
    curve, model = ch6_online.run_learning_curve(setup, p, reading,
                                                 dict(smk.params.learner_params),
                                                 int(smk.params.seed))
    curve.to_csv(smk.output.curve, index=False)
    model.learner.save(smk.output.model)
    write_run_metrics(smk.output.metrics, 6, "online", reading.name, int(smk.params.seed),
                      ch6_online.run_metrics(curve, int(p["stability_window"]), reading.name))
    print(curve.to_string())
