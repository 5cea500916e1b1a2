"""Snakemake script: one stream of chapter 6's random states, one seed."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.experiments.ch6 import data as ch6_data
from redlearn.robots import planar_arm
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    p = smk.params
    data = ch6_data.make_states(p.stream, planar_arm(p.robot), dict(p.spec), int(p.seed))
    ch6_data.save_states(data, smk.output[0])
    for name, arrays in data.sets.items():
        print(f"{p.stream} seed {p.seed} {name}: "
              + ", ".join(f"{k} {v.shape}" for k, v in arrays.items()))
