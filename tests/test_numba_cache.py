"""The learners' grouped numba cache stamp (:mod:`redlearn.learners.numba_cache`): an edit to any
module a learner's kernels depend on must invalidate all of that learner's compiled kernels."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from redlearn.learners import numba_cache

LEARNERS = Path(numba_cache.__file__).resolve().parent


def test_every_cached_kernel_module_is_in_its_learners_group() -> None:
    """A module that defines a ``cache=True`` kernel (or the constants, layout and intrinsics
    they compile in) is in the group of its package, and imports this module first."""
    for pkg in ("lwpr", "xcsf"):
        group = {LEARNERS / f for f in numba_cache.GROUPS[pkg]}
        assert all(p.is_file() for p in group), group
        for path in sorted((LEARNERS / pkg).glob("*.py")):
            src = path.read_text()
            if re.search(r"cache\s*=\s*True", src):
                assert path in group, f"{path} defines cached kernels but is not in {pkg!r}"
                assert "from redlearn.learners import numba_cache" in src, path
    assert LEARNERS / "lwpr" / "layout.py" in {LEARNERS / f for f in numba_cache.GROUPS["lwpr"]}
    assert LEARNERS / "stack_arrays.py" in {LEARNERS / f for f in numba_cache.GROUPS["lwpr"]}


def test_kernels_are_stamped_with_their_group() -> None:
    from redlearn.learners.lwpr.kernels import predict_batch
    from redlearn.learners.xcsf.core import learn_stream

    for kernel, group in ((predict_batch, "lwpr"), (learn_stream, "xcsf")):
        locator = kernel._cache._impl._locator
        assert locator._group == group
        assert locator.get_source_stamp() == numba_cache.stamp(group)
    assert numba_cache.stamp("lwpr") != numba_cache.stamp("xcsf")


@pytest.mark.parametrize("edited", ["lwpr/layout.py", "stack_arrays.py", "xcsf/ga.py"])
def test_an_edit_changes_the_stamp_of_its_group_only(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, edited: str
) -> None:
    """A copy of the learners' files: editing one changes its group's stamp and no other's."""
    files = {g: tuple(tmp_path / f for f in fs) for g, fs in numba_cache.GROUPS.items()}
    for fs in files.values():
        for p in fs:
            p.parent.mkdir(parents=True, exist_ok=True)
            p.write_bytes((LEARNERS / p.relative_to(tmp_path)).read_bytes())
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
    assert numba_cache.group_of(str(LEARNERS / "kinematic_models.py")) is None
    assert numba_cache.group_of(str(LEARNERS / "xcsf" / "core.py")) == "xcsf"
