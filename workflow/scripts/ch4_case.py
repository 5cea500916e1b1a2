"""Snakemake script: one §4.3 case for one (model, seed). All logic is in redlearn."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from pathlib import Path

import pandas as pd

from redlearn.experiments.ch4 import cases as ch4
from redlearn.experiments.ch4 import lwpr as ch4_lwpr
from redlearn.experiments.ch4 import ssgpr as ch4_ssgpr
from redlearn.experiments.ch4 import xcsf as ch4_xcsf
from redlearn.experiments.common.setup import Setup
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    setup = Setup.from_params(smk.params.robot, smk.params.sim, smk.params.control)
    factory, reference = None, None
    if smk.params.learner in ("lwpr", "ssgpr"):  # bootstrapped models, learning on (§4.3)
        make = ch4_lwpr.lwpr_factory if smk.params.learner == "lwpr" else ch4_ssgpr.ssgpr_factory
        factory = make(
            {"ee": smk.input.ee_model, "wrist": smk.input.wrist_model}, learn=smk.params.learn
        )
        reference = pd.read_parquet(smk.input.reference)
    elif smk.params.learner == "xcsf":  # from scratch: no bootstrap (§4.4)
        factory = ch4_xcsf.xcsf_factory(dict(smk.params.xcsf), smk.params.seed)
    result = ch4.run_case(
        smk.params.case_name,
        setup,
        dict(smk.params.case),
        model=smk.wildcards.model,
        seed=smk.params.seed,
        out_dir=Path(smk.output.metrics).parent,
        factory=factory,
        reference=reference,
    )
    for key, value in result.metrics.items():
        print(f"{key} = {value['value']:.6g} {value['unit']}")
