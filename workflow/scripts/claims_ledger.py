"""Snakemake script: claims.yaml + per-run values -> claims.csv and claims.md."""

from redlearn.warm import forward

forward(snakemake, __file__)  # noqa: F821 (injected by Snakemake); runs warm if it can

from redlearn.aggregate import read_runs
from redlearn.claims import evaluate, load_claims, write_ledger
from redlearn.smk import logged

smk = snakemake  # noqa: F821 (injected by Snakemake)
with logged(smk.log[0], smk.output):
    runs = read_runs(smk.input.runs)
    ledger = evaluate(load_claims(smk.input.claims), runs, smk.params.chapter_models)
    write_ledger(ledger, smk.output.csv, smk.output.md)
    for row in ledger.itertuples(index=False):
        print(f"{row.claim_id} [{row.model}]: {row.verdict} (mean {row.reproduced_mean:.6g})")
