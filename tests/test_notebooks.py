"""Reader notebooks: percent scripts paired with their .ipynb, parameterised, and runnable."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import nbformat
import pandas as pd
import pytest
from pipeline_fakes import ALL_PASS, make_project

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = ROOT / "notebooks"
NOTEBOOK = NOTEBOOKS / "ch4_task_combination.ipynb"
NAMES = ["ch4_task_combination", "ch5_icub", "ch6_dynamics", "ch7_scaling"]
#: the line the ledger-recomputation cell prints when its number equals the ledger's
MATCH = "matches the ledger"

sys.path.insert(0, str(ROOT / "tools"))
from check_notebooks import check  # noqa: E402

sys.path.pop(0)


def _run(notebook: Path, out: Path, cwd: Path, *params: str) -> subprocess.CompletedProcess:
    """Execute ``notebook`` with papermill (PROFILE quick and ``params``) from ``cwd``."""
    args = [sys.executable, "-m", "papermill", str(notebook), str(out), "-k", "python3",
            "-p", "PROFILE", "quick"]
    for i in range(0, len(params), 2):
        args += ["-p", params[i], params[i + 1]]
    return subprocess.run(args, cwd=cwd, capture_output=True, text=True, timeout=600)


def _text(out: Path) -> str:
    return "".join(o.get("text", "") for c in nbformat.read(out, as_version=4).cells
                   if c.cell_type == "code" for o in c.outputs)


def _fake_project(tmp_path: Path) -> Path:
    (tmp_path / "project").mkdir()
    project = make_project(tmp_path / "project", ALL_PASS, {})
    (project / "notebooks").mkdir()
    return project


def test_scripts_and_notebooks_are_in_sync() -> None:
    assert sorted(p.stem for p in NOTEBOOKS.glob("*.py")) == NAMES
    assert check(NOTEBOOKS) == []


def _edit_script(folder: Path) -> None:
    script = folder / "ch5_icub.py"
    script.write_text(script.read_text().replace("PROFILE = None", "PROFILE = 'full'", 1))


def _edit_notebook(folder: Path) -> None:
    path = folder / "ch6_dynamics.ipynb"
    nb = nbformat.read(path, as_version=4)
    nb.cells[-1].source += "\nprint('edited in Jupyter only')"
    nbformat.write(nb, path)


def _add_cell_to_script(folder: Path) -> None:
    script = folder / "ch4_task_combination.py"
    script.write_text(script.read_text() + "\n# %%\nprint('a new cell')\n")


def _keep_outputs(folder: Path) -> None:
    path = folder / "ch4_task_combination.ipynb"
    nb = nbformat.read(path, as_version=4)
    cell = next(c for c in nb.cells if c.cell_type == "code")
    cell.outputs = [nbformat.v4.new_output("stream", text="executed\n")]
    nbformat.write(nb, path)


def _notebook_without_script(folder: Path) -> None:
    shutil.copy(folder / "ch5_icub.ipynb", folder / "extra.ipynb")


@pytest.mark.parametrize("edit", [_edit_script, _edit_notebook, _add_cell_to_script,
                                  _keep_outputs, _notebook_without_script])
def test_sync_check_fails_when_one_side_only_is_edited(tmp_path: Path, edit) -> None:
    folder = tmp_path / "notebooks"
    folder.mkdir()
    for name in NAMES:
        for ext in (".py", ".ipynb"):
            shutil.copy(NOTEBOOKS / f"{name}{ext}", folder)
    assert check(folder) == []
    edit(folder)
    assert check(folder) != []
    proc = subprocess.run([sys.executable, str(ROOT / "tools" / "check_notebooks.py"),
                           str(folder)], capture_output=True, text=True)
    assert proc.returncode == 1 and "jupytext --sync" in proc.stderr


@pytest.mark.parametrize("name", NAMES)
def test_first_code_cell_is_parameters(name: str) -> None:
    nb = nbformat.read(NOTEBOOKS / f"{name}.ipynb", as_version=4)
    first = next(c for c in nb.cells if c.cell_type == "code")
    assert first.metadata.get("tags") == ["parameters"]
    assert "PROFILE = None" in first.source and "RESULTS = None" in first.source
    assert "SEED = 0" in first.source
    assert all(not c.get("outputs") for c in nb.cells if c.cell_type == "code")
    # the experiments package is being reorganised: notebooks read the files instead
    assert not any("redlearn.experiments" in c.source for c in nb.cells)


def test_notebook_runs_on_results_in_the_documented_format(tmp_path: Path) -> None:
    project = _fake_project(tmp_path)
    out = tmp_path / "out.ipynb"
    # Standalone use: RESULTS left None, found from the cwd (a folder below the root).
    proc = _run(NOTEBOOK, out, project / "notebooks")
    assert proc.returncode == 0, proc.stderr[-3000:]
    nb = nbformat.read(out, as_version=4)
    images = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs
              if "image/png" in o.get("data", {})]
    # the five pipeline figures, three re-plots, the seed's time series and the learners'
    # side by side (one model in the fake project)
    assert len(images) >= 5 + 3 + 2
    text = _text(out)
    assert str(project / "results" / "quick") in text
    assert MATCH in text  # the fake project's ledger, recomputed from its metrics_runs.csv


def test_ledger_recomputation_really_compares(tmp_path: Path) -> None:
    """The cell that recomputes a ledger number fails when the ledger disagrees with the runs."""
    project = _fake_project(tmp_path)
    claims = project / "results" / "quick" / "claims.csv"
    ledger = pd.read_csv(claims)
    row = (ledger.claim_id == "ch4.over.task1_err_after_1s") & (ledger.model == "analytic")
    assert row.sum() == 1
    ledger.loc[row, "reproduced_mean"] *= 1.5
    ledger.to_csv(claims, index=False, float_format="%.17g")
    out = tmp_path / "out.ipynb"
    proc = _run(NOTEBOOK, out, project / "notebooks")
    assert proc.returncode != 0
    assert "AssertionError" in proc.stderr and "ch4.over.task1_err_after_1s" in proc.stderr


@pytest.mark.parametrize("name", NAMES)
def test_recomputed_ledger_number_matches_on_the_quick_run(tmp_path: Path, name: str) -> None:
    """On this checkout's quick results (or those of $REDLEARN_NOTEBOOK_RESULTS; skipped before
    `make reproduce PROFILE=quick`), each notebook runs clean and prints that its recomputed
    ledger number equals the ledger's."""
    results = Path(os.environ.get("REDLEARN_NOTEBOOK_RESULTS", ROOT / "results" / "quick"))
    if not (results / "claims.csv").is_file():
        pytest.skip(f"no finished quick run in {results}")
    if not (results / name[:3]).is_dir():
        pytest.skip(f"no {name[:3]} results in {results}")
    out = tmp_path / "out.ipynb"
    proc = _run(NOTEBOOKS / f"{name}.ipynb", out, ROOT, "RESULTS", str(results))
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert MATCH in _text(out)


@pytest.mark.parametrize("name, figure", [("ch5_icub.ipynb", "fig5_init.png"),
                                          ("ch6_dynamics.ipynb", "fig6_1.png"),
                                          ("ch7_scaling.ipynb", "scaling.png")])
def test_chapter_notebook_is_parameterised_and_says_what_is_missing(tmp_path: Path, name: str,
                                                                    figure: str) -> None:
    """On a project whose chapter 5, 6 or 7 stages have not run, the notebook still runs and
    names each missing output instead of failing."""
    notebook = NOTEBOOKS / name
    nb = nbformat.read(notebook, as_version=4)
    first = next(c for c in nb.cells if c.cell_type == "code")
    assert first.metadata.get("tags") == ["parameters"] and 'PROFILE = None' in first.source
    project = _fake_project(tmp_path)
    out = tmp_path / "out.ipynb"
    proc = _run(notebook, out, project / "notebooks")
    assert proc.returncode == 0, proc.stderr[-3000:]
    text = _text(out)
    assert "missing:" in text and figure in text


def _find_results_cell(name: str) -> str:
    """The cell of a notebook that finds the project and results/<PROFILE>/."""
    nb = nbformat.read(NOTEBOOKS / f"{name}.ipynb", as_version=4)
    cells = [c.source for c in nb.cells if "def project_root(" in c.source]
    assert len(cells) == 1
    return cells[0]


def test_every_notebook_finds_the_results_alike() -> None:
    assert len({_find_results_cell(name) for name in NAMES}) == 1


def test_every_notebook_recomputes_the_ledger_alike() -> None:
    """The cell that loads metrics_runs.csv and recomputes a ledger row is one text, but for
    its chapter number."""
    cells = set()
    for i, name in enumerate(NAMES, start=4):
        nb = nbformat.read(NOTEBOOKS / f"{name}.ipynb", as_version=4)
        found = [c.source for c in nb.cells if "def check_ledger_row(" in c.source]
        assert len(found) == 1 and f"CHAPTER = {i}\n" in found[0]
        cells.add(found[0].replace(f"CHAPTER = {i}\n", "CHAPTER = ?\n"))
    assert len(cells) == 1


@pytest.mark.parametrize("finished, expected", [([], "quick"), (["quick"], "quick"),
                                                (["quick", "full"], "full")])
def test_first_cells_find_the_results_or_say_what_to_run(tmp_path: Path, capsys,
                                                          finished: list[str],
                                                          expected: str) -> None:
    """PROFILE = None takes the full run if it has finished, else the quick one; with no
    finished run the cell says which command makes one."""
    (tmp_path / "Snakefile").write_text("")
    for profile in finished:
        (tmp_path / "results" / profile).mkdir(parents=True)
        (tmp_path / "results" / profile / "claims.csv").write_text("claim_id\n")
    (tmp_path / "notebooks").mkdir()
    scope = {"Path": Path, "PROFILE": None, "RESULTS": None}
    here = os.getcwd()
    os.chdir(tmp_path / "notebooks")
    try:
        exec(_find_results_cell(NAMES[0]), scope)
    finally:
        os.chdir(here)
    assert scope["PROFILE"] == expected
    assert scope["RESULTS"] == tmp_path / "results" / expected
    said = capsys.readouterr().out
    if finished:
        assert said == ""
    else:
        assert "make reproduce PROFILE=quick" in said and str(tmp_path) in said
