# Finite settings whose draws overflow: mean + 8.7 std is beyond 1.8e308.
base: short_lqr_scenario.yaml
seed: 1
vary:
  - key: initial_state.theta
    normal: {mean: 1.0e308, std: 1.0e307}
samples: 4
