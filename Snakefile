"""redlearn: the replication pipeline of Salaün (2010), one chapter rule file at a time.

    snakemake                                          # full profile, cores from profiles/default
    snakemake --configfile workflow/config/quick.yaml  # quick profile
    snakemake ch4                                      # one chapter

`--configfile` on the command line is merged over full.yaml key by key: its values win, and
keys it leaves out keep their full.yaml value (then the schema's default).
"""

import re
import sys
from pathlib import Path

from snakemake.exceptions import WorkflowError

from redlearn.config import ConfigError, validate_config
from redlearn.blas import pin_core, pin_threads
from redlearn.snakemake_locks import share_lock_folder
from redlearn.snakemake_timers import cancel_pending_timers

# Every job inherits OPENBLAS_CORETYPE: one OpenBLAS kernel set on every CPU, so the SVDs
# of the control loop (and the XCSF runs that learn from it) do not depend on the machine; and
# one BLAS thread (every job has one core), so SSGPR's products do not depend on the core count.
pin_core()
pin_threads()
# Two runs in one tree (two profiles): the run that ends first removes only its own locks, not
# the other's (Snakemake 9 removes the whole .snakemake/locks folder; redlearn.snakemake_locks).
share_lock_folder()


configfile: "workflow/config/full.yaml"


# Stop here, before any job, if a value is wrong; the message names the key (ch4.under.kp).
try:
    validate_config(config, Path(workflow.basedir) / "workflow/schemas/config.schema.yaml")
except ConfigError as exc:
    raise WorkflowError(str(exc)) from None

PROFILE = config["profile"]
RESULTS = f'{config["results_dir"]}/{PROFILE}'
MODELS = f"models/{PROFILE}"  # learnt models (bootstraps), regenerated per profile
DATA = f"data/{PROFILE}"  # generated data sets every learner of a stage reads (data/README.md)
RUN_METRICS = []  # per-run metrics.json files; every chapter rule file extends it
CHAPTER_TARGETS = {}  # chapter number -> its output files; every chapter rule file fills it
# chapter number -> models the profile runs there (claims of other models are `not_run`)
CHAPTER_MODELS = {
    int(key[2:]): list(section["models"])
    for key, section in config.items()
    if re.fullmatch(r"ch\d+", key) and "models" in section
}
PYTHON = sys.executable  # the interpreter running Snakemake (the project's venv)


report: "workflow/report/workflow.rst"


# The job-rate limiter's timers (profiles/default/config.yaml) would keep Snakemake alive for up
# to one timespan after the last job; once the workflow is over they have nothing to do. (Neither
# handler runs when an exception escapes Snakemake's scheduler, or with --no-hooks.)
onsuccess:
    cancel_pending_timers()


onerror:
    cancel_pending_timers()


rule all:
    """Every output: each chapter's targets, the ledger and the executed notebooks."""
    default_target: True
    input:
        lambda wc: [
            *rules.aggregate_metrics.output,
            *rules.claims.output,
            *NOTEBOOKS.values(),
            *(f for files in CHAPTER_TARGETS.values() for f in files),
        ],


include: "workflow/rules/ch4.smk"
include: "workflow/rules/ch4_lwpr.smk"
include: "workflow/rules/ch4_ssgpr.smk"
include: "workflow/rules/ch4_ablation.smk"
include: "workflow/rules/ch4_xcsf.smk"
include: "workflow/rules/ch4_compare.smk"
include: "workflow/rules/ch5.smk"
include: "workflow/rules/ch5_vision.smk"
include: "workflow/rules/ch6.smk"
include: "workflow/rules/ch6_readings.smk"
include: "workflow/rules/ch7.smk"
include: "workflow/rules/ledger.smk"


# Per-rule resources (mem_mb, runtime; Slurm's --mem and -t) measured on a full run:
# workflow/resources.yaml, made by `redlearn resources` (docs/pipeline.md). A rule it leaves out
# keeps default-resources and --set-resources wins; a rule it names that this workflow does not
# have (a stale file) stops Snakemake here. REDLEARN_RESOURCES=off applies none.
from redlearn.resources import ResourcesError, apply_resources

try:
    apply_resources(workflow, Path(workflow.basedir) / "workflow/resources.yaml")
except ResourcesError as exc:
    raise WorkflowError(str(exc)) from None
