# Chapter 4, §4.3: combining tasks on the 3-DOF planar arm (Fig 4.3-4.7).
# One job per (model, case, seed): results/<profile>/ch4/<model>/<case>/seed<seed>/.
# Needs from the Snakefile: config, RESULTS, RUN_METRICS, CHAPTER_TARGETS.

CH4 = config["ch4"]
CH4_DIR = f"{RESULTS}/ch4/{{model}}/{{case}}/seed{{seed}}"
CH4_FIGURES = {
    "under": {"fig4_3": ("Fig 4.3", "4.3.1 Under-constrained")},
    "full": {
        "fig4_4": ("Fig 4.4", "4.3.2 Fully constrained"),
        "fig4_5": ("Fig 4.5", "4.3.2 Fully constrained"),
    },
    "over": {
        "fig4_6": ("Fig 4.6", "4.3.3 Over-constrained"),
        "fig4_7": ("Fig 4.7", "4.3.3 Over-constrained"),
    },
}


wildcard_constraints:
    model="|".join(CH4["models"]),
    seed=r"\d+",


def _ch4_outputs(case):
    base = CH4_DIR.replace("{case}", case)
    out = {
        "metrics": f"{base}/metrics.json",
        "timeseries": f"{base}/timeseries.parquet",
    }
    if case == "under":
        out["reaches"] = f"{base}/reaches.csv"
    for stem, (figure, sub) in CH4_FIGURES[case].items():
        out[stem] = report(
            f"{base}/{stem}.png",
            caption=f"../report/{stem}.rst",
            category="Chapter 4",
            subcategory=sub,
            labels={"figure": figure, "model": "{model}", "seed": "{seed}"},
        )
        out[f"{stem}_pdf"] = f"{base}/{stem}.pdf"
    return out


for _case in ("under", "full", "over"):

    rule:
        name:
            f"ch4_{_case}"
        output:
            **_ch4_outputs(_case),
        params:
            case_name=_case,
            case=CH4[_case],
            robot=config["robot"],
            sim=config["sim"],
            control=config["control"],
            seed=lambda wc: int(wc.seed),
        log:
            f"{RESULTS}/logs/ch4/{{model}}/{_case}/seed{{seed}}.log",
        benchmark:
            f"{RESULTS}/benchmarks/ch4/{{model}}/{_case}/seed{{seed}}.tsv"
        script:
            "../scripts/ch4_case.py"


CH4_RUN_METRICS = expand(
    f"{RESULTS}/ch4/{{model}}/{{case}}/seed{{seed}}/metrics.json",
    model=CH4["models"],
    case=["under", "full", "over"],
    seed=CH4["seeds"],
)
RUN_METRICS += CH4_RUN_METRICS
CHAPTER_TARGETS[4] = CH4_RUN_METRICS + [
    f"{RESULTS}/ch4/{model}/{case}/seed{seed}/{stem}.png"
    for model in CH4["models"]
    for case, figs in CH4_FIGURES.items()
    for stem in figs
    for seed in CH4["seeds"]
]


rule ch4:
    """Every chapter 4 output of this profile."""
    input:
        CHAPTER_TARGETS[4],
