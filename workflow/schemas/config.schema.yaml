# JSON schema (draft-07) of workflow/config/<profile>.yaml.
#
# Defaults are the values of full.yaml (tests/test_config.py checks that they agree).
# Every object rejects unknown keys (additionalProperties: false), so a typo stops the
# pipeline before any job runs. The Snakefile calls redlearn.config.validate_config, which
# fills the defaults and names the offending key in its message (e.g. 'ch4.under.kp').
$schema: "http://json-schema.org/draft-07/schema#"
title: redlearn pipeline configuration
type: object
additionalProperties: false
definitions:
  positive:
    type: number
    exclusiveMinimum: 0
  control_period:
    description: a control period, s (the thesis's is 0.01; over 0.1 s is not a control loop)
    type: number
    exclusiveMinimum: 0
    maximum: 0.1
  physics_step:
    description: a physics and joint-controller step, s (at most the 10 ms control period)
    type: number
    exclusiveMinimum: 0
    maximum: 0.01
  nonnegative:
    type: number
    minimum: 0
  point2:
    description: a point of the x-y plane, m
    type: array
    items: {type: number}
    minItems: 2
    maxItems: 2
  posture:
    description: joint angles, rad (one per joint)
    type: array
    items: {type: number}
    minItems: 1
  positive_list:
    type: array
    items: {$ref: "#/definitions/positive"}
    minItems: 1

  gains4:
    description: one non-negative gain per arm joint
    type: array
    items: {$ref: "#/definitions/nonnegative"}
    minItems: 4
    maxItems: 4
  positive4:
    description: one positive value per arm joint
    type: array
    items: {$ref: "#/definitions/positive"}
    minItems: 4
    maxItems: 4
  chain_gains:
    description: one non-negative value per joint of each sub-chain of iCub's upper body (both arms take the arm's; redlearn.sim.icub_body_backend.joint_gains)
    type: object
    additionalProperties: false
    required: [torso, arm, neck]
    properties:
      torso: {type: array, items: {$ref: "#/definitions/nonnegative"}, minItems: 3, maxItems: 3}
      arm: {type: array, items: {$ref: "#/definitions/nonnegative"}, minItems: 7, maxItems: 7}
      neck: {type: array, items: {$ref: "#/definitions/nonnegative"}, minItems: 3, maxItems: 3}
  chain_positive:
    description: one positive value per joint of each sub-chain of iCub's upper body (both arms take the arm's)
    type: object
    additionalProperties: false
    required: [torso, arm, neck]
    properties:
      torso: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 3, maxItems: 3}
      arm: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 7, maxItems: 7}
      neck: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 3, maxItems: 3}
  icub_point:
    description: a controlled point of the iCub arm
    type: object
    additionalProperties: false
    required: [link, offset]
    properties:
      link: {type: string, minLength: 1}
      offset:
        description: m, in the link's frame
        type: array
        items: {type: number}
        minItems: 3
        maxItems: 3
  seed_list:
    type: array
    items:
      type: integer
      minimum: 0
    minItems: 1
    uniqueItems: true
  lwpr_grids:
    description: candidate values of swept LWPR parameters (§4.2.1)
    type: object
    additionalProperties: false
    properties:
      init_D: {$ref: "#/definitions/positive_list"}
      w_gen:
        type: array
        items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
        minItems: 1
      penalty: {$ref: "#/definitions/positive_list"}
      init_alpha: {$ref: "#/definitions/positive_list"}
  lwpr_params:
    type: object
    additionalProperties: false
    properties:
      norm_in: {oneOf: [{$ref: "#/definitions/positive"}, {$ref: "#/definitions/positive_list"}]}
      norm_out: {oneOf: [{$ref: "#/definitions/positive"}, {$ref: "#/definitions/positive_list"}]}
      init_D: {oneOf: [{$ref: "#/definitions/positive"}, {$ref: "#/definitions/positive_list"}]}
      init_alpha: {oneOf: [{$ref: "#/definitions/positive"}, {$ref: "#/definitions/positive_list"}]}
      w_gen: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      w_prune: {type: number, exclusiveMinimum: 0}
      penalty: {$ref: "#/definitions/nonnegative"}
      diag_only: {type: boolean}
      update_D: {type: boolean}
      meta: {type: boolean}
      meta_rate: {$ref: "#/definitions/positive"}
      init_lambda: {type: number, exclusiveMinimum: 0, maximum: 1}
      final_lambda: {type: number, exclusiveMinimum: 0, maximum: 1}
      tau_lambda: {type: number, exclusiveMinimum: 0, maximum: 1}
      init_S2: {$ref: "#/definitions/positive"}
      add_threshold: {$ref: "#/definitions/positive"}
      kernel: {type: string, enum: [gaussian, bisquare]}

  lwpr_id_params:
    description: >-
      LWPR parameters of an inverse-dynamics model (Table 6.1): norm_in is one value per joint
      kind (q, q̇, q̈), used on every joint
    type: object
    additionalProperties: false
    required: [norm_in]
    properties:
      norm_in:
        type: array
        items: {$ref: "#/definitions/positive"}
        minItems: 3
        maxItems: 3
      norm_out: {oneOf: [{$ref: "#/definitions/positive"}, {$ref: "#/definitions/positive_list"}]}
      init_D: {oneOf: [{$ref: "#/definitions/positive"}, {$ref: "#/definitions/positive_list"}]}
      init_alpha: {oneOf: [{$ref: "#/definitions/positive"}, {$ref: "#/definitions/positive_list"}]}
      w_gen: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      w_prune: {type: number, exclusiveMinimum: 0}
      penalty: {$ref: "#/definitions/nonnegative"}
      diag_only: {type: boolean}
      update_D: {type: boolean}
      meta: {type: boolean}
      meta_rate: {$ref: "#/definitions/positive"}
      init_lambda: {type: number, exclusiveMinimum: 0, maximum: 1}
      final_lambda: {type: number, exclusiveMinimum: 0, maximum: 1}
      tau_lambda: {type: number, exclusiveMinimum: 0, maximum: 1}
      init_S2: {$ref: "#/definitions/positive"}
      add_threshold: {$ref: "#/definitions/positive"}
      kernel: {type: string, enum: [gaussian, bisquare]}

  lwpr_id_overrides:
    description: LWPR parameters a chapter 6 reading changes from Table 6.1 (norm_in per joint kind)
    type: object
    additionalProperties: false
    properties:
      norm_in:
        type: array
        items: {$ref: "#/definitions/positive"}
        minItems: 3
        maxItems: 3
      norm_out: {oneOf: [{$ref: "#/definitions/positive"}, {$ref: "#/definitions/positive_list"}]}
      init_D: {oneOf: [{$ref: "#/definitions/positive"}, {$ref: "#/definitions/positive_list"}]}
      init_alpha: {oneOf: [{$ref: "#/definitions/positive"}, {$ref: "#/definitions/positive_list"}]}
      w_gen: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      w_prune: {type: number, exclusiveMinimum: 0}
      penalty: {$ref: "#/definitions/nonnegative"}
      update_D: {type: boolean}
      meta: {type: boolean}
      add_threshold: {$ref: "#/definitions/positive"}
      kernel: {type: string, enum: [gaussian, bisquare]}
  ssgpr_params:
    description: >-
      SSGPR keyword arguments (redlearn.learners.ssgpr.SSGPR); a missing one keeps the
      learner's default (null length_scale, signal_std, noise_std: fitted at the end of the
      warm-up by the marginal likelihood)
    type: object
    additionalProperties: false
    properties:
      n_features: {type: integer, minimum: 2, multipleOf: 2}
      length_scale:
        oneOf: [{type: "null"}, {$ref: "#/definitions/positive"},
                {$ref: "#/definitions/positive_list"}]
      signal_std: {oneOf: [{type: "null"}, {$ref: "#/definitions/positive"}]}
      noise_std: {oneOf: [{type: "null"}, {$ref: "#/definitions/positive"}]}
      forgetting: {type: number, exclusiveMinimum: 0, maximum: 1}
      encoding: {type: string, enum: [raw, sincos]}
      angle_dims:
        oneOf: [{type: "null"}, {type: array, items: {type: integer, minimum: 0}, minItems: 1}]
      warmup: {type: integer, minimum: 0}
      fit_samples: {type: integer, minimum: 2}
      fit_maxiter: {type: integer, minimum: 1}
      noise_floor: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  semiparametric_params:
    description: >-
      SemiparametricID keyword arguments (redlearn.learners.semiparametric): the rigid-body
      model's RLS and the SSGPR of its residual
    type: object
    additionalProperties: false
    properties:
      prior_std: {$ref: "#/definitions/positive"}
      forgetting: {type: number, exclusiveMinimum: 0, maximum: 1}
      residual_inputs: {type: string, enum: [all, q, none]}
      residual_start: {type: integer, minimum: 0}
      residual_std: {$ref: "#/definitions/positive"}
      residual_params: {$ref: "#/definitions/ssgpr_params"}
  learner_stage:
    description: a chapter 6 learner's settings of one stage
    type: object
    additionalProperties: false
    properties:
      trials: {type: integer, minimum: 1}
      eval_every: {type: integer, minimum: 1}

properties:
  profile:
    description: name of the profile; outputs go to <results_dir>/<profile>/
    type: string
    pattern: "^[A-Za-z0-9_-]+$"
    default: full
  results_dir:
    description: root folder of all outputs
    type: string
    minLength: 1
    default: results
  force:
    description: run a configuration even when redlearn.budget estimates it over budget_cpu_hours or this machine's memory (--config force=true)
    type: boolean
    default: false
  budget_cpu_hours:
    description: the job time (CPU-hours, redlearn.budget's estimate from the full profile's measured job-seconds) over which a configuration stops before any job unless force is true
    type: number
    exclusiveMinimum: 0
    default: 24

  robot:
    description: ARBORIS simplearm (§4.1, Fig 4.1)
    type: object
    additionalProperties: false
    default: {}
    properties:
      lengths:
        description: link lengths, m
        $ref: "#/definitions/positive_list"
        default: [0.50, 0.40, 0.20]
      masses:
        description: link masses, kg
        $ref: "#/definitions/positive_list"
        default: [1.0, 0.8, 0.2]
      gravity:
        description: m/s², along -y (0 switches gravity off)
        $ref: "#/definitions/nonnegative"
        default: 9.81

  sim:
    type: object
    additionalProperties: false
    default: {}
    properties:
      dt:
        description: integration step, s (§4.1)
        $ref: "#/definitions/control_period"
        default: 0.01

  control:
    type: object
    additionalProperties: false
    default: {}
    properties:
      sv_tol:
        description: singular values at or below this are truncated (Eq. 1.28-1.30)
        $ref: "#/definitions/positive"
        default: 1.0e-6
      damping:
        description: damped least squares factor; 0 = plain pseudo-inverse
        $ref: "#/definitions/nonnegative"
        default: 0.0

  ch4:
    description: chapter 4, task combination (§4.3)
    type: object
    additionalProperties: false
    default: {}
    properties:
      models:
        description: kinematic models run in chapter 4
        type: array
        items:
          type: string
          enum: [analytic, lwpr, lwpr_raw, xcsf, ssgpr]
        minItems: 1
        uniqueItems: true
        default: [analytic, lwpr, lwpr_raw, xcsf, ssgpr]
      seeds:
        description: seeds of the analytic runs, one job per seed
        type: array
        items:
          type: integer
          minimum: 0
        minItems: 1
        uniqueItems: true
        default: [0]

      lwpr:
        description: LWPR forward-kinematics models (§3.1.1, §4.2-4.3)
        type: object
        additionalProperties: false
        default: {}
        properties:
          seeds:
            description: one bootstrap and one control job per seed
            $ref: "#/definitions/seed_list"
            default: [0, 1, 2, 3, 4]
          params:
            description: LWPR parameters (Table 4.1); the others keep the library defaults
            $ref: "#/definitions/lwpr_params"
            default:
              norm_in: 6.283185307179586
              init_D: 20.0
              update_D: true
              init_alpha: 10000.0
              w_gen: 0.5
              penalty: 1.0e-6
              meta: false
          bootstrap_under:
            description: random samples learnt before §4.3.1
            type: integer
            minimum: 1
            default: 2000
          bootstrap_combined:
            description: random samples learnt before §4.3.2-4.3.3 (the Fig 4.2 budget)
            type: integer
            minimum: 1
            default: 50000
          learn_during_control:
            description: the models keep learning from the measured positions during control
            type: boolean
            default: true
          feedback:
            description: >-
              the task position ξ the controllers close the loop on: the simulator's measured
              one, or the model's own prediction ξ̂ (§3.4, "perceived at another position")
            type: string
            enum: [measured, model]
            default: measured
          readings:
            description: >-
              readings of Table 4.1's input normalisation, each an LWPR model of ch4.models
              (its name) with the parameters it changes in `params` and, optionally, its own
              tuning grids
            type: object
            additionalProperties: false
            default:
              lwpr: {label: as_printed, params: {norm_in: 6.283185307179586}}
              lwpr_raw:
                label: raw
                params: {norm_in: 1.0}
                tuning_values: {init_D: [0.125, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 40.0, 80.0]}
                trials: 20
            patternProperties:
              "^lwpr(_[a-z0-9]+)?$":
                type: object
                additionalProperties: false
                required: [label, params]
                properties:
                  label: {type: string, pattern: "^[A-Za-z0-9_]+$"}
                  params: {$ref: "#/definitions/lwpr_params"}
                  tuning_values: {$ref: "#/definitions/lwpr_grids"}
                  trials:
                    description: Fig 4.2 trials of this reading (default ch4.bootstrap.trials)
                    type: integer
                    minimum: 1

      ssgpr:
        description: >-
          SSGPR forward-kinematics models (not in the thesis), model ssgpr of ch4.models: run in
          the §4.3 cases where the LWPR readings run, with ch4.lwpr's bootstrap lengths
          (bootstrap_under, bootstrap_combined), learn_during_control and feedback
        type: object
        additionalProperties: false
        default: {}
        properties:
          seeds:
            description: one bootstrap and one control job per seed (its models' random features too)
            $ref: "#/definitions/seed_list"
            default: [0, 1, 2, 3, 4]
          params:
            description: >-
              SSGPR keyword arguments of both points' models (3 inputs q, 2 outputs ξ); the
              warm-up at most ch4.lwpr.bootstrap_under, angle_dims indices of q (0-2)
            $ref: "#/definitions/ssgpr_params"
            default:
              n_features: 300
              length_scale: null
              signal_std: null
              noise_std: null
              forgetting: 1.0
              encoding: sincos
              angle_dims: [0, 1, 2]
              warmup: 1000
              fit_samples: 1000
              fit_maxiter: 200
              noise_floor: 1.0e-3

      xcsf:
        description: XCSF velocity-kinematics models (§3.1.2, §4.4)
        type: object
        additionalProperties: false
        default: {}
        properties:
          seeds:
            description: one run (job) per seed
            $ref: "#/definitions/seed_list"
            default: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]
          params:
            description: XCSF parameters (§4.4); the others keep the Java defaults
            type: object
            additionalProperties: false
            default: {max_pop: 350, eps0: 0.1, offset: 0.0, compaction_start: 100000}
            properties:
              max_pop: {type: integer, minimum: 2}
              eps0: {$ref: "#/definitions/positive"}
              offset: {$ref: "#/definitions/nonnegative"}
              compaction_start: {type: [integer, "null"], minimum: 0}
              compaction_type: {type: integer, enum: [1, 2, 3]}
              condition: {type: string, enum: [rotating, axis]}
              min_stretch: {$ref: "#/definitions/positive"}
              cover_range: {$ref: "#/definitions/nonnegative"}
              beta: {type: number, exclusiveMinimum: 0, maximum: 1}
              theta_ga: {type: integer, minimum: 0}
              rls_scale: {$ref: "#/definitions/positive"}
              closest_match: {type: boolean}
              n_closest: {type: integer, minimum: 1}
          reaching:
            description: Fig 4.8, online learning while reaching random goals
            type: object
            additionalProperties: false
            default: {}
            properties:
              iterations: {type: integer, minimum: 1, default: 150000}
              eval_every: {type: integer, minimum: 1, default: 2500}
              n_eval: {type: integer, minimum: 2, default: 1000}
              kp: {$ref: "#/definitions/positive", default: 5.0}
              precision: {$ref: "#/definitions/positive", default: 0.01}
              goal_timeout: {$ref: "#/definitions/positive", default: 10.0}
              exploration_std: {$ref: "#/definitions/nonnegative", default: 0.05}
          kp_versatility:
            description: Fig 4.9, the compacted model with several operational gains
            type: object
            additionalProperties: false
            default: {}
            properties:
              kps: {$ref: "#/definitions/positive_list", default: [2.0, 5.0, 10.0, 20.0]}
              duration: {$ref: "#/definitions/positive", default: 20.0}
              precision: {$ref: "#/definitions/positive", default: 0.01}
              goal_timeout: {$ref: "#/definitions/positive", default: 5.0}
              timeout_time_constants:
                description: >-
                  second protocol, the timeout max(goal_timeout, timeout_time_constants/K_p) s
                  (null: the fixed protocol only)
                oneOf: [{$ref: "#/definitions/positive"}, {type: "null"}]
                default: 25.0
              stall_window: {$ref: "#/definitions/positive", default: 1.0}
              stall_factor: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.9}
          under:
            description: Fig 4.10, the point-to-point task of §4.3.1 learnt from scratch
            type: object
            additionalProperties: false
            default: {}
            properties:
              duration: {$ref: "#/definitions/positive", default: 40.0}
              windows:
                type: array
                minItems: 1
                items:
                  type: array
                  items: {$ref: "#/definitions/nonnegative"}
                  minItems: 2
                  maxItems: 2
                default: [[0.0, 4.0], [4.0, 8.0], [12.0, 16.0], [36.0, 40.0]]
              exploration_std: {$ref: "#/definitions/nonnegative", default: 0.05}
          iid:
            description: >-
              Fig 4.8's learner, iterations, compaction and evaluation on i.i.d. random samples
            type: object
            additionalProperties: false
            default: {}
            properties:
              qdot_max: {$ref: "#/definitions/positive", default: 1.0}

      compare:
        description: §4.5 / §7.2.1, LWPR and XCSF on identical data
        type: object
        additionalProperties: false
        default: {}
        properties:
          seeds: {$ref: "#/definitions/seed_list", default: [0, 1, 2, 3, 4]}
          n_samples: {type: integer, minimum: 1, default: 50000}
          checkpoints:
            type: array
            items: {type: integer, minimum: 1}
            minItems: 1
            default: [1000, 2000, 5000, 10000, 20000, 50000]
          n_test: {type: integer, minimum: 2, default: 2000}
          kp: {$ref: "#/definitions/positive", default: 5.0}
          precision: {$ref: "#/definitions/positive", default: 0.01}
          goal_timeout: {$ref: "#/definitions/positive", default: 10.0}
          xcsf_sizes:
            type: array
            items: {type: integer, minimum: 2}
            minItems: 1
            default: [350, 1000]

      ablation:
        description: >-
          §4.3.2-4.3.3 with each LWPR reading's models, one change at a time from the §4.3 run:
          the bootstrap length, the feedback, learning during control
        type: object
        additionalProperties: false
        default: {}
        properties:
          seeds: {$ref: "#/definitions/seed_list", default: [0, 1, 2, 3, 4]}
          cases:
            type: array
            items: {type: string, enum: [full, over]}
            minItems: 1
            uniqueItems: true
            default: [full, over]
          bootstraps:
            description: random samples before control (feedback and learning as the §4.3 run)
            type: array
            items: {type: integer, minimum: 1}
            uniqueItems: true
            default: [5000, 10000, 20000, 50000, 100000, 200000]
          variants:
            description: >-
              name -> what it changes, at ch4.lwpr.bootstrap_combined samples
            type: object
            default:
              feedback_model: {feedback: model}
              no_learning: {learn: false}
              feedback_model_no_learning: {feedback: model, learn: false}
            additionalProperties: false
            patternProperties:
              "^[a-z][a-z0-9_]*$":
                type: object
                additionalProperties: false
                minProperties: 1
                properties:
                  feedback: {type: string, enum: [measured, model]}
                  learn: {type: boolean}

      bootstrap:
        description: Fig 4.2 (§4.2.2), NMSE of the velocity prediction and receptive fields
        type: object
        additionalProperties: false
        default: {}
        properties:
          trials:
            description: one job per trial
            type: integer
            minimum: 1
            default: 40
          checkpoints:
            description: numbers of random samples at which the model is evaluated
            type: array
            items: {type: integer, minimum: 1}
            minItems: 1
            uniqueItems: true
            default: [100, 200, 500, 1000, 2000, 5000, 10000, 20000, 50000]
          coverage_at:
            description: checkpoint at which the coverage claim is judged (one of checkpoints)
            type: integer
            minimum: 1
            default: 5000
          n_test:
            description: held-out random configurations
            type: integer
            minimum: 2
            default: 2000
          qdot:
            description: joint velocity on every joint for the velocity NMSE, rad/s
            $ref: "#/definitions/positive"
            default: 1.0

      tuning:
        description: §4.2.1 / Table 4.1, LWPR parameters tuned one at a time
        type: object
        additionalProperties: false
        default: {}
        properties:
          seeds:
            $ref: "#/definitions/seed_list"
            default: [0, 1]
          n_samples:
            type: integer
            minimum: 1
            default: 10000
          n_test:
            type: integer
            minimum: 2
            default: 2000
          order:
            description: the parameters swept, in order (init_D first with update_D off)
            type: array
            items: {type: string, enum: [init_D, w_gen, penalty, init_alpha]}
            minItems: 1
            uniqueItems: true
            default: [init_D, w_gen, penalty, init_alpha]
          values:
            description: >-
              candidate values of each swept parameter (a reading's tuning_values replace
              them for that reading)
            $ref: "#/definitions/lwpr_grids"
            default:
              init_D: [5.0, 10.0, 20.0, 40.0, 80.0, 160.0, 320.0, 640.0, 1280.0, 2560.0]
              w_gen: [0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 0.9, 0.95, 0.98]
              penalty: [1.0e-10, 1.0e-9, 1.0e-8, 1.0e-7, 1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3]
              init_alpha: [0.001, 0.01, 0.1, 1.0, 10.0, 100.0, 1000.0, 10000.0, 100000.0, 1000000.0]

      under:
        description: under-constrained case (§4.3.1, Fig 4.3)
        type: object
        additionalProperties: false
        default: {}
        properties:
          kp:
            description: task gain, 1/s
            $ref: "#/definitions/positive"
            default: 5.0
          duration:
            description: simulated time, s
            $ref: "#/definitions/positive"
            default: 22.0
          start:
            description: initial end-effector position ξ1, m
            $ref: "#/definitions/point2"
            default: [0.10, 1.00]
          goal:
            description: end-effector goal ξ1†, m
            $ref: "#/definitions/point2"
            default: [0.20, 0.50]
          precision:
            description: a goal counts as reached within this distance, m
            $ref: "#/definitions/positive"
            default: 0.01
          ik_guess:
            description: initial guess of the IK placing ξ1 at `start`, rad
            $ref: "#/definitions/posture"
            default: [0.0, 0.6, 0.6]
          windows:
            description: time windows of Fig 4.3 (a)-(d), s
            type: array
            minItems: 1
            items:
              type: array
              items: {$ref: "#/definitions/nonnegative"}
              minItems: 2
              maxItems: 2
            default: [[0.0, 2.0], [2.0, 4.0], [6.0, 8.0], [20.0, 22.0]]

      full:
        description: fully constrained case (§4.3.2, Fig 4.4-4.5)
        type: object
        additionalProperties: false
        default: {}
        properties:
          kp:
            $ref: "#/definitions/positive"
            default: 5.0
          duration:
            $ref: "#/definitions/positive"
            default: 10.0
          task1_goal:
            description: end-effector goal, m
            $ref: "#/definitions/point2"
            default: [0.20, 0.50]
          task2_goals:
            description: wrist x goals, reached alternately, m
            type: array
            items: {type: number}
            minItems: 1
            default: [0.10, 0.30]
          precision:
            $ref: "#/definitions/positive"
            default: 0.01
          initial_distance:
            description: initial end-effector error, m
            $ref: "#/definitions/positive"
            default: 0.65
          initial_posture:
            $ref: "#/definitions/posture"
            default: [0.0, 0.6, 0.6]
          settle_time:
            description: task-1 errors are judged after this time, s (0 = from the start)
            $ref: "#/definitions/nonnegative"
            default: 1.0

      over:
        description: over-constrained case (§4.3.3, Fig 4.6-4.7)
        type: object
        additionalProperties: false
        default: {}
        properties:
          kp:
            $ref: "#/definitions/positive"
            default: 5.0
          duration:
            $ref: "#/definitions/positive"
            default: 10.0
          task1_goal:
            $ref: "#/definitions/point2"
            default: [0.20, 0.50]
          task2_goal:
            description: wrist goal, incompatible with task 1, m
            $ref: "#/definitions/point2"
            default: [0.45, 0.25]
          initial_distance:
            $ref: "#/definitions/positive"
            default: 0.65
          initial_posture:
            $ref: "#/definitions/posture"
            default: [0.0, 0.6, 0.6]
          settle_time:
            $ref: "#/definitions/nonnegative"
            default: 1.0

  ch5:
    description: chapter 5, the left arm of iCub (§5.1-5.4)
    type: object
    additionalProperties: false
    default: {}
    properties:
      models:
        description: learners of the fingertip and elbow kinematics in chapter 5
        type: array
        items: {type: string, enum: [lwpr, xcsf]}
        minItems: 1
        uniqueItems: true
        default: [lwpr, xcsf]
      lwpr:
        description: §5.2's LWPR models (the parameters it does not give keep Table 4.1's)
        type: object
        additionalProperties: false
        default: {}
        properties:
          params:
            allOf:
              - {$ref: "#/definitions/lwpr_params"}
              - required: [norm_in]
                properties:
                  norm_in: {$ref: "#/definitions/positive4"}
            default: {norm_in: [105.5, 160.8, 117.0, 111.5], init_D: 150.0, update_D: true,
                      init_alpha: 10000.0, w_gen: 0.2, penalty: 1.0e-6, meta: false}
      init:
        description: §5.2, the init_D sweep and the bootstraps of the fingertip and elbow models
        type: object
        additionalProperties: false
        default: {}
        properties:
          seeds: {description: one job per seed, $ref: "#/definitions/seed_list", default: [0, 1, 2]}
          readings:
            description: unit of q against norm_in in degrees (degrees, radians)
            type: array
            items: {type: string, enum: [degrees, radians]}
            minItems: 1
            uniqueItems: true
            default: [degrees, radians]
          reading:
            description: the reading of the models the later stages use
            type: string
            enum: [degrees, radians]
            default: degrees
          variants:
            description: >-
              the bootstraps run, each a model of the ledger (lwpr, or lwpr_<name>): the LWPR
              parameters it changes in ch5.lwpr.params
            type: object
            additionalProperties: false
            patternProperties:
              "^lwpr(_[A-Za-z0-9_]+)?$": {$ref: "#/definitions/lwpr_params"}
            minProperties: 1
            default: {lwpr: {}, lwpr_fixed_D: {update_D: false}}
          sweep:
            type: object
            additionalProperties: false
            default: {}
            properties:
              init_D: {$ref: "#/definitions/positive_list", default: [25.0, 50.0, 100.0, 150.0, 200.0, 300.0, 400.0]}
              n_samples: {description: random samples per bootstrap, type: integer, minimum: 10, default: 20000}
          samples:
            description: bootstrap samples of each model (the thesis - 5.10^4 and 3.10^4)
            type: object
            additionalProperties: false
            required: [fingertip, elbow]
            default: {fingertip: 50000, elbow: 30000}
            properties:
              fingertip: {type: integer, minimum: 10}
              elbow: {type: integer, minimum: 10}
          checkpoints:
            description: samples at which the models are evaluated
            type: array
            items: {type: integer, minimum: 1}
            minItems: 1
            default: [1000, 2000, 5000, 10000, 20000, 30000, 40000, 50000]
          n_test: {description: held-out random (q, q̇), type: integer, minimum: 10, default: 2000}
      arm:
        description: iCub v1 of example-robot-data, 4 joints (shoulder pitch, roll, yaw, elbow)
        type: object
        additionalProperties: false
        default: {}
        properties:
          limits_deg:
            description: (lower, upper) of each arm joint, degrees; spans = the thesis's norm_in
            type: array
            items:
              type: array
              items: {type: number}
              minItems: 2
              maxItems: 2
            minItems: 4
            maxItems: 4
            default: [[-95.0, 10.5], [0.0, 160.8], [-37.0, 80.0], [5.5, 117.0]]
          locked:
            description: posture of the locked joints (unlisted ones at 0)
            type: array
            items:
              type: object
              additionalProperties: false
              required: [joint, angle]
              properties:
                joint: {description: a joint of the URDF, type: string, minLength: 1}
                angle: {description: rad, type: number}
            default: []
          points:
            description: the controlled points, each a URDF link and an offset in its frame
            type: object
            additionalProperties: false
            required: [fingertip, elbow]
            default:
              fingertip: {link: l_hand, offset: [0.0625, 0.0, -0.016]}
              elbow: {link: l_elbow_1, offset: [0.0, 0.0, 0.0]}
            properties:
              fingertip: {$ref: "#/definitions/icub_point"}
              elbow: {$ref: "#/definitions/icub_point"}
          tip_radius:
            description: radius of the fingertip's collision sphere, m
            $ref: "#/definitions/positive"
            default: 0.005
          gravity:
            description: m/s², along -z of root_link
            $ref: "#/definitions/nonnegative"
            default: 9.81
      dt:
        description: control period, s
        $ref: "#/definitions/control_period"
        default: 0.01
      tasks:
        description: §5.3, Fig 5.2, two incompatible tasks (fingertip, then elbow)
        type: object
        additionalProperties: false
        default: {}
        properties:
          models:
            description: task models (analytic, or a ch5.init variant, refined online)
            type: array
            items: {type: string, pattern: "^(analytic|xcsf|lwpr(_[A-Za-z0-9_]+)?)$"}
            minItems: 1
            uniqueItems: true
            default: [analytic, lwpr, lwpr_fixed_D, xcsf]
          backends:
            description: the joint-level backends run
            type: array
            items: {type: string, enum: [simulator, robot]}
            minItems: 1
            uniqueItems: true
            default: [simulator, robot]
          seeds: {description: one job per seed (the seed's §5.2 models), $ref: "#/definitions/seed_list", default: [0, 1, 2]}
          goal:
            description: ξ1† = ξ2†, m
            type: array
            items: {type: number}
            minItems: 3
            maxItems: 3
            default: [0.0, -0.05, 0.03]
          goal_frame:
            description: where the goal's coordinates are read
            type: string
            enum: [start_fingertip, root_link]
            default: start_fingertip
          gains: {description: K_p11 and K_p22 on the simulator, s⁻¹, type: array, items: {$ref: "#/definitions/positive"}, minItems: 2, maxItems: 2, default: [3.0, 0.2]}
          robot_gains: {description: K_p11 and K_p22 on the robot, s⁻¹, type: array, items: {$ref: "#/definitions/positive"}, minItems: 2, maxItems: 2, default: [1.5, 0.1]}
          initial_posture_deg:
            description: start posture, degrees (within ch5.arm.limits_deg)
            type: array
            items: {type: number}
            minItems: 4
            maxItems: 4
            default: [-30.0, 30.0, 0.0, 45.0]
          settle: {description: s held still before t = 0 (the arm resting in its controllers), $ref: "#/definitions/nonnegative", default: 2.0}
          duration: {description: s, $ref: "#/definitions/positive", default: 30.0}
          conv_tol: {description: task 1 converged within this, m, $ref: "#/definitions/positive", default: 0.005}
      board:
        description: the board in front of the robot, a contact surface (§5.3.1-5.3.2)
        type: object
        additionalProperties: false
        default: {}
        properties:
          plane_x: {description: root_link x where the fingertip's centre touches the board, m, type: number, default: -0.28}
          centre_yz: {description: the numpad's 5 and the circle's centre (y, z), m, type: array, items: {type: number}, minItems: 2, maxItems: 2, default: [-0.15, 0.05]}
          size_yz: {description: m, type: array, items: {$ref: "#/definitions/positive"}, minItems: 2, maxItems: 2, default: [0.3, 0.3]}
          spacing: {description: between keys, m, $ref: "#/definitions/positive", default: 0.05}
          friction: {$ref: "#/definitions/nonnegative", default: 0.3}
      numpad:
        description: §5.3.1, Fig 5.3-5.4, the sequence of keys
        type: object
        additionalProperties: false
        default: {}
        properties:
          models:
            description: task models (analytic, or a ch5.init variant, refined online)
            type: array
            items: {type: string, pattern: "^(analytic|xcsf|lwpr(_[A-Za-z0-9_]+)?)$"}
            minItems: 1
            uniqueItems: true
            default: [analytic, lwpr, lwpr_fixed_D, xcsf]
          backends:
            description: the joint-level backends run
            type: array
            items: {type: string, enum: [simulator, robot]}
            minItems: 1
            uniqueItems: true
            default: [simulator, robot]
          seeds: {description: one job per seed (the seed's §5.2 models), $ref: "#/definitions/seed_list", default: [0, 1, 2]}
          kp: {description: K_p on the simulator, s⁻¹, $ref: "#/definitions/positive", default: 3.0}
          robot_kp: {description: K_p on the robot, s⁻¹, $ref: "#/definitions/positive", default: 3.0}
          initial_posture_deg:
            description: start posture, degrees (within ch5.arm.limits_deg)
            type: array
            items: {type: number}
            minItems: 4
            maxItems: 4
            default: [-20.0, 68.0, 54.0, 92.0]
          settle: {description: s held still before t = 0, $ref: "#/definitions/nonnegative", default: 2.0}
          sequence:
            type: array
            items: {type: integer, minimum: 1, maximum: 9}
            minItems: 2
            default: [1, 5, 9, 3]
          press_tol:
            description: a key is pressed within these of its centre along (x0, depth, z0), m
            type: array
            items: {$ref: "#/definitions/positive"}
            minItems: 3
            maxItems: 3
            default: [0.01, 0.001, 0.01]
          duration: {description: s, $ref: "#/definitions/positive", default: 20.0}
      circle:
        description: §5.3.2, Fig 5.5-5.7, tracking a point moving on a circle of the board
        type: object
        additionalProperties: false
        default: {}
        properties:
          models:
            description: task models (analytic, or a ch5.init variant, refined online)
            type: array
            items: {type: string, pattern: "^(analytic|xcsf|lwpr(_[A-Za-z0-9_]+)?)$"}
            minItems: 1
            uniqueItems: true
            default: [analytic, lwpr, lwpr_fixed_D, xcsf]
          backends:
            description: the joint-level backends run
            type: array
            items: {type: string, enum: [simulator, robot]}
            minItems: 1
            uniqueItems: true
            default: [simulator, robot]
          seeds: {description: one job per seed (the seed's §5.2 models), $ref: "#/definitions/seed_list", default: [0, 1, 2]}
          kp: {description: K_p on the simulator, s⁻¹, $ref: "#/definitions/positive", default: 3.0}
          robot_kp: {description: K_p on the robot, s⁻¹, $ref: "#/definitions/positive", default: 3.0}
          initial_posture_deg:
            description: start posture, degrees (within ch5.arm.limits_deg)
            type: array
            items: {type: number}
            minItems: 4
            maxItems: 4
            default: [-20.0, 68.0, 54.0, 92.0]
          settle: {description: s held still before t = 0, $ref: "#/definitions/nonnegative", default: 2.0}
          radius: {description: m, $ref: "#/definitions/positive", default: 0.05}
          omega: {description: rad/s, $ref: "#/definitions/positive", default: 2.0}
          duration: {description: s, $ref: "#/definitions/positive", default: 12.6}
          score_after: {description: scored from this time, s, $ref: "#/definitions/nonnegative", default: 3.2}
      xcsf:
        description: not in the thesis, XCSF's velocity kinematics of both points (condition q, input q̇, output ν)
        type: object
        additionalProperties: false
        default: {}
        properties:
          params:
            description: XCSF parameters (redlearn.learners.xcsf), the others at the Java defaults
            type: object
            default: {max_pop: 1000, eps0: 0.1, offset: 0.0}
            additionalProperties: false
            properties:
              max_pop: {type: integer, minimum: 1}
              eps0: {$ref: "#/definitions/positive"}
              offset: {$ref: "#/definitions/nonnegative"}
              beta: {$ref: "#/definitions/positive"}
              theta_ga: {$ref: "#/definitions/nonnegative"}
              min_stretch: {$ref: "#/definitions/positive"}
          backends:
            description: the backends XCSF's models are run on
            type: array
            items: {type: string, enum: [simulator, robot]}
            minItems: 1
            uniqueItems: true
            default: [simulator]
      refine:
        description: §5.3.1, the simulator-learnt models refined on the robot by numpad runs, tested on the circle
        type: object
        additionalProperties: false
        default: {}
        properties:
          models:
            type: array
            items: {type: string, pattern: "^lwpr(_[A-Za-z0-9_]+)?$"}
            minItems: 1
            uniqueItems: true
            default: [lwpr, lwpr_fixed_D]
          seeds: {$ref: "#/definitions/seed_list", default: [0, 1, 2]}
          trials: {description: numpad runs on the robot, learning on, type: integer, minimum: 1, default: 5}
      vision:
        description: §5.4, §7.2.3, Fig 7.1 (issue 29), iCub's eye cameras watching the fingertip on the robot backend
        type: object
        additionalProperties: false
        default: {}
        properties:
          seeds: {description: each needs the seed's §5.2 lwpr model (ch5.init.seeds), $ref: "#/definitions/seed_list", default: [0, 1, 2]}
          camera:
            type: object
            additionalProperties: false
            default: {}
            properties:
              width: {type: integer, minimum: 16, maximum: 1280, default: 320}
              height: {type: integer, minimum: 16, maximum: 960, default: 240}
              focal: {description: pixels, $ref: "#/definitions/positive", default: 215.5}
          neck:
            description: rad, the head's neck joints (neck_pitch, neck_roll, neck_yaw); unlisted ones at 0
            type: object
            additionalProperties: false
            default: {neck_pitch: -0.69, neck_roll: -0.3, neck_yaw: 0.5}
            properties:
              neck_pitch: {type: number, minimum: -1.6, maximum: 1.6}
              neck_roll: {type: number, minimum: -1.6, maximum: 1.6}
              neck_yaw: {type: number, minimum: -1.6, maximum: 1.6}
          sensor:
            type: object
            additionalProperties: false
            default: {}
            properties:
              rate: {description: Hz, type: number, exclusiveMinimum: 0, maximum: 1000, default: 30.0}
              delay: {description: s from capture to estimate, type: number, minimum: 0, maximum: 1.0, default: 0.07}
              pixel_noise: {description: px, std of a centroid, type: number, minimum: 0, maximum: 50, default: 0.5}
              marker_radius: {description: m, type: number, exclusiveMinimum: 0, maximum: 0.1, default: 0.008}
          filter:
            type: object
            additionalProperties: false
            default: {}
            properties:
              accel_std: {description: m/s², the learning stream's constant-velocity filter, $ref: "#/definitions/positive", default: 1.5}
              meas_std: {description: m, the estimate's std, $ref: "#/definitions/positive", default: 0.003}
              vel_std: {description: m/s, the loop's filter, error of ν̂ = Ĵ q̇, $ref: "#/definitions/positive", default: 0.2}
          bodies:
            description: the robot's bodies by name, each a rigid error of the hand on the forearm that the analytic model does not know
            type: object
            minProperties: 1
            additionalProperties: false
            patternProperties:
              "^[a-z][a-z0-9_]*$":
                type: object
                additionalProperties: false
                required: [offset_mm, rpy_deg]
                properties:
                  offset_mm: {type: array, items: {type: number, minimum: -100, maximum: 100}, minItems: 3, maxItems: 3}
                  rpy_deg: {type: array, items: {type: number, minimum: -90, maximum: 90}, minItems: 3, maxItems: 3}
            default:
              exact: {offset_mm: [0.0, 0.0, 0.0], rpy_deg: [0.0, 0.0, 0.0]}
              hand_off: {offset_mm: [4.0, -3.0, 3.0], rpy_deg: [3.0, -3.0, 2.0]}
          run_bodies:
            description: the bodies of ch5.vision.bodies the stage runs
            type: array
            items: {type: string}
            minItems: 1
            uniqueItems: true
            default: [exact, hand_off]
          babble:
            type: object
            additionalProperties: false
            default: {}
            properties:
              posture_deg: {type: array, items: {type: number}, minItems: 4, maxItems: 4, default: [-20.0, 68.0, 54.0, 92.0]}
              range_deg: {type: array, items: {type: number, minimum: 0, maximum: 180}, minItems: 4, maxItems: 4, default: [15.0, 15.0, 20.0, 20.0]}
              hold: {description: s per goal, $ref: "#/definitions/positive", default: 1.5}
              gain: {description: s⁻¹, $ref: "#/definitions/positive", default: 2.0}
              max_speed: {description: rad/s, $ref: "#/definitions/positive", default: 0.5}
              settle: {description: s, $ref: "#/definitions/nonnegative", default: 1.0}
              duration: {description: s of babbling (30 frames a second are rendered), type: number, exclusiveMinimum: 0, maximum: 3600, default: 60.0}
          learn:
            type: object
            additionalProperties: false
            default: {}
            properties:
              learners:
                type: array
                items: {type: string, enum: [lwpr, lwpr_refined, xcsf]}
                minItems: 1
                uniqueItems: true
                default: [lwpr, lwpr_refined, xcsf]
              passes: {type: integer, minimum: 1, maximum: 1000, default: 10}
              test_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.2}
          loop:
            type: object
            additionalProperties: false
            default: {}
            properties:
              experiments:
                type: array
                items: {type: string, enum: [numpad, circle]}
                minItems: 1
                uniqueItems: true
                default: [numpad, circle]
              configs:
                description: <sensing>-<model>; sensing encoders or vision, model analytic, lwpr (the seed's §5.2 model) or lwpr_vision (it refined on vision)
                type: array
                items: {type: string, enum: [encoders-analytic, vision-analytic, encoders-lwpr, vision-lwpr, encoders-lwpr_vision, vision-lwpr_vision]}
                minItems: 1
                uniqueItems: true
                default: [encoders-analytic, vision-analytic, encoders-lwpr, vision-lwpr, encoders-lwpr_vision, vision-lwpr_vision]
              snapshot_at: {description: s into a run, the camera frame kept, $ref: "#/definitions/nonnegative", default: 3.0}
          accuracy:
            type: object
            additionalProperties: false
            default: {}
            properties:
              depths: {description: m, $ref: "#/definitions/positive_list", default: [0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0]}
              pixel_noise:
                type: array
                items: {$ref: "#/definitions/nonnegative"}
                minItems: 1
                default: [0.0, 0.5, 1.0, 2.0]
              n_points: {type: integer, minimum: 1, maximum: 10000, default: 20}
              draws: {type: integer, minimum: 1, maximum: 1000, default: 5}
      stiffness:
        description: not in the thesis (§5.4), the circle on the robot backend with scaled velocity-PID gains and torque limits
        type: object
        additionalProperties: false
        default: {}
        properties:
          gain_scales: {description: factors of K_v and K_i (1 must be one of them), $ref: "#/definitions/positive_list", default: [0.25, 0.5, 1.0, 2.0, 4.0]}
          torque_scales: {description: factors of the torque limits (1 must be one of them), $ref: "#/definitions/positive_list", default: [1.0, 4.0]}
      backends:
        description: the joint-level controllers (PyBullet dynamics under gravity for both)
        type: object
        additionalProperties: false
        default: {}
        properties:
          simulator:
            description: the thesis's ODE simulator, torque PID tracking q̇*, gravity compensated
            type: object
            additionalProperties: false
            default: {}
            properties:
              sim_dt: {description: physics and PID step, s, $ref: "#/definitions/physics_step", default: 0.001}
              kp: {description: Nm/rad on q_ref − q, $ref: "#/definitions/gains4", default: [200.0, 200.0, 100.0, 50.0]}
              kd: {description: Nm·s/rad on q̇* − q̇, $ref: "#/definitions/gains4", default: [1.5, 1.5, 0.5, 0.5]}
              ki: {description: Nm/(rad·s) on ∫(q_ref − q), $ref: "#/definitions/gains4", default: [0.0, 0.0, 0.0, 0.0]}
          robot:
            description: the emulated iCub, velocity PID with limited torque, no gravity compensation
            type: object
            additionalProperties: false
            default: {}
            properties:
              sim_dt: {description: physics and PID step, s, $ref: "#/definitions/physics_step", default: 0.001}
              kv: {description: Nm·s/rad on q̇*_d − q̂̇, $ref: "#/definitions/gains4", default: [0.5, 0.5, 0.15, 0.15]}
              ki: {description: Nm/rad on q_ref − q̂ (integral of the velocity error), $ref: "#/definitions/gains4", default: [20.0, 20.0, 8.0, 5.0]}
              integral_limit: {description: anti-windup bound of q_ref − q̂, rad, $ref: "#/definitions/positive", default: 0.3}
              torque_limit: {description: the motors' torque limits, Nm, $ref: "#/definitions/positive4", default: [5.0, 5.0, 2.5, 1.5]}
              latency: {description: command delay, s (a multiple of sim_dt), $ref: "#/definitions/nonnegative", default: 0.005}
              encoder_resolution_deg: {description: encoder quantum, degrees, $ref: "#/definitions/positive", default: 0.088}
              velocity_window: {description: substeps of the encoder difference giving q̂̇, type: integer, minimum: 1, default: 10}
              joint_damping: {description: viscous joint friction, Nm·s/rad, $ref: "#/definitions/nonnegative", default: 0.0}

  ch6:
    description: chapter 6, learnt inverse dynamics (§6.1-6.2) on the chapter 4 arm
    type: object
    additionalProperties: false
    default: {}
    properties:
      models:
        description: >-
          inverse dynamics run in chapter 6 (analytic = the exact RNEA, the baseline; lwpr =
          Table 6.1 as printed; xcsf), and the readings of ch6.readings to run (each a model of
          the ledger: another reading of the thesis's setup, or another learner)
        type: array
        items:
          type: string
          pattern: "^[a-z][a-z0-9_]*$"
        minItems: 1
        uniqueItems: true
        default: ["analytic", "lwpr", "xcsf", "ssgpr", "semiparametric", "semiparametric_all", "lwpr_arboris", "lwpr_impedance", "lwpr_excite", "lwpr_wgen", "lwpr_fresh", "lwpr_long", "lwpr_desired", "lwpr_kv", "lwpr_2300"]
      learners:
        description: >-
          the learners of the inverse dynamics beside LWPR and XCSF (issue 26): their parameters
          in every stage, and their Fig 6.1 trials and evaluation step
        type: object
        additionalProperties: false
        default: {}
        properties:
          ssgpr:
            type: object
            additionalProperties: false
            default: {}
            properties:
              params: {$ref: "#/definitions/ssgpr_params", default: {"n_features": 500, "length_scale": null, "signal_std": null, "noise_std": null, "forgetting": 1.0, "encoding": "raw", "angle_dims": null, "warmup": 1000, "fit_samples": 1000, "fit_maxiter": 200, "noise_floor": 0.001}}
              online_params:
                description: over params in Fig 6.5-6.6's stage (learnt from scratch while reaching)
                $ref: "#/definitions/ssgpr_params"
                default: {"warmup": 10000}
              id_bootstrap: {$ref: "#/definitions/learner_stage", default: {"trials": 5, "eval_every": 500}}
          semiparametric:
            type: object
            additionalProperties: false
            default: {}
            properties:
              params: {$ref: "#/definitions/semiparametric_params", default: {"prior_std": 100.0, "forgetting": 1.0, "residual_inputs": "q", "residual_start": 500, "residual_std": 10.0, "residual_params": {"n_features": 200, "length_scale": 1.0, "signal_std": 1.0, "noise_std": 0.1, "forgetting": 1.0}}}
              online_params:
                description: over params in Fig 6.5-6.6's stage (learnt from scratch while reaching)
                $ref: "#/definitions/semiparametric_params"
                default: {}
              id_bootstrap: {$ref: "#/definitions/learner_stage", default: {"trials": 5, "eval_every": 500}}
      readings:
        description: >-
          named readings of the chapter 6 setup (redlearn.experiments.ch6_readings), each run
          through Fig 6.1-6.4 and 6.7-6.8 when listed in ch6.models: the learner (lwpr, ssgpr,
          semiparametric) and its parameters over Table 6.1's or ch6.learners', the integration
          (pybullet, arboris: Eq. 4.1 as ARBORIS's doc writes it) and ARBORIS's controller
          impedance, K_v, what is learnt during control (the measured q̈ or the desired q̈*), and
          how the refinement along the task runs
        type: object
        default:
          ssgpr: {"label": "SSGPR, raw inputs (defaults)", "learner": "ssgpr"}
          semiparametric: {"label": "rigid body + RLS, SSGPR residual of q", "learner": "semiparametric"}
          semiparametric_all: {"label": "rigid body + RLS, SSGPR residual of (q, q̇, q̈)", "learner": "semiparametric", "id_params": {"residual_inputs": "all"}}
          lwpr_arboris: {"seeds": [0, 1, 2], "label": "ARBORIS's integration (Eq. 4.1), Z = 0", "integration": "arboris"}
          lwpr_impedance: {"seeds": [0, 1, 2], "label": "ARBORIS, the controller's impedance Z = -K_v Â", "integration": "arboris", "impedance": true}
          lwpr_excite: {"seeds": [0, 1, 2], "label": "q̈ excited during the refinement (σ 20 rad/s²)", "refine": {"excitation": 20.0}}
          lwpr_wgen: {"seeds": [0, 1, 2], "label": "new fields where the nearest is below w 0.9 during the refinement", "refine": {"w_gen": 0.9}}
          lwpr_fresh: {"seeds": [0, 1, 2], "label": "a fresh model (no random bootstrap) refined along the path", "refine": {"fresh": true}}
          lwpr_long: {"seeds": [0, 1, 2], "label": "a longer refinement (up to 32 movements)", "refine": {"movements": [0, 8, 16, 32]}}
          lwpr_desired: {"seeds": [0, 1, 2], "label": "learns the desired q̈* instead of the measured q̈", "learn_target": "desired"}
          lwpr_kv: {"seeds": [0, 1, 2], "label": "K_v = 20 s⁻¹ instead of 1/dt", "velocity_gain": 20.0}
          lwpr_2300: {"seeds": [0, 1, 2], "label": "Fig 6.1's 2,300 fields (init_D 0.4)", "id_params": {"init_D": 0.4}}
        additionalProperties: false
        patternProperties:
          "^[a-z][a-z0-9_]*$":
            type: object
            additionalProperties: false
            required: [label]
            properties:
              label: {type: string, minLength: 1}
              seeds:
                description: >-
                  the seeds (and Fig 6.1 trials) of this reading's jobs, in place of each
                  stage's (a reading that loses the arm on every seed needs fewer)
                $ref: "#/definitions/seed_list"
              learner: {type: string, enum: [lwpr, ssgpr, semiparametric]}
              id_params:
                description: >-
                  parameters over the learner's (lwpr: Table 6.1, see lwpr_id_overrides;
                  ssgpr, semiparametric: their keyword arguments)
                type: object
              integration: {type: string, enum: [pybullet, arboris]}
              impedance: {type: boolean}
              velocity_gain: {oneOf: [{type: "null"}, {$ref: "#/definitions/positive"}]}
              learn_target: {type: string, enum: [measured, desired]}
              refine:
                type: object
                additionalProperties: false
                properties:
                  excitation: {$ref: "#/definitions/nonnegative"}
                  w_gen: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
                  fresh: {type: boolean}
                  movements:
                    type: array
                    items: {type: integer, minimum: 0}
                    minItems: 1
                    uniqueItems: true
                  init_D: {$ref: "#/definitions/positive"}
      stability_every:
        description: >-
          the stability monitor (redlearn.control.stability) records one control command in
          this many along every task and perturbation run
        type: integer
        minimum: 1
        default: 5
      id_bootstrap:
        description: Fig 6.1 (§6.1.1, Table 6.1), LWPR inverse dynamics from random states
        type: object
        additionalProperties: false
        default: {}
        properties:
          trials:
            description: one job per trial
            type: integer
            minimum: 1
            default: 10
          params:
            description: LWPR parameters (Table 6.1); the others keep the library defaults
            $ref: "#/definitions/lwpr_id_params"
            default:
              norm_in: [6.283185307179586, 10.0, 200.0]
              init_D: 0.1
              update_D: true
              init_alpha: 10000.0
              w_gen: 0.5
              penalty: 1.0e-6
          n_samples:
            description: random samples learnt (the horizon of Fig 6.1)
            type: integer
            minimum: 2
            default: 30000
          eval_every:
            description: the model is scored every this many samples (§6.1.1, 50)
            type: integer
            minimum: 1
            default: 50
          n_test:
            description: held-out random states of the NMAE (n_p)
            type: integer
            minimum: 1
            default: 1000
          qd_max:
            description: joint velocities are drawn in [-qd_max, qd_max], rad/s
            $ref: "#/definitions/positive"
            default: 10.0
          qdd_max:
            description: joint accelerations are drawn in [-qdd_max, qdd_max], rad/s²
            $ref: "#/definitions/positive"
            default: 200.0
          stability_window:
            description: >-
              samples over which the final NMAE is averaged and against whose predecessor its
              change and the growth of the receptive fields are measured (at most n_samples / 2)
            type: integer
            minimum: 1
            default: 10000
      tasks:
        description: >-
          Fig 6.2-6.4 (§6.1.1, Algorithm 5), two compatible tasks under torque control with
          analytic kinematics; the LWPR ID bootstrapped (Fig 6.1's parameters), refined along
          the task and tested
        type: object
        additionalProperties: false
        default: {}
        properties:
          seeds:
            description: one job per seed (the seed of the ID's random bootstrap)
            $ref: "#/definitions/seed_list"
            default: [0, 1, 2, 3, 4]
          bootstrap_samples:
            description: random states of the ID's bootstrap
            type: integer
            minimum: 1
            default: 30000
          ee_goal:
            $ref: "#/definitions/point2"
            default: [0.0, 0.5]
          wrist_goals:
            description: wrist x goals, m, taken in turn; the arm starts at the last one
            type: array
            items: {type: number}
            minItems: 2
            default: [-0.15, 0.15]
          precision:
            $ref: "#/definitions/positive"
            default: 0.001
          kp1:
            $ref: "#/definitions/positive"
            default: 40.0
          kp2:
            $ref: "#/definitions/positive"
            default: 0.5
          start_guess:
            $ref: "#/definitions/posture"
            default: [0.0, 0.6, 0.6]
          duration:
            description: s of each test run
            $ref: "#/definitions/positive"
            default: 40.0
          settle_time:
            $ref: "#/definitions/nonnegative"
            default: 1.0
          refine_init_D:
            description: init_D of the receptive fields created while refining (§6.1.1)
            $ref: "#/definitions/positive"
            default: 5.0
          refine_movements:
            description: numbers of wrist movements refined along before each test
            type: array
            items: {type: integer, minimum: 0}
            minItems: 1
            uniqueItems: true
            default: [0, 1, 2, 4, 8]
          refine_timeout:
            description: s, longest refinement run
            $ref: "#/definitions/positive"
            default: 300.0
          accuracy_ratio:
            description: the learnt ID is as accurate as the analytic one within this factor
            type: number
            minimum: 1
            default: 1.5
          error_bound:
            description: m, Fig 6.4's bound on the end-effector error (the readings' table and figures)
            $ref: "#/definitions/positive"
            default: 0.015
          lost_error:
            description: m, a test has lost the arm once its end-effector error passes this
            $ref: "#/definitions/positive"
            default: 0.15
          velocity_gain:
            description: K_v of q̈* = K_v (q̇* − q̇), s⁻¹; null = 1/dt (Algorithms 5-6)
            oneOf: [{type: "null"}, {$ref: "#/definitions/positive"}]
            default: null
          kinematics_readings:
            description: >-
              the learnt-kinematics condition runs with chapter 4's LWPR models of these
              readings (each must be in ch4.models); empty: no such condition
            type: array
            items: {type: string}
            uniqueItems: true
            default: [lwpr, lwpr_raw]
          kinematics_samples:
            description: bootstrap length of those models (one of chapter 4's)
            type: integer
            minimum: 1
            default: 50000
          strobe_every:
            description: s between two drawn postures of Fig 6.3
            $ref: "#/definitions/positive"
            default: 0.5
          strobe_duration:
            description: s drawn in Fig 6.3
            $ref: "#/definitions/positive"
            default: 10.0
      xcsf_id:
        description: Fig 6.5 (§6.1.2, Eq. 6.2), XCSF learns the inverse dynamics while reaching
        type: object
        additionalProperties: false
        default: {}
        properties:
          seeds:
            description: one run (job) per seed
            $ref: "#/definitions/seed_list"
            default: [0, 1, 2, 3, 4]
          params:
            description: XCSF parameters (§6.1.2); the others keep the Java defaults
            type: object
            additionalProperties: false
            default: {max_pop: 1000, min_stretch: 0.25, compaction_type: 0, closest_match: true}
            properties:
              max_pop: {type: integer, minimum: 1}
              min_stretch: {$ref: "#/definitions/nonnegative"}
              compaction_type: {type: integer, enum: [0, 1, 2, 3]}
              closest_match: {type: boolean}
              eps0: {$ref: "#/definitions/positive"}
              offset: {$ref: "#/definitions/nonnegative"}
          iterations:
            description: control steps of random reaching, one XCSF update each
            type: integer
            minimum: 2
            default: 50000
          eval_every:
            type: integer
            minimum: 1
            default: 1000
          stability_window:
            description: steps of the last window (less than iterations)
            type: integer
            minimum: 1
            default: 10000
          kp:
            $ref: "#/definitions/positive"
            default: 5.0
          precision:
            $ref: "#/definitions/positive"
            default: 0.01
          goal_timeout:
            $ref: "#/definitions/positive"
            default: 10.0
          qd_max:
            description: velocity range of the condition z, rad/s; faster states are not learnt
            $ref: "#/definitions/positive"
            default: 10.0
      xcsf_p2p:
        description: >-
          Fig 6.6 (§6.1.2, Eq. 6.3), the §4.3.1 point-to-point task with analytic kinematics
          and the torques of the Fig 6.5 XCSF model of the same seed
        type: object
        additionalProperties: false
        default: {}
        properties:
          start:
            $ref: "#/definitions/point2"
            default: [0.1, 1.0]
          goal:
            $ref: "#/definitions/point2"
            default: [0.2, 0.5]
          precision:
            $ref: "#/definitions/positive"
            default: 0.01
          kp:
            $ref: "#/definitions/positive"
            default: 5.0
          duration:
            $ref: "#/definitions/positive"
            default: 80.0
          windows:
            description: time windows of the figure, s
            type: array
            items:
              type: array
              items: {type: number, minimum: 0}
              minItems: 2
              maxItems: 2
            minItems: 1
            default: [[0.0, 4.0], [24.0, 28.0], [52.0, 56.0], [76.0, 80.0]]
          ik_guess:
            $ref: "#/definitions/posture"
            default: [0.0, 0.6, 0.6]
          learn:
            type: boolean
            default: true
          velocity_gain:
            description: K_v of q̈* = K_v (q̇* − q̇), s⁻¹; null = 1/dt (Algorithms 5-6)
            oneOf: [{type: "null"}, {$ref: "#/definitions/positive"}]
            default: null
      joint:
        description: >-
          §6.3's future work: the two compatible tasks from short random bootstraps of the LWPR
          kinematics and inverse dynamics, learnt simultaneously or one after the other
        type: object
        additionalProperties: false
        default: {}
        properties:
          seeds:
            $ref: "#/definitions/seed_list"
            default: [0, 1, 2, 3, 4]
          reading:
            description: Table 4.1's reading of the kinematics (a key of ch4.lwpr.readings)
            type: string
            default: lwpr_raw
          kin_samples:
            type: integer
            minimum: 1
            default: 5000
          id_samples:
            type: integer
            minimum: 1
            default: 5000
          kin_time:
            $ref: "#/definitions/positive"
            default: 20.0
          id_time:
            $ref: "#/definitions/positive"
            default: 20.0
          duration:
            $ref: "#/definitions/positive"
            default: 20.0
      perturbation:
        description: >-
          Fig 6.7-6.8 (§6.2, Algorithm 6), the 2-DOF arm reaching under an unknown constant
          force with a learnt inverse dynamics, then after the force is removed
        type: object
        additionalProperties: false
        default: {}
        properties:
          seeds:
            description: one job per learner and seed (the seed of the random bootstrap)
            $ref: "#/definitions/seed_list"
            default: [0, 1, 2, 3, 4]
          learners:
            description: >-
              learnt inverse dynamics run (each needs its learner in ch6.models): lwpr
              bootstrapped in Fig 6.1's ranges, lwpr_task on the task's region (task_reading),
              xcsf
            type: array
            items: {type: string, enum: [lwpr, lwpr_task, xcsf]}
            minItems: 1
            uniqueItems: true
            default: [lwpr, lwpr_task, xcsf]
          task_reading:
            description: >-
              the lwpr_task bootstrap: q uniform in the task's joint box (IK at ik_points
              points between the goals, widened by q_margin rad), q̇ and q̈ uniform in ±qd_max,
              ±qdd_max; init_D of the fields created during control (null: Table 6.1's)
            type: object
            additionalProperties: false
            default: {q_margin: 0.5, ik_points: 9, qd_max: 2.0, qdd_max: 20.0, init_D: 5.0}
            properties:
              q_margin: {$ref: "#/definitions/nonnegative"}
              ik_points: {type: integer, minimum: 2}
              qd_max: {$ref: "#/definitions/positive"}
              qdd_max: {$ref: "#/definitions/positive"}
              init_D: {oneOf: [{type: "null"}, {$ref: "#/definitions/positive"}]}
          bootstrap_samples:
            description: random states of the bootstrap, without the force
            type: integer
            minimum: 1
            default: 30000
          lwpr:
            description: LWPR parameters changed from ch6.id_bootstrap.params (§6.2.1)
            type: object
            additionalProperties: false
            default: {w_prune: 0.9}
            properties:
              w_prune: {type: number, exclusiveMinimum: 0}
              init_D: {$ref: "#/definitions/positive"}
              w_gen: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
              update_D: {type: boolean}
          ssgpr:
            description: >-
              SSGPR parameters of this stage over ch6.learners.ssgpr.params (its forgetting:
              what makes it follow the force, as w_prune does for LWPR)
            $ref: "#/definitions/ssgpr_params"
            default: {forgetting: 0.998}
          semiparametric:
            description: semiparametric parameters of this stage over ch6.learners.semiparametric.params
            $ref: "#/definitions/semiparametric_params"
            default: {residual_params: {forgetting: 0.995}}
          goals_x:
            description: the end-effector's goals along x, m, in turn
            type: array
            items: {type: number}
            minItems: 2
            maxItems: 2
            default: [-0.4, 0.4]
          height:
            description: the goals' y, m (thesis silent)
            type: number
            default: 0.5
          ik_guess:
            description: guess of the start posture's IK, rad (2 joints)
            type: array
            items: {type: number}
            minItems: 2
            maxItems: 2
            default: [-0.3, 0.8]
          precision:
            $ref: "#/definitions/positive"
            default: 0.05
          kp:
            $ref: "#/definitions/positive"
            default: 2.0
          force:
            description: magnitude of the vertical force at the tip, N (§6.2.1, 30)
            $ref: "#/definitions/positive"
            default: 30.0
          force_direction:
            description: the force's sense along y (thesis silent)
            type: string
            enum: [down, up]
            default: down
          force_application:
            description: joint_torque (τ^perturb = Jᵀf, as the thesis) or pybullet (applyExternalForce)
            type: string
            enum: [joint_torque, pybullet]
            default: joint_torque
          adapt_duration:
            description: s under the force; it is removed at the next goal switch after it
            $ref: "#/definitions/positive"
            default: 60.0
          switch_timeout:
            description: s, the longest wait for that goal switch
            $ref: "#/definitions/positive"
            default: 20.0
          after_duration:
            description: s of after-effects
            $ref: "#/definitions/positive"
            default: 60.0
          reaches_shown:
            description: forward reaches drawn and scored (Fig 6.7 shows five)
            type: integer
            minimum: 1
            default: 5
          straight_tol:
            description: m, a reach is straight when its vertical deviation is within it
            $ref: "#/definitions/positive"
            default: 0.01
          lost_deviation:
            description: m, a reach deviating more has lost the arm
            $ref: "#/definitions/positive"
            default: 0.6
          velocity_gain:
            description: K_v of q̈* = K_v (q̇* − q̇), s⁻¹; null = 1/dt (Algorithm 6)
            oneOf: [{type: "null"}, {$ref: "#/definitions/positive"}]
            default: null
  ch7:
    description: beyond the thesis (issue 28, §7.2.2), iCub's upper body of 4-20 joints; `snakemake ch7`
    type: object
    additionalProperties: false
    default: {}
    properties:
      dofs:
        description: the bodies run, by their joints (redlearn.robots.icub_body.BODIES)
        type: array
        items: {type: integer, enum: [4, 7, 10, 17, 20]}
        minItems: 1
        uniqueItems: true
        default: [4, 7, 10, 17, 20]
      runs:
        description: the (learner, exploration) pairs run for every body and seed
        type: array
        minItems: 1
        items:
          type: object
          additionalProperties: false
          required: [learner, exploration]
          properties:
            learner: {type: string, enum: [lwpr, lwpr_composed, xcsf, ssgpr]}
            exploration: {type: string, enum: [random, babbling, progress]}
        default:
          - {learner: lwpr, exploration: random}
          - {learner: lwpr_composed, exploration: random}
          - {learner: lwpr_composed, exploration: babbling}
          - {learner: lwpr_composed, exploration: progress}
          - {learner: xcsf, exploration: random}
          - {learner: ssgpr, exploration: random}
      seeds: {description: one job per seed, $ref: "#/definitions/seed_list", default: [0, 1, 2]}
      budgets:
        description: sample budgets at which the models are tested (increasing)
        type: array
        items: {type: integer, minimum: 1}
        minItems: 1
        uniqueItems: true
        default: [1000, 3000, 10000, 30000]
      n_goals:
        description: held-out goal pairs of the reach test at each budget
        type: integer
        minimum: 1
        default: 50
      n_jacobian:
        description: held-out configurations of the Jacobian error at each budget
        type: integer
        minimum: 1
        default: 100
      test_seed:
        description: seed of the held-out goals and configurations (the same for every run)
        type: integer
        minimum: 0
        default: 1000
      collision_radius:
        description: radius (m) of each arm's capsules (shoulder-elbow-wrist-fingertip); the arms are in contact where their axes come within twice it (counted, not avoided)
        $ref: "#/definitions/positive"
        default: 0.03
      lwpr:
        description: the LWPR models (whole chain and per sub-chain); norm_in is each joint's span
        type: object
        additionalProperties: false
        default: {}
        properties:
          params:
            description: one value per parameter (the models have 3 to 10 inputs and 3 or 9 outputs); no norm_in or norm_out
            allOf:
              - {$ref: "#/definitions/lwpr_params"}
              - properties:
                  norm_in: false
                  norm_out: false
                  init_D: {$ref: "#/definitions/positive"}
                  init_alpha: {$ref: "#/definitions/positive"}
            default: {init_D: 2.0, update_D: true, init_alpha: 10000.0, w_gen: 0.2,
                      penalty: 1.0e-6, meta: false}
      xcsf:
        description: the XCSF models of the hands' velocity kinematics (condition q, input q̇, output ν)
        type: object
        additionalProperties: false
        default: {}
        properties:
          params:
            description: XCSF parameters (redlearn.learners.xcsf), the others at the Java defaults
            type: object
            default: {max_pop: 2000, eps0: 0.1, offset: 0.0}
            additionalProperties: false
            properties:
              max_pop: {type: integer, minimum: 1}
              eps0: {$ref: "#/definitions/positive"}
              offset: {$ref: "#/definitions/nonnegative"}
      ssgpr:
        description: the SSGPR models of each task's value (its joints as sin, cos; redlearn.experiments.ch7.hand_models.SSGPRHand)
        type: object
        additionalProperties: false
        default: {}
        properties:
          params:
            description: SSGPR keywords but the encoding (sincos of every joint, set by the model) and the seed (the run's)
            allOf:
              - {$ref: "#/definitions/ssgpr_params"}
              - properties:
                  encoding: false
                  angle_dims: false
            default: {n_features: 600, length_scale: null, signal_std: null, noise_std: null,
                      forgetting: 1.0, warmup: 1000, fit_samples: 1000, fit_maxiter: 200,
                      noise_floor: 1.0e-3}
      reach:
        description: the reach test (redlearn.experiments.ch7.reach.ReachSettings)
        type: object
        additionalProperties: false
        default: {}
        properties:
          gain: {description: task gain, 1/s, $ref: "#/definitions/positive", default: 5.0}
          posture_gain: {description: posture task gain, 1/s, $ref: "#/definitions/nonnegative", default: 0.5}
          dt: {description: time step, s, $ref: "#/definitions/control_period", default: 0.01}
          duration: {description: s per reach, $ref: "#/definitions/positive", default: 3.0}
          max_speed: {description: joint speed bound, rad/s, $ref: "#/definitions/positive", default: 2.0}
      babbling:
        description: goal babbling (redlearn.experiments.ch7.exploration.BabblingSettings)
        type: object
        additionalProperties: false
        default: {}
        properties:
          steps_per_goal: {description: steps of a straight path to a goal, type: integer, minimum: 1, default: 25}
          dt: {description: time step, s, $ref: "#/definitions/control_period", default: 0.02}
          gain: {description: task gain, 1/s, $ref: "#/definitions/positive", default: 5.0}
          noise: {description: exploratory noise on q̇, rad/s (standard deviation), $ref: "#/definitions/nonnegative", default: 0.3}
          max_speed: {description: joint speed bound, rad/s, $ref: "#/definitions/positive", default: 2.0}
          p_home: {description: chance of going home after a goal, type: number, minimum: 0, maximum: 1, default: 0.1}
      criterion:
        description: what the scaling figure counts samples and learning time to
        type: object
        additionalProperties: false
        default: {}
        properties:
          column: {type: string, enum: [median_error_m, p90_error_m, reached_fraction, jacobian_error], default: median_error_m}
          op: {type: string, enum: ["<=", ">="], default: "<="}
          threshold: {type: number, default: 0.01}
      ledger_dof:
        description: the body (joints, one of dofs) whose runs the ledger's ch7 rows read
        type: integer
        enum: [4, 7, 10, 17, 20]
        default: 17
      board:
        description: chapter 5's numpad and circle (ch5.board, ch5.numpad, ch5.circle) on the bigger bodies, with the learnt models (redlearn.experiments.ch7.board)
        type: object
        additionalProperties: false
        default: {}
        properties:
          runs:
            description: the (learner, exploration) pairs run, each learnt to the largest of ch7.budgets as in its scaling run
            type: array
            items:
              type: object
              additionalProperties: false
              required: [learner, exploration]
              properties:
                learner: {type: string, enum: [lwpr, lwpr_composed, xcsf, ssgpr]}
                exploration: {type: string, enum: [random, babbling, progress]}
            default:
              - {learner: lwpr, exploration: random}
              - {learner: lwpr_composed, exploration: random}
              - {learner: xcsf, exploration: random}
              - {learner: ssgpr, exploration: random}
          numpad_dof:
            description: the body of the numpad (the left hand presses, the right hand, if any, holds)
            type: integer
            enum: [4, 7, 10, 17, 20]
            default: 17
          circle_dof:
            description: the body of the circle (the left hand draws it)
            type: integer
            enum: [4, 7, 10, 17, 20]
            default: 10
          loop:
            description: the kinematic loop (redlearn.experiments.ch7.board.BoardLoop)
            type: object
            additionalProperties: false
            default: {}
            properties:
              dt: {description: time step, s, $ref: "#/definitions/control_period", default: 0.01}
              max_speed: {description: joint speed bound, rad/s, $ref: "#/definitions/positive", default: 2.0}
              posture_gain: {description: posture task gain, 1/s, $ref: "#/definitions/nonnegative", default: 0.5}
      backends:
        description: the reach, numpad and circle on PyBullet's simulator and robot backends (issue 28 §2; redlearn.experiments.ch7.backends), the models learnt as in the scaling run to the largest of ch7.budgets
        type: object
        additionalProperties: false
        default: {}
        properties:
          runs:
            description: the (learner, exploration) pairs run (and the analytic baseline)
            type: array
            items:
              type: object
              additionalProperties: false
              required: [learner, exploration]
              properties:
                learner: {type: string, enum: [lwpr, lwpr_composed, xcsf, ssgpr]}
                exploration: {type: string, enum: [random, babbling, progress]}
            default:
              - {learner: lwpr_composed, exploration: random}
              - {learner: ssgpr, exploration: random}
          seeds: {description: one job per seed, $ref: "#/definitions/seed_list", default: [0, 1, 2]}
          experiments:
            description: "for each experiment, the bodies (joints) it runs on each backend, e.g. reach: {simulator: [17], robot: [10]}"
            type: object
            additionalProperties: false
            default: {reach: {simulator: [17], robot: [10]}, numpad: {simulator: [17], robot: [10]}, circle: {simulator: [10], robot: [10]}}
            patternProperties:
              "^(reach|numpad|circle)$":
                type: object
                additionalProperties: false
                patternProperties:
                  "^(simulator|robot)$":
                    type: array
                    items: {type: integer, enum: [7, 10, 17, 20]}
                    uniqueItems: true
          n_goals: {description: held-out goal pairs of the reach (the scaling test's first ones), type: integer, minimum: 1, default: 50}
          simulator:
            description: the simulator backend of the upper body (redlearn.sim.icub_body_backend), PyBullet's position motors on (q_ref, q̇*)
            type: object
            additionalProperties: false
            default: {}
            properties:
              sim_dt: {description: physics step, s, $ref: "#/definitions/positive", default: 0.001}
              settle: {description: s held still before each experiment, $ref: "#/definitions/nonnegative", default: 0.0}
              solver_iterations: {description: iterations of PyBullet's constraint solver (the motors and the contacts), type: integer, minimum: 1, default: 10}
              position_gain: {description: PyBullet's position gain of each motor (dimensionless), $ref: "#/definitions/chain_gains", default: {torso: [1.0, 1.0, 1.0], arm: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0], neck: [1.0, 1.0, 1.0]}}
              velocity_gain: {description: PyBullet's velocity gain of each motor (dimensionless), $ref: "#/definitions/chain_gains", default: {torso: [1.0, 1.0, 1.0], arm: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0], neck: [1.0, 1.0, 1.0]}}
              torque_limit: {description: each motor's torque limit, Nm, $ref: "#/definitions/chain_positive", default: {torso: [100.0, 100.0, 100.0], arm: [20.0, 20.0, 20.0, 20.0, 20.0, 20.0, 20.0], neck: [10.0, 10.0, 10.0]}}
          robot:
            description: the robot backend of the upper body (redlearn.sim.icub_body_backend), encoders, latency and torque-limited velocity motors, no model
            type: object
            additionalProperties: false
            default: {}
            properties:
              sim_dt: {description: physics step, s, $ref: "#/definitions/positive", default: 0.001}
              settle: {description: s held still before each experiment (the robot sags into its controllers), $ref: "#/definitions/nonnegative", default: 0.5}
              solver_iterations: {description: iterations of PyBullet's constraint solver (the motors and the contacts), type: integer, minimum: 1, default: 10}
              k_pos: {description: 1/s on q_ref − q̂ added to the delayed command, $ref: "#/definitions/chain_gains", default: {torso: [20.0, 20.0, 20.0], arm: [20.0, 20.0, 20.0, 20.0, 20.0, 20.0, 20.0], neck: [20.0, 20.0, 20.0]}}
              integral_limit: {description: rad, anti-windup bound of q_ref − q̂, $ref: "#/definitions/positive", default: 0.3}
              torque_limit: {description: the motors' torque limits, Nm, $ref: "#/definitions/chain_positive", default: {torso: [40.0, 30.0, 15.0], arm: [5.0, 5.0, 2.5, 1.5, 0.5, 0.5, 0.5], neck: [3.0, 3.0, 1.0]}}
              latency: {description: s, command delay (a multiple of sim_dt), $ref: "#/definitions/nonnegative", default: 0.005}
              encoder_resolution_deg: {description: the encoders' quantum, degrees, $ref: "#/definitions/positive", default: 0.088}
              velocity_window: {description: substeps of the encoder difference giving q̂̇, type: integer, minimum: 1, default: 10}
              joint_damping: {description: Nm·s/rad, viscous friction of the joints, $ref: "#/definitions/nonnegative", default: 0.0}
