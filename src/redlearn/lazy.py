"""Lazy package attributes (PEP 562): a package names what it offers, and a name's module is
imported on first use. A workflow job then loads only the modules it uses (importing
``redlearn.control.ik`` does not load the control loop, PyBullet does not come with
``redlearn.sim.arboris_backend``)."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from importlib import import_module
from typing import Any


def lazy_attributes(package: str, names: Mapping[str, str]
                    ) -> tuple[Callable[[str], Any], Callable[[], list[str]]]:
    """``(__getattr__, __dir__)`` for ``package`` whose attribute ``name`` is
    ``names[name]``'s attribute of that name (``names``: attribute -> module)."""

    def __getattr__(name: str) -> Any:
        if name in names:
            return getattr(import_module(names[name]), name)
        raise AttributeError(f"module {package!r} has no attribute {name!r}")

    def __dir__() -> list[str]:
        return sorted(names)

    return __getattr__, __dir__
