# Chapter 4, §4.3.2-4.3.3 with each LWPR reading's models, one change at a time from the §4.3
# run: the bootstrap length, the loop closed on the model's own ξ̂ (§3.4), learning off during
# control. One job per (reading, case, seed) runs every setting; then the table of which setting
# reproduces which claim, and its figure.
# Needs from the Snakefile: config, RESULTS, MODELS, RUN_METRICS, CHAPTER_TARGETS; from
# ch4.smk: CH4, CH4_LWPR_MODELS; from ch4_lwpr.smk: CH4_LWPR_ONLY, CH4_READINGS_DIR.

from redlearn.experiments.ch4 import ablation as ch4_ablation

CH4_ABLATION = CH4["ablation"]
CH4_ABLATION_SETTINGS = ch4_ablation.settings(CH4_ABLATION, CH4["lwpr"]["bootstrap_combined"])


def _ablation_models(wc):
    base = f"{MODELS}/ch4/{wc.model}/seed{wc.seed}"
    sizes = sorted({spec["bootstrap"] for spec in CH4_ABLATION_SETTINGS.values()})
    return [f"{base}/{frame}_n{n}.npz" for n in sizes for frame in ("ee", "wrist")]


def _ablation_dir(setting):
    return f"{RESULTS}/ch4/{{model}}/ablation/{{case}}/{setting}/seed{{seed}}"


rule ch4_lwpr_ablation:
    """§4.3.2 or §4.3.3 with one reading's models and one seed, under every setting."""
    input:
        _ablation_models,
    output:
        metrics=[f"{_ablation_dir(s)}/metrics.json" for s in CH4_ABLATION_SETTINGS],
        timeseries=[f"{_ablation_dir(s)}/timeseries.parquet" for s in CH4_ABLATION_SETTINGS],
    wildcard_constraints:
        model=CH4_LWPR_ONLY,
        case="full|over",
    params:
        case=lambda wc: CH4[wc.case],
        settings=CH4_ABLATION_SETTINGS,
        models=lambda wc: f"{MODELS}/ch4/{wc.model}/seed{wc.seed}",
        robot=config["robot"],
        sim=config["sim"],
        control=config["control"],
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch4/{{model}}/ablation/{{case}}_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch4/{{model}}/ablation/{{case}}_seed{{seed}}.tsv"
    script:
        "../scripts/ch4_lwpr_ablation.py"


CH4_ABLATION_RUNS = [
    f"{RESULTS}/ch4/{model}/ablation/{case}/{setting}/seed{seed}/metrics.json"
    for model in CH4_LWPR_MODELS
    for case in CH4_ABLATION["cases"]
    for setting in CH4_ABLATION_SETTINGS
    for seed in CH4_ABLATION["seeds"]
]


rule ch4_lwpr_ablation_summary:
    """Which setting reproduces which claim, for each reading (table and figure)."""
    input:
        runs=CH4_ABLATION_RUNS,
        claims="workflow/config/claims.yaml",
    output:
        csv=report(
            f"{CH4_READINGS_DIR}/ablation.csv",
            caption="../report/ablation.rst",
            category="Chapter 4",
            subcategory="4.3 readings of Table 4.1",
            labels={"table": "ablation"},
        ),
        md=f"{CH4_READINGS_DIR}/ablation.md",
        needed=f"{CH4_READINGS_DIR}/bootstrap_needed.csv",
        png=report(
            f"{CH4_READINGS_DIR}/ablation.png",
            caption="../report/ablation_figure.rst",
            category="Chapter 4",
            subcategory="4.3 readings of Table 4.1",
            labels={"figure": "ablation"},
        ),
        pdf=f"{CH4_READINGS_DIR}/ablation.pdf",
    params:
        models=CH4_LWPR_MODELS,
        labels={m: CH4["lwpr"]["readings"][m]["label"] for m in CH4_LWPR_MODELS},
        settings=CH4_ABLATION_SETTINGS,
    log:
        f"{RESULTS}/logs/ch4/lwpr_readings/ablation_summary.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch4/lwpr_readings/ablation_summary.tsv"
    script:
        "../scripts/ch4_lwpr_ablation_summary.py"


if CH4_LWPR_MODELS:
    RUN_METRICS += CH4_ABLATION_RUNS
    CHAPTER_TARGETS[4] += CH4_ABLATION_RUNS + [
        f"{CH4_READINGS_DIR}/ablation.csv",
        f"{CH4_READINGS_DIR}/ablation.png",
    ]
