# Chapter 4, §4.2 with LWPR: bootstrapped models for §4.3, the Fig 4.2 bootstrap curves over
# trials (one job per trial) and the parameter tuning of §4.2.1 (Table 4.1), each for every
# reading of Table 4.1's normalisation (ch4.lwpr.readings: model lwpr as printed, lwpr_raw
# with init_D on raw radians); then Fig 4.2 with the readings side by side.
# Needs from the Snakefile: config, RESULTS, MODELS, RUN_METRICS, CHAPTER_TARGETS; from
# ch4.smk: CH4, CH4_LWPR_MODELS, lwpr_params.

CH4_TUNING = CH4["tuning"]
CH4_LWPR_ONLY = "|".join(CH4_LWPR_MODELS) or "lwpr"
CH4_READINGS_DIR = f"{RESULTS}/ch4/lwpr_readings"


def tuning_values(model, stage):
    """The candidate values of ``stage`` for a reading: its own grid, or ch4.tuning.values."""
    own = CH4["lwpr"]["readings"][model].get("tuning_values", {})
    return own.get(stage, CH4_TUNING["values"][stage])


def lwpr_budgets():
    """Every bootstrap length a model is used at: §4.3.1, §4.3.2-4.3.3 and the ablation."""
    return sorted({CH4["lwpr"]["bootstrap_under"], CH4["lwpr"]["bootstrap_combined"],
                   *CH4["ablation"]["bootstraps"]})


CH4_DATA_DIR = f"{DATA}/ch4"


def ch4_model_seeds():
    """Seeds whose bootstrapped models some stage uses (§4.3, the ablation, chapter 6)."""
    return set(CH4["lwpr"]["seeds"]) | set(CH4["ablation"]["seeds"])


def ch4_random_sizes(seed):
    """(training, test) samples the stages reading seed k's random data need of it: the Fig 4.2
    trial k, the §4.2.1 tuning, the LWPR and SSGPR models of seed k; the file holds the
    largest."""
    seed = int(seed)
    n_train, n_test = 0, 0
    if any(seed in lwpr_trials(m) for m in CH4_LWPR_MODELS):
        n_train = max(n_train, max(CH4["bootstrap"]["checkpoints"]))
        n_test = max(n_test, CH4["bootstrap"]["n_test"])
    if seed in CH4_TUNING["seeds"]:
        n_train = max(n_train, CH4_TUNING["n_samples"])
        n_test = max(n_test, CH4_TUNING["n_test"])
    if seed in ch4_model_seeds():
        n_train = max(n_train, max(lwpr_budgets()))
    if CH4_SSGPR_MODELS and seed in CH4["ssgpr"]["seeds"]:  # the SSGPR models (ch4_ssgpr.smk)
        n_train = max(n_train, ch4_budget("under"), ch4_budget("full"))
    return n_train, n_test


def ch4_random_data(seed):
    return f"{CH4_DATA_DIR}/random/seed{seed}.npz"


rule ch4_random_data:
    """Seed k's random bootstrap (q ~ U[0, 2π]³, positions of the end effector and the wrist)
    and its held-out test set (positions and Jacobians), as long as its longest reader needs."""
    output:
        ch4_random_data("{seed}"),
    params:
        robot=config["robot"],
        seed=lambda wc: int(wc.seed),
        sizes=lambda wc: ch4_random_sizes(wc.seed),
    log:
        f"{RESULTS}/logs/ch4/data/random_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch4/data/random_seed{{seed}}.tsv"
    script:
        "../scripts/ch4_random_data.py"


rule ch4_lwpr_model:
    """The LWPR forward-kinematics models of one point after each bootstrap length, all from
    one random stream (the model after n samples does not depend on the longer lengths)."""
    input:
        data=lambda wc: ch4_random_data(wc.seed),
    output:
        [f"{MODELS}/ch4/{{model}}/seed{{seed}}/{{frame}}_n{n}.npz" for n in lwpr_budgets()],
    wildcard_constraints:
        model=CH4_LWPR_ONLY,
        frame="ee|wrist",
    params:
        lwpr=lambda wc: lwpr_params(wc.model),
        robot=config["robot"],
        budgets=lwpr_budgets(),
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch4/{{model}}/model_seed{{seed}}_{{frame}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch4/{{model}}/model_seed{{seed}}_{{frame}}.tsv"
    script:
        "../scripts/ch4_lwpr_model.py"


rule ch4_lwpr_bootstrap_trial:
    """Fig 4.2, one trial: velocity NMSE and receptive fields along the random bootstrap."""
    input:
        data=lambda wc: ch4_random_data(wc.seed),
    output:
        curve=f"{RESULTS}/ch4/{{model}}/bootstrap/trial{{seed}}/curve.csv",
        metrics=f"{RESULTS}/ch4/{{model}}/bootstrap/trial{{seed}}/metrics.json",
    wildcard_constraints:
        model=CH4_LWPR_ONLY,
    params:
        lwpr=lambda wc: lwpr_params(wc.model),
        robot=config["robot"],
        bootstrap=CH4["bootstrap"],
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch4/{{model}}/bootstrap_trial{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch4/{{model}}/bootstrap_trial{{seed}}.tsv"
    script:
        "../scripts/ch4_lwpr_bootstrap_trial.py"


def lwpr_trials(model):
    """Fig 4.2 trials of a reading: its own count, or ch4.bootstrap.trials."""
    reading = CH4["lwpr"]["readings"][model]
    return list(range(reading.get("trials", CH4["bootstrap"]["trials"])))


rule ch4_lwpr_bootstrap_summary:
    """Fig 4.2 over all trials, one reading."""
    input:
        lambda wc: [f"{RESULTS}/ch4/{wc.model}/bootstrap/trial{s}/curve.csv"
                    for s in lwpr_trials(wc.model)],
    output:
        summary=f"{RESULTS}/ch4/{{model}}/bootstrap/summary.csv",
        png=report(
            f"{RESULTS}/ch4/{{model}}/bootstrap/fig4_2.png",
            caption="../report/fig4_2.rst",
            category="Chapter 4",
            subcategory="4.2 LWPR bootstrap",
            labels={"figure": "Fig 4.2", "model": "{model}"},
        ),
        pdf=f"{RESULTS}/ch4/{{model}}/bootstrap/fig4_2.pdf",
    wildcard_constraints:
        model=CH4_LWPR_ONLY,
    params:
        label=lambda wc: CH4["lwpr"]["readings"][wc.model]["label"],
    log:
        f"{RESULTS}/logs/ch4/{{model}}/bootstrap_summary.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch4/{{model}}/bootstrap_summary.tsv"
    script:
        "../scripts/ch4_lwpr_bootstrap_summary.py"


rule ch4_lwpr_readings_figure:
    """Fig 4.2 with every reading of Table 4.1's normalisation, and the thesis's 2000-8000
    receptive-field band."""
    input:
        expand(f"{RESULTS}/ch4/{{model}}/bootstrap/summary.csv", model=CH4_LWPR_MODELS),
    output:
        png=report(
            f"{CH4_READINGS_DIR}/fig4_2_readings.png",
            caption="../report/fig4_2_readings.rst",
            category="Chapter 4",
            subcategory="4.2 LWPR bootstrap",
            labels={"figure": "Fig 4.2, both readings"},
        ),
        pdf=f"{CH4_READINGS_DIR}/fig4_2_readings.pdf",
    params:
        models=CH4_LWPR_MODELS,
        labels={m: CH4["lwpr"]["readings"][m]["label"] for m in CH4_LWPR_MODELS},
    log:
        f"{RESULTS}/logs/ch4/lwpr_readings/fig4_2_readings.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch4/lwpr_readings/fig4_2_readings.tsv"
    script:
        "../scripts/ch4_lwpr_readings_figure.py"


def _tuning_previous(wc):
    order = CH4_TUNING["order"]
    k = order.index(wc.stage)
    return [] if k == 0 else [f"{RESULTS}/ch4/{wc.model}/tuning/{order[k - 1]}.json"]


rule ch4_lwpr_tuning_stage:
    """§4.2.1: sweep one LWPR parameter from the values selected by the previous stages."""
    input:
        previous=_tuning_previous,
        data=[ch4_random_data(s) for s in CH4_TUNING["seeds"]],
    output:
        scores=f"{RESULTS}/ch4/{{model}}/tuning/{{stage}}.csv",
        selected=f"{RESULTS}/ch4/{{model}}/tuning/{{stage}}.json",
    wildcard_constraints:
        model=CH4_LWPR_ONLY,
        stage="|".join(CH4_TUNING["order"]),
    params:
        start=lambda wc: lwpr_params(wc.model),
        robot=config["robot"],
        values=lambda wc: tuning_values(wc.model, wc.stage),
        n_samples=CH4_TUNING["n_samples"],
        n_test=CH4_TUNING["n_test"],
        seeds=CH4_TUNING["seeds"],
    log:
        f"{RESULTS}/logs/ch4/{{model}}/tuning_{{stage}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch4/{{model}}/tuning_{{stage}}.tsv"
    script:
        "../scripts/ch4_lwpr_tuning_stage.py"


rule ch4_lwpr_tuning_table:
    """Table 4.1: the swept choice next to the thesis's values, and both scored."""
    input:
        data=[ch4_random_data(s) for s in CH4_TUNING["seeds"]],
        selected=f"{RESULTS}/ch4/{{model}}/tuning/{CH4_TUNING['order'][-1]}.json",
        stages=expand(
            f"{RESULTS}/ch4/{{{{model}}}}/tuning/{{stage}}.csv", stage=CH4_TUNING["order"]
        ),
    output:
        csv=report(
            f"{RESULTS}/ch4/{{model}}/tuning/table4_1.csv",
            caption="../report/table4_1.rst",
            category="Chapter 4",
            subcategory="4.2 LWPR bootstrap",
            labels={"table": "Table 4.1", "model": "{model}"},
        ),
        md=f"{RESULTS}/ch4/{{model}}/tuning/table4_1.md",
        metrics=f"{RESULTS}/ch4/{{model}}/tuning/metrics.json",
    wildcard_constraints:
        model=CH4_LWPR_ONLY,
    params:
        thesis=lambda wc: lwpr_params(wc.model),
        robot=config["robot"],
        order=CH4_TUNING["order"],
        values=lambda wc: {s: tuning_values(wc.model, s) for s in CH4_TUNING["order"]},
        n_samples=CH4_TUNING["n_samples"],
        n_test=CH4_TUNING["n_test"],
        seeds=CH4_TUNING["seeds"],
    log:
        f"{RESULTS}/logs/ch4/{{model}}/tuning_table.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch4/{{model}}/tuning_table.tsv"
    script:
        "../scripts/ch4_lwpr_tuning_table.py"


for _model in CH4_LWPR_MODELS:
    _lwpr_runs = [f"{RESULTS}/ch4/{_model}/bootstrap/trial{s}/metrics.json"
                  for s in lwpr_trials(_model)]
    _lwpr_runs.append(f"{RESULTS}/ch4/{_model}/tuning/metrics.json")
    RUN_METRICS += _lwpr_runs
    CHAPTER_TARGETS[4] += _lwpr_runs + [
        f"{RESULTS}/ch4/{_model}/bootstrap/fig4_2.png",
        f"{RESULTS}/ch4/{_model}/bootstrap/summary.csv",
        f"{RESULTS}/ch4/{_model}/tuning/table4_1.csv",
    ]
if CH4_LWPR_MODELS:
    CHAPTER_TARGETS[4].append(f"{CH4_READINGS_DIR}/fig4_2_readings.png")
