"""Snakemake script: §5.2's init_D sweep (update_D off), one seed."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.experiments.ch5 import data as ch5_data
from redlearn.experiments.ch5 import init as ch5_init
from redlearn.robots.icub import ICubArm, ICubArmSpec
from redlearn.smk import logged, write_run_metrics

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    p = smk.params
    arm = ICubArm(ICubArmSpec.from_config(p.arm))
    sweep = ch5_init.init_D_sweep(arm, dict(p.lwpr), list(p.init["sweep"]["init_D"]),
                                  list(p.init["readings"]), p.init["sweep"]["n_samples"],
                                  p.init["n_test"], p.seed,
                                  ch5_data.load_icub_data(smk.input.data))
    sweep.insert(0, "seed", p.seed)
    sweep.to_csv(smk.output.sweep, index=False)
    print(sweep.to_string())
    write_run_metrics(smk.output.metrics, 5, "init_sweep", "lwpr", p.seed,
                      ch5_init.sweep_metrics(sweep, float(p.lwpr["init_D"])))
