base: short_lqr_scenario.yaml
seed: 1
samples:
vary:
  - key: initial_state.theta
    values: [0.1]
