# Chapter 5, §5.2: the LWPR forward-kinematics models of iCub's fingertip and elbow: the
# init_D sweep with update_D off, one job per seed (results/<profile>/ch5/init/seed<k>/), and
# the bootstrap of each point's model, one job per seed, point and variant of the parameters
# (its curve there, the model in models/<profile>/ch5/<variant>/); the summary figure over
# the seeds.
# Needs from the Snakefile: config, RESULTS, MODELS, RUN_METRICS, CHAPTER_TARGETS.

CH5 = config["ch5"]
CH5_INIT = CH5["init"]
CH5_INIT_DIR = f"{RESULTS}/ch5/init"
CH5_INIT_SEEDS = CH5_INIT["seeds"] if "lwpr" in CH5["models"] else []
CH5_POINTS = ["fingertip", "elbow"]
CH5_VARIANTS = list(CH5_INIT["variants"])


wildcard_constraints:
    point="fingertip|elbow",


rule ch5_init_sweep:
    """§5.2, one seed: accuracy and receptive fields of bootstraps with update_D off for each
    init_D and reading of the input unit."""
    output:
        sweep=f"{CH5_INIT_DIR}/seed{{seed}}/sweep.csv",
        metrics=f"{CH5_INIT_DIR}/seed{{seed}}/metrics_sweep.json",
    params:
        arm=CH5["arm"],
        lwpr=CH5["lwpr"]["params"],
        init=CH5_INIT,
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch5/init_sweep_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch5/init_sweep_seed{{seed}}.tsv"
    script:
        "../scripts/ch5_init_sweep.py"


rule ch5_init_model:
    """§5.2, one seed, point and variant: the bootstrap of its LWPR model (5·10⁴ samples for
    the fingertip, 3·10⁴ for the elbow in the thesis), accuracy and receptive fields against
    samples."""
    output:
        curve=f"{CH5_INIT_DIR}/seed{{seed}}/curve_{{variant}}_{{point}}.csv",
        metrics=f"{CH5_INIT_DIR}/seed{{seed}}/metrics_{{variant}}_{{point}}.json",
        model=f"{MODELS}/ch5/{{variant}}/{{point}}_seed{{seed}}.npz",
    wildcard_constraints:
        variant="lwpr(_[A-Za-z0-9_]+)?",
    params:
        arm=CH5["arm"],
        lwpr=lambda wc: {**CH5["lwpr"]["params"], **CH5_INIT["variants"][wc.variant]},
        init=CH5_INIT,
        variant=lambda wc: wc.variant,
        point=lambda wc: wc.point,
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch5/init_{{variant}}_{{point}}_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch5/init_{{variant}}_{{point}}_seed{{seed}}.tsv"
    script:
        "../scripts/ch5_init_model.py"


rule ch5_init_summary:
    """§5.2 over the seeds: the init_D sweep and the bootstraps (median, min-max band)."""
    input:
        sweeps=[f"{CH5_INIT_DIR}/seed{s}/sweep.csv" for s in CH5_INIT_SEEDS],
        curves=[f"{CH5_INIT_DIR}/seed{s}/curve_{v}_{p}.csv" for s in CH5_INIT_SEEDS
                for v in CH5_VARIANTS for p in CH5_POINTS],
    output:
        sweep=f"{CH5_INIT_DIR}/sweep_summary.csv",
        bootstrap=f"{CH5_INIT_DIR}/bootstrap_summary.csv",
        png=report(
            f"{CH5_INIT_DIR}/fig5_init.png",
            caption="../report/fig5_init.rst",
            category="Chapter 5",
            subcategory="5.2 Initialising the LWPR models",
            labels={"figure": "§5.2", "model": "lwpr"},
        ),
        pdf=f"{CH5_INIT_DIR}/fig5_init.pdf",
    params:
        thesis_init_D=CH5["lwpr"]["params"]["init_D"],
    log:
        f"{RESULTS}/logs/ch5/init_summary.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch5/init_summary.tsv"
    script:
        "../scripts/ch5_init_summary.py"


CH5_RUN_METRICS = [f"{CH5_INIT_DIR}/seed{s}/metrics_sweep.json" for s in CH5_INIT_SEEDS]
CH5_RUN_METRICS += [f"{CH5_INIT_DIR}/seed{s}/metrics_{v}_{p}.json" for s in CH5_INIT_SEEDS
                    for v in CH5_VARIANTS for p in CH5_POINTS]
RUN_METRICS += CH5_RUN_METRICS
# the ledger's chapter 5 models: ch5.models plus the bootstrap variants these rules run
CHAPTER_MODELS[5] = [*CHAPTER_MODELS.get(5, []),
                     *(v for v in CH5_VARIANTS if CH5_INIT_SEEDS and v not in CH5["models"])]
CHAPTER_TARGETS[5] = CH5_RUN_METRICS + (
    [f"{CH5_INIT_DIR}/sweep_summary.csv", f"{CH5_INIT_DIR}/fig5_init.png"]
    if CH5_INIT_SEEDS else [])


rule ch5:
    """Every chapter 5 output of this profile."""
    input:
        lambda wc: CHAPTER_TARGETS[5],
