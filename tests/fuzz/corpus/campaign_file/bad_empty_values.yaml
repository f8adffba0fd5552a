base: base.yaml
seed: 1
vary:
  - key: initial_state.theta
    values: []
