base: short_lqr_scenario.yaml
seed: 1
vary:
  - key: initial_state.theta
    linspace: {start: -1.0e308, stop: 1.0e308, count: 3}
