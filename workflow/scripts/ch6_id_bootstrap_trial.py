"""Snakemake script: one trial of Fig 6.1 (§6.1.1), the LWPR inverse-dynamics bootstrap."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import json

from redlearn.experiments.ch6 import data as ch6_data
from redlearn.experiments.ch6 import inverse_dynamics as ch6_id
from redlearn.robots import analytic_arm
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    b = smk.params.bootstrap
    curve = ch6_id.bootstrap_curve(
        analytic_arm(smk.params.robot), dict(b["params"]), b["n_samples"], b["eval_every"],
        b["n_test"], b["qd_max"], b["qdd_max"], smk.params.seed,
        data=ch6_data.load_states(smk.input.data, "id", seed=smk.params.seed,
                                  spec=smk.params.data_spec, robot=smk.params.robot),
    )
    curve.to_csv(smk.output.curve, index=False)
    payload = {
        "chapter": 6, "case": "id_bootstrap", "model": "lwpr", "seed": smk.params.seed,
        "metrics": ch6_id.trial_metrics(curve, b["stability_window"]),
    }
    with open(smk.output.metrics, "w") as fh:
        json.dump(payload, fh, indent=2)
    print(curve.iloc[:: max(1, len(curve) // 20)].to_string())
