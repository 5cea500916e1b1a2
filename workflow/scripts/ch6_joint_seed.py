"""Snakemake script: §6.3, kinematics and dynamics learnt at once or one after the other (the
LWPR ID of Table 6.1, or the inverse dynamics of a reading of ch6.readings)."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.experiments.ch6 import data as ch6_data
from redlearn.experiments.ch6 import joint as ch6_joint
from redlearn.experiments.ch6.readings import PRINTED, Reading
from redlearn.experiments.common.setup import Setup
from redlearn.smk import logged, write_parquet, write_run_metrics

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    setup = Setup.from_params(smk.params.robot, smk.params.sim, smk.params.control)
    section = getattr(smk.params, "reading", None)
    reading = PRINTED if section is None else Reading.from_config(smk.params.name, section)
    id_params = (dict(smk.params.id_params) if section is None
                 else dict(smk.params.learner_params))
    series, metrics = ch6_joint.run_seed(
        setup, dict(smk.params.tasks), dict(smk.params.joint), dict(smk.params.kin_params),
        id_params, dict(smk.params.bootstrap), int(smk.params.seed),
        data=ch6_data.load_states(smk.input.data, "joint", seed=smk.params.seed,
                                  spec=smk.params.data_spec, robot=smk.params.robot),
        reading=reading)
    write_parquet(series["simultaneous"], smk.output.simultaneous, index=False)
    write_parquet(series["sequential"], smk.output.sequential, index=False)
    write_run_metrics(smk.output.metrics, 6, "joint", reading.name, int(smk.params.seed),
                      metrics)
