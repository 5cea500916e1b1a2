"""Snakemake script: Table 4.1, the swept LWPR parameters next to the thesis's."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import json

from redlearn.experiments.ch4 import data as ch4_data
from redlearn.experiments.ch4 import lwpr as ch4_lwpr
from redlearn.robots import analytic_arm
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    analytic = analytic_arm(smk.params.robot)
    data = {d.seed: d for d in map(ch4_data.load_random_data, smk.input.data)}
    with open(smk.input.selected) as fh:
        selected = json.load(fh)
    table, metrics = ch4_lwpr.tuning_table(
        analytic, "ee", dict(smk.params.thesis), selected, list(smk.params.order),
        dict(smk.params.values), smk.params.n_samples, list(smk.params.seeds),
        smk.params.n_test, smk.wildcards.model, data,
    )
    table.to_csv(smk.output.csv, index=False)
    with open(smk.output.md, "w") as fh:
        fh.write(table.to_markdown(index=False) + "\n")
    with open(smk.output.metrics, "w") as fh:
        json.dump({"chapter": 4, "case": "tuning", "model": smk.wildcards.model, "seed": 0,
                   "metrics": metrics}, fh, indent=2)
    print(table.to_string())
    print(json.dumps(metrics, indent=2))
