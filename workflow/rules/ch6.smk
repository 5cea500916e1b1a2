# Chapter 6, §6.1.1: LWPR learns the inverse dynamics of the chapter 4 arm from random states
# (Fig 6.1, Table 6.1), one job per trial: results/<profile>/ch6/lwpr/id_bootstrap/; then two
# compatible tasks under torque control (Fig 6.2-6.4, Algorithm 5), the analytic ID against
# the LWPR ID refined along the task, one job per seed: results/<profile>/ch6/tasks/; and XCSF
# learning the inverse dynamics while reaching (Fig 6.5), one job per seed: ch6/xcsf/id/.
# Fig 6.6: the point-to-point task driven by each seed's Fig 6.5 model: ch6/xcsf/p2p/.
# Needs from the Snakefile: config, RESULTS, MODELS, RUN_METRICS, CHAPTER_TARGETS.

CH6 = config["ch6"]
CH6_ID_BOOT = CH6["id_bootstrap"]
CH6_ID_DIR = f"{RESULTS}/ch6/lwpr/id_bootstrap"
CH6_ID_TRIALS = list(range(CH6_ID_BOOT["trials"])) if "lwpr" in CH6["models"] else []


rule ch6_id_bootstrap_trial:
    """Fig 6.1, one trial: NMAE of the torques and receptive fields along the random bootstrap
    of the LWPR inverse dynamics (Eq. 6.1)."""
    output:
        curve=f"{CH6_ID_DIR}/trial{{seed}}/curve.csv",
        metrics=f"{CH6_ID_DIR}/trial{{seed}}/metrics.json",
    params:
        bootstrap=CH6_ID_BOOT,
        robot=config["robot"],
        seed=lambda wc: int(wc.seed),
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


CH6_TASKS = CH6["tasks"]
CH6_TASKS_DIR = f"{RESULTS}/ch6/tasks"
CH6_TASK_SEEDS = CH6_TASKS["seeds"] if {"analytic", "lwpr"} <= set(CH6["models"]) else []


rule ch6_tasks_seed:
    """Fig 6.2-6.4, one seed: the analytic-ID run, and the LWPR ID (bootstrapped on random
    states, refined along the task with the analytic ID driving) tested after each number of
    refining movements."""
    output:
        table=f"{CH6_TASKS_DIR}/seed{{seed}}/refinement.csv",
        analytic=f"{CH6_TASKS_DIR}/seed{{seed}}/analytic.parquet",
        lwpr=f"{CH6_TASKS_DIR}/seed{{seed}}/lwpr.parquet",
        metrics_analytic=f"{CH6_TASKS_DIR}/seed{{seed}}/metrics_analytic.json",
        metrics_lwpr=f"{CH6_TASKS_DIR}/seed{{seed}}/metrics_lwpr.json",
        png=f"{CH6_TASKS_DIR}/seed{{seed}}/fig6_4.png",
    params:
        tasks=CH6_TASKS,
        bootstrap=CH6_ID_BOOT,
        robot=config["robot"],
        sim=config["sim"],
        control=config["control"],
        seed=lambda wc: int(wc.seed),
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


CH6_RUN_METRICS = [f"{CH6_ID_DIR}/trial{s}/metrics.json" for s in CH6_ID_TRIALS]
CH6_RUN_METRICS += [f"{CH6_TASKS_DIR}/seed{s}/metrics_{m}.json"
                    for s in CH6_TASK_SEEDS for m in ("analytic", "lwpr")]
CH6_RUN_METRICS += [f"{CH6_XID_DIR}/seed{s}/metrics.json" for s in CH6_XID_SEEDS]
CH6_RUN_METRICS += [f"{CH6_P2P_DIR}/seed{s}/metrics.json" for s in CH6_XID_SEEDS]
RUN_METRICS += CH6_RUN_METRICS
CHAPTER_TARGETS[6] = CH6_RUN_METRICS + (
    [f"{CH6_ID_DIR}/summary.csv", f"{CH6_ID_DIR}/fig6_1.png"] if CH6_ID_TRIALS else []
) + ([f"{CH6_TASKS_DIR}/refinement.csv", f"{CH6_TASKS_DIR}/fig6_2.png"]
     + [f"{CH6_TASKS_DIR}/seed{s}/fig6_4.png" for s in CH6_TASK_SEEDS] if CH6_TASK_SEEDS else []
) + ([f"{CH6_XID_DIR}/summary.csv", f"{CH6_XID_DIR}/fig6_5.png"]
     + [f"{CH6_P2P_DIR}/seed{s}/fig6_6.png" for s in CH6_XID_SEEDS] if CH6_XID_SEEDS else [])


rule ch6:
    """Every chapter 6 output of this profile."""
    input:
        lambda wc: CHAPTER_TARGETS[6],
