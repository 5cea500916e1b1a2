# Sourced by tools/slurm_test.sh and tools/slurm_faults.sh, which define root, bin, log and die:
# what both Slurm tests do before their runs.
# shellcheck source=tools/tree_archive.sh
source "$root/tools/tree_archive.sh"

# slurm_up: needs root and the Slurm executor plugin; starts the local single-node Slurm
# (tools/slurm_local.sh) and sets started_slurm=1 if it was not answering (the caller's exit
# trap stops it again)
slurm_up() {
    [[ $(id -u) -eq 0 ]] || die "needs root (it starts munge, MariaDB and the Slurm daemons)"
    "$bin/python" -c "import snakemake_executor_plugin_slurm" 2>/dev/null \
        || die "snakemake-executor-plugin-slurm missing: $bin/pip install -e '$root[slurm]'"
    started_slurm=0
    if ! scontrol ping >/dev/null 2>&1; then
        started_slurm=1
    fi
    "$root/tools/slurm_local.sh" up
}

# slurm_copies ROOT DEST PYTHON: two_copies, then both runs and their Slurm jobs (sbatch
# --export=ALL) import redlearn from the snapshot DEST/local/src, not from the venv's editable
# install of ROOT/src (they share its numba cache); dies if a Slurm job, run with PYTHON, would
# import it from elsewhere
slurm_copies() {
    two_copies "$1" "$2"
    export PYTHONPATH="$2/local/src"
    local where
    where=$(srun -A redlearn -p debug -n1 "$3" -c "import redlearn; print(redlearn.__file__)")
    [[ $where == "$2/local/src/"* ]] || die "a Slurm job imports redlearn from $where"
    log "tree copied to $2/{local,slurm}; Slurm jobs import redlearn from $where"
}
