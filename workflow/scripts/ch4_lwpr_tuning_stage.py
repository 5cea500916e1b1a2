"""Snakemake script: one stage of the LWPR tuning of §4.2.1."""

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
    if smk.input.previous:
        with open(smk.input.previous[0]) as fh:
            selected = json.load(fh)
    else:
        selected = dict(smk.params.start)
    scores, selected = ch4_lwpr.run_tuning_stage(
        analytic, "ee", selected, smk.wildcards.stage, list(smk.params.values),
        smk.params.n_samples, list(smk.params.seeds), smk.params.n_test, data,
    )
    scores.to_csv(smk.output.scores, index=False)
    with open(smk.output.selected, "w") as fh:
        json.dump(selected, fh, indent=2)
    print(scores.to_string())
    print("selected:", selected)
