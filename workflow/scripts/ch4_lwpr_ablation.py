"""Snakemake script: one §4.3.2-4.3.3 run of the ablation (a reading, a case, a setting)."""

import dataclasses
from pathlib import Path

from redlearn.experiments import ch4, ch4_ablation, ch4_lwpr
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0]):
    setting = dict(smk.params.setting)
    setup = ch4.Setup.from_params(smk.params.robot, smk.params.sim, smk.params.control)
    factory = ch4_lwpr.lwpr_factory(
        {"ee": smk.input.ee_model, "wrist": smk.input.wrist_model}, learn=setting["learn"]
    )
    params = {**dict(smk.params.case), "feedback": setting["feedback"]}
    model, case = smk.wildcards.model, smk.wildcards.case
    result = ch4.CASES[case](setup, params, model=model, seed=smk.params.seed, factory=factory)
    # stored as case "ablation" (the metrics' prefix, ch4.ablation.<model>.)
    result = dataclasses.replace(result, case="ablation", metrics=ch4_ablation.rename_metrics(
        result.metrics, case, model, smk.wildcards.setting))
    ch4.write_case(result, Path(smk.output.metrics).parent)
    print(f"{model} {case} {smk.wildcards.setting} {setting} seed {smk.params.seed}")
    for key, value in result.metrics.items():
        print(f"{key} = {value['value']:.6g} {value['unit']}")
