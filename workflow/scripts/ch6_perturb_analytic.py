"""Snakemake script: the analytic ID on the §6.2 task, without and with the force."""

import json
import math

from redlearn.experiments import ch4, ch6_perturb
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0]):
    setup = ch4.Setup.from_params(smk.params.robot, smk.params.sim, smk.params.control)
    _, reaches, metrics = ch6_perturb.run_analytic(setup, dict(smk.params.perturbation))
    reaches.to_csv(smk.output.reaches, index=False)
    for m in metrics.values():
        if isinstance(m["value"], float) and math.isnan(m["value"]):
            m["value"] = None
    with open(smk.output.metrics, "w") as fh:
        json.dump({"chapter": 6, "case": "perturb", "model": "analytic", "seed": 0,
                   "metrics": metrics}, fh, indent=2)
    for key, m in metrics.items():
        print(key, m["value"])
