"""Snakemake script: the circle on the robot backend with scaled velocity-PID gains and
torque limits (§5.4's argument, not a thesis figure), one setting."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.experiments.ch5 import board as ch5_board
from redlearn.experiments.ch5 import tasks as ch5_tasks
from redlearn.robots.icub import ICubArm, ICubArmSpec
from redlearn.smk import logged, write_parquet, write_run_metrics

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    p = smk.params
    arm = ICubArm(ICubArmSpec.from_config(p.arm))
    model = ch5_tasks.task_models(arm, "analytic", None, p.reading)[0]
    backend = ch5_board.scaled_robot(p.robot, p.gain_scale, p.torque_scale)
    params = {**p.circle, "board": p.board}
    ts = ch5_board.run_circle(arm, "robot", backend, p.dt, params, model)
    write_parquet(ts, smk.output.ts, index=False)
    case = f"stiffness_g{p.gain_scale:g}_t{p.torque_scale:g}".replace(".", "p")
    m = ch5_board.circle_metrics(ts, params, case, "analytic")
    write_run_metrics(smk.output.metrics, 5, case, "analytic", 0, m)
