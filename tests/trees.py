"""Copies of the project for the tests that run Snakemake or ``redlearn run`` in a tree of
their own (so that the working tree's results, models and data are never touched)."""

from __future__ import annotations

import shutil
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: what a copy leaves out: outputs, caches, the venv (the package is its editable install)
SKIP = frozenset({".venv", ".git", "results", "models", "data", ".snakemake", "__pycache__",
                  ".pytest_cache", ".ruff_cache", "reference"})


def copy_tree(dest: Path, skip: frozenset[str] | set[str] = SKIP) -> Path:
    """The project without the folders of ``skip``, at ``dest``."""
    shutil.copytree(ROOT, dest, ignore=lambda d, names: [n for n in names if n in skip])
    return dest


def copy_project(dest: Path) -> Path:
    """Only what Snakemake reads (the Snakefile, workflow, profiles, notebooks), into ``dest``."""
    for name in ("Snakefile", "workflow", "profiles", "notebooks"):
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, dest / name, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy2(src, dest / name)
    return dest
