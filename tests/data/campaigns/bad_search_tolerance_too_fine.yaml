base: short_lqr_scenario.yaml
seed: 1
vary:
  - key: actuator.gain
    search: {lower: 0, upper: 1, tolerance: 1.0e-30}
