"""Snakemake script: the stability margin of every chapter 6 task and perturbation run
(redlearn.experiments.ch6.stability)."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import pandas as pd

from redlearn.experiments.ch6 import stability as st
from redlearn.experiments.common.plotting import save_figure
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    pert = dict(smk.params.perturbation)
    rows, task_groups, eig_groups = [], {}, {}
    for name, files in dict(smk.params.tasks_files).items():
        frames, lost = [], []
        for stab, series in zip(files["stability"], files["series"], strict=True):
            f = pd.read_parquet(stab)
            f = f[f.refine_movements == f.refine_movements.max()]  # the most refined test
            t_lost = st.task_lost_time(pd.read_parquet(series), float(smk.params.lost_error))
            frames.append(f)
            lost.append(t_lost)
            rows.append({"stage": "tasks", "model": name, "file": stab, "run": "test",
                         **st.summary_row(f, t_lost)})
        task_groups[name] = (frames, lost)
        eig_groups[name] = frames[0]
    pert_groups = {}
    for name, files in dict(smk.params.pert_files).items():
        frames, lost = [], []
        for k, (stab, series) in enumerate(zip(files["stability"], files["series"],
                                               strict=True)):
            run = ("on", "off")[k % 2]
            f = pd.read_parquet(stab)
            t_lost = st.perturb_lost_time(pd.read_parquet(series), float(pert["height"]),
                                          float(pert["lost_deviation"]))
            rows.append({"stage": "perturbation", "model": name, "file": stab, "run": run,
                         **st.summary_row(f, t_lost)})
            if run == "on":
                frames.append(f)
                lost.append(t_lost)
        pert_groups[name] = (frames, lost)
    table = pd.DataFrame(rows)
    table.to_csv(smk.output.summary, index=False)
    labels = dict(smk.params.labels)
    save_figure(st.fig_radius(task_groups, labels,
                              "Fig 6.2-6.4: the velocity loop's error gain ρ per step along "
                              "each test (× arm lost)"), smk.output.tasks[: -len(".png")])
    save_figure(st.fig_radius(pert_groups, labels,
                              "Fig 6.7-6.8: ρ along the runs under the force, learning on "
                              "(× arm lost)"),
                smk.output.perturbation[: -len(".png")])
    save_figure(st.fig_eigenvalues(eig_groups, labels,
                                   "Fig 6.2-6.4: eigenvalues of A⁻¹Â along the first seed's "
                                   "test (the explicit law stable in the green band, "
                                   "0 < λ < 2/(K_v dt))"),
                smk.output.inertia[: -len(".png")])
    print(table.groupby(["stage", "model"])[["rho_median", "share_rho_ge_1", "eig_min",
                                             "lost_at"]].mean().to_string())
