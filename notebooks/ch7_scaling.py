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
# # Chapter 7 — beyond 10 degrees of freedom (Salaün 2010, §7.2.2; not in the thesis)
#
# The thesis ends on its own limit:
#
# > preliminary investigations tend to indicate that going beyond 10 degrees of freedom, within a
# > reasonable amount of time, is still out of reach with the current methods (§7.2.2)
#
# and names two ways past it: "learning local models of sub-part of systems and finding a way to
# represent how these smaller models are coupled together", and active exploration, "probably a
# more general way to reduce the learning complexity". This notebook reads the `ch7` stage: iCub
# v1's upper body reduced to 4 joints (chapter 5's left arm), 7 (with the wrist), 10 (torso +
# left arm), 17 (+ right arm) and 20 (+ neck); each task's velocity kinematics (each hand's
# position, and on 20 joints the head's gaze direction) learnt by LWPR (one model of the whole
# chain), by LWPR per sub-chain composed by the chain rule (`lwpr_composed`), by XCSF or by
# SSGPR; from the random bootstrap, from goal babbling, or from goals chosen by learning
# progress; and at each sample budget, learning off, held-out goal pairs for both hands reached
# by the k-task projection (left hand, right hand, gaze, posture) and the learnt Jacobians'
# error on held-out configurations. A stage not run in this profile is reported as missing; the last
# section reads the runs directly and recomputes one ledger number.
#
# Run the pipeline first (`make reproduce PROFILE=quick`), or execute this notebook with
# `papermill notebooks/ch7_scaling.ipynb out.ipynb -p PROFILE quick`.

# %% tags=["parameters"]
PROFILE = None  # which results/<PROFILE>/ to read; None: full if it has run, else quick
RESULTS = None  # folder of the results; None -> results/<PROFILE> under the project root
SEED = 0  # the seed whose runs the last section reads

# %%
import json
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
CH7 = RESULTS / "ch7"
if not CH7.is_dir():
    print(f"no chapter 7 results under {RESULTS}: run `make reproduce PROFILE={PROFILE}` "
          f"(or `redlearn run --profile {PROFILE} --chapter 7`) first")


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


def ledger_body(folder):
    """The joints of the body the ledger reads (ch7.ledger_dof, in its per-run files)."""
    for path in sorted(folder.glob("ledger/*/seed*/metrics.json")):
        metrics = json.loads(path.read_text())["metrics"]
        return int(next(v["value"] for k, v in metrics.items() if k.endswith(".dof")))
    return None


print("results:", RESULTS)

# %% [markdown]
# ## The figure the thesis could not make
#
# Per run, the first sample budget from which the stage's criterion (`ch7.criterion`: the
# issue's median final error ≤ 1 cm) holds at every larger budget, and the learning time spent
# by then, against the body's joints (mean over the seeds that met it; the legend counts them).
# `scaling_criterion.csv` has every run's (NaN: not met within the budgets).

# %%
show(CH7 / "scaling.png")
crit = table(CH7 / "scaling_criterion.csv")
if crit is not None:
    display(crit.pivot_table(index=["learner", "exploration"], columns="dof",
                             values="samples", aggfunc="mean"))

# %% [markdown]
# ## Where each learner stops: the reach and the models, budget by budget
#
# The median error forgives a poor model, since the reach closes its loop on the measured hand
# positions. Two finer measures from `scaling.csv`, re-plotted here: the fraction of hands that
# end within 1 cm of their goal (the analytic baseline, exact Jacobians, is the dotted line: the
# reach test's own ceiling) and the learnt Jacobians' relative error, against the samples seen,
# one panel per body.

# %%
rows = table(CH7 / "scaling.csv")
if rows is not None:
    learnt = rows[rows.learner != "analytic"]
    exact = rows[rows.learner == "analytic"].set_index("dof")
    dofs = sorted(learnt.dof.unique())
    fig, axes = plt.subplots(2, len(dofs), figsize=(4.2 * len(dofs), 6.5), sharex=True,
                             squeeze=False)
    for j, dof in enumerate(dofs):
        for (learner, exploration), g in learnt[learnt.dof == dof].groupby(
                ["learner", "exploration"]):
            m = g.groupby("samples")[["reached_fraction", "jacobian_error"]].mean()
            axes[0, j].plot(m.index, m.reached_fraction, "o-", label=f"{learner}, {exploration}")
            axes[1, j].plot(m.index, m.jacobian_error, "o-")
        if dof in exact.index:
            axes[0, j].axhline(exact.loc[dof, "reached_fraction"], ls=":", color="k",
                               label="analytic")
        axes[0, j].set(title=f"{dof} joints", xscale="log", ylim=(0, 1.02))
        axes[1, j].set(xscale="log", yscale="log", xlabel="samples")
    axes[0, 0].set_ylabel("reached within 1 cm")
    axes[1, 0].set_ylabel("Jacobian error (relative)")
    axes[0, 0].legend(fontsize=7)
    fig.tight_layout()
    plt.show()

# %% [markdown]
# ## The goal, on the largest body
#
# At 17 joints (the ledger's body, `ch7.ledger_dof`): a median error ≤ 1 cm with ≤ 10⁵ samples and
# ≤ 10 minutes of learning on one core, for at least one learner and exploration. The learning
# time is the machine's (the `learn_seconds` column: the time in the models' `learn`, and for
# goal babbling the whole babbling, acting and learning interleaved), so the ledger leaves it
# out; it is read here. `arms_contact` is the fraction of reaches in which the two arms came
# into contact (their capsule axes within twice `ch7.collision_radius`): the controller does
# not avoid collisions, they are counted (NaN on a body with one arm); `gaze_rad` the gaze's
# median final angle to its goal on the 20-joint body (NaN without the neck).

# %%
if rows is not None and not learnt.empty:
    ledger_dof = ledger_body(CH7) or int(learnt.dof.max())
    top = learnt[learnt.dof == ledger_dof]
    last = top[top.samples == top.groupby(["learner", "exploration", "seed"]).samples
               .transform("max")]
    # the goal, run by run: median <= 1 cm, <= 1e5 samples, <= 10 min of learning
    last = last.assign(met=(last.median_error_m <= 0.01) & (last.samples <= 1e5)
                       & (last.learn_seconds <= 600))
    goal = last.groupby(["learner", "exploration"]).agg(
        dof=("dof", "first"), seeds=("seed", "count"), seeds_met=("met", "sum"),
        samples=("samples", "max"), median_error_m=("median_error_m", "mean"),
        reached=("reached_fraction", "mean"), jacobian_error=("jacobian_error", "mean"),
        learn_seconds_max=("learn_seconds", "max"), arms_contact=("arms_contact_fraction", "mean"),
        gaze_rad=("median_gaze_error_rad", "mean"))
    display(goal)
    every = goal.index[goal.seeds_met == goal.seeds]
    some = goal.index[(goal.seeds_met > 0) & (goal.seeds_met < goal.seeds)]
    print("goal met on every seed by:", ", ".join(f"{a} ({b})" for a, b in every) or "none")
    print("on some seeds by:", ", ".join(f"{a} ({b})" for a, b in some) or "none")

# %% [markdown]
# ## Chapter 5's numpad and circle on the bigger bodies
#
# The numpad (keys 1-5-9-3) pressed with the left hand while the right hand holds where it
# started (`ch7.board.numpad_dof` joints, 17 in the full profile), and the 2 rad/s circle drawn
# with the left hand, the torso free (`ch7.board.circle_dof`, 10): chapter 5's board, goals,
# gain and scores, the models of each `ch7.board.runs` learner learnt to the largest budget,
# learning off, the loop kinematic (no contact). Seed 0's paths, then every run's scores.

# %%
show(CH7 / "numpad.png")
show(CH7 / "circle.png")
board_rows = []
for path in sorted([*CH7.glob("numpad/*/seed*/metrics.json"),
                    *CH7.glob("circle/*/seed*/metrics.json")]):
    run = json.loads(path.read_text())
    for metric_id, m in run["metrics"].items():
        board_rows.append({"experiment": run["case"], "model": run["model"], "seed": run["seed"],
                           "score": metric_id.rsplit(".", 1)[1], "value": m["value"]})
if board_rows:
    scores = pd.DataFrame(board_rows)
    for experiment, g in scores.groupby("experiment"):
        print(experiment, "(mean over seeds)")
        display(g.pivot_table(index="model", columns="score", values="value", aggfunc="mean"))
else:
    print(f"missing: no board runs under {CH7}")

# %% [markdown]
# ## The claims ledger, chapter 7
#
# The rows of `claims.csv` for chapter 7, on the body of `ch7.ledger_dof` joints (17 in the full
# profile) at the largest budget: the §7.2.2 limit read as "median error above 1 cm" (a learner
# that gets below goes beyond 10 joints, verdict *not reproduced*), the reached fraction
# (reported, no verdict), the sub-chain models against the whole chain's, the active
# explorations against the random bootstrap, and the analytic baseline.

# %%
ledger = table(RESULTS / "claims.csv")
if ledger is not None:
    display(ledger[ledger.chapter == 7][["claim_id", "model", "thesis_value", "reproduced_mean",
                                         "reproduced_std", "n_runs", "verdict"]])

# %% [markdown]
# ## Reading the runs yourself: one seed, one ledger number
#
# Each run `ch7/runs/dof<n>_<learner>_<exploration>_seed<k>.csv` has one row per budget (the
# columns of `scaling.csv`); the ledger's per-run files are
# `ch7/ledger/<learner>-<exploration>/seed<k>/metrics.json`, gathered in `metrics_runs.csv`,
# from which `claims.csv` is computed. Below: seed `SEED`'s runs on the largest body, then one
# ledger row recomputed.

# %%
import math

import numpy as np
import yaml

CHAPTER = 7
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
runs = sorted(CH7.glob(f"runs/dof*_seed{SEED}.csv"))
if not runs:
    print(f"missing: no runs of seed {SEED} under {CH7 / 'runs'}")
else:
    seed_rows = pd.concat([pd.read_csv(p) for p in runs], ignore_index=True)
    top_dof = seed_rows.dof.max()
    display(seed_rows[seed_rows.dof == top_dof].drop(columns=["dof", "seed"]))

# %% [markdown]
# ## On PyBullet: the same models under gravity
#
# The scaling grid's loop is kinematic. The `ch7.backends` jobs run the same reach (the first
# `ch7.backends.n_goals` held-out goal pairs), chapter 5's numpad and circle with the same
# learnt models (largest budget, learning off) on PyBullet: the `simulator` backend (stiff
# position motors, the true joints) and the `robot` backend at 10 joints (quantised, delayed
# encoders, torque-limited velocity motors, no gravity compensation). Each job's
# `timeseries.parquet` holds, for the reach, every goal pair's final hand errors; the table
# sets each seed's median beside the kinematic loop's on the same body and seed (which tests
# all of its `ch7.n_goals` goal pairs).

# %%
show(CH7 / "backends.png")
reach_jobs = sorted(CH7.glob("backends/*/reach_dof*/*/seed*/timeseries.parquet"))
if not reach_jobs:
    print(f"missing: no backend reach under {CH7 / 'backends'} (ch7.backends not run)")
else:
    scaling_rows = table(CH7 / "scaling.csv")
    rows = []
    for path in reach_jobs:
        backend, case, run, seed = path.parts[-5:-1]
        dof, seed = int(case.removeprefix("reach_dof")), int(seed.removeprefix("seed"))
        learner, exploration = run.rsplit("_", 1)
        errors = pd.read_parquet(path)
        hands = errors[errors.task != "gaze"].error
        row = {"backend": backend, "dof": dof, "learner": learner, "exploration": exploration,
               "seed": seed, "median_error_m": hands.median(),
               "reached_fraction": (hands < 0.01).mean()}
        if scaling_rows is not None:
            kin = scaling_rows[(scaling_rows.dof == dof) & (scaling_rows.learner == learner)
                               & (scaling_rows.exploration == exploration)
                               & (scaling_rows.seed == seed)]
            if len(kin):
                last = kin[kin.samples == kin.samples.max()].iloc[0]
                row["kinematic_median_error_m"] = last.median_error_m
                row["kinematic_reached_fraction"] = last.reached_fraction
        rows.append(row)
    display(pd.DataFrame(rows).sort_values(["backend", "dof", "learner", "seed"]))

# %% [markdown]
# ### One ledger number, recomputed
#
# `claims.csv` gives, per claim and model, the mean and the sample standard deviation (ddof=1;
# 0 for a single run) over seeds of the claim's metric (its template is in
# `workflow/config/claims.yaml`), the number of runs, and the verdict of the claim's criterion
# applied to each run (`reproduced` if it holds on all, `partly` on some, `not_reproduced` on
# none). The cell recomputes §7.2.2's *"going beyond 10 degrees of freedom ... is still out of
# reach"* (`ch7.scaling.beyond_10_dof`, the median final error) for the composed sub-chain
# models from the random bootstrap from `metrics_runs.csv` and checks it against the ledger;
# change `CLAIM` and `CLAIM_MODEL` to check another row.

# %%
CLAIM, CLAIM_MODEL = "ch7.scaling.beyond_10_dof", "lwpr_composed-random"
check_ledger_row(CLAIM, CLAIM_MODEL)
