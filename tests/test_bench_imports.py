"""The benchmarks import what the package has: every ``from redlearn... import name`` in
``bench/`` (at module level or inside a function, where only running that workload would
find it broken) names a module that imports and an attribute it has."""

from __future__ import annotations

import ast
import importlib
import importlib.util
from pathlib import Path

import pytest

BENCH = Path(__file__).resolve().parents[1] / "bench"


def _imports() -> list[tuple[str, str, str]]:
    out = []
    for path in sorted(BENCH.glob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("redlearn"):
                out += [(path.name, node.module, a.name) for a in node.names]
            elif isinstance(node, ast.Import):
                out += [(path.name, a.name, "") for a in node.names
                        if a.name.startswith("redlearn")]
    return out


IMPORTS = _imports()


def test_the_benchmarks_import_the_package() -> None:
    assert len({b for b, _, _ in IMPORTS}) >= 5, "the benchmarks' imports were not found"


@pytest.mark.parametrize(("bench", "module", "name"), IMPORTS,
                         ids=[f"{b}:{m}.{n}" for b, m, n in IMPORTS])
def test_bench_import_resolves(bench: str, module: str, name: str) -> None:
    mod = importlib.import_module(module)
    if name:
        assert hasattr(mod, name) or importlib.util.find_spec(f"{module}.{name}"), (
            f"{bench}: {module} has no {name}")
