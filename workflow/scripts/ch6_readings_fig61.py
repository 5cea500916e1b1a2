"""Snakemake script: Fig 6.1 with every learner beside Table 6.1's LWPR."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import pandas as pd

from redlearn.experiments.ch6 import readings_figures as rf
from redlearn.experiments.common.plotting import save_figure
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    summaries = {"lwpr": rf.id_summary([pd.read_csv(f) for f in smk.input.lwpr])}
    for name in smk.params.names:
        summaries[name] = rf.id_summary([pd.read_csv(f) for f in smk.params.files[name]])
    labels = {"lwpr": "LWPR, Table 6.1", **dict(smk.params.labels)}
    pd.concat([s.assign(model=m) for m, s in summaries.items()], ignore_index=True).to_csv(
        smk.output.summary, index=False)
    save_figure(rf.fig_learners_id(summaries, labels), smk.output.png[: -len(".png")])
    for m, s in summaries.items():
        print(m, s.iloc[-1].to_dict())
