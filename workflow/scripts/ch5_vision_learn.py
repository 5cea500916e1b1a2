"""Snakemake script: one body and seed, the fingertip's kinematics learnt from what the
cameras see, against the encoders (issue 29 §3, §5.4)."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.experiments.ch5 import vision, vision_learn
from redlearn.experiments.ch5.init import input_scale
from redlearn.learners.lwpr import LWPR
from redlearn.smk import logged, write_run_metrics

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    p = smk.params
    model_arm, real_arm = vision.arms(p.arm, p.vision, p.body)
    data = vision.load_data(smk.input.data)
    curve, models = vision_learn.learn(
        data, model_arm, real_arm, p.dt, p.vision, p.lwpr, p.xcsf, input_scale(p.reading),
        LWPR.load(smk.input.ch5_model), p.seed, tuple(p.vision["learn"]["learners"]))
    curve.to_csv(smk.output.curve, index=False)
    models["lwpr_refined_vision"].save(smk.output.model)
    print(curve[curve["pass"] == curve["pass"].max()].to_string(index=False))
    per_learner = vision_learn.learn_metrics(curve, p.body)
    for learner, path in zip(p.vision["learn"]["learners"], smk.output.metrics, strict=True):
        model = f"{learner}@{p.body}"
        write_run_metrics(path, 5, "vision.learn", model, p.seed, per_learner[model])
