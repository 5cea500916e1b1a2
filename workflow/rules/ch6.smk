# Chapter 6, §6.1.1: LWPR learns the inverse dynamics of the chapter 4 arm from random states
# (Fig 6.1, Table 6.1), one job per trial: results/<profile>/ch6/lwpr/id_bootstrap/.
# Needs from the Snakefile: config, RESULTS, RUN_METRICS, CHAPTER_TARGETS.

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


CH6_RUN_METRICS = [f"{CH6_ID_DIR}/trial{s}/metrics.json" for s in CH6_ID_TRIALS]
RUN_METRICS += CH6_RUN_METRICS
CHAPTER_TARGETS[6] = CH6_RUN_METRICS + (
    [f"{CH6_ID_DIR}/summary.csv", f"{CH6_ID_DIR}/fig6_1.png"] if CH6_ID_TRIALS else []
)


rule ch6:
    """Every chapter 6 output of this profile."""
    input:
        lambda wc: CHAPTER_TARGETS[6],
