"""Snakemake script: Fig 6.3-6.4's learnt-kinematics condition, one reading and seed."""

import json
import math

from redlearn.experiments import ch4, ch6_tasks
from redlearn.learners.lwpr import LWPR
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0]):
    setup = ch4.Setup.from_params(smk.params.robot, smk.params.sim, smk.params.control)
    with open(smk.input.metrics_lwpr) as fh:
        learnt_id = json.load(fh)["metrics"]
    condition = f"kin_{smk.params.reading}"
    ts, metrics = ch6_tasks.run_learnt_kinematics(
        setup, dict(smk.params.tasks), LWPR.load(smk.input.id_model),
        {"ee": LWPR.load(smk.input.ee), "wrist": LWPR.load(smk.input.wrist)}, condition,
        learnt_id)
    ts.to_parquet(smk.output.series, index=False)
    for m in metrics.values():
        if isinstance(m["value"], float) and math.isnan(m["value"]):
            m["value"] = None
    with open(smk.output.metrics, "w") as fh:
        json.dump({"chapter": 6, "case": "tasks", "model": condition,
                   "seed": int(smk.params.seed), "metrics": metrics}, fh, indent=2)
    for key, m in metrics.items():
        print(key, m["value"])
