base: short_lqr_scenario.yaml
seed: 1
vary:
  - key: initial_state
    values: [{theta: 0.1}, {theta: 0.2}]
  - key: initial_state.theta
    values: [0.3]
