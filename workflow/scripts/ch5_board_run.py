"""Snakemake script: the numpad (Fig 5.4) or the circle (Fig 5.6-5.7), one backend, task model
and seed (§5.3.1-5.3.2)."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import json

from redlearn.experiments.ch5 import board as ch5_board
from redlearn.experiments.ch5 import tasks as ch5_tasks
from redlearn.smk import logged, write_parquet, write_run_metrics

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    p = smk.params
    arm, models = ch5_tasks.script_models(p.arm, p.model, p.reading, smk.input)
    model = models[0]  # the fingertip's
    params = {**p.exp_params, "board": p.board}
    case = f"{p.exp}_{p.backend}"
    if p.exp == "numpad":
        ts, pressed = ch5_board.run_numpad(arm, p.backend, p.backend_params, p.dt, params, model)
        metrics = ch5_board.numpad_metrics(ts, pressed, params, case, p.model)
        print("pressed (t, key):", pressed)
    else:
        ts = ch5_board.run_circle(arm, p.backend, p.backend_params, p.dt, params, model)
        pressed = []
        metrics = ch5_board.circle_metrics(ts, params, case, p.model)
    write_parquet(ts, smk.output.ts, index=False)
    with open(smk.output.events, "w") as fh:
        json.dump({"pressed": pressed}, fh)
    write_run_metrics(smk.output.metrics, 5, case, p.model, p.seed, metrics)
