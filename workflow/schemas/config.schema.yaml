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
        $ref: "#/definitions/positive"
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
          enum: [analytic, lwpr, xcsf]
        minItems: 1
        uniqueItems: true
        default: [analytic]
      seeds:
        description: one job per seed
        type: array
        items:
          type: integer
          minimum: 0
        minItems: 1
        uniqueItems: true
        default: [0]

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
