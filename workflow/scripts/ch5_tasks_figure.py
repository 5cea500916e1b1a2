"""Snakemake script: Fig 5.2 over the seeds, and the robot-against-simulator coupling per seed."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import numpy as np

from redlearn.experiments.ch5 import tasks_figures as ch5_tasks_fig
from redlearn.robots.icub import ICubArm, ICubArmSpec
from redlearn.smk import logged, write_run_metrics

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    p = smk.params
    runs = ch5_tasks_fig.read_runs(p.runs, smk.input.ts)
    fig = ch5_tasks_fig.figure(runs)
    fig.savefig(smk.output.png, dpi=150)
    fig.savefig(smk.output.pdf)
    arm = ICubArm(ICubArmSpec.from_config(p.arm))
    q0 = np.deg2rad(np.asarray(p.tasks["initial_posture_deg"], dtype=float))
    fig3 = ch5_tasks_fig.arm_figure(arm, runs, ch5_tasks_fig.goal_position(arm, q0, p.tasks))
    fig3.savefig(smk.output.arm, dpi=150)
    for (seed, model), path in zip(p.compare_keys, smk.output.compare, strict=True):
        i = p.seeds.index(seed)
        sim, rob = runs[("simulator", model)][i], runs[("robot", model)][i]
        write_run_metrics(path, 5, "tasks_compare", model, seed,
                          ch5_tasks_fig.coupling_metrics(sim, rob, float(p.conv_tol), model))
