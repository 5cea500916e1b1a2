# Chapter 4 with SSGPR (not in the thesis): the forward-kinematics models of the §4.3 runs of
# model ssgpr (ch4.ssgpr), bootstrapped as the LWPR readings' are, on seed k's random data
# and at ch4.lwpr's bootstrap lengths; the case jobs themselves are ch4.smk's.
# Needs from the Snakefile: config, RESULTS, MODELS; from ch4.smk: CH4, ch4_budget; from
# ch4_lwpr.smk: ch4_random_data.


def ssgpr_budgets():
    """The bootstrap lengths of the SSGPR models: §4.3.1's and §4.3.2-4.3.3's."""
    return sorted({ch4_budget("under"), ch4_budget("full")})


rule ch4_ssgpr_model:
    """The SSGPR forward-kinematics models of one point after each bootstrap length, all from
    one random stream (the model after n samples does not depend on the longer lengths)."""
    input:
        data=lambda wc: ch4_random_data(wc.seed),
    output:
        [f"{MODELS}/ch4/ssgpr/seed{{seed}}/{{frame}}_n{n}.npz" for n in ssgpr_budgets()],
    wildcard_constraints:
        frame="ee|wrist",
    params:
        ssgpr=CH4["ssgpr"]["params"],
        robot=config["robot"],
        budgets=ssgpr_budgets(),
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch4/ssgpr/model_seed{{seed}}_{{frame}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch4/ssgpr/model_seed{{seed}}_{{frame}}.tsv"
    script:
        "../scripts/ch4_ssgpr_model.py"
