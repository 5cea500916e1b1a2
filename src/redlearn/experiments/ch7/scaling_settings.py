"""What a chapter 7 scaling run reads from the config, and the names its ledger rows use (no
heavy imports: the Snakefile uses it to give each job only its part, so that a change elsewhere
in ``ch7`` reruns no run)."""

from __future__ import annotations

from typing import Any

TEST_KEYS = ("n_goals", "n_jacobian", "test_seed", "collision_radius", "reach")
RUN_KEYS = ("budgets", *TEST_KEYS, "babbling")
ANALYTIC = "analytic"
"""The baseline: the exact Jacobians, exploration ``none`` (one run per body, seed 0)."""


def run_settings(cfg: dict[str, Any], learner: str) -> dict[str, Any]:
    """A run's settings from a config's ``ch7`` section: the budgets, the test's size and seed,
    the reach and babbling settings, and ``params``, the learner's parameters (the analytic
    baseline reads only the test's)."""
    if learner == ANALYTIC:
        return {k: cfg[k] for k in TEST_KEYS}
    return {**{k: cfg[k] for k in RUN_KEYS}, "params": learner_params(cfg, learner)}


def learner_params(cfg: dict[str, Any], learner: str) -> dict[str, Any]:
    """A learner's parameters from the ``ch7`` section (both LWPR learners share ``lwpr``)."""
    return cfg[learner if learner in ("xcsf", "ssgpr") else "lwpr"]["params"]


def model_name(learner: str, exploration: str) -> str:
    """A run's model in the ledger: ``learner-exploration`` (``lwpr_composed-babbling``), or
    ``analytic`` for the baseline."""
    return ANALYTIC if learner == ANALYTIC else f"{learner}-{exploration}"


def ledger_baseline(learner: str, exploration: str) -> tuple[str, str] | None:
    """The run a run's ledger metrics compare it with, fed what it was fed where both explore
    at random (the same seed draws the same bootstrap): an exploration other than random is
    compared with the same learner's random bootstrap (does exploring pay?), the composed
    learner's random run with the whole-chain LWPR's (do sub-chain models pay?)."""
    if learner == ANALYTIC:
        return None
    if exploration != "random":
        return (learner, "random")
    if learner == "lwpr_composed":
        return ("lwpr", "random")
    return None


def stage_errors(cfg: dict[str, Any]) -> list[str]:
    """What is wrong with a config's ``ch7`` section for the ledger (the schema checks each
    value, this the values together): the ledger's body must be run, and every run's baseline
    too."""
    errors = []
    if cfg["ledger_dof"] not in cfg["dofs"]:
        errors.append(f"ch7.ledger_dof: {cfg['ledger_dof']} is not among ch7.dofs "
                      f"{cfg['dofs']} (the ledger reads the runs on that body)")
    pairs = [(r["learner"], r["exploration"]) for r in cfg["runs"]]
    for pair in pairs:
        base = ledger_baseline(*pair)
        if base is not None and base not in pairs:
            errors.append(f"ch7.runs: the ledger compares {model_name(*pair)} with "
                          f"{model_name(*base)}; add {{learner: {base[0]}, exploration: "
                          f"{base[1]}}} to ch7.runs")
    return errors


CH5_KEYS = {"numpad": ("sequence", "press_tol", "kp", "initial_posture_deg", "duration"),
            "circle": ("radius", "omega", "kp", "initial_posture_deg", "duration",
                       "score_after")}
"""What a board job reads of chapter 5's experiment sections."""


def board_settings(ch7: dict[str, Any], ch5: dict[str, Any], learner: str,
                   experiment: str) -> dict[str, Any]:
    """A board job's settings: its run's (the budgets, the learner's parameters, the
    babbling's; the analytic baseline needs none), the loop's, and chapter 5's board and
    experiment (only what the job reads)."""
    run = {} if learner == ANALYTIC else {
        "budgets": ch7["budgets"], "babbling": ch7["babbling"],
        "params": learner_params(ch7, learner)}
    return {"run": run, "loop": ch7["board"]["loop"],
            "ch5": {"board": ch5["board"],
                    experiment: {k: ch5[experiment][k] for k in CH5_KEYS[experiment]}}}


def backend_settings(ch7: dict[str, Any], ch5: dict[str, Any], learner: str, experiment: str,
                     backend: str) -> dict[str, Any]:
    """A backend job's settings (:mod:`redlearn.experiments.ch7.backends`): its run's, the
    backend's parameters (with its settling time), the reach's goals and settings (``reach``) or the
    board loop's and chapter 5's board, experiment and fingertip radius (``numpad``,
    ``circle``); only what the job reads."""
    cfg = ch7["backends"]
    run = {} if learner == ANALYTIC else {
        "budgets": ch7["budgets"], "babbling": ch7["babbling"],
        "params": learner_params(ch7, learner)}
    out = {"run": run, "backends": {backend: cfg[backend]}, "n_goals": cfg["n_goals"],
           "test_seed": ch7["test_seed"], "reach": ch7["reach"]}
    if experiment != "reach":
        out["loop"] = ch7["board"]["loop"]
        out["ch5"] = {"board": ch5["board"], "tip_radius": ch5["arm"]["tip_radius"],
                      experiment: {k: ch5[experiment][k] for k in CH5_KEYS[experiment]}}
    return out
