# Chapter 4, §4.4 with XCSF: online learning while reaching random goals (Fig 4.8, one job per
# run), the same learner on i.i.d. random samples (one job per run), the compacted model with
# several gains (Fig 4.9) and why its misses happen. Fig 4.10 is rule ch4_under_xcsf; its
# seeds are summarised here.
# Needs from the Snakefile: config, RESULTS, MODELS, RUN_METRICS, CHAPTER_TARGETS; from
# ch4.smk: CH4.

CH4_XCSF_DIR = f"{RESULTS}/ch4/xcsf"
CH4_XCSF = CH4["xcsf"]


#: what each stream of data/<profile>/ch4/xcsf/ is drawn for (redlearn.experiments.ch4.xcsf_data)
CH4_XCSF_DATA_SPECS = {
    "eval": {"n_eval": CH4_XCSF["reaching"]["n_eval"]},
    "iid": {"iterations": CH4_XCSF["reaching"]["iterations"],
            "eval_every": CH4_XCSF["reaching"]["eval_every"],
            "qdot_max": CH4_XCSF["iid"]["qdot_max"]},
}


def ch4_xcsf_data_file(stream):
    return f"{DATA}/ch4/xcsf/{stream}/seed{{seed}}.npz"


rule ch4_xcsf_data:
    """Fig 4.8, one stream and seed: the held-out evaluation set (read by the reaching run and
    the i.i.d. run) or the i.i.d. run's samples (data/README.md)."""
    output:
        f"{DATA}/ch4/xcsf/{{stream}}/seed{{seed}}.npz",
    wildcard_constraints:
        stream="eval|iid",
    params:
        spec=lambda wc: CH4_XCSF_DATA_SPECS[wc.stream],
        stream=lambda wc: wc.stream,
        robot=config["robot"],
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch4/xcsf/data_{{stream}}_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch4/xcsf/data_{{stream}}_seed{{seed}}.tsv"
    script:
        "../scripts/ch4_xcsf_data.py"


rule ch4_xcsf_reaching:
    """Fig 4.8, one run: XCSF learns ν = J(q) q̇ from scratch while the arm reaches goals."""
    input:
        data=ch4_xcsf_data_file("eval"),
    output:
        curve=f"{CH4_XCSF_DIR}/reaching/seed{{seed}}/curve.csv",
        goals=f"{CH4_XCSF_DIR}/reaching/seed{{seed}}/goals.csv",
        metrics=f"{CH4_XCSF_DIR}/reaching/seed{{seed}}/metrics.json",
        model=f"{MODELS}/ch4/xcsf/seed{{seed}}/ee_reaching.npz",
    params:
        xcsf=CH4_XCSF["params"],
        reaching=CH4_XCSF["reaching"],
        robot=config["robot"],
        sim=config["sim"],
        control=config["control"],
        seed=lambda wc: int(wc.seed),
        data_spec=CH4_XCSF_DATA_SPECS["eval"],
    log:
        f"{RESULTS}/logs/ch4/xcsf/reaching_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch4/xcsf/reaching_seed{{seed}}.tsv"
    script:
        "../scripts/ch4_xcsf_reaching.py"


rule ch4_xcsf_kp:
    """Fig 4.9, one run: the compacted model, frozen, reaches goals with several K_p."""
    input:
        model=f"{MODELS}/ch4/xcsf/seed{{seed}}/ee_reaching.npz",
    output:
        series=f"{CH4_XCSF_DIR}/kp/seed{{seed}}/errors.parquet",
        goals=f"{CH4_XCSF_DIR}/kp/seed{{seed}}/goals.csv",
        metrics=f"{CH4_XCSF_DIR}/kp/seed{{seed}}/metrics.json",
    params:
        kp=CH4_XCSF["kp_versatility"],
        robot=config["robot"],
        sim=config["sim"],
        control=config["control"],
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch4/xcsf/kp_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch4/xcsf/kp_seed{{seed}}.tsv"
    script:
        "../scripts/ch4_xcsf_kp.py"


rule ch4_xcsf_summary:
    """Fig 4.8 over all runs and Fig 4.9 of the first run."""
    input:
        curves=expand(f"{CH4_XCSF_DIR}/reaching/seed{{seed}}/curve.csv", seed=CH4_XCSF["seeds"]),
        kp=f"{CH4_XCSF_DIR}/kp/seed{CH4_XCSF['seeds'][0]}/errors.parquet",
    output:
        summary=f"{CH4_XCSF_DIR}/reaching/summary.csv",
        fig4_8=report(
            f"{CH4_XCSF_DIR}/fig4_8.png",
            caption="../report/fig4_8.rst",
            category="Chapter 4",
            subcategory="4.4 XCSF",
            labels={"figure": "Fig 4.8", "model": "xcsf"},
        ),
        fig4_8_pdf=f"{CH4_XCSF_DIR}/fig4_8.pdf",
        fig4_9=report(
            f"{CH4_XCSF_DIR}/fig4_9.png",
            caption="../report/fig4_9.rst",
            category="Chapter 4",
            subcategory="4.4 XCSF",
            labels={"figure": "Fig 4.9", "model": "xcsf"},
        ),
        fig4_9_pdf=f"{CH4_XCSF_DIR}/fig4_9.pdf",
    params:
        compaction_start=CH4_XCSF["params"].get("compaction_start"),
        precision=CH4_XCSF["kp_versatility"]["precision"],
    log:
        f"{RESULTS}/logs/ch4/xcsf/summary.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch4/xcsf/summary.tsv"
    script:
        "../scripts/ch4_xcsf_summary.py"


rule ch4_xcsf_kp_summary:
    """Fig 4.9 over all runs: each missed goal classified (timeout, singular, slow, stalled)."""
    input:
        goals=expand(f"{CH4_XCSF_DIR}/kp/seed{{seed}}/goals.csv", seed=CH4_XCSF["seeds"]),
    output:
        table=f"{CH4_XCSF_DIR}/kp/misses.csv",
        fig=report(
            f"{CH4_XCSF_DIR}/fig4_9_misses.png",
            caption="../report/fig4_9_misses.rst",
            category="Chapter 4",
            subcategory="4.4 XCSF",
            labels={"figure": "Fig 4.9 misses", "model": "xcsf"},
        ),
        fig_pdf=f"{CH4_XCSF_DIR}/fig4_9_misses.pdf",
    params:
        seeds=CH4_XCSF["seeds"],
        precision=CH4_XCSF["kp_versatility"]["precision"],
    log:
        f"{RESULTS}/logs/ch4/xcsf/kp_summary.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch4/xcsf/kp_summary.tsv"
    script:
        "../scripts/ch4_xcsf_kp_summary.py"


rule ch4_xcsf_iid:
    """Fig 4.8's learner, iterations, compaction and evaluation on i.i.d. random samples."""
    input:
        eval=ch4_xcsf_data_file("eval"),
        iid=ch4_xcsf_data_file("iid"),
    output:
        curve=f"{CH4_XCSF_DIR}/iid/seed{{seed}}/curve.csv",
        metrics=f"{CH4_XCSF_DIR}/iid/seed{{seed}}/metrics.json",
    params:
        xcsf=CH4_XCSF["params"],
        reaching=CH4_XCSF["reaching"],
        iid=CH4_XCSF["iid"],
        robot=config["robot"],
        sim=config["sim"],
        control=config["control"],
        seed=lambda wc: int(wc.seed),
        data_spec=CH4_XCSF_DATA_SPECS,
    log:
        f"{RESULTS}/logs/ch4/xcsf/iid_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch4/xcsf/iid_seed{{seed}}.tsv"
    script:
        "../scripts/ch4_xcsf_iid.py"


rule ch4_xcsf_under_summary:
    """Fig 4.10 over all seeds: the last reach of each run, deviation per reach."""
    input:
        timeseries=expand(f"{CH4_XCSF_DIR}/under/seed{{seed}}/timeseries.parquet",
                          seed=CH4_XCSF["seeds"]),
        reaches=expand(f"{CH4_XCSF_DIR}/under/seed{{seed}}/reaches.csv",
                       seed=CH4_XCSF["seeds"]),
    output:
        table=f"{CH4_XCSF_DIR}/under_seeds.csv",
        fig_seeds=report(
            f"{CH4_XCSF_DIR}/fig4_10_seeds.png",
            caption="../report/fig4_10_seeds.rst",
            category="Chapter 4",
            subcategory="4.4 XCSF",
            labels={"figure": "Fig 4.10 seeds", "model": "xcsf"},
        ),
        fig_seeds_pdf=f"{CH4_XCSF_DIR}/fig4_10_seeds.pdf",
        fig_deviation=report(
            f"{CH4_XCSF_DIR}/fig4_10_deviation.png",
            caption="../report/fig4_10_seeds.rst",
            category="Chapter 4",
            subcategory="4.4 XCSF",
            labels={"figure": "Fig 4.10 deviation", "model": "xcsf"},
        ),
        fig_deviation_pdf=f"{CH4_XCSF_DIR}/fig4_10_deviation.pdf",
    params:
        seeds=CH4_XCSF["seeds"],
        points=[CH4["under"]["start"], CH4["under"]["goal"]],
        windows=CH4_XCSF["under"]["windows"],
        precision=CH4["under"]["precision"],
    log:
        f"{RESULTS}/logs/ch4/xcsf/under_summary.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch4/xcsf/under_summary.tsv"
    script:
        "../scripts/ch4_xcsf_under_summary.py"


if "xcsf" in CH4["models"]:
    _xcsf_runs = [
        f"{CH4_XCSF_DIR}/{stage}/seed{s}/metrics.json"
        for stage in ("reaching", "kp", "iid")
        for s in CH4_XCSF["seeds"]
    ]
    RUN_METRICS += _xcsf_runs
    CHAPTER_TARGETS[4] += _xcsf_runs + [
        f"{CH4_XCSF_DIR}/fig4_8.png",
        f"{CH4_XCSF_DIR}/fig4_9.png",
        f"{CH4_XCSF_DIR}/reaching/summary.csv",
        f"{CH4_XCSF_DIR}/kp/misses.csv",
        f"{CH4_XCSF_DIR}/fig4_9_misses.png",
        f"{CH4_XCSF_DIR}/under_seeds.csv",
        f"{CH4_XCSF_DIR}/fig4_10_seeds.png",
        f"{CH4_XCSF_DIR}/fig4_10_deviation.png",
    ]
