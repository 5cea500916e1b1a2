"""Fixtures shared by the chapter 4 tests: the quick profile's config and its setup."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from redlearn.experiments.common.setup import Setup

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def cfg() -> dict:
    return yaml.safe_load((ROOT / "workflow/config/quick.yaml").read_text())


@pytest.fixture(scope="module")
def setup(cfg) -> Setup:
    return Setup.from_params(cfg["robot"], cfg["sim"], cfg["control"])
