"""Snakemake script: §5.2's bootstrap of one point's LWPR model, one seed."""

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
    timing: list = []
    curve, model = ch5_init.learn_model(arm, dict(p.lwpr), p.point, p.init["reading"],
                                        p.init["samples"][p.point], list(p.init["checkpoints"]),
                                        p.init["n_test"], p.seed, timing=timing,
                                        data=ch5_data.load_icub_data(smk.input.data))
    curve.insert(0, "point", p.point)
    curve.insert(0, "model", p.variant)
    curve.insert(0, "seed", p.seed)
    curve.to_csv(smk.output.curve, index=False)
    model.save(smk.output.model)
    print(curve.to_string())
    write_run_metrics(smk.output.metrics, 5, f"init_{p.point}", p.variant, p.seed,
                      ch5_init.model_metrics(curve, p.point, p.variant))
    # wall-clock time: its own file, out of the ledger's metrics (same seed, same bytes)
    write_run_metrics(smk.output.timing, 5, f"init_{p.point}", p.variant, p.seed,
                      {f"ch5.init_{p.point}.{p.variant}.train_s": {"value": timing[0],
                                                                   "unit": "s"}})
