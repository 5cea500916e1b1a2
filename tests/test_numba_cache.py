"""redlearn's numba cache (:mod:`redlearn.numba_cache`): an edit to any module a group of kernels
depends on must invalidate all of that group's compiled kernels, and two clones of the same
sources share their compiled kernels (and only then)."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from redlearn import numba_cache

PACKAGE = Path(numba_cache.__file__).resolve().parent


def _group_paths(group: str) -> set[Path]:
    return {PACKAGE / f for f in numba_cache.GROUPS[group]}


def test_every_cached_kernel_module_is_in_a_group() -> None:
    """A module that defines a ``cache=True`` kernel is in one group and imports this module
    first; the files a group's kernels compile in (layout, intrinsics) are in it too."""
    for group in numba_cache.GROUPS:
        assert all(p.is_file() for p in _group_paths(group)), group
    for path in sorted(PACKAGE.rglob("*.py")):
        if path.name == "numba_cache.py" or "__pycache__" in path.parts:
            continue
        src = path.read_text()
        if re.search(r"cache\s*=\s*True", src):
            groups = [g for g in numba_cache.GROUPS if path in _group_paths(g)]
            assert len(groups) == 1, f"{path} defines cached kernels but is in {groups}"
            assert "from redlearn import numba_cache" in src, path
    assert PACKAGE / "learners" / "lwpr" / "layout.py" in _group_paths("lwpr")
    assert PACKAGE / "learners" / "stack_arrays.py" in _group_paths("lwpr")


def test_kernels_are_stamped_with_their_group() -> None:
    from redlearn.control.linalg import pinv
    from redlearn.learners.lwpr.kernels import predict_batch
    from redlearn.learners.xcsf.core import learn_stream

    for kernel, group in ((predict_batch, "lwpr"), (learn_stream, "xcsf"), (pinv, "control")):
        locator = kernel._cache._impl._locator
        assert locator._group == group
        assert locator.get_source_stamp() == numba_cache.stamp(group)
    assert len({numba_cache.stamp(g) for g in numba_cache.GROUPS}) == len(numba_cache.GROUPS)


@pytest.mark.parametrize(
    "edited", ["learners/lwpr/layout.py", "learners/stack_arrays.py", "learners/xcsf/ga.py",
               "control/linalg.py"])
def test_an_edit_changes_the_stamp_of_its_group_only(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, edited: str
) -> None:
    """A copy of the groups' files: editing one changes its group's stamp and no other's."""
    files = {g: tuple(tmp_path / f for f in fs) for g, fs in numba_cache.GROUPS.items()}
    for fs in files.values():
        for p in fs:
            p.parent.mkdir(parents=True, exist_ok=True)
            p.write_bytes((PACKAGE / p.relative_to(tmp_path)).read_bytes())
    monkeypatch.setattr(numba_cache, "_GROUP_FILES", files)
    monkeypatch.setattr(numba_cache, "_DIR", tmp_path)
    before = {g: numba_cache.stamp(g) for g in files}
    target = tmp_path / edited
    target.write_text(target.read_text() + "\n# an edit\n")
    after = {g: numba_cache.stamp(g) for g in files}
    changed = {g for g in files if after[g] != before[g]}
    assert changed == {g for g, fs in files.items() if target in fs}
    assert changed, edited


def test_files_outside_the_groups_keep_numbas_default() -> None:
    assert numba_cache.group_of(__file__) is None
    assert numba_cache.group_of(str(PACKAGE / "learners" / "kinematic_models.py")) is None
    assert numba_cache.group_of(str(PACKAGE / "learners" / "xcsf" / "core.py")) == "xcsf"


def test_the_shared_root_follows_the_environment(monkeypatch: pytest.MonkeyPatch,
                                                 tmp_path: Path) -> None:
    monkeypatch.setenv(numba_cache.ENV_ROOT, str(tmp_path / "c"))
    assert numba_cache.shared_root() == tmp_path / "c"
    for off in ("off", "0", "", "none"):
        monkeypatch.setenv(numba_cache.ENV_ROOT, off)
        assert numba_cache.shared_root() is None
    monkeypatch.delenv(numba_cache.ENV_ROOT)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "x"))
    assert numba_cache.shared_root() == tmp_path / "x" / "redlearn" / "numba"


_PROBE = """
import json, sys
import numpy as np
from redlearn.control import linalg
P = linalg.nullspace_projector(np.array([[1.0, 2.0, 3.0]]), 1e-9)
d = linalg.nullspace_projector
print(json.dumps({"hits": sum(d.stats.cache_hits.values()),
                  "misses": sum(d.stats.cache_misses.values()),
                  "file": linalg.__file__, "folder": d._cache._impl._locator.get_cache_path(),
                  "P": P.tolist()}))
"""


def _probe(package_parent: Path, root: str) -> dict:
    """Compile (or load) one small kernel in a fresh interpreter importing the copy of
    ``redlearn`` under ``package_parent``, with the shared cache at ``root``."""
    env = {k: v for k, v in os.environ.items() if k not in ("NUMBA_CACHE_DIR", "PYTHONPATH")}
    env.update(PYTHONPATH=str(package_parent), **{numba_cache.ENV_ROOT: root})
    out = subprocess.run([sys.executable, "-c", _PROBE], env=env, check=True,
                         capture_output=True, text=True, cwd=package_parent)
    return json.loads(out.stdout.strip().splitlines()[-1])


def _copy_package(dest: Path) -> Path:
    shutil.copytree(PACKAGE, dest / "redlearn",
                    ignore=shutil.ignore_patterns("__pycache__", "*.nbi", "*.nbc"))
    return dest


def test_two_clones_share_their_kernels_and_an_edit_does_not(tmp_path: Path) -> None:
    """A second copy of the sources (another path, as a fresh clone) loads the first copy's
    compiled kernel instead of compiling it; after an edit of its group it compiles again."""
    cache = tmp_path / "cache"
    a = _copy_package(tmp_path / "a")
    b = _copy_package(tmp_path / "b")
    first = _probe(a, str(cache))
    assert first["file"].startswith(str(a)), first["file"]
    assert (first["hits"], first["misses"]) == (0, 1)
    assert first["folder"].startswith(str(cache))
    second = _probe(b, str(cache))
    assert second["file"].startswith(str(b)), second["file"]
    assert (second["hits"], second["misses"]) == (1, 0)
    assert second["folder"] == first["folder"]
    assert second["P"] == first["P"]
    loop = b / "redlearn" / "control" / "loop.py"
    loop.write_text(loop.read_text() + "\n# an edit of the group\n")
    edited = _probe(b, str(cache))
    assert (edited["hits"], edited["misses"]) == (0, 1)
    assert edited["folder"] != first["folder"]
    assert edited["P"] == first["P"]


def test_off_or_an_unwritable_root_falls_back_to_the_file_folder(tmp_path: Path) -> None:
    a = _copy_package(tmp_path / "a")
    off = _probe(a, "off")
    assert off["folder"] == str(a / "redlearn" / "control" / "__pycache__")
    blocker = tmp_path / "a-file"
    blocker.write_text("not a folder")
    unwritable = _probe(a, str(blocker / "cache"))
    assert unwritable["folder"] == off["folder"]
    assert (unwritable["hits"], unwritable["misses"]) == (1, 0)
