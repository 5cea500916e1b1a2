"""Snakemake script: Fig 6.1 for one reading of ch6.readings and trial (its learner along the
random bootstrap of Table 6.1's LWPR)."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.experiments.ch6 import data as ch6_data
from redlearn.experiments.ch6 import inverse_dynamics as ch6_id
from redlearn.experiments.ch6.readings import Reading
from redlearn.robots import analytic_arm
from redlearn.smk import logged, write_run_metrics

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    b = smk.params.bootstrap
    reading = Reading.from_config(smk.params.name, smk.params.reading)
    analytic = analytic_arm(smk.params.robot)
    learner = reading.make_learner(analytic.arm, dict(smk.params.learner_params), smk.params.seed)
    spec = smk.params.data_spec
    curve = ch6_id.bootstrap_curve(
        analytic, {}, b["n_samples"], b["eval_every"], b["n_test"], b["qd_max"], b["qdd_max"],
        smk.params.seed, learner=learner, data_samples=spec["n_samples"],
        data=ch6_data.load_states(smk.input.data, "id", seed=smk.params.seed, spec=spec,
                                  robot=smk.params.robot),
    )
    curve.to_csv(smk.output.curve, index=False)
    write_run_metrics(smk.output.metrics, 6, "id_bootstrap", reading.name, smk.params.seed,
                      ch6_id.trial_metrics(curve, b["stability_window"], reading.name))
    print(curve.iloc[:: max(1, len(curve) // 20)].to_string())
