"""Snakemake script: one run of Fig 6.5 (§6.1.2), XCSF learning the inverse dynamics."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import json

from redlearn.experiments.ch6 import xcsf as ch6_xcsf
from redlearn.experiments.common.setup import Setup
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    p = dict(smk.params.xcsf_id)
    setup = Setup.from_params(smk.params.robot, smk.params.sim, smk.params.control)
    curve, model = ch6_xcsf.run_learning_curve(setup, p, dict(p["params"]), smk.params.seed,
                                               progress=True)
    curve.to_csv(smk.output.curve, index=False)
    model.learner.save(smk.output.model)
    metrics = ch6_xcsf.run_metrics(curve, int(p["params"]["max_pop"]), int(p["stability_window"]))
    with open(smk.output.metrics, "w") as fh:
        json.dump({"chapter": 6, "case": "xcsf_id", "model": "xcsf", "seed": smk.params.seed,
                   "metrics": metrics}, fh, indent=2)
    print(curve.to_string())
