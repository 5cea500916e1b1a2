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
# # Chapter 6 — learnt inverse dynamics under torque control (Salaün 2010)
#
# This notebook reads what the pipeline produced for chapter 6 of *Learning models to control
# redundancy in robotics*: LWPR learning the inverse dynamics of the 3-DOF arm from random states
# (§6.1.1, Fig 6.1, Table 6.1), two compatible tasks under torque control with the exact and the
# learnt inverse dynamics and kinematics (Fig 6.2-6.4, Algorithm 5), XCSF learning the inverse
# dynamics while the arm reaches random goals (§6.1.2, Fig 6.5) and controlling with it (Fig
# 6.6), the 2-DOF arm adapting to an unknown 30 N force and its after-effects (§6.2, Fig 6.7-6.8,
# Algorithm 6) with LWPR and XCSF, the kinematics and dynamics learnt at once (§6.3) and the
# models' sizes. Each section quotes the thesis, shows the figures made here and the measured
# numbers; the ledger rows close. A stage not run in this profile is reported as missing. The
# last section reads the runs directly: one seed's time series with each learner, their scores
# side by side, and one ledger number recomputed from the per-run values (and checked).
#
# Run the pipeline first (`make reproduce PROFILE=quick`), or execute this notebook with
# `papermill notebooks/ch6_dynamics.ipynb out.ipynb -p PROFILE quick`.

# %% tags=["parameters"]
PROFILE = None  # which results/<PROFILE>/ to read; None: full if it has run, else quick
RESULTS = None  # folder of the results; None -> results/<PROFILE> under the project root
SEED = 0  # the run whose time series the last section plots

# %%
from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd
from IPython.display import Image, display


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
CH6 = RESULTS / "ch6"
if not CH6.is_dir():
    print(f"no chapter 6 results under {RESULTS}: run `make reproduce PROFILE={PROFILE}` "
          f"(or `redlearn run --profile {PROFILE} --chapter 6`) first")


def show(path):
    """Display a figure the pipeline made, or say that its stage has not run."""
    path = Path(path)
    if path.is_file():
        print(path.relative_to(ROOT) if path.is_relative_to(ROOT) else path)
        display(Image(filename=str(path)))
    else:
        print(f"missing: {path} (its stage has not run in this profile)")


def table(path, **kw):
    """A stored table, or None (and a note) if its stage has not run."""
    path = Path(path)
    if not path.is_file():
        print(f"missing: {path}")
        return None
    return pd.read_csv(path, **kw)


print("results:", RESULTS)

# %% [markdown]
# ## Fig 6.1 — LWPR inverse dynamics from random states (§6.1.1)
#
# > Given the selected parameters, the approximated model is stabilized both in terms of
# > prediction error and in term of number of receptive fields after 3.10^4 training samples.
# > One can see that the normalized error is stabilized approximatively to 0.4. [...] prevents
# > the number of receptive fields to grow above 2300.

# %%
show(CH6 / "lwpr/id_bootstrap/fig6_1.png")
summary = table(CH6 / "lwpr/id_bootstrap/summary.csv")
if summary is not None:
    last = summary.iloc[-1]
    print(f"last checkpoint, {int(last.n_samples)} samples: NMAE of τ1 "
          f"{last.nmae_tau1_mean:.3f}, receptive fields {last.rfs_max_mean:.0f} (largest "
          "output); the ledger's level is the mean over the last stability window")
    # re-plot from the stored table: the NMSE of each torque (1 = no better than its mean)
    fig, ax = plt.subplots(figsize=(5.5, 3.2))
    for j in (1, 2, 3):
        ax.plot(summary.n_samples, summary[f"nmse_tau{j}_mean"], label=f"τ{j}")
    ax.axhline(1.0, color="0.5", ls=":")
    ax.set_xlabel("random samples")
    ax.set_ylabel("NMSE on held-out states")
    ax.legend()
    plt.show()

# %% [markdown]
# ## Fig 6.2-6.4 — two compatible tasks under torque control (Algorithm 5)
#
# > After few forward and backward movements, it becomes possible to control the system as
# > accurately as with the analytical model. [...] The errors, inferior to 0.015m, are due to
# > the limited precision of the dynamics model.
#
# The exact inverse dynamics is the baseline; the LWPR model is bootstrapped on random states,
# refined along the task while the exact one drives, then tested alone (learning on).
# `docs/ch6.md` explains what the numbers show.

# %%
show(CH6 / "tasks/fig6_2.png")
show(CH6 / "tasks/fig6_3.png")
show(CH6 / "tasks/fig6_4.png")
refinement = table(CH6 / "tasks/refinement.csv")
if refinement is not None:
    display(refinement.groupby("refine_movements")[["ee_err_max", "ee_err_mean", "rfs_max"]]
            .agg(["mean", "std"]))

# %% [markdown]
# The third condition, learnt kinematics, runs chapter 4's LWPR models of each reading of Table
# 4.1 with the seed's refined inverse dynamics; the per-seed scores of every condition:

# %%
import json

rows = []
for path in sorted((CH6 / "tasks").glob("seed*/metrics_*.json")):
    data = json.loads(path.read_text())
    for key, m in data["metrics"].items():
        if key.endswith((".ee_err_max", ".ee_err_mean")):
            rows.append({"seed": data["seed"], "condition": data["model"],
                         "metric": key.rsplit(".", 1)[1], "value": m["value"]})
if rows:
    display(pd.DataFrame(rows).pivot_table(index="condition", columns="metric",
                                           values="value", aggfunc=["mean", "std"]))
else:
    print("missing: the Fig 6.2-6.4 stage has not run in this profile")

# %% [markdown]
# ## Fig 6.5-6.6 — XCSF inverse dynamics (§6.1.2)
#
# > The number of micro-classifiers increases until it stabilizes at its maximum value. [...]
# > The performed trajectory evolves until reaching a quasi-straight line.

# %%
show(CH6 / "xcsf/id/fig6_5.png")
show(CH6 / "xcsf/p2p/seed0/fig6_6.png")

# %% [markdown]
# ## Fig 6.7-6.8 — an unknown force, adaptation and after-effects (§6.2, Algorithm 6)
#
# > When the learning algorithm is off, the deviation is not compensated for. However, when
# > learning is active, [...] after a short time, the learnt model is adapted to the new
# > encountered force and compensates for it. [...] The end-effector takes an average of 0.4s to
# > go from a point to another and it takes approximately 20 seconds to get back to a straight
# > trajectory. [...] XCSF requires more time to perform an adaptation in comparison to LWPR.
#
# The 2-DOF arm, τ^perturb = Jᵀf; LWPR (Table 6.1, w_prune 0.9) as the thesis, XCSF beside it
# (the thesis shows no XCSF result), both bootstrapped on the same random states without the
# force. The analytic ID is the reference: it does not know the force either.

# %%
for learner in ("lwpr", "xcsf"):
    show(CH6 / f"perturbation/{learner}/fig6_7.png")
    show(CH6 / f"perturbation/{learner}/fig6_8.png")
    reaches = table(CH6 / f"perturbation/{learner}/reaches.csv")
    if reaches is not None:
        done = reaches[reaches.complete]
        print(learner, "completed reaches per run and phase, median vertical deviation (m), "
              "share of reaches with the arm lost:")
        display(done.groupby(["run", "phase"]).agg(reaches=("reach", "size"),
                                                    v_dev_median=("v_dev", "median"),
                                                    lost=("lost", "mean")))

# %% [markdown]
# ## The readings of the thesis's setup, and learners that learn the inverse dynamics well
#
# Not in the thesis (issue 26). Each reading of `ch6.readings` changes one thing of the printed
# setup (Table 6.1's LWPR, PyBullet's explicit integration, the deadbeat q̈* = (q̇* − q̇)/dt, the
# measured q̈ learnt, the refinement with init_D 5) and goes through the stages it changes; SSGPR
# (random features and recursive least squares) and the semiparametric model (the rigid-body
# regressor with RLS on its inertial parameters and an SSGPR of the residual) go through all of
# them. One row per reading, the seeds summarised (a/b: seeds of b that meet the thesis's figure):

# %%
readings = table(CH6 / "readings.csv")
if readings is not None:
    display(readings.set_index("model"))
show(CH6 / "readings/fig6_1_learners.png")
show(CH6 / "readings/fig6_2_readings.png")
show(CH6 / "readings/fig6_4_readings.png")
show(CH6 / "readings/fig6_5_6_learners.png")

# %% [markdown]
# ## Why a learnt inverse dynamics keeps or loses the arm: the stability margin
#
# Algorithms 5-6 command q̈* = K_v (q̇* − q̇) with K_v = 1/dt. With a model τ̂ ≈ Â q̈ + b̂, one step
# of PyBullet's integration multiplies the joint-velocity error by I − K_v dt A⁻¹Â (A the true
# inertia): the loop is stable only if the spectral radius ρ of that matrix is below 1, i.e. every
# eigenvalue of A⁻¹Â lies in (0, 2). Every task and perturbation run records ρ and Â along it
# (`stability*.parquet`); the plots below are rebuilt from those files (the pipeline's own figures
# are in `ch6/stability/`).

# %%
import numpy as np


def stability_runs(pattern):
    """{model: [frame per seed]} of the stability files matching ``pattern`` under ch6/."""
    out = {}
    for path in sorted(CH6.glob(pattern)):
        rel = path.relative_to(CH6).parts
        if rel[0] != "tasks":
            name = rel[1]
        elif rel[1] != path.parent.name:
            name = rel[1]
        else:
            name = path.stem.split("_", 1)[1]
        f = pd.read_parquet(path)
        if "refine_movements" in f:
            f = f[f.refine_movements == f.refine_movements.max()]
        out.setdefault(name, []).append(f)
    return out


tasks = {**stability_runs("tasks/seed*/stability_lwpr.parquet"),
         **stability_runs("tasks/*/seed*/stability.parquet")}
pert = stability_runs("perturbation/*/seed*/stability_on.parquet")
for title, groups in (("Fig 6.2-6.4, the most refined model's test", tasks),
                      ("Fig 6.7-6.8, under the force, learning on", pert)):
    if not groups:
        print(f"missing: no stability records of {title}")
        continue
    fig, ax = plt.subplots(figsize=(8, 3.6))
    for name, frames in groups.items():
        med = pd.concat([f.set_index("t").rho for f in frames], axis=1).median(axis=1)
        ax.plot(med.index, np.clip(med.to_numpy(), 1e-6, 1e4), lw=1, label=name)
    ax.axhline(1.0, color="k", ls="--", lw=0.8)
    ax.set_yscale("log")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("ρ, median over seeds")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.0, 0.5))
    plt.show()
    rows = [{"model": n, "median ρ": float(np.nanmedian(pd.concat(fr).rho)),
             "share of the run with ρ ≥ 1": float(np.mean(pd.concat(fr).rho >= 1.0)),
             "smallest Re eig(A⁻¹Â)": float(np.nanmin(pd.concat(fr).eig1_re))}
            for n, fr in groups.items()]
    display(pd.DataFrame(rows).set_index("model"))

# %% [markdown]
# The learnt inertia against the true one, along the first seed's test of each model: the
# diagonal of Â over that of A (1 is exact; below 0 the model has the wrong sign of inertia).

# %%
if tasks:
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.2), sharey=True)
    for j, ax in enumerate(axes, start=1):
        for name, frames in tasks.items():
            f = frames[0]
            ax.plot(f.t, f[f"Ahat{j}{j}"] / f[f"A{j}{j}"], lw=1, label=name)
        ax.axhline(1.0, color="k", lw=0.8, ls=":")
        ax.set_yscale("symlog", linthresh=0.1)
        ax.set_title(f"Â{j}{j} / A{j}{j}", fontsize=10)
        ax.set_xlabel("t (s)")
    axes[0].legend(fontsize=6)
    plt.show()

# %% [markdown]
# ## §6.3 — kinematics and dynamics learnt at once, and the models' sizes
#
# > learning simultaneously both models should be possible as they are defined on different
# > spaces [...] While LWPR uses 2300 receptive fields to learn an inverse dynamic model for
# > each of the three dimensions, [...] XCSF only uses 1000 classifiers.

# %%
show(CH6 / "joint/schedules.png")
sizes = RESULTS / "ch6/sizes.md"
print(sizes.read_text() if sizes.is_file() else f"missing: {sizes}")

# %% [markdown]
# ## The claims ledger, chapter 6
#
# Every quantitative statement of chapter 6 is a row of `claims.csv` per model, with the
# criterion our reading of the thesis's words gives and the verdict; the notes are in
# `workflow/config/claims.yaml`.

# %%
ledger = table(RESULTS / "claims.csv")
if ledger is not None:
    ch6 = ledger[ledger.chapter == 6]
    display(ch6[["claim_id", "model", "thesis_value", "reproduced_mean", "reproduced_std",
                 "n_runs", "verdict"]])

# %% [markdown]
# ## Reading the runs yourself: one seed, the learners side by side, one ledger number
#
# The time series are parquet files: the Fig 6.2-6.4 test of each inverse dynamics model in
# `ch6/tasks/seed<k>/<model>.parquet` (analytic and LWPR; SSGPR and the semiparametric model in
# `ch6/tasks/<model>/seed<k>/<model>.parquet`: t, q, τ, the wrist and end-effector positions,
# the wrist's goal and the task errors `err1`, `err2`), and the §6.2 runs under the force in
# `ch6/perturbation/<learner>/seed<k>/on.parquet` (learning on; `off.parquet` learning off: t, q,
# q̇, τ, the end-effector, the goal and whether the force acts). Every run's metrics are gathered
# in `metrics_runs.csv`, from which `claims.csv` is computed. Below: seed `SEED` (first cell)
# with each learner, the learners' per-run scores side by side, and one ledger row recomputed.

# %%
import math

import numpy as np
import yaml

CHAPTER = 6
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
# Seed SEED's Fig 6.2-6.4 test with each inverse dynamics: the end-effector error (task 1,
# held on its goal) against the thesis's 0.015 m, and the wrist's error (task 2, moving).
ID_MODELS = {"analytic": CH6 / "tasks" / f"seed{SEED}" / "analytic.parquet",
             "lwpr": CH6 / "tasks" / f"seed{SEED}" / "lwpr.parquet",
             "ssgpr": CH6 / "tasks" / "ssgpr" / f"seed{SEED}" / "ssgpr.parquet",
             "semiparametric": CH6 / "tasks" / "semiparametric" / f"seed{SEED}" /
             "semiparametric.parquet"}
fig, axes = plt.subplots(1, 2, figsize=(11, 3.6), sharey=True)
for model, path in ID_MODELS.items():
    if not path.is_file():
        print(f"missing: {path} (its stage has not run in this profile)")
        continue
    ts = pd.read_parquet(path)
    axes[0].plot(ts.t, ts.err1, lw=0.8, label=model)
    axes[1].plot(ts.t, ts.err2, lw=0.8, label=model)
    if ts.err1.max() > 0.2:
        print(f"{model}: the end-effector strays up to {ts.err1.max():.2f} m from its goal "
              "(the arm is lost)")
axes[0].axhline(0.015, color="k", ls=":", lw=0.8, label="0.015 m (§6.1.1)")
axes[0].set(ylabel="error (m)", yscale="log", title=f"task 1 (end-effector), seed {SEED}")
axes[1].set(title=f"task 2 (wrist), seed {SEED}")
for ax in axes:
    ax.set_xlabel("t (s)")
    ax.legend(fontsize=7)
fig.tight_layout()
plt.show()
if chapter_runs is not None:
    tasks = chapter_runs[(chapter_runs.case == "tasks")
                         & chapter_runs.model.isin(list(ID_MODELS))].copy()
    tasks["metric"] = [m.rsplit(".", 1)[1] for m in tasks.metric_id]
    tasks = tasks[tasks.metric.isin(["ee_err_max", "ee_err_mean"])]
    if len(tasks):
        display(tasks.pivot_table(index=["model", "seed"], columns="metric", values="value"))

# %%
# Seed SEED under the unknown force (§6.2, learning on): each learner's end-effector path, the
# samples where the force acts in colour, and the per-run deviations from metrics_runs.csv.
LEARNERS = ("lwpr", "xcsf", "ssgpr", "semiparametric")
paths = {m: CH6 / "perturbation" / m / f"seed{SEED}" / "on.parquet" for m in LEARNERS}
ran = {m: p for m, p in paths.items() if p.is_file()}
for m in set(paths) - set(ran):
    print(f"missing: {paths[m]} (its stage has not run in this profile)")
if ran:
    fig, axes = plt.subplots(1, len(ran), figsize=(3.2 * len(ran), 3.2), squeeze=False)
    for ax, (model, path) in zip(axes[0], ran.items()):
        ts = pd.read_parquet(path)
        ax.plot(ts.ee_x, ts.ee_y, color="0.6", lw=0.6, label="no force")
        on = ts[ts.force_on.astype(bool)]
        ax.plot(on.ee_x, on.ee_y, ".", ms=1, label="force on")
        ax.set(title=f"{model}, seed {SEED}", xlabel="x (m)")
    axes[0][0].set_ylabel("y (m)")
    axes[0][0].legend(fontsize=7, markerscale=6)
    fig.tight_layout()
    plt.show()
if chapter_runs is not None:
    pert = chapter_runs[(chapter_runs.case == "perturb") & chapter_runs.model.isin(LEARNERS)].copy()
    pert["metric"] = [m.rsplit(".", 1)[1] for m in pert.metric_id]
    pert = pert[pert.metric.isin(["off_dev_last", "on_dev_fifth", "after_dev_first"])]
    if len(pert):
        display(pert.pivot_table(index=["model", "seed"], columns="metric", values="value"))
    else:
        print("missing: no §6.2 runs of the learners in metrics_runs.csv")

# %% [markdown]
# ### One ledger number, recomputed
#
# `claims.csv` gives, per claim and model, the mean and the sample standard deviation (ddof=1;
# 0 for a single run) over seeds of the claim's metric (its template is in
# `workflow/config/claims.yaml`), the number of runs, and the verdict of the claim's criterion
# applied to each run (`reproduced` if it holds on all, `partly` on some, `not_reproduced` on
# none). The cell recomputes Fig 6.1's *"the normalized error is stabilized approximatively to
# 0.4"* (`ch6.id_bootstrap.nmae_tau1`, the NMAE of τ1 at the end of the random bootstrap) for
# LWPR from `metrics_runs.csv` and checks it against the ledger; change `CLAIM` and
# `CLAIM_MODEL` to check another row.

# %%
CLAIM, CLAIM_MODEL = "ch6.id_bootstrap.nmae_tau1", "lwpr"
check_ledger_row(CLAIM, CLAIM_MODEL)
