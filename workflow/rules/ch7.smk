# Beyond the thesis (issue 28, §7.2.2): iCub's upper body of 4-20 joints, where each learner
# and exploration stops as the robot grows. One job per (body, learner, exploration, seed), and
# one per body for the analytic baseline; the summary writes scaling.csv, the figure and the
# ledger's per-run metrics (the runs at ch7.ledger_dof joints).
# Needs from the Snakefile: config, RESULTS, RUN_METRICS, CHAPTER_TARGETS, CHAPTER_MODELS.

from redlearn.experiments.ch7.scaling_settings import (
    ANALYTIC,
    backend_settings,
    board_settings,
    ledger_baseline,
    model_name,
    run_settings,
    stage_errors,
)

CH7 = config["ch7"]
CH7_DIR = f"{RESULTS}/ch7"
CH7_PAIRS = [(r["learner"], r["exploration"]) for r in CH7["runs"]]


def ch7_run_csv(dof, learner, exploration, seed):
    return f"{CH7_DIR}/runs/dof{dof}_{learner}_{exploration}_seed{seed}.csv"


if stage_errors(CH7):
    raise WorkflowError("; ".join(stage_errors(CH7)))

CH7_RUNS = [ch7_run_csv(dof, learner, exploration, seed)
            for dof in CH7["dofs"] for learner, exploration in CH7_PAIRS
            for seed in CH7["seeds"]]
CH7_RUNS += [ch7_run_csv(dof, ANALYTIC, "none", 0) for dof in CH7["dofs"]]
# the ledger's runs: (model, seed, its run, its baseline's run or None), on the ledger's body
CH7_LEDGER = [
    (model_name(learner, exploration), seed,
     ch7_run_csv(CH7["ledger_dof"], learner, exploration, seed),
     None if ledger_baseline(learner, exploration) is None else
     ch7_run_csv(CH7["ledger_dof"], *ledger_baseline(learner, exploration), seed))
    for learner, exploration in CH7_PAIRS + [(ANALYTIC, "none")]
    for seed in (CH7["seeds"] if learner != ANALYTIC else [0])
]
CH7_METRICS = [f"{CH7_DIR}/ledger/{model}/seed{seed}/metrics.json"
               for model, seed, _, _ in CH7_LEDGER]


rule ch7_scaling_run:
    """One run: the body's hand models learnt by one learner from one exploration, tested
    (reach and Jacobian error, learning off) at each budget of ch7.budgets; or the analytic
    baseline (exploration none), tested once."""
    output:
        ch7_run_csv("{dof}", "{learner}", "{exploration}", "{seed}"),
    wildcard_constraints:
        dof=r"\d+",
        learner="lwpr|lwpr_composed|xcsf|ssgpr|analytic",
        exploration="random|babbling|progress|none",
        seed=r"\d+",
    params:
        # only what a run reads (a change elsewhere in ch7, e.g. the criterion, reruns nothing)
        run=lambda wc: run_settings(CH7, wc.learner),
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch7/dof{{dof}}_{{learner}}_{{exploration}}_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch7/dof{{dof}}_{{learner}}_{{exploration}}_seed{{seed}}.tsv"
    script:
        "../scripts/ch7_scaling_run.py"


rule ch7_scaling_summary:
    """scaling.csv (every run's rows), the samples and learning time to ch7.criterion per run,
    scaling.png (them against the number of joints, per learner and exploration), and the
    ledger's metrics of the runs at ch7.ledger_dof joints."""
    input:
        CH7_RUNS,
    output:
        csv=f"{CH7_DIR}/scaling.csv",
        criterion=f"{CH7_DIR}/scaling_criterion.csv",
        png=report(
            f"{CH7_DIR}/scaling.png",
            caption="../report/ch7_scaling.rst",
            category="Chapter 7",
            subcategory="7.2.2 Beyond 10 degrees of freedom",
            labels={"figure": "samples and time to 1 cm against the joints"},
        ),
        pdf=f"{CH7_DIR}/scaling.pdf",
        metrics=CH7_METRICS,
    params:
        criterion=CH7["criterion"],
        ledger=[[model, seed, run, base] for model, seed, run, base in CH7_LEDGER],
    log:
        f"{RESULTS}/logs/ch7/scaling_summary.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch7/scaling_summary.tsv"
    script:
        "../scripts/ch7_scaling_summary.py"


# chapter 5's numpad and circle on the bigger bodies: one job per (experiment, learner,
# exploration, seed), the analytic baseline once per experiment
CH7_BOARD = CH7["board"]
CH7_BOARD_DOF = {"numpad": CH7_BOARD["numpad_dof"], "circle": CH7_BOARD["circle_dof"]}
CH7_BOARD_RUNS = [
    (exp, learner, exploration, seed)
    for exp in CH7_BOARD_DOF
    for learner, exploration in [(r["learner"], r["exploration"]) for r in CH7_BOARD["runs"]]
    + [(ANALYTIC, "none")]
    for seed in (CH7["seeds"] if learner != ANALYTIC else [0])
]


def ch7_board_dir(experiment, learner, exploration, seed):
    return f"{CH7_DIR}/{experiment}/{learner}_{exploration}/seed{seed}"


rule ch7_board_run:
    """One board run: the body's models learnt as in the scaling run (to the largest budget),
    then chapter 5's numpad or circle with them, learning off."""
    output:
        ts=f"{ch7_board_dir('{experiment}', '{learner}', '{exploration}', '{seed}')}/timeseries.parquet",
        metrics=f"{ch7_board_dir('{experiment}', '{learner}', '{exploration}', '{seed}')}/metrics.json",
    wildcard_constraints:
        experiment="numpad|circle",
        learner="lwpr|lwpr_composed|xcsf|ssgpr|analytic",
        exploration="random|babbling|progress|none",
        seed=r"\d+",
    params:
        settings=lambda wc: board_settings(CH7, config["ch5"], wc.learner, wc.experiment),
        dof=lambda wc: CH7_BOARD_DOF[wc.experiment],
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch7/{{experiment}}_{{learner}}_{{exploration}}_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch7/{{experiment}}_{{learner}}_{{exploration}}_seed{{seed}}.tsv"
    script:
        "../scripts/ch7_board_run.py"


rule ch7_board_figure:
    """Each board experiment's paths in the board plane, the first seed of every model."""
    input:
        lambda wc: [f"{ch7_board_dir(wc.experiment, l, e, s)}/timeseries.parquet"
                    for x, l, e, s in CH7_BOARD_RUNS if x == wc.experiment
                    and s == (0 if l == ANALYTIC else min(CH7["seeds"]))],
    output:
        png=report(
            f"{CH7_DIR}/{{experiment}}.png",
            caption="../report/ch7_board.rst",
            category="Chapter 7",
            subcategory="7.2.2 Beyond 10 degrees of freedom",
            labels={"figure": "{experiment} with the learnt models"},
        ),
        pdf=f"{CH7_DIR}/{{experiment}}.pdf",
    wildcard_constraints:
        experiment="numpad|circle",
    params:
        board=config["ch5"]["board"],
        dof=lambda wc: CH7_BOARD_DOF[wc.experiment],
    log:
        f"{RESULTS}/logs/ch7/{{experiment}}_figure.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch7/{{experiment}}_figure.tsv"
    script:
        "../scripts/ch7_board_figure.py"


CH7_BOARD_METRICS = [f"{ch7_board_dir(*r)}/metrics.json" for r in CH7_BOARD_RUNS]


# the reach, numpad and circle on PyBullet's simulator and robot backends: one job per
# (experiment, backend, body, learner, exploration, seed), the analytic baseline once each
CH7_BACKENDS = CH7["backends"]
CH7_BACKEND_RUNS = [
    (exp, backend, dof, learner, exploration, seed)
    for exp, per_backend in CH7_BACKENDS["experiments"].items()
    for backend, dofs in per_backend.items()
    for dof in dofs
    for learner, exploration in [(r["learner"], r["exploration"]) for r in CH7_BACKENDS["runs"]]
    + [(ANALYTIC, "none")]
    for seed in (CH7_BACKENDS["seeds"] if learner != ANALYTIC else [0])
]


def ch7_backend_dir(experiment, backend, dof, learner, exploration, seed):
    return (f"{CH7_DIR}/backends/{backend}/{experiment}_dof{dof}/{learner}_{exploration}/"
            f"seed{seed}")


rule ch7_backend_run:
    """One experiment on a PyBullet backend: the body's models learnt as in the scaling run
    (to the largest budget), then the reach (the held-out goal pairs), the numpad or the
    circle with them, learning off."""
    output:
        ts=f"{ch7_backend_dir('{experiment}', '{backend}', '{dof}', '{learner}', '{exploration}', '{seed}')}/timeseries.parquet",
        metrics=f"{ch7_backend_dir('{experiment}', '{backend}', '{dof}', '{learner}', '{exploration}', '{seed}')}/metrics.json",
    wildcard_constraints:
        experiment="reach|numpad|circle",
        backend="simulator|robot",
        dof=r"\d+",
        learner="lwpr|lwpr_composed|xcsf|ssgpr|analytic",
        exploration="random|babbling|progress|none",
        seed=r"\d+",
    params:
        settings=lambda wc: backend_settings(CH7, config["ch5"], wc.learner, wc.experiment,
                                             wc.backend),
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch7/backends/{{backend}}_{{experiment}}_dof{{dof}}_{{learner}}_{{exploration}}_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch7/backends/{{backend}}_{{experiment}}_dof{{dof}}_{{learner}}_{{exploration}}_seed{{seed}}.tsv"
    script:
        "../scripts/ch7_backend_run.py"


CH7_BACKEND_METRICS = [f"{ch7_backend_dir(*r)}/metrics.json" for r in CH7_BACKEND_RUNS]


rule ch7_backends_figure:
    """The backends' reach errors (every seed) and the left hand's paths of the board
    experiments (the first seed of every model), beside the kinematic loop's."""
    input:
        series=[f"{ch7_backend_dir(*r)}/timeseries.parquet" for r in CH7_BACKEND_RUNS],
    output:
        png=report(
            f"{CH7_DIR}/backends.png",
            caption="../report/ch7_backends.rst",
            category="Chapter 7",
            subcategory="7.2.2 Beyond 10 degrees of freedom",
            labels={"figure": "the experiments on the simulator and robot backends"},
        ),
        pdf=f"{CH7_DIR}/backends.pdf",
    params:
        board=config["ch5"]["board"],
    log:
        f"{RESULTS}/logs/ch7/backends_figure.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch7/backends_figure.tsv"
    script:
        "../scripts/ch7_backends_figure.py"


CH7_BACKEND_TARGETS = CH7_BACKEND_METRICS + ([f"{CH7_DIR}/backends.png"] if CH7_BACKEND_RUNS
                                             else [])


rule ch7:
    """The chapter 7 stage."""
    input:
        rules.ch7_scaling_summary.output,
        CH7_BOARD_METRICS,
        [f"{CH7_DIR}/{exp}.png" for exp in CH7_BOARD_DOF],
        CH7_BACKEND_TARGETS,


RUN_METRICS += CH7_METRICS + CH7_BOARD_METRICS + CH7_BACKEND_METRICS
CHAPTER_TARGETS[7] = (list(rules.ch7_scaling_summary.output) + CH7_BOARD_METRICS
                      + [f"{CH7_DIR}/{exp}.png" for exp in CH7_BOARD_DOF]
                      + CH7_BACKEND_TARGETS)
CHAPTER_MODELS[7] = sorted({model for model, _, _, _ in CH7_LEDGER}
                           | {model_name(l, e) for _, l, e, _ in CH7_BOARD_RUNS}
                           | {model_name(l, e) for _, _, _, l, e, _ in CH7_BACKEND_RUNS})
