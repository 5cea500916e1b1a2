"""Snakemake script: the table of chapter 6's readings and learners (results/<profile>/ch6/
readings.csv and .md), from the runs' metrics."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

import json

from redlearn.experiments.ch6.readings import readings_table
from redlearn.smk import logged
from redlearn.texttable import markdown_table

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    runs = []
    for path in smk.input.runs:
        with open(path) as fh:
            runs.append(json.load(fh))
    table = readings_table(runs, list(smk.params.names), dict(smk.params.labels),
                           {k: list(v) for k, v in dict(smk.params.stages).items()},
                           float(smk.params.straight_tol), float(smk.params.error_bound))
    table.to_csv(smk.output.csv, index=False)
    with open(smk.output.md, "w") as fh:
        fh.write("# Chapter 6: the readings of the thesis's setup and the learners\n\n")
        fh.write("Mean ± std over seeds; a/b: seeds of b that meet the thesis's figure (Fig 6.4: "
                 f"< {smk.params.error_bound:g} m; Fig 6.7: the fifth reach within the "
                 "straightness tolerance; Fig 6.8: a recovery measured); '= lwpr': the stage "
                 "runs as printed.\n\n")
        fh.write(markdown_table(table))
    print(table.to_string())
