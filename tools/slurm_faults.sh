#!/usr/bin/env bash
# Faults under the real Slurm of `make test-slurm`: a job cancelled while it runs (scancel) and
# the slurmd killed and restarted under a running job; Snakemake's retries must complete the run
# and the results and a ledger of them must be byte-identical to a local run.
#   tools/slurm_faults.sh   (root; KEEP=1 keeps the copies; SLURM_KEEP_UP=1 leaves Slurm up if
#                            this script started it; RETRIES, CANCEL_AFTER, KILL_AFTER, KILL_BEFORE,
#                            SLURMD_DOWN: see below)
# The subset: two chapter 5 vision runs of the quick profile (numpad and circle, hand_off,
# vision-lwpr, seed 0: 4-6 s each here since the marker detection is compiled, 20-45 s before)
# and the §5.2 model and data they need: 4 jobs. The faults' timings below fit such short jobs:
# at the earlier 5 s before the cancel and a kill 2-4 s into a step with slurmd down 3 s, one
# run in three found the job ended before slurmd was back ("the faults could not be made").
# Steps, in temporary copies of the working tree made like tools/slurm_test.sh's:
#   1. tools/slurm_local.sh up
#   2. reference: the subset locally (profiles/default), in copy local/
#   3. Slurm: the subset with --workflow-profile profiles/slurm_local --retries $RETRIES (the
#      profile says 0) --slurm-status-command squeue (see below), in copy slurm/, while a watcher
#      a. waits for a ch5_vision_run job whose srun step (the rule's Snakemake) has run
#         CANCEL_AFTER s and scancels it;
#      b. waits for another ch5_vision_run job (often the retry of the first) whose step has run
#         KILL_AFTER to KILL_BEFORE s, SIGKILLs slurmd (its pid file), starts it again after
#         SLURMD_DOWN s, and waits for it to answer while that job still runs
#   4. Snakemake exited 0; sacct: the cancelled job CANCELLED, a later attempt of the same rule and
#      wildcards COMPLETED; the state of the job under the slurmd restart is printed (Slurm keeps
#      it running: its slurmstepd does not need slurmd; if it is not COMPLETED, a later attempt
#      must be); the last attempt of every job COMPLETED
#   5. the subset's files (results/quick but benchmarks, logs, figures and the wall-clock
#      timing_*.json; data/quick, models/quick) and a ledger of the subset's runs (metrics.json,
#      metrics_runs.csv, claims.csv, claims.md, as tests/test_reliability.py's ledger_bytes)
#      byte-identical between the two copies
# Took 1.8-4 min here (local run ~7 s since the detection is compiled, Slurm run 90-220 s: a
# retry waits for the plugin's next status check; the job under the slurmd restart COMPLETED
# each time). Exits non-zero on any failure or difference.
# Why squeue: with the plugin's default status command, sacct, snakemake-executor-plugin-slurm
# 2.8.0 waits forever for a cancelled job: sacct says "CANCELLED by 0", which the plugin matches
# against its failure states ("CANCELLED", ...) exactly, so it takes the job for still running
# (seen here: no retry, the run still waiting 15 min later). squeue says CANCELLED; it keeps ended
# jobs MinJobAge (300 s) and the plugin checks at least every 180 s. STATUS_COMMAND=sacct shows it.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$root/.venv/bin"
profile=quick
config="workflow/config/$profile.yaml"
res=results/$profile
targets=(
    "$res/ch5/vision/numpad/hand_off/vision-lwpr/seed0/metrics.json"
    "$res/ch5/vision/circle/hand_off/vision-lwpr/seed0/metrics.json"
)
# the subset's per-run metrics files: what its ledger is built from
runs=("$res/ch5/init/seed0/metrics_lwpr_fingertip.json" "${targets[@]}")
fault_rule=ch5_vision_run
retries="${RETRIES:-2}"
status_command="${STATUS_COMMAND:-squeue}"
cancel_after="${CANCEL_AFTER:-2}"  # s the step has run when it is cancelled
kill_after="${KILL_AFTER:-1}"      # slurmd is killed under a step that has run this long...
kill_before="${KILL_BEFORE:-2}"    # ...and not longer (so that it still runs once slurmd is back)
slurmd_down="${SLURMD_DOWN:-1}"    # s between the kill and the restart
watch_timeout=600                  # s the watcher waits for each job it needs
run_timeout=1200                   # s the Slurm run may take
slurmd_pidfile=/run/slurm/slurmd.pid
node=localhost
t0=$SECONDS

log() { echo "slurm_faults: $*"; }
die() { echo "slurm_faults: FAIL: $*" >&2; exit 1; }

# shellcheck source=tools/slurm_common.sh
source "$root/tools/slurm_common.sh"
slurm_up >/dev/null

# pid of the running slurmd (empty when none)
slurmd_pid() {
    local pid
    [[ -s $slurmd_pidfile ]] || return 0
    pid=$(<"$slurmd_pidfile")
    if [[ $pid =~ ^[0-9]+$ ]] && kill -0 "$pid" 2>/dev/null; then
        echo "$pid"
    fi
}

tmp="$(mktemp -d "${TMPDIR:-/tmp}/redlearn-slurm-faults.XXXXXX")"
smk_pid=""
finish() {
    local rc=$?
    local i
    if [[ -n $smk_pid ]] && kill -0 "$smk_pid" 2>/dev/null; then
        # SIGINT: Snakemake scancels its jobs and exits (on SIGTERM it waits for them)
        kill -INT "$smk_pid" 2>/dev/null || true
        for ((i = 0; i < 120; i++)); do
            kill -0 "$smk_pid" 2>/dev/null || break
            sleep 1
        done
        kill -KILL "$smk_pid" 2>/dev/null || true
        wait "$smk_pid" 2>/dev/null || true
    fi
    if [[ $started_slurm == 1 && "${SLURM_KEEP_UP:-0}" != 1 ]]; then
        "$root/tools/slurm_local.sh" down >/dev/null || true
    elif [[ -z $(slurmd_pid) ]]; then
        # the watcher killed slurmd and did not get it back: leave Slurm as it was
        "$root/tools/slurm_local.sh" up >/dev/null || true
    fi
    if [[ $rc -eq 0 && "${KEEP:-0}" != 1 ]]; then
        rm -rf "$tmp"
    else
        echo "slurm_faults: copies kept in $tmp" >&2
    fi
    exit "$rc"
}
trap finish EXIT

slurm_copies "$root" "$tmp" "$bin/python"

# 2. the local reference
t=$SECONDS
(cd "$tmp/local" && "$bin/snakemake" "${targets[@]}" --configfile "$config") >"$tmp/local.log" 2>&1 \
    || { tail -n 40 "$tmp/local.log" >&2; die "local run failed (log: $tmp/local.log)"; }
log "local run (${#targets[@]} targets, $(grep -cE '^(local)?rule ' "$tmp/local.log") jobs): $((SECONDS - t)) s"

# 3. the same subset through Slurm, with faults
# seconds (from squeue's [D-][H:]M:SS) the first srun step of job $1 has run; empty if none runs
step_seconds() {
    squeue -h -s -j "$1" -o '%i %M' 2>/dev/null | awk -v step="$1.0" '
        $1 == step { t = $2; d = 0
            if (index(t, "-")) { split(t, a, "-"); d = a[1]; t = a[2] }
            n = split(t, p, ":"); s = 0
            for (i = 1; i <= n; i++) s = s * 60 + p[i]
            print d * 86400 + s }'
}
# running jobs of run $1 and rule $fault_rule (the plugin's comment is rule_<rule>_wildcards_...)
fault_jobs() {
    squeue -h -t RUNNING --name "$1" -o '%i|%k' 2>/dev/null \
        | awk -F'|' -v r="rule_$fault_rule" '$2 == r || index($2, r "_wildcards_") == 1 { print $1 }'
}
since() { echo "$((SECONDS - t))"; }
# the watcher: prints what it does; 0 when both faults were made
watch_faults() {
    local run_id="" id secs deadline pid state i
    deadline=$((SECONDS + watch_timeout))
    until [[ -n $run_id ]]; do
        kill -0 "$smk_pid" 2>/dev/null || { log "watcher: Snakemake ended before it submitted"; return 1; }
        ((SECONDS < deadline)) || { log "watcher: no SLURM run ID after ${watch_timeout}s"; return 1; }
        sleep 1
        run_id=$(sed -n 's/.*SLURM run ID: \([^ ]*\).*/\1/p' "$tmp/slurm.log" | head -n 1)
    done
    # a. scancel a running job
    while [[ ! -s $tmp/cancelled.id ]]; do
        kill -0 "$smk_pid" 2>/dev/null || { log "watcher: Snakemake ended before a job could be cancelled"; return 1; }
        ((SECONDS < deadline)) || { log "watcher: no $fault_rule job ran ${cancel_after}s"; return 1; }
        for id in $(fault_jobs "$run_id"); do
            secs=$(step_seconds "$id")
            if [[ -n $secs ]] && ((secs >= cancel_after)); then
                scancel "$id"
                echo "$id" >"$tmp/cancelled.id"
                log "[$(since) s] scancel $id ($fault_rule, its step running for ${secs}s)"
                break
            fi
        done
        sleep 0.5
    done
    # b. kill slurmd under another running job and start it again while that job runs
    deadline=$((SECONDS + watch_timeout))
    while [[ ! -s $tmp/restarted.id ]]; do
        kill -0 "$smk_pid" 2>/dev/null || { log "watcher: Snakemake ended before slurmd could be killed"; return 1; }
        ((SECONDS < deadline)) || { log "watcher: no other $fault_rule job to kill slurmd under"; return 1; }
        for id in $(fault_jobs "$run_id"); do
            [[ $id != "$(<"$tmp/cancelled.id")" ]] || continue
            secs=$(step_seconds "$id")
            [[ -n $secs ]] && ((secs >= kill_after && secs <= kill_before)) || continue
            pid=$(slurmd_pid)
            [[ -n $pid ]] || { log "watcher: slurmd does not run"; return 1; }
            kill -KILL "$pid"
            log "[$(since) s] kill -KILL slurmd ($pid) under job $id (its step running for ${secs}s)"
            for ((i = 0; i < 10; i++)); do
                kill -0 "$pid" 2>/dev/null || break
                sleep 0.2
            done
            ! kill -0 "$pid" 2>/dev/null || { log "watcher: slurmd ($pid) survived SIGKILL"; return 1; }
            sleep "$slurmd_down"
            state=$(squeue -h -j "$id" -o %T 2>/dev/null || true)
            log "[$(since) s] slurmd down for ${slurmd_down}s; job $id: ${state:-gone}; starting slurmd"
            /usr/sbin/slurmd -N "$node"
            for ((i = 0; i < 60; i++)); do
                scontrol show slurmd >/dev/null 2>&1 && break
                sleep 0.5
            done
            scontrol show slurmd >/dev/null 2>&1 || { log "watcher: slurmd does not answer after restart"; return 1; }
            state=$(squeue -h -j "$id" -o %T 2>/dev/null || true)
            log "[$(since) s] slurmd $(slurmd_pid) answers; node $(sinfo -h -n "$node" -o %t);" \
                "job $id: ${state:-gone}, step $(step_seconds "$id" || true)s"
            [[ $state == RUNNING ]] || { log "watcher: job $id no longer ran when slurmd was back"; return 1; }
            echo "$id" >"$tmp/restarted.id"
            break
        done
        sleep 0.5
    done
}

t=$SECONDS
slurm_start=$(date +%Y-%m-%dT%H:%M:%S)
: >"$tmp/slurm.log"
(cd "$tmp/slurm" && exec "$bin/snakemake" "${targets[@]}" --workflow-profile profiles/slurm_local \
    --retries "$retries" --slurm-status-command "$status_command" --configfile "$config") \
    >"$tmp/slurm.log" 2>&1 &
smk_pid=$!
watch_rc=0
watch_faults || watch_rc=$?
[[ $watch_rc -eq 0 ]] || { tail -n 40 "$tmp/slurm.log" >&2; die "the faults could not be made (log: $tmp/slurm.log)"; }
# a run that waits for a job Slurm ended (see STATUS_COMMAND above) must not hang the test
while kill -0 "$smk_pid" 2>/dev/null; do
    ((SECONDS - t < run_timeout)) || { tail -n 20 "$tmp/slurm.log" >&2
        die "Snakemake still runs after ${run_timeout}s (log: $tmp/slurm.log; squeue: $(squeue -h | wc -l) jobs)"; }
    sleep 2
done
smk_rc=0
wait "$smk_pid" || smk_rc=$?
smk_pid=""
[[ $smk_rc -eq 0 ]] || { tail -n 40 "$tmp/slurm.log" >&2; die "Slurm run exited $smk_rc (log: $tmp/slurm.log)"; }
log "Slurm run (executor slurm, --retries $retries, status command $status_command) exited 0: $((SECONDS - t)) s"
[[ -n $(slurmd_pid) ]] || die "slurmd does not run after the test"

# 4. sacct: the fault jobs and their retries
run_id=$(sed -n 's/.*SLURM run ID: \([^ ]*\).*/\1/p' "$tmp/slurm.log" | head -n 1)
cancelled=$(<"$tmp/cancelled.id")
restarted=$(<"$tmp/restarted.id")
# "Job 3 has been submitted with SLURM jobid 7 (log: .../slurm_logs/rule_<rule>/<wildcards>/7.log)."
sed -n 's/.*has been submitted with SLURM jobid \([0-9]*\) (log: .*slurm_logs\/\(rule_.*\)\/[0-9]*\.log).*/\1 \2/p' \
    "$tmp/slurm.log" | sort -n >"$tmp/submitted.txt"
sacct -X -n -P --starttime "$slurm_start" --name "$run_id" -o JobIDRaw,State,ExitCode,Elapsed \
    | sort -n >"$tmp/sacct.txt"
log "sacct of run $run_id (job|state|exit code|elapsed|rule/wildcards):"
join -t'|' <(sort -t'|' -k1,1 "$tmp/sacct.txt") <(tr ' ' '|' <"$tmp/submitted.txt" | sort -t'|' -k1,1) \
    | sort -n | sed 's/^/    /'
state_of() { awk -F'|' -v j="$1" '$1 == j { print $2 }' "$tmp/sacct.txt"; }
key_of() { awk -v j="$1" '$1 == j { print $2 }' "$tmp/submitted.txt"; }
# state of the last attempt after job $1 of the same rule and wildcards (empty if none)
later_state() {
    local key last
    key=$(key_of "$1")
    last=$(awk -v k="$key" -v j="$1" '$2 == k && $1 > j { id = $1 } END { print id }' "$tmp/submitted.txt")
    [[ -z $last ]] || echo "$last $(state_of "$last")"
}
[[ $(state_of "$cancelled") == CANCELLED* ]] || die "the cancelled job $cancelled is '$(state_of "$cancelled")' in sacct"
read -r retry retry_state <<<"$(later_state "$cancelled")"
[[ ${retry_state:-} == COMPLETED ]] \
    || die "no later attempt of $(key_of "$cancelled") COMPLETED (last: ${retry:-none} ${retry_state:-})"
log "cancelled job $cancelled: $(state_of "$cancelled"); its retry $retry: COMPLETED"
restarted_state=$(state_of "$restarted")
if [[ $restarted_state == COMPLETED ]]; then
    log "job $restarted under the slurmd restart: COMPLETED (Slurm kept it running)"
else
    read -r retry retry_state <<<"$(later_state "$restarted")"
    [[ ${retry_state:-} == COMPLETED ]] \
        || die "job $restarted under the slurmd restart is '$restarted_state' and no later attempt COMPLETED"
    log "job $restarted under the slurmd restart: $restarted_state; its retry $retry: COMPLETED"
fi
# every rule and wildcards: its last attempt COMPLETED; every attempt is in sacct
missing=$(cut -d' ' -f1 "$tmp/submitted.txt" | sort | comm -23 - <(cut -d'|' -f1 "$tmp/sacct.txt" | sort) | wc -l)
[[ $missing -eq 0 ]] || die "$missing submitted jobs are not in sacct"
not_done=0
while read -r key; do
    last=$(awk -v k="$key" '$2 == k { id = $1 } END { print id }' "$tmp/submitted.txt")
    [[ $(state_of "$last") == COMPLETED ]] || { echo "last attempt of $key: $last $(state_of "$last")" >&2; not_done=$((not_done + 1)); }
done < <(cut -d' ' -f2 "$tmp/submitted.txt" | sort -u)
[[ $not_done -eq 0 ]] || die "$not_done jobs did not complete"
log "sacct: $(wc -l <"$tmp/submitted.txt") Slurm jobs for $(cut -d' ' -f2 "$tmp/submitted.txt" | sort -u | wc -l) Snakemake jobs, the last attempt of each COMPLETED"

# 5. the same files, and the same ledger of the subset's runs
for copy in local slurm; do
    PYTHONPATH="$tmp/$copy/src" "$bin/python" - "$tmp/$copy" "${runs[@]}" <<'EOF' \
        || die "the subset ledger of copy $copy failed"
"""metrics.json, metrics_runs.csv, claims.csv and claims.md of the subset's runs (the claims
of their metrics, each with the models the subset ran), as tests/test_reliability.py does."""
import sys
from pathlib import Path

from redlearn.claims import write_subset_ledger

root, runs = Path(sys.argv[1]), sys.argv[2:]
write_subset_ledger([root / f for f in runs], root / "workflow/config/claims.yaml",
                    root / "ledger_subset")
EOF
    (cd "$tmp/$copy" && find "$res" "data/$profile" "models/$profile" ledger_subset -type f \
        ! -path "$res/benchmarks/*" ! -path "$res/logs/*" ! -name '*.png' ! -name '*.pdf' \
        ! -name 'timing_*.json' | sort) >"$tmp/files.$copy"
done
diff "$tmp/files.local" "$tmp/files.slurm" >&2 || die "the subset's files differ in name"
differ=0
while read -r f; do
    cmp -s "$tmp/local/$f" "$tmp/slurm/$f" || { echo "differs: $f" >&2; differ=$((differ + 1)); }
done <"$tmp/files.local"
n_files=$(wc -l <"$tmp/files.local")
[[ $differ -eq 0 ]] || die "$differ of $n_files files differ between the local and the Slurm run"
rows=$(($(wc -l <"$tmp/local/ledger_subset/claims.csv") - 1))
log "$((n_files - 4)) files of the subset identical between the local and the Slurm run, and its" \
    "ledger (metrics.json, metrics_runs.csv, claims.csv: $rows claim rows, claims.md)"
log "passed in $((SECONDS - t0)) s"
