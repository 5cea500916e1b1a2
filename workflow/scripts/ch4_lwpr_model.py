"""Snakemake script: bootstrap one LWPR forward-kinematics model (§3.1.1) and save it."""


from redlearn.experiments import ch4_lwpr
from redlearn.robots import analytic_arm
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0]):
    analytic = analytic_arm(smk.params.robot)
    model = ch4_lwpr.bootstrap_model(
        analytic, smk.wildcards.frame, dict(smk.params.lwpr), smk.params.n, smk.params.seed
    )
    model.save(smk.output[0])
    print(f"{smk.wildcards.frame}: {smk.params.n} samples, receptive fields {model.n_rfs}")
