base: base.yaml
seed: 1
vary:
  - key: initial_state.theta
    linspace: {start: 0.1, stop: 0.2, count: 0}
