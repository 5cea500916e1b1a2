"""Snakemake script: one experiment, body, <sensing>-<model> and seed, the numpad or the circle
closed on vision or on the encoders (issue 29 §3, §5.4)."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import json

from redlearn.experiments.ch5 import vision, vision_loop
from redlearn.experiments.ch5.init import input_scale
from redlearn.smk import logged, write_parquet, write_run_metrics

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    p = smk.params
    sensing, model = p.config.split("-", 1)
    model_arm, real_arm = vision.arms(p.arm, p.vision, p.body)
    task_model = vision_loop.task_model(model_arm, model, getattr(smk.input, "model", None),
                                        input_scale(p.reading))
    result = vision_loop.run(model_arm, real_arm, p.robot, p.dt, p.exp_params, p.board,
                             p.vision, sensing, task_model, p.seed,
                             snapshot_at=float(p.vision["loop"]["snapshot_at"]),
                             progress=sensing == "vision")
    write_parquet(result["ts"], smk.output.ts, index=False)
    with open(smk.output.events, "w") as fh:
        json.dump({"pressed": result["pressed"], **result["counts"]}, fh)
    vision.save_snapshot(smk.output.frame, result["snapshot"])
    print("pressed (t, key):", result["pressed"], result["counts"])
    write_run_metrics(smk.output.metrics, 5, f"vision.{p.exp}", f"{p.config}@{p.body}", p.seed,
                      vision_loop.metrics(p.exp, result, p.exp_params, p.board, p.body,
                                          p.config))
