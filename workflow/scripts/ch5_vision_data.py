"""Snakemake script: one body and seed, the babbling the eye cameras see (issue 29 §3)."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import numpy as np

from redlearn.experiments.ch5 import vision
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    p = smk.params
    model_arm, real_arm = vision.arms(p.arm, p.vision, p.body)
    data = vision.collect(model_arm, real_arm, p.robot, p.dt, p.vision,
                          float(p.vision["babble"]["duration"]), p.seed, progress=True)
    vision.save_data(smk.output[0], data, {"seed": p.seed, "body": p.body})
    seen = np.all(np.isfinite(data["raw_fingertip"]), axis=1)
    print(f"{len(seen)} frames; the fingertip seen in {seen.mean():.1%}, the elbow in "
          f"{np.all(np.isfinite(data['raw_elbow']), axis=1).mean():.1%}")
