base: short_lqr_scenario.yaml
seed: 1
vary:
  - key: plant.engine
    search: {lower: 0, upper: 1, tolerance: 0.1}
