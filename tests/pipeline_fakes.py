"""Synthetic chapter-4 run folders in the documented file formats, for testing the plumbing
(ledger, check, notebook) without running the science. Nothing here is a result."""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import yaml  # noqa: E402

from redlearn.aggregate import read_runs, write_aggregate  # noqa: E402
from redlearn.claims import evaluate, load_claims, write_ledger  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]

FIGURES = {"under": ["fig4_3"], "full": ["fig4_4", "fig4_5"], "over": ["fig4_6", "fig4_7"]}
METHODS = {"under": ["rmrc"], "full": ["projection", "extended"], "over": ["projection"]}
METRICS = {
    "under": {"reach_err_max": "m", "straightness_final": "1"},
    "full": {"projection.task1_err_after_1s": "m", "extended.task1_err_after_1s": "m",
             "methods_err_diff": "m"},
    "over": {"task1_err_after_1s": "m", "task2_gap_to_optimum": "m"},
}
TS_COLUMNS = ["t", "method", "q1", "q2", "q3", "dq1", "dq2", "dq3", "tau1", "tau2", "tau3",
              "elbow_x", "elbow_y", "wrist_x", "wrist_y", "ee_x", "ee_y", "goal1_x", "goal1_y",
              "goal2_x", "goal2_y", "err1", "err2"]


def run_metrics(case: str, model: str, seed: int, values: dict[str, float]) -> dict:
    """A per-run metrics document; ``values`` maps the short names of :data:`METRICS`."""
    return {
        "chapter": 4, "case": case, "model": model, "seed": seed,
        "metrics": {f"ch4.{case}.{model}.{name}": {"value": values[name], "unit": unit}
                    for name, unit in METRICS[case].items()},
    }


def _timeseries(case: str, rng: np.random.Generator, n: int = 200) -> pd.DataFrame:
    t = np.arange(n) * 0.01
    frames = []
    for method in METHODS[case]:
        data = {c: rng.normal(size=n) for c in TS_COLUMNS if c not in ("t", "method")}
        data["err1"] = np.abs(rng.normal(size=n)) * np.exp(-t)
        data["err2"] = np.abs(rng.normal(size=n)) if case != "under" else np.full(n, np.nan)
        if case == "under":
            data["goal2_x"] = data["goal2_y"] = np.full(n, np.nan)
        frames.append(pd.DataFrame({"t": t, "method": method, **data})[TS_COLUMNS])
    return pd.concat(frames, ignore_index=True)


def _reaches(rng: np.random.Generator, n: int = 4) -> pd.DataFrame:
    t_end = np.cumsum(rng.uniform(1, 2, n))
    path = rng.uniform(0.5, 0.6, n)
    straight = path / rng.uniform(1.0, 1.2, n)
    return pd.DataFrame({
        "reach": np.arange(n), "t_start": np.r_[0.0, t_end[:-1]], "t_end": t_end,
        "duration": np.diff(np.r_[0.0, t_end]), "err_end": rng.uniform(0, 0.01, n),
        "path_length": path, "straight_distance": straight, "straightness": path / straight,
    })


def _png(path: Path, label: str) -> None:
    fig, ax = plt.subplots(figsize=(2, 1.5))
    ax.text(0.5, 0.5, f"SYNTHETIC\n{label}", ha="center", va="center")
    ax.set_axis_off()
    fig.savefig(path, dpi=40)
    plt.close(fig)


def write_ch4_results(results: Path, model: str = "analytic", seeds: tuple[int, ...] = (0,),
                      values: dict[str, float] | None = None) -> list[Path]:
    """Write ``results/ch4/<model>/<case>/seed<k>/`` for every case; return the metrics files."""
    rng = np.random.default_rng(0)
    metric_files = []
    for case in ("under", "full", "over"):
        for seed in seeds:
            run = results / "ch4" / model / case / f"seed{seed}"
            run.mkdir(parents=True, exist_ok=True)
            vals = values or {name: float(rng.uniform(0, 0.02)) for name in METRICS[case]}
            doc = run_metrics(case, model, seed, {k: vals[k] for k in METRICS[case]})
            (run / "metrics.json").write_text(json.dumps(doc))
            ts = _timeseries(case, rng)
            if case == "over":  # the run's metric as the time series gives it (notebook check)
                late, top = ts.t >= 1.0 - 1e-9, vals["task1_err_after_1s"]
                ts.loc[late, "err1"] *= 0.5 * top / ts.loc[late, "err1"].max()
                ts.loc[ts.index[late][0], "err1"] = top
            ts.to_parquet(run / "timeseries.parquet", index=False)
            if case == "under":
                _reaches(rng).to_csv(run / "reaches.csv", index=False)
            for stem in FIGURES[case]:
                _png(run / f"{stem}.png", stem)
            metric_files.append(run / "metrics.json")
    return metric_files


def write_ch6_results(results: Path, ee_err_max: float = 0.001) -> list[Path]:
    """Write the chapter-6 baseline run (``results/ch6/tasks/seed0/metrics_analytic.json``, the
    analytic inverse dynamics) that the must-hold claim ch6.tasks.ee_err_bound reads, and the
    task runs of the learnt IDs whose rows of it must hold too."""
    run = results / "ch6" / "tasks" / "seed0"
    run.mkdir(parents=True, exist_ok=True)
    doc = {"chapter": 6, "case": "tasks", "model": "analytic", "seed": 0,
           "metrics": {"ch6.tasks.analytic.ee_err_max": {"value": ee_err_max, "unit": "m"}}}
    (run / "metrics_analytic.json").write_text(json.dumps(doc))
    pert = results / "ch6" / "perturbation" / "analytic"  # the §6.2 baselines (must hold)
    pert.mkdir(parents=True, exist_ok=True)
    doc = {"chapter": 6, "case": "perturb", "model": "analytic", "seed": 0,
           "metrics": {"ch6.perturb.analytic.force_check_max_diff": {"value": 1e-15, "unit": "m"},
                       "ch6.perturb.analytic.free_dev_max": {"value": 0.004, "unit": "m"}}}
    (pert / "metrics.json").write_text(json.dumps(doc))
    files = [run / "metrics_analytic.json", pert / "metrics.json"]
    for model in LEARNT_ID_MUST_HOLD:  # the learnt IDs that must control the arm (issue 26)
        d = results / "ch6" / "tasks" / model / "seed0"
        d.mkdir(parents=True, exist_ok=True)
        doc = {"chapter": 6, "case": "tasks", "model": model, "seed": 0,
               "metrics": {f"ch6.tasks.{model}.ee_err_max": {"value": ee_err_max, "unit": "m"}}}
        (d / "metrics.json").write_text(json.dumps(doc))
        files.append(d / "metrics.json")
    return files


def write_ch7_results(results: Path, median_error_m: float = 1e-7) -> list[Path]:
    """Write the chapter-7 analytic baseline's ledger run (the exact Jacobians' reach), which the
    must-hold claim ch7.scaling.reach_test_exact reads, and its reach on the PyBullet backends
    (ch7.backends.reach_exact_simulator, _robot)."""
    run = results / "ch7" / "ledger" / "analytic" / "seed0"
    run.mkdir(parents=True, exist_ok=True)
    doc = {"chapter": 7, "case": "scaling", "model": "analytic", "seed": 0,
           "metrics": {"ch7.scaling.analytic.median_error_m": {"value": median_error_m,
                                                               "unit": "m"},
                       "ch7.scaling.analytic.reached_fraction": {"value": 0.93, "unit": "1"}}}
    (run / "metrics.json").write_text(json.dumps(doc))
    files = [run / "metrics.json"]
    # the exact models' reach on PyBullet (ch7.backends.reach_exact_*, must hold)
    for backend, dof in (("simulator", 17), ("robot", 10)):
        d = results / "ch7" / "backends" / backend / f"reach_dof{dof}" / "analytic_none" / "seed0"
        d.mkdir(parents=True, exist_ok=True)
        key = f"ch7.{backend}.reach_dof{dof}.analytic.median_error_m"
        doc = {"chapter": 7, "case": f"{backend}.reach_dof{dof}", "model": "analytic",
               "seed": 0, "metrics": {key: {"value": median_error_m, "unit": "m"}}}
        (d / "metrics.json").write_text(json.dumps(doc))
        files.append(d / "metrics.json")
    return files


#: the learnt inverse dynamics of the must-hold chapter 6 rows
LEARNT_ID_MUST_HOLD = ("ssgpr", "semiparametric")


def _shipped_claims() -> list[dict]:
    """The shipped claims, where the learnt IDs of :data:`LEARNT_ID_MUST_HOLD` keep only the
    rows that must hold (the fake project runs just those of theirs)."""
    claims = yaml.safe_load((ROOT / "workflow/config/claims.yaml").read_text("utf-8"))
    for c in claims:
        if c["chapter"] == 6 and not set(c.get("must_hold") or ()) & set(LEARNT_ID_MUST_HOLD):
            c["models"] = [m for m in c["models"] if m not in LEARNT_ID_MUST_HOLD]
    return claims


# Values that meet every shipped chapter-4 criterion (synthetic, for the plumbing tests).
ALL_PASS = {"reach_err_max": 0.008, "straightness_final": 1.01,
            "projection.task1_err_after_1s": 0.005, "extended.task1_err_after_1s": 0.0052,
            "methods_err_diff": 0.0002, "task1_err_after_1s": 0.004,
            "task2_gap_to_optimum": -0.0001}


def make_project(tmp_path: Path, values: dict[str, float], expected: dict) -> Path:
    """A minimal project: Snakefile, configs, the shipped claims and a finished results dir."""
    (tmp_path / "Snakefile").write_text("# test project\n")
    cfg = tmp_path / "workflow" / "config"
    (cfg / "expected").mkdir(parents=True)
    (cfg / "full.yaml").write_text("profile: full\nresults_dir: results\n")
    (cfg / "quick.yaml").write_text("profile: quick\nresults_dir: results\n")
    (cfg / "claims.yaml").write_text(yaml.safe_dump(_shipped_claims(), allow_unicode=True))
    (cfg / "expected" / "quick.yaml").write_text(yaml.safe_dump(expected))
    results = tmp_path / "results" / "quick"
    files = (write_ch4_results(results, values=values) + write_ch6_results(results)
             + write_ch7_results(results))
    write_aggregate(files, results / "metrics.json", results / "metrics_runs.csv")
    ledger = evaluate(load_claims(cfg / "claims.yaml"), read_runs(results / "metrics_runs.csv"),
                      # analytic runs only, and the learnt IDs that must hold
                      chapter_models={4: ["analytic"], 6: ["analytic", *LEARNT_ID_MUST_HOLD],
                                      7: ["analytic"]})
    write_ledger(ledger, results / "claims.csv", results / "claims.md")
    return tmp_path
