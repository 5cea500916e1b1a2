"""What a chapter 7 scaling run reads from the config (no heavy imports: the Snakefile uses it
to give each job only its part, so that a change elsewhere in ``ch7`` reruns no run)."""

from __future__ import annotations

from typing import Any

RUN_KEYS = ("budgets", "n_goals", "n_jacobian", "test_seed", "reach", "babbling")


def run_settings(cfg: dict[str, Any], learner: str) -> dict[str, Any]:
    """A run's settings from a config's ``ch7`` section: the budgets, the test's size and seed,
    the reach and babbling settings, and ``params``, the learner's parameters."""
    return {**{k: cfg[k] for k in RUN_KEYS},
            "params": cfg["xcsf" if learner == "xcsf" else "lwpr"]["params"]}
