"""Snakemake script: §5.2's random data of both iCub points, one seed."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.experiments.ch5 import data as ch5_data
from redlearn.robots.icub import ICubArm, ICubArmSpec
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    p = smk.params
    arm = ICubArm(ICubArmSpec.from_config(p.arm))
    data = ch5_data.make_icub_data(arm, p.seed, dict(p.sizes), int(p.n_test))
    ch5_data.save_icub_data(data, smk.output[0])
    for point, d in data.points.items():
        print(f"{point}: {d['q'].shape[0]} samples, {d['q_test'].shape[0]} test samples")
