base: base.yaml
seed: 1
vary:
  - key: initial_state.theta
    normal: {mean: 0.1, std: 0.01}
