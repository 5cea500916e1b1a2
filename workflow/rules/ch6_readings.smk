# Chapter 6's readings of the thesis's setup and the learners beside LWPR (issue 26): each
# reading of ch6.readings listed in ch6.models (redlearn.experiments.ch6.readings) goes through
# the stages it changes, one job per reading and seed:
#   Fig 6.1      results/<profile>/ch6/<reading>/id_bootstrap/trial<k>/  (another learner or its
#                parameters), and one figure beside LWPR: ch6/readings/fig6_1_learners.png
#   Fig 6.2-6.4  ch6/tasks/<reading>/seed<k>/ (every reading), the learnt-kinematics condition
#                for a learner other than LWPR (<reading>_kin_<ch4 reading>)
#   Fig 6.5-6.6  ch6/<reading>/online/seed<k>/, ch6/<reading>/p2p/seed<k>/ (another learner)
#   Fig 6.7-6.8  ch6/perturbation/<reading>/seed<k>/ (anything but the refinement changed)
#   §6.3         ch6/joint/<reading>/seed<k>/ (another learner)
# then the stability margin of every run (ch6/stability/) and the table of the readings
# (ch6/readings.csv, .md). Needs ch6.smk's names (include it after).

from redlearn.experiments.ch6.readings import merge_params, readings_of

CH6_READINGS = {name: r for name, r in readings_of(CH6.get("readings")).items()
                if name in CH6["models"]}
CH6_STAB_EVERY = CH6["stability_every"]
CH6_READ_ONLY = "|".join(CH6_READINGS) or "^$"  # wildcard constraint: a reading's name


def ch6_readings_in(stage):
    """The readings of this profile that run ``stage``."""
    return [n for n, r in CH6_READINGS.items() if stage in r.stages]


def ch6_learner_params(name, stage=None):
    """The parameters the reading's learner starts from (Table 6.1 for LWPR; in Fig 6.5-6.6's
    stage, ``online``, another learner's online_params over its params)."""
    r = CH6_READINGS[name]
    if r.learner == "lwpr":
        return CH6_ID_BOOT["params"]
    section = CH6["learners"][r.learner]
    return merge_params(section["params"], section["online_params"] if stage == "online" else {})


def ch6_id_stage(name):
    """Fig 6.1's settings for the reading: ch6.id_bootstrap with its learner's overrides."""
    r = CH6_READINGS[name]
    extra = {} if r.learner == "lwpr" else CH6["learners"][r.learner]["id_bootstrap"]
    return {**CH6_ID_BOOT, **extra}


def ch6_reading_section(name):
    """The reading's config section (for params:, so a change reruns its jobs)."""
    return dict(CH6["readings"][name])


CH6_R_ID = ch6_readings_in("id")
CH6_R_TASKS = ch6_readings_in("tasks") if CH6_TASK_SEEDS else []
CH6_R_PERT = ch6_readings_in("perturbation")
CH6_R_ONLINE = ch6_readings_in("online")
CH6_R_JOINT = ch6_readings_in("joint") if CH6_JOINT_SEEDS else []
CH6_R_KIN = [n for n in CH6_R_TASKS if CH6_READINGS[n].learner != "lwpr"]


def ch6_seeds(name, stage_seeds):
    """The seeds a model runs a stage with: the reading's own ``seeds`` if it has them, else
    the stage's."""
    own = CH6["readings"][name].get("seeds") if name in CH6_READINGS else None
    return list(stage_seeds) if own is None else list(own)


def ch6_id_trials(name):
    own = CH6["readings"][name].get("seeds")
    return list(own) if own is not None else list(range(ch6_id_stage(name)["trials"]))


def ch6_kin_seeds(name):
    return [s for s in ch6_seeds(name, CH6_TASK_SEEDS) if s in CH4["lwpr"]["seeds"]]


def ch6_task_files(name):
    """(refinement tables, the most refined model's series, stability) of a model's task runs."""
    if name == "lwpr":
        seeds = CH6_TASK_SEEDS
        return ([f"{CH6_TASKS_DIR}/seed{s}/refinement.csv" for s in seeds],
                [f"{CH6_TASKS_DIR}/seed{s}/lwpr.parquet" for s in seeds],
                [f"{CH6_TASKS_DIR}/seed{s}/stability_lwpr.parquet" for s in seeds])
    seeds = ch6_seeds(name, CH6_TASK_SEEDS)
    d = f"{CH6_TASKS_DIR}/{name}"
    return ([f"{d}/seed{s}/refinement.csv" for s in seeds],
            [f"{d}/seed{s}/{name}.parquet" for s in seeds],
            [f"{d}/seed{s}/stability.parquet" for s in seeds])


def ch6_pert_files(name):
    """(stability, series) of a model's perturbation runs, on then off for each seed."""
    seeds = ch6_seeds(name, CH6_PERT["seeds"])
    runs = [(s, run) for s in seeds for run in ("on", "off")]
    return ([f"{CH6_PERT_DIR}/{name}/seed{s}/stability_{run}.parquet" for s, run in runs],
            [f"{CH6_PERT_DIR}/{name}/seed{s}/{run}.parquet" for s, run in runs])


rule ch6_reading_id:
    """Fig 6.1, one reading and trial: the reading's learner along the same random bootstrap as
    Table 6.1's LWPR (its first n_samples states)."""
    input:
        data=ch6_data_file("id"),
    output:
        curve=f"{RESULTS}/ch6/{{reading}}/id_bootstrap/trial{{seed}}/curve.csv",
        metrics=f"{RESULTS}/ch6/{{reading}}/id_bootstrap/trial{{seed}}/metrics.json",
    wildcard_constraints:
        reading=CH6_READ_ONLY,
    params:
        bootstrap=lambda wc: ch6_id_stage(wc.reading),
        reading=lambda wc: ch6_reading_section(wc.reading),
        name=lambda wc: wc.reading,
        learner_params=lambda wc: ch6_learner_params(wc.reading),
        robot=config["robot"],
        seed=lambda wc: int(wc.seed),
        data_spec=CH6_DATA_SPECS["id"],
    log:
        f"{RESULTS}/logs/ch6/{{reading}}/id_bootstrap_trial{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch6/{{reading}}/id_bootstrap_trial{{seed}}.tsv"
    script:
        "../scripts/ch6_reading_id.py"


rule ch6_readings_fig61:
    """Fig 6.1 of every learner: the error against the samples, LWPR beside the others."""
    input:
        lwpr=[f"{CH6_ID_DIR}/trial{s}/curve.csv" for s in CH6_ID_TRIALS],
        readings=[f"{RESULTS}/ch6/{n}/id_bootstrap/trial{s}/curve.csv"
                  for n in CH6_R_ID for s in ch6_id_trials(n)],
    output:
        summary=f"{RESULTS}/ch6/readings/fig6_1_learners.csv",
        png=report(
            f"{RESULTS}/ch6/readings/fig6_1_learners.png",
            caption="../report/fig6_1_learners.rst",
            category="Chapter 6",
            subcategory="6.1 Learning inverse dynamics",
            labels={"figure": "Fig 6.1, every learner"},
        ),
    params:
        names=CH6_R_ID,
        files={n: [f"{RESULTS}/ch6/{n}/id_bootstrap/trial{s}/curve.csv" for s in ch6_id_trials(n)]
               for n in CH6_R_ID},
        labels={n: CH6_READINGS[n].label for n in CH6_R_ID},
    log:
        f"{RESULTS}/logs/ch6/readings/fig6_1.log",
    script:
        "../scripts/ch6_readings_fig61.py"


rule ch6_reading_tasks:
    """Fig 6.2-6.4, one reading and seed: the analytic ID and the reading's learnt ID
    (bootstrapped, refined along the task as the reading says, tested after each count of
    refining movements), in the reading's simulator and loop, with the stability margin of each
    test."""
    input:
        data=ch6_data_file("tasks"),
    output:
        table=f"{CH6_TASKS_DIR}/{{reading}}/seed{{seed}}/refinement.csv",
        series=f"{CH6_TASKS_DIR}/{{reading}}/seed{{seed}}/{{reading}}.parquet",
        analytic=f"{CH6_TASKS_DIR}/{{reading}}/seed{{seed}}/analytic.parquet",
        stability=f"{CH6_TASKS_DIR}/{{reading}}/seed{{seed}}/stability.parquet",
        metrics=f"{CH6_TASKS_DIR}/{{reading}}/seed{{seed}}/metrics.json",
        model=f"{MODELS}/ch6/{{reading}}/tasks_seed{{seed}}/id_refined.npz",
    wildcard_constraints:
        reading=CH6_READ_ONLY,
    params:
        tasks=CH6_TASKS,
        bootstrap=CH6_ID_BOOT,
        reading=lambda wc: ch6_reading_section(wc.reading),
        name=lambda wc: wc.reading,
        learner_params=lambda wc: ch6_learner_params(wc.reading),
        stability_every=CH6_STAB_EVERY,
        robot=config["robot"],
        sim=config["sim"],
        control=config["control"],
        seed=lambda wc: int(wc.seed),
        data_spec=CH6_DATA_SPECS["tasks"],
    log:
        f"{RESULTS}/logs/ch6/tasks/{{reading}}_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch6/tasks/{{reading}}_seed{{seed}}.tsv"
    script:
        "../scripts/ch6_reading_tasks.py"


rule ch6_reading_tasks_kin:
    """Fig 6.3-6.4's third condition for a learner other than LWPR, one chapter 4 reading and
    seed: chapter 4's LWPR kinematics with the seed's refined learnt ID, both learning."""
    input:
        id_model=f"{MODELS}/ch6/{{reading}}/tasks_seed{{seed}}/id_refined.npz",
        ee=f"{MODELS}/ch4/{{kin}}/seed{{seed}}/ee_n{CH6_TASKS['kinematics_samples']}.npz",
        wrist=f"{MODELS}/ch4/{{kin}}/seed{{seed}}/wrist_n{CH6_TASKS['kinematics_samples']}.npz",
        metrics_id=f"{CH6_TASKS_DIR}/{{reading}}/seed{{seed}}/metrics.json",
    output:
        series=f"{CH6_TASKS_DIR}/{{reading}}/seed{{seed}}/kin_{{kin}}.parquet",
        stability=f"{CH6_TASKS_DIR}/{{reading}}/seed{{seed}}/stability_kin_{{kin}}.parquet",
        metrics=f"{CH6_TASKS_DIR}/{{reading}}/seed{{seed}}/metrics_kin_{{kin}}.json",
    wildcard_constraints:
        reading=CH6_READ_ONLY,
        kin=CH4_LWPR_ONLY,
    params:
        tasks=CH6_TASKS,
        reading=lambda wc: ch6_reading_section(wc.reading),
        name=lambda wc: wc.reading,
        kin=lambda wc: wc.kin,
        stability_every=CH6_STAB_EVERY,
        robot=config["robot"],
        sim=config["sim"],
        control=config["control"],
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch6/tasks/{{reading}}_kin_{{kin}}_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch6/tasks/{{reading}}_kin_{{kin}}_seed{{seed}}.tsv"
    script:
        "../scripts/ch6_reading_tasks_kin.py"


rule ch6_readings_tasks_figure:
    """Fig 6.2 and 6.4 of every reading over seeds: the largest end-effector error after each
    count of refining movements, and the error over time of the most refined model."""
    input:
        tables=lambda wc: [f for n in ["lwpr", *CH6_R_TASKS] for f in ch6_task_files(n)[0]],
        analytic=[f"{CH6_TASKS_DIR}/seed{s}/analytic.parquet" for s in CH6_TASK_SEEDS],
        series=lambda wc: [f for n in ["lwpr", *CH6_R_TASKS] for f in ch6_task_files(n)[1]],
    output:
        fig62=report(
            f"{RESULTS}/ch6/readings/fig6_2_readings.png",
            caption="../report/fig6_2_readings.rst",
            category="Chapter 6",
            subcategory="6.1 Learning inverse dynamics",
            labels={"figure": "Fig 6.2, every reading"},
        ),
        fig64=report(
            f"{RESULTS}/ch6/readings/fig6_4_readings.png",
            caption="../report/fig6_4_readings.rst",
            category="Chapter 6",
            subcategory="6.1 Learning inverse dynamics",
            labels={"figure": "Fig 6.4, every reading"},
        ),
    params:
        names=["lwpr", *CH6_R_TASKS],
        tables={n: ch6_task_files(n)[0] for n in ["lwpr", *CH6_R_TASKS]},
        series={n: ch6_task_files(n)[1] for n in ["lwpr", *CH6_R_TASKS]},
        labels={"lwpr": "Table 6.1 as printed",
                **{n: CH6_READINGS[n].label for n in CH6_R_TASKS}},
        settle_time=CH6_TASKS["settle_time"],
        error_bound=CH6_TASKS["error_bound"],
    log:
        f"{RESULTS}/logs/ch6/readings/tasks_figure.log",
    script:
        "../scripts/ch6_readings_tasks_figure.py"


rule ch6_reading_online:
    """Fig 6.5 for a learner other than XCSF, one seed: it learns the inverse dynamics from
    scratch while the arm reaches random goals with the analytic models (§4.4's protocol), its
    online error per torque; the model is saved for Fig 6.6."""
    output:
        curve=f"{RESULTS}/ch6/{{reading}}/online/seed{{seed}}/curve.csv",
        metrics=f"{RESULTS}/ch6/{{reading}}/online/seed{{seed}}/metrics.json",
        model=f"{MODELS}/ch6/{{reading}}/online_seed{{seed}}/id.npz",
    wildcard_constraints:
        reading=CH6_READ_ONLY,
    params:
        xcsf_id=CH6_XID,
        reading=lambda wc: ch6_reading_section(wc.reading),
        name=lambda wc: wc.reading,
        learner_params=lambda wc: ch6_learner_params(wc.reading, "online"),
        robot=config["robot"],
        sim=config["sim"],
        control=config["control"],
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch6/{{reading}}/online_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch6/{{reading}}/online_seed{{seed}}.tsv"
    script:
        "../scripts/ch6_reading_online.py"


rule ch6_reading_p2p:
    """Fig 6.6 for a learner other than XCSF, one seed: the point-to-point task driven by the
    torques of the seed's online-learnt model, learning on."""
    input:
        model=f"{MODELS}/ch6/{{reading}}/online_seed{{seed}}/id.npz",
    output:
        series=f"{RESULTS}/ch6/{{reading}}/p2p/seed{{seed}}/timeseries.parquet",
        stability=f"{RESULTS}/ch6/{{reading}}/p2p/seed{{seed}}/stability.parquet",
        metrics=f"{RESULTS}/ch6/{{reading}}/p2p/seed{{seed}}/metrics.json",
        png=f"{RESULTS}/ch6/{{reading}}/p2p/seed{{seed}}/fig6_6.png",
    wildcard_constraints:
        reading=CH6_READ_ONLY,
    params:
        p2p=CH6_P2P,
        reading=lambda wc: ch6_reading_section(wc.reading),
        name=lambda wc: wc.reading,
        stability_every=CH6_STAB_EVERY,
        robot=config["robot"],
        sim=config["sim"],
        control=config["control"],
        seed=lambda wc: int(wc.seed),
    log:
        f"{RESULTS}/logs/ch6/{{reading}}/p2p_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch6/{{reading}}/p2p_seed{{seed}}.tsv"
    script:
        "../scripts/ch6_reading_p2p.py"


rule ch6_readings_online_figure:
    """Fig 6.5-6.6 of the learners other than XCSF over seeds, beside XCSF's."""
    input:
        xcsf=[f"{CH6_XID_DIR}/seed{s}/curve.csv" for s in CH6_XID_SEEDS],
        curves=[f"{RESULTS}/ch6/{n}/online/seed{s}/curve.csv" for n in CH6_R_ONLINE
                for s in ch6_seeds(n, CH6_XID["seeds"])],
        p2p_xcsf=[f"{CH6_P2P_DIR}/seed{s}/timeseries.parquet" for s in CH6_XID_SEEDS],
        p2p=[f"{RESULTS}/ch6/{n}/p2p/seed{s}/timeseries.parquet" for n in CH6_R_ONLINE
             for s in ch6_seeds(n, CH6_XID["seeds"])],
    output:
        png=report(
            f"{RESULTS}/ch6/readings/fig6_5_6_learners.png",
            caption="../report/fig6_5_6_learners.rst",
            category="Chapter 6",
            subcategory="6.1 Learning inverse dynamics",
            labels={"figure": "Fig 6.5-6.6, every learner"},
        ),
    params:
        names=CH6_R_ONLINE,
        curves={n: [f"{RESULTS}/ch6/{n}/online/seed{s}/curve.csv"
                    for s in ch6_seeds(n, CH6_XID["seeds"])] for n in CH6_R_ONLINE},
        p2p_files={n: [f"{RESULTS}/ch6/{n}/p2p/seed{s}/timeseries.parquet"
                       for s in ch6_seeds(n, CH6_XID["seeds"])] for n in CH6_R_ONLINE},
        labels={n: CH6_READINGS[n].label for n in CH6_R_ONLINE},
        p2p=CH6_P2P,
    log:
        f"{RESULTS}/logs/ch6/readings/online_figure.log",
    script:
        "../scripts/ch6_readings_online_figure.py"


rule ch6_reading_perturb:
    """Fig 6.7-6.8, one reading and seed: the 2-DOF arm under the force (learning on, then the
    force removed) and with learning off, the reading's learner, simulator and loop, with the
    stability margin of both runs."""
    input:
        data=ch6_data_file("perturb"),
    output:
        on=f"{CH6_PERT_DIR}/{{reading}}/seed{{seed}}/on.parquet",
        off=f"{CH6_PERT_DIR}/{{reading}}/seed{{seed}}/off.parquet",
        reaches=f"{CH6_PERT_DIR}/{{reading}}/seed{{seed}}/reaches.csv",
        stability_on=f"{CH6_PERT_DIR}/{{reading}}/seed{{seed}}/stability_on.parquet",
        stability_off=f"{CH6_PERT_DIR}/{{reading}}/seed{{seed}}/stability_off.parquet",
        metrics=f"{CH6_PERT_DIR}/{{reading}}/seed{{seed}}/metrics.json",
    wildcard_constraints:
        reading=CH6_READ_ONLY,
    params:
        perturbation=CH6_PERT,
        bootstrap=CH6_ID_BOOT,
        reading=lambda wc: ch6_reading_section(wc.reading),
        name=lambda wc: wc.reading,
        learner_params=lambda wc: ch6_learner_params(wc.reading),
        stability_every=CH6_STAB_EVERY,
        robot=config["robot"],
        sim=config["sim"],
        control=config["control"],
        seed=lambda wc: int(wc.seed),
        data_spec=CH6_DATA_SPECS["perturb"],
    log:
        f"{RESULTS}/logs/ch6/perturbation/{{reading}}_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch6/perturbation/{{reading}}_seed{{seed}}.tsv"
    script:
        "../scripts/ch6_perturb_run.py"


rule ch6_reading_perturb_figures:
    """Fig 6.7 and 6.8 for one reading over its seeds, and the reach table."""
    input:
        on=lambda wc: [f"{CH6_PERT_DIR}/{wc.reading}/seed{s}/on.parquet"
                       for s in ch6_seeds(wc.reading, CH6_PERT["seeds"])],
        off=lambda wc: [f"{CH6_PERT_DIR}/{wc.reading}/seed{s}/off.parquet"
                        for s in ch6_seeds(wc.reading, CH6_PERT["seeds"])],
        reaches=lambda wc: [f"{CH6_PERT_DIR}/{wc.reading}/seed{s}/reaches.csv"
                            for s in ch6_seeds(wc.reading, CH6_PERT["seeds"])],
    output:
        reaches=f"{CH6_PERT_DIR}/{{reading}}/reaches.csv",
        fig67=report(
            f"{CH6_PERT_DIR}/{{reading}}/fig6_7.png",
            caption="../report/fig6_7.rst",
            category="Chapter 6",
            subcategory="6.2 Dealing with perturbations",
            labels={"figure": "Fig 6.7", "model": "{reading}"},
        ),
        fig68=report(
            f"{CH6_PERT_DIR}/{{reading}}/fig6_8.png",
            caption="../report/fig6_8.rst",
            category="Chapter 6",
            subcategory="6.2 Dealing with perturbations",
            labels={"figure": "Fig 6.8", "model": "{reading}"},
        ),
    wildcard_constraints:
        reading=CH6_READ_ONLY,
    params:
        perturbation=CH6_PERT,
        learner=lambda wc: wc.reading,
    log:
        f"{RESULTS}/logs/ch6/perturbation/{{reading}}_figures.log",
    script:
        "../scripts/ch6_perturb_figures.py"


rule ch6_reading_joint:
    """§6.3 for a learner other than LWPR, one seed: LWPR kinematics (ch6.joint.reading) and the
    reading's inverse dynamics from short random bootstraps, learnt at once or one after the
    other."""
    input:
        data=ch6_data_file("joint"),
    output:
        simultaneous=f"{CH6_JOINT_DIR}/{{reading}}/seed{{seed}}/simultaneous.parquet",
        sequential=f"{CH6_JOINT_DIR}/{{reading}}/seed{{seed}}/sequential.parquet",
        metrics=f"{CH6_JOINT_DIR}/{{reading}}/seed{{seed}}/metrics.json",
    wildcard_constraints:
        reading=CH6_READ_ONLY,
    params:
        joint=CH6_JOINT,
        tasks=CH6_TASKS,
        kin_params=lwpr_params(CH6_JOINT["reading"]),
        reading=lambda wc: ch6_reading_section(wc.reading),
        name=lambda wc: wc.reading,
        learner_params=lambda wc: ch6_learner_params(wc.reading),
        bootstrap=CH6_ID_BOOT,
        robot=config["robot"],
        sim=config["sim"],
        control=config["control"],
        seed=lambda wc: int(wc.seed),
        data_spec=CH6_DATA_SPECS["joint"],
    log:
        f"{RESULTS}/logs/ch6/joint/{{reading}}_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/ch6/joint/{{reading}}_seed{{seed}}.tsv"
    script:
        "../scripts/ch6_joint_seed.py"


# ------------------------------------------------------------------ the stability margin
CH6_STAB_TASK_NAMES = (["lwpr"] if CH6_TASK_SEEDS else []) + CH6_R_TASKS
CH6_STAB_TASKS = [f for n in CH6_STAB_TASK_NAMES for f in ch6_task_files(n)[2]]
CH6_STAB_PERT_NAMES = [*(CH6_PERT_LEARNERS if CH6_PERT_SEEDS else []), *CH6_R_PERT]
CH6_STAB_PERT = [f for m in CH6_STAB_PERT_NAMES for f in ch6_pert_files(m)[0]]


rule ch6_stability:
    """The mechanism as a figure (not in the thesis): along every task and perturbation run,
    the spectral radius of the velocity loop's iteration matrix, the boundary at 1, where the
    arm is lost; and the learnt inertia Â against the true A at the task's postures."""
    input:
        tasks=CH6_STAB_TASKS,
        perturbation=CH6_STAB_PERT,
        task_series=[f for n in CH6_STAB_TASK_NAMES for f in ch6_task_files(n)[1]],
        pert_series=[f for m in CH6_STAB_PERT_NAMES for f in ch6_pert_files(m)[1]],
    output:
        summary=f"{RESULTS}/ch6/stability/summary.csv",
        tasks=report(
            f"{RESULTS}/ch6/stability/tasks.png",
            caption="../report/ch6_stability.rst",
            category="Chapter 6",
            subcategory="6.1 Learning inverse dynamics",
            labels={"figure": "stability margin, Fig 6.2-6.4"},
        ),
        perturbation=report(
            f"{RESULTS}/ch6/stability/perturbation.png",
            caption="../report/ch6_stability.rst",
            category="Chapter 6",
            subcategory="6.2 Dealing with perturbations",
            labels={"figure": "stability margin, Fig 6.7-6.8"},
        ),
        inertia=report(
            f"{RESULTS}/ch6/stability/inertia.png",
            caption="../report/ch6_stability_inertia.rst",
            category="Chapter 6",
            subcategory="6.1 Learning inverse dynamics",
            labels={"figure": "learnt inertia against the true one"},
        ),
    params:
        tasks_files={n: dict(zip(("stability", "series"), ch6_task_files(n)[2:0:-1]))
                     for n in CH6_STAB_TASK_NAMES},
        pert_files={m: dict(zip(("stability", "series"), ch6_pert_files(m)))
                    for m in CH6_STAB_PERT_NAMES},
        perturbation=CH6_PERT,
        lost_error=CH6_TASKS["lost_error"],
        labels={"lwpr": "Table 6.1 as printed", "lwpr_task": "bootstrapped on the task's region",
                "xcsf": "XCSF (§6.1.2)", **{n: r.label for n, r in CH6_READINGS.items()}},
    log:
        f"{RESULTS}/logs/ch6/stability.log",
    script:
        "../scripts/ch6_stability.py"


# ------------------------------------------------------------------ the table of the readings
CH6_READ_METRICS = (
    [f"{RESULTS}/ch6/{n}/id_bootstrap/trial{s}/metrics.json" for n in CH6_R_ID
     for s in ch6_id_trials(n)]
    + [f"{CH6_TASKS_DIR}/{n}/seed{s}/metrics.json" for n in CH6_R_TASKS
       for s in ch6_seeds(n, CH6_TASK_SEEDS)]
    + [f"{CH6_TASKS_DIR}/{n}/seed{s}/metrics_kin_{k}.json" for n in CH6_R_KIN
       for k in CH6_KIN_READINGS for s in ch6_kin_seeds(n)]
    + [f"{RESULTS}/ch6/{n}/online/seed{s}/metrics.json" for n in CH6_R_ONLINE
       for s in ch6_seeds(n, CH6_XID["seeds"])]
    + [f"{RESULTS}/ch6/{n}/p2p/seed{s}/metrics.json" for n in CH6_R_ONLINE
       for s in ch6_seeds(n, CH6_XID["seeds"])]
    + [f"{CH6_PERT_DIR}/{n}/seed{s}/metrics.json" for n in CH6_R_PERT
       for s in ch6_seeds(n, CH6_PERT["seeds"])]
    + [f"{CH6_JOINT_DIR}/{n}/seed{s}/metrics.json" for n in CH6_R_JOINT
       for s in ch6_seeds(n, CH6_JOINT_SEEDS)]
)


rule ch6_readings_table:
    """The readings' table: reading × (Fig 6.1 fields and NMAE, Fig 6.4 largest error, Fig 6.7
    adapts?, Fig 6.8 recovery time, ...), from the runs' metrics."""
    input:
        runs=sorted(set(CH6_READ_METRICS + CH6_RUN_METRICS)),
    output:
        csv=f"{RESULTS}/ch6/readings.csv",
        md=f"{RESULTS}/ch6/readings.md",
    params:
        names=["lwpr", *CH6_READINGS],
        labels={"lwpr": "Table 6.1 as printed",
                **{n: CH6_READINGS[n].label for n in CH6_READINGS}},
        stages={"lwpr": ["id", "tasks", "perturbation"],
                **{n: list(CH6_READINGS[n].stages) for n in CH6_READINGS}},
        straight_tol=CH6_PERT["straight_tol"],
        error_bound=CH6_TASKS["error_bound"],
    log:
        f"{RESULTS}/logs/ch6/readings_table.log",
    script:
        "../scripts/ch6_readings_table.py"


RUN_METRICS += CH6_READ_METRICS
# the learnt-kinematics conditions of the readings' IDs are models of the ledger too
CH6_R_KIN_MODELS = [f"{n}_kin_{k}" for n in CH6_R_KIN for k in CH6_KIN_READINGS
                    if ch6_kin_seeds(n)]
CHAPTER_MODELS[6] = [*CHAPTER_MODELS.get(6, []), *CH6_R_KIN_MODELS]
CHAPTER_TARGETS[6] = CHAPTER_TARGETS.get(6, []) + CH6_READ_METRICS + (
    [f"{RESULTS}/ch6/readings/fig6_1_learners.png"] if CH6_R_ID and CH6_ID_TRIALS else []
) + ([f"{RESULTS}/ch6/readings/fig6_2_readings.png", f"{RESULTS}/ch6/readings/fig6_4_readings.png"]
     if CH6_TASK_SEEDS else []
) + ([f"{RESULTS}/ch6/readings/fig6_5_6_learners.png"] if CH6_R_ONLINE else []
) + [f"{CH6_PERT_DIR}/{n}/{f}" for n in CH6_R_PERT
     for f in ("reaches.csv", "fig6_7.png", "fig6_8.png")
] + ([f"{RESULTS}/ch6/stability/summary.csv"] if CH6_STAB_TASKS or CH6_STAB_PERT else []
) + [f"{RESULTS}/ch6/readings.md"]
