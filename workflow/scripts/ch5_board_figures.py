"""Snakemake script: Fig 5.4 (numpad) or Fig 5.6-5.7 (circle), the first seed of each model."""

from redlearn.experiments.ch5 import board as ch5_board
from redlearn.experiments.ch5 import tasks as ch5_tasks
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0]):
    p = smk.params
    runs = ch5_tasks.read_runs(p.runs, smk.input.ts)
    params = {**p.exp_params, "board": p.board}
    if p.exp == "numpad":
        fig = ch5_board.numpad_figure(runs, params)
        fig.savefig(smk.output.png, dpi=150)
        fig.savefig(smk.output.pdf)
    else:
        fig6, fig7 = ch5_board.circle_figures(runs, params)
        fig6.savefig(smk.output.png, dpi=150)
        fig6.savefig(smk.output.pdf)
        fig7.savefig(smk.output.png7, dpi=150)
        fig7.savefig(smk.output.pdf7)
