"""Snakemake script: §7.2.3, the triangulated estimate's error against depth and pixel noise."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.experiments.ch5 import vision
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    p = smk.params
    a = p.vision["accuracy"]
    df = vision.estimate_accuracy(p.vision, list(a["depths"]), list(a["pixel_noise"]),
                                  int(a["n_points"]), int(a["draws"]), p.seed)
    df.to_csv(smk.output.csv, index=False)
    print((df.groupby(["pixel_noise", "depth"]).error.median() * 1e3).unstack(0)
          .to_string(float_format=lambda v: f"{v:.2f}"), "(median error, mm)")
