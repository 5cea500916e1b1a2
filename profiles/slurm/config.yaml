# Example workflow profile for a SLURM cluster (snakemake-executor-plugin-slurm).
#
#   pip install -e ".[slurm]"     # snakemake-executor-plugin-slurm 2.8.0, tested on Slurm 22.05
#   snakemake --workflow-profile profiles/slurm --configfile workflow/config/full.yaml
#
# profiles/slurm_local is this profile for the local single-node Slurm of `make test-slurm`.
#
# It replaces profiles/default. Each (chapter, model, case, seed) is one SLURM job: add seeds in
# the config (ch4.seeds) to run more jobs in parallel. The ledger rules (aggregate_metrics, claims)
# are `localrules` and run on the submitting node; the notebooks are jobs like the others. Fill in
# your account and partition.
executor: slurm
jobs: 50                          # SLURM jobs in flight at once
printshellcmds: true
rerun-incomplete: true
show-failed-logs: true
latency-wait: 60                  # s, shared filesystems can be slow to show outputs
retries: 1
# Each rule with a benchmark gets its own mem_mb and runtime (sbatch --mem, -t) from
# workflow/resources.yaml: the largest of its jobs in a full run, with a margin (made by
# `redlearn resources`, applied by the Snakefile; docs/pipeline.md). runtime and mem_mb below are
# the fallback for the rules it leaves out (the figures and tables).
# The jobs' states from squeue, not sacct: sacct reports a cancelled job as "CANCELLED by <uid>",
# which snakemake-executor-plugin-slurm 2.8.0 does not take for a failure, so a run whose job
# was scancel'ed would wait forever; squeue says "CANCELLED" and the job is retried
# (tools/slurm_faults.sh).
slurm-status-command: squeue
default-resources:
  slurm_account: "CHANGE_ME"
  slurm_partition: "CHANGE_ME"
  runtime: 30                     # minutes per job
  mem_mb: 2000
  cpus_per_task: 1
# Per-rule overrides (they win over workflow/resources.yaml), e.g. longer learning runs:
# set-resources:
#   ch4_under:
#     runtime: 60
