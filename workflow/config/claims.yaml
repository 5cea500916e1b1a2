# The claims ledger: quantitative statements of the thesis and how this replication tests them.
#
# Each claim:
#   id              unique name
#   chapter, section, figure   where the thesis makes it
#   statement       short quote from the thesis (without quotation marks)
#   thesis_value    the thesis's number, or null where it only shows a curve
#   unit            unit of the metric ("1" = dimensionless)
#   metric          metric id template; {model} is replaced by each of `models`
#   criterion       {op: "<=" | ">=" | "<" | ">" | "abs<=", value: x} or {op: between, low: a, high: b}
#   criterion_text  the criterion in words
#   models          models the claim is evaluated for (one ledger row each)
#   must_hold       models for which `redlearn check` (CI) requires verdict `reproduced`
#   note            how the thesis's words were turned into a number, caveats
#
# The thesis ran these experiments with a model learnt by LWPR (§4.3); the `analytic` rows use
# the exact Jacobians and are the baseline the learnt models will be compared with.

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
  models: [analytic]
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
  models: [analytic]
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
  models: [analytic]
  must_hold: [analytic]
  note: >-
    Projection method [Nakamura 1990], Eq. 3.7. The initial error is 0.65 m; errors are judged
    after settle_time (1 s) as in the thesis's reading of Fig 4.5.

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
  models: [analytic]
  must_hold: [analytic]
  note: Extended Jacobian [Baillieul 1985], Eq. 3.8 and 4.2.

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
  models: [analytic]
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
  models: [analytic]
  must_hold: [analytic]
  note: >-
    Only the projection method is run in the over-constrained case, as in the thesis (the
    extended Jacobian would need the same projection, Eq. 4.3).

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
  models: [analytic]
  must_hold: [analytic]
  note: >-
    The optimum is the geometric minimum of the wrist-to-goal distance over the postures that
    keep the end-effector on ξ1†; the thesis gives no number, only "the minimum possible
    error". A gap of at most 0.001 m (10 % of the precision) either way is our reading.
