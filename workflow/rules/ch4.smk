# Chapter 4, §4.3: combining tasks on the 3-DOF planar arm (Fig 4.3-4.7).
# One job per (model, case, seed): results/<profile>/ch4/<model>/<case>/seed<seed>/.
# Needs from the Snakefile: config, RESULTS, MODELS, RUN_METRICS, CHAPTER_TARGETS.
# Learnt-model runs (lwpr, lwpr_raw: the readings of Table 4.1) start from bootstrapped models
# made in ch4_lwpr.smk; those of ssgpr (not in the thesis) from the models of ch4_ssgpr.smk,
# with the LWPR runs' bootstrap lengths, learning and feedback.

CH4 = config["ch4"]
# the LWPR models of the profile: one per reading of Table 4.1's normalisation
CH4_LWPR_MODELS = [m for m in CH4["models"] if m in CH4["lwpr"]["readings"]]
# the SSGPR models of the profile (ch4.ssgpr), and every model bootstrapped on random data
# before §4.3 and learning during control
CH4_SSGPR_MODELS = [m for m in CH4["models"] if m == "ssgpr"]
CH4_BOOTSTRAPPED = CH4_LWPR_MODELS + CH4_SSGPR_MODELS
# cases each model runs: XCSF only in the point-to-point task (§4.4, Fig 4.10), as the thesis
CH4_CASES = {"analytic": ("under", "full", "over"), "xcsf": ("under",),
             **{m: ("under", "full", "over") for m in CH4_BOOTSTRAPPED}}


def lwpr_params(model):
    """Table 4.1 as the reading ``model`` takes it (ch4.lwpr.readings)."""
    return {**CH4["lwpr"]["params"], **CH4["lwpr"]["readings"][model]["params"]}


def ch4_seeds(model):
    """Seeds of a model's runs: the analytic runs are deterministic, learnt ones are not."""
    if model == "analytic":
        return CH4["seeds"]
    return CH4["lwpr" if model in CH4_LWPR_MODELS else model]["seeds"]


def ch4_budget(case):
    """Random bootstrap samples of the learnt models used in a case (§4.3)."""
    return CH4["lwpr"]["bootstrap_under" if case == "under" else "bootstrap_combined"]


def _ch4_case_inputs(case):
    def inputs(wc):
        if wc.model not in CH4_BOOTSTRAPPED:
            return {}
        base = f"{MODELS}/ch4/{wc.model}/seed{wc.seed}"
        n = ch4_budget(case)
        ref_seed = CH4["seeds"][0]
        return {
            "ee_model": f"{base}/ee_n{n}.npz",
            "wrist_model": f"{base}/wrist_n{n}.npz",
            "reference": f"{RESULTS}/ch4/analytic/{case}/seed{ref_seed}/timeseries.parquet",
        }

    return inputs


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


def _ch4_outputs(case, figures=None):
    base = CH4_DIR.replace("{case}", case)
    out = {
        "metrics": f"{base}/metrics.json",
        "timeseries": f"{base}/timeseries.parquet",
    }
    if case == "under":
        out["reaches"] = f"{base}/reaches.csv"
    for stem, (figure, sub) in (figures or CH4_FIGURES[case]).items():
        out[stem] = report(
            f"{base}/{stem}.png",
            caption=f"../report/{stem}.rst",
            category="Chapter 4",
            subcategory=sub,
            labels={"figure": figure, "model": "{model}", "seed": "{seed}"},
        )
        out[f"{stem}_pdf"] = f"{base}/{stem}.pdf"
    return out


def _ch4_case_params(case):
    """The case's parameters; XCSF's point-to-point run overrides duration, windows and
    exploration (Fig 4.10)."""

    def params(wc):
        if wc.model == "xcsf":
            return {**CH4[case], **CH4["xcsf"]["under"]}
        if wc.model in CH4_BOOTSTRAPPED:
            return {**CH4[case], "feedback": CH4["lwpr"]["feedback"]}
        return CH4[case]

    return params


for _case, _models, _figures in (
    ("under", "|".join(["analytic", *CH4_BOOTSTRAPPED]), None),
    ("full", "|".join(["analytic", *CH4_BOOTSTRAPPED]), None),
    ("over", "|".join(["analytic", *CH4_BOOTSTRAPPED]), None),
    ("under", "xcsf", {"fig4_10": ("Fig 4.10", "4.4 XCSF")}),
):

    rule:
        name:
            f"ch4_{_case}" + ("_xcsf" if _models == "xcsf" else "")
        wildcard_constraints:
            model=_models,
        input:
            unpack(_ch4_case_inputs(_case)),
        output:
            **_ch4_outputs(_case, _figures),
        params:
            case_name=_case,
            case=_ch4_case_params(_case),
            robot=config["robot"],
            sim=config["sim"],
            control=config["control"],
            seed=lambda wc: int(wc.seed),
            learner=lambda wc: "lwpr" if wc.model in CH4_LWPR_MODELS else wc.model,
            learn=lambda wc: (
                CH4["lwpr"]["learn_during_control"] if wc.model in CH4_BOOTSTRAPPED else None
            ),
            xcsf=lambda wc: CH4["xcsf"]["params"] if wc.model == "xcsf" else None,
        log:
            f"{RESULTS}/logs/ch4/{{model}}/{_case}/seed{{seed}}.log",
        benchmark:
            f"{RESULTS}/benchmarks/ch4/{{model}}/{_case}/seed{{seed}}.tsv"
        script:
            "../scripts/ch4_case.py"


CH4_RUN_METRICS = [
    f"{RESULTS}/ch4/{model}/{case}/seed{seed}/metrics.json"
    for model in CH4["models"]
    for case in CH4_CASES[model]
    for seed in ch4_seeds(model)
]
RUN_METRICS += CH4_RUN_METRICS
CHAPTER_TARGETS[4] = CH4_RUN_METRICS + [
    f"{RESULTS}/ch4/{model}/{case}/seed{seed}/{stem}"
    for model in CH4["models"]
    for case in CH4_CASES[model]
    for stem in [
        "timeseries.parquet",
        *(["fig4_10.png"] if model == "xcsf" else [f"{f}.png" for f in CH4_FIGURES[case]]),
    ]
    for seed in ch4_seeds(model)
]


rule ch4:
    """Every chapter 4 output of this profile."""
    input:
        lambda wc: CHAPTER_TARGETS[4],
