"""Snakemake script: §4.3.2 or §4.3.3 with one reading's models and one seed, under every
setting of the ablation (bootstrap length, feedback, learning during control)."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import dataclasses
from pathlib import Path

from redlearn.experiments.ch4 import ablation as ch4_ablation
from redlearn.experiments.ch4 import cases as ch4
from redlearn.experiments.ch4 import lwpr as ch4_lwpr
from redlearn.experiments.common.setup import Setup
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    setup = Setup.from_params(smk.params.robot, smk.params.sim, smk.params.control)
    model, case = smk.wildcards.model, smk.wildcards.case
    for (setting, spec), out in zip(smk.params.settings.items(), smk.output.metrics, strict=True):
        n = spec["bootstrap"]
        factory = ch4_lwpr.lwpr_factory(
            {f: f"{smk.params.models}/{f}_n{n}.npz" for f in ("ee", "wrist")},
            learn=spec["learn"],
        )
        params = {**dict(smk.params.case), "feedback": spec["feedback"]}
        result = ch4.CASES[case](setup, params, model=model, seed=smk.params.seed,
                                 factory=factory)
        # stored as case "ablation" (the metrics' prefix, ch4.ablation.<model>.)
        result = dataclasses.replace(result, case="ablation", metrics=ch4_ablation.rename_metrics(
            result.metrics, case, model, setting))
        ch4.write_case(result, Path(out).parent)
        print(f"{model} {case} {setting} {dict(spec)} seed {smk.params.seed}")
        for key, value in result.metrics.items():
            print(f"  {key} = {value['value']:.6g} {value['unit']}")
