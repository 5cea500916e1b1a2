"""Snakemake script: Fig 4.9 for one run, the compacted XCSF model with several gains."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import json

from redlearn.experiments.ch4 import xcsf as ch4_xcsf
from redlearn.experiments.common.setup import Setup
from redlearn.learners.xcsf import XCSF
from redlearn.smk import logged, write_parquet

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    setup = Setup.from_params(smk.params.robot, smk.params.sim, smk.params.control)
    learner = XCSF.load(smk.input.model)
    series, goals, metrics = ch4_xcsf.run_kp_versatility(
        setup, learner, dict(smk.params.kp), smk.params.seed
    )
    write_parquet(series, smk.output.series, index=False)
    goals.to_csv(smk.output.goals, index=False)
    with open(smk.output.metrics, "w") as fh:
        json.dump({"chapter": 4, "case": "xcsf_kp", "model": "xcsf",
                   "seed": smk.params.seed, "metrics": metrics}, fh, indent=2)
    print(goals.to_string())
