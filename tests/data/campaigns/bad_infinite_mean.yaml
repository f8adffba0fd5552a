base: short_lqr_scenario.yaml
seed: 1
vary:
  - key: initial_state.theta
    normal: {mean: -.inf, std: 0.1}
samples: 4
