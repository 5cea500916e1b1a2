"""Write the reader notebooks from the cell sources below: python notebooks/build_notebooks.py

The notebooks are generated so that a review reads plain Python and Markdown, not JSON. They
are committed without outputs; the pipeline executes them with papermill into
``results/<profile>/notebooks/``. Pass ``--check`` to fail when a committed notebook differs
from what this script would write.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

HERE = Path(__file__).resolve().parent


def md(text: str) -> nbformat.NotebookNode:
    return new_markdown_cell(text.strip())


def code(text: str, tags: list[str] | None = None) -> nbformat.NotebookNode:
    cell = new_code_cell(text.strip())
    if tags:
        cell.metadata["tags"] = tags
    return cell


#: the cell code that finds the project and results/<PROFILE>/ (the same in every notebook)
FIND_RESULTS = '''def project_root(start=None):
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
          f"PROFILE={PROFILE}` (quick, ~10 min) or `make reproduce` (full), then rerun this cell")'''


#: the cell code of the chapter 5 and 6 notebooks that shows a figure or reads a table, or
#: says that its stage has not run
SHOW_TABLE = '''def show(path):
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
'''


def reader_setup(chapter: int) -> list[nbformat.NotebookNode]:
    """The first cells of a chapter 5-6 reader notebook: the papermill parameters, then the
    imports, the results folder ``CH<chapter>`` (or a note that it has not run) and
    :data:`SHOW_TABLE`."""
    ch = f"CH{chapter}"
    parameters = code('''
PROFILE = None  # which results/<PROFILE>/ to read; None: full if it has run, else quick
RESULTS = None  # folder of the results; None -> results/<PROFILE> under the project root
''', tags=["parameters"])
    return [parameters, code('''
from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd
from IPython.display import Image, display


''' + FIND_RESULTS + f'''
{ch} = RESULTS / "ch{chapter}"
if not {ch}.is_dir():
    print(f"no chapter {chapter} results under {{RESULTS}}: run `make reproduce PROFILE={{PROFILE}}` "
          "(or `redlearn run --profile " + PROFILE + " --chapter {chapter}`) first")


''' + SHOW_TABLE + '''

print("results:", RESULTS)
''')]


CH4_CELLS = [
    md("""
# Chapter 4 — learning kinematics and combining tasks on a 3-DOF planar arm (Salaün 2010)

This notebook reads what the pipeline produced for chapter 4 of *Learning models to control
redundancy in robotics*: the LWPR random bootstrap and its tuning (§4.2, Fig 4.2, Table 4.1),
then the under-constrained reaching task (Fig 4.3), the fully constrained case solved by two
redundancy-resolution methods (Fig 4.4-4.5) and the over-constrained case (Fig 4.6-4.7), each
with the exact (`analytic`) Jacobians and with the models learnt by LWPR, as the thesis ran
them — once for each reading of Table 4.1's input normalisation (`lwpr`: norm_in = 2π as
printed; `lwpr_raw`: norm_in = 1, init_D acting on raw radians). Each section quotes the thesis, shows the figures made here, the measured
numbers per model and one plot rebuilt from the stored tables that you can change.

Run the pipeline first (`make reproduce PROFILE=quick`), or execute this notebook with
`papermill notebooks/ch4_task_combination.ipynb out.ipynb -p PROFILE quick`.
"""),
    code('''
PROFILE = None  # which results/<PROFILE>/ to read; None: full if it has run, else quick
RESULTS = None  # folder of the results; None -> results/<PROFILE> under the project root
MODELS = None  # kinematic models to show; None -> every model the pipeline ran
''', tags=["parameters"]),
    code('''
import json
from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd
from IPython.display import Image, Markdown, display

PRECISION = 0.01  # m, the thesis's precision requirement (§4.3)
SETTLE = 1.0  # s, "After 1s, the required precision is obtained" (§4.3.2)


''' + FIND_RESULTS + '''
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
'''),
    md("""
## The claims ledger

Every quantitative statement of chapter 4 is a row of `claims.csv` per model: the thesis's
value, the criterion used here, the mean (and standard deviation over seeds) of the measured
value and a verdict — `reproduced` when the criterion holds on every run, `partly` on some,
`not_reproduced` on none, `no_thesis_value` where the thesis gives no number. How the thesis's
words were turned into numbers is in `workflow/config/claims.yaml`.
"""),
    code('''
ledger = pd.read_csv(RESULTS / "claims.csv")
ledger = ledger[(ledger["chapter"] == 4) & ledger["model"].isin(MODELS)]
ledger[["claim_id", "model", "figure", "thesis_value", "reproduced_mean", "reproduced_std",
        "n_runs", "verdict"]]
'''),
    md("""
## §4.2 Initialising the models with LWPR (Fig 4.2, Table 4.1)

One LWPR model per controlled point learns ξ = FK(q) from random configurations
q ~ U[0, 2π]³; the Jacobian is the derivative of the learnt model (§3.1.1). The thesis:
*"A bootstrap phase with 5000 samples is, in this case, sufficient for LWPR to cover roughly
the joint space [...]. At the end of each experiment, the number of receptive fields varies
between 2000 and 8000 for each output."* The reference LWPR library with the Table 4.1 values
as printed (norm_in = 2π) grows far fewer, about 480 per output at 50,000 samples; with
norm_in = 1 (init_D = 20 on raw radians) it grows 2,900-7,300, inside the thesis's range. Both
readings run here: compare their curves with the grey band of the thesis's range. Each
reading's Table 4.1 is compared with what a parameter-by-parameter sweep selects (a choice on
the edge of its grid is flagged `on_grid_edge`).
"""),
    code('''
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
'''),
    md("""
## §4.3.1 Under-constrained case (Fig 4.3)

The end-effector goes from ξ1 = (0.10, 1.00) m to ξ1† = (0.20, 0.50) m and back, the goal
switching when it is reached, with K_p = 5 s⁻¹ and no secondary task. The LWPR models start
from only 2000 random samples and keep learning during control. The thesis: *"It can be noticed
that the learnt model is still adapting during the control phase. Also, the precision
requirements (errors smaller than 0.01m) in terms of target reaching are met. After 20s (see
Figure 4.3(d)), the precision is improved and the trajectory of the robot trajectory is almost
linear as one would expect when using a resolved motion rate controller."*

Look at how the learnt model's paths straighten from window (a) to window (d).
"""),
    code('show_case("under", "fig4_3")'),
    code('display(metrics_table("under"))'),
    code('''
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
'''),
    md("""
## §4.3.2 Fully constrained case (Fig 4.4-4.5)

Task 1 holds the end-effector on ξ1† = (0.20, 0.50) m; task 2 moves the wrist alternately to
x = 0.10 m and x = 0.30 m. Both the projection method and the extended Jacobian are run. The
thesis: *"there is no major difference in the precision obtained when controlling redundancy
using an extended Jacobian matrix or using the projector approach. From 0 to 1s, the reference
task point is not reached yet [...]. After 1s, the required precision is obtained and errors
are due to the cyclic change of reference point for the second task."*

Compare the two methods' end-effector errors after 1 s with the 0.01 m precision, for the exact
and for the learnt models.
"""),
    code('''
show_case("full", "fig4_4")
show_case("full", "fig4_5")
'''),
    code('display(metrics_table("full"))'),
    code('''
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
'''),
    md("""
## §4.3.3 Over-constrained case (Fig 4.6-4.7)

Task 2 now asks the wrist to reach ξ2† = (0.45, 0.25) m, which is incompatible with task 1;
only the projection method is run. The thesis: *"The controller maintains the distance between
the end-effector point ξ1 and the desired reference point ξ1† under 0.01m. At the same time,
the second task is partially achieved [...]. It is achieved with the minimum possible error and
without inducing any disturbance on the first task: the task hierarchy is respected."*

Check that the task-1 error stays under the precision while the task-2 error settles at the
geometric optimum (`task2_gap_to_optimum`). A learnt model can bring the wrist *closer* than the
optimum only by giving up some of task 1: a negative gap goes with a task-1 error above 0.01 m.
"""),
    code('''
show_case("over", "fig4_6")
show_case("over", "fig4_7")
'''),
    code('display(metrics_table("over"))'),
    code('''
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
'''),
    md("""
## Which reading of Table 4.1 explains §4.3.2-4.3.3, and why

The learnt-model runs of §4.3.2-4.3.3 differ from the analytic ones for three reasons that the
ablation separates, one change at a time from the §4.3 run: how long the random bootstrap was,
whether the loop is closed on the measured position or on the model's own ξ̂ (§3.4: with a
learnt model *"the controlled point is perceived at another position"*), and whether the models
keep learning during control. Each cell is judged with the criterion of the ledger's claim, seed
by seed (yes / partly / no).
"""),
    code('''
adir = CH4 / "lwpr_readings"
if (adir / "ablation.md").is_file():
    show(adir / "ablation.png")
    display(Markdown((adir / "ablation.md").read_text()))
else:
    print("this profile ran no ablation (it needs an LWPR model)")
'''),
    code('''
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
'''),
    md("""
## §4.4 Learning the velocity kinematics with XCSF (Fig 4.8-4.10)

XCSF learns ν = J(q)·q̇ directly: conditions on q, linear models on q̇, so each classifier's
model is a local Jacobian (§3.1.2). No bootstrap: the model learns online while the arm reaches
random goals (ε0 = 0.1, 350 micro-classifiers, compaction from iteration 100,000 of 150,000 in
the full profile). The thesis: *"after compaction, the prediction error gets very low"*, *"the
number of macro-classifiers drastically decreases during the compaction stage"*, *"The system
goes straight to all new goals with different operational gain values"* and, for the
point-to-point task learnt from scratch, *"After 40 seconds, the trajectories gets straight."*

An empty population predicts Ĵ = 0, which would leave the arm still; a small seeded
exploration noise on q̇* starts the learning (our choice, see `claims.yaml`).

Below the thesis figures: why Fig 4.9's goals are missed (each classified: timeout too short,
singular, slow or stalled; `kp/misses.csv`), Fig 4.10 over every seed (`under_seeds.csv`), and
the same learner on i.i.d. random samples (`iid/`), which tells the stream from the learner.
"""),
    code('''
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
'''),
    code('''
# Rebuilt from the per-run curves: the MAE of each run around the start of compaction.
if (xdir / "reaching").is_dir():
    fig, ax = plt.subplots(figsize=(8, 3.5))
    for d in sorted((xdir / "reaching").glob("seed*")):
        c = pd.read_csv(d / "curve.csv")
        ax.plot(c["iteration"], c["mae_x"], lw=0.8, label=d.name)
    ax.set(xlabel="iteration", ylabel="MAE of ν̂_x (m/s)", title="every run of Fig 4.8")
    ax.legend(fontsize=6, ncol=4)
    fig.tight_layout()
'''),
    md("""
## What the thesis left undone: LWPR and XCSF on identical data

§4.5: *"a direct comparison of the performance of LWPR and XCSF is difficult"* — different
data (a random bootstrap for LWPR, online reaching for XCSF), different error spaces (positions
for LWPR, velocities for XCSF), different tuning efforts. Here both learners get the same two
streams and are scored in the same space, the NMSE of Ĵ(q)·q̇, at comparable model sizes; the
Jacobian learnt directly (XCSF, `xcsf_vel`) is also set against the Jacobian of a learnt
position model (LWPR, `lwpr_pos` and `lwpr_raw_pos` for the two readings of Table 4.1, and
XCSF the same way, `xcsf_pos`). The verdicts below are
computed from the table, not written by hand.
"""),
    code('''
cdir = CH4 / "compare"
if (cdir / "comparison.csv").is_file():
    show(cdir / "comparison.png")
    display(Markdown((cdir / "comparison.md").read_text()))
else:
    print("this profile ran no comparison (it needs both lwpr and xcsf)")
'''),
    md("""
## Changing things

The numbers above come from `workflow/config/<profile>.yaml`. Change a value there (or pass
`--config` to Snakemake), rerun `make reproduce PROFILE=quick`: Snakemake reruns only the jobs
whose parameters changed, and this notebook is executed again on the new results.
"""),
]

CH5_CELLS = [
    md("""
# Chapter 5 — the left arm of iCub (Salaün 2010)

This notebook reads what the pipeline produced for chapter 5 of *Learning models to control
redundancy in robotics*: the 4-joint left arm of iCub (shoulder pitch, roll, yaw, elbow) in
3-D, simulated in PyBullet with Pinocchio as the analytic model (KDL's part in the thesis),
driven by two joint-level backends (`simulator`: stiff torque PIDs with gravity compensation,
as the thesis's ODE simulator; `robot`: an emulated iCub with velocity PIDs, torque limits,
encoders and latency). This version holds §5.2 (the LWPR models of the fingertip and the elbow,
the tuning of init_D and the two readings of the unit of q) and §5.3 (Fig 5.2, two
incompatible tasks; Fig 5.4, the numpad; Fig 5.6-5.7, the circle; on both backends), then, not
in the thesis, XCSF beside LWPR, the refinement on the robot and a stiffness sweep. A stage
not run in this profile is reported as missing.

Run the pipeline first (`make reproduce PROFILE=quick`), or execute this notebook with
`papermill notebooks/ch5_icub.ipynb out.ipynb -p PROFILE quick`.
"""),
    *reader_setup(5),
    md("""
## §5.2 — initialising the LWPR models

> the $norm_{in}$ parameter is set to the range of motion of each joint (measured in
> degrees): $norm_{in} = [105.5, 160.8, 117, 111.5]$. $init_D$ is tuned experimentally [...]
> which corresponds to $init_D = 150$. While evaluating different $init_D$ values, the
> $update_D$ parameter [...] must be null [...] We consider being precise enough in the
> prediction with 5.10^4 training samples for the hand kinematic model and 3.10^4 training
> samples for the elbow kinematic model.

The thesis gives the ranges in degrees but not the unit of q: `degrees` (q / norm_in spans the
unit cube) and `radians` (q in radians over ranges in degrees) are both swept. The bootstraps
run the thesis's setting (`lwpr`: update_D on after the sweep) and, not in the thesis, the
sweep's update_D off kept (`lwpr_fixed_D`).
"""),
    code('''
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
'''),
    md("""
## §5.3, Fig 5.2 — two incompatible tasks, simulator and robot

> The first task in the hierarchy converges sooner than the second one. In simulation, the
> achievement of the second task induces a transient error in the first task. [...] the
> operational controller gains have to be lowered for the real robot. [...] high gains
> amplify the coupling more than low gains.

The fingertip (task 1) and the elbow (task 2) are sent to the same point; the `simulator`
backend is stiff and gravity compensated, the `robot` one a velocity PID with limited torque,
encoders and latency. The table gives each run's scores (mean over seeds).
"""),
    code('''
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
'''),
    md("""
## §5.3.1-5.3.2 — the numpad and the circle on the board

> on the real platform, the sequence is well performed with the model learnt in simulation but
> the obtained trajectories are still far from the straight lines [...] as we get in
> simulation. [...] in simulation we get a nearly perfect circle whereas the circle obtained
> with the robot is noisy. [...] the scale of the error is in centimetres in the (x_0, z_0)
> plane whereas it is in millimetres in [depth].

The board is a contact surface in front of the robot; the table gives each run's scores (mean
over seeds): keys pressed, the movements' largest deviation from a straight line, and for the
circle its roundness, in-plane error and depth.
"""),
    code('''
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
board = yaml.safe_load(cfg_path.read_text()).get("ch5", {}).get("board", {}) if cfg_path.is_file() else {}
cy, cz = board.get("centre_yz", [-0.15, 0.05])
fig, ax = plt.subplots(figsize=(5.5, 3.2))
for path in sorted(CH5.glob("circle/*/*/seed0/timeseries.parquet")):
    ts = pd.read_parquet(path)
    r = ((ts.y - cy) ** 2 + (ts.z - cz) ** 2) ** 0.5
    ax.plot(ts.t, r, lw=0.8, label=f"{path.parts[-4]}, {path.parts[-3]}")
ax.set(xlabel="t (s)", ylabel="drawn radius (m)")
ax.legend(fontsize=7)
plt.show()
'''),
    md("""
## Beyond the thesis — XCSF on iCub, refinement on the robot, stiffness

XCSF's velocity kinematics beside LWPR's (simulator backend), the simulator-learnt models
refined on the robot (§5.3.1's finding), and the circle on the robot with stiffer or softer
joint-level controllers (§5.4's argument).
"""),
    code('''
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
'''),
    md("""
## The claims ledger, chapter 5

Every quantitative statement of chapter 5 run so far is a row of `claims.csv`, with the
criterion our reading of the thesis's words gives and the verdict; the notes are in
`workflow/config/claims.yaml`.
"""),
    code('''
ledger = table(RESULTS / "claims.csv")
if ledger is not None:
    display(ledger[ledger.chapter == 5][["claim_id", "model", "thesis_value", "reproduced_mean",
                                         "reproduced_std", "n_runs", "verdict"]])
'''),
]

CH6_CELLS = [
    md("""
# Chapter 6 — learnt inverse dynamics under torque control (Salaün 2010)

This notebook reads what the pipeline produced for chapter 6 of *Learning models to control
redundancy in robotics*: LWPR learning the inverse dynamics of the 3-DOF arm from random states
(§6.1.1, Fig 6.1, Table 6.1), two compatible tasks under torque control with the exact and the
learnt inverse dynamics and kinematics (Fig 6.2-6.4, Algorithm 5), XCSF learning the inverse
dynamics while the arm reaches random goals (§6.1.2, Fig 6.5) and controlling with it (Fig
6.6), the 2-DOF arm adapting to an unknown 30 N force and its after-effects (§6.2, Fig 6.7-6.8,
Algorithm 6) with LWPR and XCSF, the kinematics and dynamics learnt at once (§6.3) and the
models' sizes. Each section quotes the thesis, shows the figures made here and the measured
numbers; the ledger rows close. A stage not run in this profile is reported as missing.

Run the pipeline first (`make reproduce PROFILE=quick`), or execute this notebook with
`papermill notebooks/ch6_dynamics.ipynb out.ipynb -p PROFILE quick`.
"""),
    *reader_setup(6),
    md("""
## Fig 6.1 — LWPR inverse dynamics from random states (§6.1.1)

> Given the selected parameters, the approximated model is stabilized both in terms of
> prediction error and in term of number of receptive fields after 3.10^4 training samples.
> One can see that the normalized error is stabilized approximatively to 0.4. [...] prevents
> the number of receptive fields to grow above 2300.
"""),
    code('''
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
'''),
    md("""
## Fig 6.2-6.4 — two compatible tasks under torque control (Algorithm 5)

> After few forward and backward movements, it becomes possible to control the system as
> accurately as with the analytical model. [...] The errors, inferior to 0.015m, are due to
> the limited precision of the dynamics model.

The exact inverse dynamics is the baseline; the LWPR model is bootstrapped on random states,
refined along the task while the exact one drives, then tested alone (learning on).
`docs/ch6.md` explains what the numbers show.
"""),
    code('''
show(CH6 / "tasks/fig6_2.png")
show(CH6 / "tasks/fig6_3.png")
show(CH6 / "tasks/fig6_4.png")
refinement = table(CH6 / "tasks/refinement.csv")
if refinement is not None:
    display(refinement.groupby("refine_movements")[["ee_err_max", "ee_err_mean", "rfs_max"]]
            .agg(["mean", "std"]))
'''),
    md("""
The third condition, learnt kinematics, runs chapter 4's LWPR models of each reading of Table
4.1 with the seed's refined inverse dynamics; the per-seed scores of every condition:
"""),
    code('''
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
'''),
    md("""
## Fig 6.5-6.6 — XCSF inverse dynamics (§6.1.2)

> The number of micro-classifiers increases until it stabilizes at its maximum value. [...]
> The performed trajectory evolves until reaching a quasi-straight line.
"""),
    code('''
show(CH6 / "xcsf/id/fig6_5.png")
show(CH6 / "xcsf/p2p/seed0/fig6_6.png")
'''),
    md("""
## Fig 6.7-6.8 — an unknown force, adaptation and after-effects (§6.2, Algorithm 6)

> When the learning algorithm is off, the deviation is not compensated for. However, when
> learning is active, [...] after a short time, the learnt model is adapted to the new
> encountered force and compensates for it. [...] The end-effector takes an average of 0.4s to
> go from a point to another and it takes approximately 20 seconds to get back to a straight
> trajectory. [...] XCSF requires more time to perform an adaptation in comparison to LWPR.

The 2-DOF arm, τ^perturb = Jᵀf; LWPR (Table 6.1, w_prune 0.9) as the thesis, XCSF beside it
(the thesis shows no XCSF result), both bootstrapped on the same random states without the
force. The analytic ID is the reference: it does not know the force either.
"""),
    code('''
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
'''),
    md("""
## The readings of the thesis's setup, and learners that learn the inverse dynamics well

Not in the thesis (issue 26). Each reading of `ch6.readings` changes one thing of the printed
setup (Table 6.1's LWPR, PyBullet's explicit integration, the deadbeat q̈* = (q̇* − q̇)/dt, the
measured q̈ learnt, the refinement with init_D 5) and goes through the stages it changes; SSGPR
(random features and recursive least squares) and the semiparametric model (the rigid-body
regressor with RLS on its inertial parameters and an SSGPR of the residual) go through all of
them. One row per reading, the seeds summarised (a/b: seeds of b that meet the thesis's figure):
"""),
    code('''
readings = table(CH6 / "readings.csv")
if readings is not None:
    display(readings.set_index("model"))
show(CH6 / "readings/fig6_1_learners.png")
show(CH6 / "readings/fig6_2_readings.png")
show(CH6 / "readings/fig6_4_readings.png")
show(CH6 / "readings/fig6_5_6_learners.png")
'''),
    md("""
## Why a learnt inverse dynamics keeps or loses the arm: the stability margin

Algorithms 5-6 command q̈* = K_v (q̇* − q̇) with K_v = 1/dt. With a model τ̂ ≈ Â q̈ + b̂, one step
of PyBullet's integration multiplies the joint-velocity error by I − K_v dt A⁻¹Â (A the true
inertia): the loop is stable only if the spectral radius ρ of that matrix is below 1, i.e. every
eigenvalue of A⁻¹Â lies in (0, 2). Every task and perturbation run records ρ and Â along it
(`stability*.parquet`); the plots below are rebuilt from those files (the pipeline's own figures
are in `ch6/stability/`).
"""),
    code('''
import numpy as np


def stability_runs(pattern):
    """{model: [frame per seed]} of the stability files matching ``pattern`` under ch6/."""
    out = {}
    for path in sorted(CH6.glob(pattern)):
        rel = path.relative_to(CH6).parts
        name = rel[1] if rel[0] == "tasks" and rel[1] != path.parent.name else \
            (path.stem.split("_", 1)[1] if rel[0] == "tasks" else rel[1])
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
'''),
    md("""
The learnt inertia against the true one, along the first seed's test of each model: the
diagonal of Â over that of A (1 is exact; below 0 the model has the wrong sign of inertia).
"""),
    code('''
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
'''),
    md("""
## §6.3 — kinematics and dynamics learnt at once, and the models' sizes

> learning simultaneously both models should be possible as they are defined on different
> spaces [...] While LWPR uses 2300 receptive fields to learn an inverse dynamic model for
> each of the three dimensions, [...] XCSF only uses 1000 classifiers.
"""),
    code('''
show(CH6 / "joint/schedules.png")
sizes = RESULTS / "ch6/sizes.md"
print(sizes.read_text() if sizes.is_file() else f"missing: {sizes}")
'''),
    md("""
## The claims ledger, chapter 6

Every quantitative statement of chapter 6 is a row of `claims.csv` per model, with the
criterion our reading of the thesis's words gives and the verdict; the notes are in
`workflow/config/claims.yaml`.
"""),
    code('''
ledger = table(RESULTS / "claims.csv")
if ledger is not None:
    ch6 = ledger[ledger.chapter == 6]
    display(ch6[["claim_id", "model", "thesis_value", "reproduced_mean", "reproduced_std",
                 "n_runs", "verdict"]])
'''),
]

NOTEBOOKS = {"ch4_task_combination.ipynb": CH4_CELLS, "ch5_icub.ipynb": CH5_CELLS,
             "ch6_dynamics.ipynb": CH6_CELLS}


def build(cells: list[nbformat.NotebookNode]) -> nbformat.NotebookNode:
    """A notebook with the project's kernel metadata."""
    nb = new_notebook(cells=cells)
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    nb.metadata["language_info"] = {"name": "python"}
    return nb


def _text(nb: nbformat.NotebookNode) -> str:
    return nbformat.writes(nb) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--check", action="store_true",
                        help="exit 1 if a committed notebook is not what this script writes")
    args = parser.parse_args(argv)
    stale = []
    for name, cells in NOTEBOOKS.items():
        path = HERE / name
        nb = build(cells)
        for i, cell in enumerate(nb.cells):  # stable ids keep the diffs small
            cell["id"] = f"{path.stem[:20]}-{i:02d}"
        text = _text(nb)
        if args.check:
            if not path.is_file() or path.read_text(encoding="utf-8") != text:
                stale.append(name)
        else:
            path.write_text(text, encoding="utf-8")
            print(f"wrote {path}")
    if stale:
        print(f"out of date (run python notebooks/build_notebooks.py): {stale}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
