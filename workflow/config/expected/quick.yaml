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
{}
