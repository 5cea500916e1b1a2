#!/usr/bin/env bash
# Run one profile end to end in a temporary copy of the working tree, build its report, then
# `redlearn check`.
#   tools/e2e.sh [PROFILE]          (default: quick; KEEP=1 keeps the copy)
# The copy leaves out .venv, results, models, data, .snakemake and .git, so no result is reused; it
# runs with this tree's venv and its editable redlearn (so numba's compiled kernels are reused).
set -euo pipefail

profile="${1:-quick}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$root/.venv/bin"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/redlearn-e2e.XXXXXX")"

finish() {
    local rc=$?
    if [[ $rc -eq 0 && "${KEEP:-0}" != 1 ]]; then
        rm -rf "$tmp"
    else
        echo "e2e: copy kept in $tmp" >&2
    fi
    exit "$rc"
}
trap finish EXIT

# shellcheck source=tools/tree_archive.sh
source "$root/tools/tree_archive.sh"
tree_archive "$root" | tar -C "$tmp" -x

cd "$tmp"
# redlearn is imported from the venv (this tree's editable install): its numba caches are reused
echo "e2e: profile $profile in $tmp"
# the jobs start warm: redlearn.warm runs Snakemake with a server that has imported the libraries
"$bin/python" -m redlearn.warm "$bin/snakemake" --configfile "workflow/config/$profile.yaml"
"$bin/redlearn" report --profile "$profile" --root "$tmp"
"$bin/redlearn" check --profile "$profile" --root "$tmp"
# no job above its rule's mem_mb or runtime in workflow/resources.yaml (the jobs ran warm: their
# benchmarks' memory is the waiting process's, so this checks their wall time)
"$bin/redlearn" resources --check --profile "$profile" --root "$tmp"
