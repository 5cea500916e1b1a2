"""Snakemake script: one trial of Fig 4.2 (§4.2.2)."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import json

from redlearn.experiments.ch4 import data as ch4_data
from redlearn.experiments.ch4 import lwpr as ch4_lwpr
from redlearn.robots import analytic_arm
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    b = smk.params.bootstrap
    analytic = analytic_arm(smk.params.robot)
    curve = ch4_lwpr.bootstrap_curve(
        analytic, "ee", dict(smk.params.lwpr), b["checkpoints"], smk.params.seed, b["n_test"],
        b["qdot"], ch4_data.load_random_data(smk.input.data),
    )
    curve.to_csv(smk.output.curve, index=False)
    payload = {
        "chapter": 4, "case": "bootstrap", "model": smk.wildcards.model,
        "seed": smk.params.seed,
        "metrics": ch4_lwpr.trial_metrics(curve, b["coverage_at"], smk.wildcards.model),
    }
    with open(smk.output.metrics, "w") as fh:
        json.dump(payload, fh, indent=2)
    print(curve.to_string())
