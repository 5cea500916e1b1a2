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
default-resources:
  slurm_account: "CHANGE_ME"
  slurm_partition: "CHANGE_ME"
  runtime: 30                     # minutes per job
  mem_mb: 2000
  cpus_per_task: 1
# Per-rule overrides, e.g. longer learning runs:
# set-resources:
#   ch4_under:
#     runtime: 60
