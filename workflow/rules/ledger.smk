# The claims ledger and the reader notebooks, common to all chapters.
# Needs from the Snakefile: RESULTS, PROFILE, RUN_METRICS, CHAPTER_TARGETS, CHAPTER_MODELS,
# PYTHON. Include it after every chapter rule file.

localrules: all, aggregate_metrics, claims


# chapter number -> executed notebook
NOTEBOOKS = {4: f"{RESULTS}/notebooks/ch4_task_combination.ipynb",
             5: f"{RESULTS}/notebooks/ch5_icub.ipynb",
             6: f"{RESULTS}/notebooks/ch6_dynamics.ipynb",
             7: f"{RESULTS}/notebooks/ch7_scaling.ipynb"}


rule aggregate_metrics:
    """Per-run metrics of all chapters -> mean, std, n per metric, and the long table."""
    input:
        runs=lambda wc: sorted(set(RUN_METRICS)),
    output:
        summary=f"{RESULTS}/metrics.json",
        runs=f"{RESULTS}/metrics_runs.csv",
    log:
        f"{RESULTS}/logs/aggregate_metrics.log",
    benchmark:
        f"{RESULTS}/benchmarks/aggregate_metrics.tsv"
    script:
        "../scripts/aggregate_metrics.py"


rule claims:
    """The claims ledger: each claim of claims.yaml, per model, against the per-run values."""
    input:
        runs=rules.aggregate_metrics.output.runs,
        summary=rules.aggregate_metrics.output.summary,
        claims="workflow/config/claims.yaml",
    output:
        csv=report(
            f"{RESULTS}/claims.csv",
            caption="../report/claims.rst",
            category="Claims ledger",
        ),
        md=f"{RESULTS}/claims.md",
    params:
        chapter_models=CHAPTER_MODELS,
    log:
        f"{RESULTS}/logs/claims.log",
    benchmark:
        f"{RESULTS}/benchmarks/claims.tsv"
    script:
        "../scripts/claims_ledger.py"


rule notebook_ch4:
    """Execute the chapter 4 reader notebook on this profile's results."""
    input:
        notebook="notebooks/ch4_task_combination.ipynb",
        chapter=lambda wc: CHAPTER_TARGETS[4],
        claims=rules.claims.output.csv,
    output:
        NOTEBOOKS[4],
    params:
        profile=PROFILE,
        results=RESULTS,
        python=PYTHON,
    log:
        f"{RESULTS}/logs/notebook_ch4.log",
    benchmark:
        f"{RESULTS}/benchmarks/notebook_ch4.tsv"
    shell:
        "{params.python:q} -m papermill {input.notebook:q} {output:q} -k python3"
        " -p PROFILE {params.profile:q} -p RESULTS {params.results:q} > {log:q} 2>&1"


rule notebook_ch5:
    """Execute the chapter 5 reader notebook on this profile's results."""
    input:
        notebook="notebooks/ch5_icub.ipynb",
        chapter=lambda wc: CHAPTER_TARGETS[5],
        claims=rules.claims.output.csv,
    output:
        NOTEBOOKS[5],
    params:
        profile=PROFILE,
        results=RESULTS,
        python=PYTHON,
    log:
        f"{RESULTS}/logs/notebook_ch5.log",
    benchmark:
        f"{RESULTS}/benchmarks/notebook_ch5.tsv"
    shell:
        "{params.python:q} -m papermill {input.notebook:q} {output:q} -k python3"
        " -p PROFILE {params.profile:q} -p RESULTS {params.results:q} > {log:q} 2>&1"


rule notebook_ch6:
    """Execute the chapter 6 reader notebook on this profile's results."""
    input:
        notebook="notebooks/ch6_dynamics.ipynb",
        chapter=lambda wc: CHAPTER_TARGETS[6],
        claims=rules.claims.output.csv,
    output:
        NOTEBOOKS[6],
    params:
        profile=PROFILE,
        results=RESULTS,
        python=PYTHON,
    log:
        f"{RESULTS}/logs/notebook_ch6.log",
    benchmark:
        f"{RESULTS}/benchmarks/notebook_ch6.tsv"
    shell:
        "{params.python:q} -m papermill {input.notebook:q} {output:q} -k python3"
        " -p PROFILE {params.profile:q} -p RESULTS {params.results:q} > {log:q} 2>&1"


rule notebook_ch7:
    """Execute the chapter 7 reader notebook on this profile's results."""
    input:
        notebook="notebooks/ch7_scaling.ipynb",
        chapter=lambda wc: CHAPTER_TARGETS[7],
        claims=rules.claims.output.csv,
    output:
        NOTEBOOKS[7],
    params:
        profile=PROFILE,
        results=RESULTS,
        python=PYTHON,
    log:
        f"{RESULTS}/logs/notebook_ch7.log",
    benchmark:
        f"{RESULTS}/benchmarks/notebook_ch7.tsv"
    shell:
        "{params.python:q} -m papermill {input.notebook:q} {output:q} -k python3"
        " -p PROFILE {params.profile:q} -p RESULTS {params.results:q} > {log:q} 2>&1"
