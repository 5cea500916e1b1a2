# Workflow profile for the local single-node Slurm of tools/slurm_local.sh (`make test-slurm`).
#
#   tools/slurm_local.sh up
#   snakemake ch4 --workflow-profile profiles/slurm_local --configfile workflow/config/quick.yaml
#
# It is profiles/slurm (the example for a real cluster) with the account and partition that
# tools/slurm_local.sh creates (account `redlearn`, partition `debug`) and a short wait before the
# first status check, so that the test does not idle. Every job except the `localrules` (the
# ledger) goes through sbatch; Slurm runs as many at once as the node has CPUs.
executor: slurm
jobs: 4                           # Slurm jobs in flight at once (2 CPUs: 2 run, 2 wait)
printshellcmds: true
rerun-incomplete: true
show-failed-logs: true
latency-wait: 5                   # s, the "shared" filesystem is this machine's
retries: 0                        # a failure must fail the test
rerun-triggers: [mtime, params, input, software-env, code]
slurm-init-seconds-before-status-checks: 5   # s (plugin default 40, for big clusters)
# As in profiles/slurm: the rules of workflow/resources.yaml get their measured mem_mb and runtime;
# runtime and mem_mb below are for the rules it leaves out.
# The jobs' states from squeue, not sacct: sacct reports a cancelled job as "CANCELLED by <uid>",
# which snakemake-executor-plugin-slurm 2.8.0 does not take for a failure, so a run whose job
# was scancel'ed would wait forever; squeue says "CANCELLED" and the job is retried
# (tools/slurm_faults.sh).
slurm-status-command: squeue
default-resources:
  slurm_account: "redlearn"
  slurm_partition: "debug"
  runtime: 30                     # minutes per job
  mem_mb: 2000
  cpus_per_task: 1
