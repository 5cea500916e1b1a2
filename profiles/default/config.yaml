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
# Snakemake's job-rate limiter (default 100/1s) makes every scheduling pass that leaves jobs
# waiting schedule another pass one timespan later, and every finished job starts one more such
# chain of passes; each pass re-reads the params and input sizes of all ready jobs. With the
# hundreds of ready jobs of the full profile this kept the main process at 40 % of a core
# (12.8 CPU-minutes of a 30.8-minute run on 2 cores). One pass per chain every 10 s is enough
# for a local run (jobs still start as soon as one ends; 1,000 submissions per 10 s is never
# reached); the price is that Snakemake exits up to 10 s after the last job.
max-jobs-per-timespan: "1000/10s"
