"""Snakemake script: §6.2.2, XCSF's adaptation and recovery times over LWPR's, one seed."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import json
import math

from redlearn.experiments.ch6 import perturb_figures as ch6_perturb_fig
from redlearn.smk import logged, write_run_metrics

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    runs = {}
    for name in ("lwpr", "xcsf"):
        with open(getattr(smk.input, name)) as fh:
            runs[name] = {k: {**v, "value": math.nan if v["value"] is None else v["value"]}
                          for k, v in json.load(fh)["metrics"].items()}
    metrics = ch6_perturb_fig.compare_metrics(runs["lwpr"], runs["xcsf"])
    write_run_metrics(smk.output.metrics, 6, "perturb_compare", "xcsf", int(smk.params.seed),
                      metrics)
