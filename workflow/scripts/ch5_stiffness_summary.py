"""Snakemake script: the stiffness sweep's table, figure and ledger metrics."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import json

from redlearn.experiments.ch5 import board_figures as ch5_board_fig
from redlearn.smk import logged, write_run_metrics

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    p = smk.params
    rows = []
    for (g, t), path in zip(p.settings, smk.input.metrics, strict=True):
        run = json.load(open(path))
        row = {"gain_scale": g, "torque_scale": t}
        row.update({k.split(".")[-1]: v["value"] for k, v in run["metrics"].items()})
        rows.append(row)
    table = ch5_board_fig.stiffness_table(rows)
    table.to_csv(smk.output.csv, index=False)
    print(table.to_string())
    sim = None
    if smk.input.get("simulator"):
        run = json.load(open(smk.input.simulator))
        sim = {k.split(".")[-1]: v["value"] for k, v in run["metrics"].items()}
    fig = ch5_board_fig.stiffness_figure(table, sim)
    fig.savefig(smk.output.png, dpi=150)
    fig.savefig(smk.output.pdf)
    write_run_metrics(smk.output.metrics, 5, "stiffness", "analytic", 0,
                      ch5_board_fig.stiffness_metrics(table, "analytic"))
