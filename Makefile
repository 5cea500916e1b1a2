# redlearn: make reproduce [PROFILE=quick] | make test | make lint | make venv | make clean
SHELL := bash
.SHELLFLAGS := -eu -o pipefail -c
.DEFAULT_GOAL := reproduce

PROFILE ?= full
PYTHON ?= python3.11
VENV := .venv
STAMP := $(VENV)/.stamp
BIN := $(VENV)/bin
RESULTS = $(shell $(BIN)/python -c "from redlearn.paths import results_path; \
	print(results_path('.', '$(PROFILE)'))")

.PHONY: reproduce test unit e2e test-slurm venv lint clean

# The venv is (re)installed when missing or older than pyproject.toml.
$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --upgrade pip
	$(BIN)/python -m pip install -e ".[dev]"
	touch $(STAMP)

# JupyterLab for the reader notebooks: installed by `make reproduce`, not needed by `make test`.
NB_STAMP := $(VENV)/.stamp-notebooks
$(NB_STAMP): $(STAMP)
	$(BIN)/python -m pip install -e ".[dev,notebooks]"
	touch $(NB_STAMP)

venv: $(STAMP)

## reproduce: run the pipeline of PROFILE (cores from profiles/default), then its report.
reproduce: $(NB_STAMP)
	$(BIN)/python -m redlearn.locks   # a killed run's stale lock is removed; a live run's kept
	@# corrupted data or models (not what their job wrote, redlearn.integrity): removed, regenerated
	repaired="$$($(BIN)/python -m redlearn.integrity --profile $(PROFILE))" && \
	$(BIN)/python -m redlearn.warm $(BIN)/snakemake $${repaired:+all $$repaired} \
		--configfile workflow/config/$(PROFILE).yaml
	$(BIN)/snakemake --configfile workflow/config/$(PROFILE).yaml --report $(RESULTS)/report.html
	@echo "report: $(RESULTS)/report.html   ledger: $(RESULTS)/claims.md"
	@echo "notebooks: $(BIN)/jupyter lab notebooks/"

## test: unit tests, then the quick profile end to end in a copy of the tree, then the gate.
test: unit
	tools/e2e.sh quick

unit: $(STAMP)
	@xdist=$$($(BIN)/python -c "import xdist" 2>/dev/null && echo "-n auto" || true); \
	rc=0; $(BIN)/python -m pytest $$xdist --durations=10 tests/ || rc=$$?; \
	if [ $$rc -eq 5 ]; then echo "make test: pytest collected no tests" >&2; fi; \
	exit $$rc

e2e: $(STAMP)
	tools/e2e.sh quick

## test-slurm: the quick profile's chapter 4 jobs through a local single-node Slurm (root,
## Debian's slurm-wlm; not part of `test`): tools/slurm_test.sh, which starts tools/slurm_local.sh;
## then tools/slurm_faults.sh: a job scancelled and slurmd killed under a running job, the retries
## complete the run, byte-identical to a local run. First, the tests that need root (a full
## tmpfs under a job and under the ledger, tests/test_faults.py).
test-slurm: $(STAMP)
	$(BIN)/python -c "import snakemake_executor_plugin_slurm" 2>/dev/null \
		|| $(BIN)/python -m pip install -e ".[dev,slurm]"
	REDLEARN_ROOT_TESTS=1 $(BIN)/python -m pytest -q tests/test_faults.py -k tmpfs -rs
	tools/slurm_test.sh
	tools/slurm_faults.sh

lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/python tools/check_notebooks.py   # notebooks/*.py and their .ipynb agree

clean:
	rm -rf results .snakemake .pytest_cache .ruff_cache
	find . -path ./$(VENV) -prune -o -name __pycache__ -type d -prune -exec rm -rf {} +
