"""Snakemake script: the SSGPR forward-kinematics models of one point (not in the thesis)
after each bootstrap length of §4.3, from one random stream, each saved; the log gives the
fitted scales and, where the seed's file holds a test set, the relative Jacobian error."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.experiments.ch4 import data as ch4_data
from redlearn.experiments.ch4 import ssgpr as ch4_ssgpr
from redlearn.robots import analytic_arm
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    analytic = analytic_arm(smk.params.robot)
    frame = smk.wildcards.frame
    data = ch4_data.load_random_data(smk.input.data)
    paths = dict(zip(smk.params.budgets, smk.output, strict=True))
    Qt, _, Jt = data.test(frame, data.q_test.shape[0])
    for n, model in ch4_ssgpr.bootstrap_models(
        analytic, frame, dict(smk.params.ssgpr), smk.params.budgets, smk.params.seed, data,
    ):
        model.save(paths[n])
        p = model.params
        line = (f"{frame}: {n} samples, D {model.n_features}, length scales "
                f"{', '.join(f'{v:.4g}' for v in p['length_scale'])}, signal std "
                f"{p['signal_std']:.4g}, noise std {p['noise_std']:.4g}")
        if len(Qt):
            err = ch4_ssgpr.jacobian_error(model.predict_J(Qt)[1], Jt)
            line += f"; relative Jacobian error on {len(Qt)} test q: mean {err.mean():.4g}"
        print(line)
