#!/usr/bin/env bash
# The quick profile through a real Slurm (`make test-slurm`): its chapter 4 jobs go through sbatch
# on the local single-node Slurm of tools/slurm_local.sh, and their results must be the ones of a
# local run of the same code.
#   tools/slurm_test.sh   (root; LEDGER=1 also builds and compares the whole ledger; KEEP=1 keeps
#                          the copies; SLURM_KEEP_UP=1 leaves Slurm up if this script started it)
# Steps, in temporary copies of the working tree made like tools/e2e.sh's (no .venv, results,
# models, data, .snakemake, .git):
#   1. tools/slurm_local.sh up (munge, MariaDB, slurmdbd, slurmctld, slurmd)
#   2. reference: `ch4` of the quick profile locally (profiles/default), in copy local/
#   3. Slurm: `ch4` with --workflow-profile profiles/slurm_local (every chapter 4 job an sbatch
#      job), in copy slurm/
#   4. sacct: every job Snakemake submitted is in Slurm's accounting and COMPLETED
#   5. every file of results/quick/ch4 (but the figures' PNG and PDF: all per-run metrics.json,
#      the ledger's chapter 4 inputs) byte-identical between the two copies
# With LEDGER=1, both copies then build the ledger (`claims`, chapters 5 and 6 locally) and
# claims.csv and metrics_runs.csv must be byte-identical too. On 2 cores shared with other work
# it took 13 min locally + 36 min through Slurm (~100 jobs, each starts Snakemake twice: in the
# batch script and in its srun step); LEDGER=1 adds chapters 5 and 6 twice.
# Exits non-zero on any failure or difference. Brings Slurm down at the end if it started it.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$root/.venv/bin"
profile=quick
config="workflow/config/$profile.yaml"
ledger="${LEDGER:-0}"
t0=$SECONDS

log() { echo "slurm_test: $*"; }
die() { echo "slurm_test: FAIL: $*" >&2; exit 1; }

# shellcheck source=tools/slurm_common.sh
source "$root/tools/slurm_common.sh"
slurm_up

tmp="$(mktemp -d "${TMPDIR:-/tmp}/redlearn-slurm.XXXXXX")"
finish() {
    local rc=$?
    if [[ $rc -eq 0 && "${KEEP:-0}" != 1 ]]; then
        rm -rf "$tmp"
    else
        echo "slurm_test: copies kept in $tmp" >&2
    fi
    if [[ $started_slurm == 1 && "${SLURM_KEEP_UP:-0}" != 1 ]]; then
        "$root/tools/slurm_local.sh" down || true
    fi
    exit "$rc"
}
trap finish EXIT

# One snapshot of the tree for both runs, so that edits to the working tree during the test
# cannot make them differ.
slurm_copies "$root" "$tmp" "$bin/python"

# 2. the local reference
t=$SECONDS
(cd "$tmp/local" && "$bin/snakemake" ch4 --configfile "$config") >"$tmp/local.log" 2>&1 \
    || { tail -n 40 "$tmp/local.log" >&2; die "local run failed (log: $tmp/local.log)"; }
log "local run (ch4): $((SECONDS - t)) s"

# 3. chapter 4 through Slurm
t=$SECONDS
slurm_start=$(date +%Y-%m-%dT%H:%M:%S)
(cd "$tmp/slurm" && "$bin/snakemake" ch4 --workflow-profile profiles/slurm_local \
    --configfile "$config") >"$tmp/slurm.log" 2>&1 \
    || { tail -n 40 "$tmp/slurm.log" >&2; die "Slurm run failed (log: $tmp/slurm.log)"; }
log "Slurm run (ch4, executor slurm): $((SECONDS - t)) s"

# 4. what Snakemake submitted against Slurm's accounting
run_id=$(sed -n 's/.*SLURM run ID: \([^ ]*\).*/\1/p' "$tmp/slurm.log" | head -n 1)
[[ -n $run_id ]] || die "no 'SLURM run ID' in $tmp/slurm.log"
# "Job 49 has been submitted with SLURM jobid 2 (log: .../slurm_logs/rule_<rule>/...)."
sed -n 's/.*has been submitted with SLURM jobid \([0-9]*\) (log: .*slurm_logs\/rule_\([^/]*\)\/.*/\1 \2/p' \
    "$tmp/slurm.log" | sort -n >"$tmp/submitted.txt"
submitted=$(wc -l <"$tmp/submitted.txt")
[[ $submitted -gt 0 ]] || die "Snakemake submitted no job to Slurm"
non_ch4=$(awk '$2 !~ /^ch4/' "$tmp/submitted.txt" | wc -l)
[[ $non_ch4 -eq 0 ]] || die "$non_ch4 submitted jobs are not chapter 4 jobs"
sacct -X -n -P --starttime "$slurm_start" --name "$run_id" -o JobIDRaw,State,Account,Partition \
    | sort -n >"$tmp/sacct.txt"
completed=$(awk -F'|' '$2 == "COMPLETED" && $3 == "redlearn" && $4 == "debug"' "$tmp/sacct.txt" | wc -l)
in_sacct=$(wc -l <"$tmp/sacct.txt")
missing=$(cut -d' ' -f1 "$tmp/submitted.txt" | sort | comm -23 - <(cut -d'|' -f1 "$tmp/sacct.txt" | sort) | wc -l)
log "sacct: $completed of $in_sacct jobs of run $run_id COMPLETED (account redlearn, partition debug);" \
    "Snakemake submitted $submitted ($(cut -d' ' -f2 "$tmp/submitted.txt" | sort -u | wc -l) ch4 rules)"
[[ $missing -eq 0 ]] || die "$missing submitted jobs are not in sacct"
[[ $completed -eq $submitted && $in_sacct -eq $submitted ]] \
    || { cat "$tmp/sacct.txt" >&2; die "not every Slurm job COMPLETED"; }

# 5. the same results: chapter 4's files (and with LEDGER=1 the ledger)
res=results/$profile
compare=()
if [[ $ledger == 1 ]]; then
    for copy in local slurm; do
        t=$SECONDS
        (cd "$tmp/$copy" && "$bin/snakemake" claims --configfile "$config") \
            >"$tmp/${copy}_claims.log" 2>&1 \
            || { tail -n 40 "$tmp/${copy}_claims.log" >&2; die "ledger of copy $copy failed"; }
        log "ledger of copy $copy (claims, local): $((SECONDS - t)) s"
    done
    compare=(claims.csv metrics_runs.csv)
fi
(cd "$tmp/local/$res" && find ch4 -type f ! -name '*.png' ! -name '*.pdf' | sort) >"$tmp/files.local"
(cd "$tmp/slurm/$res" && find ch4 -type f ! -name '*.png' ! -name '*.pdf' | sort) >"$tmp/files.slurm"
diff "$tmp/files.local" "$tmp/files.slurm" >&2 || die "chapter 4 files differ in name"
differ=0
while read -r f; do
    cmp -s "$tmp/local/$res/$f" "$tmp/slurm/$res/$f" || { echo "differs: $res/$f" >&2; differ=$((differ + 1)); }
done < <(if ((${#compare[@]})); then printf '%s\n' "${compare[@]}"; fi; cat "$tmp/files.local")
n_ch4=$(wc -l <"$tmp/files.local")
n_metrics=$(grep -c 'metrics[^/]*\.json$' "$tmp/files.local" || true)
compared=$((n_ch4 + ${#compare[@]}))
[[ $differ -eq 0 ]] || die "$differ of $compared files differ between the local and the Slurm run"
log "chapter 4: $n_ch4 files identical ($n_metrics metrics json) between the local and the Slurm run"
if [[ $ledger == 1 ]]; then
    rows=$(($(wc -l <"$tmp/local/$res/claims.csv") - 1))
    ch4_rows=$(grep -c '^ch4\.' "$tmp/local/$res/claims.csv" || true)
    log "ledger: claims.csv identical ($rows claims, $ch4_rows of chapter 4), metrics_runs.csv identical"
fi
log "passed in $((SECONDS - t0)) s"
