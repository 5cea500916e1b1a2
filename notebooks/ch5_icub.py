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
# # Chapter 5 — the left arm of iCub (Salaün 2010)
#
# This notebook reads what the pipeline produced for chapter 5 of *Learning models to control
# redundancy in robotics*: the 4-joint left arm of iCub (shoulder pitch, roll, yaw, elbow) in
# 3-D, simulated in PyBullet with Pinocchio as the analytic model (KDL's part in the thesis),
# driven by two joint-level backends (`simulator`: stiff torque PIDs with gravity compensation,
# as the thesis's ODE simulator; `robot`: an emulated iCub with velocity PIDs, torque limits,
# encoders and latency). This version holds §5.2 (the LWPR models of the fingertip and the elbow,
# the tuning of init_D and the two readings of the unit of q) and §5.3 (Fig 5.2, two
# incompatible tasks; Fig 5.4, the numpad; Fig 5.6-5.7, the circle; on both backends), then, not
# in the thesis, XCSF beside LWPR, the refinement on the robot, a stiffness sweep and vision
# (§5.4, §7.2.3: the loop closed on iCub's eye cameras, issue 29). A stage
# not run in this profile is reported as missing. The last section reads the runs directly: one
# seed's time series on both backends, their scores side by side, and one ledger number
# recomputed from the per-run values (and checked).
#
# Run the pipeline first (`make reproduce PROFILE=quick`), or execute this notebook with
# `papermill notebooks/ch5_icub.ipynb out.ipynb -p PROFILE quick`.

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
CH5 = RESULTS / "ch5"
if not CH5.is_dir():
    print(f"no chapter 5 results under {RESULTS}: run `make reproduce PROFILE={PROFILE}` "
          f"(or `redlearn run --profile {PROFILE} --chapter 5`) first")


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
# ## §5.2 — initialising the LWPR models
#
# > the $norm_{in}$ parameter is set to the range of motion of each joint (measured in
# > degrees): $norm_{in} = [105.5, 160.8, 117, 111.5]$. $init_D$ is tuned experimentally [...]
# > which corresponds to $init_D = 150$. While evaluating different $init_D$ values, the
# > $update_D$ parameter [...] must be null [...] We consider being precise enough in the
# > prediction with 5.10^4 training samples for the hand kinematic model and 3.10^4 training
# > samples for the elbow kinematic model.
#
# The thesis gives the ranges in degrees but not the unit of q: `degrees` (q / norm_in spans the
# unit cube) and `radians` (q in radians over ranges in degrees) are both swept. The bootstraps
# run the thesis's setting (`lwpr`: update_D on after the sweep) and, not in the thesis, the
# sweep's update_D off kept (`lwpr_fixed_D`).

# %%
show(CH5 / "init/fig5_init.png")
sweep = table(CH5 / "init/sweep_summary.csv")
if sweep is not None:
    display(sweep.pivot_table(index="init_D", columns=["point", "reading"],
                              values="vel_nmse_mean"))
    # re-plot from the stored table: receptive fields against init_D (update_D off)
    fig, ax = plt.subplots(figsize=(5.5, 3.2))
    for (point, reading), g in sweep.groupby(["point", "reading"]):
        ax.plot(g.init_D, g.n_rfs_mean, marker="o", ls="-" if reading == "degrees" else ":",
                label=f"{point}, {reading}")
    ax.set(xscale="log", yscale="log", xlabel="init_D", ylabel="receptive fields per output")
    ax.legend(fontsize=7)
    plt.show()
boot = table(CH5 / "init/bootstrap_summary.csv")
if boot is not None:
    display(boot.groupby(["model", "point"]).tail(1))  # the end of each bootstrap

# %% [markdown]
# ## §5.3, Fig 5.2 — two incompatible tasks, simulator and robot
#
# > The first task in the hierarchy converges sooner than the second one. In simulation, the
# > achievement of the second task induces a transient error in the first task. [...] the
# > operational controller gains have to be lowered for the real robot. [...] high gains
# > amplify the coupling more than low gains.
#
# The fingertip (task 1) and the elbow (task 2) are sent to the same point; the `simulator`
# backend is stiff and gravity compensated, the `robot` one a velocity PID with limited torque,
# encoders and latency. The table gives each run's scores (mean over seeds).

# %%
import json

show(CH5 / "tasks/fig5_2.png")
show(CH5 / "tasks/fig5_2_arm.png")  # the arm in 3-D at the start and the end
rows = []
for path in sorted(CH5.glob("tasks/*/*/seed*/metrics.json")):
    run = json.loads(path.read_text())
    backend = run["case"].removeprefix("tasks_")
    for metric_id, m in run["metrics"].items():
        rows.append({"backend": backend, "model": run["model"], "seed": run["seed"],
                     "metric": metric_id.split(".")[-1], "value": m["value"]})
if rows:
    scores = pd.DataFrame(rows).pivot_table(index=["backend", "model"], columns="metric",
                                            values="value", aggfunc="mean")
    display(scores)
    # re-plot from the stored time series: task 1's error, first seed, both backends
    fig, ax = plt.subplots(figsize=(5.5, 3.2))
    for path in sorted(CH5.glob("tasks/*/*/seed0/timeseries.parquet")):
        ts = pd.read_parquet(path)
        ax.plot(ts.t, ts.err1, label=f"{path.parts[-4]}, {path.parts[-3]}")
    ax.set(xlabel="t (s)", ylabel="fingertip error (m)", yscale="log")
    ax.legend(fontsize=7)
    plt.show()
else:
    print(f"missing: {CH5 / 'tasks'} (its stage has not run in this profile)")

# %% [markdown]
# ## §5.3.1-5.3.2 — the numpad and the circle on the board
#
# > on the real platform, the sequence is well performed with the model learnt in simulation but
# > the obtained trajectories are still far from the straight lines [...] as we get in
# > simulation. [...] in simulation we get a nearly perfect circle whereas the circle obtained
# > with the robot is noisy. [...] the scale of the error is in centimetres in the (x_0, z_0)
# > plane whereas it is in millimetres in [depth].
#
# The board is a contact surface in front of the robot; the table gives each run's scores (mean
# over seeds): keys pressed, the movements' largest deviation from a straight line, and for the
# circle its roundness, in-plane error and depth.

# %%
show(CH5 / "numpad/fig5_4.png")
show(CH5 / "circle/fig5_6.png")
show(CH5 / "circle/fig5_7.png")
for exp in ("numpad", "circle"):
    rows = []
    for path in sorted(CH5.glob(f"{exp}/*/*/seed*/metrics.json")):
        run = json.loads(path.read_text())
        for metric_id, m in run["metrics"].items():
            rows.append({"backend": run["case"].removeprefix(exp + "_"), "model": run["model"],
                         "metric": metric_id.split(".")[-1], "value": m["value"]})
    if rows:
        display(pd.DataFrame(rows).pivot_table(index=["backend", "model"], columns="metric",
                                               values="value", aggfunc="mean"))
    else:
        print(f"missing: {CH5 / exp} (its stage has not run in this profile)")
# re-plot from the stored time series: the circle's drawn radius over time, first seed,
# about the board's centre of this profile's config
import yaml

cfg_path = ROOT / "workflow/config" / f"{PROFILE}.yaml"
config = yaml.safe_load(cfg_path.read_text()) if cfg_path.is_file() else {}
board = config.get("ch5", {}).get("board", {})
cy, cz = board.get("centre_yz", [-0.15, 0.05])
fig, ax = plt.subplots(figsize=(5.5, 3.2))
for path in sorted(CH5.glob("circle/*/*/seed0/timeseries.parquet")):
    ts = pd.read_parquet(path)
    r = ((ts.y - cy) ** 2 + (ts.z - cz) ** 2) ** 0.5
    ax.plot(ts.t, r, lw=0.8, label=f"{path.parts[-4]}, {path.parts[-3]}")
ax.set(xlabel="t (s)", ylabel="drawn radius (m)")
ax.legend(fontsize=7)
plt.show()

# %% [markdown]
# ## Beyond the thesis — XCSF on iCub, refinement on the robot, stiffness
#
# XCSF's velocity kinematics beside LWPR's (simulator backend), the simulator-learnt models
# refined on the robot (§5.3.1's finding), and the circle on the robot with stiffer or softer
# joint-level controllers (§5.4's argument).

# %%
xcsf = RESULTS / "ch5/xcsf_comparison.md"
print(xcsf.read_text() if xcsf.is_file() else f"missing: {xcsf}")
show(CH5 / "stiffness/stiffness.png")
sweep = table(CH5 / "stiffness/sweep.csv")
if sweep is not None:
    display(sweep[["gain_scale", "torque_scale", "roundness", "plane_err_rms", "depth_err_max",
                   "contact_force_max"]])
rows = []
for path in sorted(CH5.glob("refine/*/seed*/metrics.json")):
    run = json.loads(path.read_text())
    for metric_id, m in run["metrics"].items():
        rows.append({"model": run["model"], "metric": metric_id.split(".")[-1],
                     "value": m["value"]})
if rows:
    display(pd.DataFrame(rows).pivot_table(index="metric", columns="model", values="value"))

# %% [markdown]
# ## The claims ledger, chapter 5
#
# Every quantitative statement of chapter 5 run so far is a row of `claims.csv`, with the
# criterion our reading of the thesis's words gives and the verdict; the notes are in
# `workflow/config/claims.yaml`.

# %%
ledger = table(RESULTS / "claims.csv")
if ledger is not None:
    display(ledger[ledger.chapter == 5][["claim_id", "model", "thesis_value", "reproduced_mean",
                                         "reproduced_std", "n_runs", "verdict"]])

# %% [markdown]
# ## Reading the runs yourself: one seed, the two backends, one ledger number
#
# Each run folder `ch5/<experiment>/<backend>/<model>/seed<k>/` (experiment `tasks`, `numpad`
# or `circle`) holds `timeseries.parquet` (one row per control step: t, q, the commanded and
# measured q̇, the controlled points, and the task errors `err1`, `err2` for Fig 5.2, or the
# fingertip as measured `x, y, z` and as it is `true_x, ...` with the goal and the contact
# force on the board) and its `metrics.json`; the pipeline gathers every run's metrics in
# `metrics_runs.csv`, from which `claims.csv` is computed. Below: seed `SEED` (first cell) on
# both backends, the per-run scores of the backends side by side, and one ledger row recomputed.

# %%
import math

import numpy as np
import yaml

CHAPTER = 5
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
# Seed SEED's Fig 5.2 run on each backend: the fingertip (task 1, solid) and elbow (task 2,
# dashed) errors of every model.
BACKENDS = ("simulator", "robot")
fig, axes = plt.subplots(1, 2, figsize=(11, 3.5), sharey=True)
for ax, backend in zip(axes, BACKENDS):
    paths = sorted(CH5.glob(f"tasks/{backend}/*/seed{SEED}/timeseries.parquet"))
    if not paths:
        print(f"missing: {CH5 / 'tasks' / backend / '*' / f'seed{SEED}'} (no run of seed {SEED})")
    for path in paths:
        ts = pd.read_parquet(path)
        line, = ax.plot(ts.t, ts.err1, lw=0.9, label=f"{path.parts[-3]}, task 1")
        ax.plot(ts.t, ts.err2, lw=0.9, ls="--", color=line.get_color(), label="task 2")
    ax.set(xlabel="t (s)", yscale="log", title=f"Fig 5.2, {backend}, seed {SEED}")
    ax.legend(fontsize=6, ncol=2)
axes[0].set_ylabel("error (m)")
fig.tight_layout()
plt.show()

# %%
# The circle of seed SEED drawn on the board (the fingertip as it is, in the board's plane),
# simulator beside robot, and every circle run's scores from metrics_runs.csv.
fig, axes = plt.subplots(1, 2, figsize=(9, 4), sharex=True, sharey=True)
for ax, backend in zip(axes, BACKENDS):
    paths = sorted(CH5.glob(f"circle/{backend}/*/seed{SEED}/timeseries.parquet"))
    if not paths:
        print(f"missing: {CH5 / 'circle' / backend / '*' / f'seed{SEED}'} (no run of seed {SEED})")
    for path in paths:
        ts = pd.read_parquet(path)
        ax.plot(ts.true_y, ts.true_z, lw=0.8, label=path.parts[-3])
    ax.set(xlabel="y (m)", title=f"circle, {backend}, seed {SEED}", aspect="equal")
    ax.legend(fontsize=7)
axes[0].set_ylabel("z (m)")
fig.tight_layout()
plt.show()
if chapter_runs is not None and chapter_runs.case.str.startswith("circle_").any():
    circle = chapter_runs[chapter_runs.case.str.startswith("circle_")].copy()
    circle["backend"] = circle.case.str.removeprefix("circle_")
    circle["metric"] = [m.rsplit(".", 1)[1] for m in circle.metric_id]
    display(circle[circle.metric.isin(["roundness", "plane_err_rms", "depth_err_max"])]
            .pivot_table(index=["model", "seed"], columns=["metric", "backend"], values="value"))
else:
    print("missing: no circle runs in metrics_runs.csv (the stage has not run in this profile)")

# %% [markdown]
# ### Vision (§5.4, §7.2.3, Fig 7.1; issue 29)
#
# iCub's two eye cameras (320×240 at 30 Hz, 70 ms of processing delay) watch a red marker on
# the fingertip; each frame is rendered by PyBullet, the marker found by its colour and
# triangulated, and a Kalman filter applies each late estimate at its capture time. The robot
# backend runs on two bodies: one the analytic model describes (`exact`) and one whose hand
# sits a few millimetres and degrees off (`hand_off`, the fingertip 7.9 mm from the model's).
# Runs are named `<sensing>-<model>@<body>`: the task error from the filtered vision estimate
# (`vision`) or from the analytic model at the encoders (`encoders`, chapter 5's loop).
# The cells show one camera frame, the estimate's error against depth, the filtered estimate
# beside the raw one through seed SEED's circle, and the scores vision against encoders.

# %%
# One camera frame of seed SEED's circle closed on vision (frame.npz: both eyes' images, the
# detected marker, the loop's estimate and the truth reprojected, in pixels).
import json  # noqa: E402

VISION = CH5 / "vision"
frames = sorted(VISION.glob(f"circle/*/vision-*/seed{SEED}/frame.npz"))
if frames:
    with np.load(frames[-1], allow_pickle=False) as npz:
        frame = {k: npz[k] for k in npz.files}
    header = json.loads(str(frame["header"]))
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    for ax, side in zip(axes, ("left", "right")):
        ax.imshow(frame[f"image_{side}"])
        for key, marker, color in (("truth", "x", "yellow"), ("detected", "+", "cyan"),
                                   ("estimate", "o", "magenta")):
            u, v = frame[f"{key}_{side}"]
            ax.plot(u, v, marker, mfc="none", color=color, ms=9, label=key)
        ax.set(xticks=[], yticks=[], title=f"{frames[-1].parts[-3]}@{frames[-1].parts[-4]}, "
               f"{side} eye, t = {header['t']:.2f} s")
    axes[0].legend(fontsize=7, loc="lower left")
    plt.show()
else:
    print(f"missing: {VISION}/circle/*/vision-*/seed{SEED}/frame.npz (the stage has not run)")
if (VISION / "accuracy.csv").is_file():
    acc = pd.read_csv(VISION / "accuracy.csv")
    display((acc.groupby(["depth", "pixel_noise"]).error.median() * 1e3).unstack()
            .rename_axis(columns="pixel noise (px)").style.format("{:.2f}")
            .set_caption("median triangulation error (mm) against depth (m)"))
else:
    print(f"missing: {VISION / 'accuracy.csv'}")

# %%
# Seed SEED's circle closed on vision: what the loop read (the filtered estimate) and the last
# delivered raw estimate, each against the true fingertip.
paths = sorted(VISION.glob(f"circle/*/vision-*/seed{SEED}/timeseries.parquet"))
if paths:
    fig, ax = plt.subplots(figsize=(9, 3.5))
    for path in paths:
        ts = pd.read_parquet(path)
        truth = ts[["true_x", "true_y", "true_z"]].to_numpy()
        name = f"{path.parts[-3]}@{path.parts[-4]}"
        seen = ((ts[["x", "y", "z"]].to_numpy() - truth) ** 2).sum(axis=1) ** 0.5
        raw = ((ts[["raw_x", "raw_y", "raw_z"]].to_numpy() - truth) ** 2).sum(axis=1) ** 0.5
        line, = ax.plot(ts.t, 1e3 * seen, lw=0.8, label=f"{name}, filtered")
        ax.plot(ts.t, 1e3 * raw, lw=0.6, ls=":", color=line.get_color(), label=f"{name}, raw")
    ax.set(xlabel="t (s)", ylabel="distance to the true fingertip (mm)", yscale="log")
    ax.legend(fontsize=6, ncol=2)
    plt.show()
else:
    print(f"missing: {VISION}/circle/*/vision-*/seed{SEED}/timeseries.parquet")

# %%
# Vision against the encoders, per seed (metrics_runs.csv): the true fingertip's circle and the
# numpad's keys, and what the models learnt from the babbling against the body's truth.
if chapter_runs is not None and chapter_runs.case.str.startswith("vision.").any():
    runs = chapter_runs[chapter_runs.case.isin(["vision.circle", "vision.numpad"])].copy()
    runs["metric"] = [m.rsplit(".", 1)[1] for m in runs.metric_id]
    keep = ["true_roundness", "true_depth_rms", "keys_pressed", "seen_over_raw"]
    display(runs[runs.metric.isin(keep)].pivot_table(index=["case", "model"], columns="metric",
                                                     values="value", aggfunc="mean"))
    learn = chapter_runs[chapter_runs.case == "vision.learn"].copy()
    learn["metric"] = [m.rsplit(".", 1)[1] for m in learn.metric_id]
    learn = learn[learn.metric.str.endswith("pos_rmse_m") | learn.metric.str.endswith(
        "error_vision_over_encoders")]
    display(learn.pivot_table(index="metric", columns="model", values="value", aggfunc="mean"))
else:
    print("missing: no vision runs in metrics_runs.csv (the stage has not run in this profile)")

# %% [markdown]
# ### One ledger number, recomputed
#
# `claims.csv` gives, per claim and model, the mean and the sample standard deviation (ddof=1;
# 0 for a single run) over seeds of the claim's metric (its template is in
# `workflow/config/claims.yaml`), the number of runs, and the verdict of the claim's criterion
# applied to each run (`reproduced` if it holds on all, `partly` on some, `not_reproduced` on
# none). The cell recomputes §5.3.2's *"the scale of the error is in centimetres in the (x_0,
# z_0) plane"* on the robot (`ch5.circle.robot.plane_cm`, the RMS in-plane error) for LWPR
# from `metrics_runs.csv` and checks it against the ledger; change `CLAIM` and `CLAIM_MODEL`
# to check another row.

# %%
CLAIM, CLAIM_MODEL = "ch5.circle.robot.plane_cm", "lwpr"
check_ledger_row(CLAIM, CLAIM_MODEL)
