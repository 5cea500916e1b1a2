"""Snakemake script: chapter 4's XCSF evaluation set or i.i.d. stream, one seed."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.experiments.ch4 import xcsf_data as ch4_xcsf_data
from redlearn.robots import planar_arm
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    p = smk.params
    data = ch4_xcsf_data.make_xcsf_data(p.stream, planar_arm(p.robot), dict(p.spec),
                                        int(p.seed))
    ch4_xcsf_data.save_xcsf_data(data, smk.output[0])
    for name, arrays in data.sets.items():
        print(f"seed {p.seed} {name}: " + ", ".join(f"{k} {v.shape}" for k, v in arrays.items()))
