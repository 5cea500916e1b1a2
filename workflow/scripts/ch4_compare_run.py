"""Snakemake script: LWPR and XCSF on identical data for one seed (§4.5, §7.2.1)."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import json

from redlearn.experiments.ch4 import compare as ch4_compare
from redlearn.experiments.ch4 import data as ch4_data
from redlearn.experiments.common.setup import Setup
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    setup = Setup.from_params(smk.params.robot, smk.params.sim, smk.params.control)
    curves, metrics = ch4_compare.run_comparison(
        setup, dict(smk.params.compare), {m: dict(p) for m, p in smk.params.lwpr.items()},
        dict(smk.params.xcsf), smk.params.seed, ch4_data.load_compare_data(smk.input.data),
    )
    curves.to_csv(smk.output.curves, index=False)
    for path, (model, model_metrics) in zip(smk.output.metrics, metrics.items(), strict=True):
        with open(path, "w") as fh:
            json.dump({"chapter": 4, "case": "compare", "model": model,
                       "seed": smk.params.seed, "metrics": model_metrics}, fh, indent=2)
    print(curves.to_string())
