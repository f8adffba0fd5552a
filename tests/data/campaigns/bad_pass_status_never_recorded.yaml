# No campaign run is recorded as interrupted (a resume runs it again): this pass is never met.
base: short_lqr_scenario.yaml
seed: 1
pass:
  status: [interrupted]
