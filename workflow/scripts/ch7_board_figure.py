"""Snakemake script: a chapter 7 board experiment's paths in the board plane."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from pathlib import Path

from redlearn.experiments.ch7.board import board_figure
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    board_figure(smk.wildcards.experiment, list(smk.input), smk.params.board, smk.params.dof,
                 Path(smk.output.png).with_suffix(""))
