#!/usr/bin/env python
"""Check that each reader notebook's percent script and its .ipynb pair agree (``make lint``).

    .venv/bin/python tools/check_notebooks.py [FOLDER]   # default: notebooks/

The source of a notebook is ``notebooks/<name>.py`` (jupytext percent format); the committed
``<name>.ipynb`` is its pair, which papermill executes. A pair agrees when the script read by
jupytext gives the notebook's cells (type, source, metadata such as the ``parameters`` tag) in
order, and the .ipynb holds no outputs. Editing one file only, or committing an executed
notebook, fails; ``jupytext --sync notebooks/*.py`` (after editing the script) or
``jupytext --sync notebooks/*.ipynb`` (after editing in Jupyter; then ``jupyter nbconvert
--clear-output --inplace notebooks/*.ipynb``) fixes it.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import jupytext
import nbformat

ROOT = Path(__file__).resolve().parents[1]


def _cells(nb: nbformat.NotebookNode) -> list[tuple[str, str, dict]]:
    return [(c.cell_type, c.source, dict(c.metadata)) for c in nb.cells]


def check_pair(script: Path) -> list[str]:
    """Problems of one pair (empty if the script and its .ipynb agree)."""
    notebook = script.with_suffix(".ipynb")
    if not notebook.is_file():
        return [f"{script.name}: no paired {notebook.name}"]
    expected = _cells(jupytext.read(script))
    committed = nbformat.read(notebook, as_version=4)
    problems = []
    actual = _cells(committed)
    if actual != expected:
        pairs = zip(actual, expected, strict=False)
        where = next((i for i, (a, e) in enumerate(pairs) if a != e),
                     min(len(actual), len(expected)))
        problems.append(f"{notebook.name} differs from {script.name} from cell {where} "
                        f"({len(actual)} cells against {len(expected)})")
    executed = [i for i, c in enumerate(committed.cells) if c.cell_type == "code"
                and (c.get("outputs") or c.get("execution_count") is not None)]
    if executed:
        problems.append(f"{notebook.name}: cells {executed} hold outputs (clear them: "
                        f"jupyter nbconvert --clear-output --inplace {notebook})")
    return problems


def check(folder: Path) -> list[str]:
    """Problems of every pair in ``folder`` (a notebook without a script is one)."""
    scripts = sorted(folder.glob("*.py"))
    problems = [p for script in scripts for p in check_pair(script)]
    for notebook in sorted(folder.glob("*.ipynb")):
        if not notebook.with_suffix(".py").is_file():
            problems.append(f"{notebook.name}: no percent script {notebook.stem}.py")
    if not scripts:
        problems.append(f"no notebook scripts in {folder}")
    return problems


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("folder", nargs="?", type=Path, default=ROOT / "notebooks")
    problems = check(parser.parse_args(argv).folder)
    for p in problems:
        print(p, file=sys.stderr)
    if problems:
        print("fix: jupytext --sync notebooks/*.py (the script edited) or notebooks/*.ipynb "
              "(the notebook edited), outputs cleared", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
