"""Snakemake script: XCSF's model of one iCub point from i.i.d. random samples, one seed (not in
the thesis; beside §5.2's LWPR models)."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.experiments.ch5 import data as ch5_data
from redlearn.experiments.ch5 import xcsf as ch5_xcsf
from redlearn.robots.icub import ICubArm, ICubArmSpec
from redlearn.smk import logged, write_run_metrics

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    p = smk.params
    arm = ICubArm(ICubArmSpec.from_config(p.arm))
    curve, model, seconds = ch5_xcsf.bootstrap(
        arm, dict(p.xcsf), p.point, p.init["samples"][p.point], list(p.init["checkpoints"]),
        p.init["n_test"], p.seed, ch5_data.load_icub_data(smk.input.data))
    curve.insert(0, "point", p.point)
    curve.insert(0, "model", "xcsf")
    curve.insert(0, "seed", p.seed)
    curve.to_csv(smk.output.curve, index=False)
    model.save(smk.output.model)
    print(curve.to_string())
    write_run_metrics(smk.output.metrics, 5, f"init_{p.point}", "xcsf", p.seed,
                      ch5_xcsf.bootstrap_metrics(curve, p.point))
    # wall-clock time: its own file, out of the ledger's metrics (same seed, same bytes)
    write_run_metrics(smk.output.timing, 5, f"init_{p.point}", "xcsf", p.seed,
                      ch5_xcsf.timing_metrics(p.point, seconds))
