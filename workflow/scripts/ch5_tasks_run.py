"""Snakemake script: Fig 5.2 (§5.3), one backend, task model and seed."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.experiments.ch5 import tasks as ch5_tasks
from redlearn.smk import logged, write_parquet, write_run_metrics

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    p = smk.params
    arm, models = ch5_tasks.script_models(p.arm, p.model, p.reading, smk.input)
    ts = ch5_tasks.run(arm, p.backend, p.backend_params, p.dt, p.tasks, models)
    write_parquet(ts, smk.output.ts, index=False)
    print(ts.iloc[:: max(1, len(ts) // 20)][["t", "err1", "err2"]].to_string())
    write_run_metrics(smk.output.metrics, 5, f"tasks_{p.backend}", p.model, p.seed,
                      ch5_tasks.run_metrics(ts, float(p.tasks["conv_tol"]), f"tasks_{p.backend}",
                                            p.model))
