"""The package's architecture: one package per chapter under ``redlearn.experiments``, and no
chapter importing another (what they share is in ``experiments.common``)."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

EXPERIMENTS = Path(__file__).resolve().parents[1] / "src" / "redlearn" / "experiments"
CHAPTERS = sorted(p.name for p in EXPERIMENTS.iterdir() if p.is_dir() and p.name.startswith("ch"))


def package_of(path: Path) -> str:
    return ".".join(path.relative_to(EXPERIMENTS.parents[1]).with_suffix("").parts[:-1])


def imported_modules(source: str, package: str) -> set[str]:
    """Every module an ``import`` or ``from ... import`` of ``source`` names (absolute, or
    relative resolved against ``package``), at any depth (function-level ones too)."""
    names: set[str] = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                parts = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join(parts + ([base] if base else []))
            names.add(base)
            names.update(f"{base}.{a.name}" for a in node.names)
    return names


def chapter_of(module: str) -> str | None:
    parts = module.split(".")
    if parts[:2] == ["redlearn", "experiments"] and len(parts) > 2:
        return parts[2]
    return None


def test_the_chapters_are_packages() -> None:
    assert CHAPTERS == ["ch4", "ch5", "ch6", "ch7"]
    flat = [p.name for p in EXPERIMENTS.glob("*.py") if p.name != "__init__.py"]
    assert flat == [], f"modules outside a chapter package: {flat}"


@pytest.mark.parametrize("package", CHAPTERS + ["common"])
def test_no_chapter_imports_another(package: str) -> None:
    allowed = {package, "common"} if package != "common" else {"common"}
    offenders = {}
    for path in sorted((EXPERIMENTS / package).rglob("*.py")):
        bad = sorted(m for m in imported_modules(path.read_text(), package_of(path))
                     if chapter_of(m) not in (None, *allowed))
        if bad:
            offenders[path.name] = bad
    assert not offenders, f"{package} imports another chapter: {offenders}"


def test_the_import_check_sees_a_cross_chapter_import() -> None:
    """The check above can fail: chapter 4 imported from chapter 6, absolutely in a function
    body or relatively, is seen as chapter 4."""
    src = ("def f():\n    from redlearn.experiments.ch4 import lwpr\n    return lwpr\n"
           "from ..ch4.cases import run_full\n")
    mods = imported_modules(src, "redlearn.experiments.ch6")
    assert "redlearn.experiments.ch4.lwpr" in mods
    assert "redlearn.experiments.ch4.cases.run_full" in mods
    assert {chapter_of(m) for m in mods} == {"ch4"}


#: what the summary and figure jobs import (workflow/scripts/*_summary.py, *_figure(s).py, ...)
FIGURE_MODULES = [
    f"redlearn.experiments.{m}" for m in (
        "ch4.compare_figures", "ch4.lwpr_figures", "ch4.xcsf_figures", "ch5.board_figures",
        "ch5.init_figures", "ch5.tasks_figures", "ch5.xcsf_table", "ch6.id_figures",
        "ch6.joint_figures", "ch6.perturb_figures", "ch6.readings_figures", "ch6.tasks_figures",
        "ch6.xcsf_figures",
    )
]
#: what they must not load: the learners' kernels, the robot models, the simulator, the loop's
HEAVY = ("numba", "pinocchio", "pybullet", "scipy", "tqdm")


def test_the_figure_modules_load_no_learner_robot_or_simulator() -> None:
    """A summary or figure job imports its chapter's figure modules only: about a second of
    numba, Pinocchio, PyBullet and scipy saved in every such job (one process each)."""
    code = "import sys\n" + "".join(f"import {m}\n" for m in FIGURE_MODULES) + (
        f"print(' '.join(sorted({{m.split('.')[0] for m in sys.modules}} & {set(HEAVY)!r})))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout
    assert out.strip() == "", f"the figure modules load {out.strip()}"


def test_the_lazy_packages_resolve_every_name_in_a_fresh_interpreter() -> None:
    """Each name a lazy package offers (redlearn.lazy) resolves, and loading the modules
    behind them does not rebind a package's own functions (``robots.planar_arm`` stays the
    config helper after ``robots.analytic`` and ``robots.planar_arm`` load)."""
    code = """
import redlearn.control, redlearn.learners, redlearn.robots, redlearn.sim
for pkg in (redlearn.control, redlearn.learners, redlearn.robots, redlearn.sim):
    for name in pkg.__all__:
        assert getattr(pkg, name) is not None, (pkg.__name__, name)
from redlearn.robots import analytic_arm, planar_arm
robot = {"lengths": [0.5, 0.4, 0.2], "masses": [1.0, 0.8, 0.2], "gravity": 9.81}
assert analytic_arm(robot).n == 3 and planar_arm(robot).lengths == (0.5, 0.4, 0.2)
"""
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-2000:]
