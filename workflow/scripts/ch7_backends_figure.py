"""Snakemake script: the chapter 7 experiments on the PyBullet backends, one figure."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from pathlib import Path

from redlearn.experiments.ch7.backends import backends_figure
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    backends_figure(list(smk.input.series), smk.params.board,
                    Path(smk.output.png).with_suffix(""))
