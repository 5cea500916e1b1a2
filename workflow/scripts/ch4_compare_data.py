"""Snakemake script: the streams of the comparison stage for one seed (§4.5, §7.2.1)."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.experiments.ch4 import compare as ch4_compare
from redlearn.experiments.ch4 import data as ch4_data
from redlearn.experiments.common.setup import Setup
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    setup = Setup.from_params(smk.params.robot, smk.params.sim, smk.params.control)
    streams = ch4_compare.comparison_data(setup, dict(smk.params.compare), smk.params.seed)
    ch4_data.save_compare_data(streams, smk.params.seed, smk.output[0])
    for name, s in streams.items():
        print(f"{name}: {s['q'].shape[0]} samples")
