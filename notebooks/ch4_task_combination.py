# ---
# jupyter:
#   jupytext:
#     notebook_metadata_filter: -jupytext.text_representation.jupytext_version
#     text_representation:
#       extension: .py
#       format_name: percent
#       format_version: '1.3'
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Chapter 4 — learning kinematics and combining tasks on a 3-DOF planar arm (Salaün 2010)
#
# This notebook reads what the pipeline produced for chapter 4 of *Learning models to control
# redundancy in robotics*: the LWPR random bootstrap and its tuning (§4.2, Fig 4.2, Table 4.1),
# then the under-constrained reaching task (Fig 4.3), the fully constrained case solved by two
# redundancy-resolution methods (Fig 4.4-4.5) and the over-constrained case (Fig 4.6-4.7), each
# with the exact (`analytic`) Jacobians and with the models learnt by LWPR, as the thesis ran
# them — once for each reading of Table 4.1's input normalisation (`lwpr`: norm_in = 2π as
# printed; `lwpr_raw`: norm_in = 1, init_D acting on raw radians). Each section quotes the
# thesis, shows the figures made here, the measured numbers per model and one plot rebuilt from
# the stored tables that you can change.
# The last section reads the runs directly: the time series of one seed, one ledger number
# recomputed from the per-run values (and checked), and LWPR beside XCSF.
#
# Run the pipeline first (`make reproduce PROFILE=quick`), or execute this notebook with
# `papermill notebooks/ch4_task_combination.ipynb out.ipynb -p PROFILE quick`.

# %% tags=["parameters"]
PROFILE = None  # which results/<PROFILE>/ to read; None: full if it has run, else quick
RESULTS = None  # folder of the results; None -> results/<PROFILE> under the project root
MODELS = None  # kinematic models to show; None -> every model the pipeline ran
SEED = 0  # the run whose time series the analyses at the end plot

# %%
import json
from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd
from IPython.display import Image, Markdown, display

PRECISION = 0.01  # m, the thesis's precision requirement (§4.3)
SETTLE = 1.0  # s, "After 1s, the required precision is obtained" (§4.3.2)

# %%
# the project and its results/<PROFILE>/ (the same cell in every notebook)
def project_root(start=None):
    """Nearest folder at or above the current one holding the Snakefile."""
    here = Path(start or Path.cwd()).resolve()
    for folder in (here, *here.parents):
        if (folder / "Snakefile").is_file():
            return folder
    raise FileNotFoundError("run this notebook inside the redlearn project")


ROOT = project_root()
if PROFILE is None:  # the full profile's results if they exist, else the quick one's
    ran = [p for p in ("full", "quick") if (ROOT / "results" / p / "claims.csv").is_file()]
    PROFILE = ran[0] if ran else "quick"
RESULTS = ROOT / "results" / PROFILE if RESULTS is None else Path(RESULTS)
if not RESULTS.is_absolute():
    RESULTS = ROOT / RESULTS
if not (RESULTS / "claims.csv").is_file():
    print(f"no finished {PROFILE} run under {RESULTS}: in {ROOT}, run `make reproduce "
          f"PROFILE={PROFILE}` (quick, ~10 min) or `make reproduce` (full), then rerun this cell")

# %%
CH4 = RESULTS / "ch4"
if MODELS is None:
    MODELS = [m for m in ("analytic", "lwpr", "lwpr_raw", "xcsf") if (CH4 / m / "under").is_dir()]
READINGS = [m for m in MODELS if m.startswith("lwpr")]  # the readings of Table 4.1


def seed_dirs(case, model):
    """Run folders of a case for one model, one per seed, in seed order."""
    dirs = sorted(CH4.joinpath(model, case).glob("seed*"), key=lambda p: int(p.name[4:]))
    if not dirs:
        raise FileNotFoundError(f"no runs under {CH4 / model / case}: run the pipeline first")
    return dirs


def metrics_table(case):
    """Every metric of a case, mean ± std over seeds, one column per model."""
    rows = []
    for model in case_models(case):
        for d in seed_dirs(case, model):
            run = json.loads((d / "metrics.json").read_text())
            prefix = f"ch4.{case}.{model}."
            for metric_id, m in run["metrics"].items():
                rows.append({"metric": metric_id.removeprefix(prefix), "model": model,
                             "value": m["value"], "unit": m["unit"]})
    runs = pd.DataFrame(rows)
    g = runs.groupby(["metric", "model"])["value"]
    cell = g.mean().map("{:.4g}".format) + " ± " + g.std(ddof=1).fillna(0).map("{:.2g}".format)
    cell = cell + " (n=" + g.size().astype(str) + ")"
    table = cell.unstack("model")
    table.insert(0, "unit", runs.groupby("metric")["unit"].first())
    return table


def show(path):
    """Display a figure the pipeline made."""
    print(path.relative_to(ROOT) if path.is_relative_to(ROOT) else path)
    display(Image(filename=str(path)))


def case_models(case):
    """Models that ran a case (XCSF runs the point-to-point task only, §4.4)."""
    return [m for m in MODELS if (CH4 / m / case).is_dir()]


def show_case(case, stem):
    """The figure of the first seed of each model (learnt runs are drawn beside the
    analytic one)."""
    for model in case_models(case):
        path = seed_dirs(case, model)[0] / f"{stem}.png"
        show(path if path.is_file() else path.with_name("fig4_10.png"))


print("results:", RESULTS, "| models:", MODELS)

# %% [markdown]
# ## The claims ledger
#
# Every quantitative statement of chapter 4 is a row of `claims.csv` per model: the thesis's
# value, the criterion used here, the mean (and standard deviation over seeds) of the measured
# value and a verdict — `reproduced` when the criterion holds on every run, `partly` on some,
# `not_reproduced` on none, `no_thesis_value` where the thesis gives no number. How the thesis's
# words were turned into numbers is in `workflow/config/claims.yaml`.

# %%
ledger = pd.read_csv(RESULTS / "claims.csv")
ledger = ledger[(ledger["chapter"] == 4) & ledger["model"].isin(MODELS)]
ledger[["claim_id", "model", "figure", "thesis_value", "reproduced_mean", "reproduced_std",
        "n_runs", "verdict"]]

# %% [markdown]
# ## §4.2 Initialising the models with LWPR (Fig 4.2, Table 4.1)
#
# One LWPR model per controlled point learns ξ = FK(q) from random configurations
# q ~ U[0, 2π]³; the Jacobian is the derivative of the learnt model (§3.1.1). The thesis:
# *"A bootstrap phase with 5000 samples is, in this case, sufficient for LWPR to cover roughly
# the joint space [...]. At the end of each experiment, the number of receptive fields varies
# between 2000 and 8000 for each output."* The reference LWPR library with the Table 4.1 values
# as printed (norm_in = 2π) grows far fewer, about 480 per output at 50,000 samples; with
# norm_in = 1 (init_D = 20 on raw radians) it grows 2,900-7,300, inside the thesis's range. Both
# readings run here: compare their curves with the grey band of the thesis's range. Each
# reading's Table 4.1 is compared with what a parameter-by-parameter sweep selects (a choice on
# the edge of its grid is flagged `on_grid_edge`).

# %%
readings_fig = CH4 / "lwpr_readings" / "fig4_2_readings.png"
if readings_fig.is_file():
    show(readings_fig)
for model in READINGS:
    boot = CH4 / model / "bootstrap"
    if not (boot / "summary.csv").is_file():
        print(f"this profile ran no LWPR bootstrap for {model}")
        continue
    display(Markdown(f"### {model}"))
    display(pd.read_csv(boot / "summary.csv"))
    display(Markdown((CH4 / model / "tuning" / "table4_1.md").read_text()))

# %% [markdown]
# ## §4.3.1 Under-constrained case (Fig 4.3)
#
# The end-effector goes from ξ1 = (0.10, 1.00) m to ξ1† = (0.20, 0.50) m and back, the goal
# switching when it is reached, with K_p = 5 s⁻¹ and no secondary task. The LWPR models start
# from only 2000 random samples and keep learning during control. The thesis: *"It can be noticed
# that the learnt model is still adapting during the control phase. Also, the precision
# requirements (errors smaller than 0.01m) in terms of target reaching are met. After 20s (see
# Figure 4.3(d)), the precision is improved and the trajectory of the robot trajectory is almost
# linear as one would expect when using a resolved motion rate controller."*
#
# Look at how the learnt model's paths straighten from window (a) to window (d).

# %%
show_case("under", "fig4_3")

# %%
display(metrics_table("under"))

# %%
# Rebuilt from reaches.csv: how far each reach strays from the straight segment, per model.
fig, ax = plt.subplots(figsize=(8, 3.5))
for model in case_models("under"):
    for d in seed_dirs("under", model):
        reaches = pd.read_csv(d / "reaches.csv")
        col = "max_deviation" if "max_deviation" in reaches else "straightness"
        ax.plot(reaches["reach"], reaches[col], "o-", ms=3, label=f"{model}, {d.name}")
ax.set(xlabel="reach", ylabel="largest distance from the straight segment (m)",
       yscale="log", title="straightening while learning (§4.3.1)")
ax.legend(fontsize=7)
fig.tight_layout()

# %% [markdown]
# ## §4.3.2 Fully constrained case (Fig 4.4-4.5)
#
# Task 1 holds the end-effector on ξ1† = (0.20, 0.50) m; task 2 moves the wrist alternately to
# x = 0.10 m and x = 0.30 m. Both the projection method and the extended Jacobian are run. The
# thesis: *"there is no major difference in the precision obtained when controlling redundancy
# using an extended Jacobian matrix or using the projector approach. From 0 to 1s, the reference
# task point is not reached yet [...]. After 1s, the required precision is obtained and errors
# are due to the cyclic change of reference point for the second task."*
#
# Compare the two methods' end-effector errors after 1 s with the 0.01 m precision, for the exact
# and for the learnt models.

# %%
show_case("full", "fig4_4")
show_case("full", "fig4_5")

# %%
display(metrics_table("full"))

# %%
# Rebuilt from timeseries.parquet: task-1 error of both methods after the settling time.
fig, ax = plt.subplots(figsize=(8, 3.5))
for model in case_models("full"):
    ts = pd.read_parquet(seed_dirs("full", model)[0] / "timeseries.parquet")
    for method, run in ts[ts["t"] >= SETTLE].groupby("method"):
        ax.plot(run["t"], run["err1"], label=f"{model}, {method}")
ax.axhline(PRECISION, color="k", ls=":", label="precision 0.01 m")
ax.set(xlabel="t (s)", ylabel="end-effector error (m)", yscale="log",
       title="task 1 error after 1 s")
ax.legend(fontsize=7)
fig.tight_layout()

# %% [markdown]
# ## §4.3.3 Over-constrained case (Fig 4.6-4.7)
#
# Task 2 now asks the wrist to reach ξ2† = (0.45, 0.25) m, which is incompatible with task 1;
# only the projection method is run. The thesis: *"The controller maintains the distance between
# the end-effector point ξ1 and the desired reference point ξ1† under 0.01m. At the same time,
# the second task is partially achieved [...]. It is achieved with the minimum possible error and
# without inducing any disturbance on the first task: the task hierarchy is respected."*
#
# Check that the task-1 error stays under the precision while the task-2 error settles at the
# geometric optimum (`task2_gap_to_optimum`). A learnt model can bring the wrist *closer* than the
# optimum only by giving up some of task 1: a negative gap goes with a task-1 error above 0.01 m.

# %%
show_case("over", "fig4_6")
show_case("over", "fig4_7")

# %%
display(metrics_table("over"))

# %%
# Rebuilt from timeseries.parquet: both task errors over time.
fig, ax = plt.subplots(figsize=(8, 3.5))
for model in case_models("over"):
    ts = pd.read_parquet(seed_dirs("over", model)[0] / "timeseries.parquet")
    ax.plot(ts["t"], ts["err1"], label=f"task 1 (end-effector), {model}")
    ax.plot(ts["t"], ts["err2"], "--", label=f"task 2 (wrist), {model}")
ax.axhline(PRECISION, color="k", ls=":", label="precision 0.01 m")
ax.set(xlabel="t (s)", ylabel="error (m)", yscale="log")
ax.legend(fontsize=7)
fig.tight_layout()

# %% [markdown]
# ## Which reading of Table 4.1 explains §4.3.2-4.3.3, and why
#
# The learnt-model runs of §4.3.2-4.3.3 differ from the analytic ones for three reasons that the
# ablation separates, one change at a time from the §4.3 run: how long the random bootstrap was,
# whether the loop is closed on the measured position or on the model's own ξ̂ (§3.4: with a
# learnt model *"the controlled point is perceived at another position"*), and whether the models
# keep learning during control. Each cell is judged with the criterion of the ledger's claim, seed
# by seed (yes / partly / no).

# %%
adir = CH4 / "lwpr_readings"
if (adir / "ablation.md").is_file():
    show(adir / "ablation.png")
    display(Markdown((adir / "ablation.md").read_text()))
else:
    print("this profile ran no ablation (it needs an LWPR model)")

# %%
# Rebuilt from the ablation's time series: task-1 error of the over-constrained case, seed 0,
# for every setting of each reading.
fig, axes = plt.subplots(1, max(len(READINGS), 1), figsize=(11, 3.5), sharey=True,
                         squeeze=False)
for ax, model in zip(axes[0], READINGS):
    for d in sorted((CH4 / model / "ablation" / "over").glob("*/seed0")):
        ts = pd.read_parquet(d / "timeseries.parquet")
        ax.plot(ts["t"], ts["err1"], lw=0.8, label=d.parent.name)
    ax.axhline(PRECISION, color="k", ls=":")
    ax.set(xlabel="t (s)", yscale="log", title=f"{model}: task 1, over-constrained")
    ax.legend(fontsize=6)
axes[0][0].set_ylabel("end-effector error (m)")
fig.tight_layout()

# %% [markdown]
# ## §4.4 Learning the velocity kinematics with XCSF (Fig 4.8-4.10)
#
# XCSF learns ν = J(q)·q̇ directly: conditions on q, linear models on q̇, so each classifier's
# model is a local Jacobian (§3.1.2). No bootstrap: the model learns online while the arm reaches
# random goals (ε0 = 0.1, 350 micro-classifiers, compaction from iteration 100,000 of 150,000 in
# the full profile). The thesis: *"after compaction, the prediction error gets very low"*, *"the
# number of macro-classifiers drastically decreases during the compaction stage"*, *"The system
# goes straight to all new goals with different operational gain values"* and, for the
# point-to-point task learnt from scratch, *"After 40 seconds, the trajectories gets straight."*
#
# An empty population predicts Ĵ = 0, which would leave the arm still; a small seeded
# exploration noise on q̇* starts the learning (our choice, see `claims.yaml`).
#
# Below the thesis figures: why Fig 4.9's goals are missed (each classified: timeout too short,
# singular, slow or stalled; `kp/misses.csv`), Fig 4.10 over every seed (`under_seeds.csv`), and
# the same learner on i.i.d. random samples (`iid/`), which tells the stream from the learner.

# %%
xdir = CH4 / "xcsf"
if (xdir / "fig4_8.png").is_file():
    show(xdir / "fig4_8.png")
    show(xdir / "fig4_9.png")
    for extra in ("fig4_9_misses.png", "fig4_10_seeds.png", "fig4_10_deviation.png"):
        if (xdir / extra).is_file():
            show(xdir / extra)
    for table in ("kp/misses.csv", "under_seeds.csv"):
        if (xdir / table).is_file():
            display(pd.read_csv(xdir / table))
    rows = []
    for stage in ("reaching", "kp", "iid"):
        for d in sorted((xdir / stage).glob("seed*")):
            run = json.loads((d / "metrics.json").read_text())
            for metric_id, m in run["metrics"].items():
                rows.append({"metric": metric_id, "seed": run["seed"], "value": m["value"]})
    xm = pd.DataFrame(rows).groupby("metric")["value"].agg(["mean", "std", "count"])
    display(xm)
else:
    print("this profile ran no XCSF")

# %%
# Rebuilt from the per-run curves: the MAE of each run around the start of compaction.
if (xdir / "reaching").is_dir():
    fig, ax = plt.subplots(figsize=(8, 3.5))
    for d in sorted((xdir / "reaching").glob("seed*")):
        c = pd.read_csv(d / "curve.csv")
        ax.plot(c["iteration"], c["mae_x"], lw=0.8, label=d.name)
    ax.set(xlabel="iteration", ylabel="MAE of ν̂_x (m/s)", title="every run of Fig 4.8")
    ax.legend(fontsize=6, ncol=4)
    fig.tight_layout()

# %% [markdown]
# ## What the thesis left undone: LWPR and XCSF on identical data
#
# §4.5: *"a direct comparison of the performance of LWPR and XCSF is difficult"* — different
# data (a random bootstrap for LWPR, online reaching for XCSF), different error spaces (positions
# for LWPR, velocities for XCSF), different tuning efforts. Here both learners get the same two
# streams and are scored in the same space, the NMSE of Ĵ(q)·q̇, at comparable model sizes; the
# Jacobian learnt directly (XCSF, `xcsf_vel`) is also set against the Jacobian of a learnt
# position model (LWPR, `lwpr_pos` and `lwpr_raw_pos` for the two readings of Table 4.1, and
# XCSF the same way, `xcsf_pos`). The verdicts below are
# computed from the table, not written by hand.

# %%
cdir = CH4 / "compare"
if (cdir / "comparison.csv").is_file():
    show(cdir / "comparison.png")
    display(Markdown((cdir / "comparison.md").read_text()))
else:
    print("this profile ran no comparison (it needs both lwpr and xcsf)")

# %% [markdown]
# ## Reading the runs yourself: one seed, one ledger number, two learners
#
# Every number above is read from files you can open. Each run folder
# `ch4/<model>/<case>/seed<k>/` holds `timeseries.parquet` (one row per 10 ms step and method:
# t, q, q̇, τ, the elbow, wrist and end-effector positions, the goals and the task errors `err1`,
# `err2`) and its `metrics.json`; the pipeline gathers the metrics of every run in
# `metrics_runs.csv` (one row per metric and seed), from which `claims.csv` is computed. Below:
# the time series of seed `SEED` (first cell), one ledger row recomputed from the runs, and the
# learners side by side. A file the profile did not make is named as missing.

# %%
# Seed SEED's time series in every case: the end-effector path (under-constrained), and the
# task errors of the fully and over-constrained cases (projection method), one line per model.
fig, axes = plt.subplots(1, 3, figsize=(12, 3.6))
for model in MODELS:
    for ax, case in zip(axes, ("under", "full", "over")):
        path = CH4 / model / case / f"seed{SEED}" / "timeseries.parquet"
        if not path.is_file():
            if (CH4 / model / case).is_dir():
                print(f"missing: {path} (seeds of {model}, {case}: "
                      f"{[d.name for d in seed_dirs(case, model)]})")
            continue
        ts = pd.read_parquet(path)
        ts = ts[ts["method"] == ts["method"].iloc[0]]  # rmrc, or projection
        if case == "under":
            ax.plot(ts.ee_x, ts.ee_y, lw=0.8, label=model)
        else:
            line, = ax.plot(ts.t, ts.err1, lw=0.8, label=f"{model}, task 1")
            ax.plot(ts.t, ts.err2, lw=0.8, ls="--", color=line.get_color(),
                    label=f"{model}, task 2")
axes[0].set(xlabel="x (m)", ylabel="y (m)", title=f"under: end-effector path, seed {SEED}")
for ax, case in zip(axes[1:], ("full", "over")):
    ax.axhline(PRECISION, color="k", ls=":", lw=0.8)
    ax.set(xlabel="t (s)", ylabel="error (m)", yscale="log",
           title=f"{case}: task errors, seed {SEED}")
for ax in axes:
    ax.legend(fontsize=6)
fig.tight_layout()
plt.show()

# %% [markdown]
# ### One ledger number, recomputed
#
# `claims.csv` gives, per claim and model, the mean and the sample standard deviation (ddof=1;
# 0 for a single run) over seeds of the claim's metric (its template is in
# `workflow/config/claims.yaml`), the number of runs, and the verdict of the claim's criterion
# applied to each run (`reproduced` if it holds on all, `partly` on some, `not_reproduced` on
# none). The cells below take the §4.3.3 claim *"The controller maintains the distance [...]
# under 0.01m"* (`ch4.over.task1_err_after_1s`, the largest task-1 error after 1 s) for the
# first LWPR reading, recompute each run's value from its time series, then the ledger's row
# from the runs, and check both. Change `CLAIM` and `CLAIM_MODEL` to check another row.

# %%
import math

import numpy as np
import yaml

CHAPTER = 4
runs_csv = RESULTS / "metrics_runs.csv"
if runs_csv.is_file():  # empty value cells are runs that could not measure the metric (NaN)
    per_run = pd.read_csv(runs_csv, keep_default_na=False, na_values={"value": [""]},
                          dtype={"metric_id": str, "model": str, "value": float})
    chapter_runs = per_run[per_run.chapter == CHAPTER]
    print(f"{runs_csv.name}: {len(chapter_runs)} values of chapter {CHAPTER} "
          f"({chapter_runs.metric_id.nunique()} metrics); seeds per model: "
          f"{chapter_runs.groupby('model').seed.nunique().to_dict()}")
else:
    per_run = chapter_runs = None
    print(f"missing: {runs_csv} (the pipeline's aggregate_metrics step has not run)")
ledger_all = pd.read_csv(RESULTS / "claims.csv") if (RESULTS / "claims.csv").is_file() else None


def criterion_holds(crit, x):
    """A claim's criterion (claims.yaml) on one run's value; NaN never meets it."""
    if math.isnan(x):
        return False
    if crit["op"] == "between":
        return crit["low"] <= x <= crit["high"]
    if crit["op"] == "abs<=":
        return abs(x) <= crit["value"]
    ops = {"<=": x <= crit["value"], ">=": x >= crit["value"], "<": x < crit["value"],
           ">": x > crit["value"]}
    return ops[crit["op"]]


def recompute(claim_id, model):
    """A ledger row from the per-run values: (metric id, its runs, mean, std, n, verdict)."""
    claims = yaml.safe_load((ROOT / "workflow/config/claims.yaml").read_text(encoding="utf-8"))
    claim = next(c for c in claims if c["id"] == claim_id)
    metric = claim["metric"].format(model=model)
    runs = per_run[per_run.metric_id == metric].sort_values("seed")
    values = runs["value"].to_numpy(float)
    n = len(values)
    mean = float(np.mean(values)) if n else math.nan
    std = float(np.std(values, ddof=1)) if n > 1 else 0.0
    if claim.get("thesis_value") is None or claim.get("criterion") is None:
        verdict = "no_thesis_value"
    else:
        holds = [criterion_holds(claim["criterion"], v) for v in values]
        verdict = "reproduced" if all(holds) else "partly" if any(holds) else "not_reproduced"
    return metric, runs, mean, std, n, verdict


def same(a, b):
    """The same number to 12 digits (NaN, a run that could not measure, equals NaN)."""
    a, b = float(a), float(b)
    return (math.isnan(a) and math.isnan(b)) or math.isclose(a, b, rel_tol=1e-12, abs_tol=0.0)


def check_ledger_row(claim_id, model):
    """Recompute a ledger row, assert it equals claims.csv's, and say so."""
    if per_run is None or ledger_all is None:
        print("missing: metrics_runs.csv or claims.csv (the pipeline has not finished)")
        return
    row = ledger_all[(ledger_all.claim_id == claim_id) & (ledger_all.model == model)]
    if row.empty or row.verdict.iloc[0] == "not_run":
        print(f"missing: no runs of {claim_id} for {model} in this profile")
        return
    led = row.iloc[0]
    metric, runs, mean, std, n, verdict = recompute(claim_id, model)
    display(runs[["metric_id", "seed", "value", "unit"]])
    where = f"{claim_id} ({model})"
    assert n == led.n_runs, f"{where}: {n} runs in metrics_runs.csv, the ledger has {led.n_runs}"
    assert same(mean, led.reproduced_mean), \
        f"{where}: mean {mean!r} recomputed, the ledger has {led.reproduced_mean!r}"
    assert same(std, led.reproduced_std), \
        f"{where}: std {std!r} recomputed, the ledger has {led.reproduced_std!r}"
    assert verdict == led.verdict, \
        f"{where}: verdict {verdict} recomputed, the ledger has {led.verdict}"
    print(f"{where}: {metric} over {n} run(s): mean {mean:.6g}, std {std:.3g}, verdict {verdict} "
          f"-- matches the ledger (claims.csv: {led.reproduced_mean:.6g} ± "
          f"{led.reproduced_std:.3g}, n={led.n_runs}, {led.verdict})")

# %%
CLAIM = "ch4.over.task1_err_after_1s"
CLAIM_MODEL = (READINGS or ["analytic"])[0]  # lwpr where it ran

# %%
# Each run's value from its time series: the largest task-1 error at t ≥ 1 s (the settling
# time of §4.3.3), against the value the run wrote to metrics.json / metrics_runs.csv.
if per_run is not None and (CH4 / CLAIM_MODEL / "over").is_dir():
    for d in seed_dirs("over", CLAIM_MODEL):
        ts = pd.read_parquet(d / "timeseries.parquet")
        from_series = float(ts.loc[ts.t >= SETTLE - 1e-9, "err1"].max())
        stored = per_run.loc[(per_run.metric_id == f"ch4.over.{CLAIM_MODEL}.task1_err_after_1s")
                             & (per_run.seed == int(d.name[4:])), "value"]
        assert len(stored) == 1 and same(from_series, stored.iloc[0]), (d, from_series, stored)
        print(f"{CLAIM_MODEL}, {d.name}: max err1 after {SETTLE:g} s = {from_series:.6g} m, "
              "as in metrics_runs.csv")
else:
    print(f"missing: {CH4 / CLAIM_MODEL / 'over'} or metrics_runs.csv")

# %%
check_ledger_row(CLAIM, CLAIM_MODEL)

# %% [markdown]
# ### LWPR and XCSF side by side (§4.3.1 and §4.4, the point-to-point task)
#
# Both learners drive the same under-constrained reaching task: LWPR from a 2000-sample random
# bootstrap, XCSF from an empty population. Per seed, from `metrics_runs.csv`: the largest
# error at the goals, the final straightness (path length over straight distance, 1 is a
# straight line) and the final deviation from the straight segment; then seed `SEED`'s paths.

# %%
LEARNERS = [m for m in ("analytic", "lwpr", "lwpr_raw", "xcsf") if m in case_models("under")]
if per_run is not None:
    under = per_run[(per_run.chapter == 4) & (per_run.case == "under")
                    & per_run.model.isin(LEARNERS)].copy()
    under["metric"] = [m.rsplit(".", 1)[1] for m in under.metric_id]
    keep = ["reach_err_max", "straightness_final", "deviation_final"]
    side = under[under.metric.isin(keep)].pivot_table(index=["model", "seed"], columns="metric",
                                                     values="value")
    display(side)
    display(side.groupby("model").agg(["mean", "std"]))
fig, axes = plt.subplots(1, len(LEARNERS), figsize=(3.2 * len(LEARNERS), 3.2), squeeze=False,
                         sharex=True, sharey=True)
for ax, model in zip(axes[0], LEARNERS):
    path = CH4 / model / "under" / f"seed{SEED}" / "timeseries.parquet"
    if path.is_file():
        ts = pd.read_parquet(path)
        ax.plot(ts.ee_x, ts.ee_y, lw=0.7)
        ax.plot(ts.goal1_x, ts.goal1_y, "k+", ms=8)
    else:
        print(f"missing: {path}")
    ax.set(title=f"{model}, seed {SEED}", xlabel="x (m)")
axes[0][0].set_ylabel("y (m)")
fig.tight_layout()
plt.show()

# %% [markdown]
# ## Changing things
#
# The numbers above come from `workflow/config/<profile>.yaml`. Change a value there (or pass
# `--config` to Snakemake), rerun `make reproduce PROFILE=quick`: Snakemake reruns only the jobs
# whose parameters changed, and this notebook is executed again on the new results.
