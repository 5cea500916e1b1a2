# Chapter 5, §5.4 and §7.2.3 (Fig 7.1), issue 29: iCub's eye cameras watch the fingertip on the
# robot backend. The estimate's error against depth and pixel noise (one job); per body and
# seed, the babbling the cameras see (data/<profile>/ch5/vision/<body>/seed<k>.npz) and the
# models learnt from it (results/<profile>/ch5/vision/learn/<body>/seed<k>/); per experiment,
# body, <sensing>-<model> and seed, the numpad or the circle closed on vision or on the encoders
# (results/<profile>/ch5/vision/<exp>/<body>/<config>/seed<k>/); per seed, vision against the
# encoders; the figures over them.
# Needs from ch5.smk: CH5, CH5_INIT, CH5_INIT_SEEDS, MODELS, DATA, RESULTS, RUN_METRICS,
# CHAPTER_TARGETS.

CH5_VISION = CH5["vision"]
CH5_VISION_DIR = f"{RESULTS}/ch5/vision"
CH5_VISION_SEEDS = CH5_VISION["seeds"] if CH5_INIT_SEEDS else []
CH5_VISION_BODIES = list(CH5_VISION["run_bodies"])
CH5_VISION_EXPS = list(CH5_VISION["loop"]["experiments"])
CH5_VISION_CONFIGS = list(CH5_VISION["loop"]["configs"])
CH5_VISION_RUNS = [(e, b, c, s) for s in CH5_VISION_SEEDS for b in CH5_VISION_BODIES
                   for e in CH5_VISION_EXPS for c in CH5_VISION_CONFIGS]
CH5_VISION_LEARNERS = list(CH5_VISION["learn"]["learners"])
# the vision runs compared with their encoders' baseline, per seed: one metrics file each
from redlearn.experiments.ch5.vision_runs import compared_runs

CH5_VISION_COMPARED = compared_runs([(e, b, c) for e in CH5_VISION_EXPS for b in CH5_VISION_BODIES
                                     for c in CH5_VISION_CONFIGS])


wildcard_constraints:
    body="[a-z][a-z0-9_]*",
    vconfig="(encoders|vision)-(analytic|lwpr|lwpr_vision)",


rule ch5_vision_accuracy:
    """§7.2.3: the triangulated estimate's error against depth and pixel noise (markers in
    front of the eyes, rendered and found; the noise drawn on the detections)."""
    output:
        csv=f"{CH5_VISION_DIR}/accuracy.csv",
    params:
        vision=CH5_VISION,
        seed=0,
    log:
        f"{RESULTS}/logs/ch5/vision_accuracy.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch5/vision_accuracy.tsv"
    script:
        "../scripts/ch5_vision_accuracy.py"


rule ch5_vision_data:
    """One body and seed: the robot babbling around the board posture, watched by the eyes; at
    each frame the encoders and the triangulated markers, with the truth beside."""
    output:
        f"{DATA}/ch5/vision/{{body}}/seed{{seed}}.npz",
    params:
        arm=CH5["arm"],
        robot=CH5["backends"]["robot"],
        dt=CH5["dt"],
        vision=CH5_VISION,
        body=lambda wc: wc.body,
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch5/vision_data_{{body}}_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch5/vision_data_{{body}}_seed{{seed}}.tsv"
    script:
        "../scripts/ch5_vision_data.py"


rule ch5_vision_learn:
    """One body and seed: LWPR (from scratch, and the seed's §5.2 model refined) and XCSF
    learnt from the filtered vision estimates, the raw ones and the encoders; accuracy
    against the body's truth after each pass."""
    input:
        data=f"{DATA}/ch5/vision/{{body}}/seed{{seed}}.npz",
        ch5_model=f"{MODELS}/ch5/lwpr/fingertip_seed{{seed}}.npz",
    output:
        curve=f"{CH5_VISION_DIR}/learn/{{body}}/seed{{seed}}/curve.csv",
        metrics=[f"{CH5_VISION_DIR}/learn/{{body}}/seed{{seed}}/metrics_{m}.json"
                 for m in CH5_VISION_LEARNERS],
        model=f"{MODELS}/ch5/vision/{{body}}/lwpr_vision_fingertip_seed{{seed}}.npz",
    params:
        arm=CH5["arm"],
        dt=CH5["dt"],
        vision=CH5_VISION,
        lwpr=CH5["lwpr"]["params"],
        xcsf=CH5["xcsf"]["params"],
        reading=CH5_INIT["reading"],
        body=lambda wc: wc.body,
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch5/vision_learn_{{body}}_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch5/vision_learn_{{body}}_seed{{seed}}.tsv"
    script:
        "../scripts/ch5_vision_learn.py"


def ch5_vision_model(wc):
    """The fingertip model of a run: none (analytic), the seed's §5.2 model, or it refined on
    the body's vision stream."""
    model = wc.vconfig.split("-", 1)[1]
    if model == "analytic":
        return {}
    if model == "lwpr":
        return {"model": f"{MODELS}/ch5/lwpr/fingertip_seed{wc.seed}.npz"}
    return {"model": f"{MODELS}/ch5/vision/{wc.body}/lwpr_vision_fingertip_seed{wc.seed}.npz"}


rule ch5_vision_run:
    """One experiment, body, <sensing>-<model> and seed: the numpad or the circle on the robot
    backend, the task error from the cameras' filtered estimate or from the analytic model at
    the encoders, learning on."""
    input:
        unpack(ch5_vision_model),
    output:
        ts=f"{CH5_VISION_DIR}/{{exp}}/{{body}}/{{vconfig}}/seed{{seed}}/timeseries.parquet",
        events=f"{CH5_VISION_DIR}/{{exp}}/{{body}}/{{vconfig}}/seed{{seed}}/events.json",
        frame=f"{CH5_VISION_DIR}/{{exp}}/{{body}}/{{vconfig}}/seed{{seed}}/frame.npz",
        metrics=f"{CH5_VISION_DIR}/{{exp}}/{{body}}/{{vconfig}}/seed{{seed}}/metrics.json",
    wildcard_constraints:
        exp="numpad|circle",
    params:
        arm=CH5["arm"],
        robot=CH5["backends"]["robot"],
        dt=CH5["dt"],
        vision=CH5_VISION,
        exp=lambda wc: wc.exp,
        exp_params=lambda wc: CH5[wc.exp],
        board=CH5["board"],
        reading=CH5_INIT["reading"],
        body=lambda wc: wc.body,
        config=lambda wc: wc.vconfig,
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch5/vision_{{exp}}_{{body}}_{{vconfig}}_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch5/vision_{{exp}}_{{body}}_{{vconfig}}_seed{{seed}}.tsv"
    script:
        "../scripts/ch5_vision_run.py"


rule ch5_vision_compare:
    """One seed: each run closed on vision against the same model on the encoders (same
    experiment and body)."""
    input:
        runs=lambda wc: [f"{CH5_VISION_DIR}/{e}/{b}/{c}/seed{wc.seed}/metrics.json"
                         for e, b, c, s in CH5_VISION_RUNS if s == int(wc.seed)],
    output:
        metrics=[f"{CH5_VISION_DIR}/compare/seed{{seed}}/metrics_{c}@{b}.json"
                 for c, b in CH5_VISION_COMPARED],
    params:
        runs=lambda wc: [(e, b, c) for e, b, c, s in CH5_VISION_RUNS if s == int(wc.seed)],
        compared=[f"{c}@{b}" for c, b in CH5_VISION_COMPARED],
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch5/vision_compare_seed{{seed}}.log",
    script:
        "../scripts/ch5_vision_compare.py"


rule ch5_vision_figures:
    """The camera frames with the detections and the reprojected estimate (one per
    experiment), the estimate's error against depth, the learning curves, and the circle
    closed on vision beside chapter 5's robot circle."""
    input:
        accuracy=rules.ch5_vision_accuracy.output.csv,
        curves=[f"{CH5_VISION_DIR}/learn/{b}/seed{s}/curve.csv" for s in CH5_VISION_SEEDS
                for b in CH5_VISION_BODIES],
        ts=[f"{CH5_VISION_DIR}/{e}/{b}/{c}/seed{s}/timeseries.parquet"
            for e, b, c, s in CH5_VISION_RUNS],
        frames=[f"{CH5_VISION_DIR}/{e}/{b}/{c}/seed{s}/frame.npz"
                for e, b, c, s in CH5_VISION_RUNS],
        ch5_circle=[f"{RESULTS}/ch5/circle/robot/lwpr/seed{s}/timeseries.parquet"
                    for s in CH5_VISION_SEEDS if ("robot", "lwpr", s) in CH5_BOARD_RUNS["circle"]],
    output:
        frames=report(
            f"{CH5_VISION_DIR}/vision_frames.png",
            caption="../report/ch5_vision_frames.rst",
            category="Chapter 5",
            subcategory="Vision (§5.4, §7.2.3)",
            labels={"figure": "camera frames"},
        ),
        depth=report(
            f"{CH5_VISION_DIR}/vision_depth.png",
            caption="../report/ch5_vision_depth.rst",
            category="Chapter 5",
            subcategory="Vision (§5.4, §7.2.3)",
            labels={"figure": "estimate error against depth"},
        ),
        learning=report(
            f"{CH5_VISION_DIR}/vision_learning.png",
            caption="../report/ch5_vision_learning.rst",
            category="Chapter 5",
            subcategory="Vision (§5.4, §7.2.3)",
            labels={"figure": "learning from vision"},
        ),
        circle=report(
            f"{CH5_VISION_DIR}/vision_circle.png",
            caption="../report/ch5_vision_circle.rst",
            category="Chapter 5",
            subcategory="Vision (§5.4, §7.2.3)",
            labels={"figure": "the circle closed on vision"},
        ),
    params:
        runs=CH5_VISION_RUNS,
        curves=[(b, s) for s in CH5_VISION_SEEDS for b in CH5_VISION_BODIES],
        ch5_seeds=[s for s in CH5_VISION_SEEDS if ("robot", "lwpr", s) in CH5_BOARD_RUNS["circle"]],
        circle=CH5["circle"],
        board=CH5["board"],
    log:
        f"{RESULTS}/logs/ch5/vision_figures.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch5/vision_figures.tsv"
    script:
        "../scripts/ch5_vision_figures.py"


CH5_VISION_METRICS = [f"{CH5_VISION_DIR}/learn/{b}/seed{s}/metrics_{m}.json"
                      for s in CH5_VISION_SEEDS for b in CH5_VISION_BODIES
                      for m in CH5_VISION_LEARNERS]
CH5_VISION_METRICS += [f"{CH5_VISION_DIR}/{e}/{b}/{c}/seed{s}/metrics.json"
                       for e, b, c, s in CH5_VISION_RUNS]
CH5_VISION_METRICS += [f"{CH5_VISION_DIR}/compare/seed{s}/metrics_{c}@{b}.json"
                       for s in CH5_VISION_SEEDS for c, b in CH5_VISION_COMPARED]
RUN_METRICS += CH5_VISION_METRICS
# the ledger's models of the stage: <config>@<body> and <learner>@<body>
CHAPTER_MODELS[5] = list(dict.fromkeys([
    *CHAPTER_MODELS[5],
    *(f"{c}@{b}" for b in CH5_VISION_BODIES for c in CH5_VISION_CONFIGS if CH5_VISION_SEEDS),
    *(f"{m}@{b}" for b in CH5_VISION_BODIES for m in CH5_VISION["learn"]["learners"]
      if CH5_VISION_SEEDS)]))
CHAPTER_TARGETS[5] = CHAPTER_TARGETS[5] + CH5_VISION_METRICS + (
    list(rules.ch5_vision_figures.output) if CH5_VISION_SEEDS else [])


rule ch5_vision:
    """Every output of the vision stage of this profile."""
    input:
        CH5_VISION_METRICS + (list(rules.ch5_vision_figures.output) if CH5_VISION_SEEDS else []),
