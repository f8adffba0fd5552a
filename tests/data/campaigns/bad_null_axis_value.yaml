# A null axis value would run the key's default while its row records null.
base: short_lqr_scenario.yaml
seed: 1
vary:
  - key: initial_state.theta
    values: [0.1, ~]
