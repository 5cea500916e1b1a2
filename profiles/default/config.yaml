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
# Snakemake's job-rate limiter (default 100/1s) ends every scheduling pass that had ready jobs
# with a timer for another pass one timespan later, and every finished job starts one more such
# chain, which goes on while jobs are ready (most of a full run); each pass re-reads the params
# and input sizes of all ready jobs. So the passes per second grow with the jobs done: with the
# hundreds of jobs of the full profile the main process took 12.8 CPU-minutes of a 30.8-minute
# run on 2 cores at 1 s (taken from the jobs), 5.7-7.3 at 10 s, 2.5 at 60 s. One pass per chain
# a minute is enough for a local run: jobs still start as soon as one ends, and 1,000
# submissions a minute is never reached. The Snakefile's onsuccess/onerror handlers cancel
# Snakemake's timers still waiting, so it exits with its last job rather than up to a timespan
# later (not when an exception escapes Snakemake's scheduler: no handler runs then).
max-jobs-per-timespan: "1000/60s"
