"""Reader notebooks: generated from build_notebooks.py, parameterised, and runnable."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest
from pipeline_fakes import ALL_PASS, make_project

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOK = ROOT / "notebooks" / "ch4_task_combination.ipynb"


def test_notebook_matches_its_generator() -> None:
    proc = subprocess.run([sys.executable, str(ROOT / "notebooks" / "build_notebooks.py"),
                           "--check"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr


def test_first_code_cell_is_parameters() -> None:
    nb = nbformat.read(NOTEBOOK, as_version=4)
    first = next(c for c in nb.cells if c.cell_type == "code")
    assert first.metadata.get("tags") == ["parameters"]
    assert 'PROFILE = None' in first.source and "RESULTS = None" in first.source
    assert all(not c.get("outputs") for c in nb.cells if c.cell_type == "code")


def test_notebook_runs_on_results_in_the_documented_format(tmp_path: Path) -> None:
    (tmp_path / "project").mkdir()
    project = make_project(tmp_path / "project", ALL_PASS, {})
    (project / "notebooks").mkdir()
    out = tmp_path / "out.ipynb"
    # Standalone use: RESULTS left None, found from the cwd (a folder below the root).
    proc = subprocess.run(
        [sys.executable, "-m", "papermill", str(NOTEBOOK), str(out), "-k", "python3",
         "-p", "PROFILE", "quick"],
        cwd=project / "notebooks", capture_output=True, text=True, timeout=600,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    nb = nbformat.read(out, as_version=4)
    images = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs
              if "image/png" in o.get("data", {})]
    assert len(images) >= 5 + 3  # the five pipeline figures and three re-plots
    text = "".join(o.get("text", "") for c in nb.cells if c.cell_type == "code"
                   for o in c.outputs)
    assert str(project / "results" / "quick") in text


@pytest.mark.parametrize("name, figure", [("ch5_icub.ipynb", "fig5_init.png"),
                                          ("ch6_dynamics.ipynb", "fig6_1.png")])
def test_chapter_notebook_is_parameterised_and_says_what_is_missing(tmp_path: Path, name: str,
                                                                    figure: str) -> None:
    """On a project whose chapter 5 or 6 stages have not run, the notebook still runs and
    names each missing output instead of failing."""
    notebook = ROOT / "notebooks" / name
    nb = nbformat.read(notebook, as_version=4)
    first = next(c for c in nb.cells if c.cell_type == "code")
    assert first.metadata.get("tags") == ["parameters"] and 'PROFILE = None' in first.source
    (tmp_path / "project").mkdir()
    project = make_project(tmp_path / "project", ALL_PASS, {})
    (project / "notebooks").mkdir()
    out = tmp_path / "out.ipynb"
    proc = subprocess.run(
        [sys.executable, "-m", "papermill", str(notebook), str(out), "-k", "python3",
         "-p", "PROFILE", "quick"],
        cwd=project / "notebooks", capture_output=True, text=True, timeout=600,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    text = "".join(o.get("text", "") for c in nbformat.read(out, as_version=4).cells
                   if c.cell_type == "code" for o in c.outputs)
    assert "missing:" in text and figure in text


@pytest.mark.parametrize("finished, expected", [([], "quick"), (["quick"], "quick"),
                                                (["quick", "full"], "full")])
def test_first_cells_find_the_results_or_say_what_to_run(tmp_path: Path, capsys,
                                                          finished: list[str],
                                                          expected: str) -> None:
    """PROFILE = None takes the full run if it has finished, else the quick one; with no
    finished run the cell says which command makes one."""
    sys.path.insert(0, str(ROOT / "notebooks"))
    try:
        from build_notebooks import FIND_RESULTS
    finally:
        sys.path.pop(0)
    (tmp_path / "Snakefile").write_text("")
    for profile in finished:
        (tmp_path / "results" / profile).mkdir(parents=True)
        (tmp_path / "results" / profile / "claims.csv").write_text("claim_id\n")
    (tmp_path / "notebooks").mkdir()
    scope = {"Path": Path, "PROFILE": None, "RESULTS": None}
    here = os.getcwd()
    os.chdir(tmp_path / "notebooks")
    try:
        exec(FIND_RESULTS, scope)
    finally:
        os.chdir(here)
    assert scope["PROFILE"] == expected
    assert scope["RESULTS"] == tmp_path / "results" / expected
    said = capsys.readouterr().out
    if finished:
        assert said == ""
    else:
        assert "make reproduce PROFILE=quick" in said and str(tmp_path) in said
