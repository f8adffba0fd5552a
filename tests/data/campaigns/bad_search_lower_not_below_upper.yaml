base: short_lqr_scenario.yaml
seed: 1
vary:
  - key: actuator.gain
    search: {lower: 1, upper: 1, tolerance: 0.01}
