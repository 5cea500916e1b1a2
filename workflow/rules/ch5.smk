# Chapter 5, §5.2: the LWPR forward-kinematics models of iCub's fingertip and elbow: the
# init_D sweep with update_D off, one job per seed (results/<profile>/ch5/init/seed<k>/), and
# the bootstrap of each point's model, one job per seed, point and variant of the parameters
# (its curve there, the model in models/<profile>/ch5/<variant>/); the summary figure over
# the seeds.
# §5.3, Fig 5.2: the two incompatible tasks, one job per backend, task model and seed
# (results/<profile>/ch5/tasks/<backend>/<model>/seed<k>/), the figure over the seeds.
# §5.3.1-5.3.2: the numpad and the circle on the board, the same way (ch5/<exp>/...).
# Needs from the Snakefile: config, RESULTS, MODELS, RUN_METRICS, CHAPTER_TARGETS.

CH5 = config["ch5"]
CH5_INIT = CH5["init"]
CH5_INIT_DIR = f"{RESULTS}/ch5/init"
CH5_INIT_SEEDS = CH5_INIT["seeds"] if "lwpr" in CH5["models"] else []
CH5_POINTS = ["fingertip", "elbow"]
CH5_VARIANTS = list(CH5_INIT["variants"])


wildcard_constraints:
    point="fingertip|elbow",


CH5_DATA = f"{DATA}/ch5/init/seed{{seed}}.npz"


rule ch5_init_data:
    """§5.2, one seed: the random configurations of both points with their positions (LWPR's
    bootstraps and the init_D sweep) and the joint and task velocities XCSF learns from the
    same configurations, and the held-out test sets; every chapter 5 learner reads this file."""
    output:
        CH5_DATA,
    params:
        arm=CH5["arm"],
        sizes={p: max(int(CH5_INIT["samples"][p]), int(CH5_INIT["sweep"]["n_samples"]))
               for p in CH5_POINTS},
        n_test=CH5_INIT["n_test"],
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch5/init_data_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch5/init_data_seed{{seed}}.tsv"
    script:
        "../scripts/ch5_init_data.py"


rule ch5_init_sweep:
    """§5.2, one seed: accuracy and receptive fields of bootstraps with update_D off for each
    init_D and reading of the input unit."""
    input:
        data=CH5_DATA,
    output:
        sweep=f"{CH5_INIT_DIR}/seed{{seed}}/sweep.csv",
        metrics=f"{CH5_INIT_DIR}/seed{{seed}}/metrics_sweep.json",
    params:
        arm=CH5["arm"],
        lwpr=CH5["lwpr"]["params"],
        init=CH5_INIT,
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch5/init_sweep_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch5/init_sweep_seed{{seed}}.tsv"
    script:
        "../scripts/ch5_init_sweep.py"


rule ch5_init_model:
    """§5.2, one seed, point and variant: the bootstrap of its LWPR model (5·10⁴ samples for
    the fingertip, 3·10⁴ for the elbow in the thesis), accuracy and receptive fields against
    samples."""
    input:
        data=CH5_DATA,
    output:
        curve=f"{CH5_INIT_DIR}/seed{{seed}}/curve_{{variant}}_{{point}}.csv",
        metrics=f"{CH5_INIT_DIR}/seed{{seed}}/metrics_{{variant}}_{{point}}.json",
        timing=f"{CH5_INIT_DIR}/seed{{seed}}/timing_{{variant}}_{{point}}.json",
        model=f"{MODELS}/ch5/{{variant}}/{{point}}_seed{{seed}}.npz",
    wildcard_constraints:
        variant="lwpr(_[A-Za-z0-9_]+)?",
    params:
        arm=CH5["arm"],
        lwpr=lambda wc: {**CH5["lwpr"]["params"], **CH5_INIT["variants"][wc.variant]},
        init=CH5_INIT,
        variant=lambda wc: wc.variant,
        point=lambda wc: wc.point,
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch5/init_{{variant}}_{{point}}_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch5/init_{{variant}}_{{point}}_seed{{seed}}.tsv"
    script:
        "../scripts/ch5_init_model.py"


rule ch5_init_summary:
    """§5.2 over the seeds: the init_D sweep and the bootstraps (median, min-max band)."""
    input:
        sweeps=[f"{CH5_INIT_DIR}/seed{s}/sweep.csv" for s in CH5_INIT_SEEDS],
        curves=[f"{CH5_INIT_DIR}/seed{s}/curve_{v}_{p}.csv" for s in CH5_INIT_SEEDS
                for v in CH5_VARIANTS for p in CH5_POINTS],
    output:
        sweep=f"{CH5_INIT_DIR}/sweep_summary.csv",
        bootstrap=f"{CH5_INIT_DIR}/bootstrap_summary.csv",
        png=report(
            f"{CH5_INIT_DIR}/fig5_init.png",
            caption="../report/fig5_init.rst",
            category="Chapter 5",
            subcategory="5.2 Initialising the LWPR models",
            labels={"figure": "§5.2", "model": "lwpr"},
        ),
        pdf=f"{CH5_INIT_DIR}/fig5_init.pdf",
    params:
        thesis_init_D=CH5["lwpr"]["params"]["init_D"],
    log:
        f"{RESULTS}/logs/ch5/init_summary.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch5/init_summary.tsv"
    script:
        "../scripts/ch5_init_summary.py"


CH5_XCSF = CH5["xcsf"]
CH5_XCSF_SEEDS = CH5_INIT["seeds"] if "xcsf" in CH5["models"] else []


rule ch5_xcsf_model:
    """Not in the thesis: XCSF's model of one point (condition q, input q̇, output ν) from as
    many i.i.d. random samples as §5.2's LWPR model, one seed."""
    input:
        data=CH5_DATA,
    output:
        curve=f"{CH5_INIT_DIR}/seed{{seed}}/curve_xcsf_{{point}}.csv",
        metrics=f"{CH5_INIT_DIR}/seed{{seed}}/metrics_xcsf_{{point}}.json",
        timing=f"{CH5_INIT_DIR}/seed{{seed}}/timing_xcsf_{{point}}.json",
        model=f"{MODELS}/ch5/xcsf/{{point}}_seed{{seed}}.npz",
    params:
        arm=CH5["arm"],
        xcsf=CH5_XCSF["params"],
        init=CH5_INIT,
        point=lambda wc: wc.point,
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch5/init_xcsf_{{point}}_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch5/init_xcsf_{{point}}_seed{{seed}}.tsv"
    script:
        "../scripts/ch5_xcsf_model.py"


def ch5_runs_on(model, backend):
    """Whether a task model runs on a backend: XCSF's only on ch5.xcsf.backends, and the
    learnt models only when their stage runs."""
    if model == "xcsf":
        return bool(CH5_XCSF_SEEDS) and backend in CH5_XCSF["backends"]
    return model == "analytic" or bool(CH5_INIT_SEEDS)


CH5_TASKS = CH5["tasks"]
CH5_TASKS_DIR = f"{RESULTS}/ch5/tasks"
CH5_TASK_RUNS = [(b, m, s) for b in CH5_TASKS["backends"] for m in CH5_TASKS["models"]
                 for s in CH5_TASKS["seeds"] if ch5_runs_on(m, b)]
CH5_TASK_MODELS = list(dict.fromkeys(m for _, m, _ in CH5_TASK_RUNS))
CH5_COMPARE = [(s, m) for s in CH5_TASKS["seeds"] for m in CH5_TASK_MODELS
               if ("simulator", m, s) in CH5_TASK_RUNS and ("robot", m, s) in CH5_TASK_RUNS]


def ch5_task_models(wc):
    """The seed's §5.2 LWPR models of a learnt task model (none for analytic)."""
    if wc.model == "analytic":
        return {}
    return {p: f"{MODELS}/ch5/{wc.model}/{p}_seed{wc.seed}.npz" for p in CH5_POINTS}


rule ch5_tasks_run:
    """Fig 5.2 (§5.3), one backend, task model and seed: the fingertip and the elbow to the
    same goal, projection method, the models refined online."""
    input:
        unpack(ch5_task_models),
    output:
        ts=f"{CH5_TASKS_DIR}/{{backend}}/{{model}}/seed{{seed}}/timeseries.parquet",
        metrics=f"{CH5_TASKS_DIR}/{{backend}}/{{model}}/seed{{seed}}/metrics.json",
    wildcard_constraints:
        backend="simulator|robot",
        model="analytic|xcsf|lwpr(_[A-Za-z0-9_]+)?",
    params:
        arm=CH5["arm"],
        tasks=CH5_TASKS,
        backend=lambda wc: wc.backend,
        backend_params=lambda wc: CH5["backends"][wc.backend],
        dt=CH5["dt"],
        model=lambda wc: wc.model,
        reading=CH5_INIT["reading"],
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch5/tasks_{{backend}}_{{model}}_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch5/tasks_{{backend}}_{{model}}_seed{{seed}}.tsv"
    script:
        "../scripts/ch5_tasks_run.py"


rule ch5_tasks_figure:
    """Fig 5.2 over the seeds (simulator and robot), and the robot's task-1 transient over the
    simulator's, per seed and task model."""
    input:
        ts=[f"{CH5_TASKS_DIR}/{b}/{m}/seed{s}/timeseries.parquet" for b, m, s in CH5_TASK_RUNS],
    output:
        png=report(
            f"{CH5_TASKS_DIR}/fig5_2.png",
            caption="../report/fig5_2.rst",
            category="Chapter 5",
            subcategory="5.3 Two incompatible tasks",
            labels={"figure": "Fig 5.2"},
        ),
        pdf=f"{CH5_TASKS_DIR}/fig5_2.pdf",
        arm=report(
            f"{CH5_TASKS_DIR}/fig5_2_arm.png",
            caption="../report/fig5_2_arm.rst",
            category="Chapter 5",
            subcategory="5.3 Two incompatible tasks",
            labels={"figure": "Fig 5.2, the arm in 3-D"},
        ),
        compare=[f"{CH5_TASKS_DIR}/compare/{m}/seed{s}/metrics.json" for s, m in CH5_COMPARE],
    params:
        runs=CH5_TASK_RUNS,
        seeds=CH5_TASKS["seeds"],
        compare_keys=CH5_COMPARE,
        conv_tol=CH5_TASKS["conv_tol"],
        arm=CH5["arm"],
        tasks=CH5_TASKS,
    log:
        f"{RESULTS}/logs/ch5/tasks_figure.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch5/tasks_figure.tsv"
    script:
        "../scripts/ch5_tasks_figure.py"


CH5_BOARD_EXPS = ("numpad", "circle")


def ch5_board_runs(exp):
    """(backend, model, seed) of a board experiment (learnt models need §5.2's)."""
    sec = CH5[exp]
    return [(b, m, s) for b in sec["backends"] for m in sec["models"] for s in sec["seeds"]
            if ch5_runs_on(m, b)]


CH5_BOARD_RUNS = {exp: ch5_board_runs(exp) for exp in CH5_BOARD_EXPS}


rule ch5_board_run:
    """§5.3.1 numpad (Fig 5.4) or §5.3.2 circle (Fig 5.6-5.7), one backend, task model and
    seed: the fingertip on the board, a real contact surface."""
    input:
        unpack(ch5_task_models),
    output:
        ts=f"{RESULTS}/ch5/{{exp}}/{{backend}}/{{model}}/seed{{seed}}/timeseries.parquet",
        events=f"{RESULTS}/ch5/{{exp}}/{{backend}}/{{model}}/seed{{seed}}/events.json",
        metrics=f"{RESULTS}/ch5/{{exp}}/{{backend}}/{{model}}/seed{{seed}}/metrics.json",
    wildcard_constraints:
        exp="numpad|circle",
        backend="simulator|robot",
        model="analytic|xcsf|lwpr(_[A-Za-z0-9_]+)?",
    params:
        arm=CH5["arm"],
        exp=lambda wc: wc.exp,
        exp_params=lambda wc: CH5[wc.exp],
        board=CH5["board"],
        backend=lambda wc: wc.backend,
        backend_params=lambda wc: CH5["backends"][wc.backend],
        dt=CH5["dt"],
        model=lambda wc: wc.model,
        reading=CH5_INIT["reading"],
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch5/{{exp}}_{{backend}}_{{model}}_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch5/{{exp}}_{{backend}}_{{model}}_seed{{seed}}.tsv"
    script:
        "../scripts/ch5_board_run.py"


rule ch5_numpad_figure:
    """Fig 5.4: the numpad sequence in the board plane, simulator and robot."""
    input:
        ts=[f"{RESULTS}/ch5/numpad/{b}/{m}/seed{s}/timeseries.parquet"
            for b, m, s in CH5_BOARD_RUNS["numpad"]],
    output:
        png=report(
            f"{RESULTS}/ch5/numpad/fig5_4.png",
            caption="../report/fig5_4.rst",
            category="Chapter 5",
            subcategory="5.3.1 The numpad",
            labels={"figure": "Fig 5.4"},
        ),
        pdf=f"{RESULTS}/ch5/numpad/fig5_4.pdf",
    params:
        exp="numpad",
        exp_params=CH5["numpad"],
        board=CH5["board"],
        runs=CH5_BOARD_RUNS["numpad"],
    log:
        f"{RESULTS}/logs/ch5/numpad_figure.log",
    script:
        "../scripts/ch5_board_figures.py"


rule ch5_circle_figures:
    """Fig 5.6 (the circle in the board plane) and Fig 5.7 (the depth), simulator and robot."""
    input:
        ts=[f"{RESULTS}/ch5/circle/{b}/{m}/seed{s}/timeseries.parquet"
            for b, m, s in CH5_BOARD_RUNS["circle"]],
    output:
        png=report(
            f"{RESULTS}/ch5/circle/fig5_6.png",
            caption="../report/fig5_6.rst",
            category="Chapter 5",
            subcategory="5.3.2 Drawing a circle",
            labels={"figure": "Fig 5.6"},
        ),
        pdf=f"{RESULTS}/ch5/circle/fig5_6.pdf",
        png7=report(
            f"{RESULTS}/ch5/circle/fig5_7.png",
            caption="../report/fig5_7.rst",
            category="Chapter 5",
            subcategory="5.3.2 Drawing a circle",
            labels={"figure": "Fig 5.7"},
        ),
        pdf7=f"{RESULTS}/ch5/circle/fig5_7.pdf",
    params:
        exp="circle",
        exp_params=CH5["circle"],
        board=CH5["board"],
        runs=CH5_BOARD_RUNS["circle"],
    log:
        f"{RESULTS}/logs/ch5/circle_figures.log",
    script:
        "../scripts/ch5_board_figures.py"


CH5_REFINE = CH5["refine"]
CH5_REFINE_RUNS = ([(m, s) for m in CH5_REFINE["models"] for s in CH5_REFINE["seeds"]]
                   if CH5_INIT_SEEDS else [])


rule ch5_refine_run:
    """§5.3.1, one model and seed: the circle on the robot with the simulator-learnt models,
    then after refining them on the robot with numpad runs."""
    input:
        unpack(ch5_task_models),
    output:
        metrics=f"{RESULTS}/ch5/refine/{{model}}/seed{{seed}}/metrics.json",
        model=f"{MODELS}/ch5/refined_on_robot/{{model}}/fingertip_seed{{seed}}.npz",
    wildcard_constraints:
        model="lwpr(_[A-Za-z0-9_]+)?",
    params:
        arm=CH5["arm"],
        robot=CH5["backends"]["robot"],
        numpad=CH5["numpad"],
        circle=CH5["circle"],
        board=CH5["board"],
        dt=CH5["dt"],
        reading=CH5_INIT["reading"],
        trials=CH5_REFINE["trials"],
        n_test=CH5_INIT["n_test"],
        model=lambda wc: wc.model,
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch5/refine_{{model}}_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch5/refine_{{model}}_seed{{seed}}.tsv"
    script:
        "../scripts/ch5_refine_run.py"


CH5_STIFF = CH5["stiffness"]
CH5_STIFF_DIR = f"{RESULTS}/ch5/stiffness"
CH5_STIFF_SETTINGS = [(float(g), float(t)) for t in CH5_STIFF["torque_scales"]
                      for g in CH5_STIFF["gain_scales"]]


rule ch5_stiffness_run:
    """Not in the thesis (§5.4): the circle on the robot backend, exact kinematics, with the
    velocity PID's gains scaled by {gain} and its torque limits by {torque}."""
    output:
        ts=f"{CH5_STIFF_DIR}/g{{gain}}_t{{torque}}/timeseries.parquet",
        metrics=f"{CH5_STIFF_DIR}/g{{gain}}_t{{torque}}/metrics.json",
    wildcard_constraints:
        gain=r"[0-9.]+",
        torque=r"[0-9.]+",
    params:
        arm=CH5["arm"],
        robot=CH5["backends"]["robot"],
        circle=CH5["circle"],
        board=CH5["board"],
        dt=CH5["dt"],
        reading=CH5_INIT["reading"],
        gain_scale=lambda wc: float(wc.gain),
        torque_scale=lambda wc: float(wc.torque),
    log:
        f"{RESULTS}/logs/ch5/stiffness_g{{gain}}_t{{torque}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch5/stiffness_g{{gain}}_t{{torque}}.tsv"
    script:
        "../scripts/ch5_stiffness_run.py"


rule ch5_stiffness_summary:
    """The sweep: table, figure (beside the simulator backend's circle) and ledger metrics."""
    input:
        metrics=[f"{CH5_STIFF_DIR}/g{g}_t{t}/metrics.json" for g, t in CH5_STIFF_SETTINGS],
        simulator=(f"{RESULTS}/ch5/circle/simulator/analytic/seed{CH5['circle']['seeds'][0]}/"
                   "metrics.json"),
    output:
        csv=f"{CH5_STIFF_DIR}/sweep.csv",
        png=report(
            f"{CH5_STIFF_DIR}/stiffness.png",
            caption="../report/ch5_stiffness.rst",
            category="Chapter 5",
            subcategory="5.4 How stiff must the joints be?",
            labels={"figure": "stiffness sweep"},
        ),
        pdf=f"{CH5_STIFF_DIR}/stiffness.pdf",
        metrics=f"{CH5_STIFF_DIR}/metrics.json",
    params:
        settings=CH5_STIFF_SETTINGS,
    log:
        f"{RESULTS}/logs/ch5/stiffness_summary.log",
    script:
        "../scripts/ch5_stiffness_summary.py"


CH5_XCSF_TABLE_INPUTS = (
    [f"{CH5_INIT_DIR}/seed{s}/{k}_{v}_{p}.json" for s in CH5_INIT_SEEDS for v in CH5_VARIANTS
     for p in CH5_POINTS for k in ("metrics", "timing")]
    + [f"{CH5_INIT_DIR}/seed{s}/{k}_xcsf_{p}.json" for s in CH5_XCSF_SEEDS for p in CH5_POINTS
       for k in ("metrics", "timing")]
    + [f"{CH5_TASKS_DIR}/simulator/{m}/seed{s}/metrics.json" for b, m, s in CH5_TASK_RUNS
       if b == "simulator"]
    + [f"{RESULTS}/ch5/{e}/simulator/{m}/seed{s}/metrics.json" for e in CH5_BOARD_EXPS
       for b, m, s in CH5_BOARD_RUNS[e] if b == "simulator"])


rule ch5_xcsf_table:
    """Not in the thesis: LWPR against XCSF on iCub in simulation, accuracy, size, time and the
    experiments' scores."""
    input:
        CH5_XCSF_TABLE_INPUTS,
    output:
        csv=f"{RESULTS}/ch5/xcsf_comparison.csv",
        md=f"{RESULTS}/ch5/xcsf_comparison.md",
    log:
        f"{RESULTS}/logs/ch5/xcsf_table.log",
    script:
        "../scripts/ch5_xcsf_table.py"


CH5_RUN_METRICS = [f"{CH5_INIT_DIR}/seed{s}/metrics_sweep.json" for s in CH5_INIT_SEEDS]
CH5_RUN_METRICS += [f"{CH5_INIT_DIR}/seed{s}/metrics_{v}_{p}.json" for s in CH5_INIT_SEEDS
                    for v in CH5_VARIANTS for p in CH5_POINTS]
CH5_RUN_METRICS += [f"{CH5_TASKS_DIR}/{b}/{m}/seed{s}/metrics.json" for b, m, s in CH5_TASK_RUNS]
CH5_RUN_METRICS += [f"{CH5_TASKS_DIR}/compare/{m}/seed{s}/metrics.json" for s, m in CH5_COMPARE]
CH5_RUN_METRICS += [f"{RESULTS}/ch5/{e}/{b}/{m}/seed{s}/metrics.json" for e in CH5_BOARD_EXPS
                    for b, m, s in CH5_BOARD_RUNS[e]]
CH5_RUN_METRICS += [f"{CH5_INIT_DIR}/seed{s}/metrics_xcsf_{p}.json" for s in CH5_XCSF_SEEDS
                    for p in CH5_POINTS]
CH5_RUN_METRICS += [f"{CH5_STIFF_DIR}/g{g}_t{t}/metrics.json" for g, t in CH5_STIFF_SETTINGS]
CH5_RUN_METRICS += [f"{CH5_STIFF_DIR}/metrics.json"]
CH5_RUN_METRICS += [f"{RESULTS}/ch5/refine/{m}/seed{s}/metrics.json" for m, s in CH5_REFINE_RUNS]
RUN_METRICS += CH5_RUN_METRICS
# the ledger's chapter 5 models: ch5.models plus the bootstrap variants these rules run
CHAPTER_MODELS[5] = list(dict.fromkeys([
    *CHAPTER_MODELS.get(5, []), *(v for v in CH5_VARIANTS if CH5_INIT_SEEDS),
    *CH5_TASK_MODELS, *(m for e in CH5_BOARD_EXPS for _, m, _ in CH5_BOARD_RUNS[e]),
    "analytic"]))
CHAPTER_TARGETS[5] = CH5_RUN_METRICS + (
    [f"{CH5_INIT_DIR}/sweep_summary.csv", f"{CH5_INIT_DIR}/fig5_init.png"]
    if CH5_INIT_SEEDS else []) + ([f"{CH5_TASKS_DIR}/fig5_2.png"] if CH5_TASK_RUNS else []) + (
    [f"{RESULTS}/ch5/numpad/fig5_4.png"] if CH5_BOARD_RUNS["numpad"] else []) + (
    [f"{RESULTS}/ch5/circle/fig5_6.png", f"{RESULTS}/ch5/circle/fig5_7.png"]
    if CH5_BOARD_RUNS["circle"] else []) + [f"{CH5_STIFF_DIR}/stiffness.png"] + (
    [f"{RESULTS}/ch5/xcsf_comparison.md"] if CH5_XCSF_SEEDS else [])


rule ch5:
    """Every chapter 5 output of this profile."""
    input:
        lambda wc: CHAPTER_TARGETS[5],
