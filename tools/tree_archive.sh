# Sourced by tools/e2e.sh and tools/slurm_test.sh: the working tree as a tar stream, without
# what a run makes or reuses (venv, results, models, data, Snakemake's state, git, caches).
#   tree_archive ROOT > tree.tar
tree_archive() {
    tar -C "$1" -c \
        --exclude=./.venv --exclude=./results --exclude=./models --exclude=./data \
        --exclude=./.snakemake --exclude=./.git \
        --exclude='__pycache__' --exclude=./.pytest_cache --exclude=./.ruff_cache .
}
