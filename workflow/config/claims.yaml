# The claims ledger: quantitative statements of the thesis and how this replication tests them.
#
# Each claim:
#   id              unique name
#   chapter, section, figure   where the thesis makes it
#   statement       short quote from the thesis (without quotation marks)
#   thesis_value    the thesis's number; or, for a qualitative statement the criterion turns
#                   into a test, a short text; or null where it only shows a curve
#   unit            unit of the metric ("1" = dimensionless)
#   metric          metric id template; {model} is replaced by each of `models`
#   criterion       {op: "<=" | ">=" | "<" | ">" | "abs<=", value: x} or {op: between, low: a, high: b}
#   criterion_text  the criterion in words
#   models          models the claim is evaluated for (one ledger row each)
#   must_hold       models for which `redlearn check` (CI) requires verdict `reproduced`
#   note            how the thesis's words were turned into a number, caveats
#
# The thesis ran the §4.3 experiments with models learnt by LWPR; the `analytic` rows use the
# exact Jacobians and are the baseline the learnt models are compared with. Only the analytic
# rows must hold in CI: a learnt-model claim that fails is reported as not reproduced.

- id: ch4.under.reach_precision
  chapter: 4
  section: "4.3.1"
  figure: "Fig 4.3"
  statement: >-
    the precision requirements (errors smaller than 0.01m) in terms of target reaching are met
  thesis_value: 0.01
  unit: m
  metric: "ch4.under.{model}.reach_err_max"
  criterion: {op: "<=", value: 0.01}
  criterion_text: largest end-effector error at the instants a goal is declared reached
  models: [analytic, lwpr, lwpr_raw, ssgpr, xcsf]
  must_hold: [analytic]
  note: >-
    A goal is declared reached when the error falls under the precision, so the bound itself
    holds by construction of the switching rule; what the claim tests is that reaches complete
    (no completed reach gives NaN, which fails) and that the error recorded at each switch,
    sampled every dt, respects it.

- id: ch4.under.straightness_final
  chapter: 4
  section: "4.3.1"
  figure: "Fig 4.3d"
  statement: >-
    After 20s (see Figure 4.3(d)), the precision is improved and the trajectory of the robot
    trajectory is almost linear as one would expect when using a resolved motion rate
    controller.
  thesis_value: 1.0
  unit: "1"
  metric: "ch4.under.{model}.straightness_final"
  criterion: {op: "<=", value: 1.05}
  criterion_text: path length over straight distance of the last completed reach (1 = a line)
  models: [analytic, lwpr, lwpr_raw, ssgpr, xcsf]
  must_hold: [analytic]
  note: >-
    The thesis does not quantify "almost linear"; a path at most 5 % longer than the straight
    segment is our reading.

- id: ch4.full.task1_err_after_1s.projection
  chapter: 4
  section: "4.3.2"
  figure: "Fig 4.5"
  statement: >-
    After 1s, the required precision is obtained and errors are due to the cyclic change of
    reference point for the second task.
  thesis_value: 0.01
  unit: m
  metric: "ch4.full.{model}.projection.task1_err_after_1s"
  criterion: {op: "<=", value: 0.01}
  criterion_text: largest end-effector (task 1) error after 1 s, projection method
  models: [analytic, lwpr, lwpr_raw, ssgpr]
  must_hold: [analytic]
  note: >-
    Projection method [Nakamura 1990], Eq. 3.7. The initial error is 0.65 m; errors are judged
    after settle_time (1 s) as in the thesis's reading of Fig 4.5.
    For the LWPR readings, results/<profile>/ch4/lwpr_readings/ablation.md judges this claim
    for every bootstrap length, feedback and learning setting.

- id: ch4.full.task1_err_after_1s.extended
  chapter: 4
  section: "4.3.2"
  figure: "Fig 4.5"
  statement: >-
    In the fully constrained case, the precision requirements (0.01m) are also met for both
    tasks
  thesis_value: 0.01
  unit: m
  metric: "ch4.full.{model}.extended.task1_err_after_1s"
  criterion: {op: "<=", value: 0.01}
  criterion_text: largest end-effector (task 1) error after 1 s, extended Jacobian method
  models: [analytic, lwpr, lwpr_raw, ssgpr]
  must_hold: [analytic]
  note: >-
    Extended Jacobian [Baillieul 1985], Eq. 3.8 and 4.2.
    For the LWPR readings, results/<profile>/ch4/lwpr_readings/ablation.md judges this claim
    for every bootstrap length, feedback and learning setting.

- id: ch4.full.methods_agree
  chapter: 4
  section: "4.3.2"
  figure: "Fig 4.5"
  statement: >-
    there is no major difference in the precision obtained when controlling redundancy using
    an extended Jacobian matrix or using the projector approach
  thesis_value: 0.0
  unit: m
  metric: "ch4.full.{model}.methods_err_diff"
  criterion: {op: "<=", value: 0.001}
  criterion_text: "|difference| of the two methods' largest task-1 errors after 1 s"
  models: [analytic, lwpr, lwpr_raw, ssgpr]
  must_hold: [analytic]
  note: >-
    "No major difference" is not quantified; a difference of at most 10 % of the 0.01 m
    precision is our reading.

- id: ch4.over.task1_err_after_1s
  chapter: 4
  section: "4.3.3"
  figure: "Fig 4.7"
  statement: >-
    The controller maintains the distance between the end-effector point ξ1 and the desired
    reference point ξ1† under 0.01m.
  thesis_value: 0.01
  unit: m
  metric: "ch4.over.{model}.task1_err_after_1s"
  criterion: {op: "<=", value: 0.01}
  criterion_text: largest end-effector (task 1) error after 1 s, projection method
  models: [analytic, lwpr, lwpr_raw, ssgpr]
  must_hold: [analytic]
  note: >-
    Only the projection method is run in the over-constrained case, as in the thesis (the
    extended Jacobian would need the same projection, Eq. 4.3).
    For the LWPR readings, results/<profile>/ch4/lwpr_readings/ablation.md judges this claim
    for every bootstrap length, feedback and learning setting.

- id: ch4.over.task2_err_vs_optimum
  chapter: 4
  section: "4.3.3"
  figure: "Fig 4.6, 4.7"
  statement: >-
    the second task is partially achieved as expected from the chosen redundancy resolution
    scheme. It is achieved with the minimum possible error and without inducing any
    disturbance on the first task
  thesis_value: 0.0
  unit: m
  metric: "ch4.over.{model}.task2_gap_to_optimum"
  criterion: {op: "abs<=", value: 0.001}
  criterion_text: final wrist (task 2) error minus the smallest error possible with ξ1 on ξ1†
  models: [analytic, lwpr, lwpr_raw, ssgpr]
  must_hold: [analytic]
  note: >-
    The optimum is the geometric minimum of the wrist-to-goal distance over the postures that
    keep the end-effector on ξ1†; the thesis gives no number, only "the minimum possible
    error". A gap of at most 0.001 m (10 % of the precision) either way is our reading.
    For the LWPR readings, results/<profile>/ch4/lwpr_readings/ablation.md judges this claim
    for every bootstrap length, feedback and learning setting.

- id: ch4.under.adapts_during_control
  chapter: 4
  section: "4.3.1"
  figure: "Fig 4.3"
  statement: >-
    It can be noticed that the learnt model is still adapting during the control phase. Also,
    the precision requirements (errors smaller than 0.01m) in terms of target reaching are met.
  thesis_value: "the trajectories straighten while the model adapts"
  unit: m
  metric: "ch4.under.{model}.deviation_improvement"
  criterion: {op: ">", value: 0.0}
  criterion_text: >-
    largest distance of the end-effector path from the straight segment, over the first two
    reaches, minus that over the last two: > 0 when the reaches straighten while the model
    learns
  models: [lwpr, lwpr_raw, ssgpr, xcsf]
  must_hold: []
  note: >-
    The model is bootstrapped on 2000 random samples only, as in the thesis, and keeps learning
    from the measured end-effector positions during control. The thesis shows the straightening
    in Fig 4.3 without a number; that the precision is met is the ch4.under.reach_precision row.
    The path-length ratio (straightness) barely sees a bow of a few centimetres, hence the
    deviation from the straight segment here; both are in metrics.json.

- id: ch4.bootstrap.rfs_per_output_final
  chapter: 4
  section: "4.2.2"
  figure: "Fig 4.2"
  statement: >-
    At the end of each experiment, the number of receptive fields varies between 2000 and 8000
    for each output depending on the duration of the bootstrap stage.
  thesis_value: 2000
  unit: "1"
  metric: "ch4.bootstrap.{model}.rfs_per_output_final"
  criterion: {op: between, low: 2000, high: 8000}
  criterion_text: receptive fields per output model after the whole random bootstrap
  models: [lwpr, lwpr_raw]
  must_hold: []
  note: >-
    Two readings of Table 4.1. As printed (lwpr, norm_in 2π) the reference LWPR library itself
    grows about 480 receptive fields per output at 50,000 samples (tests/reference/lwpr/
    SPEC.md, "Behaviour worth knowing"), so the thesis's 2000-8000 cannot come from these
    parameters on this bootstrap. With norm_in 1 (lwpr_raw: init_D 20 acting on raw radians)
    the reference library grows 2,926 / 4,148 / 5,451 / 7,306 per output at 5k / 10k / 20k /
    50k samples (one seed, measured for issue 10; its fk3_raw vectors, which this project
    matches, give 2,936 at 5k): the thesis's range "depending on the duration of the bootstrap
    stage", which favours the raw reading. This project's LWPR, full profile: 474 ± 9 (as
    printed, 40 trials) and 2,916 / 4,159 / 5,457 / 7,280 ± 24 (raw, 20 trials) at 5k / 10k /
    20k / 50k. The thesis_value column holds the lower end of the range.

- id: ch4.bootstrap.coverage_5000
  chapter: 4
  section: "4.2.2"
  figure: "Fig 4.2"
  statement: >-
    A bootstrap phase with 5000 samples is, in this case, sufficient for LWPR to cover roughly
    the joint space, having an output, even bad, in each configurations, and to predict a
    Jacobian matrix.
  thesis_value: 1.0
  unit: "1"
  metric: "ch4.bootstrap.{model}.coverage_5000"
  criterion: {op: ">=", value: 0.99}
  criterion_text: >-
    fraction of held-out random configurations where the model, after 5000 samples, has at
    least one trustworthy receptive field active (an output and a Jacobian)
  models: [lwpr, lwpr_raw]
  must_hold: []
  note: '"Roughly" is read as at least 99 % of the joint space.'

- id: ch4.bootstrap.nmse_vel_final
  chapter: 4
  section: "4.2.2"
  figure: "Fig 4.2"
  statement: the NMSE of the predicted velocity decreases during the random bootstrap
  thesis_value: null
  unit: "1"
  metric: "ch4.bootstrap.{model}.nmse_vel_final"
  criterion: {op: "<", value: 1.0}
  criterion_text: NMSE of Ĵ(q)·q̇ on held-out configurations after the whole bootstrap
  models: [lwpr, lwpr_raw]
  must_hold: []
  note: >-
    The thesis shows the curve only. The reference library reaches a velocity NMSE of about
    0.13-0.14 at 50,000 samples with Table 4.1 as printed (SPEC.md), and 0.061 / 0.030 / 0.012
    / 0.0046 at 5k / 10k / 20k / 50k with norm_in 1 (the lwpr_raw reading, issue 10).

- id: ch4.tuning.table_4_1
  chapter: 4
  section: "4.2.1"
  figure: "Table 4.1"
  statement: >-
    Each parameter is successively tuned experimentally from a set of random data obtained from
    the system. [...] all parameters are grouped in Table 4.1.
  thesis_value: 1.0
  unit: "1"
  metric: "ch4.tuning.{model}.table_4_1_nmse_ratio"
  criterion: {op: "<=", value: 1.1}
  criterion_text: >-
    velocity NMSE with the Table 4.1 values over that with the values our sweep selects, on
    the same random data: at most 1.1 if Table 4.1 is (near) optimal
  models: [lwpr, lwpr_raw]
  must_hold: []
  note: >-
    The sweep follows §4.2.1 (init_D with update_D off, then w_gen, penalty, init_alpha) on the
    candidate grids of the profile, for each reading; which values it picks is in
    <reading>/tuning/table4_1.csv and the metrics ch4.tuning.<reading>.selected.*,
    params_matching_table_4_1 and choices_on_grid_edge (a choice on a grid's edge is no
    optimum). With update_D off the two readings differ only by init_D's unit: init_D d with
    norm_in 2π acts as d/4π² with norm_in 1, so the printed init_D 20 is 0.51 in raw units and
    the raw reading's 20 is 790 in printed units.

- id: ch4.xcsf.mae_after_compaction
  chapter: 4
  section: "4.4"
  figure: "Fig 4.8"
  statement: >-
    Nevertheless, one can see that after compaction, the prediction error gets very low.
  thesis_value: "the prediction error gets very low after compaction"
  unit: "1"
  metric: "ch4.xcsf_reaching.{model}.mae_ratio_after_before_compaction"
  criterion: {op: "<=", value: 0.5}
  criterion_text: >-
    MAE of the predicted x-velocity at the last iteration over that at the start of
    compaction: at most 0.5 if the error "gets very low"
  models: [xcsf]
  must_hold: []
  note: >-
    "Very low" is read as at least halved by compaction. The Java XCSF itself, run on the
    random-sample version of this setting, goes from 0.190 to 0.186 m/s (a ratio of 0.98) with
    350 classifiers (tests/reference/xcsf/SPEC.md); the absolute MAE is in metrics.json
    (ch4.xcsf_reaching.xcsf.mae_x_final).

- id: ch4.xcsf.mae_after_compaction_iid
  chapter: 4
  section: "4.4"
  figure: "Fig 4.8"
  statement: >-
    Nevertheless, one can see that after compaction, the prediction error gets very low.
  thesis_value: "the prediction error gets very low after compaction"
  unit: "1"
  metric: "ch4.xcsf_iid.{model}.mae_ratio_after_before_compaction"
  criterion: {op: "<=", value: 0.5}
  criterion_text: >-
    the ch4.xcsf.mae_after_compaction ratio for our XCSF with the Fig 4.8 settings (iterations,
    compaction start, held-out set) trained on i.i.d. random samples instead of the reaching
    stream
  models: [xcsf]
  must_hold: []
  note: >-
    Separates the stream from the learner: the Java XCSF on i.i.d. samples gives 0.98
    (tests/reference/xcsf/SPEC.md); ours on i.i.d. samples is this row, ours on the
    reaching stream is ch4.xcsf.mae_after_compaction. Full profile, 20 seeds: MAE 0.194 ->
    0.184 m/s (ratio 0.956 ± 0.077) and 327 -> 17.7 macro-classifiers, as the Java's 0.190 ->
    0.186 and 327 -> 16.8; on the reaching stream the ratio is 0.88 ± 0.06 (0.278 -> 0.243 m/s). Neither
    stream makes compaction lower the error much: with 350 classifiers the learner, ours and
    the Java, stays near 0.19 m/s (0.25 m/s for a zero prediction).

- id: ch4.xcsf.macro_drop_at_compaction
  chapter: 4
  section: "4.4"
  figure: "Fig 4.8"
  statement: >-
    Once the maximum number of micro-classifiers is reached, the number of macro-classifiers
    drastically decreases during the compaction stage.
  thesis_value: "the macro-classifiers drastically decrease during compaction"
  unit: "1"
  metric: "ch4.xcsf_reaching.{model}.macro_ratio_after_before_compaction"
  criterion: {op: "<=", value: 0.5}
  criterion_text: macro-classifiers at the last iteration over those at the start of compaction
  models: [xcsf]
  must_hold: []
  note: >-
    "Drastically" is read as at least halved. The Java XCSF goes from 327 to 16.8 (SPEC.md).

- id: ch4.xcsf.no_bootstrap_needed
  chapter: 4
  section: "4.4"
  figure: "Fig 4.8"
  statement: >-
    In contrast with LWPR, XCSF does not require a random bootstrap stage for convergence.
  thesis_value: "no bootstrap: the arm reaches its goals while XCSF learns from scratch"
  unit: "1"
  metric: "ch4.xcsf_reaching.{model}.goal_success_rate"
  criterion: {op: ">=", value: 0.9}
  criterion_text: >-
    fraction of the random goals reached within 0.01 m (before their timeout) over the whole
    online run that starts from an empty population
  models: [xcsf]
  must_hold: []
  note: >-
    An empty XCSF predicts a zero Jacobian, so q̇* = 0 and the arm would never move to produce
    data: a small seeded exploration noise on q̇* (config ch4.xcsf.reaching.exploration_std) is
    our addition, the thesis does not say how its runs started. A goal not reached within
    goal_timeout is replaced and counts as missed.

- id: ch4.xcsf.trajectories_straight_40s
  chapter: 4
  section: "4.4"
  figure: "Fig 4.10"
  statement: >-
    there is no bootstrap here and the adaptation is made on-line. After 40 seconds, the
    trajectories gets straight.
  thesis_value: "straight after 40 s"
  unit: m
  metric: "ch4.under.{model}.deviation_final"
  criterion: {op: "<=", value: 0.01}
  criterion_text: >-
    largest distance of the last completed reach of the 40 s run from the straight segment
    (at most the 0.01 m precision)
  models: [xcsf]
  must_hold: []
  note: >-
    The point-to-point task of §4.3.1 with a model learnt from scratch during the run. Full
    profile, 20 seeds: 6 straight (3, 11, 15, 16, 18, 19), deviation 4.5 ± 8.7 cm. The seeds
    do not differ in reaches completed (47 either way) and hardly in the first reach (rank
    correlation of its deviation with the final one 0.19); they differ in self-motion: the
    task fixes 2 of the 3 DOF and in the non-straight runs the posture keeps drifting along
    the self-motion manifold, 0.64 rad between arrivals at the same goal over 36-40 s against
    0.16 rad in the straight ones (Spearman 0.79 with the final deviation), so each reach
    crosses configurations the online model has not yet learnt (mean distance to visited q
    0.15 rad against 0.02 rad). The last reach is representative, not a draw: the median
    deviation over 36-40 s has rank correlation 0.89 with it. results/<profile>/ch4/xcsf/under_seeds.csv,
    fig4_10_seeds.png, fig4_10_deviation.png.

- id: ch4.xcsf.kp_versatility
  chapter: 4
  section: "4.4"
  figure: "Fig 4.9"
  statement: >-
    The system goes straight to all new goals with different operational gain values.
  thesis_value: "all new goals reached, with every gain"
  unit: "1"
  metric: "ch4.xcsf_kp.{model}.goal_success_rate"
  criterion: {op: ">=", value: 0.95}
  criterion_text: >-
    fraction of successive random goals reached within 0.01 m (before a 5 s timeout) by the
    compacted model, frozen, over every K_p of the profile
  models: [xcsf]
  must_hold: []
  note: >-
    The straightness of those reaches is ch4.xcsf_kp.xcsf.deviation_mean in metrics.json.
    The goal still pursued when a run ends is not scored. Why goals are missed (full
    profile, 20 seeds; results/<profile>/ch4/xcsf/kp/misses.csv, goals.csv and
    fig4_9_misses.png): not the timeout nor the geometry, the exact-Jacobian controller
    replayed from the same state reaching every goal within 0.07 s of ln(d0/0.01)/K_p;
    of 182 missed goals (all gains), 120 stalled (the error stops falling far from the goal) and 62 slow (still falling at the timeout, at least twice as slow as e^(−K_p t)). Along missed attempts sym(J Ĵ⁺) has a negative eigenvalue 66% (against 38% along a reached one) of the
    time; attempts passing near a singular configuration (σ_min(J) < 0.05 m) succeed
    67% of the time against 82% otherwise. A gain-scaled timeout is row ch4.xcsf.kp_versatility_gain_timeout.

- id: ch4.xcsf.kp_versatility_gain_timeout
  chapter: 4
  section: "4.4"
  figure: "Fig 4.9"
  statement: >-
    The system goes straight to all new goals with different operational gain values.
  thesis_value: "all new goals reached, with every gain"
  unit: "1"
  metric: "ch4.xcsf_kp.{model}.goal_success_rate_gain_timeout"
  criterion: {op: ">=", value: 0.95}
  criterion_text: >-
    as ch4.xcsf.kp_versatility with the timeout max(5 s, 25/K_p s), i.e. at least 25 time
    constants of the exponential approach for every gain (12.5 s at K_p = 2 s⁻¹)
  models: [xcsf]
  must_hold: []
  note: >-
    The thesis gives no timeout; this protocol tests whether the fixed 5 s timeout is what
    costs the small gains their goals (config ch4.xcsf.kp_versatility.timeout_time_constants;
    the run is lengthened in proportion). It changes K_p = 2 only (0.51 → 0.59 of its goals, mean over 20 seeds, full profile):
    its misses stall rather than run late.

- id: ch4.compare.xcsf_as_precise_as_lwpr
  chapter: 4
  section: "4.5"
  figure: "comparison (not in the thesis)"
  statement: >-
    our preliminary simulations with XCSF tend to show that the algorithm performs very well
    and requires less tuning effort than LWPR to reach the same satisfactory level of precision
  thesis_value: "XCSF reaches LWPR's precision"
  unit: "1"
  metric: "ch4.compare.{model}.reaching.xcsf_over_lwpr_nmse_reaching"
  criterion: {op: "<=", value: 1.0}
  criterion_text: >-
    velocity NMSE of XCSF (Jacobian learnt directly, the thesis's 350 classifiers) over that of
    LWPR (Jacobian of a learnt position model), both trained on the same online reaching stream
    and tested on a held-out reaching run
  models: [lwpr_vs_xcsf, lwpr_raw_vs_xcsf]
  must_hold: []
  note: >-
    The thesis leaves the comparison undone (§4.5, §7.2.1); this is the measurement it calls
    for. The other data sets and model sizes are in results/<profile>/ch4/compare/.

# ------------------------------------------------------------------ chapter 6
# §6.1.1, Fig 6.1: LWPR learns the inverse dynamics τ = ID(q, q̇, q̈) of the chapter 4 arm from
# i.i.d. random states, Table 6.1's parameters (norm_in 2π / 10 / 200 per joint kind, init_D
# 0.1, init_alpha 1e4, w_gen 0.5, penalty 1e-6). Learnt-model claims: none must hold in CI.

- id: ch5.init.init_D
  chapter: 5
  section: "5.2"
  figure: null
  statement: >-
    init_D is tuned experimentally from comparing the performance over a set of bootstrap
    phases to find the best value corresponding to the minimal prediction error which
    corresponds to init_D = 150 (update_D null while evaluating)
  thesis_value: 150
  unit: "1"
  metric: "ch5.init_sweep.{model}.log_ratio_to_thesis_degrees"
  criterion: {op: "<=", value: 0.406}
  criterion_text: >-
    |ln(best / 150)| where best is the init_D of the smallest velocity NMSE of the fingertip
    model among bootstraps with update_D off (q in degrees against norm_in in degrees): best
    within a factor 1.5 of 150
  models: [lwpr]
  must_hold: []
  note: >-
    The thesis does not say how long its bootstrap phases were, nor which error it minimised;
    the sweep uses ch5.init.sweep.n_samples random configurations and the velocity NMSE (the
    error the controller feels). Narrower fields need more samples, so the best init_D grows
    with the bootstrap's length. The log also gives the best by position NMSE.

- id: ch5.init.init_D_radians
  chapter: 5
  section: "5.2"
  figure: null
  statement: >-
    the norm_in parameter is set to the range of motion of each joint (measured in degrees)
    ... init_D = 150
  thesis_value: 150
  unit: "1"
  metric: "ch5.init_sweep.{model}.log_ratio_to_thesis_radians"
  criterion: {op: "<=", value: 0.406}
  criterion_text: >-
    as ch5.init.init_D, with q in radians against norm_in in degrees (the other reading of the
    unit of q)
  models: [lwpr]
  must_hold: []
  note: >-
    Under this reading the normalised inputs span about 0.03 of a unit: one receptive field
    covers the whole joint space for every init_D of the grid, so the sweep cannot single out
    150 and the model stays coarse; the degrees reading is the one the thesis's numbers fit.

- id: ch5.init.fingertip_precise
  chapter: 5
  section: "5.2"
  figure: null
  statement: >-
    We consider being precise enough in the prediction with 5.10^4 training samples for the
    hand kinematic model
  thesis_value: precise enough
  unit: "1"
  metric: "ch5.init_fingertip.{model}.vel_nmse"
  criterion: {op: "<=", value: 0.05}
  criterion_text: >-
    velocity NMSE (Ĵ(q) q̇ against J(q) q̇ on held-out random states) of the fingertip model
    after its bootstrap (ch5.init.samples.fingertip), at most 0.05
  models: [lwpr, lwpr_fixed_D, xcsf]
  must_hold: []
  note: >-
    "Precise enough" read as a velocity NMSE of at most 5 % (chapter 4's as-printed models
    controlled the planar arm at about 0.13); chosen before the full runs. lwpr is the thesis's
    setting (update_D on after the sweep, init_alpha 10⁴ of Table 4.1); lwpr_fixed_D keeps the
    sweep's update_D off (not in the thesis). With update_D on the error is smallest near 5,000
    samples and grows again (the metric vel_nmse_final_over_best of the same runs). xcsf (not
    in the thesis): XCSF's velocity kinematics from as many i.i.d. random samples.

- id: ch5.init.elbow_precise
  chapter: 5
  section: "5.2"
  figure: null
  statement: >-
    We consider being precise enough in the prediction with ... 3.10^4 training samples for
    the elbow kinematic model
  thesis_value: precise enough
  unit: "1"
  metric: "ch5.init_elbow.{model}.vel_nmse"
  criterion: {op: "<=", value: 0.05}
  criterion_text: as ch5.init.fingertip_precise, for the elbow model (ch5.init.samples.elbow)
  models: [lwpr, lwpr_fixed_D, xcsf]
  must_hold: []
  note: As ch5.init.fingertip_precise.

- id: ch5.tasks.simulator.task1_sooner
  chapter: 5
  section: "5.3"
  figure: "Fig 5.2"
  statement: The first task in the hierarchy converges sooner than the second one (simulation)
  thesis_value: converges sooner
  unit: "1"
  metric: "ch5.tasks_simulator.{model}.settle_time_ratio_1_over_2"
  criterion: {op: "<", value: 1.0}
  criterion_text: >-
    settling time of the fingertip's error over the elbow's (each: the first time after which
    the error stays within max(10 % of its drop, 1 mm) of its final value), below 1
  models: [analytic, lwpr, lwpr_fixed_D, xcsf]
  must_hold: []
  note: >-
    With ξ2† = ξ1† and the fingertip on its goal, the elbow's error cannot fall below the
    forearm-and-hand length (0.20 m): ε2 barely moves, so its settling time is that of a
    few-millimetre change. The goal is read in root_link's axes from the fingertip's start
    position (ch5.tasks.goal_frame): in the waist frame itself it is out of reach (docs/choices.md).

- id: ch5.tasks.robot.task1_sooner
  chapter: 5
  section: "5.3"
  figure: "Fig 5.2"
  statement: >-
    The evolution of the operational error for both tasks using the real robot are
    approximately equivalent in the simulated case (task 1 converging sooner)
  thesis_value: converges sooner
  unit: "1"
  metric: "ch5.tasks_robot.{model}.settle_time_ratio_1_over_2"
  criterion: {op: "<", value: 1.0}
  criterion_text: as ch5.tasks.simulator.task1_sooner, on the robot backend with its lowered gains
  models: [analytic, lwpr, lwpr_fixed_D]
  must_hold: []
  note: As ch5.tasks.simulator.task1_sooner.

- id: ch5.tasks.simulator.transient
  chapter: 5
  section: "5.3"
  figure: "Fig 5.2"
  statement: >-
    In simulation, the achievement of the second task induces a transient error in the first
    task [...] the learnt model of the tasks being imperfect
  thesis_value: transient error
  unit: m
  metric: "ch5.tasks_simulator.{model}.task1_transient"
  criterion: {op: ">", value: 0.001}
  criterion_text: >-
    after the fingertip's error first comes within 5 mm (ch5.tasks.conv_tol), it rises again by
    more than 1 mm
  models: [lwpr, lwpr_fixed_D, xcsf]
  must_hold: []
  note: >-
    The learnt models only (the thesis blames their imperfect projector); the analytic runs'
    transient is in the same metrics, for comparison.

- id: ch5.tasks.robot_smaller_coupling
  chapter: 5
  section: "5.3"
  figure: "Fig 5.2"
  statement: >-
    the much smaller perturbations induced by the second task on the first task in the case of
    the real robot experiments: high gains amplify the coupling more than low gains
  thesis_value: much smaller
  unit: "1"
  metric: "ch5.tasks_compare.{model}.transient_robot_over_sim"
  criterion: {op: "<", value: 1.0}
  criterion_text: task 1's transient on the robot over the simulator's, same seed and model, below 1
  models: [lwpr, lwpr_fixed_D]
  must_hold: []
  note: Not measurable (NaN, failing) where the simulator run shows no transient.

- id: ch5.robot.velocity_discrepancy
  chapter: 5
  section: "5.3.2"
  figure: null
  statement: >-
    there is some discrepancy between the desired velocity that is transmitted to the actuators
    and the observed velocity actually measured on the robot
  thesis_value: some discrepancy
  unit: "1"
  metric: "ch5.tasks_robot.{model}.qd_tracking_rel_rms"
  criterion: {op: ">", value: 0.5}
  criterion_text: >-
    rms of the observed joint velocities minus the previous step's commanded ones, over the
    commands' rms, during the Fig 5.2 run on the robot backend: above 0.5
  models: [analytic, lwpr, lwpr_fixed_D]
  must_hold: []
  note: >-
    The 0.5 was set after the quick runs had shown about 0.1 on the simulator and 1.6-2.0 on
    the robot; the simulator's values are in the tasks_simulator metrics. The discrepancy comes
    from the backend's mechanics (soft velocity PID, torque limits, latency, encoders), the
    same for every task model.

- id: ch5.numpad.simulator.sequence_done
  chapter: 5
  section: "5.3.1"
  figure: "Fig 5.4"
  statement: the sequence is well performed with the model learnt in simulation (simulation)
  thesis_value: the sequence is done
  unit: keys
  metric: "ch5.numpad_simulator.{model}.keys_pressed"
  criterion: {op: ">=", value: 4}
  criterion_text: all four keys of 1-5-9-3 pressed (within ±1 cm along the board, ±1 mm in depth) in 20 s
  models: [analytic, lwpr, lwpr_fixed_D, xcsf]
  must_hold: []
  note: >-
    Board and keys are our choice (docs/choices.md): the board's face 0.285 m in front of the waist,
    keys 5 cm apart around (y, z) = (−0.15, 0.05) m, the fingertip 4 cm off the board at start.

- id: ch5.numpad.robot.sequence_done
  chapter: 5
  section: "5.3.1"
  figure: "Fig 5.4"
  statement: on the real platform, the sequence is well performed with the model learnt in simulation
  thesis_value: the sequence is done
  unit: keys
  metric: "ch5.numpad_robot.{model}.keys_pressed"
  criterion: {op: ">=", value: 4}
  criterion_text: as ch5.numpad.simulator.sequence_done, on the robot backend (positions from the encoders)
  models: [analytic, lwpr, lwpr_fixed_D]
  must_hold: []
  note: As ch5.numpad.simulator.sequence_done.

- id: ch5.numpad.simulator.straight
  chapter: 5
  section: "5.3.1"
  figure: "Fig 5.4"
  statement: the straight lines that one would expect from an optimal control as we get in simulation
  thesis_value: straight lines
  unit: m
  metric: "ch5.numpad_simulator.{model}.segment_deviation_max"
  criterion: {op: "<=", value: 0.005}
  criterion_text: >-
    largest distance, in the board plane, of the fingertip from the straight line from where
    the previous key was pressed to the next key, over the three movements: at most 5 mm (a
    tenth of the keys' spacing)
  models: [analytic, lwpr, lwpr_fixed_D, xcsf]
  must_hold: []
  note: Chosen before the full runs.

- id: ch5.numpad.robot.not_straight
  chapter: 5
  section: "5.3.1"
  figure: "Fig 5.4"
  statement: the obtained trajectories are still far from the straight lines (the robot)
  thesis_value: far from straight
  unit: m
  metric: "ch5.numpad_robot.{model}.segment_deviation_max"
  criterion: {op: ">", value: 0.005}
  criterion_text: as ch5.numpad.simulator.straight on the robot backend, above 5 mm
  models: [analytic, lwpr, lwpr_fixed_D]
  must_hold: []
  note: Chosen before the full runs.

- id: ch5.circle.simulator.round
  chapter: 5
  section: "5.3.2"
  figure: "Fig 5.6"
  statement: in simulation we get a nearly perfect circle
  thesis_value: nearly perfect circle
  unit: "1"
  metric: "ch5.circle_simulator.{model}.roundness"
  criterion: {op: "<=", value: 0.01}
  criterion_text: >-
    standard deviation of the drawn radius about the board's centre over its mean, from the
    second turn: at most 1 %
  models: [analytic, lwpr, lwpr_fixed_D, xcsf]
  must_hold: []
  note: >-
    The shape, not the tracking: a P controller (K_p 3 s⁻¹) following a point at 2 rad/s lags
    it by about 3 cm and draws a circle of about 4.2 cm for the 5 cm reference, in simulation
    and on the robot alike (plane_err_rms, radius_mean in the same metrics).

- id: ch5.circle.robot.noisy
  chapter: 5
  section: "5.3.2"
  figure: "Fig 5.6"
  statement: the circle obtained with the robot is noisy
  thesis_value: noisy
  unit: "1"
  metric: "ch5.circle_robot.{model}.roundness"
  criterion: {op: ">", value: 0.01}
  criterion_text: as ch5.circle.simulator.round on the robot backend, above 1 %
  models: [analytic, lwpr, lwpr_fixed_D]
  must_hold: []
  note: Chosen before the full runs.

- id: ch5.circle.simulator.depth
  chapter: 5
  section: "5.3.2"
  figure: "Fig 5.7"
  statement: While in simulation the depth is still perfectly controlled
  thesis_value: perfectly controlled
  unit: m
  metric: "ch5.circle_simulator.{model}.depth_err_max"
  criterion: {op: "<=", value: 0.0005}
  criterion_text: largest distance of the fingertip off the board (as the loop sees it) from the second turn, at most 0.5 mm
  models: [analytic, lwpr, lwpr_fixed_D, xcsf]
  must_hold: []
  note: Chosen before the full runs.

- id: ch5.circle.robot.depth_mm
  chapter: 5
  section: "5.3.2"
  figure: "Fig 5.7"
  statement: >-
    in the case of the robot the contact between the pen and the board is also noisy [...] the
    scale of the error is [...] in millimetres
  thesis_value: millimetres
  unit: m
  metric: "ch5.circle_robot.{model}.depth_err_max"
  criterion: {op: between, low: 0.0005, high: 0.005}
  criterion_text: as ch5.circle.simulator.depth on the robot backend, between 0.5 and 5 mm
  models: [analytic, lwpr, lwpr_fixed_D]
  must_hold: []
  note: The band was set after the quick runs (0.2-7 mm on the robot); the thesis's figure is in millimetres.

- id: ch5.circle.robot.plane_cm
  chapter: 5
  section: "5.3.2"
  figure: "Fig 5.7"
  statement: the scale of the error is in centimetres in the (x_0, z_0) plane
  thesis_value: centimetres
  unit: m
  metric: "ch5.circle_robot.{model}.plane_err_rms"
  criterion: {op: between, low: 0.005, high: 0.05}
  criterion_text: rms distance in the board plane between the fingertip and the moving reference, from the second turn, between 0.5 and 5 cm
  models: [analytic, lwpr, lwpr_fixed_D]
  must_hold: []
  note: Mostly the P controller's lag (about 3 cm in simulation too).

- id: ch5.refine.no_gain
  chapter: 5
  section: "5.3.1"
  figure: null
  statement: >-
    In our case, learning with joint positions coming from the real robot have not increased
    the precision of the learnt model
  thesis_value: not more precise
  unit: "1"
  metric: "ch5.refine.{model}.roundness_after_over_before"
  criterion: {op: ">=", value: 0.9}
  criterion_text: >-
    the circle's roundness on the robot after refining the simulator-learnt models with
    ch5.refine.trials numpad runs on the robot, over before: at least 0.9 (not more than 10 %
    better)
  models: [lwpr, lwpr_fixed_D]
  must_hold: []
  note: >-
    The models' own accuracy (velocity NMSE against the analytic model) before and after is in
    the same metrics; the robot's data come from the analytic model at the encoders, so the
    refined model cannot beat that model (the thesis's KDL argument).

- id: ch5.stiffness.stiffer_better
  chapter: 5
  section: "5.4"
  figure: null
  statement: >-
    a good model of the velocity kinematics used for model-based velocity control is not
    enough to accurately control a robot unless the low-level actuation layer is extremely stiff
  thesis_value: stiffer is more accurate
  unit: "1"
  metric: "ch5.stiffness.{model}.roundness_stiffest_over_default"
  criterion: {op: "<", value: 1.0}
  criterion_text: >-
    the circle's roundness on the robot backend with the stiffest setting of the sweep (the
    largest gain and torque-limit scales) over the backend's own setting, exact kinematics:
    below 1
  models: [analytic]
  must_hold: []
  note: >-
    Not a thesis measurement: §5.4's argument made measurable (issue 12). The in-plane error
    and the largest depth of the same runs are in the metrics (…_stiffest_over_default).

- id: ch5.vision.filter_beats_raw
  chapter: 5
  section: "7.2.3"
  figure: "Fig 7.1"
  statement: >-
    operational space positions would be estimated from noisy sensors with delays induced by
    image processing. Taking into account the estimated nature of the operational state
    information provided by sensors implies that we call upon specific state estimation tools
    such as Kalman filters
  thesis_value: a Kalman filter is needed
  unit: "1"
  metric: "ch5.vision.circle.{model}.seen_over_raw"
  criterion: {op: "<", value: 0.75}
  criterion_text: >-
    on the circle on the robot backend closed on vision (30 Hz, 70 ms of processing delay,
    0.5 px of noise), the mean distance of the filtered estimate the loop reads to the true
    fingertip, over the last delivered raw estimate's, after score_after: below 0.75 (the
    filter removes at least a quarter of the delayed, noisy estimate's error)
  models: [vision-analytic@hand_off, vision-lwpr@hand_off, vision-lwpr_vision@hand_off]
  must_hold: []
  note: >-
    Not in the thesis's experiments (issue 29). The filter is velocity-driven (ν̂ = Ĵ q̇ of
    the task model itself at the encoders) and applies each estimate at its capture time.
    Criterion set before the full profile ran, after a probe of seed 0 (0.35 with the exact
    Jacobian, 0.45 with the §5.2 LWPR one, the estimate then scored against the truth one step
    late; since a review, against the truth at the same instant), which also chose
    ch5.vision.filter.vel_std = 0.2.

- id: ch5.vision.model_quality
  chapter: 5
  section: "5.4"
  figure: null
  statement: >-
    closing the control loop at the task level using exteroceptive sensor information results
    in the possibility to compensate for model uncertainties. It should improve both the
    quality of the learnt model and the resulting control
  thesis_value: a better model
  unit: "1"
  metric: "ch5.vision.learn.{model}.error_vision_over_encoders"
  criterion: {op: "<", value: 0.95}
  criterion_text: >-
    on a robot whose hand sits 5.8 mm and 4.7° off what the analytic model says (the fingertip
    7.9 mm off), the fingertip's LWPR model learnt from 60 s of babbling seen by the cameras
    (filtered estimates) against the same model learnt from the analytic model at the same
    encoders (chapter 5's way): the position RMSE against the true body on held-out frames,
    vision over encoders, below 0.95
  models: [lwpr@hand_off, lwpr_refined@hand_off]
  must_hold: []
  note: >-
    lwpr: from scratch; lwpr_refined: the seed's §5.2 model refined. LWPR's own error at the
    thesis's parameters is about 8 mm here (it fits its exact targets no better), the size of
    the body's error, so the gain is bounded by the learner, not the data: the data's own
    error is in the metrics (the filtered estimate about 3 mm from the truth, the encoders' 7.9
    mm). Criterion set before the full profile ran, after a probe of seed 0 (0.82 and 0.83).

- id: ch5.vision.model_quality_exact
  chapter: 5
  section: "5.4"
  figure: null
  statement: >-
    It should improve both the quality of the learnt model and the resulting control
  thesis_value: a better model
  unit: "1"
  metric: "ch5.vision.learn.{model}.error_vision_over_encoders"
  criterion: {op: "<", value: 0.95}
  criterion_text: >-
    as ch5.vision.model_quality on a robot the analytic model describes exactly (the encoders'
    positions then the truth to their quantisation): vision over encoders below 0.95
  models: [lwpr@exact, lwpr_refined@exact]
  must_hold: []
  note: >-
    The thesis's claim where the model has nothing to compensate: vision can only add its
    noise. Criterion set before the full profile ran, not probed.

- id: ch5.vision.velocities_from_vision_harder
  chapter: 5
  section: "7.2.1"
  figure: null
  statement: >-
    a problem may appear when learning such model on a real robot from external sensors ...
    Using velocity kinematic data, the learnt model depends on operational velocities which
    can only be reconstructed from the operational positions using the derivative of a position
    sensor signal
  thesis_value: harder from vision
  unit: "1"
  metric: "ch5.vision.learn.{model}.error_vision_over_encoders"
  criterion: {op: ">", value: 1.0}
  criterion_text: >-
    XCSF's velocity kinematics learnt from the filtered vision velocities (the constant-velocity
    filter's, the derivative of the position signal), on the body with the hand off, against
    the same learnt from ν = J(q) q̇ at the encoders: the velocity NMSE against the truth,
    vision over encoders, above 1 (worse from vision, where LWPR's positions are better:
    ch5.vision.model_quality)
  models: [xcsf@hand_off]
  must_hold: []
  note: >-
    Criterion set before the full profile ran, after a probe of seed 0 (5.0).

- id: ch5.vision.control_circle
  chapter: 5
  section: "5.4"
  figure: null
  statement: >-
    closing the control loop at the task level using exteroceptive sensor information results
    in the possibility to compensate for model uncertainties. It should improve both the
    quality of the learnt model and the resulting control
  thesis_value: a better circle
  unit: "1"
  metric: "ch5.vision.compare.{model}.circle_true_roundness_vision_over_encoders"
  criterion: {op: "<", value: 0.9}
  criterion_text: >-
    the circle on the robot backend whose hand is off, the true fingertip's roundness with the
    task error from the filtered vision estimate over the same with chapter 5's (the analytic
    model at the encoders; for lwpr_vision, chapter 5's loop with its §5.2 model), learning
    on: below 0.9
  models: [vision-analytic@hand_off, vision-lwpr@hand_off, vision-lwpr_vision@hand_off]
  must_hold: []
  note: >-
    Criterion set before the full profile ran, after a probe of seed 0 (0.20 with the exact
    model, 0.94 with the §5.2 LWPR one, whose Jacobian error dominates the circle).

- id: ch5.vision.control_numpad
  chapter: 5
  section: "5.4"
  figure: null
  statement: >-
    closing the control loop at the task level using exteroceptive sensor information results
    in the possibility to compensate for model uncertainties
  thesis_value: compensated
  unit: keys
  metric: "ch5.vision.compare.{model}.numpad_keys_pressed_vision_minus_encoders"
  criterion: {op: ">", value: 0.0}
  criterion_text: >-
    the numpad (1-5-9-3, a key pressed within 1 mm of depth as the loop sees it) on the robot
    backend whose hand is off: more keys pressed closed on vision than on the encoders
  models: [vision-analytic@hand_off, vision-lwpr@hand_off, vision-lwpr_vision@hand_off]
  must_hold: []
  note: >-
    On the encoders the loop's fingertip (the model's) stays short of the board while the true
    one touches it, so no key reads pressed. Criterion set before the full profile ran, after
    a probe of seed 0 (4 keys against 0, with the exact and the §5.2 LWPR models).

- id: ch5.vision.control_numpad_true
  chapter: 5
  section: "5.4"
  figure: null
  statement: >-
    closing the control loop at the task level using exteroceptive sensor information results
    in the possibility to compensate for model uncertainties
  thesis_value: compensated
  unit: keys
  metric: "ch5.vision.compare.{model}.numpad_true_keys_pressed_vision_minus_encoders"
  criterion: {op: ">", value: 0.0}
  criterion_text: >-
    as ch5.vision.control_numpad, the keys judged on the true fingertip instead of on what the
    loop sees (the numpad's own rule replayed on the true path): more keys pressed closed on
    vision than on the encoders
  models: [vision-analytic@hand_off, vision-lwpr@hand_off, vision-lwpr_vision@hand_off]
  must_hold: []
  note: >-
    Added after the first full run, on a review's point that ch5.vision.control_numpad judges
    each loop by its own view (the encoders' loop never believes it pressed while its true
    fingertip touches the board); criterion set before this metric was computed.

- id: ch5.vision.control_circle_exact
  chapter: 5
  section: "5.4"
  figure: null
  statement: >-
    It should improve both the quality of the learnt model and the resulting control
  thesis_value: a better circle
  unit: "1"
  metric: "ch5.vision.compare.{model}.circle_true_roundness_vision_over_encoders"
  criterion: {op: "<", value: 0.9}
  criterion_text: >-
    as ch5.vision.control_circle on a robot the analytic model describes exactly: below 0.9
  models: [vision-analytic@exact, vision-lwpr@exact, vision-lwpr_vision@exact]
  must_hold: []
  note: >-
    Where the model has nothing to compensate. Criterion set before the full profile ran,
    after a probe of seed 0 (1.8 with the exact model, 1.8 with the §5.2 LWPR one).

- id: ch6.id_bootstrap.nmae_tau1
  chapter: 6
  section: "6.1.1"
  figure: "Fig 6.1"
  statement: >-
    One can see that the normalized error is stabilized approximatively to 0.4.
  thesis_value: 0.4
  unit: "1"
  metric: "ch6.id_bootstrap.{model}.nmae_tau1_final"
  criterion: {op: between, low: 0.3, high: 0.5}
  criterion_text: >-
    NMAE of τ̂1 on held-out random states (the thesis's formula: mean |τ̂1 − τ1| over the
    points divided by the largest predicted |τ̂1|), mean over the checkpoints of the last
    stability window of the bootstrap
  models: [lwpr, lwpr_2300, ssgpr, semiparametric, semiparametric_all]
  must_hold: []
  note: >-
    "Approximatively" is read as within ±25 %. The reference LWPR library on the Fig 6.1
    protocol (3 seeds, 30,000 samples; measured for issue 11) gives an NMAE of τ1 of about 0.2
    by the thesis's formula, as this project's does, so the thesis's 0.4 does not follow from
    Table 6.1 on this bootstrap. Its other reading of the normalisation (norm_in 1) makes the
    library create a receptive field for every sample and never predict, so it explains
    nothing either; nor does the number of fields: with init_D 1 this project's LWPR grows
    11,400 per output in 30,000 samples and its NMAE of τ1 stays at 0.25 (one seed, issue 11).
    This project, full profile (10 trials): 0.210 ± 0.008. The NMSE of τ1 / τ2 / τ3 is
    0.31 / 0.54 / 1.00: the third torque is not learnt from random states at all, in line with
    §6.1.1's "not enough to bootstrap the process for a three degrees of freedom robot".

- id: ch6.id_bootstrap.nmae_tau1_mean_normalised
  chapter: 6
  section: "6.1.1"
  figure: "Fig 6.1"
  statement: >-
    One can see that the normalized error is stabilized approximatively to 0.4.
  thesis_value: 0.4
  unit: "1"
  metric: "ch6.id_bootstrap.{model}.mae_rel_tau1_final"
  criterion: {op: between, low: 0.3, high: 0.5}
  criterion_text: >-
    the other reading of the normaliser: mean |τ̂1 − τ1| over the held-out random states
    divided by their mean |τ1| (not the largest predicted |τ̂1|), mean over the checkpoints of
    the last stability window
  models: [lwpr, lwpr_2300, ssgpr, semiparametric, semiparametric_all]
  must_hold: []
  note: >-
    Not the printed formula (ch6.id_bootstrap.nmae_tau1): the reading of ‖τ̂_max‖ as a typical
    torque rather than the largest predicted one (issue 26). The largest predicted |τ̂1| of
    Table 6.1's LWPR is about 87 N·m where the mean |τ1| is about 20, so this normaliser gives
    about 2.5 times the printed one's NMAE. Full profile, 10 trials at 30,000 samples (2026-12-23):
    0.54 ± 0.02 against 0.21 ± 0.01 by the printed formula; bench/probe_ch6_fig61.py gives
    0.47-0.52 on seeds 0-1 of its own stream.

- id: ch6.id_bootstrap.rfs_bound
  chapter: 6
  section: "6.1.1"
  figure: "Fig 6.1"
  statement: >-
    This is explained by our parameter set-up that prevents the number of receptive fields to
    grow above 2300.
  thesis_value: 2300
  unit: "1"
  metric: "ch6.id_bootstrap.{model}.rfs_per_output_final"
  criterion: {op: "<=", value: 2300}
  criterion_text: receptive fields of the largest of the three output models at the end
  models: [lwpr, lwpr_2300]
  must_hold: []
  note: >-
    The bound holds by a wide margin: see ch6.id_bootstrap.rfs_reach_thesis for the count the
    thesis's words imply.

- id: ch6.id_bootstrap.rfs_reach_thesis
  chapter: 6
  section: "6.1.1"
  figure: "Fig 6.1"
  statement: >-
    the normalized error is stabilized approximatively to 0.4. This is explained by our
    parameter set-up that prevents the number of receptive fields to grow above 2300.
  thesis_value: 2300
  unit: "1"
  metric: "ch6.id_bootstrap.{model}.rfs_per_output_final"
  criterion: {op: between, low: 1725, high: 2300}
  criterion_text: >-
    receptive fields of the largest output model at the end, within 25 % under the thesis's
    2300 (the cap the thesis says its error is due to, so reached)
  models: [lwpr, lwpr_2300]
  must_hold: []
  note: >-
    Our reading: a count the thesis invokes to explain its error level was reached. The
    reference LWPR library on the same protocol (3 seeds, 30,000 samples) grows about 290
    receptive fields per output, still growing by about one per 107 samples; this project's
    LWPR, full profile: 302 ± 4 (10 trials).

- id: ch6.id_bootstrap.nmae_stable
  chapter: 6
  section: "6.1.1"
  figure: "Fig 6.1"
  statement: >-
    Given the selected parameters, the approximated model is stabilized both in terms of
    prediction error and in term of number of receptive fields after 3.10^4 training samples.
  thesis_value: 30000
  unit: "1"
  metric: "ch6.id_bootstrap.{model}.nmae_tau1_change_last_window"
  criterion: {op: "<=", value: 0.1}
  criterion_text: >-
    relative change of the mean NMAE of τ̂1 between the last two stability windows (10,000
    samples each in the full profile) of a 30,000-sample bootstrap
  models: [lwpr, lwpr_2300, ssgpr, semiparametric, semiparametric_all]
  must_hold: []
  note: >-
    "Stabilized" is read as the error level moving by at most 10 % over the last window. Full
    profile: 2.0 ± 1.4 % (10 trials); the level is reached within the first few thousand
    samples (Fig 6.1).

- id: ch6.id_bootstrap.rfs_stable
  chapter: 6
  section: "6.1.1"
  figure: "Fig 6.1"
  statement: >-
    Given the selected parameters, the approximated model is stabilized both in terms of
    prediction error and in term of number of receptive fields after 3.10^4 training samples.
  thesis_value: 30000
  unit: "1"
  metric: "ch6.id_bootstrap.{model}.rfs_growth_last_window"
  criterion: {op: "<=", value: 0.05}
  criterion_text: >-
    relative growth of the receptive fields of the largest output over the last stability
    window (10,000 samples in the full profile) of a 30,000-sample bootstrap
  models: [lwpr, lwpr_2300]
  must_hold: []
  note: >-
    "Stabilized" is read as at most 5 % more receptive fields over the last window. The
    reference library keeps adding about one receptive field per 107 samples at 30,000; this
    project's LWPR adds 50 ± 1 % over the last 10,000 (full profile), one per ~100 samples.

# §6.1.1, Fig 6.2-6.4: two compatible tasks under torque control (Algorithm 5), analytic
# kinematics; `analytic` is the exact RNEA (the baseline), `lwpr` the LWPR inverse dynamics
# bootstrapped on random states (Table 6.1), refined along the task, learning on while it
# controls. The learnt-kinematics condition is the next stage of issue 11.

- id: ch6.tasks.ee_err_bound
  chapter: 6
  section: "6.1.1"
  figure: "Fig 6.4"
  statement: >-
    The errors, inferior to 0.015m, are due to the limited precision of the dynamics model and
    not due to the kinematic one.
  thesis_value: 0.015
  unit: m
  metric: "ch6.tasks.{model}.ee_err_max"
  criterion: {op: "<", value: 0.015}
  criterion_text: >-
    largest end-effector error after the first second of a test run (40 s in the full profile),
    the wrist moving between x = -0.15 and +0.15 m
  models: [analytic, lwpr, kin_lwpr, kin_lwpr_raw, lwpr_arboris, lwpr_impedance, lwpr_excite,
    lwpr_wgen, lwpr_fresh, lwpr_long, lwpr_desired, lwpr_kv, lwpr_2300, ssgpr, semiparametric, semiparametric_all,
    ssgpr_kin_lwpr, ssgpr_kin_lwpr_raw, semiparametric_kin_lwpr, semiparametric_kin_lwpr_raw,
    semiparametric_all_kin_lwpr, semiparametric_all_kin_lwpr_raw]
  must_hold: [analytic, ssgpr, semiparametric]
  note: >-
    The lwpr row is the model refined over the most movements of ch6.tasks.refine_movements.
    Full profile (5 seeds): the exact RNEA 4.3e-5 m; the refined LWPR ID 1.59 m (the arm lost;
    see ch6.refine.movements_needed).

- id: ch6.tasks.learnt_conditions_alike
  chapter: 6
  section: "6.1.1"
  figure: "Fig 6.4"
  statement: >-
    there is no significant difference between the results obtained when only learning the
    inverse dynamics model or when learning both kinematics and dynamics models.
  thesis_value: "no significant difference"
  unit: m
  metric: "ch6.tasks.{model}.ee_err_mean_gap_vs_learnt_id"
  criterion: {op: "<=", value: 0.005}
  criterion_text: >-
    |mean end-effector error with learnt kinematics − with analytic kinematics|, same seed and
    the same refined LWPR ID, within a third of the thesis's 0.015 m bound
  models: [kin_lwpr, kin_lwpr_raw, ssgpr_kin_lwpr, ssgpr_kin_lwpr_raw, semiparametric_kin_lwpr,
    semiparametric_kin_lwpr_raw,
    semiparametric_all_kin_lwpr, semiparametric_all_kin_lwpr_raw]
  must_hold: []
  note: >-
    The learnt kinematics are chapter 4's LWPR models of each reading of Table 4.1 after
    50,000 random samples (ch6.tasks.kinematics_samples; the thesis does not say what this
    condition starts from), learning on, with the seed's most refined LWPR ID. Full profile (5
    seeds): with either reading the arm is lost (largest error 1.04-1.60 m), as with the
    analytic kinematics, so the gap compares two failures: 0.12 ± 0.25 m (lwpr) and 0.011 ±
    0.009 m (lwpr_raw) between mean errors of about 0.74 m: partly, 2 of 5 seeds of each
    within 0.005 m, but what agrees is two lost arms. The learnt ID's failure
    (ch6.refine.movements_needed) decides both conditions, not the kinematics.

- id: ch6.refine.movements_needed
  chapter: 6
  section: "6.1.1"
  figure: "Fig 6.2"
  statement: >-
    After few forward and backward movements, it becomes possible to control the system as
    accurately as with the analytical model.
  thesis_value: "after few forward and backward movements"
  unit: "1"
  metric: "ch6.tasks.{model}.refine_movements_needed"
  criterion: {op: "<=", value: 4}
  criterion_text: >-
    fewest refining wrist movements (of ch6.tasks.refine_movements) after which the learnt ID's
    largest end-effector error is within 1.5 times the analytic ID's (accuracy_ratio); none
    (NaN) fails
  models: [lwpr, lwpr_arboris, lwpr_impedance, lwpr_excite, lwpr_wgen, lwpr_fresh, lwpr_long, lwpr_desired,
    lwpr_kv, lwpr_2300, ssgpr, semiparametric, semiparametric_all]
  must_hold: []
  note: >-
    "Few" is read as at most four movements (two forward and backward). Full profile: no count
    up to 8 gives control on any of 5 seeds; the learnt ID loses the arm (end-effector error
    1.59 ± 0.003 m, the arm's reach) after 0, 1, 2, 4 and 8 refining movements alike. The
    docs/ch6.md gives the measured cause: Algorithm 5's deadbeat velocity loop
    and the inertia ∂τ̂/∂q̈ the LWPR model implies.

# §6.1.2, Fig 6.5: XCSF learns the inverse dynamics (Eq. 6.2) while the arm reaches random goals
# with the analytic models; one population for the three torques.

- id: ch6.xcsf_id.micro_at_max
  chapter: 6
  section: "6.1.2"
  figure: "Fig 6.5"
  statement: >-
    The number of micro-classifiers increases until it stabilizes at its maximum value.
  thesis_value: 1000
  unit: "1"
  metric: "ch6.xcsf_id.{model}.micro_share_final"
  criterion: {op: ">=", value: 0.99}
  criterion_text: micro-classifiers at the end of the run as a share of the maximum (1,000)
  models: [xcsf]
  must_hold: []
  note: >-
    The run length is not stated; 50,000 control steps in the full profile. Full profile (5
    runs): the population is full (1,000) from about 9,000 steps on; the online MAE of τ1 stays
    at 2.8 ± 0.5 N·m (τ2 1.4, τ3 0.12) over the last 10,000 steps; 5 % of the steps are faster
    than 10 rad/s on some joint and are not learnt.

- id: ch6.xcsf_id.macro_stable
  chapter: 6
  section: "6.1.2"
  figure: "Fig 6.5"
  statement: >-
    Since there is no compaction, the number of macro-classifiers also increases until it
    stabilizes.
  thesis_value: "the macro-classifiers increase, then stabilize"
  unit: "1"
  metric: "ch6.xcsf_id.{model}.macro_growth_last_window"
  criterion: {op: "abs<=", value: 0.05}
  criterion_text: >-
    relative change of the macro-classifiers over the last stability window (10,000 steps in
    the full profile)
  models: [xcsf]
  must_hold: []
  note: >-
    "Stabilizes" is read as moving by at most 5 % over the last window. Full profile: 966 ± 7
    macro-classifiers at 50,000 steps, +0.7 ± 0.6 % over the last 10,000.

- id: ch6.xcsf_p2p.straight
  chapter: 6
  section: "6.1.2"
  figure: "Fig 6.6"
  statement: >-
    The performed trajectory evolves until reaching a quasi-straight line.
  thesis_value: "a quasi-straight line"
  unit: "1"
  metric: "ch6.xcsf_p2p.{model}.straightness_final"
  criterion: {op: "<=", value: 1.05}
  criterion_text: >-
    path length over straight distance of the last completed reach of the run (80 s in the
    full profile); no completed reach (NaN) fails
  models: [xcsf, ssgpr, semiparametric, semiparametric_all]
  must_hold: []
  note: >-
    "Quasi-straight" is read as at most 5 % longer than the segment, as for Fig 4.3. The XCSF
    model is the seed's Fig 6.5 one (50,000 steps of random reaching); the thesis does not say
    how its model started. Full profile (5 seeds): the arm is lost at once, joint velocities
    reach PyBullet's 10⁶ rad/s clamp, and the few "reaches" are the flailing arm crossing a
    goal (path 970-8,100 times the segment). XCSF's Â = ∂τ̂/∂q̈ has the wrong sign on the
    diagonal at most postures (docs/ch6.md), the same deadbeat-loop
    instability as the LWPR ID.

- id: ch6.perturb.off_not_compensated
  chapter: 6
  section: "6.2.1"
  figure: "Fig 6.7"
  statement: >-
    When the learning algorithm is off, the deviation is not compensated for.
  thesis_value: "the deviation stays"
  unit: m
  metric: "ch6.perturb.{model}.off_dev_last"
  criterion: {op: ">", value: 0.01}
  criterion_text: >-
    vertical deviation of the last −0.40 → +0.40 m reach (complete or not) of the run under the
    force with learning off (60 s in the full profile) above the straightness tolerance
    ch6.perturbation.straight_tol (0.01 m)
  models: [lwpr, lwpr_task, xcsf, lwpr_arboris, lwpr_impedance, lwpr_desired, lwpr_kv, lwpr_2300,
    ssgpr, semiparametric, semiparametric_all]
  must_hold: []
  note: >-
    The 2-DOF arm, goals at y = 0.50 m (thesis silent), the force τ = Jᵀf downwards, the model
    bootstrapped on 30,000 random states without the force. Full profile (5 seeds): the claim
    holds for every model, but for lwpr and xcsf trivially: with learning off neither controls
    the arm, so the "deviation" is the arm lost (1.17 m for LWPR, 1.38 m for XCSF, on a 0.9 m
    arm). lwpr_task (the same LWPR bootstrapped on the task's region, docs/ch6.md) shows the
    thesis's picture: the arm sags 0.39-0.40 m under the force in 4 of 5 seeds (0.75 m in one)
    and never reaches +0.40 m, as the exact ID, which does not know the force either, sags
    0.46 m (ch6.perturb.analytic.force_dev_max).

- id: ch6.perturb.on_straight
  chapter: 6
  section: "6.2.1"
  figure: "Fig 6.7"
  statement: >-
    When learning is active, the dynamics model is incrementally updated and, after a short
    time, the learnt model is adapted to the new encountered force and compensates for it.
  thesis_value: "a straight line after five reaches"
  unit: m
  metric: "ch6.perturb.{model}.on_dev_fifth"
  criterion: {op: "<=", value: 0.01}
  criterion_text: >-
    vertical deviation of the fifth −0.40 → +0.40 m reach under the force, learning on, within
    ch6.perturbation.straight_tol (0.01 m, about three times the analytic ID's 3.5 mm without
    the force); fewer than five such reaches (NaN) fails
  models: [lwpr, lwpr_task, xcsf, lwpr_arboris, lwpr_impedance, lwpr_desired, lwpr_kv, lwpr_2300,
    ssgpr, semiparametric, semiparametric_all]
  must_hold: []
  note: >-
    Full profile (5 seeds). LWPR (Table 6.1 and w_prune 0.9, as §6.2.1): not reproduced, the
    arm is lost from the first reach in every seed (deviation 1.4 m) and the model grows from
    283 to about 5,300 receptive fields per output while it flails; the same happens without
    the force, so the printed loop (q̈* = (q̇* − q̇)/dt, Algorithm 6) with this learnt ID is
    unstable before any force acts (as in Fig 6.2-6.4). lwpr_task, the reading found by a
    probe under which the learnt LWPR controls this arm without the force (45 reaches in 60 s
    on 4 of 4 seeds, 6-14 mm; docs/ch6.md): under 30 N the first reach deviates 16-23 cm and the
    fifth 6-12 cm in 4 seeds, but only 2 of 5 seeds keep the arm to the end of the 60 s (the
    probe: at 10 N 4 of 6 seeds adapt to 1.8-3.3 cm). XCSF (the thesis shows none): in 3 of 5
    seeds the arm keeps reaching under the force and the fifth reach deviates 1.5-2.8 cm (the
    first 6.5-17 cm), so it adapts, but not to the 1 cm tolerance; in 2 seeds the arm is lost.

- id: ch6.after.deviation_at_first
  chapter: 6
  section: "6.2.2"
  figure: "Fig 6.8"
  statement: >-
    We can see that the trajectory is very perturbed at the beginning of the experiment.
  thesis_value: "very perturbed"
  unit: m
  metric: "ch6.perturb.{model}.after_dev_first"
  criterion: {op: ">", value: 0.01}
  criterion_text: >-
    vertical deviation of the first −0.40 → +0.40 m reach after the force is removed above
    the straightness tolerance (0.01 m)
  models: [lwpr, lwpr_task, xcsf, lwpr_arboris, lwpr_impedance, lwpr_desired, lwpr_kv, lwpr_2300,
    ssgpr, semiparametric, semiparametric_all]
  must_hold: []
  note: >-
    The force is removed at the first goal switch after 60 s of adaptation. Full profile: holds
    for all three, but for lwpr only because the arm was already lost under the force. XCSF, in
    the 3 seeds that adapted: the first reach after the removal deviates 10-14 cm, the
    after-effect, larger than its last reaches under the force (1.3-4 cm); lwpr_task, in the 2
    seeds that kept the arm: 3.5 and 9.9 cm.

- id: ch6.after.reach_time
  chapter: 6
  section: "6.2.2"
  figure: "Fig 6.8"
  statement: >-
    The end-effector takes an average of 0.4s to go from a point to another.
  thesis_value: 0.4
  unit: s
  metric: "ch6.perturb.{model}.after_reach_time"
  criterion: {op: between, low: 0.3, high: 0.5}
  criterion_text: mean duration of the completed reaches after the force is removed, 0.4 s ± 25 %
  models: [lwpr, lwpr_task, xcsf, lwpr_arboris, lwpr_impedance, lwpr_desired, lwpr_kv, lwpr_2300,
    ssgpr, semiparametric, semiparametric_all]
  must_hold: []
  note: >-
    0.4 s cannot follow from the printed K_p = 2 s⁻¹: with a first-order task law a reach of
    0.8 m to within 0.05 m takes ln(16)/2 = 1.39 s, and the exact models take 1.35 s
    (ch6.perturb.analytic.free_reach_time). Full profile: XCSF 1.23-1.28 s and lwpr_task
    1.28-1.57 s in the seeds that keep the arm, LWPR 5.3 s (the lost arm crossing the goals).

- id: ch6.after.recovery_time
  chapter: 6
  section: "6.2.2"
  figure: "Fig 6.8"
  statement: >-
    It takes approximately 20 seconds to get back to a straight trajectory.
  thesis_value: 20
  unit: s
  metric: "ch6.perturb.{model}.after_recovery_time"
  criterion: {op: between, low: 10.0, high: 40.0}
  criterion_text: >-
    seconds from the removal of the force to the start of the first reach after which every
    completed reach stays within 0.01 m of vertical deviation (60 s of after-effects in the
    full profile); never (NaN) fails
  models: [lwpr, lwpr_task, xcsf, lwpr_arboris, lwpr_impedance, lwpr_desired, lwpr_kv, lwpr_2300,
    ssgpr, semiparametric, semiparametric_all]
  must_hold: []
  note: >-
    "Approximately 20 s" is read as within a factor of two. Full profile: LWPR never (the arm
    is lost); XCSF 55 s in one seed, never within 60 s in the others (its reaches settle at
    1-5 cm, above the tolerance); lwpr_task never (its two seeds that keep the arm end at
    1.2-1.8 cm).

- id: ch6.perturb_compare.xcsf_slower
  chapter: 6
  section: "6.2.2"
  figure: null
  statement: >-
    XCSF requires more time to perform an adaptation in comparison to LWPR.
  thesis_value: "slower than LWPR"
  unit: "1"
  metric: "ch6.perturb_compare.{model}.on_adapt_time_ratio"
  criterion: {op: ">", value: 1.0}
  criterion_text: >-
    XCSF's adaptation time over LWPR's, same seed (each: from the force's onset to the first
    reach after which every completed reach is within 0.01 m); NaN when either never adapts
  models: [xcsf]
  must_hold: []
  note: >-
    The thesis shows no XCSF result ("first results ... not presented here"). Full profile:
    neither adapts to the 1 cm tolerance in any seed, so the ratio is not measurable. What the
    runs do show goes the other way: under the force XCSF keeps the arm in 3 of 5 seeds and
    straightens its reaches to 1.5-2.8 cm by the fifth, while the LWPR ID as printed loses the
    arm in every seed and bootstrapped on the task's region (lwpr_task) keeps it in 2 of 5 with
    6-10 cm at the fifth reach.

- id: ch6.perturb.force_check
  chapter: 6
  section: "6.2.1"
  figure: null
  statement: >-
    In order to simulate the application of such a force in ARBORIS, a disturbance torque
    τ^perturb = Jᵀf is applied at the joint level.
  thesis_value: "the same motion as a force at the tip"
  unit: m
  metric: "ch6.perturb.{model}.force_check_max_diff"
  criterion: {op: "<=", value: 1.0e-9}
  criterion_text: >-
    largest end-effector distance between the runs with τ^perturb = Jᵀf and with PyBullet's
    external force at the tip (analytic ID, 60 s)
  models: [analytic]
  must_hold: [analytic]
  note: >-
    Both ways of applying the force give the same motion to rounding (7e-16 m in the full
    profile), so the joint-torque reading of the thesis is the physical force.

- id: ch6.perturb.analytic_straight
  chapter: 6
  section: "6.2.1"
  figure: "Fig 6.7"
  statement: >-
    The deviation is visible since the system is reaching a goal and not tracking a
    trajectory.
  thesis_value: "a quasi-straight path without the force"
  unit: m
  metric: "ch6.perturb.{model}.free_dev_max"
  criterion: {op: "<=", value: 0.01}
  criterion_text: >-
    the exact models' largest vertical deviation over the reaches without the force, within
    the straightness tolerance (0.01 m)
  models: [analytic]
  must_hold: [analytic]
  note: >-
    The baseline the learnt models' straightness is judged against: 3.5 mm, a reach every
    1.35 s. It fixes the tolerance at about three times what the task law itself gives.

- id: ch6.joint.simultaneous_possible
  chapter: 6
  section: "6.3"
  figure: null
  statement: >-
    learning simultaneously both models should be possible as they are defined on different
    spaces
  thesis_value: "possible (future work)"
  unit: m
  metric: "ch6.joint.{model}.simultaneous_ee_err_max"
  criterion: {op: "<", value: 0.015}
  criterion_text: >-
    largest end-effector error over the last 20 s of the two compatible tasks (Fig 6.4's task
    and bound) with the LWPR kinematics and inverse dynamics learnt together from short random
    bootstraps (5,000 samples each, full profile) for 60 s in all
  models: [lwpr, ssgpr, semiparametric, semiparametric_all]
  must_hold: []
  note: >-
    Not in the thesis's results: §6.3 leaves it as future work. The kinematics use Table 4.1's
    raw reading (ch6.joint.reading), which chapter 4's evidence favours. The sequential
    schedule of the same length (20 s kinematics with the analytic ID, 20 s ID refinement, 20 s
    both learnt) is reported beside it (ch6.joint.lwpr.sequential_*, err_mean_ratio). Full
    profile (5 seeds): not reproduced; both schedules lose the arm (largest errors 1.59-1.60 m,
    mean errors 0.73-0.75 m, ratio 1.01 ± 0.01): the learnt inverse dynamics fails in the
    Algorithm 5 loop whichever way the kinematics is learnt (ch6.refine.movements_needed).

- id: ch6.sizes.lwpr_larger
  chapter: 6
  section: "6.3"
  figure: null
  statement: >-
    While LWPR uses 2300 receptive fields to learn an inverse dynamic model for each of the
    three dimensions, and thus 6900 receptive fields, XCSF only uses 1000 classifiers
  thesis_value: 6.9
  unit: "1"
  metric: "ch6.sizes.{model}.over_xcsf_classifiers"
  criterion: {op: ">", value: 1.0}
  criterion_text: >-
    receptive fields of the Fig 6.1 LWPR inverse dynamics over its three outputs (mean over
    trials) over the macro-classifiers of the Fig 6.5 XCSF one (mean over runs): LWPR's model
    is the larger
  models: [lwpr]
  must_hold: []
  note: >-
    A single value from the means of two stages (n = 1). The thesis's 1000 is XCSF's maximum
    population (micro-classifiers); its distinct classifiers (macro) are what the model stores.
    The full table, with accuracies and the Fig 6.7-6.8 sizes: results/<profile>/ch6/sizes.md.
    Full profile: not reproduced, 3 × 302 = 907 receptive fields against 966 macro-classifiers
    (0.94): with Table 6.1 as printed our LWPR, like the reference library (≈ 290 per output),
    grows an eighth of the thesis's 2300 per output. Under the force with w_prune 0.9 it is
    the other way (about 5,300 per output against XCSF's 955).

# Chapter 7 (issue 28): beyond 10 degrees of freedom, which the thesis names as its limit and
# future work (§7.2.2). The runs are on iCub's upper body (redlearn.robots.icub_body); the
# ledger reads the body of ch7.ledger_dof joints (17 in the full profile: torso and both arms;
# 10 in the quick one), every run at its largest budget, learning off. Models are
# learner-exploration pairs (results/<profile>/ch7/scaling.csv has every budget and body).

- id: ch7.scaling.beyond_10_dof
  chapter: 7
  section: "7.2.2"
  figure: null
  statement: >-
    preliminary investigations tend to indicate that going beyond 10 degrees of freedom,
    within a reasonable amount of time, is still out of reach with the current methods
  thesis_value: "out of reach"
  unit: m
  metric: "ch7.scaling.{model}.median_error_m"
  criterion: {op: ">", value: 0.01}
  criterion_text: >-
    out of reach: the median over the held-out goal pairs and both hands of the hand's final
    distance to its goal, reached by the k-task projection with the learnt Jacobians (learning
    off) after the largest budget (30,000 samples in the full profile, within the issue's
    10⁵), at 17 joints, above the issue's 1 cm. A learner at or below 1 cm goes beyond 10
    joints: its verdict is not reproduced
  models: [lwpr-random, lwpr_composed-random, lwpr_composed-babbling, lwpr_composed-progress,
           xcsf-random, ssgpr-random]
  must_hold: []
  note: >-
    The criterion is the issue's goal, set before the stage ran; the other half of the goal,
    at most 10 minutes of learning on one core, is the learn_seconds column of scaling.csv
    (machine time, kept out of the bit-identical ledger; the notebook reads it). The reach
    closes the loop on measured hand positions, so it forgives a poor model: the reached
    fraction (ch7.scaling.reached_fraction) and the Jacobian error (scaling.csv) are the
    finer measures. The criteria were written after a probe of the same grid had shown the
    medians (docs/ch7.md); the threshold is the issue's, not chosen from them. Full profile
    (3 seeds, 30,000 samples): not reproduced for every LWPR and SSGPR run, i.e. they go
    beyond 10 joints: medians 0.015 cm (per sub-chain, random), 0.016 cm (SSGPR), 0.05-0.09 cm
    (per sub-chain, goal babbling or progress), 0.27 cm (whole chain); XCSF partly (0.80 ±
    0.36 cm, one seed above 1 cm). Learning took 1.5-9.1 s per run on one core
    (learn_seconds), far within the issue's 10 minutes. The 20-joint body (with the gaze) gives the same picture (scaling.csv).

- id: ch7.scaling.reached_fraction
  chapter: 7
  section: "7.2.2"
  figure: null
  statement: >-
    going beyond 10 degrees of freedom, within a reasonable amount of time, is still out of
    reach with the current methods
  thesis_value: null
  unit: "1"
  metric: "ch7.scaling.{model}.reached_fraction"
  criterion: null
  criterion_text: >-
    reported, no verdict: the fraction of hands within 1 cm of their goal at the end of the
    reach over the held-out goal pairs, at 17 joints after the largest budget; the analytic
    row is what the reach test gives with the exact Jacobians
  models: [analytic, lwpr-random, lwpr_composed-random, lwpr_composed-babbling,
           lwpr_composed-progress, xcsf-random, ssgpr-random]
  must_hold: []
  note: >-
    No threshold: the exact models themselves leave some goal pairs short of 1 cm in the 3 s
    of a reach from the middle of the joint ranges (joint limits, the posture task), so a
    learnt model is read against the analytic row rather than against a number. Full
    profile: the exact models 93 %, SSGPR 90 %, the sub-chain models 89 % (random bootstrap), goal
    babbling 73 %, goals by progress 78 %, the whole-chain LWPR 66 %, XCSF 52 %.

- id: ch7.scaling.sub_models
  chapter: 7
  section: "7.2.2"
  figure: null
  statement: >-
    a different approach to even more complex system ... consists in learning local models of
    sub-part of systems and finding a way to represent how these smaller models are coupled
    together
  thesis_value: "a way to more complex systems (future work)"
  unit: "1"
  metric: "ch7.scaling.{model}.jacobian_error_over_baseline"
  criterion: {op: "<", value: 1.0}
  criterion_text: >-
    the Jacobian error (median relative Frobenius error over held-out configurations and both
    hands) of one LWPR model per sub-chain (torso, arm in its shoulder frame) composed by the
    chain rule, over that of one LWPR model of the whole chain fed the same random bootstrap
    (same seed and budget), at 17 joints: below 1
  models: [lwpr_composed-random]
  must_hold: []
  note: >-
    The composition needs one measurement more than the whole-chain model: the pose of the
    shoulder frame (redlearn.experiments.ch7.hand_models). With exact sub-models it equals the
    whole chain's Jacobian to 1e-12 (tests/test_icub_body.py). Full profile: reproduced, 0.33
    ± 0.01 (Jacobian errors 0.23 against 0.69) with 4,136 receptive fields against 10,814.

- id: ch7.scaling.active_exploration
  chapter: 7
  section: "7.2.2"
  figure: null
  statement: >-
    active exploration is probably a more general way to reduce the learning complexity and
    consequently to facilitate the scaling of our approach to higher dimensions
  thesis_value: "facilitates the scaling (future work)"
  unit: "1"
  metric: "ch7.scaling.{model}.reached_fraction_minus_baseline"
  criterion: {op: ">", value: 0.0}
  criterion_text: >-
    the reached fraction (hands within 1 cm) with the composed LWPR models learnt along goal
    babbling (Rolf, Steil & Gienger 2010) or with goals chosen by learning progress
    (SAGG-RIAC-like) minus that of the same learner from the random bootstrap, the same
    sample budget and seed, at 17 joints: above 0
  models: [lwpr_composed-babbling, lwpr_composed-progress]
  must_hold: []
  note: >-
    The same budget for each exploration; the learners see only what the exploration visits.
    The babbling runs act and learn at once, so their samples are the robot's own moves.
    Full profile: not reproduced, −0.16 ± 0.02 (goal babbling) and −0.11 ± 0.02 (progress):
    with 30,000 samples the random bootstrap, which a simulator makes safe, covers the joint
    box better; the explorations grow 4x fewer receptive fields (1,077-1,780 against 4,136),
    and at 10 joints reach as many goal pairs (88 % against 89 %).

- id: ch7.scaling.reach_test_exact
  chapter: 7
  section: "7.2.2"
  figure: null
  statement: >-
    the limitations result more from computational limitations of the algorithms than from
    fundamental flaws in the framework
  thesis_value: "the framework is not the limit"
  unit: m
  metric: "ch7.scaling.{model}.median_error_m"
  criterion: {op: "<=", value: 1.0e-4}
  criterion_text: >-
    the reach test with the exact Jacobians (the k-task projection, Eq. 1.34 applied
    recursively: left hand, right hand, posture) at 17 joints: median final distance to the
    goals at most 0.1 mm
  models: [analytic]
  must_hold: [analytic]
  note: >-
    The baseline the learnt rows are read against: what the reach, the goal pairs and the
    projection give when the models are the truth.

# Chapter 7 on PyBullet (issue 28 §2): the same reach test, the same held-out goal pairs (the
# first ch7.backends.n_goals) and the same learnt models (largest budget), on the simulator
# backend at 17 joints and on the robot backend at 10 (redlearn.experiments.ch7.backends).

- id: ch7.backends.beyond_10_dof_simulator
  chapter: 7
  section: "7.2.2"
  figure: null
  statement: >-
    preliminary investigations tend to indicate that going beyond 10 degrees of freedom,
    within a reasonable amount of time, is still out of reach with the current methods
  thesis_value: "out of reach"
  unit: m
  metric: "ch7.simulator.reach_dof17.{model}.median_error_m"
  criterion: {op: ">", value: 0.01}
  criterion_text: >-
    out of reach: the median over the held-out goal pairs and both hands of the hand's final
    distance to its goal (true joints), the 17-joint body under gravity on PyBullet's
    simulator backend driven by the k-task projection of the learnt Jacobians (learning
    off), above 1 cm. At or below 1 cm the learner goes beyond 10 joints on a dynamic body:
    not reproduced
  models: [lwpr_composed-random, ssgpr-random]
  must_hold: []
  note: >-
    The row of ch7.scaling.beyond_10_dof with a dynamics in the loop: the commands go to
    PyBullet's stiff position motors instead of being integrated (docs/ch7.md, "On the
    PyBullet backends"). Criterion and threshold set before the full profile ran, after a
    10-goal probe of one seed (0.1 mm per sub-chain).

- id: ch7.backends.beyond_10_dof_robot
  chapter: 7
  section: "7.2.2"
  figure: null
  statement: >-
    preliminary investigations tend to indicate that going beyond 10 degrees of freedom,
    within a reasonable amount of time, is still out of reach with the current methods
  thesis_value: "out of reach"
  unit: m
  metric: "ch7.robot.reach_dof10.{model}.median_error_m"
  criterion: {op: ">", value: 0.01}
  criterion_text: >-
    out of reach: the median hand error at the end of the reach, as in
    ch7.backends.beyond_10_dof_simulator, on the robot backend at 10 joints (torso and the
    left arm with its wrist: the issue's robot case): quantised, delayed encoders,
    torque-limited velocity motors, no gravity compensation; above 1 cm
  models: [lwpr_composed-random, ssgpr-random]
  must_hold: []
  note: >-
    The loop sees the encoders and computes the hands' positions from the analytic model at
    them (KDL's part, §5.2); the error is at the true joints. 10 joints is the thesis's own
    bound, so a reproduced row here would say the robot's imperfections, not the size, stop
    the learner. Criterion set before the full profile ran, after a 10-goal probe of one seed
    (0.2 mm per sub-chain).

- id: ch7.backends.reach_exact_simulator
  chapter: 7
  section: "7.2.2"
  figure: null
  statement: >-
    the limitations result more from computational limitations of the algorithms than from
    fundamental flaws in the framework
  thesis_value: "the framework is not the limit"
  unit: m
  metric: "ch7.simulator.reach_dof17.{model}.median_error_m"
  criterion: {op: "<=", value: 1.0e-3}
  criterion_text: >-
    the reach with the exact Jacobians, the 17-joint body on PyBullet's simulator backend:
    median final distance to the goals at most 1 mm
  models: [analytic]
  must_hold: [analytic]
  note: >-
    What the simulator's motors cost the exact models (their compliance, the joint stops).

- id: ch7.backends.reach_exact_robot
  chapter: 7
  section: "7.2.2"
  figure: null
  statement: >-
    the limitations result more from computational limitations of the algorithms than from
    fundamental flaws in the framework
  thesis_value: "the framework is not the limit"
  unit: m
  metric: "ch7.robot.reach_dof10.{model}.median_error_m"
  criterion: {op: "<=", value: 1.0e-3}
  criterion_text: >-
    the reach with the exact Jacobians, the 10-joint body on the robot backend: median final
    distance to the goals at most 1 mm
  models: [analytic]
  must_hold: [analytic]
  note: >-
    What the robot costs the exact models: the encoders' 0.088°, the 5 ms of latency, the
    motors' torque limits, the sag under gravity.
