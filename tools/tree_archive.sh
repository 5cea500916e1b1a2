# Sourced by tools/e2e.sh and tools/slurm_common.sh (the Slurm tests): the working tree as a tar
# stream, without what a run makes or reuses (venv, results, models, data, Snakemake's state, git,
# caches).
#   tree_archive ROOT > tree.tar
tree_archive() {
    tar -C "$1" -c \
        --exclude=./.venv --exclude=./results --exclude=./models --exclude=./data \
        --exclude=./.snakemake --exclude=./.git \
        --exclude='__pycache__' --exclude=./.pytest_cache --exclude=./.ruff_cache .
}

# two_copies ROOT DEST: one snapshot of ROOT extracted twice, into DEST/local and DEST/slurm (the
# Slurm tests' two runs: edits to the working tree during a test cannot make them differ)
two_copies() {
    tree_archive "$1" >"$2/tree.tar"
    mkdir "$2/local" "$2/slurm"
    tar -C "$2/local" -xf "$2/tree.tar"
    tar -C "$2/slurm" -xf "$2/tree.tar"
}
