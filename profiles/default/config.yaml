# Workflow profile Snakemake uses when no --workflow-profile is given (local runs, CI).
# Command-line options override these; e.g. `--cores 1`.
cores: 2
printshellcmds: true
rerun-incomplete: true
show-failed-logs: true
keep-going: false
# Rerun a job when its code, inputs, params or the software stack changed, not on timestamps
# alone (Snakemake 9's defaults, spelled out).
rerun-triggers: [mtime, params, input, software-env, code]
latency-wait: 5
