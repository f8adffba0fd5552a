# A null inside a mapping value: initial_state.x would silently be the default 0.
base: short_lqr_scenario.yaml
seed: 1
vary:
  - key: initial_state
    choice:
      - {theta: 0.1, x: ~}
samples: 2
