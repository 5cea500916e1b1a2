"""Snakemake script: §5.3.1, refining the simulator-learnt models on the robot, one model and
seed."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.experiments.ch5 import board as ch5_board
from redlearn.experiments.ch5 import data as ch5_data
from redlearn.experiments.ch5 import tasks as ch5_tasks
from redlearn.learners.lwpr import LWPR
from redlearn.robots.icub import ICubArm, ICubArmSpec
from redlearn.smk import logged, write_run_metrics

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    p = smk.params
    arm = ICubArm(ICubArmSpec.from_config(p.arm))
    learners = {pt: LWPR.load(path) for pt, path in
                zip(ch5_tasks.POINTS, (smk.input.fingertip, smk.input.elbow), strict=True)}
    test = ch5_data.test_set(arm, "fingertip", int(p.n_test), p.seed)
    result = ch5_board.refine_on_robot(
        arm, p.robot, p.dt, {**p.numpad, "board": p.board}, {**p.circle, "board": p.board},
        learners, p.reading, p.trials, test)
    result["refined"]["fingertip"].save(smk.output.model)
    print("circle before:", result["before"])
    print("circle after:", result["after"])
    write_run_metrics(smk.output.metrics, 5, "refine", p.model, p.seed,
                      ch5_board.refine_metrics(result, p.model))
