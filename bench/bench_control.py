"""Benchmark: control steps per second of the chapter 4 loop (Algorithm 3) in PyBullet.

Runs the over-constrained case of §4.3.3 (two tasks, projection method, exact RNEA) on one
core, and, in the same process, the bare simulator (torques in, state out) as a baseline, then
times each stage of a step in isolation to show where the time goes.

The same loop with learnt LWPR task models in it (issue 10), one per controlled point (ee and
wrist, 2 outputs each, as the pipeline runs them), bootstrapped on ``--bootstrap`` (50k) random
samples (those of ``bootstrap_model``) with Table 4.1's parameters under both readings of its
normalisation: ``as_printed`` (norm_in 2π, ≈ 470 RFs per output) and ``raw`` (norm_in 1,
≈ 7,300 RFs per output); learning on during control: each step calls predict_J on both models
and update() once on each. The models are bootstrapped once per run of this script (as
``bootstrap_model`` does, untimed; the data computed once per frame for both readings), saved
to a temporary directory, and every timed run starts from fresh copies loaded from there
(``lwpr_factory``, as the pipeline does), so every run does the same work. Where the time of a
learnt step goes: one more run with predict_J and update of each learner wrapped by a timer
(same trajectory); the rest (simulator, Eq. 3.7 inversion, RNEA, Python) is the loop's step
time minus those.

Issue 13 §7 asks the analytic loop at >= 40 % of the bare step's rate in the same run without
changing any result bit. Beside it, the same loop written out by hand (:func:`inlined_loop`:
the same PyBullet, Pinocchio and numba calls, no task, model or record object), checked bit for
bit against the loop's record: how far any restructuring of the Python loop could go while
every number stays the same.

Targets, chosen before the learnt loops were measured: analytic loop > 5,000 steps/s;
as_printed learnt loop >= 2,500 steps/s; raw learnt loop >= 1,000 steps/s. Each figure is the
best of ``--repeat`` runs; the load average is printed (the machine is shared).

Chapter 6 (``--chapters 6``, issue 11): the torque loop of Algorithm 5 (the two compatible
tasks of §6.1.1, projection method, q̈* = (q̇* − q̇)/dt) with the inverse dynamics given by the
exact RNEA (baseline), by LWPR (Table 6.1, bootstrapped on ``--id-bootstrap`` random states,
9 inputs, 3 outputs; learning on: one predict and one update per step), by LWPR with the
kinematics learnt by LWPR too (Table 4.1 as printed, ``--bootstrap`` samples; 2 more predict_J
and 2 more updates per step), and by XCSF (§6.1.2's settings, bootstrapped on the same random
states; one predict and one update per step). The learnt IDs lose the arm in this loop
(docs/ch6.md), as the pipeline's runs do, so each run is the work the pipeline does: each line
prints the largest |q̇| of the run (a lost arm spins at PyBullet's velocity cap within ~25
steps) and the LWPR ID's RFs at its end (a lost arm makes it add one RF per output per step).
Where the time goes: the learners' calls timed in the loop. Target, chosen before measuring
(issue 11): >= 3,000 steps/s with both models learnt by LWPR. Issue 26 adds the loop with the
inverse dynamics of SSGPR (its defaults, 500 features, bootstrapped on the same random states;
one predict and one update per step) and of the semiparametric model (chapter 6's settings:
the rigid-body regressor with RLS and an SSGPR residual of q); both keep the arm here. Target,
fixed by the issue before measuring: >= 2,000 steps/s with the SSGPR ID.

Chapter 5 (``--chapters 5``, issue 12): the Fig 5.2 loop on iCub's left arm (two incompatible
tasks, fingertip then elbow, projection method, q̇* to the joint-level controllers) on each
backend (``simulator``: torque PID with gravity compensation; ``robot``: velocity PID, torque
limits, encoders, latency; 10 physics substeps per control step), with the exact kinematics
and with §5.2's LWPR models of both points (q in degrees, init_D 150, w_gen 0.2, bootstrapped
on ``--icub-samples`` random configurations, each variant of ``ch5.init.variants``: the
thesis's update_D on, and update_D off), learning on (2 predict_J and 2 updates per step).
Where the time goes: the backend's step and the learners' calls timed in the loop. Target,
chosen before measuring (issue 12): the robot backend with LWPR models >= 2,000 steps/s. For
each model the budget line says what that target leaves the two updates: 500 µs a step minus
the rest of the best run's step (backend, predictions, loop; the updates' own time taken from
the timed run), against what they take.

    .venv/bin/python bench/bench_control.py [--steps 20000] [--learnt-steps 2000]
        [--bootstrap 50000] [--readings as_printed raw] [--repeat 3] [--chapters 4 6]
        [--id-bootstrap 30000] [--icub-samples 50000 30000]
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from redlearn.control import (  # noqa: E402
    AnalyticDynamics,
    AnalyticTaskModel,
    ControlLoop,
    FixedGoal,
    Record,
    Task,
    TaskController,
    linalg,
)
from redlearn.experiments.ch4.lwpr import lwpr_factory  # noqa: E402
from redlearn.experiments.ch6 import states as ch6_states  # noqa: E402
from redlearn.experiments.common.learners import kinematics_dataset, make_lwpr  # noqa: E402
from redlearn.experiments.common.sampling import random_configurations, train_rng  # noqa: E402
from redlearn.robots import AnalyticArm, PlanarArm, thesis_arm  # noqa: E402
from redlearn.sim import PyBulletArm  # noqa: E402

#: Table 4.1 (workflow/config/full.yaml, ch4.lwpr.params) under each reading of norm_in
TABLE_4_1 = dict(init_D=20.0, update_D=True, init_alpha=1e4, w_gen=0.5, penalty=1e-6,
                 meta=False)
READINGS = {"as_printed": 2 * np.pi, "raw": 1.0}
TARGETS = {"analytic": 5_000.0, "as_printed": 2_500.0, "raw": 1_000.0}  # steps/s
#: issue 13 §7: the analytic loop at >= 40 % of the bare step's rate, in the same run
RATIO_TARGET = 0.40
FRAMES = ("ee", "wrist")


def make_loop(analytic: AnalyticArm, sim: PyBulletArm, models: dict | None = None) -> ControlLoop:
    """The over-constrained case; analytic task models unless ``models`` (frame -> model)."""
    if models is None:
        models = {f: AnalyticTaskModel(analytic, f) for f in FRAMES}
    t1 = Task("ee", models["ee"], FixedGoal([0.2, 0.5]), TaskController(2))
    t2 = Task("wrist", models["wrist"], FixedGoal([0.45, 0.25]), TaskController(2))
    return ControlLoop(sim, [t1, t2], AnalyticDynamics(analytic), record_frames=("elbow",))


class Timed:
    """Accumulates the time of calls to one bound method (replaces it on its instance)."""

    def __init__(self, obj: object, name: str) -> None:
        self.fn = getattr(obj, name)
        self.seconds = 0.0
        self.calls = 0
        setattr(obj, name, self)

    def __call__(self, *args: object, **kwargs: object) -> object:
        t0 = time.perf_counter()
        out = self.fn(*args, **kwargs)
        self.seconds += time.perf_counter() - t0
        self.calls += 1
        return out


def inlined_loop(analytic: AnalyticArm, sim: PyBulletArm, steps: int
                 ) -> tuple[float, np.ndarray, np.ndarray]:
    """The analytic loop of :func:`make_loop` written out by hand: the same PyBullet, Pinocchio
    and numba calls on the same arrays, in the same order, with no object in between (no task,
    model, controller or record) and the cheapest form of each small operation that gives the
    same numbers. Returns steps/s and the q and τ of every step, which must
    equal the loop's bit for bit: the ceiling any restructuring of the Python loop that keeps
    every result bit could reach."""
    import pinocchio as pin
    import pybullet as p

    body, joints, cid = sim.body, sim.joints, sim.cid
    idx = [sim.frame_index[f] for f in (*FRAMES, "elbow")]
    model, data = analytic.model, analytic.data
    f_ee, f_wrist = (analytic.frame_ids[f] for f in FRAMES)
    g1, g2 = np.array([0.2, 0.5]), np.array([0.45, 0.25])
    kp = np.full(2, TaskController(2).kp)  # K_p = k I, applied elementwise (same numbers)
    lwa, torque, dt = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED, p.TORQUE_CONTROL, sim.dt
    joint_states, link_states = p.getJointStates, p.getLinkStates
    motors, step = p.setJointMotorControlArray, p.stepSimulation
    jacobians, placements = pin.computeJointJacobians, pin.updateFramePlacements
    frame_jacobian, rnea = pin.getFrameJacobian, pin.rnea
    prioritized, tol = linalg.prioritized, linalg.DEFAULT_TOL
    Q, TAU = np.empty((steps, 3)), np.empty((steps, 3))
    t0 = time.perf_counter()
    for k in range(steps):
        st = joint_states(body, joints, physicsClientId=cid)
        q = np.array([s[0] for s in st])
        qd = np.array([s[1] for s in st])
        xi = np.array([s[0][:2] for s in link_states(body, idx, computeForwardKinematics=1,
                                                     physicsClientId=cid)])
        jacobians(model, data, q)
        placements(model, data)
        J1 = frame_jacobian(model, data, f_ee, lwa)[:2, :].copy()
        J2 = frame_jacobian(model, data, f_wrist, lwa)[:2, :].copy()
        qd_des = prioritized(J1, kp * (g1 - xi[0]), J2, kp * (g2 - xi[1]), tol, 0.0)
        tau = rnea(model, data, q, qd, (qd_des - qd) / dt)
        motors(body, joints, torque, forces=tau.tolist(), physicsClientId=cid)
        step(physicsClientId=cid)
        Q[k] = q
        TAU[k] = tau
    sps = steps / (time.perf_counter() - t0)
    analytic._q_kin = None  # data was used behind the arm's back
    return sps, Q, TAU


def timed_loop(arm: PlanarArm, analytic: AnalyticArm, q0: np.ndarray, steps: int,
               models: dict | None = None) -> tuple[float, Record]:
    """Steps/s of one run of ``steps`` steps from q0, and its record."""
    with PyBulletArm(arm, q0=q0) as sim:
        loop = make_loop(analytic, sim, models)
        t0 = time.perf_counter()
        rec = loop.run(steps * sim.dt)
        return steps / (time.perf_counter() - t0), rec


def learnt_loops(args: argparse.Namespace, arm: PlanarArm, analytic: AnalyticArm,
                 q0: np.ndarray) -> dict[str, dict]:
    """Bootstrap both readings' models once, then time the loop on fresh copies of them."""
    out: dict[str, dict] = {}
    # bootstrap_model's data (its random configurations and their positions), computed once per
    # frame for both readings
    Q = random_configurations(train_rng(args.seed), args.bootstrap)
    data = {f: kinematics_dataset(analytic, f, Q)[0] for f in FRAMES}
    with tempfile.TemporaryDirectory(prefix="bench_control_") as tmp:
        for reading in args.readings:
            params = {**TABLE_4_1, "norm_in": READINGS[reading]}
            t0 = time.perf_counter()
            paths = {}
            for f in FRAMES:
                model = make_lwpr(params).partial_fit(Q, data[f])  # = bootstrap_model
                paths[f] = str(Path(tmp) / f"{reading}_{f}.npz")
                model.save(paths[f])
            r: dict = {"bootstrap_s": time.perf_counter() - t0}
            factory = lwpr_factory(paths, learn=True)
            r["rfs_before"] = {f: m.learner.n_rfs for f, m in factory().items()}
            timed_loop(arm, analytic, q0, 100, factory())  # warm-up of this model size
            runs = [timed_loop(arm, analytic, q0, args.learnt_steps, factory())
                    for _ in range(args.repeat)]
            r["steps_per_s"] = max(v for v, _ in runs)
            rec = runs[0][1]
            r["errors"] = [float(e[-1]) for e in rec.errors]
            # where the time goes: the same run with the learners' calls timed
            models = factory()
            timers = {(f, name): Timed(m.learner, name) for f, m in models.items()
                      for name in ("predict_J", "update")}
            timed_loop(arm, analytic, q0, args.learnt_steps, models)
            r["stages"] = {k: t.seconds / args.learnt_steps for k, t in timers.items()}
            r["calls"] = {k: t.calls for k, t in timers.items()}
            r["rfs_after"] = {f: m.learner.n_rfs for f, m in models.items()}
            out[reading] = r
    return out


CH6_TARGET_BOTH_LWPR = 3_000.0  # steps/s, issue 11
CH6_TARGET_SSGPR = 2_000.0  # steps/s, issue 26
CH6_TASKS = {"ee_goal": [0.0, 0.5], "wrist_goals": [-0.15, 0.15], "precision": 0.001,
             "kp1": 40.0, "kp2": 0.5, "start_guess": [0.0, 0.6, 0.6], "velocity_gain": None}
TABLE_6_1 = {"norm_in": [2 * np.pi, 10.0, 200.0], "init_D": 0.1, "update_D": True,
             "init_alpha": 1e4, "w_gen": 0.5, "penalty": 1e-6}
XCSF_6_1_2 = {"max_pop": 1000, "min_stretch": 0.25, "compaction_type": 0, "closest_match": True}


def ch6_loops(args: argparse.Namespace, arm: PlanarArm, analytic: AnalyticArm) -> dict:
    """Steps/s of the Algorithm 5 loop with each inverse dynamics, and where the time goes."""
    import copy

    from redlearn.experiments.ch6 import inverse_dynamics as ch6_id
    from redlearn.experiments.ch6 import tasks as ch6_tasks
    from redlearn.experiments.ch6.xcsf import make_xcsf_id
    from redlearn.experiments.common.setup import Setup
    from redlearn.learners.dynamics_models import (
        LWPRDynamicsModel,
        RegressionDynamicsModel,
        XCSFDynamicsModel,
    )
    from redlearn.learners.kinematic_models import LWPRTaskModel, wrap_joint
    from redlearn.learners.semiparametric import SemiparametricID
    from redlearn.learners.ssgpr import SSGPR

    setup = Setup(arm.lengths, arm.masses, arm.gravity, 0.01, 1e-6, 0.0)
    q0 = ch6_tasks.start_posture(analytic, CH6_TASKS["ee_goal"], CH6_TASKS["wrist_goals"][-1],
                                 CH6_TASKS["start_guess"])
    rng = np.random.default_rng([args.seed, 62])
    X, T = ch6_states.id_dataset(
        analytic, *ch6_states.random_states(rng, args.id_bootstrap, 3, 10.0, 200.0))
    lwpr_id = ch6_id.make_lwpr(ch6_id.id_params(TABLE_6_1, 3), n_in=9, n_out=3).partial_fit(X, T)
    xcsf_id = make_xcsf_id(XCSF_6_1_2, 3, 10.0, args.seed)
    xcsf_id.partial_fit(np.hstack([wrap_joint(X[:, :3]), X[:, 3:6]]),
                        np.ascontiguousarray(X[:, 6:]), T)
    ssgpr_id = SSGPR(9, 3, seed=args.seed).partial_fit(X, T)
    semi_id = SemiparametricID(arm, residual_inputs="q", residual_std=10.0,
                               seed=args.seed).partial_fit(X, T)
    Q = random_configurations(train_rng(args.seed), args.bootstrap)
    kin = {f: make_lwpr({**TABLE_4_1, "norm_in": READINGS["as_printed"]}).partial_fit(
        Q, kinematics_dataset(analytic, f, Q)[0]) for f in FRAMES}

    def build(name: str):
        """(dynamics, kinematics or None, {label: (object, method)} to time)."""
        if name == "analytic":
            return AnalyticDynamics(analytic), None, {}
        if name == "xcsf_id":
            m = copy.deepcopy(xcsf_id)
            return (XCSFDynamicsModel(m, 10.0, collect_errors=False), None,
                    {"ID predict": (m, "predict"), "ID update": (m, "update")})
        if name in ("ssgpr_id", "semi_id"):
            m = copy.deepcopy(ssgpr_id if name == "ssgpr_id" else semi_id)
            return (RegressionDynamicsModel(m), None,
                    {"ID predict": (m, "predict"), "ID update": (m, "update")})
        m = copy.deepcopy(lwpr_id)
        timed = {"ID predict": (m, "predict"), "ID update": (m, "update")}
        if name == "lwpr_id":
            return LWPRDynamicsModel(m), None, timed
        k = {f: copy.deepcopy(v) for f, v in kin.items()}
        for f, v in k.items():
            timed[f"{f} predict_J"] = (v, "predict_J")
            timed[f"{f} update"] = (v, "update")
        return LWPRDynamicsModel(m), {f: LWPRTaskModel(v, f) for f, v in k.items()}, timed

    def run(name: str, steps: int, timing: bool = False):
        dyn, kinematics, timed = build(name)
        timers = {k: Timed(o, meth) for k, (o, meth) in timed.items()} if timing else {}
        with PyBulletArm(arm, setup.dt, q0=q0) as sim:
            loop, _ = ch6_tasks._loop(setup, analytic, sim, CH6_TASKS, dyn,
                                      kinematics=kinematics)
            t0 = time.perf_counter()
            qd_max = 0.0
            for k in range(steps):
                qd_max = max(qd_max, float(np.max(np.abs(loop.step(k * setup.dt)[1]))))
            sps = steps / (time.perf_counter() - t0)
        ends = {"qd_max": qd_max}
        if hasattr(dyn, "learner") and hasattr(dyn.learner, "n_rfs"):
            ends["id_rfs"] = dyn.learner.n_rfs
        return sps, {k: t.seconds / steps for k, t in timers.items()}, ends

    out = {}
    for name in ("analytic", "lwpr_id", "lwpr_both", "xcsf_id", "ssgpr_id", "semi_id"):
        run(name, 50)  # warm-up
        best = max(run(name, args.learnt_steps)[0] for _ in range(args.repeat))
        _, stages, ends = run(name, args.learnt_steps, True)
        out[name] = {"steps_per_s": best, "stages": stages, "ends": ends}
    out["_sizes"] = {"lwpr_id_rfs": lwpr_id.n_rfs, "xcsf_macro": xcsf_id.n_macro,
                     "kin_rfs": {f: v.n_rfs for f, v in kin.items()}}
    return out


def print_ch6(r: dict, args: argparse.Namespace) -> None:
    sizes = r["_sizes"]
    kin = ", ".join(f"{f} {'/'.join(map(str, v))}" for f, v in sizes["kin_rfs"].items())
    print(f"\nchapter 6: Algorithm 5 torque loop (two compatible tasks, projection method), "
          f"{args.learnt_steps} steps, learning on")
    print(f"  models: LWPR ID {'/'.join(map(str, sizes['lwpr_id_rfs']))} RFs per output after "
          f"{args.id_bootstrap} random states; XCSF ID {sizes['xcsf_macro']} macro-classifiers; "
          f"LWPR kinematics {kin} RFs after {args.bootstrap} samples")
    base = r["analytic"]["steps_per_s"]
    labels = {"analytic": "analytic kinematics + RNEA (baseline)",
              "lwpr_id": "analytic kinematics + LWPR ID",
              "lwpr_both": "LWPR kinematics + LWPR ID",
              "xcsf_id": "analytic kinematics + XCSF ID",
              "ssgpr_id": "analytic kinematics + SSGPR ID",
              "semi_id": "analytic kinematics + semiparametric ID"}
    for name, label in labels.items():
        sps = r[name]["steps_per_s"]
        st = 1.0 / sps
        ends = r[name]["ends"]
        grown = (f"; LWPR ID {'/'.join(map(str, ends['id_rfs']))} RFs at the end"
                 if "id_rfs" in ends else "")
        print(f"  {label:40s} {sps:8.0f} steps/s  ({sps / base:.2f} x baseline); "
              f"max |q̇| {ends['qd_max']:.3g} rad/s{grown}")
        spent = 0.0
        for k, sec in r[name]["stages"].items():
            spent += sec
            print(f"      {k:20s} {sec * 1e6:7.1f} µs  {100 * sec / st:5.1f} %")
        if r[name]["stages"]:
            print(f"      {'rest of the step':20s} {(st - spent) * 1e6:7.1f} µs  "
                  f"{100 * (st - spent) / st:5.1f} %")
    both = r["lwpr_both"]["steps_per_s"]
    print(f"  target: both models learnt by LWPR >= {CH6_TARGET_BOTH_LWPR:.0f} steps/s: "
          f"{'met' if both >= CH6_TARGET_BOTH_LWPR else 'NOT met'}")
    ss = r["ssgpr_id"]["steps_per_s"]
    print(f"  target (issue 26): the SSGPR ID >= {CH6_TARGET_SSGPR:.0f} steps/s: "
          f"{'met' if ss >= CH6_TARGET_SSGPR else 'NOT met'}")


CH5_TARGET_ROBOT_LWPR = 2_000.0  # steps/s, issue 12
CH5_VARIANTS = {"lwpr": {}, "lwpr_fixed_D": {"update_D": False}}  # ch5.init.variants


def ch5_loops(args: argparse.Namespace) -> dict:
    """Steps/s of the Fig 5.2 loop on each backend with each task model, and where the time
    goes (the pipeline's config: workflow/config/full.yaml, ch5)."""
    import copy
    from pathlib import Path

    import yaml

    from redlearn.config import validate_config
    from redlearn.experiments.ch5 import init as ch5_init
    from redlearn.experiments.ch5 import tasks as ch5_tasks
    from redlearn.robots.icub import ICubArm, ICubArmSpec
    from redlearn.sim.icub_backend import ICubPyBullet

    root = Path(__file__).resolve().parents[1]
    cfg = validate_config(yaml.safe_load((root / "workflow/config/full.yaml").read_text()),
                          root / "workflow/schemas/config.schema.yaml")["ch5"]
    arm = ICubArm(ICubArmSpec.from_config(cfg["arm"]))
    tasks = {**cfg["tasks"], "duration": args.learnt_steps * cfg["dt"]}
    learners = {}
    for variant, change in CH5_VARIANTS.items():
        params = {**cfg["lwpr"]["params"], **change}
        learners[variant] = {
            point: ch5_init.learn_model(arm, params, point, "degrees", n, [n], 10, args.seed)[1]
            for point, n in zip(ch5_tasks.POINTS, args.icub_samples, strict=True)}

    def run(backend: str, model: str, timing: bool = False):
        L = None if model == "analytic" else {p: copy.deepcopy(m)
                                              for p, m in learners[model].items()}
        models = ch5_tasks.task_models(arm, model, L, "degrees")
        timers = {}
        if timing:
            orig = ICubPyBullet.step
            box = {"s": 0.0}

            def step(self, qd):
                t0 = time.perf_counter()
                orig(self, qd)
                box["s"] += time.perf_counter() - t0
            ICubPyBullet.step = step
            if L is not None:
                for p, m in L.items():
                    timers[f"{p} predict_J"] = Timed(m, "predict_J")
                    timers[f"{p} update"] = Timed(m, "update")
        try:
            t0 = time.perf_counter()
            ch5_tasks.run(arm, backend, cfg["backends"][backend], cfg["dt"], tasks, models)
            sps = args.learnt_steps / (time.perf_counter() - t0)
        finally:
            if timing:
                ICubPyBullet.step = orig
        stages = {k: t.seconds / args.learnt_steps for k, t in timers.items()}
        if timing:
            stages = {"backend step (10 substeps)": box["s"] / args.learnt_steps, **stages}
        return sps, stages

    out = {"_rfs": {v: {p: m.n_rfs for p, m in ls.items()} for v, ls in learners.items()}}
    for backend in ("simulator", "robot"):
        for model in ("analytic", *CH5_VARIANTS):
            run(backend, model)  # warm-up
            best = max(run(backend, model)[0] for _ in range(args.repeat))
            timed_sps, stages = run(backend, model, True)
            out[backend, model] = {"steps_per_s": best, "stages": stages,
                                   "timed_steps_per_s": timed_sps}
    return out


def print_ch5(r: dict, args: argparse.Namespace) -> None:
    rfs = "; ".join(f"{v}: " + ", ".join(f"{p} {'/'.join(map(str, n))}" for p, n in d.items())
                    for v, d in r["_rfs"].items())
    print(f"\nchapter 5: Fig 5.2 loop on iCub's left arm (2 incompatible tasks, projection "
          f"method), {args.learnt_steps} control steps of 10 ms, learning on")
    print(f"  LWPR models after {'/'.join(map(str, args.icub_samples))} samples "
          f"(fingertip/elbow), RFs per output: {rfs}")
    for backend in ("simulator", "robot"):
        base = r[backend, "analytic"]["steps_per_s"]
        for model in ("analytic", *CH5_VARIANTS):
            sps = r[backend, model]["steps_per_s"]
            st = 1.0 / r[backend, model]["timed_steps_per_s"]  # the timed run's own step
            print(f"  {backend:9s} {model:13s} {sps:8.0f} steps/s  ({sps / base:.2f} x the "
                  f"analytic loop); the timed run: {st * 1e6:.0f} µs a step")
            spent = 0.0
            for k, sec in r[backend, model]["stages"].items():
                spent += sec
                print(f"      {k:28s} {sec * 1e6:8.1f} µs  {100 * sec / st:5.1f} %")
            print(f"      {'rest of the step':28s} {(st - spent) * 1e6:8.1f} µs  "
                  f"{100 * (st - spent) / st:5.1f} %")
    budget = 1.0 / CH5_TARGET_ROBOT_LWPR
    for model in CH5_VARIANTS:
        sps = r["robot", model]["steps_per_s"]
        print(f"  target: robot backend with {model} >= {CH5_TARGET_ROBOT_LWPR:.0f} steps/s: "
              f"{'met' if sps >= CH5_TARGET_ROBOT_LWPR else 'NOT met'}")
        # what the target leaves the learners' updates: the step's budget minus the rest of
        # the best run's step (backend, predictions, loop; the updates as the timed run took)
        st = 1.0 / sps
        upd = sum(sec for k, sec in r["robot", model]["stages"].items() if k.endswith("update"))
        left = budget - (st - upd)
        if left <= 0:
            room, need = "nothing", "the step without them already uses up the budget"
        else:
            room = f"{left * 1e6:.0f} µs"
            need = "they fit" if upd <= left else f"{upd / left:.2f}x too slow"
        print(f"      budget {budget * 1e6:.0f} µs a step; the best run's step without the "
              f"updates: {(st - upd) * 1e6:.0f} µs, leaving {room} for the two updates, which "
              f"take {upd * 1e6:.0f} µs in the timed run ({need})")


def per_call(fn, n: int) -> float:
    """Seconds per call of fn over n calls."""
    t0 = time.perf_counter()
    for _ in range(n):
        fn()
    return (time.perf_counter() - t0) / n


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=20000,
                    help="steps of the bare simulator and of the analytic loop")
    ap.add_argument("--learnt-steps", type=int, default=2000,
                    help="steps of each learnt-model loop run")
    ap.add_argument("--bootstrap", type=int, default=50_000,
                    help="random samples the LWPR models are bootstrapped on")
    ap.add_argument("--readings", nargs="*", choices=tuple(READINGS),
                    default=list(READINGS), help="LWPR normalisations to run (none: analytic only)")
    ap.add_argument("--seed", type=int, default=0, help="bootstrap seed")
    ap.add_argument("--repeat", type=int, default=3, help="runs; the best figure of each is shown")
    ap.add_argument("--chapters", nargs="+", type=int, choices=(4, 5, 6), default=[4, 5, 6],
                    help="loops to time: 4 (Algorithm 3, velocity tasks), 5 (iCub, Fig 5.2), "
                         "6 (torques)")
    ap.add_argument("--id-bootstrap", type=int, default=30_000,
                    help="random states the chapter 6 inverse dynamics are bootstrapped on")
    ap.add_argument("--icub-samples", type=int, nargs=2, default=[50_000, 30_000],
                    metavar=("FINGERTIP", "ELBOW"),
                    help="random configurations of the chapter 5 LWPR bootstraps")
    args = ap.parse_args()
    if min(args.steps, args.learnt_steps, args.bootstrap, args.repeat) < 1:
        ap.error("--steps, --learnt-steps, --bootstrap and --repeat must be >= 1")
    arm = thesis_arm()
    analytic = AnalyticArm(arm)
    q0 = np.array([-0.3, 0.6, 0.6])
    load0 = os.getloadavg()
    if 4 not in args.chapters:
        r5 = ch5_loops(args) if 5 in args.chapters else None
        r6 = ch6_loops(args, arm, analytic) if 6 in args.chapters else None
        print(f"best of {args.repeat} runs; load average (1, 5, 15 min) before: "
              f"{load0[0]:.2f} {load0[1]:.2f} {load0[2]:.2f}, after: "
              f"{' '.join(f'{v:.2f}' for v in os.getloadavg())} (2 cores)")
        if r5 is not None:
            print_ch5(r5, args)
        if r6 is not None:
            print_ch6(r6, args)
        return

    # warm-up (numba compilation, caches)
    with PyBulletArm(arm, q0=q0) as sim:
        make_loop(analytic, sim).run(1.0)

    def bare() -> float:
        with PyBulletArm(arm, q0=q0) as sim:
            tau = analytic.inverse_dynamics(q0, np.zeros(3), np.zeros(3))
            t0 = time.perf_counter()
            for _ in range(args.steps):
                sim.step(tau)
                sim.state()
            return args.steps / (time.perf_counter() - t0)

    base = max(bare() for _ in range(args.repeat))
    inlined = 0.0
    for _ in range(args.repeat):
        with PyBulletArm(arm, q0=q0) as sim:
            sps, Q, TAU = inlined_loop(analytic, sim, args.steps)
        inlined = max(inlined, sps)
    ref = timed_loop(arm, analytic, q0, args.steps)[1]
    same = np.array_equal(Q, ref.q) and np.array_equal(TAU, ref.tau)
    # analytic loop: repeat - 1 runs here, the last one below (its end state is the typical
    # state of the stage timings)
    full = max([timed_loop(arm, analytic, q0, args.steps)[0] for _ in range(args.repeat - 1)],
               default=0.0)

    with PyBulletArm(arm, q0=q0) as sim:
        tau = analytic.inverse_dynamics(q0, np.zeros(3), np.zeros(3))
        loop = make_loop(analytic, sim)
        t0 = time.perf_counter()
        loop.run(args.steps * sim.dt)
        full = max(full, args.steps / (time.perf_counter() - t0))

        # where the time goes: each stage of one step, in isolation, at a typical state
        n = 5000
        q, qd = sim.state()
        J1 = analytic.jacobian(q, "ee")
        J2 = analytic.jacobian(q, "wrist")
        nu = np.array([0.1, -0.1])
        ctrl = loop.tasks[0].controller
        ref = loop.tasks[0].goal.reference(np.zeros(2), 0.0)

        def kin() -> None:
            analytic._q_kin = None  # force recomputation, as a new q does
            loop.tasks[0].model.predict(q)
            loop.tasks[1].model.predict(q)

        stages = {
            "simulator step (PyBullet)": per_call(lambda: sim.step(tau), n),
            "read state (q, q̇)": per_call(sim.state, n),
            "read task positions": per_call(lambda: sim.frame_positions(loop.frames), n),
            "task models ξ, J (Pinocchio)": per_call(kin, n),
            "task controllers (Eq. 3.6)": 2 * per_call(lambda: ctrl.command(ref, J1[:, 0]), n),
            "inversion (Eq. 3.7, numba SVD)": per_call(
                lambda: linalg.prioritized(J1, nu, J2, nu, 1e-6, 0.0), n),
            "inverse dynamics (RNEA)": per_call(
                lambda: analytic.inverse_dynamics(q, qd, qd), n),
        }
    learnt = learnt_loops(args, arm, analytic, q0)
    step_time = 1.0 / full
    print(f"best of {args.repeat} runs; load average (1, 5, 15 min) before: "
          f"{load0[0]:.2f} {load0[1]:.2f} {load0[2]:.2f}, after: "
          f"{' '.join(f'{v:.2f}' for v in os.getloadavg())} (2 cores; other jobs slow this)")
    print(f"analytic control loop (Algorithm 3, 2 tasks, PyBullet): {full:10.0f} steps/s")
    print(f"bare PyBullet step + state read (baseline):            {base:10.0f} steps/s")
    print(f"ratio loop / baseline: {full / base:.2f}   (target: loop > 5000 steps/s: "
          f"{'met' if full > TARGETS['analytic'] else 'NOT met'}; issue 13: ratio >= "
          f"{RATIO_TARGET:.2f}: {'met' if full / base >= RATIO_TARGET else 'NOT met'})")
    print(f"hand-inlined loop, the same calls (q, τ of every step "
          f"{'bit-identical' if same else 'DIFFERENT'}): {inlined:10.0f} steps/s, ratio "
          f"{inlined / base:.2f} (the ceiling of the Python loop around these calls)")
    print("\nanalytic loop: where the time goes (each stage timed alone, µs per step and share "
          "of a step):")
    total = 0.0
    for name, sec in stages.items():
        total += sec
        print(f"  {name:34s} {sec * 1e6:7.1f} µs  {100 * sec / step_time:5.1f} %")
    print(f"  {'loop bookkeeping (rest)':34s} {(step_time - total) * 1e6:7.1f} µs  "
          f"{100 * (step_time - total) / step_time:5.1f} %")

    for reading, r in learnt.items():
        sps = r["steps_per_s"]
        st = 1.0 / sps
        rfs = ", ".join(f"{f} {'/'.join(map(str, v))}" for f, v in r["rfs_before"].items())
        rfs_after = ", ".join(f"{f} {'/'.join(map(str, v))}" for f, v in r["rfs_after"].items())
        print(f"\nLWPR loop, {reading} (norm_in {READINGS[reading]:.4g}), learning on, "
              f"{args.learnt_steps} steps: {sps:10.0f} steps/s")
        print(f"  RFs per output (x/y) after the {args.bootstrap}-sample bootstrap: {rfs}; "
              f"after a run: {rfs_after}  (bootstrap of both models "
              f"{r['bootstrap_s']:.1f} s, once, untimed, data apart)")
        print(f"  ratios: {sps / full:.2f} x analytic loop, {sps / base:.2f} x bare PyBullet; "
              f"final task errors {r['errors'][0]:.4f} m (ee), {r['errors'][1]:.4f} m (wrist)")
        print(f"  target: >= {TARGETS[reading]:.0f} steps/s: "
              f"{'met' if sps >= TARGETS[reading] else 'NOT met'}")
        print("  where the time goes (learner calls timed in the loop, µs per step, share):")
        spent = 0.0
        for (f, name), sec in r["stages"].items():
            spent += sec
            print(f"    {f + ' ' + name:32s} {sec * 1e6:7.1f} µs  {100 * sec / st:5.1f} %  "
                  f"({r['calls'][f, name] / args.learnt_steps:.0f} call/step)")
        print(f"    {'rest of the step':32s} {(st - spent) * 1e6:7.1f} µs  "
              f"{100 * (st - spent) / st:5.1f} %  (analytic loop step: {step_time * 1e6:.1f} µs)")
    if 5 in args.chapters:
        print_ch5(ch5_loops(args), args)
    if 6 in args.chapters:
        print_ch6(ch6_loops(args, arm, analytic), args)

if __name__ == "__main__":
    main()
