base: short_lqr_scenario.yaml
seed: 1
vary:
  - key: initial_state.theta
    normal: {mean: 0.0, std: .inf}
samples: 4
