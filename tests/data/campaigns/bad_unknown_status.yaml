base: short_lqr_scenario.yaml
seed: 1
pass:
  status: [complete]
