# Per-rule resources (issue 30 §3), applied by the Snakefile to every rule it names:
# mem_mb (MB) and runtime (minutes) from the largest measurement over the rule's
# benchmark files (measured: files, max_s = wall seconds, max_rss_mb = peak resident MB).
# Made by:
#   redlearn resources --from /work/clone6/results/full --from /tmp/cold_bench > workflow/resources.yaml
# Margin: mem_mb = 1.5 x max_rss_mb + 500 MB, rounded up to 100 MB;
#         runtime = max(5, ceil(3 x max_s / 60)) minutes
# The runs: /work/clone6/results/full, the full profile of 6c3eebb (964 jobs, started warm: wall
# times only, a warm job's max_rss is the waiting process's, ~26 MB); /tmp/cold_bench, 134 of those
# jobs rerun cold (REDLEARN_WARM=off, the tree of 6ea0be4) on 2026-12-24, for each rule and
# learner/model/reading the slowest of the full run: their memory (100-710 MB). The 1.5 covers
# Snakemake's sampling of max_rss (a job's true peak, by GNU time, was up to 35 % above it) and
# other seeds and machines; the 500 MB the two Snakemake processes beside the script in a Slurm
# job (the job step's and srun's, ~177 MB each), which count against its --mem.
# A rule left out keeps default-resources (profiles/slurm/config.yaml). Do not edit: make again.
aggregate_metrics:
  mem_mb: 700
  runtime: 5
  measured: {files: 2, max_s: 0.79, max_rss_mb: 128.34}
ch4_compare_data:
  mem_mb: 1000
  runtime: 5
  measured: {files: 6, max_s: 4.08, max_rss_mb: 321.34}
ch4_compare_run:
  mem_mb: 1000
  runtime: 5
  measured: {files: 6, max_s: 13.61, max_rss_mb: 323.30}
ch4_compare_summary:
  mem_mb: 800
  runtime: 5
  measured: {files: 2, max_s: 2.71, max_rss_mb: 182.11}
ch4_full:
  mem_mb: 1200
  runtime: 5
  measured: {files: 20, max_s: 7.47, max_rss_mb: 418.96}
ch4_lwpr_ablation:
  mem_mb: 1200
  runtime: 5
  measured: {files: 22, max_s: 7.75, max_rss_mb: 455.15}
ch4_lwpr_ablation_summary:
  mem_mb: 800
  runtime: 5
  measured: {files: 2, max_s: 2.28, max_rss_mb: 172.99}
ch4_lwpr_bootstrap_summary:
  mem_mb: 800
  runtime: 5
  measured: {files: 4, max_s: 1.71, max_rss_mb: 164.46}
ch4_lwpr_bootstrap_trial:
  mem_mb: 1000
  runtime: 5
  measured: {files: 62, max_s: 7.09, max_rss_mb: 304.50}
ch4_lwpr_model:
  mem_mb: 1000
  runtime: 5
  measured: {files: 22, max_s: 8.18, max_rss_mb: 322.14}
ch4_lwpr_readings_figure:
  mem_mb: 800
  runtime: 5
  measured: {files: 2, max_s: 1.84, max_rss_mb: 165.50}
ch4_lwpr_tuning_stage:
  mem_mb: 1100
  runtime: 5
  measured: {files: 10, max_s: 18.43, max_rss_mb: 350.95}
ch4_lwpr_tuning_table:
  mem_mb: 1100
  runtime: 5
  measured: {files: 4, max_s: 3.23, max_rss_mb: 353.99}
ch4_over:
  mem_mb: 1100
  runtime: 5
  measured: {files: 20, max_s: 8.54, max_rss_mb: 394.72}
ch4_random_data:
  mem_mb: 700
  runtime: 5
  measured: {files: 41, max_s: 1.52, max_rss_mb: 103.46}
ch4_ssgpr_model:
  mem_mb: 900
  runtime: 5
  measured: {files: 11, max_s: 7.16, max_rss_mb: 258.81}
ch4_under:
  mem_mb: 1100
  runtime: 5
  measured: {files: 20, max_s: 2.97, max_rss_mb: 389.42}
ch4_under_xcsf:
  mem_mb: 1100
  runtime: 5
  measured: {files: 21, max_s: 24.59, max_rss_mb: 358.51}
ch4_xcsf_data:
  mem_mb: 700
  runtime: 5
  measured: {files: 41, max_s: 0.79, max_rss_mb: 99.47}
ch4_xcsf_iid:
  mem_mb: 1000
  runtime: 5
  measured: {files: 21, max_s: 3.54, max_rss_mb: 293.59}
ch4_xcsf_kp:
  mem_mb: 1100
  runtime: 5
  measured: {files: 21, max_s: 3.15, max_rss_mb: 346.88}
ch4_xcsf_kp_summary:
  mem_mb: 800
  runtime: 5
  measured: {files: 2, max_s: 2.02, max_rss_mb: 174.16}
ch4_xcsf_reaching:
  mem_mb: 1000
  runtime: 5
  measured: {files: 21, max_s: 9.93, max_rss_mb: 320.26}
ch4_xcsf_summary:
  mem_mb: 800
  runtime: 5
  measured: {files: 2, max_s: 1.98, max_rss_mb: 188.81}
ch4_xcsf_under_summary:
  mem_mb: 900
  runtime: 5
  measured: {files: 2, max_s: 7.49, max_rss_mb: 243.17}
ch5_board_run:
  mem_mb: 1100
  runtime: 5
  measured: {files: 46, max_s: 5.29, max_rss_mb: 340.47}
ch5_init_data:
  mem_mb: 700
  runtime: 5
  measured: {files: 4, max_s: 0.76, max_rss_mb: 100.01}
ch5_init_model:
  mem_mb: 1000
  runtime: 5
  measured: {files: 13, max_s: 10.25, max_rss_mb: 302.21}
ch5_init_summary:
  mem_mb: 800
  runtime: 5
  measured: {files: 2, max_s: 2.77, max_rss_mb: 168.21}
ch5_init_sweep:
  mem_mb: 1100
  runtime: 5
  measured: {files: 4, max_s: 14.50, max_rss_mb: 386.53}
ch5_refine_run:
  mem_mb: 1100
  runtime: 5
  measured: {files: 8, max_s: 11.58, max_rss_mb: 386.30}
ch5_stiffness_run:
  mem_mb: 1000
  runtime: 5
  measured: {files: 11, max_s: 1.80, max_rss_mb: 310.19}
ch5_tasks_figure:
  mem_mb: 900
  runtime: 5
  measured: {files: 2, max_s: 2.92, max_rss_mb: 266.06}
ch5_tasks_run:
  mem_mb: 1100
  runtime: 5
  measured: {files: 25, max_s: 8.50, max_rss_mb: 341.41}
ch5_vision_accuracy:
  mem_mb: 800
  runtime: 5
  measured: {files: 2, max_s: 6.08, max_rss_mb: 200.00}
ch5_vision_data:
  mem_mb: 1000
  runtime: 5
  measured: {files: 7, max_s: 55.65, max_rss_mb: 269.98}
ch5_vision_figures:
  mem_mb: 900
  runtime: 5
  measured: {files: 2, max_s: 2.87, max_rss_mb: 259.00}
ch5_vision_learn:
  mem_mb: 1100
  runtime: 5
  measured: {files: 7, max_s: 13.23, max_rss_mb: 352.29}
ch5_vision_run:
  mem_mb: 1100
  runtime: 5
  measured: {files: 73, max_s: 45.94, max_rss_mb: 348.22}
ch5_xcsf_model:
  mem_mb: 1000
  runtime: 5
  measured: {files: 7, max_s: 5.52, max_rss_mb: 293.73}
ch6_data:
  mem_mb: 1000
  runtime: 5
  measured: {files: 31, max_s: 1.59, max_rss_mb: 278.38}
ch6_id_bootstrap_summary:
  mem_mb: 800
  runtime: 5
  measured: {files: 2, max_s: 1.57, max_rss_mb: 161.33}
ch6_id_bootstrap_trial:
  mem_mb: 1000
  runtime: 5
  measured: {files: 11, max_s: 3.32, max_rss_mb: 296.14}
ch6_joint_seed:
  mem_mb: 1400
  runtime: 5
  measured: {files: 6, max_s: 13.72, max_rss_mb: 569.02}
ch6_perturb_analytic:
  mem_mb: 1000
  runtime: 5
  measured: {files: 2, max_s: 1.75, max_rss_mb: 317.43}
ch6_perturb_run:
  mem_mb: 1200
  runtime: 5
  measured: {files: 18, max_s: 5.97, max_rss_mb: 433.06}
ch6_reading_id:
  mem_mb: 1100
  runtime: 5
  measured: {files: 22, max_s: 28.35, max_rss_mb: 369.77}
ch6_reading_joint:
  mem_mb: 1100
  runtime: 5
  measured: {files: 18, max_s: 10.13, max_rss_mb: 393.41}
ch6_reading_online:
  mem_mb: 1100
  runtime: 5
  measured: {files: 18, max_s: 16.69, max_rss_mb: 390.80}
ch6_reading_p2p:
  mem_mb: 1100
  runtime: 5
  measured: {files: 18, max_s: 6.90, max_rss_mb: 384.10}
ch6_reading_perturb:
  mem_mb: 1200
  runtime: 5
  measured: {files: 38, max_s: 13.35, max_rss_mb: 406.95}
ch6_reading_tasks:
  mem_mb: 1600
  runtime: 5
  measured: {files: 54, max_s: 16.77, max_rss_mb: 708.26}
ch6_reading_tasks_kin:
  mem_mb: 1100
  runtime: 5
  measured: {files: 33, max_s: 11.53, max_rss_mb: 380.36}
ch6_tasks_kin:
  mem_mb: 1400
  runtime: 5
  measured: {files: 12, max_s: 6.24, max_rss_mb: 541.46}
ch6_tasks_seed:
  mem_mb: 1500
  runtime: 5
  measured: {files: 6, max_s: 12.97, max_rss_mb: 615.18}
ch6_tasks_summary:
  mem_mb: 800
  runtime: 5
  measured: {files: 2, max_s: 1.78, max_rss_mb: 161.12}
ch6_xcsf_id:
  mem_mb: 1000
  runtime: 5
  measured: {files: 6, max_s: 10.06, max_rss_mb: 316.73}
ch6_xcsf_id_summary:
  mem_mb: 800
  runtime: 5
  measured: {files: 2, max_s: 1.31, max_rss_mb: 163.62}
ch6_xcsf_p2p:
  mem_mb: 1100
  runtime: 5
  measured: {files: 6, max_s: 3.66, max_rss_mb: 363.05}
ch7_backend_run:
  mem_mb: 1100
  runtime: 5
  measured: {files: 45, max_s: 38.18, max_rss_mb: 382.05}
ch7_backends_figure:
  mem_mb: 1000
  runtime: 5
  measured: {files: 2, max_s: 2.96, max_rss_mb: 313.22}
ch7_board_figure:
  mem_mb: 1000
  runtime: 5
  measured: {files: 3, max_s: 1.93, max_rss_mb: 282.29}
ch7_board_run:
  mem_mb: 1200
  runtime: 5
  measured: {files: 31, max_s: 25.75, max_rss_mb: 421.29}
ch7_scaling_run:
  mem_mb: 1100
  runtime: 5
  measured: {files: 100, max_s: 66.14, max_rss_mb: 381.76}
ch7_scaling_summary:
  mem_mb: 800
  runtime: 5
  measured: {files: 2, max_s: 2.28, max_rss_mb: 169.13}
claims:
  mem_mb: 700
  runtime: 5
  measured: {files: 2, max_s: 0.60, max_rss_mb: 126.62}
notebook_ch4:
  mem_mb: 1200
  runtime: 5
  measured: {files: 2, max_s: 10.37, max_rss_mb: 446.68}
notebook_ch5:
  mem_mb: 1200
  runtime: 5
  measured: {files: 2, max_s: 8.98, max_rss_mb: 440.14}
notebook_ch6:
  mem_mb: 1400
  runtime: 5
  measured: {files: 2, max_s: 9.57, max_rss_mb: 549.61}
notebook_ch7:
  mem_mb: 1200
  runtime: 5
  measured: {files: 2, max_s: 8.95, max_rss_mb: 410.56}
