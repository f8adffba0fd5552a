base: short_lqr_scenario.yaml
seed: 1
vary:
  - key: initial_state.theta
    values: []
