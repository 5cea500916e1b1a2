# Chapter 6's random states, one file per stream and seed: data/<profile>/ch6/<stream>/
# (rule ch6_data; data/README.md), read by the jobs below.
# §6.1.1: LWPR learns the inverse dynamics of the chapter 4 arm from random states
# (Fig 6.1, Table 6.1), one job per trial: results/<profile>/ch6/lwpr/id_bootstrap/; then two
# compatible tasks under torque control (Fig 6.2-6.4, Algorithm 5), the analytic ID against
# the LWPR ID refined along the task, one job per seed: results/<profile>/ch6/tasks/; and XCSF
# learning the inverse dynamics while reaching (Fig 6.5), one job per seed: ch6/xcsf/id/.
# Fig 6.6: the point-to-point task driven by each seed's Fig 6.5 model: ch6/xcsf/p2p/.
# Fig 6.7-6.8: the 2-DOF arm under an unknown force and after it, one job per learner and
# seed: ch6/perturbation/<learner>/seed<k>/.
# Needs from the Snakefile: config, RESULTS, MODELS, RUN_METRICS, CHAPTER_TARGETS.

CH6 = config["ch6"]
CH6_ID_BOOT = CH6["id_bootstrap"]
CH6_ID_DIR = f"{RESULTS}/ch6/lwpr/id_bootstrap"
CH6_ID_TRIALS = list(range(CH6_ID_BOOT["trials"])) if "lwpr" in CH6["models"] else []
CH6_TASKS = CH6["tasks"]
CH6_JOINT = CH6["joint"]
CH6_PERT = CH6["perturbation"]
_CH6_RANGES = {"qd_max": CH6_ID_BOOT["qd_max"], "qdd_max": CH6_ID_BOOT["qdd_max"]}
#: what each stream of data/<profile>/ch6/ is drawn for (redlearn.experiments.ch6.data)
CH6_DATA_SPECS = {
    "id": {**_CH6_RANGES, "n_samples": CH6_ID_BOOT["n_samples"],
           "n_test": CH6_ID_BOOT["n_test"]},
    "tasks": {**_CH6_RANGES, "n_samples": CH6_TASKS["bootstrap_samples"]},
    "joint": {**_CH6_RANGES, "kin_samples": CH6_JOINT["kin_samples"],
              "id_samples": CH6_JOINT["id_samples"]},
    "perturb": {"perturbation": CH6_PERT, "bootstrap": CH6_ID_BOOT},
    "perturb_task": {"perturbation": CH6_PERT},
}


def ch6_data_file(stream):
    """The data file of ``stream`` for a job's seed (an input function)."""
    return f"{DATA}/ch6/{stream}/seed{{seed}}.npz"


rule ch6_data:
    """Chapter 6, one stream and seed: the random states (q, q̇, q̈) an inverse-dynamics
    bootstrap learns, with their analytic torques (data/README.md); every learner of the stage
    reads this file."""
    output:
        f"{DATA}/ch6/{{stream}}/seed{{seed}}.npz",
    wildcard_constraints:
        stream="|".join(CH6_DATA_SPECS),
    params:
        spec=lambda wc: CH6_DATA_SPECS[wc.stream],
        stream=lambda wc: wc.stream,
        robot=config["robot"],
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch6/data_{{stream}}_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch6/data_{{stream}}_seed{{seed}}.tsv"
    script:
        "../scripts/ch6_data.py"


rule ch6_id_bootstrap_trial:
    """Fig 6.1, one trial: NMAE of the torques and receptive fields along the random bootstrap
    of the LWPR inverse dynamics (Eq. 6.1)."""
    input:
        data=ch6_data_file("id"),
    output:
        curve=f"{CH6_ID_DIR}/trial{{seed}}/curve.csv",
        metrics=f"{CH6_ID_DIR}/trial{{seed}}/metrics.json",
    params:
        bootstrap=CH6_ID_BOOT,
        robot=config["robot"],
        seed=lambda wc: int(wc.seed),
        data_spec=CH6_DATA_SPECS["id"],
    log:
        f"{RESULTS}/logs/ch6/lwpr/id_bootstrap_trial{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch6/lwpr/id_bootstrap_trial{{seed}}.tsv"
    script:
        "../scripts/ch6_id_bootstrap_trial.py"


rule ch6_id_bootstrap_summary:
    """Fig 6.1 over all trials (mean ± std)."""
    input:
        [f"{CH6_ID_DIR}/trial{s}/curve.csv" for s in CH6_ID_TRIALS],
    output:
        summary=f"{CH6_ID_DIR}/summary.csv",
        png=report(
            f"{CH6_ID_DIR}/fig6_1.png",
            caption="../report/fig6_1.rst",
            category="Chapter 6",
            subcategory="6.1 Learning inverse dynamics",
            labels={"figure": "Fig 6.1", "model": "lwpr"},
        ),
        pdf=f"{CH6_ID_DIR}/fig6_1.pdf",
    log:
        f"{RESULTS}/logs/ch6/lwpr/id_bootstrap_summary.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch6/lwpr/id_bootstrap_summary.tsv"
    script:
        "../scripts/ch6_id_bootstrap_summary.py"


CH6_TASKS_DIR = f"{RESULTS}/ch6/tasks"
CH6_TASK_SEEDS = CH6_TASKS["seeds"] if {"analytic", "lwpr"} <= set(CH6["models"]) else []


rule ch6_tasks_seed:
    """Fig 6.2-6.4, one seed: the analytic-ID run, and the LWPR ID (bootstrapped on random
    states, refined along the task with the analytic ID driving) tested after each number of
    refining movements."""
    input:
        data=ch6_data_file("tasks"),
    output:
        table=f"{CH6_TASKS_DIR}/seed{{seed}}/refinement.csv",
        analytic=f"{CH6_TASKS_DIR}/seed{{seed}}/analytic.parquet",
        lwpr=f"{CH6_TASKS_DIR}/seed{{seed}}/lwpr.parquet",
        metrics_analytic=f"{CH6_TASKS_DIR}/seed{{seed}}/metrics_analytic.json",
        metrics_lwpr=f"{CH6_TASKS_DIR}/seed{{seed}}/metrics_lwpr.json",
        png=f"{CH6_TASKS_DIR}/seed{{seed}}/fig6_4.png",
        model=f"{MODELS}/ch6/lwpr/tasks_seed{{seed}}/id_refined.npz",
        stability=f"{CH6_TASKS_DIR}/seed{{seed}}/stability_lwpr.parquet",
    params:
        tasks=CH6_TASKS,
        bootstrap=CH6_ID_BOOT,
        stability_every=CH6["stability_every"],
        robot=config["robot"],
        sim=config["sim"],
        control=config["control"],
        seed=lambda wc: int(wc.seed),
        data_spec=CH6_DATA_SPECS["tasks"],
    log:
        f"{RESULTS}/logs/ch6/tasks/seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch6/tasks/seed{{seed}}.tsv"
    script:
        "../scripts/ch6_tasks_seed.py"


rule ch6_tasks_summary:
    """Fig 6.2 over seeds: the learnt ID's error after each number of refining movements."""
    input:
        tables=[f"{CH6_TASKS_DIR}/seed{s}/refinement.csv" for s in CH6_TASK_SEEDS],
        metrics_analytic=[f"{CH6_TASKS_DIR}/seed{s}/metrics_analytic.json"
                          for s in CH6_TASK_SEEDS],
    output:
        table=f"{CH6_TASKS_DIR}/refinement.csv",
        png=report(
            f"{CH6_TASKS_DIR}/fig6_2.png",
            caption="../report/fig6_2.rst",
            category="Chapter 6",
            subcategory="6.1 Learning inverse dynamics",
            labels={"figure": "Fig 6.2"},
        ),
    log:
        f"{RESULTS}/logs/ch6/tasks/summary.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch6/tasks/summary.tsv"
    script:
        "../scripts/ch6_tasks_summary.py"


CH6_KIN_READINGS = [r for r in CH6_TASKS["kinematics_readings"] if r in CH4_LWPR_MODELS]
CH6_KIN_SEEDS = [s for s in CH6_TASK_SEEDS if s in CH4["lwpr"]["seeds"]]
CH6_CONDITIONS = (["analytic", "lwpr"] + [f"kin_{r}" for r in CH6_KIN_READINGS]
                  if CH6_TASK_SEEDS else [])


rule ch6_tasks_kin:
    """Fig 6.3-6.4's third condition, one reading and seed: chapter 4's LWPR kinematics of
    the reading (ch6.tasks.kinematics_samples random samples) with the seed's refined LWPR
    ID, both learning."""
    input:
        id_model=f"{MODELS}/ch6/lwpr/tasks_seed{{seed}}/id_refined.npz",
        ee=f"{MODELS}/ch4/{{reading}}/seed{{seed}}/ee_n{CH6_TASKS['kinematics_samples']}.npz",
        wrist=f"{MODELS}/ch4/{{reading}}/seed{{seed}}/wrist_n{CH6_TASKS['kinematics_samples']}.npz",
        metrics_lwpr=f"{CH6_TASKS_DIR}/seed{{seed}}/metrics_lwpr.json",
    output:
        series=f"{CH6_TASKS_DIR}/seed{{seed}}/kin_{{reading}}.parquet",
        metrics=f"{CH6_TASKS_DIR}/seed{{seed}}/metrics_kin_{{reading}}.json",
    wildcard_constraints:
        reading=CH4_LWPR_ONLY,
    params:
        tasks=CH6_TASKS,
        robot=config["robot"],
        sim=config["sim"],
        control=config["control"],
        reading=lambda wc: wc.reading,
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch6/tasks/kin_{{reading}}_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch6/tasks/kin_{{reading}}_seed{{seed}}.tsv"
    script:
        "../scripts/ch6_tasks_kin.py"


rule ch6_tasks_figures:
    """Fig 6.3 (stroboscope of the first seed) and Fig 6.4 over seeds, every condition."""
    input:
        analytic=[f"{CH6_TASKS_DIR}/seed{s}/analytic.parquet" for s in CH6_TASK_SEEDS],
        lwpr=[f"{CH6_TASKS_DIR}/seed{s}/lwpr.parquet" for s in CH6_TASK_SEEDS],
        kin=[f"{CH6_TASKS_DIR}/seed{s}/kin_{r}.parquet"
             for r in CH6_KIN_READINGS for s in CH6_KIN_SEEDS],
    output:
        fig63=report(
            f"{CH6_TASKS_DIR}/fig6_3.png",
            caption="../report/fig6_3.rst",
            category="Chapter 6",
            subcategory="6.1 Learning inverse dynamics",
            labels={"figure": "Fig 6.3"},
        ),
        fig64=report(
            f"{CH6_TASKS_DIR}/fig6_4.png",
            caption="../report/fig6_4.rst",
            category="Chapter 6",
            subcategory="6.1 Learning inverse dynamics",
            labels={"figure": "Fig 6.4"},
        ),
    params:
        tasks=CH6_TASKS,
        robot=config["robot"],
        sim=config["sim"],
        control=config["control"],
        readings=CH6_KIN_READINGS,
        kin_seeds=CH6_KIN_SEEDS,
    log:
        f"{RESULTS}/logs/ch6/tasks/figures.log",
    script:
        "../scripts/ch6_tasks_figures.py"


CH6_XID = CH6["xcsf_id"]
CH6_XID_DIR = f"{RESULTS}/ch6/xcsf/id"
CH6_XID_SEEDS = CH6_XID["seeds"] if "xcsf" in CH6["models"] else []


rule ch6_xcsf_id:
    """Fig 6.5, one run: XCSF learns the inverse dynamics (Eq. 6.2) while the arm reaches
    random goals with the analytic models."""
    output:
        curve=f"{CH6_XID_DIR}/seed{{seed}}/curve.csv",
        metrics=f"{CH6_XID_DIR}/seed{{seed}}/metrics.json",
        model=f"{MODELS}/ch6/xcsf/seed{{seed}}/id.npz",
    params:
        xcsf_id=CH6_XID,
        robot=config["robot"],
        sim=config["sim"],
        control=config["control"],
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch6/xcsf/id_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch6/xcsf/id_seed{{seed}}.tsv"
    script:
        "../scripts/ch6_xcsf_id.py"


rule ch6_xcsf_id_summary:
    """Fig 6.5 over runs (mean ± std)."""
    input:
        [f"{CH6_XID_DIR}/seed{s}/curve.csv" for s in CH6_XID_SEEDS],
    output:
        summary=f"{CH6_XID_DIR}/summary.csv",
        png=report(
            f"{CH6_XID_DIR}/fig6_5.png",
            caption="../report/fig6_5.rst",
            category="Chapter 6",
            subcategory="6.1 Learning inverse dynamics",
            labels={"figure": "Fig 6.5"},
        ),
    params:
        max_pop=CH6_XID["params"]["max_pop"],
    log:
        f"{RESULTS}/logs/ch6/xcsf/id_summary.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch6/xcsf/id_summary.tsv"
    script:
        "../scripts/ch6_xcsf_id_summary.py"


CH6_P2P = CH6["xcsf_p2p"]
CH6_P2P_DIR = f"{RESULTS}/ch6/xcsf/p2p"


rule ch6_xcsf_p2p:
    """Fig 6.6, one run: the point-to-point task driven by the torques of the seed's Fig 6.5
    XCSF model (Eq. 6.3), learning on."""
    input:
        model=f"{MODELS}/ch6/xcsf/seed{{seed}}/id.npz",
    output:
        series=f"{CH6_P2P_DIR}/seed{{seed}}/timeseries.parquet",
        stability=f"{CH6_P2P_DIR}/seed{{seed}}/stability.parquet",
        metrics=f"{CH6_P2P_DIR}/seed{{seed}}/metrics.json",
        png=report(
            f"{CH6_P2P_DIR}/seed{{seed}}/fig6_6.png",
            caption="../report/fig6_6.rst",
            category="Chapter 6",
            subcategory="6.1 Learning inverse dynamics",
            labels={"figure": "Fig 6.6", "seed": "{seed}"},
        ),
    params:
        p2p=CH6_P2P,
        qd_max=CH6_XID["qd_max"],
        stability_every=CH6["stability_every"],
        robot=config["robot"],
        sim=config["sim"],
        control=config["control"],
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch6/xcsf/p2p_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch6/xcsf/p2p_seed{{seed}}.tsv"
    script:
        "../scripts/ch6_xcsf_p2p.py"


CH6_PERT_DIR = f"{RESULTS}/ch6/perturbation"
CH6_PERT_LEARNERS = [m for m in CH6_PERT["learners"] if m.split("_")[0] in CH6["models"]]
CH6_PERT_SEEDS = CH6_PERT["seeds"] if CH6_PERT_LEARNERS else []


rule ch6_perturb_run:
    """Fig 6.7-6.8, one learner and seed: the 2-DOF arm under the force with learning on (then
    the force removed: after-effects) and with learning off."""
    input:
        data=lambda wc: ch6_data_file(
            "perturb_task" if wc.learner == "lwpr_task" else "perturb").format(seed=wc.seed),
    output:
        on=f"{CH6_PERT_DIR}/{{learner}}/seed{{seed}}/on.parquet",
        off=f"{CH6_PERT_DIR}/{{learner}}/seed{{seed}}/off.parquet",
        reaches=f"{CH6_PERT_DIR}/{{learner}}/seed{{seed}}/reaches.csv",
        stability_on=f"{CH6_PERT_DIR}/{{learner}}/seed{{seed}}/stability_on.parquet",
        stability_off=f"{CH6_PERT_DIR}/{{learner}}/seed{{seed}}/stability_off.parquet",
        metrics=f"{CH6_PERT_DIR}/{{learner}}/seed{{seed}}/metrics.json",
    wildcard_constraints:
        learner="lwpr|lwpr_task|xcsf",
    params:
        perturbation=CH6_PERT,
        stability_every=CH6["stability_every"],
        bootstrap=CH6_ID_BOOT,
        xcsf=CH6["xcsf_id"]["params"],
        robot=config["robot"],
        sim=config["sim"],
        control=config["control"],
        learner=lambda wc: wc.learner,
        seed=lambda wc: int(wc.seed),
        data_spec=lambda wc: CH6_DATA_SPECS["perturb_task" if wc.learner == "lwpr_task"
                                           else "perturb"],
    log:
        f"{RESULTS}/logs/ch6/perturbation/{{learner}}_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch6/perturbation/{{learner}}_seed{{seed}}.tsv"
    script:
        "../scripts/ch6_perturb_run.py"


rule ch6_perturb_analytic:
    """The analytic ID under the same task: without the force (the baseline), under τ = Jᵀf
    and under PyBullet's external force (the check that both apply the same force)."""
    output:
        reaches=f"{CH6_PERT_DIR}/analytic/reaches.csv",
        metrics=f"{CH6_PERT_DIR}/analytic/metrics.json",
    params:
        perturbation=CH6_PERT,
        robot=config["robot"],
        sim=config["sim"],
        control=config["control"],
    log:
        f"{RESULTS}/logs/ch6/perturbation/analytic.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch6/perturbation/analytic.tsv"
    script:
        "../scripts/ch6_perturb_analytic.py"


rule ch6_perturb_compare:
    """§6.2.2, one seed: XCSF's adaptation and recovery times over LWPR's."""
    input:
        lwpr=f"{CH6_PERT_DIR}/lwpr/seed{{seed}}/metrics.json",
        xcsf=f"{CH6_PERT_DIR}/xcsf/seed{{seed}}/metrics.json",
    output:
        metrics=f"{CH6_PERT_DIR}/compare/seed{{seed}}/metrics.json",
    params:
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch6/perturbation/compare_seed{{seed}}.log",
    script:
        "../scripts/ch6_perturb_compare.py"


rule ch6_perturb_figures:
    """Fig 6.7 and 6.8 for one learner over its seeds (mean ± std), and the reach table."""
    input:
        on=[f"{CH6_PERT_DIR}/{{learner}}/seed{s}/on.parquet" for s in CH6_PERT_SEEDS],
        off=[f"{CH6_PERT_DIR}/{{learner}}/seed{s}/off.parquet" for s in CH6_PERT_SEEDS],
        reaches=[f"{CH6_PERT_DIR}/{{learner}}/seed{s}/reaches.csv" for s in CH6_PERT_SEEDS],
    output:
        reaches=f"{CH6_PERT_DIR}/{{learner}}/reaches.csv",
        fig67=report(
            f"{CH6_PERT_DIR}/{{learner}}/fig6_7.png",
            caption="../report/fig6_7.rst",
            category="Chapter 6",
            subcategory="6.2 Dealing with perturbations",
            labels={"figure": "Fig 6.7", "model": "{learner}"},
        ),
        fig68=report(
            f"{CH6_PERT_DIR}/{{learner}}/fig6_8.png",
            caption="../report/fig6_8.rst",
            category="Chapter 6",
            subcategory="6.2 Dealing with perturbations",
            labels={"figure": "Fig 6.8", "model": "{learner}"},
        ),
    wildcard_constraints:
        learner="lwpr|lwpr_task|xcsf",
    params:
        perturbation=CH6_PERT,
        learner=lambda wc: wc.learner,
    log:
        f"{RESULTS}/logs/ch6/perturbation/{{learner}}_figures.log",
    script:
        "../scripts/ch6_perturb_figures.py"


CH6_JOINT_DIR = f"{RESULTS}/ch6/joint"
CH6_JOINT_SEEDS = CH6_JOINT["seeds"] if "lwpr" in CH6["models"] else []


rule ch6_joint_seed:
    """§6.3, one seed: kinematics and inverse dynamics from short random bootstraps, learnt
    simultaneously or one after the other (both schedules, the same bootstraps)."""
    input:
        data=ch6_data_file("joint"),
    output:
        simultaneous=f"{CH6_JOINT_DIR}/seed{{seed}}/simultaneous.parquet",
        sequential=f"{CH6_JOINT_DIR}/seed{{seed}}/sequential.parquet",
        metrics=f"{CH6_JOINT_DIR}/seed{{seed}}/metrics.json",
    params:
        joint=CH6_JOINT,
        tasks=CH6_TASKS,
        kin_params=lwpr_params(CH6_JOINT["reading"]),
        id_params=CH6_ID_BOOT["params"],
        bootstrap=CH6_ID_BOOT,
        robot=config["robot"],
        sim=config["sim"],
        control=config["control"],
        seed=lambda wc: int(wc.seed),
        data_spec=CH6_DATA_SPECS["joint"],
    log:
        f"{RESULTS}/logs/ch6/joint/seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch6/joint/seed{{seed}}.tsv"
    script:
        "../scripts/ch6_joint_seed.py"


rule ch6_joint_figure:
    """§6.3 over seeds: the end-effector error of both schedules."""
    input:
        simultaneous=[f"{CH6_JOINT_DIR}/seed{s}/simultaneous.parquet" for s in CH6_JOINT_SEEDS],
        sequential=[f"{CH6_JOINT_DIR}/seed{s}/sequential.parquet" for s in CH6_JOINT_SEEDS],
    output:
        png=report(
            f"{CH6_JOINT_DIR}/schedules.png",
            caption="../report/ch6_joint.rst",
            category="Chapter 6",
            subcategory="6.3 Extensions",
            labels={"figure": "kinematics and dynamics learnt at once"},
        ),
    log:
        f"{RESULTS}/logs/ch6/joint/figure.log",
    script:
        "../scripts/ch6_joint_figure.py"


CH6_SIZE_RUNS = ([f"{CH6_ID_DIR}/trial{s}/metrics.json" for s in CH6_ID_TRIALS]
                 + [f"{CH6_XID_DIR}/seed{s}/metrics.json" for s in CH6_XID_SEEDS]
                 + [f"{CH6_PERT_DIR}/{m}/seed{s}/metrics.json"
                    for m in CH6_PERT_LEARNERS for s in CH6_PERT_SEEDS])


rule ch6_sizes:
    """§6.3: the sizes and accuracies the chapter 6 models reach (from their runs' metrics),
    and the ledger's size ratio of the LWPR and XCSF inverse dynamics."""
    input:
        CH6_SIZE_RUNS,
    output:
        csv=f"{RESULTS}/ch6/sizes.csv",
        md=f"{RESULTS}/ch6/sizes.md",
        metrics=f"{RESULTS}/ch6/sizes_metrics.json",
    log:
        f"{RESULTS}/logs/ch6/sizes.log",
    script:
        "../scripts/ch6_sizes.py"


CH6_RUN_METRICS = [f"{CH6_ID_DIR}/trial{s}/metrics.json" for s in CH6_ID_TRIALS]
CH6_RUN_METRICS += [f"{CH6_TASKS_DIR}/seed{s}/metrics_{m}.json"
                    for s in CH6_TASK_SEEDS for m in ("analytic", "lwpr")]
CH6_RUN_METRICS += [f"{CH6_TASKS_DIR}/seed{s}/metrics_kin_{r}.json"
                    for r in CH6_KIN_READINGS for s in CH6_KIN_SEEDS]
CH6_RUN_METRICS += [f"{CH6_XID_DIR}/seed{s}/metrics.json" for s in CH6_XID_SEEDS]
CH6_RUN_METRICS += [f"{CH6_P2P_DIR}/seed{s}/metrics.json" for s in CH6_XID_SEEDS]
CH6_RUN_METRICS += [f"{CH6_JOINT_DIR}/seed{s}/metrics.json" for s in CH6_JOINT_SEEDS]
CH6_RUN_METRICS += ([f"{RESULTS}/ch6/sizes_metrics.json"]
                    if CH6_ID_TRIALS and CH6_XID_SEEDS else [])
CH6_RUN_METRICS += [f"{CH6_PERT_DIR}/{m}/seed{s}/metrics.json"
                    for m in CH6_PERT_LEARNERS for s in CH6_PERT_SEEDS]
CH6_RUN_METRICS += [f"{CH6_PERT_DIR}/analytic/metrics.json"] if "analytic" in CH6["models"] else []
CH6_RUN_METRICS += ([f"{CH6_PERT_DIR}/compare/seed{s}/metrics.json" for s in CH6_PERT_SEEDS]
                    if {"lwpr", "xcsf"} <= set(CH6_PERT_LEARNERS) else [])
RUN_METRICS += CH6_RUN_METRICS
# the ledger's chapter 6 models: ch6.models plus the variants these rules run (the learnt-
# kinematics conditions of Fig 6.3-6.4, the task-region LWPR of Fig 6.7-6.8)
CHAPTER_MODELS[6] = [*CHAPTER_MODELS.get(6, []),
                     *(f"kin_{r}" for r in CH6_KIN_READINGS if CH6_KIN_SEEDS),
                     *(m for m in CH6_PERT_LEARNERS if m not in CH6["models"])]
CHAPTER_TARGETS[6] = CH6_RUN_METRICS + (
    [f"{CH6_ID_DIR}/summary.csv", f"{CH6_ID_DIR}/fig6_1.png"] if CH6_ID_TRIALS else []
) + ([f"{CH6_TASKS_DIR}/refinement.csv", f"{CH6_TASKS_DIR}/fig6_2.png"]
     + [f"{CH6_TASKS_DIR}/seed{s}/fig6_4.png" for s in CH6_TASK_SEEDS]
     + [f"{CH6_TASKS_DIR}/fig6_3.png", f"{CH6_TASKS_DIR}/fig6_4.png"] if CH6_TASK_SEEDS else []
) + ([f"{CH6_XID_DIR}/summary.csv", f"{CH6_XID_DIR}/fig6_5.png"]
     + [f"{CH6_P2P_DIR}/seed{s}/fig6_6.png" for s in CH6_XID_SEEDS] if CH6_XID_SEEDS else []
) + [f"{CH6_PERT_DIR}/{m}/{f}" for m in CH6_PERT_LEARNERS
     for f in ("reaches.csv", "fig6_7.png", "fig6_8.png")
] + ([f"{CH6_JOINT_DIR}/schedules.png"] if CH6_JOINT_SEEDS else []
) + [f"{RESULTS}/ch6/sizes.md"]


rule ch6:
    """Every chapter 6 output of this profile."""
    input:
        lambda wc: CHAPTER_TARGETS[6],
