"""Where the project and its results are, for the command line and the notebooks."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

__all__ = [
    "find_project_root",
    "profile_config",
    "results_path",
    "claims_path",
    "expected_path",
]


def find_project_root(start: str | Path | None = None) -> Path:
    """The nearest folder at or above ``start`` (default: cwd) that holds the ``Snakefile``."""
    here = Path(start or Path.cwd()).resolve()
    for folder in (here, *here.parents):
        if (folder / "Snakefile").is_file():
            return folder
    raise FileNotFoundError(f"no Snakefile in {here} or any parent: not inside the project")


def _merge(base: dict[str, Any], extra: dict[str, Any]) -> dict[str, Any]:
    out = dict(base)
    for key, value in extra.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = _merge(out[key], value)
        else:
            out[key] = value
    return out


def profile_config(root: str | Path, profile: str) -> dict[str, Any]:
    """full.yaml updated by ``<profile>.yaml``, merged key by key as Snakemake does."""
    cfg_dir = Path(root) / "workflow" / "config"
    path = cfg_dir / f"{profile}.yaml"
    if not path.is_file():
        raise FileNotFoundError(f"no profile config {path}")
    merged: dict[str, Any] = {}
    for p in (cfg_dir / "full.yaml", path):
        if p.is_file():
            merged = _merge(merged, yaml.safe_load(p.read_text(encoding="utf-8")) or {})
    return merged


def results_path(root: str | Path, profile: str) -> Path:
    """``<root>/<results_dir>/<profile>``, the RESULTS folder of the Snakefile."""
    cfg = profile_config(root, profile)
    return Path(root) / str(cfg.get("results_dir", "results")) / str(cfg.get("profile", profile))


def claims_path(root: str | Path) -> Path:
    """The claims file."""
    return Path(root) / "workflow" / "config" / "claims.yaml"


def expected_path(root: str | Path, profile: str) -> Path:
    """The expected metric values of a profile, checked by ``redlearn check``."""
    return Path(root) / "workflow" / "config" / "expected" / f"{profile}.yaml"
