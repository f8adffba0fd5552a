base: short_lqr_scenario.yaml
seed: 1
vary:
  - key: initial_state.theta
    uniform: {low: -1.0e308, high: 1.0e308}
samples: 4
