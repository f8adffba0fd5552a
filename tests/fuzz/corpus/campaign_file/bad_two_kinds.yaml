base: base.yaml
seed: 1
vary:
  - key: initial_state.theta
    values: [0.1]
    uniform: {low: 0, high: 1}
samples: 2
