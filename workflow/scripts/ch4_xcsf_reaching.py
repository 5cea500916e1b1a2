"""Snakemake script: one run of Fig 4.8 (§4.4), XCSF learning while reaching random goals."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import json

from redlearn.experiments.ch4 import xcsf as ch4_xcsf
from redlearn.experiments.ch4 import xcsf_data as ch4_xcsf_data
from redlearn.experiments.common.setup import Setup
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    setup = Setup.from_params(smk.params.robot, smk.params.sim, smk.params.control)
    curve, goals, metrics, learner = ch4_xcsf.run_random_reaching(
        setup, dict(smk.params.reaching), dict(smk.params.xcsf), smk.params.seed,
        progress=True,  # a tqdm bar in the log: tail -f it to follow a long run
        data=ch4_xcsf_data.load_xcsf_data(smk.input.data, "eval", seed=smk.params.seed,
                                          spec=smk.params.data_spec, robot=smk.params.robot),
    )
    curve.to_csv(smk.output.curve, index=False)
    goals.to_csv(smk.output.goals, index=False)
    learner.save(smk.output.model)
    with open(smk.output.metrics, "w") as fh:
        json.dump({"chapter": 4, "case": "xcsf_reaching", "model": "xcsf",
                   "seed": smk.params.seed, "metrics": metrics}, fh, indent=2)
    print(curve.to_string())
