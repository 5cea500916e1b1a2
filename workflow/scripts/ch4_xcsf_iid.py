"""Snakemake script: one run of Fig 4.8's learner on i.i.d. random samples (the Java protocol)."""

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
    curve, metrics, _ = ch4_xcsf.run_iid(
        setup, dict(smk.params.reaching), dict(smk.params.iid), dict(smk.params.xcsf),
        smk.params.seed,
        data={s: ch4_xcsf_data.load_xcsf_data(smk.input[s], s, seed=smk.params.seed,
                                              spec=smk.params.data_spec[s],
                                              robot=smk.params.robot)
              for s in ("eval", "iid")},
    )
    curve.to_csv(smk.output.curve, index=False)
    with open(smk.output.metrics, "w") as fh:
        json.dump({"chapter": 4, "case": "xcsf_iid", "model": "xcsf",
                   "seed": smk.params.seed, "metrics": metrics}, fh, indent=2)
    print(curve.to_string())
