"""Snakemake script: the §4.3.2-4.3.3 ablation table (which setting reproduces which claim)."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import json

import pandas as pd

from redlearn.claims import load_claims
from redlearn.experiments.ch4 import ablation as ch4_ablation
from redlearn.experiments.common.plotting import save_figure
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    rows = []
    for path in smk.input.runs:
        with open(path) as fh:
            run = json.load(fh)
        for key, value in run["metrics"].items():
            rows.append({"metric_id": key, "seed": run["seed"], "value": value["value"]})
    table = ch4_ablation.ablation_table(
        pd.DataFrame(rows), load_claims(smk.input.claims), list(smk.params.models),
        dict(smk.params.settings), dict(smk.params.labels),
    )
    needed = ch4_ablation.bootstrap_needed(table)
    table.to_csv(smk.output.csv, index=False, float_format="%.17g")
    needed.to_csv(smk.output.needed, index=False)
    text = ch4_ablation.markdown(table, needed)
    with open(smk.output.md, "w") as fh:
        fh.write(text)
    save_figure(ch4_ablation.fig_ablation(table), smk.output.png[: -len(".png")])
    print(text)
