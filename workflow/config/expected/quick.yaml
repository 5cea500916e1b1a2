# Expected metric values of the 'quick' profile, checked by `redlearn check --profile quick`
# (and by `make test` for quick) against results/quick/metrics.json.
#
# Format, one entry per metric id (ids as in metrics.json, e.g. ch4.under.analytic.reach_err_max):
#
#   ch4.under.analytic.reach_err_max:
#     value: 0.0099        # expected mean over the profile's seeds
#     rtol: 0.0            # relative tolerance (default 0)
#     atol: 1.0e-4         # absolute tolerance (default 0)
#     source: "run of <commit>, Fig 4.3"   # where the value comes from
#
# A metric passes when |mean - value| <= atol + rtol * |value|; a listed metric missing from
# metrics.json fails. These are regression values, not thesis claims (see claims.yaml).
#
# The ch4 analytic entries are deterministic (exact models, PyBullet, fixed initial postures):
# they were written by tools/expected_from_run.py from a quick run, with rtol 1e-6 and atol
# 1e-9 to absorb last-digit differences of the floating-point libraries across machines.
ch4.full.analytic.extended.task1_err_after_1s:
  value: 0.003129512540147668
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 281937b, analytic models, deterministic (n=1, m)"
ch4.full.analytic.extended.task1_err_initial:
  value: 0.6499999999999997
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 281937b, analytic models, deterministic (n=1, m)"
ch4.full.analytic.extended.task2_reach_err_max:
  value: 0.009757800017268309
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 281937b, analytic models, deterministic (n=1, m)"
ch4.full.analytic.extended.task2_switches:
  value: 17.0
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 281937b, analytic models, deterministic (n=1, 1)"
ch4.full.analytic.methods_err_diff:
  value: 2.3722343533982837e-16
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 281937b, analytic models, deterministic (n=1, m)"
ch4.full.analytic.methods_traj_diff_max:
  value: 7.28550816809042e-16
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 281937b, analytic models, deterministic (n=1, m)"
ch4.full.analytic.projection.task1_err_after_1s:
  value: 0.0031295125401479052
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 281937b, analytic models, deterministic (n=1, m)"
ch4.full.analytic.projection.task1_err_initial:
  value: 0.6499999999999997
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 281937b, analytic models, deterministic (n=1, m)"
ch4.full.analytic.projection.task2_reach_err_max:
  value: 0.00975780001726817
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 281937b, analytic models, deterministic (n=1, m)"
ch4.full.analytic.projection.task2_switches:
  value: 17.0
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 281937b, analytic models, deterministic (n=1, 1)"
ch4.over.analytic.task1_err_after_1s:
  value: 0.0038089660672071908
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 281937b, analytic models, deterministic (n=1, m)"
ch4.over.analytic.task2_err_final:
  value: 0.15355339059327497
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 281937b, analytic models, deterministic (n=1, m)"
ch4.over.analytic.task2_err_min:
  value: 0.15355339059327489
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 281937b, analytic models, deterministic (n=1, m)"
ch4.over.analytic.task2_err_optimum:
  value: 0.15355339059327372
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 281937b, analytic models, deterministic (n=1, m)"
ch4.over.analytic.task2_gap_to_optimum:
  value: 1.2490009027033011e-15
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 281937b, analytic models, deterministic (n=1, m)"
ch4.under.analytic.n_reaches:
  value: 28.0
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 281937b, analytic models, deterministic (n=1, 1)"
ch4.under.analytic.reach_err_max:
  value: 0.009984922573238783
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 281937b, analytic models, deterministic (n=1, m)"
ch4.under.analytic.reach_time_mean:
  value: 0.7653571428571428
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 281937b, analytic models, deterministic (n=1, s)"
ch4.under.analytic.straightness_final:
  value: 1.0000055798372227
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 281937b, analytic models, deterministic (n=1, 1)"
ch4.under.analytic.straightness_first:
  value: 1.0000049228672974
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 281937b, analytic models, deterministic (n=1, 1)"
ch4.under.analytic.straightness_max:
  value: 1.0000081460225132
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 281937b, analytic models, deterministic (n=1, 1)"
#
# Learnt-model entries (LWPR, XCSF, their comparison): seeded and bit-identical from run to run
# here; rtol 0.05 because closed-loop learning amplifies last-digit differences of the numerical
# libraries between machines. A method regression moves them by far more.
ch4.under.lwpr.reach_err_max:
  value: 0.009955549583687408
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 9af94e3, learnt models (n=2, m)"
ch4.under.lwpr.deviation_improvement:
  value: 0.019677295948972762
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 9af94e3, learnt models (n=2, m)"
ch4.full.lwpr.projection.task1_err_after_1s:
  value: 0.026958914540070617
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 9af94e3, learnt models (n=2, m)"
ch4.over.lwpr.task1_err_after_1s:
  value: 0.09590905739313492
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 9af94e3, learnt models (n=2, m)"
ch4.over.lwpr.task2_gap_to_optimum:
  value: -0.006821917027660662
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 9af94e3, learnt models (n=2, m)"
ch4.bootstrap.lwpr.rfs_per_output_final:
  value: 460.8333333333333
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 9af94e3, learnt models (n=3, 1)"
ch4.bootstrap.lwpr.nmse_vel_final:
  value: 0.14553274254740023
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 9af94e3, learnt models (n=3, 1)"
ch4.bootstrap.lwpr.coverage_5000:
  value: 1.0
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 9af94e3, learnt models (n=3, 1)"
ch4.tuning.lwpr.table_4_1_nmse_ratio:
  value: 4.904073092509343
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 0f00f45, learnt models, the wider tuning grids of issue 10 (n=1, 1)"
ch4.under.xcsf.reach_err_max:
  value: 0.00998160523369712
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 9af94e3, learnt models (n=3, m)"
ch4.under.xcsf.deviation_final:
  value: 0.14840412179825227
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 9af94e3, learnt models (n=3, m)"
ch4.xcsf_reaching.xcsf.mae_x_final:
  value: 0.23162078146166976
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 9af94e3, learnt models (n=3, m/s)"
ch4.xcsf_reaching.xcsf.macro_ratio_after_before_compaction:
  value: 0.20697328167739693
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 9af94e3, learnt models (n=3, 1)"
ch4.xcsf_reaching.xcsf.goal_success_rate:
  value: 1.0
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 9af94e3, learnt models (n=3, 1)"
ch4.xcsf_kp.xcsf.goal_success_rate:
  value: 0.8631362889983579
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 9af94e3, learnt models (n=3, 1)"
ch4.compare.lwpr_vs_xcsf.reaching.xcsf_over_lwpr_nmse_reaching:
  value: 1.3060367578831027
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 9af94e3, learnt models (n=1, 1)"
ch4.compare.lwpr_vs_xcsf.random.lwpr_pos.nmse_vel_random:
  value: 0.1306151470742269
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 9af94e3, learnt models (n=1, 1)"
#
# The raw reading of Table 4.1 (norm_in 1, model lwpr_raw; issue 10), same tolerances.
ch4.under.lwpr_raw.reach_err_max:
  value: 0.009970835373681913
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 0f00f45, learnt models (n=2, m)"
ch4.under.lwpr_raw.deviation_improvement:
  value: 0.06677663996957209
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 0f00f45, learnt models (n=2, m)"
ch4.full.lwpr_raw.projection.task1_err_after_1s:
  value: 0.019891525012703335
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 0f00f45, learnt models (n=2, m)"
ch4.over.lwpr_raw.task1_err_after_1s:
  value: 0.005089772372961301
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 0f00f45, learnt models (n=2, m)"
ch4.over.lwpr_raw.task2_gap_to_optimum:
  value: 0.000480110405844586
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 0f00f45, learnt models (n=2, m)"
ch4.bootstrap.lwpr_raw.rfs_per_output_final:
  value: 4159.35
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 0f00f45, learnt models (n=20, 1)"
ch4.bootstrap.lwpr_raw.nmse_vel_final:
  value: 0.02356322700698298
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 0f00f45, learnt models (n=20, 1)"
ch4.bootstrap.lwpr_raw.coverage_5000:
  value: 1.0
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 0f00f45, learnt models (n=20, 1)"
ch4.tuning.lwpr_raw.table_4_1_nmse_ratio:
  value: 3.0404743283893674
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 0f00f45, learnt models (n=1, 1)"
ch4.compare.lwpr_raw_vs_xcsf.reaching.xcsf_over_lwpr_nmse_reaching:
  value: 0.12018173752101416
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 0f00f45, learnt models (n=1, 1)"
ch4.compare.lwpr_raw_vs_xcsf.random.lwpr_raw_pos.nmse_vel_random:
  value: 0.08809614697097434
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 0f00f45, learnt models (n=1, 1)"
ch6.id_bootstrap.lwpr.n_samples_final:
  value: 6000.0
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 1a216c7, learnt models (n=2, 1)"
ch6.id_bootstrap.lwpr.nmae_tau1_change_last_window:
  value: 0.05172713380131527
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 1a216c7, learnt models (n=2, 1)"
ch6.id_bootstrap.lwpr.nmae_tau1_final:
  value: 0.24759104547289768
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 1a216c7, learnt models (n=2, 1)"
ch6.id_bootstrap.lwpr.nmse_tau1_final:
  value: 0.4351821463541581
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 1a216c7, learnt models (n=2, 1)"
ch6.id_bootstrap.lwpr.nmse_tau2_final:
  value: 0.6044132867891845
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 1a216c7, learnt models (n=2, 1)"
ch6.id_bootstrap.lwpr.nmse_tau3_final:
  value: 0.9790879603356273
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 1a216c7, learnt models (n=2, 1)"
ch6.id_bootstrap.lwpr.rfs_growth_last_window:
  value: 0.5218790218790219
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 1a216c7, learnt models (n=2, 1)"
ch6.id_bootstrap.lwpr.rfs_per_output_final:
  value: 60.0
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 1a216c7, learnt models (n=2, 1)"
ch6.tasks.analytic.ee_err_max:
  value: 3.036592639800983e-05
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 3083c92 + the Fig 6.2-6.4 stage, analytic ID, deterministic (n=1, m)"
ch6.tasks.analytic.ee_err_mean:
  value: 2.544409544614593e-06
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 3083c92 + the Fig 6.2-6.4 stage, analytic ID, deterministic (n=1, m)"
ch6.tasks.analytic.wrist_movements:
  value: 1.0
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 3083c92 + the Fig 6.2-6.4 stage, analytic ID, deterministic (n=1, 1)"
ch6.xcsf_id.xcsf.macro_final:
  value: 748.0
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 94778f5, learnt models (n=1, 1)"
ch6.xcsf_id.xcsf.macro_growth_last_window:
  value: 1.0606060606060606
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 94778f5, learnt models (n=1, 1)"
ch6.xcsf_id.xcsf.mae_tau1_final:
  value: 3.162500488479765
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 94778f5, learnt models (n=1, N m)"
ch6.xcsf_id.xcsf.mae_tau2_final:
  value: 0.9346755363899851
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 94778f5, learnt models (n=1, N m)"
ch6.xcsf_id.xcsf.mae_tau3_final:
  value: 0.0743971626498877
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 94778f5, learnt models (n=1, N m)"
ch6.xcsf_id.xcsf.micro_share_final:
  value: 0.847
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 94778f5, learnt models (n=1, 1)"
ch6.xcsf_id.xcsf.skipped_share:
  value: 0.05516666666666667
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 94778f5, learnt models (n=1, 1)"
ch6.perturb.analytic.force_check_max_diff:
  value: 7.088547964785382e-16
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 9b00bdd + the Fig 6.7-6.8 stage, analytic ID, deterministic (n=1, m)"
ch6.perturb.analytic.force_dev_max:
  value: 0.4591758651363473
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 9b00bdd + the Fig 6.7-6.8 stage, analytic ID, deterministic (n=1, m)"
ch6.perturb.analytic.force_reaches:
  value: 0.0
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 9b00bdd + the Fig 6.7-6.8 stage, analytic ID, deterministic (n=1, 1)"
ch6.perturb.analytic.free_dev_max:
  value: 0.0034664467902832397
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 9b00bdd + the Fig 6.7-6.8 stage, analytic ID, deterministic (n=1, m)"
ch6.perturb.analytic.free_reach_time:
  value: 1.3542857142857143
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 9b00bdd + the Fig 6.7-6.8 stage, analytic ID, deterministic (n=1, s)"
ch6.perturb.analytic.free_reaches:
  value: 7.0
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 9b00bdd + the Fig 6.7-6.8 stage, analytic ID, deterministic (n=1, 1)"
ch7.scaling.analytic.median_error_m:
  value: 6.297392685543702e-08
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 01e6917 with the ch7 stage, the exact Jacobians' reach at 10 joints, deterministic (n=1, m)"
ch7.scaling.analytic.p90_error_m:
  value: 0.00015956367912158792
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 01e6917 with the ch7 stage, the exact Jacobians' reach at 10 joints, deterministic (n=1, m)"
ch7.scaling.analytic.reached_fraction:
  value: 1.0
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of 01e6917 with the ch7 stage, the exact Jacobians' reach at 10 joints, deterministic (n=1, 1)"
ch7.scaling.lwpr-random.jacobian_error:
  value: 0.8857448924373728
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 01e6917 with the ch7 stage, learnt models at 10 joints (n=1, 1)"
ch7.scaling.lwpr_composed-random.jacobian_error:
  value: 0.5975146839614485
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 01e6917 with the ch7 stage, learnt models at 10 joints (n=1, 1)"
ch7.scaling.lwpr_composed-babbling.jacobian_error:
  value: 0.921396055811056
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of 01e6917 with the ch7 stage, learnt models at 10 joints (n=1, 1)"
ch7.simulator.reach_dof17.analytic.median_error_m:
  value: 1.9735167404731763e-07
  rtol: 1.0e-06
  atol: 1.0e-08
  source: "quick run of the ch7 backends (issue 28 §2), the exact Jacobians' reach at 17 joints on PyBullet's simulator, deterministic (n=1, m)"
ch7.robot.reach_dof10.analytic.median_error_m:
  value: 0.00037967050627417517
  rtol: 1.0e-06
  atol: 1.0e-09
  source: "quick run of the ch7 backends (issue 28 §2), the exact Jacobians' reach at 10 joints on the robot backend, deterministic (n=1, m)"
ch7.simulator.reach_dof17.lwpr_composed-random.median_error_m:
  value: 0.0004932445700591288
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of the ch7 backends (issue 28 §2), learnt per-sub-chain models at 17 joints on the simulator (n=1, m)"
ch7.robot.reach_dof10.lwpr_composed-random.median_error_m:
  value: 0.0017834657700850243
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of the ch7 backends (issue 28 §2), learnt per-sub-chain models at 10 joints on the robot backend (n=1, m)"
ch5.vision.learn.lwpr@hand_off.error_vision_over_encoders:
  value: 0.7104851129511037
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of the vision stage (issue 29), LWPR learnt from 10 s of babbling seen by the cameras over from the encoders, the body with the hand off (n=1)"
ch5.vision.circle.vision-lwpr@hand_off.seen_over_raw:
  value: 0.430358605989147
  rtol: 5.0e-02
  atol: 1.0e-06
  source: "quick run of the vision stage (issue 29), the loop's filtered estimate over the raw delayed one on the circle closed on vision (n=1)"
ch5.vision.compare.vision-lwpr@hand_off.numpad_keys_pressed_vision_minus_encoders:
  value: 4.0
  rtol: 0.0
  atol: 0.0
  source: "quick run of the vision stage (issue 29), the numpad closed on vision against the encoders on the body with the hand off: all 4 keys against none (n=1)"
