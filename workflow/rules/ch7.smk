# Beyond the thesis (issue 28, §7.2.2): iCub's upper body of 4-20 joints, where each learner
# and exploration stops as the robot grows. One job per (body, learner, exploration, seed);
# `snakemake ch7` runs the stage (not yet part of the default target, nor of the ledger).
# Needs from the Snakefile: config, RESULTS.

from redlearn.experiments.ch7.scaling_settings import run_settings

CH7 = config["ch7"]
CH7_RUNS = [
    f"{RESULTS}/ch7/runs/dof{dof}_{r['learner']}_{r['exploration']}_seed{seed}.csv"
    for dof in CH7["dofs"] for r in CH7["runs"] for seed in CH7["seeds"]
]


rule ch7_scaling_run:
    """One run: the body's hand models learnt by one learner from one exploration, tested
    (reach and Jacobian error, learning off) at each budget of ch7.budgets."""
    output:
        f"{RESULTS}/ch7/runs/dof{{dof}}_{{learner}}_{{exploration}}_seed{{seed}}.csv",
    wildcard_constraints:
        dof=r"\d+",
        learner="lwpr|lwpr_composed|xcsf",
        exploration="random|babbling|progress",
        seed=r"\d+",
    params:
        # only what a run reads (a change elsewhere in ch7, e.g. the criterion, reruns nothing)
        run=lambda wc: run_settings(CH7, wc.learner),
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch7/dof{{dof}}_{{learner}}_{{exploration}}_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch7/dof{{dof}}_{{learner}}_{{exploration}}_seed{{seed}}.tsv"
    script:
        "../scripts/ch7_scaling_run.py"


rule ch7_scaling_summary:
    """scaling.csv (every run's rows), the samples and learning time to ch7.criterion per run,
    and scaling.png: them against the number of joints, per learner and exploration."""
    input:
        CH7_RUNS,
    output:
        csv=f"{RESULTS}/ch7/scaling.csv",
        criterion=f"{RESULTS}/ch7/scaling_criterion.csv",
        png=f"{RESULTS}/ch7/scaling.png",
        pdf=f"{RESULTS}/ch7/scaling.pdf",
    params:
        criterion=CH7["criterion"],
    log:
        f"{RESULTS}/logs/ch7/scaling_summary.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch7/scaling_summary.tsv"
    script:
        "../scripts/ch7_scaling_summary.py"


rule ch7:
    """The chapter 7 stage."""
    input:
        rules.ch7_scaling_summary.output,
