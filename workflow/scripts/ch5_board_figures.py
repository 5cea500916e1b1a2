"""Snakemake script: Fig 5.4 (numpad) or Fig 5.6-5.7 (circle), the first seed of each model."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.experiments.ch5 import board_figures as ch5_board_fig
from redlearn.experiments.ch5 import tasks_figures as ch5_tasks_fig
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    p = smk.params
    runs = ch5_tasks_fig.read_runs(p.runs, smk.input.ts)
    params = {**p.exp_params, "board": p.board}
    if p.exp == "numpad":
        fig = ch5_board_fig.numpad_figure(runs, params)
        fig.savefig(smk.output.png, dpi=150)
        fig.savefig(smk.output.pdf)
    else:
        fig6, fig7 = ch5_board_fig.circle_figures(runs, params)
        fig6.savefig(smk.output.png, dpi=150)
        fig6.savefig(smk.output.pdf)
        fig7.savefig(smk.output.png7, dpi=150)
        fig7.savefig(smk.output.pdf7)
