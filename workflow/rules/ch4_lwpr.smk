# Chapter 4, §4.2 with LWPR: bootstrapped models for §4.3, the Fig 4.2 bootstrap curves over
# trials (one job per trial) and the parameter tuning of §4.2.1 (Table 4.1).
# Needs from the Snakefile: config, RESULTS, MODELS, RUN_METRICS, CHAPTER_TARGETS; from
# ch4.smk: CH4, ch4_seeds, ch4_budget.

CH4_LWPR_DIR = f"{RESULTS}/ch4/lwpr"
CH4_TUNING = CH4["tuning"]


rule ch4_lwpr_model:
    """An LWPR forward-kinematics model of one point, bootstrapped on n random samples."""
    output:
        f"{MODELS}/ch4/lwpr/seed{{seed}}/{{frame}}_n{{n}}.npz",
    wildcard_constraints:
        frame="ee|wrist",
        n=r"\d+",
    params:
        lwpr=CH4["lwpr"]["params"],
        robot=config["robot"],
        n=lambda wc: int(wc.n),
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch4/lwpr/model_seed{{seed}}_{{frame}}_n{{n}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch4/lwpr/model_seed{{seed}}_{{frame}}_n{{n}}.tsv"
    script:
        "../scripts/ch4_lwpr_model.py"


rule ch4_lwpr_bootstrap_trial:
    """Fig 4.2, one trial: velocity NMSE and receptive fields along the random bootstrap."""
    output:
        curve=f"{CH4_LWPR_DIR}/bootstrap/trial{{seed}}/curve.csv",
        metrics=f"{CH4_LWPR_DIR}/bootstrap/trial{{seed}}/metrics.json",
    params:
        lwpr=CH4["lwpr"]["params"],
        robot=config["robot"],
        bootstrap=CH4["bootstrap"],
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch4/lwpr/bootstrap_trial{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch4/lwpr/bootstrap_trial{{seed}}.tsv"
    script:
        "../scripts/ch4_lwpr_bootstrap_trial.py"


CH4_TRIALS = list(range(CH4["bootstrap"]["trials"]))


rule ch4_lwpr_bootstrap_summary:
    """Fig 4.2 over all trials."""
    input:
        expand(f"{CH4_LWPR_DIR}/bootstrap/trial{{seed}}/curve.csv", seed=CH4_TRIALS),
    output:
        summary=f"{CH4_LWPR_DIR}/bootstrap/summary.csv",
        png=report(
            f"{CH4_LWPR_DIR}/bootstrap/fig4_2.png",
            caption="../report/fig4_2.rst",
            category="Chapter 4",
            subcategory="4.2 LWPR bootstrap",
            labels={"figure": "Fig 4.2", "model": "lwpr"},
        ),
        pdf=f"{CH4_LWPR_DIR}/bootstrap/fig4_2.pdf",
    log:
        f"{RESULTS}/logs/ch4/lwpr/bootstrap_summary.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch4/lwpr/bootstrap_summary.tsv"
    script:
        "../scripts/ch4_lwpr_bootstrap_summary.py"


def _tuning_previous(wc):
    order = CH4_TUNING["order"]
    k = order.index(wc.stage)
    return [] if k == 0 else [f"{CH4_LWPR_DIR}/tuning/{order[k - 1]}.json"]


rule ch4_lwpr_tuning_stage:
    """§4.2.1: sweep one LWPR parameter from the values selected by the previous stages."""
    input:
        previous=_tuning_previous,
    output:
        scores=f"{CH4_LWPR_DIR}/tuning/{{stage}}.csv",
        selected=f"{CH4_LWPR_DIR}/tuning/{{stage}}.json",
    wildcard_constraints:
        stage="|".join(CH4_TUNING["order"]),
    params:
        start=CH4["lwpr"]["params"],
        robot=config["robot"],
        values=lambda wc: CH4_TUNING["values"][wc.stage],
        n_samples=CH4_TUNING["n_samples"],
        n_test=CH4_TUNING["n_test"],
        seeds=CH4_TUNING["seeds"],
    log:
        f"{RESULTS}/logs/ch4/lwpr/tuning_{{stage}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch4/lwpr/tuning_{{stage}}.tsv"
    script:
        "../scripts/ch4_lwpr_tuning_stage.py"


rule ch4_lwpr_tuning_table:
    """Table 4.1: the swept choice next to the thesis's values, and both scored."""
    input:
        selected=f"{CH4_LWPR_DIR}/tuning/{CH4_TUNING['order'][-1]}.json",
        stages=expand(f"{CH4_LWPR_DIR}/tuning/{{stage}}.csv", stage=CH4_TUNING["order"]),
    output:
        csv=report(
            f"{CH4_LWPR_DIR}/tuning/table4_1.csv",
            caption="../report/table4_1.rst",
            category="Chapter 4",
            subcategory="4.2 LWPR bootstrap",
            labels={"table": "Table 4.1", "model": "lwpr"},
        ),
        md=f"{CH4_LWPR_DIR}/tuning/table4_1.md",
        metrics=f"{CH4_LWPR_DIR}/tuning/metrics.json",
    params:
        thesis=CH4["lwpr"]["params"],
        robot=config["robot"],
        order=CH4_TUNING["order"],
        values=CH4_TUNING["values"],
        n_samples=CH4_TUNING["n_samples"],
        n_test=CH4_TUNING["n_test"],
        seeds=CH4_TUNING["seeds"],
    log:
        f"{RESULTS}/logs/ch4/lwpr/tuning_table.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch4/lwpr/tuning_table.tsv"
    script:
        "../scripts/ch4_lwpr_tuning_table.py"


if "lwpr" in CH4["models"]:
    _lwpr_runs = [f"{CH4_LWPR_DIR}/bootstrap/trial{s}/metrics.json" for s in CH4_TRIALS]
    _lwpr_runs.append(f"{CH4_LWPR_DIR}/tuning/metrics.json")
    RUN_METRICS += _lwpr_runs
    CHAPTER_TARGETS[4] += _lwpr_runs + [
        f"{CH4_LWPR_DIR}/bootstrap/fig4_2.png",
        f"{CH4_LWPR_DIR}/bootstrap/summary.csv",
        f"{CH4_LWPR_DIR}/tuning/table4_1.csv",
    ]
