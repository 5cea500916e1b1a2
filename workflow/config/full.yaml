# Full profile: the thesis's settings. Every value reaches a script through a rule's params:.
profile: full
results_dir: results            # outputs go to <results_dir>/<profile>/
force: false                     # true: run a configuration even when redlearn.budget estimates it over budget_cpu_hours or this machine's memory
budget_cpu_hours: 24             # CPU-hours of jobs (estimated from the full profile's) over which a configuration stops before any job

robot:                          # ARBORIS simplearm (§4.1, Fig 4.1)
  lengths: [0.50, 0.40, 0.20]   # m
  masses: [1.0, 0.8, 0.2]       # kg
  gravity: 9.81                 # m/s², along -y

sim:
  dt: 0.01                      # s, "10 milliseconds in all simulations" (§4.1)

control:
  sv_tol: 1.0e-6                # singular values at or below this are truncated (Eq. 1.28-1.30)
  damping: 0.0                  # > 0 switches to damped least squares (Chiaverini 1997)

ch4:
  models: [analytic, lwpr, lwpr_raw, xcsf, ssgpr]  # kinematic models run in chapter 4 (lwpr*: see lwpr.readings; ssgpr: see ssgpr)
  seeds: [0]                    # seeds of the analytic runs (deterministic: one is enough)
  lwpr:                         # LWPR forward-kinematics models (§3.1.1, §4.2-4.3)
    seeds: [0, 1, 2, 3, 4]      # one bootstrap + control job per seed
    params:                     # Table 4.1; the other LWPR parameters keep the library defaults
      norm_in: 6.283185307179586  # 2π
      init_D: 20.0
      update_D: true
      init_alpha: 10000.0
      w_gen: 0.5
      penalty: 1.0e-6
      meta: false               # Table 4.1 does not list it; the reference case fk3_thesis has it off
    bootstrap_under: 2000       # random samples before §4.3.1 ("we only make bootstrap using 2000 samples")
    bootstrap_combined: 50000   # random samples before §4.3.2-4.3.3: the Fig 4.2 budget
    learn_during_control: true  # the models keep learning from the measured positions
    feedback: measured          # ξ the controllers close the loop on: measured, or the model's ξ̂ (§3.4)
    readings:                   # Table 4.1's norm_in read two ways; each is a model of ch4.models
      lwpr:                     # as printed: q/2π, init_D 20 on the normalised input
        label: as_printed
        params: {norm_in: 6.283185307179586}
      lwpr_raw:                 # init_D 20 acting on raw radians (the reference library then
        label: raw              # grows the thesis's 2000-8000 receptive fields per output)
        params: {norm_in: 1.0}
        tuning_values:          # init_D is 4π² times narrower here than in the as_printed reading
          init_D: [0.125, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 40.0, 80.0]
        trials: 20              # Fig 4.2 trials (ch4.bootstrap.trials: 40 for the printed reading)
  ssgpr:                        # SSGPR forward-kinematics models (not in the thesis): the §4.3 runs of the LWPR readings,
    seeds: [0, 1, 2, 3, 4]      # with ch4.lwpr's bootstrap lengths, learning and feedback; one bootstrap + control job per seed
    params:                     # redlearn.learners.ssgpr.SSGPR keywords (the seed draws the random features: the run's)
      n_features: 300           # D: Ĵ within 0.5 % of J after 2000 samples (200: 1.3 %; bench/bench_ch4_ssgpr.py); an update costs O(D²)
      length_scale: null        # null: ℓ, σ_f and σ_n fitted by the GP marginal likelihood on the warm-up samples
      signal_std: null
      noise_std: null
      forgetting: 1.0           # none: the arm does not change
      encoding: sincos          # each joint enters as (sin q, cos q), periodic as the kinematics
      angle_dims: [0, 1, 2]     # q1, q2, q3 are angles
      warmup: 1000              # random samples buffered for the fit, then learnt (at most ch4.lwpr.bootstrap_under)
      fit_samples: 1000         # the fit's block (O(n³) per L-BFGS step: ~1.5 s per model)
      fit_maxiter: 200
      noise_floor: 1.0e-3       # σ_n >= 10⁻³ σ_f: the positions are exact, the ridge keeps the least squares conditioned
  xcsf:                         # XCSF velocity-kinematics models (§3.1.2, §4.4)
    seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]  # 20 runs
    params:                     # §4.4; the other XCSF parameters keep the Java defaults
      max_pop: 350              # micro-classifiers
      eps0: 0.1
      offset: 0.0               # no offset: the local models are Jacobians
      compaction_start: 100000  # iteration
    reaching:                   # Fig 4.8: online learning while reaching random goals
      iterations: 150000        # one iteration per 10 ms control step
      eval_every: 2500
      n_eval: 1000              # held-out (q, q̇) for the MAE
      kp: 5.0
      precision: 0.01
      goal_timeout: 10.0        # s: a goal not reached by then is replaced (thesis silent)
      exploration_std: 0.05     # rad/s on q̇*: an empty XCSF predicts Ĵ = 0 (thesis silent)
    kp_versatility:             # Fig 4.9: the compacted model, frozen, with several gains
      kps: [2.0, 5.0, 10.0, 20.0]
      duration: 20.0
      precision: 0.01
      goal_timeout: 5.0
      timeout_time_constants: 25.0  # second protocol: timeout max(goal_timeout, this/K_p) s
      stall_window: 1.0         # s: a missed goal is 'slow' if its error fell by more than
      stall_factor: 0.9         # this factor over the last window, else 'stalled'
    under:                      # Fig 4.10: §4.3.1's point-to-point task learnt from scratch
      duration: 40.0
      windows: [[0.0, 4.0], [4.0, 8.0], [12.0, 16.0], [36.0, 40.0]]
      exploration_std: 0.05
    iid:                        # Fig 4.8's learner on i.i.d. random samples (the Java protocol)
      qdot_max: 1.0             # rad/s: q ~ U[0, 2π]³, q̇ ~ U[−qdot_max, qdot_max]³
  compare:                      # §4.5, §7.2.1: LWPR and XCSF on identical data (not in the thesis)
    seeds: [0, 1, 2, 3, 4]      # one job per seed
    n_samples: 50000            # samples of each stream (random bootstrap, online reaching)
    checkpoints: [1000, 2000, 5000, 10000, 20000, 50000]
    n_test: 2000                # held-out random (q, q̇) and held-out reaching steps
    kp: 5.0                     # the reaching stream's controller (exact models)
    precision: 0.01
    goal_timeout: 10.0
    xcsf_sizes: [350, 1000]     # max micro-classifiers: the thesis's, and ≈ LWPR's 2 × 480 RFs
  ablation:                     # §4.3.2-4.3.3 with each reading's models, one change at a time
    seeds: [0, 1, 2, 3, 4]      # one job per (reading, case, setting, seed)
    cases: [full, over]
    bootstraps: [5000, 10000, 20000, 50000, 100000, 200000]   # random samples before control
    variants:                   # at bootstrap_combined samples
      feedback_model: {feedback: model}         # the loop closed on the model's own ξ̂ (§3.4)
      no_learning: {learn: false}               # the bootstrapped models frozen during control
      feedback_model_no_learning: {feedback: model, learn: false}
  bootstrap:                    # Fig 4.2 (§4.2.2): NMSE of Ĵ·q̇ and receptive fields vs samples
    trials: 40                  # one job per trial
    checkpoints: [100, 200, 500, 1000, 2000, 5000, 10000, 20000, 50000]
    coverage_at: 5000           # "a bootstrap phase with 5000 samples is ... sufficient"
    n_test: 2000                # held-out random configurations
    qdot: 1.0                   # rad/s on every joint
  tuning:                       # §4.2.1, Table 4.1: one parameter at a time (Klanke et al. 2008)
    seeds: [0, 1]
    n_samples: 10000            # random bootstrap samples per candidate
    n_test: 2000
    order: [init_D, w_gen, penalty, init_alpha]
    values:                     # wide enough that no choice sits on an edge (a reading's tuning_values replace them)
      init_D: [5.0, 10.0, 20.0, 40.0, 80.0, 160.0, 320.0, 640.0, 1280.0, 2560.0]
      w_gen: [0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 0.9, 0.95, 0.98]
      penalty: [1.0e-10, 1.0e-9, 1.0e-8, 1.0e-7, 1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3]
      init_alpha: [0.001, 0.01, 0.1, 1.0, 10.0, 100.0, 1000.0, 10000.0, 100000.0, 1000000.0]
  under:                        # §4.3.1, Fig 4.3
    kp: 5.0                     # s⁻¹
    duration: 22.0              # s
    start: [0.10, 1.00]         # m, ξ1 initial
    goal: [0.20, 0.50]          # m, ξ1†
    precision: 0.01             # m, the goal switches when reached
    ik_guess: [0.0, 0.6, 0.6]   # rad, initial guess of the IK placing ξ1 at `start`
    windows: [[0.0, 2.0], [2.0, 4.0], [6.0, 8.0], [20.0, 22.0]]   # s, Fig 4.3 (a)-(d)
  full:                         # §4.3.2, Fig 4.4-4.5
    kp: 5.0
    duration: 10.0
    task1_goal: [0.20, 0.50]    # m, end-effector
    task2_goals: [0.10, 0.30]   # m, wrist x, alternately
    precision: 0.01             # m
    initial_distance: 0.65      # m, initial end-effector error (§4.3.2)
    initial_posture: [0.0, 0.6, 0.6]   # rad; q1 is solved so that the error is initial_distance
    settle_time: 1.0            # s, task-1 errors are judged after this
  over:                         # §4.3.3, Fig 4.6-4.7
    kp: 5.0
    duration: 10.0
    task1_goal: [0.20, 0.50]
    task2_goal: [0.45, 0.25]    # m, wrist, incompatible with task 1
    initial_distance: 0.65
    initial_posture: [0.0, 0.6, 0.6]
    settle_time: 1.0

ch5:                            # chapter 5: the left arm of iCub (§5.1-5.4)
  models: [lwpr, xcsf]          # learners of the fingertip and elbow kinematics in chapter 5 (xcsf: not in the thesis)
  lwpr:                         # §5.2; the parameters it does not give keep Table 4.1's
    params:
      norm_in: [105.5, 160.8, 117.0, 111.5]   # the joint ranges, degrees (§5.2)
      init_D: 150.0             # §5.2's tuned value (ch5.init.sweep checks it)
      update_D: true
      init_alpha: 10000.0
      w_gen: 0.2
      penalty: 1.0e-6
      meta: false
  init:                         # §5.2: the init_D sweep and the bootstraps of both models
    seeds: [0, 1, 2]
    readings: [degrees, radians]   # unit of q against norm_in in degrees (the module ch5_init)
    reading: degrees            # the reading of the models the later stages use
    variants:                   # bootstraps run, each a model of the ledger: what it changes in ch5.lwpr.params
      lwpr: {}                  # as the thesis: update_D on after the sweep
      lwpr_fixed_D: {update_D: false}   # the sweep's setting kept (not in the thesis)
    sweep:                      # update_D off, one bootstrap per init_D
      init_D: [25.0, 50.0, 100.0, 150.0, 200.0, 300.0, 400.0]
      n_samples: 20000
    samples: {fingertip: 50000, elbow: 30000}   # the thesis: 5.10^4 and 3.10^4
    checkpoints: [1000, 2000, 5000, 10000, 20000, 30000, 40000, 50000]
    n_test: 2000             # held-out random (q, q̇)
  arm:                          # iCub v1 of example-robot-data, 4 joints, the rest locked
    limits_deg:                 # per joint (shoulder pitch, roll, yaw, elbow): spans = the thesis's norm_in (105.5, 160.8, 117, 111.5)
      - [-95.0, 10.5]
      - [0.0, 160.8]
      - [-37.0, 80.0]
      - [5.5, 117.0]
    locked: []                  # posture of the locked joints, [{joint: name, angle: rad}]; unlisted ones at 0
    points:                     # controlled points: a URDF link and an offset (m) in its frame
      fingertip: {link: l_hand, offset: [0.0625, 0.0, -0.016]}   # task 1: the hand's DH frame, where the KDL chain ends
      elbow: {link: l_elbow_1, offset: [0.0, 0.0, 0.0]}          # task 2: the elbow joint
    tip_radius: 0.005           # m, the fingertip's collision sphere (the contact with the board)
    gravity: 9.81               # m/s², along -z of root_link
  dt: 0.01                      # s, control period (one q̇* per period)
  tasks:                        # §5.3, Fig 5.2: two incompatible tasks, fingertip then elbow
    models: [analytic, lwpr, lwpr_fixed_D, xcsf]   # task models: exact, or the seed's §5.2 LWPR models (a ch5.init variant), refined online
    backends: [simulator, robot]
    seeds: [0, 1, 2]
    goal: [0.0, -0.05, 0.03]    # m, ξ1† = ξ2† (§5.3)
    goal_frame: start_fingertip # root_link axes, origin at the fingertip's start position; root_link: the waist frame (out of reach)
    gains: [3.0, 0.2]           # s⁻¹, K_p11 and K_p22 on the simulator (§5.3)
    robot_gains: [1.5, 0.1]     # s⁻¹, lowered on the robot (the thesis: "have to be lowered"; by how much is not given)
    initial_posture_deg: [-30.0, 30.0, 0.0, 45.0]   # shoulder pitch, roll, yaw, elbow
    settle: 2.0                 # s held still (q̇* = 0) before t = 0: the arm rests in its controllers
    duration: 30.0
    conv_tol: 0.005             # m, task 1 "converged" (the transient is measured after it)
  board:                        # §5.3.1-5.3.2: the board in front of the robot (a contact surface)
    plane_x: -0.28              # m, root_link x where the fingertip's centre touches it (the face is tip_radius further)
    centre_yz: [-0.15, 0.05]    # m, the numpad's 5 and the circle's centre
    size_yz: [0.3, 0.3]         # m
    spacing: 0.05               # m between keys
    friction: 0.3
  numpad:                       # §5.3.1, Fig 5.3-5.4
    models: [analytic, lwpr, lwpr_fixed_D, xcsf]
    backends: [simulator, robot]
    seeds: [0, 1, 2]
    sequence: [1, 5, 9, 3]
    press_tol: [0.01, 0.001, 0.01]   # m along (x0, y0 = depth, z0) (§5.3.1)
    kp: 3.0                     # s⁻¹ on the simulator (§5.3's K_p11)
    robot_kp: 3.0               # s⁻¹ on the robot (the thesis lowers gains only for Fig 5.2)
    initial_posture_deg: [-20.0, 68.0, 54.0, 92.0]   # the fingertip 4 cm off the board, in front of the 5
    settle: 2.0
    duration: 20.0
  circle:                       # §5.3.2, Fig 5.5-5.7
    models: [analytic, lwpr, lwpr_fixed_D, xcsf]
    backends: [simulator, robot]
    seeds: [0, 1, 2]
    radius: 0.05                # m, about the board's centre
    omega: 2.0                  # rad/s (§5.3.2)
    kp: 3.0                     # s⁻¹ (§5.3.2, both backends)
    robot_kp: 3.0
    initial_posture_deg: [-20.0, 68.0, 54.0, 92.0]
    settle: 2.0
    duration: 12.6              # s: the approach and three turns
    score_after: 3.2            # s, scored from the second turn
  xcsf:                         # not in the thesis: XCSF's velocity kinematics of both points (condition q, input q̇, output ν)
    params:                     # §6.1.2's population size for the 4-D condition; the rest as §4.4 (Java defaults)
      max_pop: 1000
      eps0: 0.1
      offset: 0.0
    backends: [simulator]       # the issue: "on items 2-4 in simulation"
  refine:                       # §5.3.1: the simulator-learnt models refined on the robot (numpad runs), tested on the circle
    models: [lwpr, lwpr_fixed_D]
    seeds: [0, 1, 2]
    trials: 5                   # numpad runs on the robot, learning on
  stiffness:                    # not in the thesis (§5.4's argument): the circle on the robot backend, exact kinematics
    gain_scales: [0.25, 0.5, 1.0, 2.0, 4.0]   # × the velocity PID's K_v and K_i (1 = ch5.backends.robot)
    torque_scales: [1.0, 4.0]           # × its torque limits
  vision:                       # §5.4, §7.2.3, Fig 7.1 (issue 29): iCub's eye cameras watch the fingertip on the robot backend (redlearn.experiments.ch5.vision)
    seeds: [0, 1, 2]            # each needs the seed's §5.2 lwpr model (ch5.init.seeds)
    camera: {width: 320, height: 240, focal: 215.5}   # pixels; iCub's cameras (the stereoCalib example: fx 215.5 at 320×240)
    neck: {neck_pitch: -0.69, neck_roll: -0.3, neck_yaw: 0.5}   # rad, the head turned to the board (neck pitch at iCub's -40° limit)
    sensor:
      rate: 30.0                # Hz, frames per second of both eyes
      delay: 0.07               # s from capture to estimate (image processing; 50-100 ms is typical)
      pixel_noise: 0.5          # px, std of each detected centroid
      marker_radius: 0.008      # m, the coloured spheres on the fingertip (red) and the elbow (green)
    filter:
      accel_std: 1.5            # m/s², the constant-velocity filter the models learn from (no model of the arm)
      meas_std: 0.003           # m, the estimate's std at the board (ch5_vision_accuracy: 3.5 mm at 0.3 m, 0.5 px)
      vel_std: 0.2              # m/s, the loop's filter: the error of its prediction ν̂ = Ĵ q̇ (the learnt Jacobian)
    bodies:                     # the robot's body; the analytic model is always ch5.arm's
      exact: {offset_mm: [0.0, 0.0, 0.0], rpy_deg: [0.0, 0.0, 0.0]}
      hand_off: {offset_mm: [4.0, -3.0, 3.0], rpy_deg: [3.0, -3.0, 2.0]}   # the hand on the forearm off by 5.8 mm and 4.7° (the fingertip 7.9 mm from the model's)
    run_bodies: [exact, hand_off]      # the bodies of ch5.vision.bodies the stage runs
    babble:                     # what the cameras see to learn from: random joint goals around the board posture
      posture_deg: [-20.0, 68.0, 54.0, 92.0]
      range_deg: [15.0, 15.0, 20.0, 20.0]
      hold: 1.5                 # s per goal
      gain: 2.0                 # s⁻¹, q̇* = gain (q_goal − q̂), clipped
      max_speed: 0.5            # rad/s
      settle: 1.0               # s at rest first
      duration: 60.0            # s (1,800 frames)
    learn:
      learners: [lwpr, lwpr_refined, xcsf]   # from scratch, the seed's §5.2 model refined, XCSF from scratch
      passes: 10                # each stream fed this many times, in a seeded random order
      test_fraction: 0.2        # the babbling's last 20 % held out
    loop:                       # the numpad and the circle (ch5.numpad, ch5.circle) on the robot backend
      experiments: [numpad, circle]
      configs: [encoders-analytic, vision-analytic, encoders-lwpr, vision-lwpr, encoders-lwpr_vision, vision-lwpr_vision]   # <sensing>-<model>; lwpr_vision: the §5.2 model refined on vision
      snapshot_at: 3.0          # s, the camera frame kept for the figure
    accuracy:                   # the estimate's error against depth and pixel noise
      depths: [0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0]
      pixel_noise: [0.0, 0.5, 1.0, 2.0]
      n_points: 20
      draws: 5
  backends:                     # the joint-level controllers, PyBullet dynamics under gravity for both
    simulator:                  # the thesis's ODE simulator: torque PID tracking q̇*, stiff, gravity compensated
      sim_dt: 0.001             # s, physics and PID rate
      kp: [200.0, 200.0, 100.0, 50.0]   # Nm/rad on q_ref − q (q_ref: the commands integrated)
      kd: [1.5, 1.5, 0.5, 0.5]  # Nm·s/rad on q̇* − q̇
      ki: [0.0, 0.0, 0.0, 0.0]  # Nm/(rad·s) on ∫(q_ref − q)
    robot:                      # the emulated iCub: velocity PID, limited torque, no gravity compensation
      sim_dt: 0.001
      kv: [0.5, 0.5, 0.15, 0.15]        # Nm·s/rad on q̇*_d − q̂̇ (proportional term of the velocity PID)
      ki: [20.0, 20.0, 8.0, 5.0]        # Nm/rad on ∫(q̇*_d − q̂̇) = q_ref − q̂ (its integral term)
      integral_limit: 0.3       # rad, anti-windup bound of q_ref − q̂
      torque_limit: [5.0, 5.0, 2.5, 1.5]  # Nm, the motors' (the largest gravity torques: 3.1, 3.1, 1.2, 0.9)
      latency: 0.005            # s, command delay (multiple of sim_dt)
      encoder_resolution_deg: 0.088   # 12-bit absolute encoders (360/4096)
      velocity_window: 10       # substeps of the encoder difference giving q̂̇
      joint_damping: 0.0        # Nm·s/rad, viscous friction of the joints

ch6:                            # chapter 6: learnt inverse dynamics (§6.1-6.2), the chapter 4 arm
  # inverse dynamics run in chapter 6: the exact RNEA (baseline), LWPR (Table 6.1 as printed), XCSF, and the
  # readings of ch6.readings below (each a model of the ledger)
  models: [analytic, lwpr, xcsf, ssgpr, semiparametric, semiparametric_all, lwpr_arboris, lwpr_impedance,
           lwpr_excite, lwpr_wgen, lwpr_fresh, lwpr_long, lwpr_desired, lwpr_kv, lwpr_2300]
  learners:                     # the learners beside LWPR and XCSF (issue 26), in every stage
    ssgpr:                      # I-SSGPR (Gijsberts & Metta 2013): 500 random features, the scales fitted on its warm-up
      params:                   # SSGPR's defaults spelled out (null scales: fitted by the marginal likelihood on the warm-up)
        {n_features: 500, length_scale: null, signal_std: null, noise_std: null, forgetting: 1.0, encoding: raw,
         angle_dims: null, warmup: 1000, fit_samples: 1000, fit_maxiter: 200, noise_floor: 1.0e-3}
      online_params: {warmup: 10000}  # Fig 6.5-6.6, from scratch while reaching: the scales fitted on 100 s of reaching, not 10 s
      id_bootstrap: {trials: 5, eval_every: 500}  # Fig 6.1 beside LWPR: fewer trials and checkpoints (an update costs D²)
    semiparametric:             # the rigid-body regressor with RLS on its inertial parameters + an SSGPR of the residual
      params:                   # the residual of q alone (sin, cos): it cannot change Â = ∂τ̂/∂q̈; its SSGPR has given scales (no warm-up)
        {prior_std: 100.0, forgetting: 1.0, residual_inputs: q, residual_start: 500, residual_std: 10.0,
         residual_params: {n_features: 200, length_scale: 1.0, signal_std: 1.0, noise_std: 0.1, forgetting: 1.0}}
      online_params: {}
      id_bootstrap: {trials: 5, eval_every: 500}
  readings:                     # readings of the thesis's setup (redlearn.experiments.ch6_readings), run when in models
    ssgpr: {label: "SSGPR, raw inputs (defaults)", learner: ssgpr}
    semiparametric: {label: "rigid body + RLS, SSGPR residual of q", learner: semiparametric}
    semiparametric_all: {label: "rigid body + RLS, SSGPR residual of (q, q̇, q̈)", learner: semiparametric,
                         id_params: {residual_inputs: all}}
    lwpr_arboris: {seeds: [0, 1, 2], label: "ARBORIS's integration (Eq. 4.1), Z = 0", integration: arboris}
    lwpr_impedance: {seeds: [0, 1, 2], label: "ARBORIS, the controller's impedance Z = -K_v Â", integration: arboris, impedance: true}
    lwpr_excite: {seeds: [0, 1, 2], label: "q̈ excited during the refinement (σ 20 rad/s²)", refine: {excitation: 20.0}}
    lwpr_wgen: {seeds: [0, 1, 2], label: "new fields where the nearest is below w 0.9 during the refinement", refine: {w_gen: 0.9}}
    lwpr_fresh: {seeds: [0, 1, 2], label: "a fresh model (no random bootstrap) refined along the path", refine: {fresh: true}}
    lwpr_long: {seeds: [0, 1, 2], label: "a longer refinement (up to 32 movements)", refine: {movements: [0, 8, 16, 32]}}
    lwpr_desired: {seeds: [0, 1, 2], label: "learns the desired q̈* instead of the measured q̈", learn_target: desired}
    lwpr_kv: {seeds: [0, 1, 2], label: "K_v = 20 s⁻¹ instead of 1/dt", velocity_gain: 20.0}
    lwpr_2300: {seeds: [0, 1, 2], label: "Fig 6.1's 2,300 fields (init_D 0.4)", id_params: {init_D: 0.4}}
  stability_every: 5            # the stability monitor records one command in 5 along every task and perturbation run
  id_bootstrap:                 # Fig 6.1 (§6.1.1, Table 6.1): LWPR ID from i.i.d. random states
    trials: 10                  # one job per trial
    params:                     # Table 6.1; the other LWPR parameters keep the library defaults
      norm_in: [6.283185307179586, 10.0, 200.0]  # per joint kind (q, q̇, q̈), the same on every joint
      init_D: 0.1
      update_D: true
      init_alpha: 10000.0
      w_gen: 0.5
      penalty: 1.0e-6
    n_samples: 30000            # the horizon of Fig 6.1 ("stabilized ... after 3.10^4 training samples")
    eval_every: 50              # "Every 50 samples"
    n_test: 1000                # n_p, held-out random states
    qd_max: 10.0                # rad/s, q̇ ~ U[-qd_max, qd_max]
    qdd_max: 200.0              # rad/s², q̈ ~ U[-qdd_max, qdd_max]
    stability_window: 10000     # samples: the final level is the mean over the last window, its
                                # change is against the window before (thesis silent)
  tasks:                        # Fig 6.2-6.4 (§6.1.1, Algorithm 5): two compatible tasks, analytic kinematics
    seeds: [0, 1, 2, 3, 4]      # one job per seed (the seed of the LWPR ID's random bootstrap)
    bootstrap_samples: 30000    # random states of the ID's bootstrap (Fig 6.1's protocol and parameters)
    ee_goal: [0.00, 0.50]       # m, ξ1†
    wrist_goals: [-0.15, 0.15]  # m, wrist x alternately; the arm starts at the last one
    precision: 0.001            # m, task 2's goal switches when within it
    kp1: 40.0                   # s⁻¹
    kp2: 0.5                    # s⁻¹
    start_guess: [0.0, 0.6, 0.6]  # rad, IK guess of the start posture (thesis silent)
    duration: 40.0              # s of each test run (thesis silent)
    settle_time: 1.0            # s, errors judged after it
    refine_init_D: 5.0          # init_D of the fields created while refining (§6.1.1)
    refine_movements: [0, 1, 2, 4, 8]  # wrist movements refined along before each test
    refine_timeout: 300.0       # s, longest refinement run
    accuracy_ratio: 1.5         # "as accurately as with the analytical model": within 1.5x its largest error
    error_bound: 0.015          # m, Fig 6.4's "errors, inferior to 0.015m": the readings' table and figures count seeds under it
    lost_error: 0.15            # m, a test has lost the arm once its end-effector error passes this (the stability figures)
    velocity_gain: null         # s⁻¹, q̈* = K_v (q̇* − q̇); null = 1/dt as Algorithms 5-6
    kinematics_readings: [lwpr, lwpr_raw]  # the learnt-kinematics condition: chapter 4's LWPR models of each reading
    kinematics_samples: 50000    # ... after this many random samples (one of chapter 4's bootstrap lengths; thesis silent)
    strobe_every: 0.5           # s between two drawn postures of Fig 6.3
    strobe_duration: 10.0       # s of Fig 6.3
  xcsf_id:                      # Fig 6.5 (§6.1.2, Eq. 6.2): XCSF learns the ID while reaching random goals
    seeds: [0, 1, 2, 3, 4]      # one run (job) per seed
    params:                     # §6.1.2; the other XCSF parameters keep the Java defaults
      max_pop: 1000             # micro-classifiers
      min_stretch: 0.25         # "minimum size of the classifiers at creation ... 0.250 in each dimension"
      compaction_type: 0        # "there is no compaction"
      closest_match: true       # "the closest classifier matching is always activated"
    iterations: 50000           # control steps, one update each (thesis silent)
    eval_every: 1000            # steps between two points of the curve
    stability_window: 10000     # steps: the last window's MAE and macro growth
    kp: 5.0                     # s⁻¹, the §4.4 random reaching
    precision: 0.01             # m
    goal_timeout: 10.0          # s
    qd_max: 10.0                # rad/s: z's velocity range (LWPR's norm_in); faster states are not learnt
  xcsf_p2p:                     # Fig 6.6 (§6.1.2, Eq. 6.3): point to point with XCSF's torques, analytic kinematics
    start: [0.10, 1.00]         # m, ξ1 initial (the §4.3.1 targets)
    goal: [0.20, 0.50]          # m
    precision: 0.01             # m
    kp: 5.0                     # s⁻¹
    duration: 80.0              # s, Fig 6.6 shows 0-80 s
    windows: [[0.0, 4.0], [24.0, 28.0], [52.0, 56.0], [76.0, 80.0]]   # s, Fig 6.6 (a)-(d)
    ik_guess: [0.0, 0.6, 0.6]   # rad, initial guess of the IK placing ξ1 at `start`
    learn: true                 # the XCSF keeps learning (Eq. 6.2) while it controls
    velocity_gain: null         # s⁻¹, q̈* = K_v (q̇* − q̇); null = 1/dt as printed
  perturbation:                 # Fig 6.7-6.8 (§6.2, Algorithm 6): the 2-DOF arm under an unknown force
    seeds: [0, 1, 2, 3, 4]      # one job per learner and seed (the seed of the random bootstrap)
    learners: [lwpr, lwpr_task, xcsf]  # lwpr: the thesis's; lwpr_task: bootstrapped on the task's region; xcsf: §6.2.2's "not presented"
    task_reading:               # lwpr_task's bootstrap (not in the thesis: the reading under which the learnt ID controls the arm)
      q_margin: 0.5             # rad around the joint box of the segment between the goals
      ik_points: 9              # IK points along that segment
      qd_max: 2.0               # rad/s (Fig 6.1: 10)
      qdd_max: 20.0             # rad/s² (Fig 6.1: 200)
      init_D: 5.0               # of the fields created during control (§6.1.1's refinement value)
    bootstrap_samples: 30000     # random states without the force (Fig 6.1's protocol and ranges)
    lwpr:                       # LWPR parameters changed from Fig 6.1's (Table 6.1)
      w_prune: 0.9              # §6.2.1: "we have change the parameter w_prune to 0.9"
    ssgpr: {forgetting: 0.998}  # SSGPR over ch6.learners.ssgpr.params: a memory of ~5 s, as w_prune makes LWPR "more sensitive to newer input"
    semiparametric: {residual_params: {forgetting: 0.995}}  # the residual forgets (~2 s); the rigid-body part does not
    goals_x: [-0.40, 0.40]      # m, the end-effector's goals along x, in turn; the arm starts at the first
    height: 0.50                # m, the goals' y (thesis silent)
    ik_guess: [-0.3, 0.8]       # rad, guess of the start posture's IK (elbow side; thesis silent)
    precision: 0.05             # m, goal switch
    kp: 2.0                     # s⁻¹
    force: 30.0                 # N, magnitude of the vertical force at the tip (§6.2.1)
    force_direction: down       # its sense along y (thesis silent)
    force_application: joint_torque  # joint_torque: τ^perturb = Jᵀf (ARBORIS, as the thesis); pybullet: applyExternalForce
    adapt_duration: 60.0         # s under the force; it is removed at the next goal switch after it
    switch_timeout: 20.0        # s: the longest wait for that switch
    after_duration: 60.0         # s of after-effects (Fig 6.8)
    reaches_shown: 5            # "the five different curves in Figure 6.7"
    straight_tol: 0.01          # m: a reach is straight within it (about 3x the analytic ID's deviation without force)
    lost_deviation: 0.6         # m: a reach further than this from the goals' height has lost the arm (the exact ID sags 0.46 m under the force)
    velocity_gain: null         # s⁻¹, q̈* = K_v (q̇* − q̇); null = 1/dt as Algorithm 6
  joint:                        # §6.3's future work: kinematics and dynamics learnt at once or one after the other
    seeds: [0, 1, 2, 3, 4]      # one job per seed (both schedules, the same bootstraps)
    reading: lwpr_raw           # Table 4.1's reading of the kinematics (one of ch4.lwpr.readings)
    kin_samples: 5000             # random configurations of the kinematics' short bootstrap
    id_samples: 5000              # random states of the inverse dynamics' short bootstrap (Fig 6.1's ranges)
    kin_time: 20.0               # s, sequential: the kinematics learns with the analytic ID driving
    id_time: 20.0                # s, sequential: then the ID learns along the task, the analytic ID driving
    duration: 20.0                # s, then both learnt models drive; the last duration s of both schedules are scored

ch7:                            # beyond the thesis (issue 28, §7.2.2): iCub's upper body; `snakemake ch7`
  dofs: [4, 7, 10, 17, 20]      # joints of the bodies run (4: ch5's arm, 7: + wrist, 10: torso + left arm, 17: + right arm, 20: + neck and gaze)
  runs:                         # (learner, exploration) pairs, each run for every body and seed
    - {learner: lwpr, exploration: random}
    - {learner: lwpr_composed, exploration: random}
    - {learner: lwpr_composed, exploration: babbling}
    - {learner: lwpr_composed, exploration: progress}
    - {learner: xcsf, exploration: random}
    - {learner: ssgpr, exploration: random}
  seeds: [0, 1, 2]
  budgets: [1000, 3000, 10000, 30000]   # samples at which the models are tested
  n_goals: 50                   # held-out goal pairs per test
  n_jacobian: 100               # held-out configurations of the Jacobian error
  test_seed: 1000
  collision_radius: 0.03        # m, of each arm's capsules: the arms touch where their axes come within 2 radii (counted, not avoided)
  lwpr:
    params: {init_D: 2.0, update_D: true, init_alpha: 10000.0, w_gen: 0.2, penalty: 1.0e-6, meta: false}
  xcsf:
    params: {max_pop: 2000, eps0: 0.1, offset: 0.0}   # offset 0 as chapter 5's (ν = J q̇ has no constant term)
  ssgpr:
    params: {n_features: 600, length_scale: null, signal_std: null, noise_std: null, forgetting: 1.0, warmup: 1000, fit_samples: 1000, fit_maxiter: 200, noise_floor: 1.0e-3}   # the sincos encoding of every joint is the model's; D = 600: Ĵ's error 0.22 after 10,000 samples at 10 joints (300: 0.36), an update O(D²)
  reach: {gain: 5.0, posture_gain: 0.5, dt: 0.01, duration: 3.0, max_speed: 2.0}
  babbling: {steps_per_goal: 25, dt: 0.02, gain: 5.0, noise: 0.3, max_speed: 2.0, p_home: 0.1}
  criterion: {column: median_error_m, op: "<=", threshold: 0.01}   # the issue's: median error <= 1 cm
  ledger_dof: 17                # the body whose runs the ledger's ch7 rows read (the issue's: torso and both arms)
  board:                        # chapter 5's numpad and circle (its ch5.board, ch5.numpad, ch5.circle) on the bigger bodies, learnt models
    runs:                       # (learner, exploration) pairs, each learnt to the largest budget as in its scaling run
      - {learner: lwpr, exploration: random}
      - {learner: lwpr_composed, exploration: random}
      - {learner: xcsf, exploration: random}
      - {learner: ssgpr, exploration: random}
    numpad_dof: 17              # the left hand presses the keys while the right hand holds its start
    circle_dof: 10              # the left hand draws the circle, the torso free
    loop: {dt: 0.01, max_speed: 2.0, posture_gain: 0.5}
  backends:                     # §2 on PyBullet (redlearn.experiments.ch7.backends): the experiments on the simulator and robot backends, the models learnt as in the scaling run
    runs:                       # (learner, exploration) pairs, and the analytic baseline
      - {learner: lwpr_composed, exploration: random}
      - {learner: ssgpr, exploration: random}
    seeds: [0, 1, 2]
    experiments:                # experiment: {backend: bodies (joints)}; the robot at 10 joints (the issue's)
      reach: {simulator: [17], robot: [10]}
      numpad: {simulator: [17], robot: [10]}
      circle: {simulator: [10], robot: [10]}
    n_goals: 50                 # held-out goal pairs of the reach (the scaling test's first ones)
    simulator:                  # PyBullet's implicit position motors on (q_ref, q̇*): chapter 5's explicit torque PID cannot be stiff on these bodies (docs/ch7.md)
      sim_dt: 0.001
      settle: 0.0               # s held still before each experiment: the motors hold the start (1 mrad under gravity)
      solver_iterations: 10     # PyBullet's constraint solver (motors, contacts); its default 50 moves the reach by 1e-6 m at 2x the cost
      position_gain: {torso: [1.0, 1.0, 1.0], arm: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0], neck: [1.0, 1.0, 1.0]}   # PyBullet's (dimensionless)
      velocity_gain: {torso: [1.0, 1.0, 1.0], arm: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0], neck: [1.0, 1.0, 1.0]}
      torque_limit: {torso: [100.0, 100.0, 100.0], arm: [20.0, 20.0, 20.0, 20.0, 20.0, 20.0, 20.0], neck: [10.0, 10.0, 10.0]}   # Nm: stiff, as a simulator
    robot:                      # chapter 5's encoders and latency, velocity motors of limited torque asked for q̇*_d + K_pos (q_ref − q̂), no model
      sim_dt: 0.001
      settle: 0.5               # s held still before each experiment: the robot sags into its controllers (~0.2 s)
      solver_iterations: 10
      k_pos: {torso: [20.0, 20.0, 20.0], arm: [20.0, 20.0, 20.0, 20.0, 20.0, 20.0, 20.0], neck: [20.0, 20.0, 20.0]}   # 1/s
      integral_limit: 0.3       # rad, anti-windup bound of q_ref − q̂
      torque_limit: {torso: [40.0, 30.0, 15.0], arm: [5.0, 5.0, 2.5, 1.5, 0.5, 0.5, 0.5], neck: [3.0, 3.0, 1.0]}   # Nm (the largest gravity torques: torso 19, 11, 5; arm 3.1, 3.1, 1.1, 0.9, 0.15 at the wrist; neck 1.5, 1.4, 0.2)
      latency: 0.005            # s, command delay (chapter 5's)
      encoder_resolution_deg: 0.088   # chapter 5's 12-bit encoders
      velocity_window: 10       # substeps of the encoder difference giving q̂̇
      joint_damping: 0.0
