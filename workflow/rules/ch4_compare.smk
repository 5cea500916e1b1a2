# What the thesis left undone (§4.5, §7.2.1): LWPR and XCSF on identical data, one job per
# seed, then a table, a figure and who wins where.
# Needs from the Snakefile: config, RESULTS, RUN_METRICS, CHAPTER_TARGETS, CHAPTER_MODELS;
# from ch4.smk: CH4.

CH4_COMPARE_DIR = f"{RESULTS}/ch4/compare"
CH4_COMPARE = CH4["compare"]


rule ch4_compare_data:
    """The seed's random and online reaching streams (recorded with the exact models) and a
    held-out set of each: every learner of the comparison reads this one file."""
    output:
        f"{CH4_DATA_DIR}/compare/seed{{seed}}.npz",
    params:
        compare={k: CH4_COMPARE[k] for k in ("n_samples", "n_test", "kp", "precision",
                                             "goal_timeout")},
        robot=config["robot"],
        sim=config["sim"],
        control=config["control"],
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch4/data/compare_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch4/data/compare_seed{{seed}}.tsv"
    script:
        "../scripts/ch4_compare_data.py"


rule ch4_compare_run:
    """Every learner on the same random and reaching streams, scored in velocity space."""
    input:
        data=f"{CH4_DATA_DIR}/compare/seed{{seed}}.npz",
    output:
        curves=f"{CH4_COMPARE_DIR}/seed{{seed}}/curves.csv",
        # one metrics file per LWPR reading m: the ledger's model m_vs_xcsf
        metrics=[f"{CH4_COMPARE_DIR}/seed{{seed}}/metrics_{m}_vs_xcsf.json"
                 for m in CH4_LWPR_MODELS],
    params:
        compare=CH4_COMPARE,
        lwpr={m: lwpr_params(m) for m in CH4_LWPR_MODELS},
        xcsf=CH4["xcsf"]["params"],
        robot=config["robot"],
        sim=config["sim"],
        control=config["control"],
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch4/compare/seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch4/compare/seed{{seed}}.tsv"
    script:
        "../scripts/ch4_compare_run.py"


rule ch4_compare_summary:
    """The comparison table, figure and verdicts over seeds."""
    input:
        expand(f"{CH4_COMPARE_DIR}/seed{{seed}}/curves.csv", seed=CH4_COMPARE["seeds"]),
    output:
        table=report(
            f"{CH4_COMPARE_DIR}/comparison.csv",
            caption="../report/compare_table.rst",
            category="Chapter 4",
            subcategory="4.5 LWPR vs XCSF",
            labels={"table": "comparison"},
        ),
        md=f"{CH4_COMPARE_DIR}/comparison.md",
        png=report(
            f"{CH4_COMPARE_DIR}/comparison.png",
            caption="../report/compare_figure.rst",
            category="Chapter 4",
            subcategory="4.5 LWPR vs XCSF",
            labels={"figure": "comparison"},
        ),
        pdf=f"{CH4_COMPARE_DIR}/comparison.pdf",
    log:
        f"{RESULTS}/logs/ch4/compare/summary.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch4/compare/summary.tsv"
    script:
        "../scripts/ch4_compare_summary.py"


if CH4_LWPR_MODELS and "xcsf" in CH4["models"]:
    # the ledger's model names: one per LWPR reading
    CHAPTER_MODELS[4] = [*CHAPTER_MODELS[4], *(f"{m}_vs_xcsf" for m in CH4_LWPR_MODELS)]
    _compare_runs = [f"{CH4_COMPARE_DIR}/seed{s}/metrics_{m}_vs_xcsf.json"
                     for s in CH4_COMPARE["seeds"] for m in CH4_LWPR_MODELS]
    RUN_METRICS += _compare_runs
    CHAPTER_TARGETS[4] += _compare_runs + [
        f"{CH4_COMPARE_DIR}/comparison.csv",
        f"{CH4_COMPARE_DIR}/comparison.png",
    ]
